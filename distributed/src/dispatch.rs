//! Rank 0's dispatcher: one queue of work items for this process's threads and every other
//! rank. Items are handed out one at a time on request (dynamic scheduling: a slow episode
//! holds up one worker, not a block of them) and their outcomes put back by index, so a job
//! list's answer never depends on how many ranks and threads shared it. Several job lists may
//! be in the queue at once (from several threads), which lets independent runs fill each
//! other's idle workers.
//!
//! The dispatcher knows nothing of MPI: a transport (the MPI layer) takes items for the other
//! ranks with [`Dispatcher::take_remote`] and gives their outcomes back with
//! [`Ticket::complete`]. Without one, it is a pool of local threads.

use std::collections::{HashMap, VecDeque};
use std::ops::Range;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::{Arc, Condvar, Mutex, MutexGuard, RwLock};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use cosim::CosimBackend;
use experiments::config::RunConfig;
use experiments::jobs::Job;
use experiments::WorldResult;

use super::work::{ConfigId, Outcome, Work, WorkRunner};

/// How items are handed to workers.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
pub enum Schedule {
    /// One item at a time to whichever worker is free (the default).
    #[default]
    Dynamic,
    /// Fixed contiguous blocks: item `i` of `n` to worker slot `i * slots / n` (for comparison
    /// in `bench --mpi`).
    Static,
}

/// What one worker slot (a thread of some rank) is, for the static schedule and the figures.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RankSlots {
    /// The rank.
    pub rank: usize,
    /// Its worker threads.
    pub threads: usize,
}

/// The dispatcher; see the module documentation.
pub struct Dispatcher {
    shared: Arc<Shared>,
    threads: Vec<JoinHandle<()>>,
}

struct Shared {
    queue: Mutex<Queue>,
    /// Local threads wait here for items.
    ready: Condvar,
    configs: RwLock<Configs>,
    schedule: Mutex<Schedule>,
    /// Slot ranges: `slots[0]` are this process's threads, `slots[k]` rank k's.
    slots: Vec<Range<usize>>,
    /// Woken when items arrive (the transport's thread).
    transport: Mutex<Option<std::thread::Thread>>,
    /// Seconds the transport spent handing out items and taking in outcomes.
    transport_s: Mutex<f64>,
}

#[derive(Default)]
struct Configs {
    by_text: HashMap<String, ConfigId>,
    list: Vec<(Arc<RunConfig>, Arc<str>)>,
}

#[derive(Default)]
struct Queue {
    pending: VecDeque<Ticket>,
    next_id: u64,
    closed: bool,
}

/// One work item in the queue or on its way to a rank.
pub struct Ticket {
    /// Unique in this dispatcher (the wire's reference to it).
    pub id: u64,
    /// Its configuration.
    pub config: ConfigId,
    /// The item.
    pub work: Work,
    slot: usize,
    index: usize,
    list: Arc<ListState>,
}

struct ListState {
    state: Mutex<ListProgress>,
    done: Condvar,
}

struct ListProgress {
    outcomes: Vec<Option<Outcome>>,
    seconds: Vec<f64>,
    remaining: usize,
    error: Option<String>,
}

/// A job list's outcomes with the seconds each item took on its worker.
pub struct Timed {
    /// The outcomes, in item order.
    pub outcomes: Vec<Outcome>,
    /// Seconds each item took, on the worker that ran it.
    pub seconds: Vec<f64>,
}

impl Ticket {
    /// Puts the item's outcome (or its worker's error, naming the worker) back into its list,
    /// with the seconds it took on that worker.
    pub fn complete(self, result: Result<Outcome, String>, seconds: f64) {
        let mut p = lock(&self.list.state);
        if p.error.is_none() {
            match result {
                Ok(o) => {
                    p.outcomes[self.index] = Some(o);
                    p.seconds[self.index] = seconds;
                    p.remaining -= 1;
                }
                Err(e) => p.error = Some(e),
            }
        }
        self.list.done.notify_all();
    }
}

