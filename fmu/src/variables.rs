//! The controller FMU's variable table. Value references, `modelDescription.xml`, the getters
//! and setters of the C ABI, the saved states and the GUID all derive from [`variables`]; each
//! row reads and writes its value in the [`ControllerModel`] itself.
//!
//! The FMU's network has a fixed shape: the 27 inputs of [`InputSet::EVERY4`] (gyro x/y/z, the
//! (x, y) flow of the 4 image quadrants, the 4 foot contacts and 4 foot forces, then sin and cos
//! of the 4 hip phases, which the controller takes from its own CPG) and [`FMU_HIDDEN`] hidden
//! neurons. A configuration with fewer inputs or hidden neurons is embedded with zero weights,
//! which gives bit-identical feedback (a zero product adds exactly nothing to a sum, and a hidden
//! neuron with zero weights outputs exactly 0). The 19 sensor inputs are FMI inputs named like
//! the plant FMU's outputs (`gyro_x`, `flow[1].x`, `LF.contact`, `LF.force`), so a master wires
//! the two by name; the reflex baseline ([`controller::reflex`]) runs in the same slots when
//! `reflex.on` is set.

use crate::model::{ControllerModel, MODEL_IDENTIFIER};
use controller::cpg::{FEEDBACK_LEN, FEEDBACK_NAMES, FEEDBACK_PER_LEG};
use controller::{
    joint_targets, ControllerConfig, Gains, GaitPattern, InputGroup, InputNormalization, InputSet,
    Leg, NetworkConfig, ReflexGains,
};
use fmi_export::variable::{guid_of, structure_fingerprint};
use fmi_export::{field, Access};
pub use fmi_export::{Causality, Kind};
use thiserror::Error;

/// Hidden neurons of the FMU's network (the paper's 12).
pub const FMU_HIDDEN: usize = 12;
/// Sensor inputs of the FMU: gyro 3 + flow 2 x 4 quadrants + 4 contacts + 4 foot forces (the
/// sensor values of [`InputSet::EVERY4`]; its 8 phase inputs come from the CPG).
pub const FMU_INPUTS: usize = 19;
/// Inputs of the FMU's network: the sensors and the phases of [`InputSet::EVERY4`].
pub const FMU_NETWORK_INPUTS: usize = 27;
/// Image parts of the flow inputs.
pub const FMU_FLOW_PARTS: usize = 4;

/// One row of the controller's table.
pub type Variable = fmi_export::Variable<ControllerModel>;

/// What a variable means to a master that looks variables up by role (the orchestrator).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Slot {
    /// Joint target `i` (leg-major, hip/knee/abduction).
    Target(usize),
    /// Hip phase of leg `i`.
    Phase(usize),
    /// Sensor input `i` of the [`FMU_INPUTS`] (a Boolean for the contacts).
    Input(usize),
    /// The feedback on/off switch.
    FeedbackSwitch,
    /// Real parameter `i`, in the order of [`ParamValues::reals`].
    RealParam(usize),
    /// The gait pattern.
    Pattern,
    /// Whether the gyro inputs feed the network.
    UseGyro,
    /// Whether the flow inputs feed the network.
    UseFlow,
    /// Whether the contact and force inputs feed the network.
    UseContacts,
    /// Whether the CPG's phases feed the network.
    UsePhase,
    /// Whether the reflexes replace the network.
    UseReflex,
}

/// Units used by the variables, with their SI base-unit exponents (for `UnitDefinitions`).
pub const UNITS: [(&str, &[(&str, i32)]); 6] = [
    ("N", &[("kg", 1), ("m", 1), ("s", -2)]),
    ("rad", &[("rad", 1)]),
    ("rad/s", &[("rad", 1), ("s", -1)]),
    ("Hz", &[("s", -1)]),
    ("1/s", &[("s", -1)]),
    ("s", &[("s", 1)]),
];

/// Names of the [`FMU_INPUTS`] sensor inputs, as FMI variable names.
pub fn input_names() -> Vec<String> {
    InputSet::EVERY4.sensor_names()
}

/// The input gates: which of the FMU network's input groups feed it (`nn.use_*`), and whether
/// the reflexes replace the network (`reflex.on`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Gates {
    /// `nn.use_gyro`.
    pub gyro: bool,
    /// `nn.use_flow`.
    pub flow: bool,
    /// `nn.use_contacts`.
    pub contacts: bool,
    /// `nn.use_phase`.
    pub phase: bool,
    /// `reflex.on`.
    pub reflex: bool,
}

