//! PSO vs ARS vs sep-CMA-ES on the benchmark functions, per evaluation budget: a table of the
//! median (over seeds) of the noise-free value at each optimizer's recommendation (the PSO's
//! global best, ARS's theta, sep-CMA-ES's mean) after a tenth, a third and all of the budget.
//! With `--json`, one JSON object per (optimizer, function) instead (the pycma comparison in
//! `tests/python/test_sep_cmaes_peer.py` reads it).
//!
//! ```text
//! cargo run --release -p optim --example optimizers -- --dim 30 --budget 20000 --seeds 5
//! cargo run --release -p optim --example optimizers -- --noise 1 --functions sphere,rosenbrock
//! ```
//!
//! Options: `--dim N`, `--budget EVALUATIONS`, `--seeds N` (seeds 0..N), `--functions a,b`
//! (of sphere, rastrigin, rosenbrock, ackley), `--optimizers a,b` (of pso, ars, sep-cma-es),
//! `--noise SD` (adds Gaussian noise of that spread, drawn from each evaluation's context; the
//! PSO then re-evaluates its bests and sep-CMA-ES handles uncertainty), `--json`.
//!
//! Every run drives its optimizer by hand, ask and tell on the calling thread: the interface
//! the [`optim::Driver`] uses.
//!
//! Settings: ARS and sep-CMA-ES start at `lower + 0.25 (upper - lower)` in every dimension;
//! the PSO (40 particles) fills the box. sep-CMA-ES: sigma 0.2 of the width, its default
//! population. ARS: 16 directions, the best 8, step 0.02 and noise 0.01 of the width.

mod common;

use std::process::ExitCode;

use optim::benchmarks::{self, Benchmark};
use optim::{
    Ars, ArsConfig, Batch, Evaluated, Executor, OptimError, Optimizer, Pso, PsoConfig, SearchSpace,
    SepCma, SepCmaConfig,
};

struct Args {
    dim: usize,
    budget: u64,
    seeds: u64,
    functions: Vec<String>,
    optimizers: Vec<String>,
    noise: f64,
    json: bool,
}

const OPTIMIZERS: [&str; 3] = ["pso", "ars", "sep-cma-es"];

fn parse() -> Result<Args, String> {
    let mut a = Args {
        dim: 30,
        budget: 20_000,
        seeds: 5,
        functions: benchmarks::ALL.iter().map(|b| b.name.to_string()).collect(),
        optimizers: OPTIMIZERS.iter().map(|s| s.to_string()).collect(),
        noise: 0.0,
        json: false,
    };
    let list = |v: String| v.split(',').map(str::to_string).collect::<Vec<_>>();
    common::each_option(|flag, value| {
        match flag {
            "--dim" => a.dim = value.num()?,
            "--budget" => a.budget = value.num()?,
            "--seeds" => a.seeds = value.num()?,
            "--functions" => a.functions = list(value.text()?),
            "--optimizers" => a.optimizers = list(value.text()?),
            "--noise" => a.noise = value.num()?,
            "--json" => a.json = true,
            "--help" | "-h" => {
                return Err("see the doc comment of optim/examples/optimizers.rs".into())
            }
            other => return Err(format!("unknown option `{other}` (try --help)")),
        }
        Ok(())
    })?;
    if let Some(o) = a
        .optimizers
        .iter()
        .find(|o| !OPTIMIZERS.contains(&o.as_str()))
    {
        return Err(format!("unknown optimizer `{o}`; one of {OPTIMIZERS:?}"));
    }
    if !(a.noise.is_finite() && a.noise >= 0.0) {
        return Err(format!("--noise: {} must be finite and >= 0", a.noise));
    }
    Ok(a)
}

/// Evaluates on the calling thread: the function plus the context's Gaussian noise.
struct Local {
    f: fn(&[f64]) -> f64,
    noise: f64,
}

impl Executor for Local {
    fn evaluate(&mut self, batch: &Batch<'_>) -> Result<Evaluated, OptimError> {
        let fitness = (0..batch.positions.len())
            .map(|k| {
                let e = optim::seed::normal(&mut batch.context(k).rng(0));
                (self.f)(&batch.positions[k]) + self.noise * e
            })
            .collect::<Vec<_>>();
        Ok(Evaluated {
            aux: vec![Vec::new(); fitness.len()],
            fitness,
        })
    }
}

