//! A model's variable table: one row per FMI scalar variable, carrying its name, causality,
//! unit and description, and how to read and write its value in the model. Value references
//! are the row positions; `modelDescription.xml`, the getters and setters of the C ABI, the
//! saved states and the GUID all derive from the table.

use std::fmt;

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

/// A value of one of the three base types.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Value {
    /// `fmi2Real`.
    Real(f64),
    /// `fmi2Integer`.
    Integer(i32),
    /// `fmi2Boolean`.
    Boolean(bool),
}

impl Value {
    /// The base type.
    pub fn kind(&self) -> Kind {
        match self {
            Value::Real(_) => Kind::Real,
            Value::Integer(_) => Kind::Integer,
            Value::Boolean(_) => Kind::Boolean,
        }
    }
}

/// How a row reads and writes its value in model `M`: plain functions of the model and the
/// row's [`Variable::index`] (so one function serves a whole array of rows). Outputs have no
/// setter.
pub enum Access<M> {
    /// A Real.
    Real {
        /// Reads the value.
        get: fn(&M, usize) -> f64,
        /// Writes it (inputs and parameters).
        set: Option<fn(&mut M, usize, f64)>,
    },
    /// An Integer, within `range` when settable.
    Integer {
        /// Reads the value.
        get: fn(&M, usize) -> i32,
        /// Writes it.
        set: Option<fn(&mut M, usize, i32)>,
        /// Allowed values (inclusive), declared as `min`/`max`.
        range: Option<(i32, i32)>,
    },
    /// A Boolean.
    Boolean {
        /// Reads the value.
        get: fn(&M, usize) -> bool,
        /// Writes it.
        set: Option<fn(&mut M, usize, bool)>,
    },
}

impl<M> Clone for Access<M> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<M> Copy for Access<M> {}

/// One FMI scalar variable of model `M`.
pub struct Variable<M: crate::Model> {
    /// Structured name.
    pub name: String,
    /// Causality.
    pub causality: Causality,
    /// Unit (one of the model's [`crate::ModelInfo::units`]), if any.
    pub unit: Option<&'static str>,
    /// What it is.
    pub description: String,
    /// How to read and write it.
    pub access: Access<M>,
    /// The argument of the accessors (e.g. the element of an array).
    pub index: usize,
    /// What the variable means to a master that looks variables up by role.
    pub role: M::Role,
    /// For a Real: the allowed values (inclusive), declared as `min`/`max` and enforced by
    /// every setter ([`Self::within`]).
    pub bounds: Option<(f64, f64)>,
}

impl<M: crate::Model> fmt::Debug for Variable<M> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Variable")
            .field("name", &self.name)
            .field("kind", &self.kind())
            .field("causality", &self.causality)
            .field("role", &self.role)
            .finish_non_exhaustive()
    }
}

