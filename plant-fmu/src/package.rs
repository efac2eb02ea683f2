//! Writing `OncillaPlant.fmu`: `modelDescription.xml`, the binary with the ODE libraries it
//! loads from its own folder, and `documentation/`.
//!
//! Self-contained binary: Debian's `libode.a` is not position-independent, so ODE cannot be
//! linked into the FMU's shared object statically; the FMU ships `libode.so.8` and
//! `libccd.so.2` beside its binary instead, found through the binary's `$ORIGIN` run path (see
//! `binary/build.rs`). This keeps ODE exactly the library the in-process plant runs (so the FMU and
//! the orchestrator's plant are the same simulator, bit for bit) and keeps physics-ode's
//! per-thread `dRand` interposition working. Everything else the binaries need is in every
//! Debian base system ([`SYSTEM_LIBRARIES`]).

use crate::model::{PlantModel, MODEL_IDENTIFIER};
use anyhow::{bail, Context, Result};
use fmi_export::model_description::model_description;
use fmi_export::package::{write_fmu as write_archive, FmuContents};
use fmi_export::Model;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The libraries shipped in `binaries/linux64/`, by SONAME.
pub const BUNDLED_LIBRARIES: [&str; 2] = ["libode.so.8", "libccd.so.2"];

/// Libraries every Debian base system has (libc6, libgcc-s1, libstdc++6): the only ones the
/// FMU's binaries may need besides [`BUNDLED_LIBRARIES`].
pub const SYSTEM_LIBRARIES: [&str; 7] = [
    "libc.so.6",
    "libm.so.6",
    "libpthread.so.0",
    "libdl.so.2",
    "libgcc_s.so.1",
    "libstdc++.so.6",
    "ld-linux-x86-64.so.2",
];

/// Where the dynamic linker finds each bundled library for `binary` (from `ldd`, which
/// follows the same search the FMU's users' linker does on this build machine).
pub fn bundled_library_paths(binary: &Path) -> Result<Vec<(String, PathBuf)>> {
    let out = Command::new("ldd")
        .arg(binary)
        .output()
        .context("cannot run ldd (Debian package libc-bin) to find the ODE libraries")?;
    if !out.status.success() {
        bail!(
            "ldd {} failed: {}",
            binary.display(),
            String::from_utf8_lossy(&out.stderr)
        );
    }
    let text = String::from_utf8_lossy(&out.stdout);
    BUNDLED_LIBRARIES
        .iter()
        .map(|name| {
            text.lines()
                .filter_map(|l| l.trim().split_once(" => "))
                .find(|(n, _)| n == name)
                .and_then(|(_, rest)| rest.split_whitespace().next())
                .filter(|p| p.starts_with('/'))
                .map(|p| (name.to_string(), PathBuf::from(p)))
                .with_context(|| format!("{} does not resolve {name} (install libode-dev: it brings libode8 and libccd2)", binary.display()))
        })
        .collect()
}

/// The model description text.
pub fn plant_model_description() -> String {
    model_description(&PlantModel::reference())
}

/// Write the FMU archive to `out`, with the shared library at `binary` and the ODE libraries
/// it resolves to.
pub fn write_fmu(out: &Path, binary: &Path) -> Result<()> {
    let so = std::fs::read(binary).with_context(|| {
        format!(
            "cannot read the plant FMU binary {}; build it first with `cargo build --release -p plant-fmu-binary`",
            binary.display()
        )
    })?;
    let mut binaries = vec![(format!("{MODEL_IDENTIFIER}.so"), so)];
    for (name, path) in bundled_library_paths(binary)? {
        let bytes =
            std::fs::read(&path).with_context(|| format!("cannot read {}", path.display()))?;
        binaries.push((name, bytes));
    }
    let contents = FmuContents {
        model_description: plant_model_description(),
        binaries,
        resources: Vec::new(),
        documentation: format!(
            "<html><body><h1>{MODEL_IDENTIFIER}</h1><p>The Oncilla quadruped in an ODE world. \
             Inputs: the 12 joint targets of the CpgFeedbackController FMU, by the same names; \
             outputs: its sensor inputs by the same names, the trunk pose and the episode status. \
             binaries/{}/ ships libode.so.8 and libccd.so.2 (ODE 0.16, BSD/LGPL) next to the \
             model's binary. See the project README.</p></body></html>",
            fmi_export::package::PLATFORM
        ),
    };
    write_archive(out, &contents)?;
    Ok(())
}
