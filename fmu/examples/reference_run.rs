//! Runs the controller in-process on the inputs and step sizes of a recorded co-simulation trace,
//! for the cross-check against fmpy (`tests/python/test_fmu_simulate.py`).
//!
//! Usage: `reference_run PARAMS.json TRACE.csv OUT.csv`. TRACE has a header with `time`, the 19
//! sensor input names and `feedback_on`, row k+1 holding the inputs applied during the step from row k's
//! time (as fmpy records them). OUT gets `time` and the 16 outputs in full precision.

use anyhow::{bail, Context, Result};
use controller::{Controller, ControllerConfig};
use cpg_feedback_controller::variables::embed;

fn main() -> Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [params, trace, out] = args.as_slice() else {
        bail!("usage: reference_run PARAMS.json TRACE.csv OUT.csv");
    };
    let cfg: ControllerConfig = serde_json::from_str(&std::fs::read_to_string(params)?)
        .with_context(|| format!("reading {params}"))?;
    let gates = embed(&cfg)?.gates;
    let text = std::fs::read_to_string(trace).with_context(|| format!("reading {trace}"))?;
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().context("empty trace")?.split(',').collect();
    let col = |name: &str| {
        header
            .iter()
            .position(|h| *h == name)
            .with_context(|| format!("trace lacks column {name}"))
    };
    let time_col = col("time")?;
    let mut ctl = Controller::new(&cfg)?;
    // the native controller takes only the inputs of its own network, in order
    let input_cols: Vec<usize> = ctl
        .input_names()
        .iter()
        .map(|n| col(n))
        .collect::<Result<_>>()?;
    let switch_col = col("feedback_on")?;
    let rows: Vec<Vec<f64>> = lines
        .map(|l| {
            l.split(',')
                .map(|v| v.trim().parse::<f64>().context("bad number"))
                .collect()
        })
        .collect::<Result<_>>()?;
    let mut csv = String::from("time");
    for leg in ["LF", "RF", "LH", "RH"] {
        for j in ["hip", "knee", "abduction"] {
            csv.push_str(&format!(",{leg}.{j}"));
        }
    }
    for leg in ["LF", "RF", "LH", "RH"] {
        csv.push_str(&format!(",{leg}.phase"));
    }
    csv.push('\n');
    let mut write_row = |t: f64, ctl: &Controller| {
        csv.push_str(&format!("{t:e}"));
        for v in ctl.targets().iter().chain(ctl.phases().iter()) {
            csv.push_str(&format!(",{v:e}"));
        }
        csv.push('\n');
    };
    write_row(rows[0][time_col], &ctl);
    for k in 1..rows.len() {
        let h = rows[k][time_col] - rows[k - 1][time_col];
        let inputs: Vec<f64> = input_cols.iter().map(|&c| rows[k][c]).collect();
        let on = rows[k][switch_col] != 0.0 && gates.any();
        ctl.step(h, &inputs, on)?;
        write_row(rows[k][time_col], &ctl);
    }
    std::fs::write(out, csv).with_context(|| format!("writing {out}"))?;
    Ok(())
}
