//! `OncillaPlant.so`: the FMI 2.0 Co-Simulation exports of the plant model
//! ([`oncilla_plant::PlantModel`]); `build.rs` gives it the `$ORIGIN` run path.

fmi_export::export_fmi2!(oncilla_plant::PlantModel);
