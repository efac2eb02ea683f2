//! The whole house end to end, in one test binary (one link instead of one per file): the
//! `orchestrate` binary as a user runs it, and the libraries below it against the packaged FMUs
//! (`make fmu`). Two are binaries of their own: the MPI tests (`tests/mpi.rs`, feature `mpi`)
//! and the plant FMU's (`tests/plant_fmu.rs`: a plant FMU holds a second copy of libode, which
//! must not step beside this binary's in-process plant in one process until libode's shared
//! state is guarded).
//!
//! - [`cli`] — the command line: configuration, refusals, exit codes;
//! - [`cosim_loop`] — the controller FMU against the native controller in the ODE plant;
//! - [`dispatch`] — the MPI layer's dispatcher against worker threads, without MPI;
//! - [`training`] — training runs, resumes, validation, held-out tests on a test double;
//! - [`replay_page`] — the 3-D replay page in headless Chromium;
//! - [`reproduce`] — campaigns and their report.

#[path = "../support/mod.rs"]
mod support;

mod cli;
mod cosim_loop;
mod dispatch;
mod replay_page;
mod reproduce;
mod training;
