//! Worker threads, the built-in [`Executor`]: one [`Problem::Worker`] per thread, particles
//! handed out from a shared queue (so a slow episode does not hold up the others), results put
//! back by particle index (so the number of threads never changes the outcome).
//!
//! The solver evaluates a swarm only through an [`Executor`] (`solver.rs`,
//! `Iterations::iterate`); [`with_threads`] is the one it makes itself.

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{channel, Receiver, Sender};
use std::sync::Mutex;

use crate::error::{panic_message, BoxError, OptimError};
use crate::executor::{Batch, Evaluated, Executor};
use crate::problem::{EvalContext, Problem};

struct Job {
    x: Vec<f64>,
    ctx: EvalContext,
    /// Which batch of [`Executor::evaluate_all`] the position belongs to.
    block: usize,
}

enum Message {
    Ready,
    StartFailed(BoxError),
    Done {
        block: usize,
        particle: usize,
        result: Result<(f64, Vec<f64>), BoxError>,
    },
    Panicked {
        ctx: Option<EvalContext>,
        message: String,
    },
}

/// The running worker threads of [`with_threads`].
pub struct Threads<'a> {
    jobs: Option<Sender<Job>>,
    results: Receiver<(usize, Message)>,
    abort: &'a AtomicBool,
}

impl Executor for Threads<'_> {
    fn evaluate(&mut self, batch: &Batch<'_>) -> Result<Evaluated, OptimError> {
        let mut all = self.evaluate_all(std::slice::from_ref(batch))?;
        Ok(all.pop().expect("one batch in, one result out"))
    }

    /// Queues every position of every batch at once, so no worker idles between batches.
    fn evaluate_all(&mut self, batches: &[Batch<'_>]) -> Result<Vec<Evaluated>, OptimError> {
        let jobs = self.jobs.as_ref().expect("evaluator is open");
        let mut out = Vec::with_capacity(batches.len());
        let mut pending = 0;
        for (block, batch) in batches.iter().enumerate() {
            for (particle, x) in batch.positions.iter().enumerate() {
                let ctx = batch.context(particle);
                // A send fails only when every worker has exited, which a message explains below.
                let _ = jobs.send(Job {
                    x: x.clone(),
                    ctx,
                    block,
                });
            }
            pending += batch.positions.len();
            out.push(Evaluated {
                fitness: vec![f64::NAN; batch.positions.len()],
                aux: vec![Vec::new(); batch.positions.len()],
            });
        }
        for _ in 0..pending {
            let (worker, message) = self.results.recv().expect("workers outlive the evaluator");
            match message {
                Message::Done {
                    block,
                    particle,
                    result: Ok((f, a)),
                } => {
                    out[block].fitness[particle] = f;
                    out[block].aux[particle] = a;
                }
                Message::Done {
                    block,
                    particle,
                    result: Err(source),
                } => {
                    return Err(self.fail(OptimError::Evaluation {
                        iteration: batches[block].iteration,
                        particle,
                        source,
                    }))
                }
                Message::Panicked { ctx, message } => {
                    return Err(self.fail(OptimError::WorkerPanic {
                        worker,
                        iteration: ctx.map(|c| c.iteration),
                        particle: ctx.map(|c| c.particle),
                        message,
                    }))
                }
                Message::Ready | Message::StartFailed(_) => unreachable!("handshake is over"),
            }
        }
        Ok(out)
    }
}

impl Threads<'_> {
    /// Waits for every worker's first message: each must exist before the first particle is
    /// handed out, so that a broken setup fails at once with the worker's own error (the first
    /// one, when several fail).
    fn handshake(&mut self, workers: usize) -> Option<OptimError> {
        let mut start_error = None;
        for _ in 0..workers {
            match self.results.recv().expect("workers answer the handshake") {
                (_, Message::Ready) => {}
                (worker, Message::StartFailed(source)) => {
                    start_error.get_or_insert(OptimError::WorkerStart { worker, source });
                }
                (worker, Message::Panicked { message, .. }) => {
                    start_error.get_or_insert(OptimError::WorkerPanic {
                        worker,
                        iteration: None,
                        particle: None,
                        message,
                    });
                }
                (_, Message::Done { .. }) => unreachable!("no job was sent yet"),
            }
        }
        start_error
    }

    fn fail(&mut self, error: OptimError) -> OptimError {
        // Queued jobs are skipped, and dropping the sender lets idle workers exit.
        self.abort.store(true, Ordering::SeqCst);
        self.jobs = None;
        error
    }
}

/// Starts `workers` threads, each with its own [`Problem::Worker`] made on that thread, runs
/// `body` with them as an [`Executor`], and joins them. A worker that cannot start fails the
/// call with its own error before `body` runs.
pub fn with_threads<P, R>(
    problem: &P,
    workers: usize,
    body: impl FnOnce(&mut Threads<'_>) -> Result<R, OptimError>,
) -> Result<R, OptimError>
where
    P: Problem,
{
    let abort = AtomicBool::new(false);
    let (job_tx, job_rx) = channel::<Job>();
    let job_rx = Mutex::new(job_rx);
    let (res_tx, res_rx) = channel::<(usize, Message)>();
    std::thread::scope(|scope| {
        for w in 0..workers {
            let (job_rx, res_tx, abort) = (&job_rx, res_tx.clone(), &abort);
            std::thread::Builder::new()
                .name(format!("pso-worker-{w}"))
                .spawn_scoped(scope, move || {
                    worker_loop(problem, w, job_rx, &res_tx, abort)
                })
                .expect("spawn a PSO worker thread");
        }
        drop(res_tx);
        let mut evaluator = Threads {
            jobs: Some(job_tx),
            results: res_rx,
            abort: &abort,
        };
        let start_error = evaluator.handshake(workers);
        let result = match start_error {
            Some(e) => Err(evaluator.fail(e)),
            None => body(&mut evaluator),
        };
        evaluator.abort.store(true, Ordering::SeqCst);
        evaluator.jobs = None;
        result
    })
}

fn worker_loop<P: Problem>(
    problem: &P,
    index: usize,
    jobs: &Mutex<Receiver<Job>>,
    results: &Sender<(usize, Message)>,
    abort: &AtomicBool,
) {
    let send = |m: Message| {
        // The evaluator may have stopped listening after an error elsewhere: nothing to do.
        let _ = results.send((index, m));
    };
    let mut worker = match catch_unwind(AssertUnwindSafe(|| problem.make_worker(index))) {
        Ok(Ok(w)) => {
            send(Message::Ready);
            w
        }
        Ok(Err(e)) => return send(Message::StartFailed(Box::new(e))),
        Err(payload) => {
            return send(Message::Panicked {
                ctx: None,
                message: panic_message(&*payload),
            })
        }
    };
    loop {
        // The lock is held only while waiting for the next job.
        let job = match jobs.lock() {
            Ok(rx) => rx.recv(),
            Err(_) => return,
        };
        let Ok(job) = job else { return };
        if abort.load(Ordering::SeqCst) {
            return;
        }
        let outcome = catch_unwind(AssertUnwindSafe(|| {
            problem.evaluate_aux(&mut worker, &job.x, job.ctx)
        }));
        match outcome {
            Ok(result) => send(Message::Done {
                block: job.block,
                particle: job.ctx.particle,
                result: result.map_err(|e| Box::new(e) as BoxError),
            }),
            Err(payload) => {
                // The worker's state is suspect after a panic: report and leave.
                return send(Message::Panicked {
                    ctx: Some(job.ctx),
                    message: panic_message(&*payload),
                });
            }
        }
    }
}
