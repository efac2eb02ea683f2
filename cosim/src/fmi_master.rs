//! The importer's side of FMI 2.0 that both FMU masters (the controller's, [`crate::fmu`], and
//! the plant's, [`crate::plant_fmu`]) share: the archive check before anything is looked up,
//! the variable lookup by name against a model's table, and one instance's start-up sequence
//! with every call's status turned into an error naming the FMU, the instance and the call.

use std::path::{Path, PathBuf};

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{Common, InstanceCS};
use fmi::fmi2::schema::{Causality as MdCausality, ScalarVariableElement};
use fmi::traits::FmiImport;
use fmi_export::{Causality, Kind};

/// A loaded (unpacked, checked) FMU with the value references `R` its master found by name,
/// shared by all workers: [`crate::fmu::ControllerFmu`], [`crate::plant_fmu::PlantFmu`].
pub struct LoadedFmu<R> {
    pub(crate) path: PathBuf,
    pub(crate) import: Fmi2Import,
    pub(crate) refs: R,
}

impl<R> std::fmt::Debug for LoadedFmu<R> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("LoadedFmu")
            .field("path", &self.path)
            .finish_non_exhaustive()
    }
}

/// Why an FMU archive does not hold the model a master expects ([`open_checked`]); each master
/// words it for its FMU.
#[derive(Debug)]
pub(crate) enum ArchiveProblem {
    /// No file at the path.
    Missing,
    /// Not a zip archive with a readable FMI 2.0 `modelDescription.xml`.
    Unreadable(fmi::Error),
    /// An FMI version other than 2.0 (its `fmiVersion`).
    WrongVersion(String),
    /// No Co-Simulation interface.
    NotCoSimulation,
    /// Another model, or another build of it.
    GuidMismatch {
        /// The archive's GUID.
        found: String,
        /// The GUID of the variable table this master was built with.
        expected: String,
    },
}

/// Opens the FMU at `path` and checks that it is the FMI 2.0 Co-Simulation model whose GUID is
/// `expected`: the checks both masters (controller and plant FMU) make before looking up a
/// single variable.
pub(crate) fn open_checked(path: &Path, expected: &str) -> Result<Fmi2Import, ArchiveProblem> {
    open_checked_any(path, &[expected])
}

/// As [`open_checked`], accepting any of the GUIDs `expected` (a table with several models).
pub(crate) fn open_checked_any(
    path: &Path,
    expected: &[&str],
) -> Result<Fmi2Import, ArchiveProblem> {
    if !path.is_file() {
        return Err(ArchiveProblem::Missing);
    }
    // Peek first: parsing an FMI 3 description as FMI 2 would fail with an obscure message.
    let peek = fmi::import::peek_descr_path(path).map_err(ArchiveProblem::Unreadable)?;
    if !peek.fmi_version.trim().starts_with("2.") {
        return Err(ArchiveProblem::WrongVersion(peek.fmi_version));
    }
    let import: Fmi2Import = fmi::import::from_path(path).map_err(ArchiveProblem::Unreadable)?;
    let md = import.model_description();
    if md.co_simulation.is_none() {
        return Err(ArchiveProblem::NotCoSimulation);
    }
    if !expected.contains(&md.guid.as_str()) {
        return Err(ArchiveProblem::GuidMismatch {
            found: md.guid.clone(),
            expected: expected.join(" or "),
        });
    }
    Ok(import)
}

/// The value reference of variable `name` in `import`'s model description, checked to have the
/// base type and causality of the table row that names it; else what is wrong with it.
pub(crate) fn find_variable(
    import: &Fmi2Import,
    name: &str,
    kind: Kind,
    causality: Causality,
) -> Result<u32, String> {
    let found = import
        .model_description()
        .model_variables
        .variables
        .iter()
        .find(|s| s.name == name)
        .ok_or_else(|| "is not in its modelDescription.xml".to_string())?;
    let found_kind = match found.elem {
        ScalarVariableElement::Real(_) => Some(Kind::Real),
        ScalarVariableElement::Integer(_) => Some(Kind::Integer),
        ScalarVariableElement::Boolean(_) => Some(Kind::Boolean),
        _ => None,
    };
    if found_kind != Some(kind) {
        return Err(format!("has type {:?}, expected {kind:?}", found.elem));
    }
    let causality = match causality {
        Causality::Parameter => MdCausality::Parameter,
        Causality::Input => MdCausality::Input,
        Causality::Output => MdCausality::Output,
    };
    if found.causality != causality {
        return Err(format!(
            "has causality {}, expected {causality}",
            found.causality
        ));
    }
    Ok(found.value_reference)
}

