//! The controller as an FMI model: parameters, inputs and outputs of the CPG with network
//! feedback, behind [`fmi_export::Model`].

use crate::variables::{embed, table, EmbedError, Gates, Slot, Variable, FMU_INPUTS, UNITS};
use controller::{Controller, ControllerConfig, InputSet, ReflexGains, FEEDBACK_LEN, STATE_LEN};
use fmi_export::snapshot::{DynamicsReader, DynamicsWriter, StateError};
use fmi_export::{Logger, Model, ModelInfo, StateSupport};
use std::path::{Path, PathBuf};
use thiserror::Error;

/// The FMI model identifier (binary and function-prefix name).
pub const MODEL_IDENTIFIER: &str = "CpgFeedbackController";

/// File name of the parameter file inside `resources/`: the start values of every parameter.
pub const PARAMETER_FILE: &str = "controller.json";

static INFO: ModelInfo = ModelInfo {
    identifier: MODEL_IDENTIFIER,
    description: "CPG with neural-network sensory feedback for the Oncilla quadruped (Learning Robot Gait Stability using Neural Networks as Sensory Feedback Function for Central Pattern Generators)",
    version: env!("CARGO_PKG_VERSION"),
    generation_tool: concat!("cpg-feedback fmu package ", env!("CARGO_PKG_VERSION")),
    units: &UNITS,
    default_experiment: (0.0, 10.0, 0.006),
    state: StateSupport::Serializable { magic: *b"CPGFMUST" },
};