impl Gates {
    /// Whether `group` of the FMU's network inputs is switched on.
    pub fn admits(&self, group: InputGroup) -> bool {
        match group {
            InputGroup::Gyro => self.gyro,
            InputGroup::Flow(_) => self.flow,
            InputGroup::Contacts => self.contacts,
            InputGroup::Phase => self.phase,
        }
    }

    /// Whether any feedback can act: the reflexes, or a network with an input switched on.
    pub fn any(&self) -> bool {
        self.reflex || self.gyro || self.flow || self.contacts || self.phase
    }
}

/// The FMU's parameter values, in the table's terms: what `fmi2SetReal`/`Integer`/`Boolean`
/// set before initialization to run a configuration.
#[derive(Debug, Clone, PartialEq)]
pub struct ParamValues {
    /// Real parameters in table order ([`Slot::RealParam`]).
    pub reals: Vec<f64>,
    /// Gait pattern index into [`PATTERNS`].
    pub pattern: i32,
    /// The input gates and the reflex switch.
    pub gates: Gates,
}

/// Gait patterns by their FMI integer code.
pub const PATTERNS: [GaitPattern; 5] = [
    GaitPattern::Trot,
    GaitPattern::Pace,
    GaitPattern::Bound,
    GaitPattern::Walk,
    GaitPattern::Pronk,
];

/// The FMI code of a pattern.
pub fn pattern_code(p: GaitPattern) -> i32 {
    PATTERNS
        .iter()
        .position(|q| *q == p)
        .expect("every pattern has a code") as i32
}

