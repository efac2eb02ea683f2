//! The MPI transport (cargo feature `mpi`, rsmpi over the system's MPI): the start-up
//! handshake, rank 0's message pump that feeds the [`Dispatcher`]'s items to the other ranks,
//! and the serve loop of every other rank.
//!
//! Every MPI call is made on each process's main thread (`MPI_THREAD_FUNNELED`): on rank 0
//! the command runs on a second thread while the main thread pumps; on the others the main
//! thread relays between rank 0 and the worker threads. Waiting is a short sleep between
//! non-blocking probes ([`POLL_BUSY`], [`POLL_IDLE`]), never MPI's busy-spinning receive, so
//! an idle rank costs no core.
//!
//! Messages are `postcard`-encoded enums ([`ToRank`], [`ToRoot`]) with one tag; MPI keeps
//! the order of messages between two ranks, so a configuration always arrives before the
//! first item that needs it.

use std::collections::{HashMap, HashSet};
use std::path::Path;
use std::process::ExitCode;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{channel, Receiver, RecvTimeoutError, Sender};
use std::sync::{Arc, Mutex, RwLock};
use std::time::Instant;

use anyhow::Context;
use mpi::topology::SimpleCommunicator;
use mpi::traits::*;
use serde::{Deserialize, Serialize};

use super::dispatch::{Dispatcher, RankSlots, Schedule, Ticket, POLL_BUSY, POLL_IDLE};
use super::identity::Identity;
use super::work::{ConfigId, Outcome, Work, WorkRunner};
use cosim::CosimBackend;
use experiments::config::RunConfig;
use experiments::progress::eprint_line;
use experiments::stop;

/// Rank 0 to another rank.
#[derive(Debug, Serialize, Deserialize)]
enum ToRank {
    /// Start-up accepted.
    Welcome,
    /// Start-up refused (the reason, as rank 0 printed it).
    Refuse(String),
    /// Configuration `id`, as JSON.
    Define { id: ConfigId, json: String },
    /// An item to run.
    Work {
        ticket: u64,
        config: ConfigId,
        work: Work,
    },
    /// The command is over: finish and exit.
    Shutdown,
}

/// Another rank to rank 0.
#[derive(Debug, Serialize, Deserialize)]
enum ToRoot {
    /// Start-up: who this rank is.
    Hello(RankInfo),
    /// An item's outcome, or the error of the worker that ran it.
    Done {
        ticket: u64,
        result: Result<Outcome, String>,
        seconds: f64,
    },
    /// This rank got a stop signal: stop the run after the current iteration.
    StopRequested,
}

/// A rank, as it introduces itself.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct RankInfo {
    /// Its host (`MPI_Get_processor_name`).
    pub host: String,
    /// Its process id.
    pub pid: u32,
    /// Its worker threads.
    pub threads: usize,
    /// What it was started with.
    pub identity: Identity,
}

/// What a process needs to take part in an MPI job.
pub struct Launch {
    /// The simulation every worker thread of this rank runs (its own FMU instances).
    pub backend: CosimBackend,
    /// The FMU file (none: the native controller), for the identity check.
    pub fmu: Option<std::path::PathBuf>,
    /// Worker threads of this rank.
    pub threads: usize,
}

pub use crate::launcher::launched;

/// Worker threads of a rank that was given none: the node's cores shared by its ranks.
pub fn default_threads() -> usize {
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let local_ranks = std::env::var("OMPI_COMM_WORLD_LOCAL_SIZE")
        .or_else(|_| std::env::var("SLURM_NTASKS_PER_NODE"))
        .ok()
        .and_then(|v| v.parse::<usize>().ok())
        .unwrap_or(1);
    (cores / local_ranks.max(1)).max(1)
}

/// Runs this process's part of an MPI job: on rank 0 `command`, given the dispatcher (as its
/// [`experiments::Pool::Dispatch`], its job lists and training runs go to every rank), on the others the serve loop. Returns
/// the process's exit code.
pub fn run(
    launch: Launch,
    args: &[String],
    command: impl FnOnce(Arc<Dispatcher>) -> ExitCode + Send,
) -> ExitCode {
    match run_inner(launch, args, command) {
        Ok(code) => code,
        Err(e) => {
            eprint_line(&format!("error: {e:#}"));
            ExitCode::FAILURE
        }
    }
}