/// Why the controller model refused.
#[derive(Debug, Error)]
pub enum ControllerFmuError {
    /// The parameters do not make a controller.
    #[error("invalid parameters: {0}")]
    InvalidParameters(#[source] controller::ConfigError),
    /// `resources/controller.json` cannot be read.
    #[error("cannot read the parameter file {} ({source}); the FMU's resources/ must hold {PARAMETER_FILE}", path.display())]
    ParameterFile {
        /// The file.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// `resources/controller.json` is not a controller configuration.
    #[error("parameter file {} is not a valid controller configuration: {source}", path.display())]
    NotAConfiguration {
        /// The file.
        path: PathBuf,
        /// Why.
        source: serde_json::Error,
    },
    /// The parameter file's configuration does not fit the FMU.
    #[error("parameter file: {0}")]
    Embed(#[from] EmbedError),
    /// A step failed (the state turned non-finite).
    #[error(transparent)]
    Step(#[from] controller::StepError),
    /// A saved state's dynamics cannot be read.
    #[error(transparent)]
    State(#[from] StateError),
    /// A communication step that would take more integration steps than one call may.
    #[error("a step of {h} s is {steps} internal integration steps of at most 2 ms; one fmi2DoStep may take at most {MAX_INTERNAL_STEPS_PER_CALL} ({} s), so that no call takes unbounded time: make the step shorter", MAX_INTERNAL_STEPS_PER_CALL * controller::Cpg::MAX_INTERNAL_STEP)]
    StepTooLong {
        /// The communication step (s).
        h: f64,
        /// Its internal steps.
        steps: f64,
    },
}

/// Most internal RK4 steps one `fmi2DoStep` may take (1000 s of simulated time, well under a
/// second here; see `examples/bench_step.rs`).
pub const MAX_INTERNAL_STEPS_PER_CALL: f64 = 5.0e5;

/// The parameters of the FMU: a configuration of the FMU's network shape, the reflex gains and
/// the input gates.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Params {
    /// The embedded configuration (27 inputs, 12 hidden, no reflexes).
    pub(crate) cfg: ControllerConfig,
    /// The reflex gains, used when `gates.reflex` is on.
    pub(crate) reflex: ReflexGains,
    /// Which input groups feed the network; whether the reflexes replace it.
    pub(crate) gates: Gates,
}

impl Params {
    /// The configuration the controller runs: the reflexes when switched on, else the network
    /// with the weights of switched-off inputs zeroed. Zeroing the columns is exact (a zero
    /// product adds nothing) and also covers the phases, which are not FMI inputs.
    fn controller_config(&self) -> ControllerConfig {
        let mut cfg = self.cfg.clone();
        if self.gates.reflex {
            cfg.weights.clear();
            cfg.input_normalization = Default::default();
            cfg.reflex = Some(self.reflex);
            return cfg;
        }
        let inputs = InputSet::EVERY4;
        let n = inputs.len();
        for group in inputs.groups().filter(|g| !self.gates.admits(*g)) {
            let columns = inputs.group_range(group).expect("a group of the set");
            for row in cfg.weights[..n * cfg.network.hidden].chunks_exact_mut(n) {
                row[columns.clone()].fill(0.0);
            }
        }
        cfg
    }
}

/// The controller's outputs at the current time.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Outputs {
    pub(crate) targets: [f64; 12],
    pub(crate) phases: [f64; 4],
}

/// The controller FMU's model.
pub struct ControllerModel {
    defaults: Params,
    pub(crate) params: Params,
    pub(crate) inputs: [f64; FMU_INPUTS],
    pub(crate) feedback_on: bool,
    controller: Option<Controller>,
    pub(crate) outputs: Outputs,
    outputs_current: bool,
}

impl ControllerModel {
    /// The model with the start values of `cfg` (embedded into the FMU's network shape).
    pub fn from_config(cfg: &ControllerConfig) -> Result<Self, EmbedError> {
        let embedded = embed(cfg)?;
        let params = Params {
            cfg: embedded.cfg,
            reflex: embedded.reflex,
            gates: embedded.gates,
        };
        Ok(ControllerModel {
            defaults: params.clone(),
            params,
            inputs: [0.0; FMU_INPUTS],
            feedback_on: true,
            controller: None,
            outputs: Outputs::default(),
            outputs_current: false,
        })
    }

    /// The configuration the parameters describe, as the controller runs it: the FMU's network
    /// shape (27 inputs, 12 hidden) with the weights of inputs switched off by `nn.use_*` zeroed,
    /// or the reflexes with `reflex.on`.
    pub fn configuration(&self) -> ControllerConfig {
        self.params.controller_config()
    }

    /// The variable table (see [`crate::variables`]).
    pub fn table(&self) -> Vec<Variable> {
        table()
    }

    /// The controller for the current parameters, built on demand.
    fn controller(&mut self) -> Result<&mut Controller, ControllerFmuError> {
        if self.controller.is_none() {
            let c = Controller::new(&self.params.controller_config())
                .map_err(ControllerFmuError::InvalidParameters)?;
            self.controller = Some(c);
            self.outputs_current = false;
        }
        Ok(self.controller.as_mut().expect("built above"))
    }

    fn read_parameter_file(dir: &Path) -> Result<ControllerConfig, ControllerFmuError> {
        let path = dir.join(PARAMETER_FILE);
        let text =
            std::fs::read_to_string(&path).map_err(|source| ControllerFmuError::ParameterFile {
                path: path.clone(),
                source,
            })?;
        serde_json::from_str(&text)
            .map_err(|source| ControllerFmuError::NotAConfiguration { path, source })
    }
}

impl Model for ControllerModel {
    type Error = ControllerFmuError;
    type Role = Slot;

    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn reference() -> Self {
        Self::from_config(&ControllerConfig::paper_open_loop())
            .expect("the paper's open loop fits the FMU")
    }

    fn instantiate(resources: Option<&Path>, logger: &Logger) -> Result<Self, Self::Error> {
        let config = match resources {
            None => {
                logger.warn("no fmuResourceLocation given; using the built-in default parameters");
                ControllerConfig::paper_open_loop()
            }
            Some(dir) => Self::read_parameter_file(dir)?,
        };
        Ok(Self::from_config(&config)?)
    }

    fn variables(&self) -> Vec<Variable> {
        table()
    }

    fn parameters_changed(&mut self) {
        self.controller = None;
        self.outputs_current = false;
    }

    fn initialize(&mut self) -> Result<(), Self::Error> {
        self.controller().map(|_| ())
    }

    fn update_outputs(&mut self) -> Result<(), Self::Error> {
        if !self.outputs_current || self.controller.is_none() {
            let c = self.controller()?;
            let outputs = Outputs {
                targets: c.targets(),
                phases: c.phases(),
            };
            self.outputs = outputs;
            self.outputs_current = true;
        }
        Ok(())
    }

    /// Refuses a step of more than [`MAX_INTERNAL_STEPS_PER_CALL`] internal steps.
    fn check_step(&self, h: f64) -> Result<(), Self::Error> {
        let steps = (h / controller::Cpg::MAX_INTERNAL_STEP).ceil();
        if steps <= MAX_INTERNAL_STEPS_PER_CALL {
            Ok(())
        } else {
            Err(ControllerFmuError::StepTooLong { h, steps })
        }
    }

    fn do_step(&mut self, h: f64) -> Result<(), Self::Error> {
        // Inputs switched off are fed as zeros, so that a master may leave them unset (or NaN).
        let mut inputs = self.inputs;
        let sensors = InputSet::EVERY4;
        for group in sensors.groups().filter(|g| g.is_sensor()) {
            if !self.params.gates.admits(group) {
                inputs[sensors.group_range(group).expect("a group of the set")].fill(0.0);
            }
        }
        let on = self.feedback_on && self.params.gates.any();
        self.outputs_current = false;
        self.controller()?.step(h, &inputs, on)?;
        Ok(())
    }

    fn reset(&mut self) {
        self.params = self.defaults.clone();
        self.inputs = [0.0; FMU_INPUTS];
        self.feedback_on = true;
        self.controller = None;
        self.outputs_current = false;
    }

    /// The CPG state, the controller's time, the feedback of the last step and the reflexes'
    /// attitude estimate.
    fn save_dynamics(&self) -> Option<Vec<u8>> {
        self.controller.as_ref().map(|c| {
            DynamicsWriter::default()
                .reals(c.cpg().state())
                .reals(&[c.time()])
                .reals(c.feedback())
                .reals(&c.reflex_attitude())
                .finish()
        })
    }

    fn restore_dynamics(&mut self, dynamics: Option<&[u8]>) -> Result<(), Self::Error> {
        self.controller = None;
        self.outputs_current = false;
        let Some(bytes) = dynamics else {
            return Ok(());
        };
        let mut r = DynamicsReader::new(bytes);
        let cpg = r.reals::<STATE_LEN>()?;
        let [time] = r.reals::<1>()?;
        let feedback = r.reals::<FEEDBACK_LEN>()?;
        let attitude = r.reals::<2>()?;
        r.finish()?;
        self.controller()?.restore(cpg, time, feedback, attitude);
        Ok(())
    }
}
