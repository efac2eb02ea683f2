//! Shared by the examples: argument parsing, the error exit, world names, spec overrides, the
//! open-loop CPG.
#![allow(dead_code)]

use physics_ode::{RobotSpec, TerrainSpec};
use std::fmt::Display;
use std::str::FromStr;

/// Control step of the orchestrator (s): 167 Hz as in the paper.
pub const CONTROL_DT: f64 = 0.006;

/// `--name value` lookup.
pub fn arg(args: &[String], name: &str) -> Option<String> {
    args.iter()
        .position(|a| a == name)
        .and_then(|i| args.get(i + 1).cloned())
}

/// `--name value` parsed as a `T`, or `default` when the option is absent; a value that does
/// not parse is an error naming the option.
pub fn parsed<T: FromStr>(args: &[String], name: &str, default: T) -> Result<T, String>
where
    T::Err: Display,
{
    arg(args, name).map_or(Ok(default), |s| {
        s.parse().map_err(|e| format!("{name}: {e}"))
    })
}

/// Runs an example's body: an error is printed under the example's name, with exit status 2.
pub fn exit_on_error(example: &str, result: Result<(), String>) {
    if let Err(e) = result {
        eprintln!("{example}: {e}");
        std::process::exit(2);
    }
}

/// Whether a flag is present.
pub fn flag(args: &[String], name: &str) -> bool {
    args.iter().any(|a| a == name)
}

/// `flat`, `slope:ANGLE[:test]`, `heightmap:HMAX:SEED`.
pub fn parse_world(s: &str) -> Result<TerrainSpec, String> {
    let parts: Vec<&str> = s.split(':').collect();
    let num = |i: usize| -> Result<f64, String> {
        parts
            .get(i)
            .ok_or(format!("world {s:?}: missing number {i}"))?
            .parse::<f64>()
            .map_err(|e| format!("world {s:?}: {e}"))
    };
    match parts[0] {
        "flat" => Ok(TerrainSpec::Flat),
        "slope" => {
            let a = num(1)?;
            Ok(if parts.get(2) == Some(&"test") {
                TerrainSpec::slope_test(a)
            } else {
                TerrainSpec::slope_training(a)
            })
        }
        "heightmap" => {
            let seed = parts.get(2).ok_or(format!("world {s:?}: missing seed"))?;
            let seed: u64 = seed
                .parse()
                .map_err(|e| format!("world {s:?}: seed: {e}"))?;
            Ok(TerrainSpec::heightmap(num(1)?, seed))
        }
        _ => Err(format!(
            "unknown world {s:?}: use flat, slope:ANGLE[:test] or heightmap:HMAX:SEED"
        )),
    }
}

/// The robot spec with `--set field=value` overrides (repeatable).
pub fn robot_spec(args: &[String]) -> Result<RobotSpec, String> {
    let mut v = serde_json::to_value(RobotSpec::default()).map_err(|e| e.to_string())?;
    for (i, a) in args.iter().enumerate() {
        if a == "--set" {
            let kv = args.get(i + 1).ok_or("--set needs field=value")?;
            let (k, val) = kv
                .split_once('=')
                .ok_or(format!("--set {kv}: expected field=value"))?;
            let x: serde_json::Value =
                serde_json::from_str(val).map_err(|e| format!("--set {kv}: {e}"))?;
            if v.get(k).is_none() {
                return Err(format!("--set {kv}: RobotSpec has no field {k}"));
            }
            v[k] = x;
        }
    }
    serde_json::from_value(v).map_err(|e| e.to_string())
}

fn list4(s: &str) -> Result<[f64; 4], String> {
    let v: Vec<f64> = s
        .split(',')
        .map(|x| x.trim().parse::<f64>().map_err(|e| format!("{s:?}: {e}")))
        .collect::<Result<_, _>>()?;
    match v.len() {
        1 => Ok([v[0]; 4]),
        4 => Ok([v[0], v[1], v[2], v[3]]),
        _ => Err(format!("{s:?}: give 1 or 4 comma-separated numbers")),
    }
}

/// The paper's open-loop controller, with optional `--hip-offset`, `--knee-offset`, `--psi-hk`
/// overrides (to explore gait values without editing the preset).
pub fn controller_config(args: &[String]) -> Result<controller::ControllerConfig, String> {
    let mut cfg = controller::ControllerConfig::paper_open_loop();
    if let Some(s) = arg(args, "--hip-offset") {
        cfg.gait.hip_offset = list4(&s)?;
    }
    if let Some(s) = arg(args, "--knee-offset") {
        cfg.gait.knee_offset = list4(&s)?;
    }
    cfg.gait.psi_hk = parsed(args, "--psi-hk", cfg.gait.psi_hk)?;
    Ok(cfg)
}

/// A policy closure running the open-loop CPG (feedback off) at the control rate.
pub fn open_loop(
    cfg: &controller::ControllerConfig,
) -> impl FnMut(&physics_ode::Observation) -> physics_ode::Joints {
    let mut ctl = controller::Controller::new(cfg).expect("valid controller config");
    move |_obs| {
        let t = ctl.targets();
        ctl.step(CONTROL_DT, &[], false)
            .expect("open-loop CPG step");
        t.into()
    }
}