fn run_inner(
    launch: Launch,
    args: &[String],
    command: impl FnOnce(Arc<Dispatcher>) -> ExitCode + Send,
) -> anyhow::Result<ExitCode> {
    let (mut universe, threading) = mpi::initialize_with_threading(mpi::Threading::Funneled)
        .context("MPI was initialized twice")?;
    anyhow::ensure!(
        threading >= mpi::Threading::Funneled,
        "this MPI library offers no thread support (MPI_THREAD_FUNNELED); rebuild it with threads"
    );
    let world = universe.world();
    // SIGUSR1 is what mpirun forwards to every rank (it ends the job on SIGTERM itself).
    signal_hook::flag::register(signal_hook::consts::SIGUSR1, stop::flag())
        .context("installing the SIGUSR1 handler")?;
    let me = RankInfo {
        host: mpi::environment::processor_name().unwrap_or_else(|_| "?".into()),
        pid: std::process::id(),
        threads: launch.threads.max(1),
        identity: Identity::of_this_process(launch.fmu.as_deref(), args)?,
    };
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    if me.threads > cores {
        log::warn!(
            "rank {}: {} worker threads on {cores} core(s) this process may use: the launcher bound it; give mpirun --bind-to none (or --map-by slot:PE={}), or srun --cpus-per-task={}",
            world.rank(),
            me.threads,
            me.threads,
            me.threads
        );
    }
    if world.rank() == 0 {
        root(&world, &mut universe, launch, me, command)
    } else {
        other_rank(&world, launch, me)
    }
}

/// This thread's CPU time, s: the master's cost per item, without the time a shared machine
/// takes the core away.
fn thread_cpu_s() -> f64 {
    nix::time::clock_gettime(nix::time::ClockId::CLOCK_THREAD_CPUTIME_ID)
        .map_or(0.0, |t| t.tv_sec() as f64 + 1e-9 * t.tv_nsec() as f64)
}

/// The largest message rank 0 hands out, with room to spare: a work item (a parameter vector
/// of a few hundred f64, a world) or a configuration (JSON of a few KB).
const MAX_MESSAGE_BYTES: usize = 64 << 10;

/// Rank 0's buffer for buffered sends (`MPI_Bsend`: a message above the MPI's eager limit
/// would otherwise keep rank 0 spinning in `MPI_Send` until its rank next looks): room for
/// every item that may be on its way at once and every rank's configurations.
fn send_buffer_bytes(slots: usize, ranks: usize) -> usize {
    (Dispatcher::MAX_CREDIT_PER_THREAD * slots + 4 * ranks) * MAX_MESSAGE_BYTES
}

fn encode<T: Serialize>(message: &T) -> anyhow::Result<Vec<u8>> {
    postcard::to_allocvec(message).context("encoding an MPI message")
}

fn send<T: Serialize>(world: &SimpleCommunicator, rank: i32, message: &T) -> anyhow::Result<()> {
    world.process_at_rank(rank).send(&encode(message)?[..]);
    Ok(())
}

fn root(
    world: &SimpleCommunicator,
    universe: &mut mpi::environment::Universe,
    launch: Launch,
    me: RankInfo,
    command: impl FnOnce(Arc<Dispatcher>) -> ExitCode + Send,
) -> anyhow::Result<ExitCode> {
    let Some(ranks) = greet(world, me)? else {
        return Ok(ExitCode::from(2));
    };
    let slots: usize = ranks.iter().map(|r| r.threads).sum();
    universe.set_buffer_size(send_buffer_bytes(slots, ranks.len()));
    let remote: Vec<RankSlots> = ranks[1..]
        .iter()
        .enumerate()
        .map(|(k, r)| RankSlots {
            rank: k + 1,
            threads: r.threads,
        })
        .collect();
    log::info!(
        "MPI: {} rank(s), {} worker thread(s) in all",
        ranks.len(),
        ranks.iter().map(|r| r.threads).sum::<usize>(),
    );
    let dispatcher = Arc::new(Dispatcher::new(
        Arc::new(launch.backend),
        ranks[0].threads,
        &remote,
        Schedule::Dynamic,
    ));
    dispatcher.set_transport(std::thread::current());
    let done = AtomicBool::new(false);
    let main_thread = std::thread::current();
    let (code, pumped) = std::thread::scope(|s| {
        let command = s.spawn(|| {
            let code = command(dispatcher.clone());
            done.store(true, Ordering::SeqCst);
            main_thread.unpark();
            code
        });
        let pumped = Pump::new(world, &dispatcher, &ranks).run(&done);
        if pumped.is_err() {
            // The command may be waiting on items that will never come back.
            done.store(true, Ordering::SeqCst);
        }
        (command.join(), pumped)
    });
    for r in 1..world.size() {
        send(world, r, &ToRank::Shutdown)?;
    }
    pumped?;
    code.map_err(|p| anyhow::anyhow!("the command panicked: {}", optim::error::panic_message(&*p)))
}

