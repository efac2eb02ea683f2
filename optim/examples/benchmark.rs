//! Runs the PSO on a benchmark function for several seeds and prints one JSON object with the
//! final best values (the pyswarms comparison in `tests/python/test_pso_benchmarks.py` reads it).
//!
//! ```text
//! cargo run --release -p optim --example benchmark -- \
//!     --function rastrigin --dim 30 --particles 50 --iterations 1000 --seeds 10
//! ```
//!
//! Options: `--function sphere|rastrigin|rosenbrock|ackley`, `--dim N`, `--particles N`,
//! `--iterations N`, `--seeds N` (seeds 0..N), `--workers N`, `--ring RADIUS` (ring topology
//! instead of global best), `--boundary reflect|periodic` (default reflect), `--lower X --upper X` (override the function's usual box).

mod common;

use std::process::ExitCode;
use std::time::Instant;

use optim::{Boundary, FnProblem, PsoConfig, SearchSpace, Solver, Topology};

struct Args {
    function: String,
    dim: usize,
    particles: usize,
    iterations: usize,
    seeds: u64,
    workers: usize,
    ring: Option<usize>,
    periodic: bool,
    lower: Option<f64>,
    upper: Option<f64>,
}

fn parse() -> Result<Args, String> {
    let mut a = Args {
        function: "sphere".into(),
        dim: 30,
        particles: 50,
        iterations: 1000,
        seeds: 10,
        workers: 1,
        ring: None,
        periodic: false,
        lower: None,
        upper: None,
    };
    common::each_option(|flag, value| {
        match flag {
            "--function" => a.function = value.text()?,
            "--dim" => a.dim = value.num()?,
            "--particles" => a.particles = value.num()?,
            "--iterations" => a.iterations = value.num()?,
            "--seeds" => a.seeds = value.num()?,
            "--workers" => a.workers = value.num()?,
            "--ring" => a.ring = Some(value.num()?),
            "--boundary" => {
                a.periodic = match value.text()?.as_str() {
                    "reflect" => false,
                    "periodic" => true,
                    other => {
                        return Err(format!(
                            "--boundary: `{other}` is not one of reflect, periodic"
                        ))
                    }
                }
            }
            "--lower" => a.lower = Some(value.num()?),
            "--upper" => a.upper = Some(value.num()?),
            "--help" | "-h" => {
                return Err("see the doc comment of optim/examples/benchmark.rs".into())
            }
            other => return Err(format!("unknown option `{other}` (try --help)")),
        }
        Ok(())
    })?;
    Ok(a)
}

fn main() -> ExitCode {
    common::exit_on_error("benchmark", benchmark)
}

/// The runs of every seed, printed as one JSON object.
fn benchmark() -> Result<(), String> {
    let args = parse()?;
    let bench = common::benchmark(&args.function)?;
    let (lower, upper) = (
        args.lower.unwrap_or(bench.lower),
        args.upper.unwrap_or(bench.upper),
    );
    let started = Instant::now();
    let mut best = Vec::new();
    for seed in 0..args.seeds {
        let config = PsoConfig {
            particles: args.particles,
            iterations: args.iterations,
            seed,
            workers: args.workers,
            topology: args
                .ring
                .map_or(Topology::Global, |radius| Topology::Ring { radius }),
            boundary: if args.periodic {
                Boundary::Periodic
            } else {
                Boundary::Reflect
            },
            ..PsoConfig::default()
        };
        let run = SearchSpace::uniform(args.dim, lower, upper)
            .and_then(|space| Solver::new(config, space))
            .and_then(|mut solver| solver.run(&FnProblem::new(bench.f)))
            .map_err(|e| e.to_string())?;
        best.push(run.best_fitness);
    }
    let median = common::median(&best);
    let out = serde_json::json!({
        "function": bench.name,
        "dim": args.dim,
        "particles": args.particles,
        "iterations": args.iterations,
        "lower": lower,
        "upper": upper,
        "boundary": if args.periodic { "periodic" } else { "reflect" },
        "topology": if args.ring.is_some() { "ring" } else { "global" },
        "chi": PsoConfig::default().chi,
        "c1": PsoConfig::default().c1,
        "c2": PsoConfig::default().c2,
        "seeds": (0..args.seeds).collect::<Vec<_>>(),
        "best": best,
        "median": median,
        "seconds": started.elapsed().as_secs_f64(),
    });
    println!("{out}");
    Ok(())
}
