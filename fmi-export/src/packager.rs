//! The command line of a model's packager (feature `packager`): where the FMU goes, the
//! model's own options, which shared library to pack, or only the model description; and what
//! every packager does with them ([`PackagerArgs::run`]). Each model's packager is a small
//! program that flattens [`PackagerArgs`] into its `clap` parser, with its defaults and its own
//! options in a [`Packager`].

use std::path::{Path, PathBuf};

use anyhow::Context;

use crate::package::library_next_to_program;

/// What one model's packager adds to the shared options: its defaults, and its own options
/// (its `clap` arguments, shown after `--out`).
pub trait Packager: clap::Args {
    /// The default of `--out`.
    const DEFAULT_OUT: &'static str;
    /// The model's shared library, looked for next to the packager when `--binary` is not given.
    const LIBRARY: &'static str;
    /// The help of `--binary` (which library, and how to build it).
    const BINARY_HELP: &'static str;
}

/// The options every packager has, around the model's own (`P`).
#[derive(clap::Args, Debug)]
pub struct PackagerArgs<P: Packager> {
    /// Output FMU.
    #[arg(long, default_value = P::DEFAULT_OUT)]
    pub out: PathBuf,
    /// The model's own options.
    #[command(flatten)]
    pub model: P,
    /// The shared library to pack ([`Packager::BINARY_HELP`] is its help).
    #[arg(long, help = P::BINARY_HELP)]
    pub binary: Option<PathBuf>,
    /// Only write the model description to this path (no archive).
    #[arg(long)]
    pub model_description: Option<PathBuf>,
}

impl<P: Packager> PackagerArgs<P> {
    /// Writes the model description that `describe` returns to `--model-description` if given,
    /// else the FMU to `--out` with `write(out, binary)`, `binary` being `--binary` or
    /// [`Packager::LIBRARY`] next to this program; says what it wrote.
    pub fn run(
        &self,
        describe: impl FnOnce() -> anyhow::Result<String>,
        write: impl FnOnce(&Path, &Path) -> anyhow::Result<()>,
    ) -> anyhow::Result<()> {
        if let Some(path) = &self.model_description {
            std::fs::write(path, describe()?)
                .with_context(|| format!("cannot write {}", path.display()))?;
            println!("wrote {}", path.display());
            return Ok(());
        }
        let binary = match &self.binary {
            Some(b) => b.clone(),
            None => library_next_to_program(P::LIBRARY)?,
        };
        write(&self.out, &binary)?;
        println!("wrote {}", self.out.display());
        Ok(())
    }
}
