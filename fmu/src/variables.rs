//! The one table of FMI variables. Value references, `modelDescription.xml`, the getters and
//! setters of the C ABI and the parameter file all derive from [`variables`].
//!
//! The FMU's network has a fixed shape: 11 inputs (gyro x/y/z, then the (x, y) flow of the 4 image
//! quadrants) and [`FMU_HIDDEN`] hidden neurons. A configuration with fewer inputs or hidden
//! neurons is embedded with zero weights, which gives bit-identical feedback (a zero product adds
//! exactly nothing to a sum, and a hidden neuron with zero weights outputs exactly 0).

use controller::cpg::{FEEDBACK_LEN, FEEDBACK_NAMES, FEEDBACK_PER_LEG};
use controller::{ControllerConfig, Gains, GaitPattern, InputSet, Leg, NetworkConfig};
use thiserror::Error;

/// Hidden neurons of the FMU's network (the paper's 12).
pub const FMU_HIDDEN: usize = 12;
/// Inputs of the FMU's network: gyro 3 + flow 2 x 4 quadrants.
pub const FMU_INPUTS: usize = 11;
/// Image parts of the flow inputs.
pub const FMU_FLOW_PARTS: usize = 4;

/// FMI base type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// `fmi2Real`.
    Real,
    /// `fmi2Integer`.
    Integer,
    /// `fmi2Boolean`.
    Boolean,
}

/// FMI causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// Set before initialization, fixed afterwards.
    Parameter,
    /// Set by the master at every communication point.
    Input,
    /// Computed by the FMU.
    Output,
}

/// Where a variable's value lives in the model.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Slot {
    /// Joint target `i` (leg-major, hip/knee/abduction).
    Target(usize),
    /// Hip phase of leg `i`.
    Phase(usize),
    /// Network input `i` of the 11.
    Input(usize),
    /// The feedback on/off switch.
    FeedbackSwitch,
    /// Real parameter `i` of [`ParamValues::reals`].
    RealParam(usize),
    /// The gait pattern.
    Pattern,
    /// Whether the gyro inputs feed the network.
    UseGyro,
    /// Whether the flow inputs feed the network.
    UseFlow,
}

/// Start value of a variable.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Start {
    /// Real start.
    Real(f64),
    /// Integer start.
    Integer(i32),
    /// Boolean start.
    Boolean(bool),
}

/// One FMI scalar variable.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    /// Structured name.
    pub name: String,
    /// Value reference (unique over all variables).
    pub vr: u32,
    /// Base type.
    pub kind: Kind,
    /// Causality.
    pub causality: Causality,
    /// Unit (declared in the model description's unit definitions), if any.
    pub unit: Option<&'static str>,
    /// What it is.
    pub description: String,
    /// Start value (inputs and parameters); outputs have none (`initial="calculated"`).
    pub start: Option<Start>,
    /// Integer bounds, for the gait pattern.
    pub int_range: Option<(i32, i32)>,
    /// Where the value lives.
    pub slot: Slot,
}

/// Units used by the variables, with their SI base-unit exponents (for `UnitDefinitions`).
pub const UNITS: [(&str, &[(&str, i32)]); 5] = [
    ("rad", &[("rad", 1)]),
    ("rad/s", &[("rad", 1), ("s", -1)]),
    ("Hz", &[("s", -1)]),
    ("1/s", &[("s", -1)]),
    ("s", &[("s", 1)]),
];

/// Names of the 11 network inputs, as FMI variable names.
pub fn input_names() -> Vec<String> {
    InputSet::BOTH4.names()
}

/// The FMU's parameter values: everything `fmi2SetReal`/`Integer`/`Boolean` can set before
/// initialization.
#[derive(Debug, Clone, PartialEq)]
pub struct ParamValues {
    /// Real parameters in table order (see [`real_param_rows`]).
    pub reals: Vec<f64>,
    /// Gait pattern index into [`PATTERNS`].
    pub pattern: i32,
    /// Gyro inputs feed the network.
    pub use_gyro: bool,
    /// Flow inputs feed the network.
    pub use_flow: bool,
}

/// Gait patterns by their FMI integer code.
pub const PATTERNS: [GaitPattern; 5] = [
    GaitPattern::Trot,
    GaitPattern::Pace,
    GaitPattern::Bound,
    GaitPattern::Walk,
    GaitPattern::Pronk,
];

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

