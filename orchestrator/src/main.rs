//! `orchestrate`: train, evaluate and generalize CPG feedback controllers (see `--help`).

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

use anyhow::{bail, Context};
use clap::{Args, Parser, Subcommand};
use orchestrator::config::{Experiment, RunConfig, Sensor};
use orchestrator::episode::{unwired, Backend};
use orchestrator::rundir::RunDir;
use orchestrator::training::{self, Start};
use orchestrator::world::World;
use pso::RunStatus;

/// Learn CPG sensory feedback for the Oncilla quadruped by PSO (the paper "Learning Robot Gait
/// Stability using Neural Networks as Sensory Feedback Function for Central Pattern Generators").
#[derive(Parser, Debug)]
#[command(name = "orchestrate", version, args_conflicts_with_subcommands = true)]
struct Cli {
    /// Run (or resume) a PSO training run.
    #[arg(long)]
    pso: bool,
    #[command(flatten)]
    train: TrainArgs,
    /// More log output (-v debug, -vv trace); RUST_LOG=level works too.
    #[arg(short, long, action = clap::ArgAction::Count, global = true)]
    verbose: u8,
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Args, Debug, Default)]
struct TrainArgs {
    /// Experiment preset [default: slope].
    #[arg(long, value_enum)]
    experiment: Option<Experiment>,
    /// Network input [default: gyro].
    #[arg(long, value_enum)]
    sensor: Option<Sensor>,
    /// Swarm size (preset: 100).
    #[arg(long)]
    particles: Option<usize>,
    /// Iterations, the initial swarm included (preset: 300).
    #[arg(long)]
    iterations: Option<usize>,
    /// Worker threads (preset: all cores); never changes the result.
    #[arg(long)]
    workers: Option<usize>,
    /// Run seed (preset: 0).
    #[arg(long)]
    seed: Option<u64>,
    /// Run directory to create [default: runs/EXPERIMENT-SENSOR-sSEED-TIMESTAMP].
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// TOML file with any other setting, over the experiment's preset (see `orchestrate config`).
    #[arg(long, value_name = "FILE")]
    config: Option<PathBuf>,
    /// Continue the run in RUN_DIR from its checkpoint (only --iterations and --workers may change).
    #[arg(long, value_name = "RUN_DIR")]
    resume: Option<PathBuf>,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Print the resolved configuration of a preset (and a file over it) as TOML.
    Config(PresetArgs),
    /// Run one parameter vector in one world and print the episode's fitness.
    Evaluate {
        /// Parameter file: a JSON array, or an object with a `params` array (best_params.json).
        params: PathBuf,
        #[arg(
            long,
            help = "flat[:COURSE_M] | slope:ANGLE_RAD[:COURSE_M] | heightmap:H_MAX_M[:SEED[:COURSE_M]]"
        )]
        world: World,
        /// Episode seed (sensor noise, start offset).
        #[arg(long, default_value_t = 0)]
        seed: u64,
        #[command(flatten)]
        preset: PresetArgs,
    },
    /// Run a parameter vector and the open loop in N random worlds (paper Fig. 10 / 12).
    Generalize {
        /// Parameter file, as for `evaluate`.
        params: PathBuf,
        /// Number of random worlds.
        #[arg(long, default_value_t = 100)]
        worlds: usize,
        /// Seed of the worlds and episodes.
        #[arg(long, default_value_t = 0)]
        seed: u64,
        #[command(flatten)]
        preset: PresetArgs,
    },
}

#[derive(Args, Debug)]
struct PresetArgs {
    /// Experiment preset [default: slope].
    #[arg(long, value_enum)]
    experiment: Option<Experiment>,
    /// Network input [default: gyro].
    #[arg(long, value_enum)]
    sensor: Option<Sensor>,
    /// TOML file over the preset.
    #[arg(long, value_name = "FILE")]
    config: Option<PathBuf>,
}

impl PresetArgs {
    fn resolve(&self) -> anyhow::Result<RunConfig> {
        resolve(self.config.as_deref(), self.experiment, self.sensor)
    }
}

fn resolve(
    file: Option<&Path>,
    experiment: Option<Experiment>,
    sensor: Option<Sensor>,
) -> anyhow::Result<RunConfig> {
    let cfg = match file {
        Some(path) => RunConfig::from_file_over_preset(path, experiment, sensor)?,
        None => RunConfig::preset(
            experiment.unwrap_or(Experiment::Slope),
            sensor.unwrap_or(Sensor::Gyro),
        ),
    };
    Ok(cfg)
}

/// The simulation backend of this build. The co-simulation master replaces [`unwired`] here.
fn backend() -> anyhow::Result<impl Backend> {
    unwired()
}

/// Exit code of a run stopped by Ctrl-C (after its checkpoint was written), as shells expect.
const EXIT_INTERRUPTED: u8 = 130;