impl<M: crate::Model> Variable<M> {
    /// A row of `causality`: what it is (name, unit, description), and how it is reached (the
    /// accessors, their index, and the variable's role for a master).
    pub fn new(
        causality: Causality,
        (name, unit, description): (impl Into<String>, Option<&'static str>, impl Into<String>),
        (access, index, role): (Access<M>, usize, M::Role),
    ) -> Self {
        Variable {
            name: name.into(),
            causality,
            unit,
            description: description.into(),
            access,
            index,
            role,
            bounds: None,
        }
    }

    /// The same Real row with its allowed values `lo..=hi` (declared `min`/`max`; a setter
    /// refuses values outside).
    pub fn within(mut self, lo: f64, hi: f64) -> Self {
        debug_assert!(self.kind() == Kind::Real && lo <= hi, "{}", self.name);
        self.bounds = Some((lo, hi));
        self
    }

    /// The base type.
    pub fn kind(&self) -> Kind {
        match self.access {
            Access::Real { .. } => Kind::Real,
            Access::Integer { .. } => Kind::Integer,
            Access::Boolean { .. } => Kind::Boolean,
        }
    }

    /// Reads the value from `model`.
    pub fn get(&self, model: &M) -> Value {
        match self.access {
            Access::Real { get, .. } => Value::Real(get(model, self.index)),
            Access::Integer { get, .. } => Value::Integer(get(model, self.index)),
            Access::Boolean { get, .. } => Value::Boolean(get(model, self.index)),
        }
    }

    /// Writes `value` into `model` (no checks: the instance checks before it writes). Returns
    /// false if the row has no setter or the value has another type.
    pub fn set(&self, model: &mut M, value: Value) -> bool {
        match (self.access, value) {
            (Access::Real { set: Some(s), .. }, Value::Real(v)) => s(model, self.index, v),
            (Access::Integer { set: Some(s), .. }, Value::Integer(v)) => s(model, self.index, v),
            (Access::Boolean { set: Some(s), .. }, Value::Boolean(v)) => s(model, self.index, v),
            _ => return false,
        }
        true
    }

    /// The Integer range, if declared.
    pub fn range(&self) -> Option<(i32, i32)> {
        match self.access {
            Access::Integer { range, .. } => range,
            _ => None,
        }
    }

    /// Whether the master may set it (inputs and parameters).
    pub fn is_settable(&self) -> bool {
        self.causality != Causality::Output
    }
}

/// A stable fingerprint of a table's structure (names, references, types, causalities) — not of
/// start values, so an FMU repackaged with other start values keeps its binary's GUID.
pub fn structure_fingerprint<M: crate::Model>(identifier: &str, vars: &[Variable<M>]) -> u128 {
    // FNV-1a, 128 bit: stable across Rust versions, unlike std's hasher.
    let mut h: u128 = 0x6c62272e07bb014262b821756295c58d;
    let prime: u128 = 0x0000000001000000000000000000013b;
    let mut eat = |bytes: &[u8]| {
        for b in bytes {
            h ^= u128::from(*b);
            h = h.wrapping_mul(prime);
        }
    };
    eat(format!("{identifier}/1").as_bytes());
    for (vr, v) in vars.iter().enumerate() {
        eat(v.name.as_bytes());
        eat(&(vr as u32).to_le_bytes());
        eat(format!("{:?}{:?}", v.kind(), v.causality).as_bytes());
    }
    h
}

/// A GUID, `{8-4-4-4-12}` hex, from a [`structure_fingerprint`].
pub fn guid_of(fingerprint: u128) -> String {
    let h = format!("{fingerprint:032x}");
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &h[0..8],
        &h[8..12],
        &h[12..16],
        &h[16..20],
        &h[20..32]
    )
}

/// The accessors of a settable model field, for a table row: `field!(Real, params.dt)` reads
/// and writes `model.params.dt`; `field!(Real, params.start[])` element [`Variable::index`] of
/// an array; `field!(Integer, params.iterations, 1, 1000)` an Integer with its range.
#[macro_export]
macro_rules! field {
    (Integer, $($f:ident).+ [], $lo:expr, $hi:expr) => {
        $crate::Access::Integer { get: |m, i| m.$($f).+[i], set: Some(|m, i, v| m.$($f).+[i] = v), range: Some(($lo, $hi)) }
    };
    (Integer, $($f:ident).+ [], any) => {
        $crate::Access::Integer { get: |m, i| m.$($f).+[i], set: Some(|m, i, v| m.$($f).+[i] = v), range: None }
    };
    (Integer, $($f:ident).+, $lo:expr, $hi:expr) => {
        $crate::Access::Integer { get: |m, _| m.$($f).+, set: Some(|m, _, v| m.$($f).+ = v), range: Some(($lo, $hi)) }
    };
    ($kind:ident, $($f:ident).+ []) => {
        $crate::Access::$kind { get: |m, i| m.$($f).+[i], set: Some(|m, i, v| m.$($f).+[i] = v) }
    };
    ($kind:ident, $($f:ident).+) => {
        $crate::Access::$kind { get: |m, _| m.$($f).+, set: Some(|m, _, v| m.$($f).+ = v) }
    };
}
