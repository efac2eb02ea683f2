//! The whole house end to end, in one test binary (one link instead of one per file): the
//! `orchestrate` binary as a user runs it, and the libraries below it against the packaged FMUs
//! (`make fmu`). The MPI tests are a binary of their own (`tests/mpi.rs`, feature `mpi`).
//!
//! - [`cli`] — the command line: configuration, refusals, exit codes;
//! - [`cosim_loop`] — the controller FMU against the native controller in the ODE plant;
//! - [`plant_fmu`] — the plant FMU in place of the in-process plant, side by side with it;
//! - [`mujoco`] — `--plant mujoco`: evaluate and generalize in the MuJoCo plant;
//! - [`dispatch`] — the MPI layer's dispatcher against worker threads, without MPI;
//! - [`training`] — training runs, resumes, validation, held-out tests on a test double;
//! - [`replay_page`] — the 3-D replay page in headless Chromium;
//! - [`reproduce`] — campaigns and their report.

#[path = "../support/mod.rs"]
mod support;

mod cli;
mod cosim_loop;
mod dispatch;
mod mujoco;
mod plant_fmu;
mod replay_page;
mod reproduce;
mod training;
