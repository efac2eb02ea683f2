//! `package`: writes `CpgFeedbackController.fmu` (and, with `--model-description`, the checked-in
//! `modelDescription.xml`).

use anyhow::{Context, Result};
use clap::Parser;
use controller::ControllerConfig;
use cpg_feedback_controller::package::{model_description_for, write_fmu};
use std::path::PathBuf;

/// Package the controller as an FMI 2.0 Co-Simulation FMU.
#[derive(Parser)]
#[command(version, about)]
struct Args {
    /// Output FMU.
    #[arg(long, default_value = "target/fmu/CpgFeedbackController.fmu")]
    out: PathBuf,
    /// Controller parameter file (JSON, e.g. a run's best_params.json); default: the paper's open loop.
    #[arg(long)]
    params: Option<PathBuf>,
    /// The shared library; default: libcpg_feedback_controller.so next to this program.
    #[arg(long)]
    binary: Option<PathBuf>,
    /// Only write the model description to this path (no archive).
    #[arg(long)]
    model_description: Option<PathBuf>,
}

fn main() -> Result<()> {
    let args = Args::parse();
    let config = match &args.params {
        None => ControllerConfig::paper_open_loop(),
        Some(p) => {
            let text = std::fs::read_to_string(p)
                .with_context(|| format!("cannot read {}", p.display()))?;
            serde_json::from_str(&text)
                .with_context(|| format!("{} is not a controller configuration", p.display()))?
        }
    };
    if let Some(path) = &args.model_description {
        std::fs::write(path, model_description_for(&config)?)
            .with_context(|| format!("cannot write {}", path.display()))?;
        println!("wrote {}", path.display());
        return Ok(());
    }
    let binary = match args.binary {
        Some(b) => b,
        None => fmi_export::package::library_next_to_program("libcpg_feedback_controller.so")?,
    };
    write_fmu(&args.out, &binary, &config)?;
    println!("wrote {}", args.out.display());
    Ok(())
}
