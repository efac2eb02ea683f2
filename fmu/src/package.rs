//! Writing the `.fmu` archive: `modelDescription.xml`, the binary, and `resources/`.

use crate::model_description::{model_description, MODEL_IDENTIFIER};
use crate::resources::PARAMETER_FILE;
use crate::variables::variables;
use anyhow::{Context, Result};
use controller::ControllerConfig;
use std::io::Write;
use std::path::Path;
use zip::write::SimpleFileOptions;

/// Platform folder of the binary inside the archive.
pub const PLATFORM: &str = "linux64";

/// The model description text for a configuration's start values.
pub fn model_description_for(config: &ControllerConfig) -> Result<String> {
    let vars = variables(config).context("the parameter file does not fit this FMU")?;
    Ok(model_description(&vars))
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
    if let Some(dir) = out.parent() {
        std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    }
    // Write to a temporary name first so a failed run never leaves a half-written FMU.
    let tmp = out.with_extension("fmu.partial");
    let file =
        std::fs::File::create(&tmp).with_context(|| format!("cannot create {}", tmp.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    let mut add = |name: &str, bytes: &[u8]| -> Result<()> {
        zip.start_file(name, options)?;
        zip.write_all(bytes)?;
        Ok(())
    };
    add("modelDescription.xml", xml.as_bytes())?;
    add(&format!("binaries/{PLATFORM}/{MODEL_IDENTIFIER}.so"), &so)?;
    add(&format!("resources/{PARAMETER_FILE}"), json.as_bytes())?;
    add(
        "documentation/index.html",
        format!(
            "<html><body><h1>{MODEL_IDENTIFIER}</h1><p>CPG with neural-network sensory feedback \
             for the Oncilla quadruped. Parameters start from <code>resources/{PARAMETER_FILE}</code>; \
             see the project README for the variables.</p></body></html>"
        )
        .as_bytes(),
    )?;
    zip.finish()?;
    std::fs::rename(&tmp, out)
        .with_context(|| format!("cannot move the FMU to {}", out.display()))?;
    Ok(())
}