fn lock<T>(m: &Mutex<T>) -> MutexGuard<'_, T> {
    // A worker that panicked holding a lock left plain data behind: carry on with it.
    m.lock().unwrap_or_else(|e| e.into_inner())
}

impl Dispatcher {
    /// A dispatcher with `local_threads` threads of its own (each with its runners on
    /// `backend`) and the worker threads of the other ranks in `remote` (none: threads only).
    pub fn new(
        backend: Arc<CosimBackend>,
        local_threads: usize,
        remote: &[RankSlots],
        schedule: Schedule,
    ) -> Self {
        let mut slots: Vec<Range<usize>> = Vec::with_capacity(remote.len() + 1);
        slots.push(0..local_threads);
        for r in remote {
            let start = slots.last().map_or(0, |s| s.end);
            slots.push(start..start + r.threads);
        }
        let shared = Arc::new(Shared {
            queue: Mutex::new(Queue::default()),
            ready: Condvar::new(),
            configs: RwLock::new(Configs::default()),
            schedule: Mutex::new(schedule),
            slots,
            transport: Mutex::new(None),
            transport_s: Mutex::new(0.0),
        });
        let threads = (0..local_threads)
            .map(|k| {
                let (shared, backend) = (shared.clone(), backend.clone());
                std::thread::Builder::new()
                    .name(format!("dispatch-{k}"))
                    .spawn(move || local_thread(&shared, &backend, k))
                    .expect("spawn a dispatcher thread")
            })
            .collect();
        Dispatcher { shared, threads }
    }

    /// Items in the queue, not yet handed to any worker.
    pub fn pending(&self) -> usize {
        lock(&self.shared.queue).pending.len()
    }

    /// Ranks served (1: this process only).
    pub fn ranks(&self) -> usize {
        self.shared.slots.len()
    }

    /// This process's worker threads.
    pub fn local_slots(&self) -> usize {
        self.shared.slots.first().map_or(0, |s| s.len())
    }

    /// Worker slots in all (threads of every rank).
    pub fn slots(&self) -> usize {
        self.shared.slots.last().map_or(0, |s| s.end)
    }

    /// The configuration registered as `id`, with its JSON text (what a rank is sent).
    pub fn config(&self, id: ConfigId) -> (Arc<RunConfig>, Arc<str>) {
        let configs = self
            .shared
            .configs
            .read()
            .unwrap_or_else(|e| e.into_inner());
        configs.list[id as usize].clone()
    }

    fn register(&self, config: &RunConfig) -> anyhow::Result<ConfigId> {
        let text = serde_json::to_string(config)?;
        let mut configs = self
            .shared
            .configs
            .write()
            .unwrap_or_else(|e| e.into_inner());
        if let Some(&id) = configs.by_text.get(&text) {
            return Ok(id);
        }
        let id = ConfigId::try_from(configs.list.len())?;
        configs
            .list
            .push((Arc::new(config.clone()), Arc::from(text.as_str())));
        configs.by_text.insert(text, id);
        Ok(id)
    }

    /// Runs `works` under `config` on every worker and returns their outcomes in order; the
    /// first worker error fails the list (its items still queued are dropped).
    pub fn run(&self, config: &RunConfig, works: Vec<Work>) -> anyhow::Result<Vec<Outcome>> {
        Ok(self.run_timed(config, works)?.outcomes)
    }

