//! `modelDescription.xml`, generated from a model's [`ModelInfo`] and variable table.

use crate::logger::LOG_CATEGORIES;
use crate::model::{Model, ModelInfo, StateSupport};
use crate::variable::{guid_of, structure_fingerprint, Causality, Kind, Value, Variable};
use std::fmt::Write;

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// Format a real so that it parses back to the same `f64` (shortest round-trip form).
fn real(v: f64) -> String {
    let s = format!("{v:?}");
    s.strip_suffix(".0").map(str::to_string).unwrap_or(s)
}

/// The XML text for `model`'s table, with the start values `model` holds.
pub fn model_description<M: Model>(model: &M) -> String {
    let info = M::info();
    let vars = model.variables();
    let mut x = String::new();
    header(
        &mut x,
        info,
        &guid_of(structure_fingerprint(info.identifier, &vars)),
    );
    let _ = writeln!(x, "  <ModelVariables>");
    for (k, v) in vars.iter().enumerate() {
        scalar_variable(&mut x, k, v, model);
    }
    let _ = writeln!(x, "  </ModelVariables>");
    model_structure(&mut x, &vars);
    let _ = writeln!(x, "</fmiModelDescription>");
    x
}

/// Everything before `ModelVariables`: identity, capabilities, units, log categories, default
/// experiment.
fn header(x: &mut String, info: &ModelInfo, guid: &str) {
    let id = info.identifier;
    let _ = writeln!(x, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        x,
        r#"<fmiModelDescription fmiVersion="2.0" modelName="{id}" guid="{guid}" description="{}" version="{}" generationTool="{}" variableNamingConvention="structured" numberOfEventIndicators="0">"#,
        escape(info.description),
        info.version,
        escape(info.generation_tool),
    );
    let state = matches!(info.state, StateSupport::Serializable { .. });
    let _ = writeln!(
        x,
        r#"  <CoSimulation modelIdentifier="{id}" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="{state}" canSerializeFMUstate="{state}" providesDirectionalDerivative="false"/>"#
    );
    let _ = writeln!(x, "  <UnitDefinitions>");
    for (name, base) in info.units {
        let exps: String = base.iter().map(|(u, e)| format!(r#" {u}="{e}""#)).collect();
        let _ = writeln!(x, r#"    <Unit name="{name}"><BaseUnit{exps}/></Unit>"#);
    }
    let _ = writeln!(x, "  </UnitDefinitions>");
    let _ = writeln!(x, "  <LogCategories>");
    for (name, description) in LOG_CATEGORIES {
        let _ = writeln!(
            x,
            r#"    <Category name="{name}" description="{}"/>"#,
            escape(description)
        );
    }
    let _ = writeln!(x, "  </LogCategories>");
    let (start, stop, step) = info.default_experiment;
    let _ = writeln!(
        x,
        r#"  <DefaultExperiment startTime="{}" stopTime="{}" stepSize="{}"/>"#,
        real(start),
        real(stop),
        real(step)
    );
}

fn scalar_variable<M: Model>(x: &mut String, k: usize, v: &Variable<M>, model: &M) {
    let (causality, variability, initial) = match (v.causality, v.kind()) {
        (Causality::Output, Kind::Real) => ("output", "continuous", Some("calculated")),
        (Causality::Output, _) => ("output", "discrete", Some("calculated")),
        (Causality::Input, Kind::Real) => ("input", "continuous", None),
        (Causality::Input, _) => ("input", "discrete", None),
        (Causality::Parameter, _) => ("parameter", "fixed", Some("exact")),
    };
    let initial = initial
        .map(|i| format!(r#" initial="{i}""#))
        .unwrap_or_default();
    let _ = writeln!(
        x,
        r#"    <!-- index {} --><ScalarVariable name="{}" valueReference="{k}" description="{}" causality="{causality}" variability="{variability}"{initial}>"#,
        k + 1,
        escape(&v.name),
        escape(&v.description)
    );
    let unit = v
        .unit
        .map(|u| format!(r#" unit="{u}""#))
        .unwrap_or_default();
    // Inputs and parameters start at what the model holds; outputs are calculated.
    let start = v.is_settable().then(|| v.get(model));
    let mut real_attributes = unit;
    if let Some((lo, hi)) = v.bounds {
        let _ = write!(real_attributes, r#" min="{}" max="{}""#, real(lo), real(hi));
    }
    let element = match (v.kind(), start) {
        (Kind::Real, Some(Value::Real(s))) => {
            format!(r#"<Real{real_attributes} start="{}"/>"#, real(s))
        }
        (Kind::Real, _) => format!("<Real{real_attributes}/>"),
        (Kind::Integer, start) => {
            let range = v
                .range()
                .map(|(lo, hi)| format!(r#" min="{lo}" max="{hi}""#))
                .unwrap_or_default();
            match start {
                Some(Value::Integer(s)) => format!(r#"<Integer{range} start="{s}"/>"#),
                _ => format!("<Integer{range}/>"),
            }
        }
        (Kind::Boolean, Some(Value::Boolean(s))) => format!(r#"<Boolean start="{s}"/>"#),
        (Kind::Boolean, _) => "<Boolean/>".to_string(),
    };
    let _ = writeln!(x, "      {element}");
    let _ = writeln!(x, "    </ScalarVariable>");
}

fn model_structure<M: Model>(x: &mut String, vars: &[Variable<M>]) {
    let _ = writeln!(x, "  <ModelStructure>");
    let outputs: Vec<usize> = vars
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(k, _)| k + 1)
        .collect();
    let _ = writeln!(x, "    <Outputs>");
    for i in &outputs {
        // Outputs depend on the model's state only, not directly on the inputs: no master sees
        // an algebraic loop when it couples two of these FMUs both ways.
        let _ = writeln!(x, r#"      <Unknown index="{i}" dependencies=""/>"#);
    }
    let _ = writeln!(x, "    </Outputs>");
    let _ = writeln!(x, "    <InitialUnknowns>");
    for i in &outputs {
        let _ = writeln!(x, r#"      <Unknown index="{i}"/>"#);
    }
    let _ = writeln!(x, "    </InitialUnknowns>");
    let _ = writeln!(x, "  </ModelStructure>");
}