/// One run on a benchmark with noise of amplitude `noise`: the noise-free value at the
/// recommendation after each budget of `budgets` (iterations that would overshoot a budget do
/// not count for it), and the evaluations done.
fn curve<O: Optimizer>(
    mut optimizer: O,
    (bench, noise, budgets): (Benchmark, f64, &[u64]),
) -> Result<(Vec<f64>, u64), OptimError> {
    let mut local = Local { f: bench.f, noise };
    let last = *budgets.last().expect("at least one budget");
    let mut values = vec![(bench.f)(optimizer.recommendation()); budgets.len()];
    loop {
        let ask = optimizer.ask();
        if optimizer.evaluations() + ask.len() as u64 > last {
            break;
        }
        let evaluated = ask.evaluate_on(&mut local)?;
        optimizer.tell(evaluated)?;
        let value = (bench.f)(optimizer.recommendation());
        for (v, &b) in values.iter_mut().zip(budgets) {
            if optimizer.evaluations() <= b {
                *v = value;
            }
        }
    }
    Ok((values, optimizer.evaluations()))
}

fn run(
    name: &str,
    bench: Benchmark,
    args: &Args,
    seed: u64,
    budgets: &[u64],
) -> Result<(Vec<f64>, u64), OptimError> {
    let space = SearchSpace::uniform(args.dim, bench.lower, bench.upper)?;
    let start = vec![bench.lower + 0.25 * (bench.upper - bench.lower); args.dim];
    let noisy = args.noise > 0.0;
    let task = (bench, args.noise, budgets);
    match name {
        "pso" => {
            let config = PsoConfig {
                particles: 40,
                seed,
                reevaluate_bests: noisy,
                ..PsoConfig::default()
            };
            curve(Pso::new(config, space)?, task)
        }
        "ars" => {
            let config = ArsConfig {
                step: 0.02,
                noise: 0.01,
                seed,
                ..ArsConfig::default()
            };
            curve(Ars::new(config, space, start, None)?, task)
        }
        _ => {
            let config = SepCmaConfig {
                seed,
                noise_handling: noisy,
                ..SepCmaConfig::default()
            };
            curve(SepCma::new(config, space, start, None)?, task)
        }
    }
}

fn main() -> ExitCode {
    common::exit_on_error("optimizers", compare)
}

/// Every optimizer on every function, printed as a table or JSON objects.
fn compare() -> Result<(), String> {
    let args = parse()?;
    let budgets = [args.budget / 10, args.budget / 3, args.budget];
    if !args.json {
        println!(
            "median over {} seeds of f(recommendation), D = {}, noise sd {}",
            args.seeds, args.dim, args.noise
        );
        println!(
            "{:<11} {:<11} {:>12} {:>12} {:>12}",
            "function", "optimizer", budgets[0], budgets[1], budgets[2]
        );
    }
    for function in &args.functions {
        let bench = common::benchmark(function)?;
        for name in &args.optimizers {
            let mut per_seed = Vec::new();
            for seed in 0..args.seeds {
                let r = run(name, bench, &args, seed, &budgets)
                    .map_err(|e| format!("{name} on {function}: {e}"))?;
                per_seed.push(r);
            }
            let at = |i: usize| per_seed.iter().map(|(v, _)| v[i]).collect::<Vec<f64>>();
            if args.json {
                let out = serde_json::json!({
                    "optimizer": name,
                    "function": bench.name,
                    "dim": args.dim,
                    "budget": args.budget,
                    "noise": args.noise,
                    "lower": bench.lower,
                    "upper": bench.upper,
                    "start": bench.lower + 0.25 * (bench.upper - bench.lower),
                    "sigma": SepCmaConfig::default().sigma,
                    "seeds": (0..args.seeds).collect::<Vec<_>>(),
                    "final": at(2),
                    "evaluations": per_seed.iter().map(|(_, e)| *e).collect::<Vec<_>>(),
                });
                println!("{out}");
            } else {
                println!(
                    "{:<11} {:<11} {:>12.4e} {:>12.4e} {:>12.4e}",
                    bench.name,
                    name,
                    common::median(&at(0)),
                    common::median(&at(1)),
                    common::median(&at(2))
                );
            }
        }
    }
    Ok(())
}
