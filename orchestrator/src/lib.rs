//! The orchestrator of the paper's learning framework: PSO over the controller's parameters,
//! with the fitness of Eq. (19)-(21) averaged over a list of worlds, run directories with
//! checkpoints, history, plots and summaries. The `orchestrate` binary is its command line.
//!
//! The simulation itself (controller FMU + ODE plant) sits behind [`episode::Backend`] and
//! [`episode::EpisodeRunner`]; only [`cosim`] knows about FMI, and besides it only the views of
//! an episode ([`evaluation`], [`replay`]) and the paper's slope layouts ([`world`]) know the
//! plant crate.
//!
//! - [`config`] — the run configuration: presets flat | slope | heightmap, layered with a TOML
//!   file and command-line settings, validation;
//! - [`world`] — the worlds (flat, slope, height map), their layouts and finish lines;
//! - [`fitness`] — Eq. (19)-(21) and the per-episode [`fitness::EpisodeRecorder`];
//! - [`episode`] — the seam to the co-simulation master: [`episode::Backend`],
//!   [`episode::EpisodeRunner`], an episode's spec, outcome and scored result;
//! - [`cosim`] — the co-simulation master: controller FMU (or native controller) + ODE plant
//!   (in process, or the plant FMU with `--plant fmu`), an episode as a set-up and a step;
//! - [`parallel`] — lists of single episodes on worker threads (validation, held-out tests);
//!   the PSO's own evaluations run on the `pso` crate's pool; the seam where the MPI layer
//!   takes over both;
//! - [`distributed`] — work items spread over MPI ranks x threads (the MPI transport under the
//!   cargo feature `mpi`), the cluster bench and model;
//! - [`stop`] — stop requests (Ctrl-C, SIGTERM, SIGUSR1, any rank's);
//! - [`training`] — the PSO problem and the training run;
//! - [`validation`] — choosing the final controller among the run's best vectors;
//! - [`generalization`] — held-out tests against the open loop (paper Fig. 10 and 12);
//! - [`evaluation`] — `evaluate`: one episode, its trajectory CSV and 3-D replay;
//! - [`params_file`] — parameter files (`best_params.json`, JSON arrays);
//! - [`figures`] — SVG charts (plotters) for the report;
//! - [`rundir`] — the run directory layout and atomic writes;
//! - [`report`] — `history.csv`, `fitness.svg`, `summary.txt`, and what every subcommand
//!   prints (`Display` impls);
//! - [`progress`] — progress bar or log lines;
//! - [`campaign`] — `orchestrate reproduce`: experiments x sensors x repetitions, resumable;
//! - [`reproduction`] — the campaign's REPORT.md and figures;
//! - [`probe`] — the in-air probe of the paper's Fig. 8;
//! - [`replay`] — `evaluate --replay`: an episode in 3-D in one self-contained HTML page (three.js), PNG snapshots by headless Chromium;
//! - [`bench`](mod@bench) — episodes/s and simulated s per wall s, for N workers.

#![warn(missing_docs)]

pub mod bench;
pub mod campaign;
pub mod config;
pub mod cosim;
pub mod distributed;
pub mod episode;
pub mod evaluation;
pub mod figures;
pub mod fitness;
pub mod generalization;
pub mod parallel;
pub mod params_file;
pub mod probe;
pub mod progress;
pub mod replay;
pub mod report;
pub mod reproduction;
pub mod rundir;
pub mod stop;
pub mod training;
pub mod validation;
pub mod world;
