//! The speed benchmark of the co-simulation: episodes per second and simulated seconds per
//! wall-clock second, for a number of worker threads (each with its own runner, as in training).

use std::time::Instant;

use crate::config::RunConfig;
use cosim::{EpisodeRunner, World};

use crate::backend::{episode_spec, Backend};

/// What one benchmark case measured.
#[derive(Debug, Clone, PartialEq)]
pub struct BenchResult {
    /// Worker threads.
    pub workers: usize,
    /// Episodes run.
    pub episodes: usize,
    /// Wall-clock time, s (runner creation included: one per worker, as in a training run).
    pub wall_s: f64,
    /// Simulated time of all episodes, s.
    pub simulated_s: f64,
    /// CPU time the worker threads used, s: less disturbed than the wall time by other
    /// processes on a shared machine.
    pub cpu_s: f64,
}

impl BenchResult {
    /// Episodes per wall-clock second.
    pub fn episodes_per_s(&self) -> f64 {
        self.episodes as f64 / self.wall_s
    }

    /// Simulated seconds per wall-clock second.
    pub fn realtime_factor(&self) -> f64 {
        self.simulated_s / self.wall_s
    }

    /// CPU milliseconds per simulated second.
    pub fn cpu_ms_per_simulated_s(&self) -> f64 {
        1e3 * self.cpu_s / self.simulated_s
    }
}

/// CPU time of the calling thread, s.
fn thread_cpu_s() -> f64 {
    let mut t = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: clock_gettime writes the timespec we own.
    unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut t) };
    t.tv_sec as f64 + 1e-9 * t.tv_nsec as f64
}

/// A benchmark parameter vector: the open loop with network weights drawn in +-0.05 (like the
/// first swarm), so the network is evaluated and the robot walks.
pub fn bench_params<B: Backend>(backend: &B, config: &RunConfig) -> Vec<f64> {
    let mut p = backend.open_loop_params(config);
    let weights = config.base_controller().weight_count();
    let mut rng = seeds::rng(&[u64::from_be_bytes(*b"bench.pa")]);
    for w in &mut p[..weights] {
        *w = 0.1 * seeds::unit(&mut rng) - 0.05;
    }
    p
}

/// Runs `episodes` episodes of `params` in `world` on `workers` threads (episode `e` on thread
/// `e % workers`, seed `e`).
pub fn run<B: Backend>(
    backend: &B,
    config: &RunConfig,
    params: &[f64],
    world: &World,
    episodes: usize,
    workers: usize,
) -> anyhow::Result<BenchResult> {
    let workers = workers.max(1);
    let started = Instant::now();
    let simulated: anyhow::Result<Vec<(f64, f64)>> = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..workers)
            .map(|w| {
                scope.spawn(move || -> anyhow::Result<(f64, f64)> {
                    let cpu = thread_cpu_s();
                    let mut runner = backend.make_runner(w, config)?;
                    let mut sim = 0.0;
                    for e in (w..episodes).step_by(workers) {
                        let spec = episode_spec(config, e as u64);
                        sim += runner.run(params, world, &spec)?.recording.duration_s();
                    }
                    Ok((sim, thread_cpu_s() - cpu))
                })
            })
            .collect();
        handles
            .into_iter()
            .map(|h| h.join().expect("a benchmark thread panicked"))
            .collect()
    });
    let simulated = simulated?;
    Ok(BenchResult {
        workers,
        episodes,
        wall_s: started.elapsed().as_secs_f64(),
        simulated_s: simulated.iter().map(|s| s.0).sum(),
        cpu_s: simulated.iter().map(|s| s.1).sum(),
    })
}

/// What `orchestrate bench` measures: episodes of `config` in `world`, for each controller
/// with 1 and 2 workers.
#[derive(Debug, Clone)]
pub struct BenchSetup {
    /// Episodes per case.
    pub episodes: usize,
    /// The world.
    pub world: World,
    /// Repetitions of every case (the fastest counts: the machine may be shared).
    pub rounds: usize,
    /// Episode settings (its `episode.duration_s` is each episode's simulated time).
    pub config: RunConfig,
}

/// The worker counts of every controller's cases.
pub const BENCH_WORKERS: [usize; 2] = [1, 2];

/// The fastest round of every case, in the order native 1, FMU 1, native 2, FMU 2 workers.
#[derive(Debug, Clone)]
pub struct BenchTable {
    /// (controller, result) per case.
    pub cases: Vec<(&'static str, BenchResult)>,
}

impl BenchTable {
    /// The case of `controller` with `workers`.
    pub fn case(&self, controller: &str, workers: usize) -> Option<&BenchResult> {
        self.cases
            .iter()
            .find(|(name, r)| *name == controller && r.workers == workers)
            .map(|(_, r)| r)
    }
}

impl BenchSetup {
    /// Runs every case `rounds` times (at least once), interleaved, and keeps the fastest of
    /// each.
    ///
    /// `both_fmus` (the controller FMU next to the plant FMU) adds the cases `fmu+plant`.
    pub fn run<B: Backend>(
        &self,
        native: &B,
        fmu: &B,
        both_fmus: Option<&B>,
    ) -> anyhow::Result<BenchTable> {
        let params = bench_params(native, &self.config);
        let mut cases: Vec<(&'static str, &B, usize)> = BENCH_WORKERS
            .iter()
            .flat_map(|&w| [("native", native, w), ("fmu", fmu, w)])
            .collect();
        if let Some(both) = both_fmus {
            cases.extend(BENCH_WORKERS.iter().map(|&w| ("fmu+plant", both, w)));
        }
        let mut best: Vec<Option<BenchResult>> = vec![None; cases.len()];
        // Rounds interleave the cases, so a burst of load on the shared machine hits all alike.
        for _ in 0..self.rounds.max(1) {
            for (k, (_, backend, workers)) in cases.iter().enumerate() {
                let r = run(
                    *backend,
                    &self.config,
                    &params,
                    &self.world,
                    self.episodes,
                    *workers,
                )?;
                if best[k].as_ref().is_none_or(|b| r.wall_s < b.wall_s) {
                    best[k] = Some(r);
                }
            }
        }
        Ok(BenchTable {
            cases: cases
                .iter()
                .zip(best)
                .map(|((name, _, _), r)| (*name, r.expect("one round at least")))
                .collect(),
        })
    }
}
