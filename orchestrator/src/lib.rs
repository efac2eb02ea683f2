//! The orchestrator of the paper's learning framework: PSO over the controller's parameters,
//! with the fitness of Eq. (19)-(21) averaged over a list of worlds, run directories with
//! checkpoints, history, plots and summaries. The `orchestrate` binary is its command line.
//!
//! The simulation itself (controller FMU + ODE plant) sits behind [`episode::Backend`] and
//! [`episode::EpisodeRunner`]; only [`cosim`] knows about FMI and physics.
//!
//! - [`config`] — the run configuration: presets flat | slope | heightmap, TOML, validation;
//! - [`world`] — the worlds (flat, slope, height map) and their finish lines;
//! - [`fitness`] — Eq. (19)-(21) and the per-episode [`fitness::EpisodeRecorder`];
//! - [`episode`] — the seam to the co-simulation master;
//! - [`cosim`] — the co-simulation master: controller FMU (or native controller) + ODE plant;
//! - [`training`] — the PSO problem, the training run, validation, held-out tests;
//! - [`parallel`] — many single episodes on worker threads (tests, validation), and the seam
//!   where the MPI layer takes over job lists and training runs;
//! - [`distributed`] — work items spread over MPI ranks x threads (the MPI transport under the
//!   cargo feature `mpi`);
//! - [`stop`] — stop requests (Ctrl-C, SIGTERM, SIGUSR1, any rank's);
//! - [`figures`] — SVG charts (plotters) for the report;
//! - [`rundir`] — the run directory layout and atomic writes;
//! - [`report`] — `history.csv`, `fitness.svg`, `summary.txt`;
//! - [`progress`] — progress bar or log lines;
//! - [`campaign`] — `orchestrate reproduce`: experiments x sensors x repetitions, resumable;
//! - [`reproduction`] — the campaign's REPORT.md and figures;
//! - [`probe`] — the in-air probe of the paper's Fig. 8;
//! - [`replay`] — `evaluate --replay`: an episode in 3-D in one self-contained HTML page (three.js), PNG snapshots by headless Chromium;
//! - [`bench`] — episodes/s and simulated s per wall s, for N workers.

#![warn(missing_docs)]

pub mod bench;
pub mod campaign;
pub mod config;
pub mod cosim;
pub mod distributed;
pub mod episode;
pub mod figures;
pub mod fitness;
pub mod parallel;
pub mod probe;
pub mod progress;
pub mod replay;
pub mod report;
pub mod reproduction;
pub mod rundir;
pub mod stop;
pub mod training;
pub mod world;
