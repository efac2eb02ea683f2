//! The controller FMU as this master loads it: the archive is checked (FMI 2.0, Co-Simulation,
//! the GUID of the variable table this master was built with), every variable is looked
//! up **by name** in the FMU's own `modelDescription.xml`, and one instance per worker is
//! instantiated and reused across episodes with `fmi2Reset`.

use std::path::{Path, PathBuf};

use controller::{ControllerConfig, JointTargets, JOINTS};
use cpg_feedback_controller::variables::{guid, variables, Kind, ParamValues, Slot, FMU_INPUTS};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::FmiImport;

use crate::controller::{CosimController, StepFailure};
use crate::fmi_master::{
    find_variable, open_checked, ArchiveProblem, FmiCallError, LoadedFmu, Slave, StartValues,
};

/// Why the controller FMU cannot be used. Every message names the FMU file.
#[derive(Debug, thiserror::Error)]
pub enum FmuError {
    /// No file at the path.
    #[error("controller FMU {} not found; build it with `make fmu` (or give --fmu PATH, or --controller native)", path.display())]
    Missing {
        /// The path given.
        path: PathBuf,
    },
    /// The file is not an FMU archive with a readable `modelDescription.xml`.
    #[error("{} is not a usable FMU (zip archive with modelDescription.xml): {cause}", path.display())]
    Unreadable {
        /// The FMU.
        path: PathBuf,
        /// What the importer said.
        cause: fmi::Error,
    },
    /// An FMI version other than 2.0.
    #[error("{} is an FMI {version} FMU; this master imports FMI 2.0 only (run `make fmu` to build the controller FMU)", path.display())]
    WrongVersion {
        /// The FMU.
        path: PathBuf,
        /// Its `fmiVersion` attribute.
        version: String,
    },
    /// The FMU has no Co-Simulation interface.
    #[error("{} has no Co-Simulation interface (it is Model Exchange only); the master needs an FMI 2.0 Co-Simulation FMU", path.display())]
    NotCoSimulation {
        /// The FMU.
        path: PathBuf,
    },
    /// Another model, or another build of the controller.
    #[error("{} has GUID {found}, but this master was built with the controller FMU {expected}: the FMU was built from another version; run make fmu", path.display())]
    GuidMismatch {
        /// The FMU.
        path: PathBuf,
        /// The FMU's GUID.
        found: String,
        /// The GUID of the fmu crate this master was built with.
        expected: String,
    },
    /// A variable the master needs is missing or has another type or causality.
    #[error("{}: variable `{name}` {problem}; the FMU was built from another version; run make fmu", path.display())]
    Variable {
        /// The FMU.
        path: PathBuf,
        /// The variable name.
        name: String,
        /// What is wrong with it.
        problem: String,
    },
    /// A configuration the FMU's fixed network cannot hold.
    #[error("controller FMU {}: {cause}", path.display())]
    Embed {
        /// The FMU.
        path: PathBuf,
        /// Why.
        cause: cpg_feedback_controller::variables::EmbedError,
    },
    /// An FMI call answered fmi2Error (or worse).
    #[error(transparent)]
    Call(#[from] FmiCallError),
    /// `fmi2Instantiate` returned NULL.
    #[error("controller FMU {}: fmi2Instantiate of `{instance}` failed ({cause}; see the FMU's log lines above)", path.display())]
    Instantiate {
        /// The FMU.
        path: PathBuf,
        /// The instance name.
        instance: String,
        /// The importer's error.
        cause: fmi::Error,
    },
}

/// Value references of the variables the controller FMU's master uses, found by name in the
/// model description.
#[derive(Debug, Clone)]
pub struct References {
    targets: [u32; JOINTS],
    /// The Real sensor inputs: their indices among the [`FMU_INPUTS`] and value references.
    real_inputs: Vec<usize>,
    real_input_refs: Vec<u32>,
    /// The Boolean sensor inputs (the contacts), likewise.
    boolean_inputs: Vec<usize>,
    boolean_input_refs: Vec<u32>,
    feedback_on: u32,
    pattern: u32,
    /// `nn.use_gyro`, `nn.use_flow`, `nn.use_contacts`, `nn.use_phase`, `reflex.on`.
    gates: [u32; 5],
    /// In the order of [`ParamValues::reals`].
    reals: Vec<u32>,
}

/// A loaded (unpacked, checked) controller FMU, shared by all workers.
pub type ControllerFmu = LoadedFmu<References>;

/// The GUID this master expects: that of the fmu crate's variable table it was built with.
pub fn expected_guid() -> String {
    let vars = variables(&ControllerConfig::paper_open_loop())
        .expect("the paper's open-loop configuration fits the FMU");
    guid(&vars)
}

impl ControllerFmu {
    /// Unpacks and checks the FMU at `path`.
    pub fn load(path: &Path) -> Result<Self, FmuError> {
        let p = || path.to_path_buf();
        let import = open_checked(path, &expected_guid()).map_err(|problem| match problem {
            ArchiveProblem::Missing => FmuError::Missing { path: p() },
            ArchiveProblem::Unreadable(cause) => FmuError::Unreadable { path: p(), cause },
            ArchiveProblem::WrongVersion(version) => FmuError::WrongVersion { path: p(), version },
            ArchiveProblem::NotCoSimulation => FmuError::NotCoSimulation { path: p() },
            ArchiveProblem::GuidMismatch { found, expected } => FmuError::GuidMismatch {
                path: p(),
                found,
                expected,
            },
        })?;
        let md = import.model_description();
        let refs = references(path, &import)?;
        log::debug!(
            "loaded controller FMU {} ({} variables, GUID {})",
            path.display(),
            md.model_variables.variables.len(),
            md.guid
        );
        Ok(LoadedFmu {
            path: p(),
            import,
            refs,
        })
    }