/// Rank 0's side of the handshake: every rank's [`RankInfo`] (index = rank), or none when a
/// rank was refused (the reason is printed).
fn greet(world: &SimpleCommunicator, me: RankInfo) -> anyhow::Result<Option<Vec<RankInfo>>> {
    let size = world.size() as usize;
    let mut ranks: Vec<Option<RankInfo>> = vec![None; size];
    for _ in 1..size {
        let (bytes, status) = world.any_process().receive_vec::<u8>();
        let r = status.source_rank();
        match postcard::from_bytes::<ToRoot>(&bytes) {
            Ok(ToRoot::Hello(info)) => ranks[r as usize] = Some(info),
            _ => anyhow::bail!(
                "rank {r} sent no start-up message: is every rank running this same orchestrate?"
            ),
        }
    }
    let refusal = ranks.iter().enumerate().skip(1).find_map(|(r, info)| {
        let info = info.as_ref().expect("every rank said hello");
        me.identity.difference(&info.identity).map(|why| {
            format!(
                "rank {r} (host {}, pid {}) was started with {why}",
                info.host, info.pid
            )
        })
    });
    if let Some(why) = &refusal {
        // Printed before the other ranks hear of it: mpirun ends the job as soon as one exits.
        eprint_line(&format!("error: refusing to start: {why}"));
    }
    let verdict = match &refusal {
        Some(why) => ToRank::Refuse(why.clone()),
        None => ToRank::Welcome,
    };
    for r in 1..world.size() {
        send(world, r, &verdict)?;
    }
    if refusal.is_some() {
        return Ok(None);
    }
    ranks[0] = Some(me);
    Ok(Some(
        ranks.into_iter().map(|r| r.expect("filled")).collect(),
    ))
}

/// Rank 0's message pump.
struct Pump<'a> {
    world: &'a SimpleCommunicator,
    dispatcher: &'a Dispatcher,
    ranks: &'a [RankInfo],
    in_flight: Vec<HashMap<u64, Ticket>>,
    defined: Vec<HashSet<ConfigId>>,
}

impl<'a> Pump<'a> {
    fn new(
        world: &'a SimpleCommunicator,
        dispatcher: &'a Dispatcher,
        ranks: &'a [RankInfo],
    ) -> Self {
        Pump {
            world,
            dispatcher,
            ranks,
            in_flight: (0..ranks.len()).map(|_| HashMap::new()).collect(),
            defined: (0..ranks.len()).map(|_| HashSet::new()).collect(),
        }
    }

    fn name(&self, rank: usize) -> String {
        let r = &self.ranks[rank];
        format!("rank {rank} (host {}, pid {})", r.host, r.pid)
    }

    /// Until `done`: hands out items to ranks with free credit, takes in their messages.
    fn run(mut self, done: &AtomicBool) -> anyhow::Result<()> {
        while !done.load(Ordering::SeqCst) {
            let started = thread_cpu_s();
            let mut busy = self.hand_out()?;
            while let Some(probed) = self.world.any_process().immediate_matched_probe() {
                let (bytes, status) = probed.matched_receive_vec::<u8>();
                self.take_in(status.source_rank() as usize, &bytes);
                busy = true;
            }
            if busy {
                self.dispatcher.add_transport_time(thread_cpu_s() - started);
            }
            if !busy {
                let out = self.in_flight.iter().any(|m| !m.is_empty());
                std::thread::park_timeout(if out { POLL_BUSY } else { POLL_IDLE });
            }
        }
        Ok(())
    }

