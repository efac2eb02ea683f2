//! `OncillaMujoco.so`: the FMI 2.0 Co-Simulation exports of the MuJoCo plant model
//! ([`oncilla_mujoco::MujocoModel`]); `build.rs` gives it the `$ORIGIN` run path.

fmi_export::export_fmi2!(oncilla_mujoco::MujocoModel);
