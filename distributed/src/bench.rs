//! `orchestrate bench --mpi`: the figures of the distributed layer on real, uneven episodes
//! (slope controllers from the whole search space: falls end some evaluations in a second,
//! others walk the full 20 s), for the ranks x threads the command was started with.
//!
//! Every invocation appends its [`Record`] to a JSON file and prints the summary of all the
//! records there, so `threads only`, `1 rank x 2 threads` and `2 ranks x 1 thread` (three
//! invocations, see `docs/cluster/bench-mpi.sh`) compare in one table, with the
//! [`super::model`] of the paper's campaign on 64 and 512 cores.

use std::path::Path;
use std::sync::Arc;
use std::time::Instant;

use serde::{Deserialize, Serialize};

use super::dispatch::{Dispatcher, Schedule};
use super::model::{simulate, CampaignShape};
use super::work::Work;
use cosim::CosimBackend;
use experiments::config::{Experiment, OptimizerName, RunConfig, Sensor};
use experiments::training::TrainingProblem;
use experiments::Backend;

/// One measured case.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Case {
    /// What ran: `threads` (the PSO's own worker threads on rank 0, as many as the slots),
    /// `dynamic`, `static` (the dispatcher on every rank).
    pub name: String,
    /// Evaluations.
    pub evaluations: usize,
    /// Wall-clock seconds (the fastest round).
    pub wall_s: f64,
    /// Seconds the workers spent evaluating (none for `threads`, which does not time items).
    pub busy_s: Option<f64>,
}

/// What one invocation measured.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Record {
    /// `threads only (T)`, or `R rank(s), T thread(s) in all`.
    pub layout: String,
    /// MPI ranks (0: not under MPI).
    pub ranks: usize,
    /// Worker slots (threads of every rank).
    pub slots: usize,
    /// The cases.
    pub cases: Vec<Case>,
    /// Rank 0's transport time per evaluation handed to another rank, s (the least of the
    /// rounds: the machine may be shared).
    pub master_s_per_evaluation: Option<f64>,
    /// Seconds of every evaluation (the dynamic case's fastest round), the cost sample of the
    /// model.
    pub evaluation_s: Vec<f64>,
}

impl Case {
    /// Evaluations per second.
    pub fn rate(&self) -> f64 {
        self.evaluations as f64 / self.wall_s
    }
}

/// The bench's workload: the slope preset (gyro) and `particles` positions drawn over the
/// whole search space, as a swarm that has spread out: some controllers fall at once, others
/// walk the full 20 s, so evaluations differ widely in cost.
pub fn workload<B: Backend>(
    backend: &B,
    particles: usize,
) -> anyhow::Result<(RunConfig, Vec<Vec<f64>>)> {
    let mut config = RunConfig::preset(Experiment::Slope, Sensor::Gyro);
    config.optimizer = OptimizerName::Pso;
    config.pso.particles = particles;
    config.validate()?;
    let bounds = backend.search_space(&config)?;
    let spread = optim::SearchSpace::new(bounds.lower().to_vec(), bounds.upper().to_vec())?;
    let swarm = optim::SwarmState::initial(&config.pso_config(), &spread);
    Ok((config, swarm.positions))
}

