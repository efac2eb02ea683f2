//! Prints, as JSON, the plant FMU's parameter values for the episode that
//! `orchestrate evaluate PARAMS --world WORLD --seed SEED [--config CONFIG]` runs (preset:
//! slope, gyro), with the episode's control step and duration, so a third-party master can run
//! the same closed loop (`tests/python/test_ssp.py`, `ssp/plant.ssv`).
//!
//! Usage: `plant_fmu_parameters WORLD [SEED [CONFIG.toml]]`, WORLD as for `orchestrate evaluate
//! --world`.

use anyhow::{Context, Result};
use cosim::plant_fmu::plant_fmu_parameters;
use cosim::CosimBackend;
use cosim::World;
use experiments::config::{Experiment, RunConfig, Sensor};
use fmi_export::Value;
use std::path::Path;

fn main() -> Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let world: World = args
        .first()
        .context("usage: plant_fmu_parameters WORLD [SEED [CONFIG.toml]]")?
        .parse()
        .map_err(|e| anyhow::anyhow!("{e}"))?;
    let seed: u64 = args.get(1).map(|s| s.parse()).transpose()?.unwrap_or(0);
    let cfg = match args.get(2) {
        Some(path) => RunConfig::from_file_over_preset(Path::new(path), None, None)?,
        None => RunConfig::preset(Experiment::Slope, Sensor::Gyro),
    };
    let spec = experiments::episode_spec(&cfg, seed);
    let params = plant_fmu_parameters(&CosimBackend::native().plant, &world, &spec)?;
    let values: serde_json::Map<String, serde_json::Value> = params
        .into_iter()
        .map(|(name, v)| {
            let json = match v {
                Value::Real(x) => serde_json::json!(x),
                Value::Integer(i) => serde_json::json!(i),
                Value::Boolean(b) => serde_json::json!(b),
            };
            (name, json)
        })
        .collect();
    let out = serde_json::json!({
        "parameters": values,
        "control_step_s": spec.episode.control_step_s,
        "duration_s": spec.episode.duration_s,
    });
    println!("{}", serde_json::to_string_pretty(&out)?);
    Ok(())
}
