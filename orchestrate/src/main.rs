//! `orchestrate`: train, evaluate and generalize CPG feedback controllers (see `--help`).
//!
//! A thin shell over the library crates: [`args`] parses, [`commands`] makes one library call
//! per command and prints its result, [`logging`] puts log lines above the progress bar.

mod args;
mod commands;
mod logging;

use std::process::ExitCode;
use std::sync::Arc;

use anyhow::bail;
use clap::Parser;
#[cfg(feature = "mpi")]
use cosim::{ControllerKind, CosimBackend};
use distributed::Dispatcher;
use experiments::Pool;

use args::{Cli, Command};
#[cfg(feature = "mpi")]
use args::{CurveCmd, EvaluateCmd, GeneralizeCmd, SimArgs, ValidateCmd};
use logging::init_logging;

/// Runs the command of `cli`, its episodes on this process's threads or, under MPI, on the
/// dispatcher's ranks and threads.
fn run(cli: Cli, dispatcher: Option<Arc<Dispatcher>>) -> anyhow::Result<ExitCode> {
    let pool = &match &dispatcher {
        Some(d) => Pool::Dispatch(d.clone()),
        None => Pool::Threads,
    };
    match cli.command {
        Some(Command::Config(preset)) => {
            print!("{}", preset.layers().resolve()?.to_toml());
            Ok(ExitCode::SUCCESS)
        }
        Some(Command::Evaluate(cmd)) => cmd.run(),
        Some(Command::Validate(cmd)) => cmd.run(pool),
        Some(Command::Generalize(cmd)) => cmd.run(pool),
        Some(Command::Curve(cmd)) => cmd.run(pool),
        Some(Command::Reproduce(cmd)) => cmd.run(pool),
        Some(Command::Bench(cmd)) => cmd.run(dispatcher),
        None if cli.pso => commands::train(cli.train, pool),
        None => bail!("nothing to do: give --pso to train, or a subcommand (config, evaluate, validate, generalize, curve, reproduce, bench); see --help"),
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    init_logging(cli.verbose);
    #[cfg(feature = "mpi")]
    if distributed::mpi::launched() {
        return mpi_main(cli);
    }
    #[cfg(not(feature = "mpi"))]
    if let Some(why) = distributed::launcher::refusal_without_mpi(|v| std::env::var(v).ok()) {
        return finish(Err(anyhow::anyhow!(why)));
    }
    finish(run(cli, None))
}

/// The exit code of a command's result, its error printed (in one write: under mpirun, lines
/// of several ranks must not interleave).
fn finish(result: anyhow::Result<ExitCode>) -> ExitCode {
    match result {
        Ok(code) => code,
        Err(e) => {
            experiments::progress::eprint_line(&format!("error: {e:#}"));
            ExitCode::FAILURE
        }
    }
}

/// Under an MPI launcher this process is one rank of the job: rank 0 runs the command, whose
/// job lists and training runs are spread over every rank's threads (see
/// `distributed`); the others serve them.
#[cfg(feature = "mpi")]
fn mpi_main(cli: Cli) -> ExitCode {
    use distributed::mpi;
    let (sim, workers) = match &cli.command {
        Some(Command::Evaluate(EvaluateCmd { sim, .. }))
        | Some(Command::Validate(ValidateCmd { sim, .. }))
        | Some(Command::Generalize(GeneralizeCmd { sim, .. }))
        | Some(Command::Curve(CurveCmd { sim, .. })) => (Some(sim.clone()), None),
        Some(Command::Reproduce(cmd)) => (Some(cmd.sim.clone()), cmd.workers),
        Some(Command::Bench(cmd)) if cmd.mpi.mpi => {
            let sim = SimArgs {
                fmu: cmd.fmu.clone(),
                ..SimArgs::default()
            };
            (Some(sim), Some(cmd.mpi.workers))
        }
        Some(Command::Config(_) | Command::Bench(_)) => (None, None),
        None => (Some(cli.train.sim.clone()), cli.train.workers),
    };
    let backend = match &sim {
        Some(sim) => sim.backend(),
        None => Ok(CosimBackend::native()),
    };
    let backend = match backend {
        Ok(b) => b,
        Err(e) => return finish(Err(e)),
    };
    let native = sim
        .as_ref()
        .is_none_or(|s| s.controller == Some(ControllerKind::Native));
    let launch = mpi::Launch {
        backend,
        fmu: mpi::fmu_path(native, sim.as_ref().and_then(|s| s.fmu.as_deref())),
        threads: workers.unwrap_or_else(mpi::default_threads),
    };
    let args: Vec<String> = std::env::args().collect();
    mpi::run(launch, &args, |dispatcher| {
        finish(run(cli, Some(dispatcher)))
    })
}
