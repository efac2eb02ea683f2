//! Writing `CpgFeedbackController.fmu`: `modelDescription.xml`, the binary, and `resources/`.

use crate::model::{ControllerModel, MODEL_IDENTIFIER, PARAMETER_FILE};
use anyhow::{Context, Result};
use controller::ControllerConfig;
use fmi_export::model_description::model_description;
use fmi_export::package::{write_fmu as write_archive, FmuContents};
use std::path::Path;

pub use fmi_export::package::PLATFORM;

/// The model description text for a configuration's start values.
pub fn model_description_for(config: &ControllerConfig) -> Result<String> {
    let model =
        ControllerModel::from_config(config).context("the parameter file does not fit this FMU")?;
    Ok(model_description(&model))
}

/// Write the FMU archive to `out`, with the shared library at `binary` and `config` as both the
/// parameter file in `resources/` and the start values in the model description.
pub fn write_fmu(out: &Path, binary: &Path, config: &ControllerConfig) -> Result<()> {
    let xml = model_description_for(config)?;
    let so = std::fs::read(binary).with_context(|| {
        format!(
            "cannot read the FMU binary {}; build it first with `cargo build --release -p fmu`",
            binary.display()
        )
    })?;
    let json = serde_json::to_string_pretty(config)?;
    let contents = FmuContents {
        model_description: xml,
        binaries: vec![(format!("{MODEL_IDENTIFIER}.so"), so)],
        resources: vec![(PARAMETER_FILE.to_string(), json.into_bytes())],
        documentation: format!(
            "<html><body><h1>{MODEL_IDENTIFIER}</h1><p>CPG with neural-network sensory feedback \
             for the Oncilla quadruped. Parameters start from <code>resources/{PARAMETER_FILE}</code>; \
             see the project README for the variables.</p></body></html>"
        ),
    };
    write_archive(out, &contents)?;
    Ok(())
}
