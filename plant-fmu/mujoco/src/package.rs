//! Writing `OncillaMujoco.fmu`: `modelDescription.xml`, the binary with libmujoco beside it
//! (found through the binary's `$ORIGIN` run path, see `binary/build.rs`), and `documentation/`.
//! The libmujoco shipped is the file this crate was linked with (the `mujoco` wheel's, Apache
//! 2.0), so the FMU and the in-process MuJoCo plant run the same library.

use crate::{MujocoModel, MODEL_IDENTIFIER};
use anyhow::{Context, Result};
use fmi_export::model_description::model_description;
use fmi_export::package::{write_fmu as write_archive, FmuContents};
use fmi_export::Model;
use std::path::Path;

/// The libmujoco this crate was linked with (its file name is its soname).
pub const MUJOCO_LIBRARY: &str = env!("MUJOCO_LIBRARY");

/// The model description text.
pub fn mujoco_model_description() -> String {
    model_description(&MujocoModel::reference())
}

/// Write the FMU archive to `out`, with the shared library at `binary` and libmujoco.
pub fn write_fmu(out: &Path, binary: &Path) -> Result<()> {
    let so = std::fs::read(binary).with_context(|| {
        format!(
            "cannot read the MuJoCo plant FMU binary {}; build it first with `cargo build --release -p plant-mujoco-fmu-binary`",
            binary.display()
        )
    })?;
    let lib = Path::new(MUJOCO_LIBRARY);
    let name = lib
        .file_name()
        .context("libmujoco's path has no file name")?
        .to_string_lossy()
        .into_owned();
    let bytes = std::fs::read(lib).with_context(|| {
        format!(
            "cannot read {} (the mujoco wheel this was built with: make venv)",
            lib.display()
        )
    })?;
    let binaries = vec![
        (format!("{MODEL_IDENTIFIER}.so"), so),
        (name.clone(), bytes),
    ];
    let contents = FmuContents {
        model_description: mujoco_model_description(),
        binaries,
        resources: Vec::new(),
        documentation: format!(
            "<html><body><h1>{MODEL_IDENTIFIER}</h1><p>The Oncilla quadruped in MuJoCo {}, the \
             model of OncillaPlant.fmu's table, with OncillaPlant.fmu's variables (flat ground, \
             slopes and height maps; the camera is refused at initialization; \
             physics.iterations is unused). binaries/{}/ ships {name} (MuJoCo, Apache 2.0) next \
             to the model's binary. See the project README.</p></body></html>",
            physics_mujoco::version(),
            fmi_export::package::PLATFORM
        ),
    };
    write_archive(out, &contents)?;
    Ok(())
}
