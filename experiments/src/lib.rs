//! The paper's learning problems over the co-simulation (`cosim`): how a run is configured, what
//! its fitness is, which worlds it trains, validates and is tested on, and the commands that run
//! it (train, validate, generalize, evaluate, the in-air probe, the bench), with the files they
//! leave in a run directory and the charts they draw.
//!
//! Episodes reach the simulation through [`backend::Backend`] (the co-simulation implements it;
//! tests may put a double in its place) and run where the caller says ([`jobs::Pool`]: this
//! process's threads, or a [`jobs::Dispatch`] such as the MPI layer's, passed in).
//!
//! - [`config`] — the run configuration: presets flat | slope | heightmap, layered with a TOML
//!   file and command-line settings, validation;
//! - [`fitness`] — Eq. (19)-(21), an episode's score and an evaluation's figures;
//! - [`worlds`] — the world distributions training, validation and test sets are drawn from,
//!   each from its own seed stream;
//! - [`backend`] — the seam to the simulation: [`backend::Backend`], an episode's spec from a
//!   configuration, an episode scored ([`backend::WorldResult`]);
//! - [`jobs`] — lists of single episodes on worker threads or a dispatcher (validation,
//!   held-out tests), scored the one way;
//! - [`training`] — the PSO problem and the training run;
//! - [`normalization`] — the network's input normalization, measured on the open loop;
//! - [`validation`] — choosing the final controller among the run's best vectors;
//! - [`generalization`] — held-out tests against the open loop (paper Fig. 10 and 12);
//! - [`curves`] — held-out learning curves of finished runs, the sample-efficiency figure;
//! - [`evaluation`] — `evaluate`: one episode, its trajectory CSV and 3-D replay;
//! - [`probe`] — the in-air probe of the paper's Fig. 8;
//! - [`bench`](mod@bench) — episodes/s and simulated s per wall s, for N workers;
//! - [`params_file`] — parameter files (`best_params.json`, JSON arrays);
//! - [`rundir`] — the run directory layout and atomic writes;
//! - [`observers`] — the optimizer's observers: `history.csv`, `fitness.svg`;
//! - [`summary`] — `summary.txt`;
//! - [`figures`] — the one chart engine (plotters, SVG) of every figure;
//! - [`display`] — what every command prints (`Display` of the results);
//! - [`progress`] — progress bar or log lines;
//! - [`stop`] — stop requests (Ctrl-C, SIGTERM, SIGUSR1, any rank's).

#![warn(missing_docs)]

pub mod backend;
pub mod bench;
pub mod config;
pub mod curves;
pub mod display;
pub mod evaluation;
pub mod figures;
pub mod fitness;
pub mod generalization;
pub mod jobs;
pub mod normalization;
pub mod observers;
pub mod params_file;
pub mod probe;
pub mod progress;
pub mod rundir;
pub mod stop;
pub mod summary;
pub mod training;
pub mod validation;
pub mod worlds;

pub use backend::{episode_spec, Backend, WorldResult};
pub use config::{OptimizerName, RunConfig};
pub use jobs::{Dispatch, Pool};