/// One real parameter row: name, unit, description, value.
pub struct RealParamRow {
    /// Structured name.
    pub name: String,
    /// Unit.
    pub unit: Option<&'static str>,
    /// Description.
    pub description: String,
    /// Value.
    pub value: f64,
}

/// The real parameters of an FMU-shaped configuration (inputs [`InputSet::BOTH4`], hidden
/// [`FMU_HIDDEN`]), in table order: gait, gains, `W1`, `W2`. [`config_from_params`] reads them
/// back in the same order.
pub fn real_param_rows(cfg: &ControllerConfig) -> Vec<RealParamRow> {
    let g = &cfg.gait;
    let mut rows = Vec::new();
    let mut push = |name: String, unit: Option<&'static str>, description: String, value: f64| {
        rows.push(RealParamRow {
            name,
            unit,
            description,
            value,
        })
    };
    push(
        "gait.frequency_hz".into(),
        Some("Hz"),
        "oscillation frequency (Eq. 2: omega = 2 pi f)".into(),
        g.frequency_hz,
    );
    push(
        "gait.duty".into(),
        None,
        "virtual duty factor d of the phase filter (Eq. 3), fraction of the cycle in stance".into(),
        g.duty,
    );
    push(
        "gait.hip_amplitude".into(),
        Some("rad"),
        "hip amplitude, mu_h = amplitude^2 (Eq. 1)".into(),
        g.hip_amplitude,
    );
    push(
        "gait.knee_stance_amplitude".into(),
        None,
        "knee stance peak amplitude (unitless flexion), mu_k1 = amplitude^2 (Eq. 4)".into(),
        g.knee_stance_amplitude,
    );
    push(
        "gait.knee_swing_amplitude".into(),
        None,
        "knee swing peak amplitude (unitless flexion), mu_k2 = amplitude^2 (Eq. 5)".into(),
        g.knee_swing_amplitude,
    );
    for leg in Leg::ALL {
        push(
            format!("gait.hip_offset[{}]", leg.index() + 1),
            Some("rad"),
            format!("hip offset o_h of {} (positive = protraction)", leg.name()),
            g.hip_offset[leg.index()],
        );
    }
    for leg in Leg::ALL {
        push(
            format!("gait.knee_offset[{}]", leg.index() + 1),
            None,
            format!("knee offset o_k of {} (unitless flexion)", leg.name()),
            g.knee_offset[leg.index()],
        );
    }
    push(
        "gait.psi_hk".into(),
        Some("rad"),
        "phase shift between hip and knee: phi_k = phi_L + psi_hk".into(),
        g.psi_hk,
    );
    let gain_units = [None, Some("rad/s"), None, Some("rad/s"), Some("1/s"), None];
    let gain_descriptions = [
        "convergence gain gamma of the oscillator radii (Eq. 1, 11)",
        "phase coupling strength w_ij between hips (Eq. 10, 12)",
        "scale kappa_r of the radius feedback (Eq. 11, 14, 15, 17)",
        "scale kappa_phi of the phase feedback (Eq. 12)",
        "scale kappa_o of the offset feedback (Eq. 13, 16, 18)",
        "slope lambda of the neuron sigmoid 2/(1+exp(-lambda x))-1",
    ];
    for (k, v) in cfg.gains.to_array().into_iter().enumerate() {
        push(
            format!("gains.{}", Gains::NAMES[k]),
            gain_units[k],
            gain_descriptions[k].into(),
            v,
        );
    }
    let inputs = input_names();
    let weights = cfg.effective_weights();
    let (w1, w2) = weights.split_at(FMU_INPUTS * FMU_HIDDEN);
    for h in 0..FMU_HIDDEN {
        for (i, input) in inputs.iter().enumerate() {
            push(
                format!("nn.W1[{},{}]", h + 1, i + 1),
                None,
                format!("weight from input {input} to hidden neuron {}", h + 1),
                w1[h * FMU_INPUTS + i],
            );
        }
    }
    for o in 0..FEEDBACK_LEN {
        let leg = Leg::ALL[o / FEEDBACK_PER_LEG].name();
        let what = FEEDBACK_NAMES[o % FEEDBACK_PER_LEG];
        for h in 0..FMU_HIDDEN {
            push(
                format!("nn.W2[{},{}]", o + 1, h + 1),
                None,
                format!(
                    "weight from hidden neuron {} to feedback {leg}.{what}",
                    h + 1
                ),
                w2[o * FMU_HIDDEN + h],
            );
        }
    }
    rows
}