    /// Hands out items: first one per free thread of every rank, then one spare per rank,
    /// which waits on the rank for its next free thread (so a thread never idles for a round
    /// trip to rank 0). A spare never goes to a rank while another has a thread with nothing,
    /// nor near the end of the queue, where it could wait behind a long item while a thread
    /// elsewhere runs out of work.
    fn hand_out(&mut self) -> anyhow::Result<bool> {
        let mut sent = false;
        for rank in 1..self.ranks.len() {
            sent |= self.fill(rank, self.dispatcher.credit(rank))?;
        }
        for rank in 1..self.ranks.len() {
            if self.dispatcher.pending() > self.dispatcher.slots() {
                sent |= self.fill(rank, self.dispatcher.credit(rank) + 1)?;
            }
        }
        Ok(sent)
    }

    /// Sends rank `rank` items until it has `credit` on its way.
    fn fill(&mut self, rank: usize, credit: usize) -> anyhow::Result<bool> {
        let mut sent = false;
        while self.in_flight[rank].len() < credit {
            let Some(ticket) = self.dispatcher.take_remote(rank) else {
                break;
            };
            if self.defined[rank].insert(ticket.config) {
                let (_, json) = self.dispatcher.config(ticket.config);
                let define = encode(&ToRank::Define {
                    id: ticket.config,
                    json: json.to_string(),
                })?;
                self.world
                    .process_at_rank(rank as i32)
                    .buffered_send(&define[..]);
            }
            let message = ToRank::Work {
                ticket: ticket.id,
                config: ticket.config,
                work: ticket.work.clone(),
            };
            match encode(&message) {
                Ok(bytes) => {
                    self.world
                        .process_at_rank(rank as i32)
                        .buffered_send(&bytes[..]);
                    self.in_flight[rank].insert(ticket.id, ticket);
                }
                Err(e) => ticket.complete(Err(format!("{e:#}")), 0.0),
            }
            sent = true;
        }
        Ok(sent)
    }

    fn take_in(&mut self, rank: usize, bytes: &[u8]) {
        match postcard::from_bytes::<ToRoot>(bytes) {
            Ok(ToRoot::Done {
                ticket,
                result,
                seconds,
            }) => {
                if let Some(t) = self.in_flight[rank].remove(&ticket) {
                    let name = self.name(rank);
                    t.complete(result.map_err(|e| format!("{name}: {e}")), seconds);
                }
            }
            Ok(ToRoot::StopRequested) => {
                if !stop::flag().swap(true, Ordering::SeqCst) {
                    log::warn!(
                        "{} got a stop signal: stopping after the current iteration's checkpoint",
                        self.name(rank)
                    );
                }
            }
            Ok(ToRoot::Hello(_)) | Err(_) => {
                let why = format!("{} sent a message this rank cannot read", self.name(rank));
                for (_, t) in self.in_flight[rank].drain() {
                    t.complete(Err(why.clone()), 0.0);
                }
            }
        }
    }
}

/// A rank other than 0: handshake, then serve items until rank 0 says the command is over.
fn other_rank(
    world: &SimpleCommunicator,
    launch: Launch,
    me: RankInfo,
) -> anyhow::Result<ExitCode> {
    let rank = world.rank();
    let threads = me.threads;
    send(world, 0, &ToRoot::Hello(me))?;
    let (bytes, _) = world.process_at_rank(0).receive_vec::<u8>();
    match postcard::from_bytes::<ToRank>(&bytes) {
        Ok(ToRank::Welcome) => {}
        // Rank 0 prints the reason; one line here says where this rank stands.
        Ok(ToRank::Refuse(_)) => {
            eprintln!("rank {rank}: refused by rank 0 (see its message)");
            return Ok(ExitCode::from(2));
        }
        _ => anyhow::bail!("rank {rank}: rank 0 answered the start-up with something else: is every rank running this same orchestrate?"),
    }
    stop::install_handler()?;
    serve(world, &launch.backend, threads)?;
    Ok(if stop::requested() {
        ExitCode::from(stop::EXIT_INTERRUPTED)
    } else {
        ExitCode::SUCCESS
    })
}

type Configs = RwLock<HashMap<ConfigId, Result<Arc<RunConfig>, String>>>;

