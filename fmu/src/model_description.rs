//! `modelDescription.xml`, generated from the variable table.

use crate::variables::{guid, Causality, Kind, Start, Variable, UNITS};
use std::fmt::Write;

/// The FMI model identifier (binary and function-prefix name).
pub const MODEL_IDENTIFIER: &str = "CpgFeedbackController";

/// Logging categories, declared in the model description and honoured by `fmi2SetDebugLogging`.
pub const LOG_CATEGORIES: [(&str, &str); 3] = [
    (
        "logStatusError",
        "Errors: misuse of the FMI API and failed computations (always on)",
    ),
    (
        "logStatusWarning",
        "Warnings: recoverable oddities, e.g. a missing parameter file",
    ),
    ("logCalls", "Every FMI function call, by name"),
];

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

/// The XML text for a table.
pub fn model_description(vars: &[Variable]) -> String {
    let mut x = String::new();
    let _ = writeln!(x, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        x,
        r#"<fmiModelDescription fmiVersion="2.0" modelName="{MODEL_IDENTIFIER}" guid="{}" description="CPG with neural-network sensory feedback for the Oncilla quadruped (Learning Robot Gait Stability using Neural Networks as Sensory Feedback Function for Central Pattern Generators)" version="{}" generationTool="cpg-feedback fmu package {}" variableNamingConvention="structured" numberOfEventIndicators="0">"#,
        guid(vars),
        env!("CARGO_PKG_VERSION"),
        env!("CARGO_PKG_VERSION"),
    );
    let _ = writeln!(
        x,
        r#"  <CoSimulation modelIdentifier="{MODEL_IDENTIFIER}" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>"#
    );
    let _ = writeln!(x, "  <UnitDefinitions>");
    for (name, base) in UNITS {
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
    let _ = writeln!(
        x,
        r#"  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.006"/>"#
    );
    let _ = writeln!(x, "  <ModelVariables>");
    for (k, v) in vars.iter().enumerate() {
        let (causality, variability, initial) = match (v.causality, v.kind) {
            (Causality::Output, _) => ("output", "continuous", Some("calculated")),
            (Causality::Input, Kind::Real) => ("input", "continuous", None),
            (Causality::Input, _) => ("input", "discrete", None),
            (Causality::Parameter, _) => ("parameter", "fixed", Some("exact")),
        };
        let initial = initial
            .map(|i| format!(r#" initial="{i}""#))
            .unwrap_or_default();
        let _ = writeln!(
            x,
            r#"    <!-- index {} --><ScalarVariable name="{}" valueReference="{}" description="{}" causality="{causality}" variability="{variability}"{initial}>"#,
            k + 1,
            escape(&v.name),
            v.vr,
            escape(&v.description)
        );
        let unit = v
            .unit
            .map(|u| format!(r#" unit="{u}""#))
            .unwrap_or_default();
        let element = match (v.kind, v.start) {
            (Kind::Real, Some(Start::Real(s))) => format!(r#"<Real{unit} start="{}"/>"#, real(s)),
            (Kind::Real, _) => format!("<Real{unit}/>"),
            (Kind::Integer, Some(Start::Integer(s))) => {
                let range = v
                    .int_range
                    .map(|(lo, hi)| format!(r#" min="{lo}" max="{hi}""#))
                    .unwrap_or_default();
                format!(r#"<Integer{range} start="{s}"/>"#)
            }
            (Kind::Integer, _) => "<Integer/>".to_string(),
            (Kind::Boolean, Some(Start::Boolean(s))) => format!(r#"<Boolean start="{s}"/>"#),
            (Kind::Boolean, _) => "<Boolean/>".to_string(),
        };
        let _ = writeln!(x, "      {element}");
        let _ = writeln!(x, "    </ScalarVariable>");
    }
    let _ = writeln!(x, "  </ModelVariables>");
    let _ = writeln!(x, "  <ModelStructure>");
    let outputs: Vec<usize> = vars
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(k, _)| k + 1)
        .collect();
    let _ = writeln!(x, "    <Outputs>");
    for i in &outputs {
        // Outputs depend on the oscillator state only, not directly on the inputs.
        let _ = writeln!(x, r#"      <Unknown index="{i}" dependencies=""/>"#);
    }
    let _ = writeln!(x, "    </Outputs>");
    let _ = writeln!(x, "    <InitialUnknowns>");
    for i in &outputs {
        let _ = writeln!(x, r#"      <Unknown index="{i}"/>"#);
    }
    let _ = writeln!(x, "    </InitialUnknowns>");
    let _ = writeln!(x, "  </ModelStructure>");
    let _ = writeln!(x, "</fmiModelDescription>");
    x
}