/// Embed any supported configuration into the FMU's fixed network shape.
pub fn embed(cfg: &ControllerConfig) -> Result<(ControllerConfig, bool, bool), EmbedError> {
    cfg.validate()?;
    let inputs = cfg.network.inputs;
    if inputs.flow_parts != 0 && inputs.flow_parts != FMU_FLOW_PARTS {
        return Err(EmbedError::FlowParts(inputs.flow_parts));
    }
    if cfg.network.hidden > FMU_HIDDEN {
        return Err(EmbedError::TooManyHidden(cfg.network.hidden));
    }
    let n_in = inputs.len();
    let hidden = cfg.network.hidden;
    let weights = cfg.effective_weights();
    let (w1, w2) = weights.split_at(n_in * hidden);
    // input column of the small network -> column of the FMU network
    let column = |i: usize| if inputs.gyro { i } else { i + 3 };
    let mut full = vec![0.0; FMU_INPUTS * FMU_HIDDEN + FEEDBACK_LEN * FMU_HIDDEN];
    for h in 0..hidden {
        for i in 0..n_in {
            full[h * FMU_INPUTS + column(i)] = w1[h * n_in + i];
        }
    }
    let off = FMU_INPUTS * FMU_HIDDEN;
    for o in 0..FEEDBACK_LEN {
        for h in 0..hidden {
            full[off + o * FMU_HIDDEN + h] = w2[o * hidden + h];
        }
    }
    let embedded = ControllerConfig {
        network: NetworkConfig {
            inputs: InputSet::BOTH4,
            hidden: FMU_HIDDEN,
        },
        weights: full,
        ..cfg.clone()
    };
    Ok((embedded, inputs.gyro, inputs.flow_parts == FMU_FLOW_PARTS))
}

impl ParamValues {
    /// The parameter values of a configuration (embedded into the FMU's shape).
    pub fn from_config(cfg: &ControllerConfig) -> Result<Self, EmbedError> {
        let (embedded, use_gyro, use_flow) = embed(cfg)?;
        let pattern = PATTERNS
            .iter()
            .position(|p| *p == embedded.gait.pattern)
            .expect("every pattern has a code") as i32;
        Ok(ParamValues {
            reals: real_param_rows(&embedded)
                .into_iter()
                .map(|r| r.value)
                .collect(),
            pattern,
            use_gyro,
            use_flow,
        })
    }

    /// The controller configuration these values describe (FMU shape: 11 inputs, 12 hidden).
    /// Inputs switched off by `use_gyro`/`use_flow` are fed as zeros by the instance.
    pub fn to_config(&self) -> Result<ControllerConfig, String> {
        let r = &self.reals;
        let pattern = usize::try_from(self.pattern)
            .ok()
            .and_then(|p| PATTERNS.get(p).copied())
            .ok_or_else(|| format!("gait.pattern = {} is not a pattern code 0..=4 (0 trot, 1 pace, 2 bound, 3 walk, 4 pronk)", self.pattern))?;
        let mut cfg = ControllerConfig::paper_open_loop();
        let g = &mut cfg.gait;
        g.frequency_hz = r[0];
        g.duty = r[1];
        g.hip_amplitude = r[2];
        g.knee_stance_amplitude = r[3];
        g.knee_swing_amplitude = r[4];
        g.hip_offset.copy_from_slice(&r[5..9]);
        g.knee_offset.copy_from_slice(&r[9..13]);
        g.psi_hk = r[13];
        g.pattern = pattern;
        cfg.gains = Gains::from_array(r[14..20].try_into().expect("six gains"));
        cfg.network = NetworkConfig {
            inputs: InputSet::BOTH4,
            hidden: FMU_HIDDEN,
        };
        cfg.weights = r[20..].to_vec();
        Ok(cfg)
    }
}