fn serve(world: &SimpleCommunicator, backend: &CosimBackend, threads: usize) -> anyhow::Result<()> {
    let configs: Configs = RwLock::new(HashMap::new());
    let (work_tx, work_rx) = channel::<(u64, ConfigId, Work)>();
    let work_rx = Mutex::new(work_rx);
    let (done_tx, done_rx) = channel::<ToRoot>();
    std::thread::scope(|s| {
        for k in 0..threads {
            let (configs, work_rx, done_tx) = (&configs, &work_rx, done_tx.clone());
            s.spawn(move || serve_thread(backend, k, configs, work_rx, &done_tx));
        }
        drop(done_tx);
        let relayed = relay(world, &configs, &work_tx, &done_rx);
        drop(work_tx);
        relayed
    })
}

/// The main thread of a rank: items from rank 0 to the threads, outcomes back.
fn relay(
    world: &SimpleCommunicator,
    configs: &Configs,
    work_tx: &Sender<(u64, ConfigId, Work)>,
    done_rx: &Receiver<ToRoot>,
) -> anyhow::Result<()> {
    let root = world.process_at_rank(0);
    let (mut in_flight, mut stop_sent) = (0usize, false);
    loop {
        let mut busy = false;
        while let Ok(m) = done_rx.try_recv() {
            send(world, 0, &m)?;
            in_flight -= 1;
            busy = true;
        }
        while let Some(probed) = root.immediate_matched_probe() {
            let (bytes, _) = probed.matched_receive_vec::<u8>();
            busy = true;
            match postcard::from_bytes::<ToRank>(&bytes) {
                Ok(ToRank::Define { id, json }) => {
                    let parsed = serde_json::from_str::<RunConfig>(&json)
                        .map(Arc::new)
                        .map_err(|e| format!("cannot read configuration {id} from rank 0: {e}"));
                    configs
                        .write()
                        .unwrap_or_else(|e| e.into_inner())
                        .insert(id, parsed);
                }
                Ok(ToRank::Work {
                    ticket,
                    config,
                    work,
                }) => {
                    in_flight += 1;
                    let _ = work_tx.send((ticket, config, work));
                }
                Ok(ToRank::Shutdown) => return Ok(()),
                Ok(ToRank::Welcome | ToRank::Refuse(_)) => {}
                Err(e) => anyhow::bail!("rank 0 sent a message this rank cannot read: {e}"),
            }
        }
        if stop::requested() && !stop_sent {
            send(world, 0, &ToRoot::StopRequested)?;
            stop_sent = true;
        }
        if !busy {
            let wait = if in_flight > 0 { POLL_BUSY } else { POLL_IDLE };
            match done_rx.recv_timeout(wait) {
                Ok(m) => {
                    send(world, 0, &m)?;
                    in_flight -= 1;
                }
                Err(RecvTimeoutError::Timeout) => {}
                Err(RecvTimeoutError::Disconnected) => {
                    anyhow::bail!("every worker thread of this rank has exited")
                }
            }
        }
    }
}

fn serve_thread(
    backend: &CosimBackend,
    k: usize,
    configs: &Configs,
    work_rx: &Mutex<Receiver<(u64, ConfigId, Work)>>,
    done_tx: &Sender<ToRoot>,
) {
    let mut runner = WorkRunner::new(backend, k);
    loop {
        let job = work_rx.lock().unwrap_or_else(|e| e.into_inner()).recv();
        let Ok((ticket, id, work)) = job else { return };
        let config = configs
            .read()
            .unwrap_or_else(|e| e.into_inner())
            .get(&id)
            .cloned()
            .unwrap_or_else(|| Err(format!("configuration {id} was never sent")));
        let started = Instant::now();
        let result = config.and_then(|config| {
            std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                runner.execute(id, &config, &work)
            }))
            .map_err(|p| {
                runner = WorkRunner::new(backend, k);
                format!("thread {k} panicked: {}", optim::error::panic_message(&*p))
            })?
            .map_err(|e| format!("thread {k}: {e:#}"))
        });
        let seconds = started.elapsed().as_secs_f64();
        if done_tx
            .send(ToRoot::Done {
                ticket,
                result,
                seconds,
            })
            .is_err()
        {
            return;
        }
    }
}

/// The FMU path of `--fmu` or the default, for [`Launch::fmu`].
pub fn fmu_path(native: bool, fmu: Option<&Path>) -> Option<std::path::PathBuf> {
    (!native).then(|| {
        fmu.map(Path::to_path_buf)
            .unwrap_or_else(|| cosim::DEFAULT_FMU_PATH.into())
    })
}
