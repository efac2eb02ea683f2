//! Worker threads: one [`Problem::Worker`] per thread, particles handed out from a shared
//! queue (so a slow episode does not hold up the others), results put back by particle index
//! (so the number of threads never changes the outcome).
//!
//! The solver evaluates a swarm only through [`with_workers`] and [`Evaluator::evaluate`]
//! (`solver.rs`, `Solver::drive` and `Iterations::iterate`): the one place another way of
//! spreading evaluations would go.

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{channel, Receiver, Sender};
use std::sync::Mutex;

use crate::error::{BoxError, PsoError};
use crate::problem::{EvalContext, Problem};

struct Job {
    x: Vec<f64>,
    ctx: EvalContext,
}

enum Message {
    Ready,
    StartFailed(BoxError),
    Done {
        particle: usize,
        result: Result<(f64, Vec<f64>), BoxError>,
    },
    Panicked {
        ctx: Option<EvalContext>,
        message: String,
    },
}

/// The solver's handle on the running workers.
pub(crate) struct Evaluator<'a> {
    jobs: Option<Sender<Job>>,
    results: Receiver<(usize, Message)>,
    abort: &'a AtomicBool,
    seed: u64,
}

impl Evaluator<'_> {
    /// The fitness and auxiliary figures of each position of iteration `iteration`, indexed
    /// like `positions`.
    pub(crate) fn evaluate(
        &mut self,
        iteration: usize,
        positions: &[Vec<f64>],
    ) -> Result<(Vec<f64>, Vec<Vec<f64>>), PsoError> {
        let jobs = self.jobs.as_ref().expect("evaluator is open");
        for (particle, x) in positions.iter().enumerate() {
            let ctx = EvalContext {
                seed: self.seed,
                iteration,
                particle,
            };
            // A send fails only when every worker has exited, which a message explains below.
            let _ = jobs.send(Job { x: x.clone(), ctx });
        }
        let mut fitness = vec![f64::NAN; positions.len()];
        let mut aux = vec![Vec::new(); positions.len()];
        for _ in 0..positions.len() {
            let (worker, message) = self.results.recv().expect("workers outlive the evaluator");
            match message {
                Message::Done {
                    particle,
                    result: Ok((f, a)),
                } => {
                    fitness[particle] = f;
                    aux[particle] = a;
                }
                Message::Done {
                    particle,
                    result: Err(source),
                } => {
                    return Err(self.fail(PsoError::Evaluation {
                        iteration,
                        particle,
                        source,
                    }))
                }
                Message::Panicked { ctx, message } => {
                    return Err(self.fail(PsoError::WorkerPanic {
                        worker,
                        iteration: ctx.map(|c| c.iteration),
                        particle: ctx.map(|c| c.particle),
                        message,
                    }))
                }
                Message::Ready | Message::StartFailed(_) => unreachable!("handshake is over"),
            }
        }
        Ok((fitness, aux))
    }

    /// Waits for every worker's first message: each must exist before the first particle is
    /// handed out, so that a broken setup fails at once with the worker's own error (the first
    /// one, when several fail).
    fn handshake(&mut self, workers: usize) -> Option<PsoError> {
        let mut start_error = None;
        for _ in 0..workers {
            match self.results.recv().expect("workers answer the handshake") {
                (_, Message::Ready) => {}
                (worker, Message::StartFailed(source)) => {
                    start_error.get_or_insert(PsoError::WorkerStart { worker, source });
                }
                (worker, Message::Panicked { message, .. }) => {
                    start_error.get_or_insert(PsoError::WorkerPanic {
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

    fn fail(&mut self, error: PsoError) -> PsoError {
        // Queued jobs are skipped, and dropping the sender lets idle workers exit.
        self.abort.store(true, Ordering::SeqCst);
        self.jobs = None;
        error
    }
}

/// Starts `workers` threads, each with its own worker, runs `body` with an [`Evaluator`] on
/// them, and joins them.
pub(crate) fn with_workers<P, R>(
    problem: &P,
    workers: usize,
    seed: u64,
    body: impl FnOnce(&mut Evaluator<'_>) -> Result<R, PsoError>,
) -> Result<R, PsoError>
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
        let mut evaluator = Evaluator {
            jobs: Some(job_tx),
            results: res_rx,
            abort: &abort,
            seed,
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

fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        s.to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "(non-string panic payload)".to_string()
    }
}
