//! The plant FMU (`OncillaPlant.fmu`, or `OncillaMujoco.fmu`: the same table over MuJoCo) as
//! this master loads it (`--plant fmu`, `--plant-fmu PATH`): the archive is checked (FMI 2.0
//! CS, a GUID of the plant FMU crate's table this master was built with), every
//! variable of that crate's table is looked up **by name** in the FMU's own model description,
//! and one instance per worker is reused across episodes with `fmi2Reset`. Each episode sets
//! the parameters that make the FMU simulate exactly the in-process plant's episode
//! ([`plant_fmu_parameters`]), so both plants give the same history.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use controller::JointTargets;
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi_export::{Kind, Value};
use oncilla_plant::model::parameter_values;
use oncilla_plant::plant_api::{PlantParams, FLOW_VALUES};
use oncilla_plant::variables::Role;
use oncilla_plant::PlantModel;
use physics_ode::geometry::{Point, Vector};
use physics_ode::{Observation, PlantConfig, Status};

use crate::episode::CosimPlant;
use crate::fmi_master::{
    find_variable, open_checked_any, ArchiveProblem, FmiCallError, LoadedFmu, Slave, StartValues,
};
use crate::plant::episode_plant;
use crate::spec::EpisodeSpec;
use crate::world::World;

/// Where `make fmu` puts the packaged plant FMU, relative to the workspace root.
pub const DEFAULT_PLANT_FMU_PATH: &str = "target/fmu/OncillaPlant.fmu";

/// The plant FMU's parameters for the episode `spec` in `world` with plant settings `base`
/// (the master's [`super::CosimBackend::plant`]): the same world, start, seeds and sensors as
/// the in-process plant of [`super::CosimRunner`].
pub fn plant_fmu_parameters(
    base: &PlantConfig,
    world: &World,
    spec: &EpisodeSpec,
) -> anyhow::Result<Vec<(String, Value)>> {
    let (terrain, pc) = episode_plant(base, world, spec)?;
    Ok(parameter_values(&PlantParams::from_plant(&terrain, &pc)?))
}

/// Why the plant FMU cannot be used. Every message names the FMU file.
#[derive(Debug, thiserror::Error)]
pub enum PlantFmuError {
    /// No usable FMU at the path.
    #[error("plant FMU {}: {problem}; build it with `make fmu` (or give --plant-fmu PATH, or --plant native)", path.display())]
    Unusable {
        /// The path given.
        path: PathBuf,
        /// What is wrong.
        problem: String,
    },
    /// An FMI call failed.
    #[error(transparent)]
    Call(#[from] FmiCallError),
}

/// Value references of the variables the plant FMU's master uses, found by name.
#[derive(Debug, Default)]
pub struct References {
    targets: [u32; 12],
    sensors: [u32; 11],
    reals: Vec<(Role, u32)>,
    contacts: [u32; 4],
    codes: [u32; 2],
    parameters: HashMap<String, (Kind, u32)>,
}

/// A loaded (unpacked, checked) plant FMU, shared by all workers.
pub type PlantFmu = LoadedFmu<References>;

impl PlantFmu {
    /// Unpacks and checks the FMU at `path`.
    pub fn load(path: &Path) -> Result<Self, PlantFmuError> {
        let bad = |problem: String| PlantFmuError::Unusable {
            path: path.to_path_buf(),
            problem,
        };
        // OncillaPlant.fmu or OncillaMujoco.fmu: the one table over ODE or MuJoCo.
        let guids = oncilla_plant::model::table_guids();
        let import = open_checked_any(path, &[&guids[0], &guids[1]]).map_err(|problem| {
            bad(match problem {
                ArchiveProblem::Missing => "not found".into(),
                ArchiveProblem::Unreadable(e) => format!("not an FMI 2.0 FMU ({e})"),
                ArchiveProblem::WrongVersion(v) => format!("not an FMI 2.0 FMU (it is FMI {v})"),
                ArchiveProblem::NotCoSimulation => "has no Co-Simulation interface".into(),
                ArchiveProblem::GuidMismatch { found, expected } => format!(
                    "has GUID {found}, but this master was built with the plant FMU {expected} (another version)"
                ),
            })
        })?;
        let refs = references(&import).map_err(bad)?;
        Ok(LoadedFmu {
            path: path.to_path_buf(),
            import,
            refs,
        })
    }

    /// The FMU file.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Whether it is `OncillaMujoco.fmu` (the table's MuJoCo GUID), not the ODE plant FMU.
    pub fn is_mujoco(&self) -> bool {
        use fmi::traits::FmiImport;
        self.import.model_description().guid == oncilla_plant::model::table_guids()[1]
    }

    /// A new instance named `name` (one per worker thread).
    pub fn instantiate(&self, name: &str) -> Result<PlantFmuInstance<'_>, PlantFmuError> {
        let slave = Slave::instantiate(&self.import, ROLE, &self.path, name).map_err(|e| {
            PlantFmuError::Unusable {
                path: self.path.clone(),
                problem: format!("fmi2Instantiate of `{name}` failed ({e})"),
            }
        })?;
        Ok(PlantFmuInstance {
            fmu: self,
            slave,
            time: 0.0,
            camera: false,
            targets: [0.0; 12],
            flow: [0.0; FLOW_VALUES],
        })
    }
}