fn train(args: TrainArgs) -> anyhow::Result<ExitCode> {
    let (dir, config, start) = match &args.resume {
        Some(run_dir) => {
            let fixed = [
                ("--experiment", args.experiment.is_some()),
                ("--sensor", args.sensor.is_some()),
                ("--particles", args.particles.is_some()),
                ("--seed", args.seed.is_some()),
                ("--out", args.out.is_some()),
                ("--config", args.config.is_some()),
            ];
            if let Some((flag, _)) = fixed.iter().find(|(_, given)| *given) {
                bail!(
                    "{flag} cannot be changed when resuming: the run's settings are in {}; only --iterations and --workers may be given with --resume",
                    run_dir.join(RunDir::CONFIG).display()
                );
            }
            let (dir, mut config) = RunDir::open_for_resume(run_dir)?;
            if let Some(n) = args.iterations {
                config.pso.iterations = n;
            }
            if let Some(n) = args.workers {
                config.pso.workers = n;
            }
            config.validate()?;
            (dir, config, Start::Resume)
        }
        None => {
            let mut config = resolve(args.config.as_deref(), args.experiment, args.sensor)?;
            if let Some(n) = args.particles {
                config.pso.particles = n;
            }
            if let Some(n) = args.iterations {
                config.pso.iterations = n;
            }
            if let Some(n) = args.workers {
                config.pso.workers = n;
            }
            if let Some(s) = args.seed {
                config.pso.seed = s;
            }
            config.validate()?;
            // Fail on an unwired build before creating anything on disk.
            backend()?;
            let out = args
                .out
                .clone()
                .unwrap_or_else(|| RunDir::default_path(Path::new("runs"), &config));
            (RunDir::create(&out)?, config, Start::Fresh)
        }
    };
    let backend = backend()?;
    let stop = Arc::new(AtomicBool::new(false));
    let flag = stop.clone();
    ctrlc::set_handler(move || {
        if flag.swap(true, Ordering::SeqCst) {
            eprintln!("\nsecond Ctrl-C: exiting now (the last finished iteration's checkpoint is on disk)");
            std::process::exit(i32::from(EXIT_INTERRUPTED));
        }
        eprintln!("\nCtrl-C: stopping after this iteration's checkpoint (Ctrl-C again to quit at once)");
    })
    .context("installing the Ctrl-C handler")?;
    log::info!(
        "run directory {}: {} parameters, {} particles x {} iterations, {} workers",
        dir.path().display(),
        config.parameter_count(),
        config.pso.particles,
        config.pso.iterations,
        config.pso.workers
    );
    let report = training::train(&backend, &config, &dir, start, stop, None)?;
    print!("{}", report.summary.text());
    Ok(match report.status {
        RunStatus::Finished => ExitCode::SUCCESS,
        RunStatus::Stopped { .. } => ExitCode::from(EXIT_INTERRUPTED),
    })
}

fn run(cli: Cli) -> anyhow::Result<ExitCode> {
    match cli.command {
        Some(Command::Config(preset)) => {
            let cfg = preset.resolve()?;
            cfg.validate()?;
            print!("{}", cfg.to_toml());
            Ok(ExitCode::SUCCESS)
        }
        Some(Command::Evaluate { params, world, seed, preset }) => {
            let cfg = preset.resolve()?;
            cfg.validate()?;
            let params = training::load_params(&params)?;
            let results = training::evaluate_in_worlds(&backend()?, &cfg, &params, &[world], seed)?;
            println!("{}", serde_json::to_string_pretty(&results)?);
            Ok(ExitCode::SUCCESS)
        }
        Some(Command::Generalize { params, worlds, seed, preset }) => {
            let cfg = preset.resolve()?;
            cfg.validate()?;
            let params = training::load_params(&params)?;
            let g = training::generalize(&backend()?, &cfg, &params, worlds, seed)?;
            let (closed, open) = g.success_rates();
            eprintln!(
                "success: closed loop {:.0}%, open loop {:.0}%; closed >= open in {:.0}% of worlds",
                100.0 * closed,
                100.0 * open,
                100.0 * g.closed_at_least_open()
            );
            println!("{}", serde_json::to_string_pretty(&g)?);
            Ok(ExitCode::SUCCESS)
        }
        None if cli.pso => train(cli.train),
        None => bail!("nothing to do: give --pso to train, or a subcommand (config, evaluate, generalize); see --help"),
    }
}

/// Log lines on stderr, printed above the progress bar when one is drawn.
struct StderrLogger {
    level: log::LevelFilter,
}

impl log::Log for StderrLogger {
    fn enabled(&self, m: &log::Metadata) -> bool {
        m.level() <= self.level
    }
    fn log(&self, r: &log::Record) {
        if self.enabled(r.metadata()) {
            let line = format!("[{} {}] {}", r.level(), r.target(), r.args());
            orchestrator::progress::suspend_bar(|| eprintln!("{line}"));
        }
    }
    fn flush(&self) {}
}

fn init_logging(verbose: u8) {
    let from_env = std::env::var("RUST_LOG")
        .ok()
        .and_then(|v| v.parse::<log::LevelFilter>().ok());
    let level = match verbose {
        0 => from_env.unwrap_or(log::LevelFilter::Info),
        1 => log::LevelFilter::Debug,
        _ => log::LevelFilter::Trace,
    };
    let logger = Box::leak(Box::new(StderrLogger { level }));
    if log::set_logger(logger).is_ok() {
        log::set_max_level(level);
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    init_logging(cli.verbose);
    match run(cli) {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}
