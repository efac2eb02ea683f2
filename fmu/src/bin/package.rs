//! `package`: writes `CpgFeedbackController.fmu` (and, with `--model-description`, the checked-in
//! `modelDescription.xml`).

use anyhow::{Context, Result};
use clap::Parser;
use controller::ControllerConfig;
use cpg_feedback_controller::package::{model_description_for, write_fmu};
use fmi_export::packager::{Packager, PackagerArgs};
use std::path::PathBuf;

/// Package the controller as an FMI 2.0 Co-Simulation FMU.
#[derive(Parser)]
#[command(version, about)]
struct Args {
    #[command(flatten)]
    packager: PackagerArgs<ControllerOptions>,
}

/// The controller's own option: the parameters it is packaged with.
#[derive(clap::Args)]
struct ControllerOptions {
    /// Controller parameter file (JSON, e.g. a run's best_params.json); default: the paper's open loop.
    #[arg(long)]
    params: Option<PathBuf>,
}

impl Packager for ControllerOptions {
    const DEFAULT_OUT: &'static str = "target/fmu/CpgFeedbackController.fmu";
    const LIBRARY: &'static str = "libcpg_feedback_controller.so";
    const BINARY_HELP: &'static str =
        "The shared library; default: libcpg_feedback_controller.so next to this program";
}

fn main() -> Result<()> {
    let args = Args::parse().packager;
    let config = match &args.model.params {
        None => ControllerConfig::paper_open_loop(),
        Some(p) => {
            let text = std::fs::read_to_string(p)
                .with_context(|| format!("cannot read {}", p.display()))?;
            serde_json::from_str(&text)
                .with_context(|| format!("{} is not a controller configuration", p.display()))?
        }
    };
    args.run(
        || model_description_for(&config),
        |out, binary| write_fmu(out, binary, &config),
    )
}