/// A configuration the FMU cannot hold.
#[derive(Debug, Error, PartialEq)]
pub enum EmbedError {
    /// More hidden neurons than the FMU has.
    #[error("the configuration has {0} hidden neurons; this FMU's network has at most {FMU_HIDDEN} (use the native controller for larger networks)")]
    TooManyHidden(usize),
    /// A flow part count other than 0 or 4.
    #[error("the configuration uses {0} flow parts; this FMU's inputs are the 4 image quadrants (flow_parts 0 or 4)")]
    FlowParts(usize),
    /// The configuration itself is invalid.
    #[error(transparent)]
    Config(#[from] controller::ConfigError),
}

/// A configuration embedded into the FMU's fixed network shape, with its gates.
#[derive(Debug, Clone, PartialEq)]
pub struct Embedded {
    /// The configuration with the FMU's network shape ([`InputSet::EVERY4`], [`FMU_HIDDEN`]);
    /// never with reflexes (they are in `reflex`).
    pub cfg: ControllerConfig,
    /// The reflex gains (zeros when the configuration has none).
    pub reflex: ReflexGains,
    /// Which input groups the configuration uses, and whether it is the reflexes.
    pub gates: Gates,
}

/// Embed any supported configuration into the FMU's fixed network shape, with the gates of
/// the input groups it uses.
pub fn embed(cfg: &ControllerConfig) -> Result<Embedded, EmbedError> {
    cfg.validate()?;
    let inputs = cfg.network.inputs;
    if inputs.flow_parts != 0 && inputs.flow_parts != FMU_FLOW_PARTS {
        return Err(EmbedError::FlowParts(inputs.flow_parts));
    }
    if cfg.network.hidden > FMU_HIDDEN {
        return Err(EmbedError::TooManyHidden(cfg.network.hidden));
    }
    let full_inputs = InputSet::EVERY4;
    let mut full = vec![0.0; FMU_NETWORK_INPUTS * FMU_HIDDEN + FEEDBACK_LEN * FMU_HIDDEN];
    if cfg.reflex.is_none() {
        let n_in = inputs.len();
        let hidden = cfg.network.hidden;
        let weights = cfg.effective_weights();
        let (w1, w2) = weights.split_at(n_in * hidden);
        let column = fmu_columns(inputs);
        for h in 0..hidden {
            for (i, &c) in column.iter().enumerate() {
                full[h * FMU_NETWORK_INPUTS + c] = w1[h * n_in + i];
            }
        }
        let off = FMU_NETWORK_INPUTS * FMU_HIDDEN;
        for o in 0..FEEDBACK_LEN {
            for h in 0..hidden {
                full[off + o * FMU_HIDDEN + h] = w2[o * hidden + h];
            }
        }
    }
    let gates = Gates {
        gyro: inputs.gyro,
        flow: inputs.flow_parts == FMU_FLOW_PARTS,
        contacts: inputs.contacts,
        phase: inputs.phase,
        reflex: cfg.reflex.is_some(),
    };
    let embedded = ControllerConfig {
        network: NetworkConfig {
            inputs: full_inputs,
            hidden: FMU_HIDDEN,
            ..cfg.network
        },
        weights: full,
        input_normalization: embed_normalization(cfg),
        reflex: None,
        ..cfg.clone()
    };
    Ok(Embedded {
        cfg: embedded,
        reflex: cfg.reflex.unwrap_or_default(),
        gates,
    })
}

/// The normalization of `cfg` in the FMU's input slots, always expanded (so that the table's
/// rows have values to reach): an input the configuration does not read keeps offset 0 and
/// scale 1.
fn embed_normalization(cfg: &ControllerConfig) -> InputNormalization {
    let (mut offset, mut scale) = InputNormalization::default().expanded(FMU_NETWORK_INPUTS);
    if cfg.reflex.is_none() {
        let inputs = cfg.network.inputs;
        let (small_offset, small_scale) = cfg.input_normalization.expanded(inputs.len());
        for (i, c) in fmu_columns(inputs).into_iter().enumerate() {
            offset[c] = small_offset[i];
            scale[c] = small_scale[i];
        }
    }
    InputNormalization { offset, scale }
}

/// Input `i` of a network reading `inputs` is input `fmu_columns(inputs)[i]` of the FMU's
/// network ([`InputSet::EVERY4`]), group by group.
fn fmu_columns(inputs: InputSet) -> Vec<usize> {
    inputs
        .groups()
        .flat_map(|group| {
            let at = InputSet::EVERY4
                .group_range(group)
                .expect("the FMU's network has every group")
                .start;
            at..at + group.len()
        })
        .collect()
}

impl ParamValues {
    /// The parameter values of a configuration (embedded into the FMU's shape), read through
    /// the table.
    pub fn from_config(cfg: &ControllerConfig) -> Result<Self, EmbedError> {
        let model = ControllerModel::from_config(cfg)?;
        let mut values = ParamValues {
            reals: Vec::new(),
            pattern: 0,
            gates: Gates::default(),
        };
        let g = &mut values.gates;
        for v in model.table() {
            match (v.role, v.get(&model)) {
                (Slot::RealParam(_), fmi_export::Value::Real(x)) => values.reals.push(x),
                (Slot::Pattern, fmi_export::Value::Integer(p)) => values.pattern = p,
                (Slot::UseGyro, fmi_export::Value::Boolean(b)) => g.gyro = b,
                (Slot::UseFlow, fmi_export::Value::Boolean(b)) => g.flow = b,
                (Slot::UseContacts, fmi_export::Value::Boolean(b)) => g.contacts = b,
                (Slot::UsePhase, fmi_export::Value::Boolean(b)) => g.phase = b,
                (Slot::UseReflex, fmi_export::Value::Boolean(b)) => g.reflex = b,
                _ => {}
            }
        }
        Ok(values)
    }
}

/// The variable table for an FMU whose start values are those of `cfg`.
pub fn variables(cfg: &ControllerConfig) -> Result<Vec<Variable>, EmbedError> {
    Ok(ControllerModel::from_config(cfg)?.table())
}

/// The GUID of a table, `{8-4-4-4-12}` hex from its structure (names, references, types,
/// causalities), not its start values: an FMU repackaged with learned parameters keeps its
/// binary's GUID.
pub fn guid(vars: &[Variable]) -> String {
    guid_of(structure_fingerprint(MODEL_IDENTIFIER, vars))
}

/// A table under construction; value references are row positions.
struct Table {
    rows: Vec<Variable>,
    /// Real parameters so far (the next one's [`Slot::RealParam`]).
    reals: usize,
}

/// The accessors of the controller model.
type A = Access<ControllerModel>;

/// What a row is: name, unit, description.
type Described = (String, Option<&'static str>, String);

/// A real parameter with one value: name, unit, description, accessors.
type Scalar = (&'static str, Option<&'static str>, &'static str, A);

impl Table {
    /// A row of `causality` reached through `access` at `index`.
    fn push(&mut self, causality: Causality, what: Described, reach: (A, usize, Slot)) {
        self.rows.push(Variable::new(causality, what, reach));
    }

    /// The next real parameter (its [`Slot::RealParam`] counts them).
    fn real_param(&mut self, what: Described, access: A, index: usize) {
        let k = self.reals;
        self.reals += 1;
        self.push(
            Causality::Parameter,
            what,
            (access, index, Slot::RealParam(k)),
        );
    }

    /// One real parameter per row of `rows`.
    fn scalars(&mut self, rows: &[Scalar]) {
        for &(name, unit, description, access) in rows {
            self.real_param((name.into(), unit, description.into()), access, 0);
        }
    }
}

/// The rows: outputs, inputs, discrete parameters, then the real parameters.
pub(crate) fn table() -> Vec<Variable> {
    let mut t = Table {
        rows: Vec::new(),
        reals: 0,
    };
    outputs(&mut t);
    inputs(&mut t);
    discrete_parameters(&mut t);
    gait_parameters(&mut t);
    gain_parameters(&mut t);
    sensor_parameters(&mut t);
    reflex_parameters(&mut t);
    weight_parameters(&mut t);
    // Last, so that the value references of every earlier row are those of FMUs built before
    // the normalization existed.
    normalization_parameters(&mut t);
    t.rows
}

fn outputs(t: &mut Table) {
    let target = A::Real {
        get: |m, i| m.outputs.targets[i],
        set: None,
    };
    for (i, name, unit, what) in joint_targets() {
        t.push(
            Causality::Output,
            (name, unit, what),
            (target, i, Slot::Target(i)),
        );
    }
    let phase = A::Real {
        get: |m, i| m.outputs.phases[i],
        set: None,
    };
    for leg in Leg::ALL {
        let i = leg.index();
        let what = format!("hip oscillator phase of {} in [0, 2 pi)", leg.name());
        let name = format!("{}.phase", leg.name());
        t.push(
            Causality::Output,
            (name, Some("rad"), what),
            (phase, i, Slot::Phase(i)),
        );
    }
}

fn inputs(t: &mut Table) {
    let real = A::Real {
        get: |m, i| m.inputs[i],
        set: Some(|m, i, v| m.inputs[i] = v),
    };
    // A contact is held as 0 or 1 among the sensor values the controller reads.
    let boolean = A::Boolean {
        get: |m, i| m.inputs[i] > 0.5,
        set: Some(|m, i, v| m.inputs[i] = f64::from(u8::from(v))),
    };
    let mut i = 0;
    for group in InputSet::EVERY4.groups().filter(|g| g.is_sensor()) {
        for (k, name) in group.names().into_iter().enumerate() {
            let (access, unit, description) = describe_input(group, k, real, boolean);
            t.push(
                Causality::Input,
                (name, unit, description),
                (access, i, Slot::Input(i)),
            );
            i += 1;
        }
    }
    let switch = A::Boolean {
        get: |m, _| m.feedback_on,
        set: Some(|m, _, v| m.feedback_on = v),
    };
    let what = "sensory feedback switch: false runs the open-loop CPG";
    let name = "feedback_on".to_string();
    t.push(
        Causality::Input,
        (name, None, what.into()),
        (switch, 0, Slot::FeedbackSwitch),
    );
}

/// Access, unit and description of input `k` of a sensor group.
fn describe_input(
    group: InputGroup,
    k: usize,
    real: A,
    boolean: A,
) -> (A, Option<&'static str>, String) {
    match group {
        InputGroup::Gyro => (
            real,
            Some("rad/s"),
            format!(
                "body-frame angular rate about the trunk's {} axis (x forward, y left, z up)",
                ["x", "y", "z"][k]
            ),
        ),
        InputGroup::Flow(_) => {
            let axis = [
                "horizontal (image x, to the right)",
                "vertical (image y, downward)",
            ][k % 2];
            (real, None, format!("mean optical flow of image quadrant {} (1 top-left, 2 top-right, 3 bottom-left, 4 bottom-right), {axis}, pixels per frame", k / 2 + 1))
        }
        InputGroup::Contacts if k < 4 => (
            boolean,
            None,
            format!("{} foot touches the ground", Leg::ALL[k].name()),
        ),
        InputGroup::Contacts => (
            real,
            Some("N"),
            format!(
                "{} foot vertical ground reaction (the network sees it divided by nn.body_weight)",
                Leg::ALL[k - 4].name()
            ),
        ),
        InputGroup::Phase => unreachable!("the phases are not inputs"),
    }
}

fn discrete_parameters(t: &mut Table) {
    let pattern = A::Integer {
        get: |m, _| pattern_code(m.params.cfg.gait.pattern),
        set: Some(|m, _, v| m.params.cfg.gait.pattern = PATTERNS[v as usize]),
        range: Some((0, PATTERNS.len() as i32 - 1)),
    };
    // The pattern, then the gates: a table rather than logic, one row per input group and the
    // reflex switch.
    #[rustfmt::skip]
    let rows: [(&str, &str, A, Slot); 6] = [
        ("gait.pattern", "inter-limb pattern: 0 trot, 1 pace, 2 bound, 3 walk, 4 pronk", pattern, Slot::Pattern),
        ("nn.use_gyro", "the gyro inputs feed the network", field!(Boolean, params.gates.gyro), Slot::UseGyro),
        ("nn.use_flow", "the optical flow inputs feed the network", field!(Boolean, params.gates.flow), Slot::UseFlow),
        ("nn.use_contacts", "the foot contact and foot force inputs feed the network", field!(Boolean, params.gates.contacts), Slot::UseContacts),
        ("nn.use_phase", "the CPG's hip phases (sin, cos of each) feed the network", field!(Boolean, params.gates.phase), Slot::UsePhase),
        ("reflex.on", "the hand-designed reflexes (reflex.*; gyro and contact inputs) replace the network", field!(Boolean, params.gates.reflex), Slot::UseReflex),
    ];
    for (name, description, access, slot) in rows {
        let what = (name.to_string(), None, description.to_string());
        t.push(Causality::Parameter, what, (access, 0, slot));
    }
}

fn sensor_parameters(t: &mut Table) {
    #[rustfmt::skip]
    let rows: [Scalar; 1] = [
        ("nn.body_weight", Some("N"), "the robot's weight: the foot forces reach the network divided by it", field!(Real, params.cfg.network.body_weight_n)),
    ];
    t.scalars(&rows);
}

fn reflex_parameters(t: &mut Table) {
    let access = A::Real {
        get: |m, k| m.params.reflex.to_array()[k],
        set: Some(|m, k, v| {
            let mut a = m.params.reflex.to_array();
            a[k] = v;
            m.params.reflex = ReflexGains::from_array(a);
        }),
    };
    for (k, (name, description)) in ReflexGains::NAMES
        .iter()
        .zip(ReflexGains::DESCRIPTIONS)
        .enumerate()
    {
        t.real_param(
            (format!("reflex.{name}"), None, description.into()),
            access,
            k,
        );
    }
}

/// The gait's rows (one per parameter, a table rather than logic: its length is its rows').
fn gait_parameters(t: &mut Table) {
    #[rustfmt::skip]
    let scalars: [Scalar; 5] = [
        ("gait.frequency_hz", Some("Hz"), "oscillation frequency (Eq. 2: omega = 2 pi f)", field!(Real, params.cfg.gait.frequency_hz)),
        ("gait.duty", None, "virtual duty factor d of the phase filter (Eq. 3), fraction of the cycle in stance", field!(Real, params.cfg.gait.duty)),
        ("gait.hip_amplitude", Some("rad"), "hip amplitude, mu_h = amplitude^2 (Eq. 1)", field!(Real, params.cfg.gait.hip_amplitude)),
        ("gait.knee_stance_amplitude", None, "knee stance peak amplitude (unitless flexion), mu_k1 = amplitude^2 (Eq. 4)", field!(Real, params.cfg.gait.knee_stance_amplitude)),
        ("gait.knee_swing_amplitude", None, "knee swing peak amplitude (unitless flexion), mu_k2 = amplitude^2 (Eq. 5)", field!(Real, params.cfg.gait.knee_swing_amplitude)),
    ];
    t.scalars(&scalars);
    // One row per leg each: name, unit, description of the leg's, accessors.
    type PerLeg = (&'static str, Option<&'static str>, fn(&str) -> String, A);
    #[rustfmt::skip]
    let offsets: [PerLeg; 2] = [
        ("gait.hip_offset", Some("rad"), |leg| format!("hip offset o_h of {leg} (positive = protraction)"), field!(Real, params.cfg.gait.hip_offset[])),
        ("gait.knee_offset", None, |leg| format!("knee offset o_k of {leg} (unitless flexion)"), field!(Real, params.cfg.gait.knee_offset[])),
    ];
    for (name, unit, describe, access) in offsets {
        for leg in Leg::ALL {
            let i = leg.index();
            t.real_param(
                (format!("{name}[{}]", i + 1), unit, describe(leg.name())),
                access,
                i,
            );
        }
    }
    #[rustfmt::skip]
    let last: [Scalar; 1] = [
        ("gait.psi_hk", Some("rad"), "phase shift between hip and knee: phi_k = phi_L + psi_hk", field!(Real, params.cfg.gait.psi_hk)),
    ];
    t.scalars(&last);
}

fn gain_parameters(t: &mut Table) {
    let gain_units = [None, Some("rad/s"), None, Some("rad/s"), Some("1/s"), None];
    let gain_descriptions = [
        "convergence gain gamma of the oscillator radii (Eq. 1, 11)",
        "phase coupling strength w_ij between hips (Eq. 10, 12)",
        "scale kappa_r of the radius feedback (Eq. 11, 14, 15, 17)",
        "scale kappa_phi of the phase feedback (Eq. 12)",
        "scale kappa_o of the offset feedback (Eq. 13, 16, 18)",
        "slope lambda of the neuron sigmoid 2/(1+exp(-lambda x))-1",
    ];
    let access = A::Real {
        get: |m, k| m.params.cfg.gains.to_array()[k],
        set: Some(|m, k, v| {
            let mut a = m.params.cfg.gains.to_array();
            a[k] = v;
            m.params.cfg.gains = Gains::from_array(a);
        }),
    };
    for k in 0..Gains::NAMES.len() {
        let what = (
            format!("gains.{}", Gains::NAMES[k]),
            gain_units[k],
            gain_descriptions[k].into(),
        );
        t.real_param(what, access, k);
    }
}

fn weight_parameters(t: &mut Table) {
    let access: A = field!(Real, params.cfg.weights[]);
    let inputs = InputSet::EVERY4.names();
    for h in 0..FMU_HIDDEN {
        for (i, input) in inputs.iter().enumerate() {
            let name = format!("nn.W1[{},{}]", h + 1, i + 1);
            let what = format!("weight from input {input} to hidden neuron {}", h + 1);
            t.real_param((name, None, what), access, h * FMU_NETWORK_INPUTS + i);
        }
    }
    let w2 = FMU_NETWORK_INPUTS * FMU_HIDDEN;
    for o in 0..FEEDBACK_LEN {
        let leg = Leg::ALL[o / FEEDBACK_PER_LEG].name();
        let what = FEEDBACK_NAMES[o % FEEDBACK_PER_LEG];
        for h in 0..FMU_HIDDEN {
            let name = format!("nn.W2[{},{}]", o + 1, h + 1);
            let description = format!(
                "weight from hidden neuron {} to feedback {leg}.{what}",
                h + 1
            );
            t.real_param((name, None, description), access, w2 + o * FMU_HIDDEN + h);
        }
    }
}

/// One offset and one scale per network input: the network reads `(x - offset) / scale`.
fn normalization_parameters(t: &mut Table) {
    let inputs = InputSet::EVERY4.names();
    let offset: A = field!(Real, params.cfg.input_normalization.offset[]);
    let scale: A = field!(Real, params.cfg.input_normalization.scale[]);
    for (i, input) in inputs.iter().enumerate() {
        let what =
            format!("subtracted from input {input} (in its units) before the network reads it");
        t.real_param(
            (format!("nn.input_offset[{}]", i + 1), None, what),
            offset,
            i,
        );
    }
    for (i, input) in inputs.iter().enumerate() {
        let what = format!(
            "input {input}, less its offset, is divided by this before the network reads it (> 0)"
        );
        t.real_param((format!("nn.input_scale[{}]", i + 1), None, what), scale, i);
    }
}
