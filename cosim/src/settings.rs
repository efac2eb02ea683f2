//! What an episode is asked to simulate besides its world: the network's sensory input, the
//! network's shape, and the episode's timing, start offset and sensor noise. The experiments'
//! run configuration holds them as its `sensor`, `[network]` and `[episode]`.

use controller::{ControllerConfig, InputNormalization, InputSet, NetworkConfig};
use serde::{Deserialize, Serialize};

/// The feedback's sensory input: what the network reads, or `reflex`, the hand-designed
/// reflexes (gyro, contacts and the CPG's phases) in place of the network.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
#[serde(rename_all = "lowercase")]
pub enum Sensor {
    /// The gyroscope's 3 body rates, every control step.
    Gyro,
    /// Optical flow averaged over K image regions (2K values), every camera frame.
    Camera,
    /// Both, fused by concatenation.
    Both,
    /// The gyro, the 4 foot contacts and the 4 foot forces (in body weights).
    #[cfg_attr(feature = "clap", value(name = "gyro+contacts"))]
    #[serde(rename = "gyro+contacts")]
    GyroContacts,
    /// The gyro and the CPG's 4 hip phases (sin, cos).
    #[cfg_attr(feature = "clap", value(name = "gyro+phase"))]
    #[serde(rename = "gyro+phase")]
    GyroPhase,
    /// The gyro, the contacts and forces, and the phases (no camera).
    All,
    /// No network: the hand-designed posture, leg-extension and stumbling reflexes
    /// (`controller::reflex`), their 6 gains tuned with the CPG's.
    Reflex,
}

impl Sensor {
    /// Every sensor, in the report's order.
    pub const ALL: [Sensor; 7] = [
        Sensor::Gyro,
        Sensor::Camera,
        Sensor::Both,
        Sensor::GyroContacts,
        Sensor::GyroPhase,
        Sensor::All,
        Sensor::Reflex,
    ];

    /// The controller's input set for this sensor with `flow_regions` camera regions.
    pub fn input_set(self, flow_regions: usize) -> InputSet {
        let gyro = InputSet::GYRO;
        match self {
            Sensor::Gyro => gyro,
            Sensor::Camera => InputSet {
                gyro: false,
                flow_parts: flow_regions,
                ..gyro
            },
            Sensor::Both => InputSet {
                flow_parts: flow_regions,
                ..gyro
            },
            Sensor::GyroContacts | Sensor::Reflex => InputSet {
                contacts: true,
                ..gyro
            },
            Sensor::GyroPhase => InputSet {
                phase: true,
                ..gyro
            },
            Sensor::All => InputSet {
                contacts: true,
                phase: true,
                ..gyro
            },
        }
    }

    /// The sensor whose controller `cfg` is (the reflexes, or the network's input set with its
    /// image parts), if any sensor's is.
    pub fn of_controller(cfg: &ControllerConfig) -> Option<Sensor> {
        if cfg.reflex.is_some() {
            return Some(Sensor::Reflex);
        }
        let flow_parts = cfg.network.inputs.flow_parts;
        Sensor::ALL
            .into_iter()
            .filter(|s| *s != Sensor::Reflex)
            .find(|s| s.input_set(flow_parts) == cfg.network.inputs)
    }

    /// Whether the plant needs its camera (the flow is an input).
    pub fn uses_camera(self) -> bool {
        matches!(self, Sensor::Camera | Sensor::Both)
    }

    /// Network inputs for `flow_regions` camera regions.
    pub fn inputs(self, flow_regions: usize) -> usize {
        self.input_set(flow_regions).len()
    }

    /// The controller configuration whose learned vector the PSO searches: the paper's
    /// open-loop gait and default gains, with a network of shape `network` reading this
    /// sensor (through its input normalization), or the reflexes with zero gains. Its
    /// parameter count is the controller's ([`ControllerConfig::param_count`]: 378 for the
    /// gyro and 12 hidden neurons, 12 for the reflexes).
    pub fn base_controller(self, network: &NetworkSettings) -> ControllerConfig {
        if self == Sensor::Reflex {
            return ControllerConfig::reflex_open_loop();
        }
        ControllerConfig {
            network: NetworkConfig {
                inputs: self.input_set(network.flow_regions),
                hidden: network.hidden,
                ..NetworkConfig::default()
            },
            input_normalization: network.input_normalization.clone(),
            ..ControllerConfig::paper_open_loop()
        }
    }
}

/// The network's shape.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NetworkSettings {
    /// Hidden neurons (paper: 12, which gives its 378 parameters with the gyro).
    pub hidden: usize,
    /// Camera image regions K the flow is averaged over (paper: 4 quarters, 8 values).
    pub flow_regions: usize,
    /// Measure the network's input normalization on the open loop before training (ARS V2's
    /// state normalization, frozen; see [`controller::InputNormalization`]). Default false:
    /// the paper's network reads the sensors in their own units.
    // Left out when false, so that a run's checkpoint tag (which serializes these settings)
    // stays that of a run made before the option existed, and such runs still resume.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub normalize_inputs: bool,
    /// The normalization the network reads its inputs through: measured by training when
    /// `normalize_inputs` is set (and then recorded in the run's `config.toml`), or given.
    /// Absent is the identity.
    #[serde(default, skip_serializing_if = "InputNormalization::is_identity")]
    pub input_normalization: InputNormalization,
}

/// One episode's timing.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EpisodeSettings {
    /// Simulated time, s (tau of Eq. 20-21 unless the robot falls first).
    pub duration_s: f64,
    /// Control step, s (paper: 6 ms, 167 Hz; the gyro is read every step).
    pub control_step_s: f64,
    /// Camera frame period, s (paper: 50 Hz).
    pub camera_period_s: f64,
    /// The start position is drawn uniformly within +- this many m along the course (paper's
    /// generalization tests: 0.1; training: 0).
    pub start_offset_m: f64,
    /// White Gaussian noise on each gyro axis, standard deviation in rad/s (the paper gives
    /// none; default 0). Drawn from the episode's seed.
    #[serde(default)]
    pub gyro_noise_rad_s: f64,
    /// Draw the simulator's own randomness (the order in which ODE's QuickStep visits the
    /// constraints, the plant's sensor noise and camera texture) anew for every evaluation.
    /// Default false: it is fixed by the run seed, so that
    /// with no start offset and no noise a parameter vector's fitness is a deterministic function
    /// of the vector, as in the paper's simulations, and the reported best fitness is reproduced
    /// by `orchestrate evaluate`. True gives a noisier fitness that rewards robustness.
    #[serde(default)]
    pub resample_solver: bool,
}

/// The paper's network: 12 hidden neurons, the flow averaged over the 4 image quarters.
impl Default for NetworkSettings {
    fn default() -> Self {
        NetworkSettings {
            hidden: 12,
            flow_regions: 4,
            normalize_inputs: false,
            input_normalization: InputNormalization::default(),
        }
    }
}

/// The paper's timing (a 10 s episode, the 6 ms control step, 50 Hz camera frames), started
/// where the world says, without sensor noise, the simulator's randomness fixed.
impl Default for EpisodeSettings {
    fn default() -> Self {
        EpisodeSettings {
            duration_s: 10.0,
            control_step_s: 0.006,
            camera_period_s: 0.02,
            start_offset_m: 0.0,
            gyro_noise_rad_s: 0.0,
            resample_solver: false,
        }
    }
}
