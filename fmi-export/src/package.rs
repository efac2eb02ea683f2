//! Writing an `.fmu` archive: `modelDescription.xml`, the binaries, `resources/` and
//! `documentation/`.

use std::io::Write;
use std::path::Path;
use thiserror::Error;
use zip::write::SimpleFileOptions;

/// Platform folder of the binaries inside the archive.
pub const PLATFORM: &str = "linux64";

/// What goes into an FMU archive, each file as (path inside its folder, bytes).
#[derive(Debug, Default)]
pub struct FmuContents {
    /// `modelDescription.xml`.
    pub model_description: String,
    /// Files of `binaries/linux64/`: the model's `<identifier>.so` and any library it needs.
    pub binaries: Vec<(String, Vec<u8>)>,
    /// Files of `resources/`.
    pub resources: Vec<(String, Vec<u8>)>,
    /// `documentation/index.html`.
    pub documentation: String,
}

/// The archive could not be written.
#[derive(Debug, Error)]
pub enum PackageError {
    /// A file system operation failed.
    #[error("cannot {what} {path}: {source}")]
    Io {
        /// What was being done.
        what: &'static str,
        /// The path.
        path: String,
        /// Why.
        source: std::io::Error,
    },
    /// The zip writer failed.
    #[error("cannot write the FMU archive {path}: {source}")]
    Zip {
        /// The archive.
        path: String,
        /// Why.
        source: zip::result::ZipError,
    },
}

/// Writes the archive to `out`, via a temporary name, so a failed run never leaves a
/// half-written FMU.
pub fn write_fmu(out: &Path, contents: &FmuContents) -> Result<(), PackageError> {
    let io = |what: &'static str, path: &Path| {
        let path = path.display().to_string();
        move |source| PackageError::Io { what, path, source }
    };
    if let Some(dir) = out.parent() {
        std::fs::create_dir_all(dir).map_err(io("create", dir))?;
    }
    let tmp = out.with_extension("fmu.partial");
    let file = std::fs::File::create(&tmp).map_err(io("create", &tmp))?;
    let zip_err = |source| PackageError::Zip {
        path: out.display().to_string(),
        source,
    };
    let mut zip = zip::ZipWriter::new(file);
    let options = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    let mut add = |name: &str, bytes: &[u8]| -> Result<(), PackageError> {
        zip.start_file(name, options).map_err(zip_err)?;
        zip.write_all(bytes).map_err(io("write", &tmp))
    };
    add(
        "modelDescription.xml",
        contents.model_description.as_bytes(),
    )?;
    for (name, bytes) in &contents.binaries {
        add(&format!("binaries/{PLATFORM}/{name}"), bytes)?;
    }
    for (name, bytes) in &contents.resources {
        add(&format!("resources/{name}"), bytes)?;
    }
    add(
        "documentation/index.html",
        contents.documentation.as_bytes(),
    )?;
    zip.finish().map_err(zip_err)?;
    std::fs::rename(&tmp, out).map_err(io("move the FMU to", out))
}

/// Where a model's shared library is when its packager is not told: `file` in the folder of the
/// running program (cargo builds both into `target/<profile>/`).
pub fn library_next_to_program(file: &str) -> std::io::Result<std::path::PathBuf> {
    let exe = std::env::current_exe()?;
    let dir = exe
        .parent()
        .ok_or_else(|| std::io::Error::other("the program has no folder"))?;
    Ok(dir.join(file))
}