/// An FMI call that answered fmi2Error (or worse).
#[derive(Debug, thiserror::Error)]
#[error("{role} {} (instance `{instance}`): {function} returned {status:?} (see the FMU's log lines above)", path.display())]
pub struct FmiCallError {
    /// Which FMU it is, for the message ("controller FMU", "plant FMU").
    pub role: &'static str,
    /// The FMU.
    pub path: PathBuf,
    /// The instance name.
    pub instance: String,
    /// The FMI function.
    pub function: &'static str,
    /// What it returned.
    pub status: fmi::fmi2::Fmi2Error,
}

/// Parameter values by value reference and base type, as one `fmi2Set*` call each takes them.
#[derive(Debug, Default, Clone, PartialEq)]
pub(crate) struct StartValues {
    pub reals: (Vec<u32>, Vec<f64>),
    pub integers: (Vec<u32>, Vec<i32>),
    pub booleans: (Vec<u32>, Vec<i32>),
}

/// One FMU instance driven by a master.
pub(crate) struct Slave<'a> {
    role: &'static str,
    path: &'a Path,
    name: String,
    /// The imported instance.
    pub instance: InstanceCS,
    /// No episode has run on this instance yet (so no `fmi2Reset` is needed).
    fresh: bool,
}

impl<'a> Slave<'a> {
    /// A new Co-Simulation instance `name` of `import` (the `role` FMU at `path`).
    pub fn instantiate(
        import: &Fmi2Import,
        role: &'static str,
        path: &'a Path,
        name: &str,
    ) -> Result<Self, fmi::Error> {
        Ok(Slave {
            role,
            path,
            name: name.to_string(),
            instance: import.instantiate_cs(name, false, false)?,
            fresh: true,
        })
    }

    /// The instance name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// `r`, the result of FMI function `function`, with an error that names this instance.
    pub fn call<T>(
        &self,
        function: &'static str,
        r: Result<T, fmi::fmi2::Fmi2Error>,
    ) -> Result<T, FmiCallError> {
        r.map_err(|status| FmiCallError {
            role: self.role,
            path: self.path.to_path_buf(),
            instance: self.name.clone(),
            function,
            status,
        })
    }

    /// Starts an episode: back to the state after instantiation if an episode ran before (also
    /// out of fmi2Error after a failed step), then `fmi2SetupExperiment` at t = 0, `values`
    /// set before initialization (as FMI 2.0 requires for fixed parameters), and through
    /// initialization mode.
    pub fn start(&mut self, values: &StartValues) -> Result<(), FmiCallError> {
        if !self.fresh {
            let r = self.instance.reset();
            self.call("fmi2Reset", r)?;
        }
        self.fresh = false;
        let r = self.instance.setup_experiment(None, 0.0, None);
        self.call("fmi2SetupExperiment", r)?;
        let r = self.instance.set_real(&values.reals.0, &values.reals.1);
        self.call("fmi2SetReal", r)?;
        let r = self
            .instance
            .set_integer(&values.integers.0, &values.integers.1);
        self.call("fmi2SetInteger", r)?;
        let r = self
            .instance
            .set_boolean(&values.booleans.0, &values.booleans.1);
        self.call("fmi2SetBoolean", r)?;
        let r = self.instance.enter_initialization_mode();
        self.call("fmi2EnterInitializationMode", r)?;
        let r = self.instance.exit_initialization_mode();
        self.call("fmi2ExitInitializationMode", r)?;
        Ok(())
    }
}
