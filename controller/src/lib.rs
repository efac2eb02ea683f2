//! The controller of "Learning Robot Gait Stability using Neural Networks as Sensory Feedback
//! Function for Central Pattern Generators" (paper Section II), in pure Rust: no FFI, no I/O,
//! no global state.
//!
//! - [`gait`]: the open-loop gait parameters, the paper's preset and the inter-limb patterns.
//! - [`oscillator`]: the pure functions of the unit oscillators, Eq. (3) and (6)-(9).
//! - [`cpg`]: the coupled oscillators of the 4 legs with feedback inside, Eq. (10)-(18).
//! - [`network`]: the fully connected feedback network mapping sensors to 28 feedback terms, and
//!   its input groups (gyro, flow, foot contacts and forces, the CPG's phases).
//! - [`reflex`]: the hand-designed baseline in the same 28 slots: posture, leg-extension and
//!   stumbling reflexes.
//! - [`params`]: the learned parameter vector `[W, gamma, w, kappa_r, kappa_phi, kappa_o, lambda]`
//!   with names and bounds.
//! - [`config`]: the serializable controller configuration (the FMU's parameter file).
//! - [`controller`]: network (or reflexes) + CPG, stepped with sensor values; what a master drives.
//!
//! Joint targets are ordered leg-major ([`Leg::ALL`]), each leg `[hip, knee, abduction]`:
//! hip in rad (positive = protraction), knee a unitless flexion command (0 = extended,
//! 1 = full flexion), abduction in rad (positive = outward).

#![warn(missing_docs)]

pub mod config;
pub mod controller;
pub mod cpg;
pub mod error;
pub mod gait;
pub mod network;
pub mod oscillator;
pub mod params;
pub mod reflex;

pub use config::{ControllerConfig, NetworkConfig, TrainingRecord};
pub use controller::{Controller, FeedbackSwitch};
pub use cpg::{Cpg, CpgState, Feedback, LegOffsets, FEEDBACK_LEN, STATE_LEN};
pub use error::{ConfigError, StepError};
pub use gait::{GaitParams, GaitPattern, Leg};
pub use network::{FeedbackNetwork, InputGroup, InputNormalization, InputSet};
pub use params::{Gains, ParamSpec};
pub use reflex::{Reflex, ReflexGains};

/// Number of joint targets: 4 legs x (hip, knee, abduction).
pub const JOINTS: usize = 12;

/// Joint targets, leg-major: index `3 * leg + joint`, joint 0 = hip, 1 = knee, 2 = abduction.
pub type JointTargets = [f64; JOINTS];

/// The joints of one leg in target order (`3 * leg + joint`): name, unit, meaning. With
/// [`Leg::name`] they name the targets (`LF.hip`, ...), which is how the controller FMU's
/// outputs and the plant FMU's inputs connect name to name.
pub const LEG_JOINTS: [(&str, Option<&str>, &str); 3] = [
    (
        "hip",
        Some("rad"),
        "hip protraction/retraction target, positive = protraction",
    ),
    (
        "knee",
        None,
        "knee flexion command, 0 = extended, 1 = full flexion",
    ),
    (
        "abduction",
        Some("rad"),
        "hip abduction target, positive = outward",
    ),
];

/// The 12 joint targets in order: index, variable name (`LF.hip`, from [`Leg::name`] and
/// [`LEG_JOINTS`]), unit, meaning.
pub fn joint_targets() -> impl Iterator<Item = (usize, String, Option<&'static str>, String)> {
    Leg::ALL.into_iter().flat_map(|leg| {
        LEG_JOINTS
            .iter()
            .enumerate()
            .map(move |(j, (joint, unit, what))| {
                (
                    3 * leg.index() + j,
                    format!("{}.{joint}", leg.name()),
                    *unit,
                    format!("{} {what}", leg.name()),
                )
            })
    })
}