    /// [`Dispatcher::run`], with the seconds each item took.
    pub fn run_timed(&self, config: &RunConfig, works: Vec<Work>) -> anyhow::Result<Timed> {
        let n = works.len();
        if n == 0 {
            return Ok(Timed {
                outcomes: Vec::new(),
                seconds: Vec::new(),
            });
        }
        let id = self.register(config)?;
        let list = Arc::new(ListState {
            state: Mutex::new(ListProgress {
                outcomes: vec![None; n],
                seconds: vec![0.0; n],
                remaining: n,
                error: None,
            }),
            done: Condvar::new(),
        });
        let slots = self.slots();
        {
            let mut q = lock(&self.shared.queue);
            anyhow::ensure!(!q.closed, "the dispatcher is shut down");
            for (index, work) in works.into_iter().enumerate() {
                let id_ = q.next_id;
                q.next_id += 1;
                q.pending.push_back(Ticket {
                    id: id_,
                    config: id,
                    work,
                    slot: index * slots / n,
                    index,
                    list: list.clone(),
                });
            }
        }
        self.shared.ready.notify_all();
        self.wake_transport();
        let mut p = lock(&list.state);
        while p.remaining > 0 && p.error.is_none() {
            p = list.done.wait(p).unwrap_or_else(|e| e.into_inner());
        }
        if let Some(e) = p.error.take() {
            drop(p);
            lock(&self.shared.queue)
                .pending
                .retain(|t| !Arc::ptr_eq(&t.list, &list));
            anyhow::bail!(e);
        }
        Ok(Timed {
            outcomes: p
                .outcomes
                .iter_mut()
                .map(|o| o.take().expect("every item has its outcome"))
                .collect(),
            seconds: std::mem::take(&mut p.seconds),
        })
    }

