//! The controller FMU in a closed loop with the Oncilla, embedded in a program of your own:
//! the packaged controller (`make fmu`) walks the open-loop gait, then the learned slope
//! controller's parameters from a parameter file, down a 0.4 rad slope, with the in-process ODE
//! plant or the plant FMU.
//!
//! ```sh
//! cargo run --release -p cosim --example closed_loop -- \
//!     [--fmu target/fmu/CpgFeedbackController.fmu] [--plant-fmu target/fmu/OncillaPlant.fmu] \
//!     [--params docs/results/reference/runs/slope-gyro-r0/best_params.json]
//! ```
//!
//! It needs neither the optimizer nor MPI: only the `cosim` crate (and `controller` for the
//! parameter file's type).

use std::path::PathBuf;

use anyhow::Context;
use cosim::{CosimBackend, EpisodeRunner, EpisodeSettings, EpisodeSpec, Sensor, World};

fn main() -> anyhow::Result<()> {
    let mut fmu = PathBuf::from(cosim::DEFAULT_FMU_PATH);
    let (mut plant_fmu, mut params_file) = (None, None);
    let mut args = std::env::args().skip(1);
    while let Some(flag) = args.next() {
        let mut value = || args.next().with_context(|| format!("{flag} needs a value"));
        match flag.as_str() {
            "--fmu" => fmu = value()?.into(),
            "--plant-fmu" => plant_fmu = Some(PathBuf::from(value()?)),
            "--params" => params_file = Some(PathBuf::from(value()?)),
            _ => anyhow::bail!("unknown argument {flag}; see the example's documentation"),
        }
    }
    let mut backend = CosimBackend::with_fmu(&fmu)?;
    if let Some(path) = &plant_fmu {
        backend = backend.with_plant_fmu(path)?;
    }
    println!("{}", backend.describe());

    // One 12 s episode on the paper's 5 m test slope, seeded (start offset, solver order).
    let spec = EpisodeSpec {
        seed: 7,
        plant_seed: 7,
        episode: EpisodeSettings {
            duration_s: 12.0,
            start_offset_m: 0.1,
            ..EpisodeSettings::default()
        },
        sensor: Sensor::Gyro,
        network: Default::default(),
    };
    let world = World::Slope {
        angle_rad: 0.4,
        course_m: 5.0,
    };
    let mut runner = backend.runner(0)?;

    let mut controllers = vec![("open loop", spec.base_controller().param_vector())];
    if let Some(path) = &params_file {
        let text = std::fs::read_to_string(path)
            .with_context(|| format!("cannot read {}", path.display()))?;
        let learned: controller::ControllerConfig = serde_json::from_str(&text)
            .with_context(|| format!("{} is not a controller parameter file", path.display()))?;
        controllers.push(("learned", learned.param_vector()));
    }
    for (name, params) in controllers {
        let outcome = runner.run(&params, &world, &spec)?;
        let r = &outcome.recording;
        println!(
            "{name:>9}: {:.2} m in {:.2} s, mean |pitch| {:.3} rad, {}",
            r.distance_m,
            r.duration_s(),
            r.mean_abs_pitch(),
            outcome.note.as_deref().unwrap_or("did not fall")
        );
    }
    Ok(())
}
