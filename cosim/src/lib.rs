//! The co-simulation library: the paper's controller (the packaged FMU, or the same controller
//! in-process) in a closed loop with the Oncilla plant (physics-ode in process, or the plant
//! FMU), one episode at a time. It knows no optimizer, no experiment and no MPI: embed it to run
//! the controller FMU against the plant, or against a plant of your own behind [`CosimPlant`].
//!
//! One episode, with control step `h` (6 ms, 167 Hz) and the plant's physics step inside it:
//!
//! ```text
//! t_0 = 0: observe the plant (gyro, pose)
//! for each control step k (t_k = k h), until the time limit, a fall or the finish line:
//!     inputs  <- gyro of the last observation (every step);
//!                optical flow of the last camera frame (a new frame every 20 ms, held between)
//!     targets <- controller outputs at t_k          (fmi2GetReal)
//!     controller: inputs, step t_k -> t_k + h         (fmi2SetReal, fmi2DoStep)
//!     plant: targets, step t_k -> t_k + h            (physics sub-steps)
//!     observe the plant; record distance, |pitch|, |roll| for Eq. (19)-(21)
//! ```
//!
//! This is a Jacobi (parallel) coupling: both sides step over `[t_k, t_k + h]` with the other's
//! values at `t_k`, as an FMI master does with two slaves; the sensor value therefore acts on the
//! joints one control step later, like on the robot's 167 Hz controller.
//!
//! Randomness of an episode derives from the spec only, never from the worker, so results do not
//! depend on the number of workers: the start offset from [`EpisodeSpec::seed`], the plant's own
//! (solver shuffle, sensor noise, camera texture) from [`EpisodeSpec::plant_seed`]. The FMU and
//! the native controller give bit-identical episodes (the FMU embeds smaller networks with zero
//! weights, which adds exactly nothing).
//!
//! ```no_run
//! use cosim::{CosimBackend, EpisodeRunner, EpisodeSettings, EpisodeSpec, NetworkSettings, Sensor, World};
//!
//! # fn main() -> anyhow::Result<()> {
//! // The controller FMU that `make fmu` packages, with the in-process ODE plant.
//! let backend = CosimBackend::with_fmu("target/fmu/CpgFeedbackController.fmu".as_ref())?;
//! let spec = EpisodeSpec {
//!     seed: 1,
//!     plant_seed: 1,
//!     episode: EpisodeSettings::default(),
//!     sensor: Sensor::Gyro,
//!     network: NetworkSettings::default(),
//! };
//! // The open loop: the paper's gait with all feedback weights zero.
//! let params = spec.base_controller().param_vector();
//! let world = World::Slope { angle_rad: 0.4, course_m: 5.0 };
//! let outcome = backend.runner(0)?.run(&params, &world, &spec)?;
//! println!("{} m, fell: {}", outcome.recording.distance_m, outcome.fallen);
//! # Ok(())
//! # }
//! ```
//!
//! - [`world`] — the worlds an episode runs in (flat, slope, height map), their layouts and
//!   finish lines;
//! - [`settings`] — what the network reads ([`Sensor`]), its shape, the episode's timing;
//! - [`spec`] — an episode's [`EpisodeSpec`] and [`EpisodeOutcome`], the [`EpisodeRunner`] trait;
//! - [`recorder`] — the samples an episode is scored from ([`EpisodeRecorder`], Eq. 20-21);
//! - [`backend`] — [`CosimBackend`] (controller + plant, loaded once) and its per-thread
//!   [`CosimRunner`];
//! - [`episode`] — one episode: set up, stepped (the loop above), finished; the plant behind
//!   [`CosimPlant`], so a plant FMU (or yours) can take the ODE plant's place;
//! - [`error`] — what cannot be simulated (camera settings, the plant's refusal, a parameter
//!   vector that does not fit);
//! - [`controller`] — the controller side: [`CosimController`], the FMU instance or
//!   [`NativeController`];
//! - [`fmi_master`] — what both FMU masters share: the archive check, the variable lookup, one
//!   instance's start-up sequence and its calls' errors;
//! - [`fmu`] — the controller FMU as this master loads and checks it;
//! - [`plant`] — the ODE plant of an episode: terrain, camera, start;
//! - [`plant_fmu`] — the plant FMU as this master loads and drives it;
//! - `mujoco` (feature `mujoco`) — the MuJoCo plant (crate `physics-mujoco`) as a plant of the
//!   loop ([`CosimBackend::with_mujoco_plant`]).

#![warn(missing_docs)]

pub mod backend;
pub mod controller;
pub mod episode;
pub mod error;
pub mod fmi_master;
pub mod fmu;
#[cfg(feature = "mujoco")]
pub mod mujoco;
pub mod plant;
pub mod plant_fmu;
pub mod recorder;
pub mod settings;
pub mod spec;
pub mod world;

pub use backend::{ControllerKind, CosimBackend, CosimRunner, DEFAULT_FMU_PATH};
pub use controller::{CosimController, NativeController, StepFailure};
pub use episode::{CosimPlant, Episode, StepResult};
pub use error::CosimError;
pub use plant::{camera_for, terrain_for};
pub use recorder::EpisodeRecorder;
pub use settings::{EpisodeSettings, NetworkSettings, Sensor};
pub use spec::{EpisodeOutcome, EpisodeRunner, EpisodeSpec};
pub use world::World;