/// Measures the cases on `dispatcher`, and the PSO's own threads (as many as the dispatcher
/// has slots, on this process: the baseline of the MPI overhead, measured in the same sitting),
/// the fastest of `rounds` each, rounds interleaving the cases.
pub fn measure(
    backend: &CosimBackend,
    dispatcher: &Dispatcher,
    ranks: usize,
    particles: usize,
    rounds: usize,
) -> anyhow::Result<Record> {
    let (config, positions) = workload(backend, particles)?;
    let batch = optim::Batch {
        seed: config.pso.seed,
        iteration: 0,
        positions: &positions,
    };
    let works = || -> Vec<Work> {
        (0..positions.len())
            .map(|k| Work::particle(&batch, k))
            .collect()
    };
    let slots = dispatcher.slots();
    // Warm-up: every worker gets its runner and every rank the configuration and its
    // connection to rank 0, which the figures are not about.
    let mut warm = works();
    warm.truncate(slots);
    dispatcher.run(&config, warm)?;
    let mut best: Vec<Case> = Vec::new();
    let mut sample = Vec::new();
    let mut master = None::<f64>;
    let remote = remote_items(dispatcher, positions.len());
    for _ in 0..rounds.max(1) {
        let problem = TrainingProblem::new(backend, &config);
        let started = Instant::now();
        optim::with_threads(&problem, slots, |t| optim::Executor::evaluate(t, &batch))?;
        let mut cases = vec![Case {
            name: "threads".into(),
            evaluations: positions.len(),
            wall_s: started.elapsed().as_secs_f64(),
            busy_s: None,
        }];
        for schedule in [Schedule::Dynamic, Schedule::Static] {
            dispatcher.set_schedule(schedule);
            let before = dispatcher.transport_s();
            let started = Instant::now();
            let timed = dispatcher.run_timed(&config, works())?;
            let wall_s = started.elapsed().as_secs_f64();
            let name = format!("{schedule:?}").to_lowercase();
            if schedule == Schedule::Dynamic {
                if best.iter().all(|c| c.name != name || wall_s < c.wall_s) {
                    sample = timed.seconds.clone();
                }
                if remote > 0 {
                    let per_item = (dispatcher.transport_s() - before) / remote as f64;
                    master = Some(master.map_or(per_item, |m| m.min(per_item)));
                }
            }
            cases.push(Case {
                name,
                evaluations: positions.len(),
                wall_s,
                busy_s: Some(timed.seconds.iter().sum()),
            });
        }
        for c in cases {
            match best.iter_mut().find(|b| b.name == c.name) {
                Some(b) if b.wall_s <= c.wall_s => {}
                Some(b) => *b = c,
                None => best.push(c),
            }
        }
    }
    dispatcher.set_schedule(Schedule::Dynamic);
    Ok(Record {
        layout: layout(ranks, slots),
        ranks,
        slots,
        cases: best,
        master_s_per_evaluation: master,
        evaluation_s: sample,
    })
}

/// How many of `n` items of a dynamic list went to other ranks, at most: all but rank 0's
/// share (the transport's time is divided by it, so the cost per item is not understated).
fn remote_items(dispatcher: &Dispatcher, n: usize) -> usize {
    let remote = dispatcher.slots() - dispatcher.local_slots();
    n * remote / dispatcher.slots().max(1)
}

fn layout(ranks: usize, slots: usize) -> String {
    if ranks == 0 {
        format!("threads only ({slots})")
    } else {
        format!("{ranks} rank(s), {slots} thread(s) in all")
    }
}

/// Runs the bench on this process's dispatcher (under MPI) or on a local one with `workers`
/// threads, appends the record to `out` and returns the summary of every record there.
pub fn run(
    backend: CosimBackend,
    installed: Option<Arc<Dispatcher>>,
    workers: usize,
    particles: usize,
    rounds: usize,
    out: &Path,
) -> anyhow::Result<String> {
    let backend = Arc::new(backend);
    let record = match installed {
        Some(d) => measure(&backend, &d, d.ranks(), particles, rounds)?,
        None => {
            let d = Dispatcher::new(backend.clone(), workers, &[], Schedule::Dynamic);
            measure(&backend, &d, 0, particles, rounds)?
        }
    };
    let mut records: Vec<Record> = experiments::rundir::load_json(out)?.unwrap_or_default();
    records.retain(|r| r.layout != record.layout);
    records.push(record);
    experiments::rundir::save_json(out, &records)?;
    Ok(summary(&records))
}

