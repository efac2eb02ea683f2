//! `package-plant`: writes `OncillaPlant.fmu` (and, with `--model-description`, its
//! `modelDescription.xml` alone).

use anyhow::{Context, Result};
use clap::Parser;
use oncilla_plant::package::{plant_model_description, write_fmu};
use std::path::PathBuf;

/// Package the plant as an FMI 2.0 Co-Simulation FMU.
#[derive(Parser)]
#[command(version, about)]
struct Args {
    /// Output FMU.
    #[arg(long, default_value = "target/fmu/OncillaPlant.fmu")]
    out: PathBuf,
    /// The shared library; default: liboncilla_plant_fmu.so next to this program (build it with `cargo build --release -p plant-fmu-binary`).
    #[arg(long)]
    binary: Option<PathBuf>,
    /// Only write the model description to this path (no archive).
    #[arg(long)]
    model_description: Option<PathBuf>,
}

fn main() -> Result<()> {
    let args = Args::parse();
    if let Some(path) = &args.model_description {
        std::fs::write(path, plant_model_description())
            .with_context(|| format!("cannot write {}", path.display()))?;
        println!("wrote {}", path.display());
        return Ok(());
    }
    let binary = match args.binary {
        Some(b) => b,
        None => fmi_export::package::library_next_to_program("liboncilla_plant_fmu.so")?,
    };
    write_fmu(&args.out, &binary)?;
    println!("wrote {}", args.out.display());
    Ok(())
}