/// Finds every variable of the plant FMU crate's table in the model description by name.
fn references(import: &Fmi2Import) -> Result<References, String> {
    let mut refs = References::default();
    for v in PlantModel::with_params(PlantParams::default()).table() {
        let vr = find_variable(import, &v.name, v.kind(), v.causality)
            .map_err(|problem| format!("variable `{}` {problem}", v.name))?;
        match v.role {
            Role::Target(i) => refs.targets[i] = vr,
            Role::Sensor(i) => refs.sensors[i] = vr,
            Role::Contact(i) => refs.contacts[i] = vr,
            Role::Status => refs.codes[0] = vr,
            Role::FallReason => refs.codes[1] = vr,
            Role::Parameter => {
                refs.parameters.insert(v.name.clone(), (v.kind(), vr));
            }
            role => refs.reals.push((role, vr)),
        }
    }
    Ok(refs)
}

/// What the messages call this FMU.
const ROLE: &str = "plant FMU";

/// One instance of the plant FMU, driven by the co-simulation loop.
pub struct PlantFmuInstance<'a> {
    fmu: &'a PlantFmu,
    slave: Slave<'a>,
    time: f64,
    camera: bool,
    targets: [f64; 12],
    flow: [f64; FLOW_VALUES],
}

impl PlantFmuInstance<'_> {
    /// Starts an episode with `parameters` (by name): the robot standing at its start.
    pub fn start(&mut self, parameters: &[(String, Value)]) -> anyhow::Result<()> {
        self.time = 0.0;
        self.targets = [0.0; 12];
        let mut values = StartValues::default();
        for (name, value) in parameters {
            let &(_, vr) = self.fmu.refs.parameters.get(name).ok_or_else(|| {
                anyhow::anyhow!(
                    "plant FMU {}: no parameter `{name}`",
                    self.fmu.path.display()
                )
            })?;
            match *value {
                Value::Real(x) => (values.reals.0.push(vr), values.reals.1.push(x)),
                Value::Integer(i) => (values.integers.0.push(vr), values.integers.1.push(i)),
                Value::Boolean(b) => (
                    values.booleans.0.push(vr),
                    values.booleans.1.push(i32::from(b)),
                ),
            };
            if name == "camera.on" {
                self.camera = *value == Value::Boolean(true);
            }
        }
        self.slave.start(&values)?;
        Ok(())
    }
}

impl CosimPlant for PlantFmuInstance<'_> {
    /// The outputs after the last step (the FMU observes once per step, as the loop does).
    fn observe(&mut self) -> anyhow::Result<Observation> {
        let refs = &self.fmu.refs;
        let mut sensors = [0.0; 11];
        let r = self.slave.instance.get_real(&refs.sensors, &mut sensors);
        self.slave.call("fmi2GetReal", r)?;
        let vrs: Vec<u32> = refs.reals.iter().map(|&(_, vr)| vr).collect();
        let mut reals = vec![0.0; vrs.len()];
        let r = self.slave.instance.get_real(&vrs, &mut reals);
        self.slave.call("fmi2GetReal", r)?;
        let mut contacts = [0; 4];
        let r = self
            .slave
            .instance
            .get_boolean(&refs.contacts, &mut contacts);
        self.slave.call("fmi2GetBoolean", r)?;
        let mut codes = [0; 2];
        let r = self.slave.instance.get_integer(&refs.codes, &mut codes);
        self.slave.call("fmi2GetInteger", r)?;
        self.flow.copy_from_slice(&sensors[3..]);
        let gyro = Vector::new(sensors[0], sensors[1], sensors[2]);
        let mut o = Observation {
            time: f64::NAN,
            position: Point::origin(),
            velocity: Vector::zeros(),
            rpy: Vector::zeros(),
            gyro,
            // the FMU reports the gyro (with its noise) only
            angular_velocity: gyro,
            joints: Default::default(),
            targets: self.targets.into(),
            contacts: contacts.map(|c| c != 0),
            foot_forces: [0.0; 4],
            status: status_of(codes),
        };
        for (&(role, _), &x) in refs.reals.iter().zip(&reals) {
            match role {
                Role::Position(i) => o.position[i] = x,
                Role::Velocity(i) => o.velocity[i] = x,
                Role::Rpy(i) => o.rpy[i] = x,
                Role::Joint(i) => o.joints[i] = x,
                Role::Force(i) => o.foot_forces[i] = x,
                Role::PhysicsTime => o.time = x,
                _ => {}
            }
        }
        Ok(o)
    }

    fn flow(&self) -> Option<&[f64]> {
        self.camera.then_some(&self.flow[..])
    }

    fn set_targets(&mut self, targets: &JointTargets) {
        self.targets = *targets;
    }

    fn advance(&mut self, h: f64) -> anyhow::Result<()> {
        let r = (self.slave.instance).set_real(&self.fmu.refs.targets, &self.targets);
        self.slave.call("fmi2SetReal", r)?;
        let r = self.slave.instance.do_step(self.time, h, true);
        self.slave.call("fmi2DoStep", r)?;
        self.time += h;
        Ok(())
    }
}

/// The episode status from the FMU's `status` and `fall_reason` codes (reasons without their
/// measured values, which the FMU does not report).
fn status_of([status, reason]: [i32; 2]) -> Status {
    match status {
        0 => Status::Running,
        2 => Status::Finished,
        _ => Status::Fallen(oncilla_plant::plant_api::fall_reason_of(reason)),
    }
}
