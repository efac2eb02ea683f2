//! What the optimizer tests share: problems, executors, observers, the bit-identity check and
//! the determinism and bounds checks every optimizer passes.

#![allow(dead_code)]

use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};

use optim::benchmarks::rastrigin;
use optim::{
    Ars, ArsConfig, BoxError, Driver, EvalContext, IterationStats, Observer, OptimError, Optimizer,
    Problem, Progress, RunResult, RunStart, RunStatus, SearchSpace, SepCma, SepCmaConfig,
};
use rand_chacha::rand_core::RngCore;

/// A fresh directory under the system temp dir, removed on drop.
pub struct TempDir(PathBuf);

impl TempDir {
    pub fn new(name: &str) -> Self {
        static COUNTER: AtomicUsize = AtomicUsize::new(0);
        let n = COUNTER.fetch_add(1, Ordering::SeqCst);
        let dir = std::env::temp_dir().join(format!("pso-opt-{}-{name}-{n}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        TempDir(dir)
    }
    pub fn path(&self, file: &str) -> PathBuf {
        self.0.join(file)
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// The context's own noise in [0, 1).
pub fn noise(ctx: EvalContext) -> f64 {
    (ctx.rng(0).next_u64() >> 11) as f64 / (1u64 << 53) as f64
}

/// A problem from a function of the position and the evaluation context (what
/// [`optim::FnProblem`] is for a function of the position alone), returning a fitness or a
/// fitness with its auxiliary figures ([`Scored`]).
pub struct ContextFn<F>(pub F);

/// What a [`ContextFn`]'s function returns: so that recording and aux-returning problems are
/// closures too, rather than a `Problem` impl each.
pub trait Scored {
    /// The fitness and the auxiliary figures.
    fn scored(self) -> (f64, Vec<f64>);
}

impl Scored for f64 {
    /// No auxiliary figures, as [`Problem::evaluate_aux`]'s default gives.
    fn scored(self) -> (f64, Vec<f64>) {
        (self, Vec::new())
    }
}

impl Scored for (f64, Vec<f64>) {
    fn scored(self) -> (f64, Vec<f64>) {
        self
    }
}

impl<R: Scored, F: Fn(&[f64], EvalContext) -> R + Sync> Problem for ContextFn<F> {
    type Worker = ();
    type Error = std::convert::Infallible;
    fn make_worker(&self, _: usize) -> Result<(), Self::Error> {
        Ok(())
    }
    fn evaluate(&self, w: &mut (), x: &[f64], ctx: EvalContext) -> Result<f64, Self::Error> {
        self.evaluate_aux(w, x, ctx).map(|(f, _)| f)
    }
    fn evaluate_aux(
        &self,
        _: &mut (),
        x: &[f64],
        ctx: EvalContext,
    ) -> Result<(f64, Vec<f64>), Self::Error> {
        Ok((self.0)(x, ctx).scored())
    }
}

/// Rastrigin plus noise from the evaluation context, with a stateful worker that sleeps
/// unevenly (threads interleave differently from run to run) and one auxiliary figure.
pub struct Noisy;

impl Problem for Noisy {
    type Worker = u64;
    type Error = std::convert::Infallible;
    fn make_worker(&self, _index: usize) -> Result<u64, Self::Error> {
        Ok(0)
    }
    fn evaluate(&self, w: &mut u64, x: &[f64], ctx: EvalContext) -> Result<f64, Self::Error> {
        self.evaluate_aux(w, x, ctx).map(|(f, _)| f)
    }
    fn evaluate_aux(
        &self,
        worker: &mut u64,
        x: &[f64],
        ctx: EvalContext,
    ) -> Result<(f64, Vec<f64>), Self::Error> {
        *worker += 1;
        if (*worker).is_multiple_of(5) {
            std::thread::sleep(std::time::Duration::from_micros(150));
        }
        let e = noise(ctx);
        Ok((rastrigin(x) + 0.5 * e, vec![e]))
    }
}

pub fn bits(values: &[f64]) -> Vec<u64> {
    values.iter().map(|v| v.to_bits()).collect()
}

pub fn history_bits(h: &[IterationStats]) -> Vec<Vec<u64>> {
    h.iter()
        .map(|s| {
            let mut row = vec![
                s.iteration as u64,
                s.min.to_bits(),
                s.mean.to_bits(),
                s.max.to_bits(),
                s.best_so_far.to_bits(),
                s.evaluations,
            ];
            row.extend(bits(&s.aux_mean));
            row
        })
        .collect()
}

/// Two results are the same run, bit for bit.
pub fn assert_identical(a: &RunResult, b: &RunResult) {
    assert_eq!(history_bits(&a.history), history_bits(&b.history));
    assert_eq!(bits(&a.best_position), bits(&b.best_position));
    assert_eq!(a.best_fitness.to_bits(), b.best_fitness.to_bits());
    assert_eq!(a.evaluations, b.evaluations);
    assert_eq!(a.state.positions.len(), b.state.positions.len());
    for (x, y) in a.state.positions.iter().zip(&b.state.positions) {
        assert_eq!(bits(x), bits(y));
    }
    for (x, y) in a.state.velocities.iter().zip(&b.state.velocities) {
        assert_eq!(bits(x), bits(y));
    }
}

/// Raises the stop flag once iteration `at` has been observed.
pub struct StopAt {
    pub at: usize,
    pub flag: Arc<AtomicBool>,
}

impl StopAt {
    /// A stop flag for a run, and the observer that raises it after iteration `at`.
    pub fn flag(at: usize) -> (Arc<AtomicBool>, StopAt) {
        let flag = Arc::new(AtomicBool::new(false));
        (flag.clone(), StopAt { at, flag })
    }
}

/// A problem's error: the simulator crashed.
#[derive(Debug, thiserror::Error)]
#[error("simulator crashed")]
pub struct Crash;

impl Observer for StopAt {
    fn on_iteration(&mut self, p: &Progress<'_>) -> Result<(), BoxError> {
        if p.stats.iteration == self.at {
            self.flag.store(true, Ordering::SeqCst);
        }
        Ok(())
    }
}

/// What an observer sees of a run: its starts (first iteration, restored history, the run's
/// particles and iterations), every iteration with the run's total, the latest
/// recommendation, and how many runs finished.
#[derive(Default)]
pub struct Watch {
    pub starts: Vec<(usize, usize, usize, usize)>,
    pub iterations: Vec<IterationStats>,
    pub totals: Vec<usize>,
    pub recommendation: Vec<f64>,
    pub finished: usize,
}

impl Observer for Watch {
    fn on_start(&mut self, s: &RunStart<'_>) -> Result<(), BoxError> {
        self.starts.push((
            s.start_iteration,
            s.history.len(),
            s.config.particles,
            s.config.iterations,
        ));
        Ok(())
    }
    fn on_iteration(&mut self, p: &Progress<'_>) -> Result<(), BoxError> {
        self.iterations.push(p.stats.clone());
        self.totals.push(p.total_iterations);
        self.recommendation = p.recommendation.to_vec();
        Ok(())
    }
    fn on_finish(&mut self, _: &RunResult) -> Result<(), BoxError> {
        self.finished += 1;
        Ok(())
    }
}

/// 1 vs 2 threads, an executor of its own, a stop + resume (on another thread count) and a
/// resume from a torn newest checkpoint all give the uninterrupted run, bit for bit; the final
/// checkpoints agree.
pub fn check_determinism<O: Optimizer + Clone>(fresh: impl Fn() -> O, iterations: usize) {
    let dir = TempDir::new("determinism");
    let one = Driver::new(fresh(), iterations).run(&Noisy).unwrap();
    let full_path = dir.path("full.json");
    let two = Driver::new(fresh(), iterations)
        .with_workers(2)
        .with_checkpoint(&full_path)
        .run(&Noisy)
        .unwrap();
    assert_identical(&one, &two);
    let mut backwards = Backwards::default();
    let other = Driver::new(fresh(), iterations)
        .run_on(&mut backwards)
        .unwrap();
    assert_identical(&one, &other);

    let cut = dir.path("cut.json");
    let at = iterations / 2;
    let (flag, stop) = StopAt::flag(at);
    let stopped = Driver::new(fresh(), iterations)
        .with_checkpoint(&cut)
        .with_stop_flag(flag)
        .with_observer(stop)
        .run(&Noisy)
        .unwrap();
    assert_eq!(
        stopped.status,
        RunStatus::Stopped {
            next_iteration: at + 1
        }
    );
    let mut resumed_driver = Driver::new(fresh(), iterations).with_workers(2);
    let resumed = resumed_driver.resume(&Noisy, &cut).unwrap();
    assert_eq!(resumed.status, RunStatus::Finished);
    assert_identical(&one, &resumed);
    assert_eq!(
        std::fs::read(&full_path).unwrap(),
        std::fs::read(&cut).unwrap(),
        "final checkpoints differ"
    );

    // A torn newest checkpoint gives way to the previous one: the run repeats an iteration and
    // ends where the uninterrupted one does.
    let torn = dir.path("torn.json");
    let (flag, stop) = StopAt::flag(at);
    Driver::new(fresh(), iterations)
        .with_checkpoint(&torn)
        .with_stop_flag(flag)
        .with_observer(stop)
        .run(&Noisy)
        .unwrap();
    let bytes = std::fs::read(&torn).unwrap();
    std::fs::write(&torn, &bytes[..bytes.len() / 3]).unwrap();
    let resumed = Driver::new(fresh(), iterations)
        .resume(&Noisy, &torn)
        .unwrap();
    assert_identical(&one, &resumed);
}

/// Evaluates each batch backwards on the calling thread with a worker that has a history
/// (what a remote process with its own history does), through `Executor::evaluate_all`'s
/// default (one batch after the other); counts the batches.
#[derive(Default)]
pub struct Backwards {
    pub worker: u64,
    pub batches: usize,
}

impl optim::Executor for Backwards {
    fn evaluate(&mut self, batch: &optim::Batch<'_>) -> Result<optim::Evaluated, OptimError> {
        self.batches += 1;
        let n = batch.positions.len();
        let mut out = optim::Evaluated {
            fitness: vec![0.0; n],
            aux: vec![Vec::new(); n],
        };
        for k in (0..n).rev() {
            let (f, a) = Noisy
                .evaluate_aux(&mut self.worker, &batch.positions[k], batch.context(k))
                .unwrap();
            out.fitness[k] = f;
            out.aux[k] = a;
        }
        Ok(out)
    }
}

/// A problem that records every evaluated position into `seen`.
pub fn recording(seen: &Mutex<Vec<Vec<f64>>>) -> impl Problem + '_ {
    ContextFn(move |x: &[f64], _: EvalContext| {
        seen.lock().unwrap().push(x.to_vec());
        // The optimum lies far outside the box, above every upper bound.
        -x.iter().sum::<f64>()
    })
}

/// The optimizers built from their settings, a space, a start and an optional scale (ARS and
/// sep-CMA-ES), so that one piece of test code builds either.
pub trait FromSettings: Optimizer + Sized {
    /// The settings.
    type Config: Default;
    /// The optimizer's `new`.
    fn build(
        config: Self::Config,
        space: SearchSpace,
        start: Vec<f64>,
        scale: Option<Vec<f64>>,
    ) -> Result<Self, OptimError>;
}

/// Implements [`FromSettings`] for optimizers whose `new` takes exactly those arguments.
macro_rules! from_settings {
    ($($optimizer:ident: $config:ty),*) => {
        $(
            impl FromSettings for $optimizer {
                type Config = $config;
                fn build(
                    config: $config,
                    space: SearchSpace,
                    start: Vec<f64>,
                    scale: Option<Vec<f64>>,
                ) -> Result<Self, OptimError> {
                    $optimizer::new(config, space, start, scale)
                }
            }
        )*
    };
}

from_settings!(Ars: ArsConfig, SepCma: SepCmaConfig);

/// The optimizer of `config` on the benchmarks' box of `dim` dimensions, [-5.12, 5.12] each,
/// from a start at 3 in each.
pub fn on_benchmark_box<O: FromSettings>(config: O::Config, dim: usize) -> O {
    let space = SearchSpace::uniform(dim, -5.12, 5.12).unwrap();
    O::build(config, space, vec![3.0; dim], None).unwrap()
}

/// Why the optimizer refuses its default settings changed by `change`, with this start and
/// scale on a box of 2 dimensions.
pub fn refusal<O: FromSettings>(
    change: fn(&mut O::Config),
    start: Vec<f64>,
    scale: Option<Vec<f64>>,
) -> String {
    let mut config = O::Config::default();
    change(&mut config);
    let space = SearchSpace::uniform(2, -1.0, 1.0).unwrap();
    O::build(config, space, start, scale)
        .err()
        .expect("the settings are refused")
        .to_string()
}

/// Runs the optimizer of `config` for 30 iterations on a box whose optimum lies outside it
/// (above every upper bound), and checks that every evaluated position and the recommendation
/// stay inside, that the search did press against the bounds, and that it climbed.
pub fn check_bounds<O: FromSettings>(name: &str, config: O::Config) {
    let lower = vec![-1.0, 0.0, 10.0];
    let upper = vec![1.0, 0.5, 10.001];
    let space = SearchSpace::new(lower.clone(), upper.clone()).unwrap();
    let inside = |x: &[f64]| (0..3).all(|d| (lower[d]..=upper[d]).contains(&x[d]));
    let seen = Mutex::default();
    let start = vec![0.0, 0.25, 10.0005];
    let mut driver = Driver::new(O::build(config, space, start, None).unwrap(), 30);
    driver.run(&recording(&seen)).unwrap();
    let result = driver.optimizer().recommendation().to_vec();
    let seen: Vec<Vec<f64>> = seen.into_inner().unwrap();
    assert!(
        seen.iter().all(|x| inside(x)),
        "{name}: a position left the box"
    );
    // Many positions are on the bound.
    let on_upper = seen.iter().filter(|x| x[0] == upper[0]).count();
    assert!(
        on_upper > seen.len() / 4,
        "{name}: {on_upper} of {}",
        seen.len()
    );
    assert!(inside(&result), "{name}: {result:?}");
    assert!(result[0] > 0.9, "{name} did not climb: {result:?}");
}