/// The table of `records`, the MPI overhead, the schedules' efficiency and the model.
pub fn summary(records: &[Record]) -> String {
    let mut s =
        String::from("layout                           case      evaluations/s  efficiency\n");
    for r in records {
        for c in &r.cases {
            let eff = c.busy_s.map_or("-".to_string(), |b| {
                format!("{:.3}", b / (c.wall_s * r.slots as f64))
            });
            s += &format!(
                "{:<32} {:<8} {:>14.2}  {eff:>10}\n",
                r.layout,
                c.name,
                c.rate()
            );
        }
    }
    // The worker time lost to handing items out over MPI: what dynamic scheduling leaves idle
    // on the ranks beyond what it leaves idle on threads (the same items, the same tail).
    // Robust on a shared machine, unlike the ratio of wall times, which is printed beside it.
    let dynamic = |r: &Record| r.cases.iter().find(|c| c.name == "dynamic").cloned();
    let efficiency = |c: &Case, slots: usize| c.busy_s.unwrap_or(0.0) / (c.wall_s * slots as f64);
    let baseline = records
        .iter()
        .find(|r| r.ranks == 0)
        .and_then(|r| Some(efficiency(&dynamic(r)?, r.slots)));
    for r in records.iter().filter(|r| r.ranks >= 2) {
        let (Some(d), Some(base)) = (dynamic(r), baseline) else {
            continue;
        };
        let here = efficiency(&d, r.slots);
        s += &format!(
            "MPI overhead at {}: {:.2} % of the worker time (dynamic efficiency {here:.3} vs {base:.3} on threads only)   [target <= 2 %]\n",
            r.layout,
            100.0 * (base - here),
        );
        if let Some(threads) = r.cases.iter().find(|c| c.name == "threads").map(Case::rate) {
            s += &format!(
                "  wall time vs {} threads on rank 0 in the same sitting: {:+.1} % (a shared machine moves this one)\n",
                r.slots,
                100.0 * (threads / d.rate() - 1.0)
            );
        }
    }
    let master = records
        .iter()
        .filter_map(|r| r.master_s_per_evaluation)
        .fold(None, |m: Option<f64>, x| Some(m.map_or(x, |m| m.max(x))));
    let sample: Vec<f64> = records
        .iter()
        .find(|r| r.ranks == 0)
        .or(records.first())
        .map(|r| r.evaluation_s.clone())
        .unwrap_or_default();
    if !sample.is_empty() {
        s += &cost_line(&sample);
        if let Some(m) = master {
            s += &format!(
                "master's cost per evaluation: {:.1} us ({:.3} % of the mean evaluation)\n",
                m * 1e6,
                100.0 * m / mean(&sample)
            );
        }
        s += &model_lines(&sample, master.unwrap_or(0.0));
    }
    s
}

fn mean(x: &[f64]) -> f64 {
    x.iter().sum::<f64>() / x.len().max(1) as f64
}

fn cost_line(sample: &[f64]) -> String {
    let mut sorted = sample.to_vec();
    sorted.sort_by(f64::total_cmp);
    let q = |p: f64| sorted[((sorted.len() - 1) as f64 * p).round() as usize];
    let m = mean(sample);
    let sd = (sample.iter().map(|t| (t - m).powi(2)).sum::<f64>() / sample.len() as f64).sqrt();
    format!(
        "per-evaluation cost (s, {} evaluations): mean {m:.3}, sd {sd:.3} (cv {:.2}), min {:.3}, median {:.3}, p90 {:.3}, max {:.3}\n",
        sample.len(),
        sd / m,
        q(0.0),
        q(0.5),
        q(0.9),
        q(1.0)
    )
}

/// The paper's campaign: 18 runs of 300 iterations, 100 particles, best re-evaluation.
pub const PAPER_CAMPAIGN: CampaignShape = CampaignShape {
    runs: 18,
    iterations: 300,
    particles: 100,
    reevaluate: true,
};

fn model_lines(sample: &[f64], master_s: f64) -> String {
    let mut s = String::from("model of the paper's campaign (18 runs x 300 iterations x 100 particles, bests re-evaluated):\n");
    for cores in [64, 512] {
        for side_by_side in [1, 6, 18] {
            let p = simulate(&PAPER_CAMPAIGN, cores, side_by_side, sample, master_s);
            s += &format!(
                "  {cores:>3} cores, {side_by_side:>2} run(s) at once: {:>6.1} h, efficiency {:.3}\n",
                p.wall_s / 3600.0,
                p.efficiency
            );
        }
    }
    s
}