    /// The FMU file.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// A new instance named `name` (one per worker thread).
    pub fn instantiate(&self, name: &str) -> Result<FmuController<'_>, FmuError> {
        let slave = Slave::instantiate(&self.import, ROLE, &self.path, name).map_err(|cause| {
            FmuError::Instantiate {
                path: self.path.clone(),
                instance: name.to_string(),
                cause,
            }
        })?;
        Ok(FmuController {
            fmu: self,
            slave,
            reals: Vec::new(),
            booleans: Vec::new(),
        })
    }
}

/// Looks up every variable of the fmu crate's table by name in the FMU's model description and
/// checks its type and causality.
fn references(path: &Path, import: &Fmi2Import) -> Result<References, FmuError> {
    let table = variables(&ControllerConfig::paper_open_loop())
        .expect("the paper's open-loop configuration fits the FMU");
    let mut refs = References {
        targets: [0; JOINTS],
        real_inputs: Vec::new(),
        real_input_refs: Vec::new(),
        boolean_inputs: Vec::new(),
        boolean_input_refs: Vec::new(),
        feedback_on: 0,
        pattern: 0,
        gates: [0; 5],
        reals: Vec::new(),
    };
    let mut reals = Vec::new();
    for v in &table {
        let vr = find_variable(import, &v.name, v.kind(), v.causality).map_err(|problem| {
            FmuError::Variable {
                path: path.to_path_buf(),
                name: v.name.clone(),
                problem,
            }
        })?;
        match v.role {
            Slot::Target(i) => refs.targets[i] = vr,
            Slot::Input(i) if v.kind() == Kind::Boolean => {
                refs.boolean_inputs.push(i);
                refs.boolean_input_refs.push(vr);
            }
            Slot::Input(i) => {
                refs.real_inputs.push(i);
                refs.real_input_refs.push(vr);
            }
            Slot::FeedbackSwitch => refs.feedback_on = vr,
            Slot::Pattern => refs.pattern = vr,
            Slot::UseGyro => refs.gates[0] = vr,
            Slot::UseFlow => refs.gates[1] = vr,
            Slot::UseContacts => refs.gates[2] = vr,
            Slot::UsePhase => refs.gates[3] = vr,
            Slot::UseReflex => refs.gates[4] = vr,
            Slot::RealParam(k) => reals.push((k, vr)),
            Slot::Phase(_) => {}
        }
    }
    reals.sort_by_key(|&(k, _)| k);
    refs.reals = reals.into_iter().map(|(_, vr)| vr).collect();
    Ok(refs)
}

/// What the messages call this FMU.
const ROLE: &str = "controller FMU";

/// One instance of the controller FMU, driven by the co-simulation loop.
pub struct FmuController<'a> {
    fmu: &'a ControllerFmu,
    slave: Slave<'a>,
    /// The sensor values of a step as `fmi2SetReal` and `fmi2SetBoolean` take them.
    reals: Vec<f64>,
    booleans: Vec<i32>,
}

impl CosimController for FmuController<'_> {
    fn start(&mut self, cfg: &ControllerConfig) -> anyhow::Result<()> {
        let values = ParamValues::from_config(cfg).map_err(|cause| FmuError::Embed {
            path: self.fmu.path.clone(),
            cause,
        })?;
        let refs = &self.fmu.refs;
        anyhow::ensure!(
            values.reals.len() == refs.reals.len(),
            "the controller has {} real parameters but the FMU table {}",
            values.reals.len(),
            refs.reals.len()
        );
        let g = values.gates;
        let gates = [g.gyro, g.flow, g.contacts, g.phase, g.reflex].map(i32::from);
        self.slave.start(&StartValues {
            reals: (refs.reals.clone(), values.reals),
            integers: (vec![refs.pattern], vec![values.pattern]),
            booleans: (
                [refs.gates.as_slice(), &[refs.feedback_on]].concat(),
                [gates.as_slice(), &[1]].concat(),
            ),
        })?;
        Ok(())
    }

    fn targets(&mut self) -> anyhow::Result<JointTargets> {
        let mut out = [0.0; JOINTS];
        let r = self
            .slave
            .instance
            .get_real(&self.fmu.refs.targets, &mut out);
        self.slave.call("fmi2GetReal", r)?;
        Ok(out)
    }

    fn step(&mut self, t: f64, h: f64, inputs: &[f64; FMU_INPUTS]) -> Result<(), StepFailure> {
        let refs = &self.fmu.refs;
        self.reals.clear();
        self.reals
            .extend(refs.real_inputs.iter().map(|&i| inputs[i]));
        self.booleans.clear();
        self.booleans.extend(
            refs.boolean_inputs
                .iter()
                .map(|&i| i32::from(inputs[i] > 0.5)),
        );
        let r = self
            .slave
            .instance
            .set_real(&refs.real_input_refs, &self.reals);
        self.slave
            .call("fmi2SetReal", r)
            .map_err(|e| StepFailure::Broken(e.into()))?;
        let r = (self.slave.instance).set_boolean(&refs.boolean_input_refs, &self.booleans);
        self.slave
            .call("fmi2SetBoolean", r)
            .map_err(|e| StepFailure::Broken(e.into()))?;
        // fmi2Error from fmi2DoStep is this controller diverging (its state turned non-finite):
        // the episode ends as fallen and the next `start` resets the instance.
        self.slave
            .instance
            .do_step(t, h, true)
            .map(|_| ())
            .map_err(|status| {
                StepFailure::Diverged(format!(
                    "controller FMU {} (instance `{}`): fmi2DoStep at t = {t:.3} s returned {status:?}",
                    self.fmu.path.display(),
                    self.slave.name()
                ))
            })
    }
}
