//! The speed benchmark of the co-simulation: episodes per second and simulated seconds per
//! wall-clock second, for a number of worker threads (each with its own runner, as in training).

use std::time::Instant;

use crate::config::RunConfig;
use crate::episode::{Backend, EpisodeRunner, EpisodeSpec};
use crate::world::World;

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
    let weights = p.len() - crate::config::LEARNED_GAINS;
    let mut rng = pso::seed::rng(&[u64::from_be_bytes(*b"bench.pa")]);
    for w in &mut p[..weights] {
        *w = 0.1 * pso::seed::unit(&mut rng) - 0.05;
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
                        let spec = EpisodeSpec::from_config(config, e as u64);
                        sim += runner.run(params, world, &spec)?.recording.duration_s;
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