    /// [`experiments::jobs::run_jobs`] on this dispatcher.
    pub fn run_jobs(
        &self,
        config: &RunConfig,
        jobs: &[Job<'_>],
    ) -> anyhow::Result<Vec<WorldResult>> {
        let outcomes = self.run(config, jobs.iter().map(Work::episode).collect())?;
        outcomes
            .into_iter()
            .zip(jobs)
            .map(|(o, job)| o.into_world_result(job))
            .collect()
    }

    /// A [`optim::Executor`] that evaluates a training run's batches of `config` here.
    pub fn executor<'a>(&'a self, config: &'a RunConfig) -> SwarmExecutor<'a> {
        SwarmExecutor {
            dispatcher: self,
            config,
        }
    }

    /// The next item for rank `rank` (static: one of its slots' items; dynamic: the next).
    pub fn take_remote(&self, rank: usize) -> Option<Ticket> {
        let slots = self.shared.slots.get(rank)?.clone();
        let mut q = lock(&self.shared.queue);
        let pos = match self.schedule() {
            Schedule::Dynamic => (!q.pending.is_empty()).then_some(0),
            Schedule::Static => q.pending.iter().position(|t| slots.contains(&t.slot)),
        }?;
        q.pending.remove(pos)
    }

    /// At most this many items per worker thread are on their way to a rank at once.
    pub const MAX_CREDIT_PER_THREAD: usize = 4;

    /// How many of rank `rank`'s items may be on their way at once: one per thread (dynamic:
    /// the next goes to whichever is free first), or a few (static: its items are its own
    /// anyway, so it never waits for the next).
    pub fn credit(&self, rank: usize) -> usize {
        let threads = self.shared.slots.get(rank).map_or(0, |s| s.len());
        match self.schedule() {
            Schedule::Dynamic => threads,
            Schedule::Static => Self::MAX_CREDIT_PER_THREAD * threads,
        }
    }

    /// Registers the transport's thread, woken whenever items arrive.
    pub fn set_transport(&self, thread: std::thread::Thread) {
        *lock(&self.shared.transport) = Some(thread);
    }

    fn wake_transport(&self) {
        if let Some(t) = lock(&self.shared.transport).as_ref() {
            t.unpark();
        }
    }

    /// The schedule in force.
    pub fn schedule(&self) -> Schedule {
        *lock(&self.shared.schedule)
    }

    /// Changes the schedule (between job lists: `bench --mpi` compares them).
    pub fn set_schedule(&self, schedule: Schedule) {
        *lock(&self.shared.schedule) = schedule;
    }

    /// Adds `seconds` to the transport's time (its cost per item is a figure of the bench).
    pub fn add_transport_time(&self, seconds: f64) {
        *lock(&self.shared.transport_s) += seconds;
    }

    /// Seconds the transport has spent so far.
    pub fn transport_s(&self) -> f64 {
        *lock(&self.shared.transport_s)
    }

    fn close(&mut self) {
        lock(&self.shared.queue).closed = true;
        self.shared.ready.notify_all();
        for t in self.threads.drain(..) {
            let _ = t.join();
        }
    }
}

impl Drop for Dispatcher {
    fn drop(&mut self) {
        self.close();
    }
}

fn local_thread(shared: &Shared, backend: &CosimBackend, k: usize) {
    let mut runner = WorkRunner::new(backend, k);
    loop {
        let ticket = {
            let mut q = lock(&shared.queue);
            loop {
                if q.closed {
                    return;
                }
                let pos = match *lock(&shared.schedule) {
                    Schedule::Dynamic => (!q.pending.is_empty()).then_some(0),
                    Schedule::Static => q.pending.iter().position(|t| t.slot == k),
                };
                if let Some(t) = pos.and_then(|p| q.pending.remove(p)) {
                    break t;
                }
                q = shared.ready.wait(q).unwrap_or_else(|e| e.into_inner());
            }
        };
        let config = {
            let configs = shared.configs.read().unwrap_or_else(|e| e.into_inner());
            configs.list[ticket.config as usize].0.clone()
        };
        let started = Instant::now();
        let result = catch_unwind(AssertUnwindSafe(|| {
            runner.execute(ticket.config, &config, &ticket.work)
        }));
        let seconds = started.elapsed().as_secs_f64();
        let who = format!("rank 0, thread {k}");
        match result {
            Ok(r) => ticket.complete(r.map_err(|e| format!("{who}: {e:#}")), seconds),
            Err(payload) => {
                ticket.complete(
                    Err(format!(
                        "{who} panicked: {}",
                        optim::error::panic_message(&*payload)
                    )),
                    seconds,
                );
                // The runner's state is suspect after a panic: start afresh.
                runner = WorkRunner::new(backend, k);
            }
        }
    }
}

/// The seam of the experiments: a command given [`experiments::Pool::Dispatch`] with this
/// dispatcher spreads its job lists and training runs over the ranks' threads.
impl experiments::Dispatch for Dispatcher {
    fn run_jobs(&self, config: &RunConfig, jobs: &[Job<'_>]) -> anyhow::Result<Vec<WorldResult>> {
        Dispatcher::run_jobs(self, config, jobs)
    }

    fn swarm_executor<'a>(&'a self, config: &'a RunConfig) -> Box<dyn optim::Executor + 'a> {
        Box::new(self.executor(config))
    }
}

/// The swarm's batches of one training run, evaluated by a [`Dispatcher`].
pub struct SwarmExecutor<'a> {
    dispatcher: &'a Dispatcher,
    config: &'a RunConfig,
}

impl optim::Executor for SwarmExecutor<'_> {
    fn evaluate(
        &mut self,
        batch: &optim::Batch<'_>,
    ) -> Result<optim::Evaluated, optim::OptimError> {
        let works = (0..batch.positions.len())
            .map(|k| Work::particle(batch, k))
            .collect();
        let outcomes =
            self.dispatcher
                .run(self.config, works)
                .map_err(|e| optim::OptimError::Executor {
                    source: format!("iteration {}: {e:#}", batch.iteration).into(),
                })?;
        let mut out = optim::Evaluated::default();
        for o in outcomes {
            match o {
                Outcome::Particle { fitness, aux } => {
                    out.fitness.push(fitness);
                    out.aux.push(aux);
                }
                Outcome::Episode { .. } => {
                    return Err(optim::OptimError::Executor {
                        source: "a particle got an episode's outcome".into(),
                    })
                }
            }
        }
        Ok(out)
    }
}

/// How long a transport waits between looks at its messages while items are out (short: an
/// idle remote worker waits this long at most) and while nothing is (longer: no busy loop).
pub const POLL_BUSY: Duration = Duration::from_micros(500);
/// See [`POLL_BUSY`].
pub const POLL_IDLE: Duration = Duration::from_millis(2);
