//! `package-mujoco-plant`: writes `OncillaMujoco.fmu` (and, with `--model-description`, its
//! `modelDescription.xml` alone).

use anyhow::Result;
use clap::Parser;
use fmi_export::packager::{Packager, PackagerArgs};
use oncilla_mujoco::package::{mujoco_model_description, write_fmu};

/// Package the MuJoCo plant as an FMI 2.0 Co-Simulation FMU.
#[derive(Parser)]
#[command(version, about)]
struct Args {
    #[command(flatten)]
    packager: PackagerArgs<PlantOptions>,
}

/// The plant has no options of its own: its parameters are FMI parameters.
#[derive(clap::Args)]
struct PlantOptions {}

impl Packager for PlantOptions {
    const DEFAULT_OUT: &'static str = "target/fmu/OncillaMujoco.fmu";
    const LIBRARY: &'static str = "liboncilla_mujoco_fmu.so";
    const BINARY_HELP: &'static str = "The shared library; default: liboncilla_mujoco_fmu.so next to this program (build it with `cargo build --release -p plant-mujoco-fmu-binary`)";
}

fn main() -> Result<()> {
    Args::parse()
        .packager
        .run(|| Ok(mujoco_model_description()), write_fmu)
}