/// The variable table for an FMU whose start values are those of `cfg`.
pub fn variables(cfg: &ControllerConfig) -> Result<Vec<Variable>, EmbedError> {
    let (embedded, use_gyro, use_flow) = embed(cfg)?;
    let mut vars = Vec::new();
    let mut next_vr = 0u32;
    let mut add = |name: String, kind, causality, unit, description: String, start, slot| {
        vars.push(Variable {
            name,
            vr: next_vr,
            kind,
            causality,
            unit,
            description,
            start,
            int_range: None,
            slot,
        });
        next_vr += 1;
    };
    let joints = [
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
    for leg in Leg::ALL {
        for (j, (joint, unit, what)) in joints.iter().enumerate() {
            add(
                format!("{}.{joint}", leg.name()),
                Kind::Real,
                Causality::Output,
                *unit,
                format!("{} {what}", leg.name()),
                None,
                Slot::Target(3 * leg.index() + j),
            );
        }
    }
    for leg in Leg::ALL {
        add(
            format!("{}.phase", leg.name()),
            Kind::Real,
            Causality::Output,
            Some("rad"),
            format!("hip oscillator phase of {} in [0, 2 pi)", leg.name()),
            None,
            Slot::Phase(leg.index()),
        );
    }
    for (i, name) in input_names().into_iter().enumerate() {
        let (unit, description) = if i < 3 {
            (
                Some("rad/s"),
                format!(
                    "body-frame angular rate about the trunk's {} axis (x forward, y left, z up)",
                    ["x", "y", "z"][i]
                ),
            )
        } else {
            let part = (i - 3) / 2 + 1;
            let axis = if (i - 3) % 2 == 0 {
                "horizontal (image x, to the right)"
            } else {
                "vertical (image y, downward)"
            };
            (None, format!("mean optical flow of image quadrant {part} (1 top-left, 2 top-right, 3 bottom-left, 4 bottom-right), {axis}, pixels per frame"))
        };
        add(
            name,
            Kind::Real,
            Causality::Input,
            unit,
            description,
            Some(Start::Real(0.0)),
            Slot::Input(i),
        );
    }
    add(
        "feedback_on".into(),
        Kind::Boolean,
        Causality::Input,
        None,
        "sensory feedback switch: false runs the open-loop CPG".into(),
        Some(Start::Boolean(true)),
        Slot::FeedbackSwitch,
    );
    let pattern = PATTERNS
        .iter()
        .position(|p| *p == embedded.gait.pattern)
        .expect("pattern code") as i32;
    add(
        "gait.pattern".into(),
        Kind::Integer,
        Causality::Parameter,
        None,
        "inter-limb pattern: 0 trot, 1 pace, 2 bound, 3 walk, 4 pronk".into(),
        Some(Start::Integer(pattern)),
        Slot::Pattern,
    );
    add(
        "nn.use_gyro".into(),
        Kind::Boolean,
        Causality::Parameter,
        None,
        "the gyro inputs feed the network".into(),
        Some(Start::Boolean(use_gyro)),
        Slot::UseGyro,
    );
    add(
        "nn.use_flow".into(),
        Kind::Boolean,
        Causality::Parameter,
        None,
        "the optical flow inputs feed the network".into(),
        Some(Start::Boolean(use_flow)),
        Slot::UseFlow,
    );
    for (k, row) in real_param_rows(&embedded).into_iter().enumerate() {
        add(
            row.name,
            Kind::Real,
            Causality::Parameter,
            row.unit,
            row.description,
            Some(Start::Real(row.value)),
            Slot::RealParam(k),
        );
    }
    if let Some(v) = vars.iter_mut().find(|v| v.slot == Slot::Pattern) {
        v.int_range = Some((0, PATTERNS.len() as i32 - 1));
    }
    Ok(vars)
}

/// A stable fingerprint of the table's structure (names, references, types, causalities) — not of
/// start values, so an FMU repackaged with learned parameters keeps its binary's GUID.
pub fn structure_fingerprint(vars: &[Variable]) -> u128 {
    // FNV-1a, 128 bit: stable across Rust versions, unlike std's hasher.
    let mut h: u128 = 0x6c62272e07bb014262b821756295c58d;
    let prime: u128 = 0x0000000001000000000000000000013b;
    let mut eat = |bytes: &[u8]| {
        for b in bytes {
            h ^= u128::from(*b);
            h = h.wrapping_mul(prime);
        }
    };
    eat(b"CpgFeedbackController/1");
    for v in vars {
        eat(v.name.as_bytes());
        eat(&v.vr.to_le_bytes());
        eat(format!("{:?}{:?}", v.kind, v.causality).as_bytes());
    }
    h
}

/// The GUID of this FMU, `{8-4-4-4-12}` hex from [`structure_fingerprint`].
pub fn guid(vars: &[Variable]) -> String {
    let h = format!("{:032x}", structure_fingerprint(vars));
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &h[0..8],
        &h[8..12],
        &h[12..16],
        &h[16..20],
        &h[20..32]
    )
}
