//! `orchestrate`: train, evaluate and generalize CPG feedback controllers (see `--help`).

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::atomic::AtomicBool;
use std::sync::Arc;

use anyhow::{bail, Context};
use campaigns::{runner as campaign, CampaignRunner, CampaignStatus};
use clap::{Args, Parser, Subcommand};
use cosim::{ControllerKind, CosimBackend, World, DEFAULT_FMU_PATH};
use distributed::Dispatcher;
use experiments::bench::BenchSetup;
use experiments::config::{ConfigLayers, Experiment, OptimizerName, RunConfig, Sensor, TestSet};
use experiments::curves;
use experiments::evaluation::{self, EvaluationRequest, ReplayRequest};
use experiments::generalization::generalize_into;
use experiments::params_file::{load_params_for, Described};
use experiments::progress::ProgressDisplay;
use experiments::rundir::{serde_name, utc_stamp, RunDir};
use experiments::stop::EXIT_INTERRUPTED;
use experiments::training::{self, Start};
use experiments::validation::validate_params;
use experiments::{Backend, Pool};
use optim::RunStatus;

/// Learn CPG sensory feedback for the Oncilla quadruped by PSO (the paper "Learning Robot Gait
/// Stability using Neural Networks as Sensory Feedback Function for Central Pattern Generators").
#[derive(Parser, Debug)]
#[command(name = "orchestrate", version, args_conflicts_with_subcommands = true)]
struct Cli {
    /// Run (or resume) a training run (the PSO, ARS or sep-CMA-ES: --optimizer).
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

/// Which controller runs in the co-simulation.
#[derive(Args, Debug, Clone, Default)]
struct SimArgs {
    /// The controller: the packaged FMU (loaded with an FMI 2.0 importer) or the same
    /// controller in-process; both give bit-identical results [default: fmu].
    #[arg(long, value_enum)]
    controller: Option<ControllerKind>,
    /// The controller FMU [default: target/fmu/CpgFeedbackController.fmu, built by `make fmu`].
    #[arg(long, value_name = "FMU")]
    fmu: Option<PathBuf>,
    /// The plant: in-process (physics-ode) or the plant FMU, both giving the same episodes, or
    /// the same robot in MuJoCo (a build with the feature `mujoco`; every world, no camera)
    /// [default: native].
    #[arg(long, value_enum)]
    plant: Option<PlantKind>,
    /// The plant FMU for `--plant fmu` [default: target/fmu/OncillaPlant.fmu, built by `make fmu`].
    #[arg(long, value_name = "FMU")]
    plant_fmu: Option<PathBuf>,
}

/// Where the plant runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
enum PlantKind {
    /// physics-ode in this process.
    Native,
    /// The plant FMU (`OncillaPlant.fmu`), loaded with the FMI 2.0 importer.
    Fmu,
    /// The MuJoCo plant (crate physics-mujoco) in this process; needs a build with the
    /// feature `mujoco`.
    Mujoco,
}

impl SimArgs {
    /// The simulation backend: loads and checks the FMU (unless native).
    fn backend(&self) -> anyhow::Result<CosimBackend> {
        let kind = self.controller.unwrap_or(ControllerKind::Fmu);
        let mut backend = CosimBackend::new(kind, self.fmu.as_deref())?;
        if self.plant == Some(PlantKind::Mujoco) {
            anyhow::ensure!(
                self.plant_fmu.is_none(),
                "--plant mujoco runs the MuJoCo plant in process: drop --plant-fmu"
            );
            backend = with_mujoco(backend)?;
        } else if self.plant == Some(PlantKind::Fmu) || self.plant_fmu.is_some() {
            let default = PathBuf::from(cosim::plant_fmu::DEFAULT_PLANT_FMU_PATH);
            backend = backend.with_plant_fmu(self.plant_fmu.as_deref().unwrap_or(&default))?;
        }
        log::debug!("simulating with the {}", backend.describe());
        Ok(backend)
    }
}

/// `backend` with the MuJoCo plant.
#[cfg(feature = "mujoco")]
fn with_mujoco(backend: CosimBackend) -> anyhow::Result<CosimBackend> {
    Ok(backend.with_mujoco_plant())
}

/// Without the feature: the error that says how to get it.
#[cfg(not(feature = "mujoco"))]
fn with_mujoco(_: CosimBackend) -> anyhow::Result<CosimBackend> {
    anyhow::bail!(
        "this orchestrate was built without the MuJoCo plant: build it with `cargo build --release -p orchestrate --features mujoco` (needs the Python venv's mujoco wheel: make venv)"
    )
}

#[derive(Args, Debug, Default)]
struct TrainArgs {
    /// Experiment preset [default: slope].
    #[arg(long, value_enum)]
    experiment: Option<Experiment>,
    /// Network input [default: gyro].
    #[arg(long, value_enum)]
    sensor: Option<Sensor>,
    /// The optimizer (preset: the experiment's, see `orchestrate config`); its settings are
    /// the file's `[pso]`, `[ars]` or `[sep_cma]`.
    #[arg(long, value_enum)]
    optimizer: Option<OptimizerName>,
    /// The PSO's swarm size (preset: 100); given without --optimizer (here or in the file), it
    /// chooses the PSO.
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
    /// Normalize the network's inputs by their open-loop mean and spread, measured before
    /// training and frozen in the controller (`[network] normalize_inputs`; preset: off).
    #[arg(long)]
    normalize_inputs: bool,
    /// Run directory to create [default: runs/EXPERIMENT-SENSOR-sSEED-TIMESTAMP].
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// TOML file with any other setting, over the experiment's preset (see `orchestrate config`);
    /// repeat it to lay files over each other (the last one wins).
    #[arg(long, value_name = "FILE")]
    config: Vec<PathBuf>,
    /// Continue the run in RUN_DIR from its checkpoint (only --iterations, --workers and, by
    /// --config files, the [validation] table may change; a finished run with a new
    /// [validation] chooses its controller again among its candidates).
    #[arg(long, value_name = "RUN_DIR")]
    resume: Option<PathBuf>,
    #[command(flatten)]
    sim: SimArgs,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Print the resolved configuration of a preset (and a file over it) as TOML.
    Config(PresetArgs),
    /// Run one parameter vector in one world and print the episode's figures.
    Evaluate(EvaluateCmd),
    /// Score a parameter vector on a run's validation worlds: reproduces the run's
    /// `validation.csv` (give the run's --config RUN/config.toml).
    Validate(ValidateCmd),
    /// Run a parameter vector and the open loop in N held-out worlds (paper Fig. 10 / 12).
    Generalize(GeneralizeCmd),
    /// Held-out learning curves of finished (or stopped) runs: each run's archived vector at a
    /// few iterations against the open loop, one line per optimizer against training episodes
    /// (curves.csv, curves.svg); resumable.
    Curve(CurveCmd),
    /// Run the paper's experiments as one campaign (a checked-in TOML: experiments x sensors x
    /// repetitions at a scale) and write REPORT.md with its figures; resumable.
    Reproduce(ReproduceCmd),
    /// Measure the co-simulation's speed: episodes/s and simulated s per wall s, for 1 and 2
    /// workers, FMU and native controller.
    Bench(BenchCmd),
}

#[derive(Args, Debug)]
struct EvaluateCmd {
    /// Parameter file: best_params.json (a controller configuration), a JSON array, or an
    /// object with a `params` array.
    params: PathBuf,
    #[arg(
        long,
        help = "flat[:COURSE_M] | slope:ANGLE_RAD[:COURSE_M] | heightmap:H_MAX_M[:SEED[:COURSE_M]]"
    )]
    world: World,
    /// Episode seed (sensor noise, start offset).
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Write the trajectory (pose, joints, targets, contacts per control step) as CSV here.
    #[arg(long, value_name = "FILE")]
    csv: Option<PathBuf>,
    /// Print the result as JSON instead of text.
    #[arg(long)]
    json: bool,
    #[command(flatten)]
    replay: ReplayArgs,
    #[command(flatten)]
    preset: PresetArgs,
    #[command(flatten)]
    sim: SimArgs,
}

#[derive(Args, Debug)]
struct ValidateCmd {
    /// Parameter file, as for `evaluate`.
    params: PathBuf,
    #[command(flatten)]
    preset: PresetArgs,
    #[command(flatten)]
    sim: SimArgs,
}

#[derive(Args, Debug)]
struct GeneralizeCmd {
    /// Parameter file, as for `evaluate`.
    params: PathBuf,
    /// Number of held-out worlds [default: the configuration's test.worlds, 100].
    #[arg(long)]
    worlds: Option<usize>,
    /// Seed of the worlds and episodes (the test stream: never a training world).
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Random start position within +- this many m [default: test.start_offset_m, 0.1].
    #[arg(long)]
    start_offset: Option<f64>,
    /// Which test distribution: the paper's, or the one calibrated to the paper's
    /// open-loop success rate (see the README).
    #[arg(long, value_enum, default_value_t = TestSet::Paper)]
    set: TestSet,
    /// Directory for generalization.csv and generalization.svg
    /// [default: runs/generalize-EXPERIMENT-SENSOR-sSEED-TIMESTAMP].
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    #[command(flatten)]
    preset: PresetArgs,
    #[command(flatten)]
    sim: SimArgs,
}

#[derive(Args, Debug)]
struct CurveCmd {
    /// Run directories (of one experiment; any optimizers).
    #[arg(required = true)]
    runs: Vec<PathBuf>,
    /// Points per run, spread evenly from the first iteration to the last.
    #[arg(long, default_value_t = 4)]
    points: usize,
    /// Held-out worlds per point.
    #[arg(long, default_value_t = 100)]
    worlds: usize,
    /// Seed of the worlds and episodes (the test stream: never a training world).
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Which test distribution (as for `generalize`).
    #[arg(long, value_enum, default_value_t = TestSet::Paper)]
    set: TestSet,
    /// Directory for curves.csv, curves.svg and the points kept per run.
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
    /// The chart's title [default: the directory's name].
    #[arg(long)]
    title: Option<String>,
    #[command(flatten)]
    sim: SimArgs,
}

#[derive(Args, Debug)]
struct ReproduceCmd {
    /// The campaign file (e.g. campaigns/small.toml).
    #[arg(long, value_name = "FILE", required_unless_present = "resume")]
    campaign: Option<PathBuf>,
    /// Campaign directory to create [default: runs/reproduce-SCALE-TIMESTAMP].
    #[arg(long, value_name = "DIR", conflicts_with = "resume")]
    out: Option<PathBuf>,
    /// Continue the campaign in DIR (after Ctrl-C or a crash): nothing done is redone.
    #[arg(long, value_name = "DIR")]
    resume: Option<PathBuf>,
    /// Worker threads [default: all cores]; never changes a result.
    #[arg(long)]
    workers: Option<usize>,
    /// Training runs trained at once, sharing the workers (what keeps many MPI ranks busy:
    /// see docs/cluster/README.md); never changes a result.
    #[arg(long, default_value_t = 1)]
    runs_at_once: usize,
    /// Only rewrite REPORT.md and the figures from what the directory holds.
    #[arg(long)]
    report_only: bool,
    #[command(flatten)]
    sim: SimArgs,
}

#[derive(Args, Debug)]
struct BenchCmd {
    /// Episodes per case.
    #[arg(long, default_value_t = 8)]
    episodes: usize,
    /// Simulated seconds per episode.
    #[arg(long, default_value_t = 5.0)]
    seconds: f64,
    /// The world.
    #[arg(long, default_value = "flat")]
    world: World,
    /// Repetitions of every case (the fastest counts: the machine may be shared).
    #[arg(long, default_value_t = 2)]
    rounds: usize,
    /// The controller FMU [default: target/fmu/CpgFeedbackController.fmu].
    #[arg(long, value_name = "FMU")]
    fmu: Option<PathBuf>,
    /// The plant FMU [default: target/fmu/OncillaPlant.fmu].
    #[arg(long, value_name = "FMU")]
    plant_fmu: Option<PathBuf>,
    #[command(flatten)]
    mpi: BenchMpiArgs,
}

/// `bench --mpi`: the distributed layer's figures (run it as docs/cluster/bench-mpi.sh does).
#[derive(Args, Debug, Clone)]
struct BenchMpiArgs {
    /// Measure the distributed layer instead, on the ranks x threads this was started with
    /// (threads only outside mpirun): evaluations/s of slope controllers spread over the
    /// search space (uneven episodes), the MPI overhead, dynamic vs static scheduling, and the
    /// cluster model of the paper's campaign.
    #[arg(long)]
    mpi: bool,
    /// Worker threads of this rank (threads only: in all).
    #[arg(long, default_value_t = 2)]
    workers: usize,
    /// Particles of the measured swarm.
    #[arg(long, default_value_t = 40)]
    particles: usize,
    /// The JSON file the record is added to (its summary covers every record in it).
    #[arg(long, value_name = "FILE", default_value = "runs/bench-mpi.json")]
    out: PathBuf,
}

/// `evaluate`'s 3-D replay and snapshots (see the `replay` crate).
#[derive(Args, Debug, Clone, Default)]
struct ReplayArgs {
    /// Write a 3-D replay of the episode here: one self-contained HTML file (three.js embedded,
    /// no network needed) with the terrain, every body at every control step, contacts, the
    /// camera's field of view, a time slider and plots of pitch, roll and distance.
    #[arg(long, value_name = "FILE.html")]
    replay: Option<PathBuf>,
    /// Also run the open loop in the same world with the same seed and start, and overlay it
    /// in the replay (blue trunk; the closed loop's is orange).
    #[arg(long)]
    replay_open: bool,
    /// Write PNG snapshots of the 3-D scene at these times (s), seen from the robot's left side
    /// (the paper's Fig. 9), e.g. --snapshots 2,5.5,9; needs headless Chromium.
    #[arg(
        long,
        value_name = "T1,T2,...",
        value_delimiter = ',',
        requires = "snapshot_dir"
    )]
    snapshots: Vec<f64>,
    /// Directory for the snapshots (snapshot-T.TTTs.png), and for replay.html without --replay.
    #[arg(long, value_name = "DIR", requires = "snapshots")]
    snapshot_dir: Option<PathBuf>,
}

impl ReplayArgs {
    /// Checks the flags before anything runs; the replay asked for, if any.
    fn request(&self) -> anyhow::Result<Option<ReplayRequest>> {
        let wanted = self.replay.is_some() || !self.snapshots.is_empty();
        if self.replay_open && !wanted {
            bail!("--replay-open overlays the open loop in a replay: give --replay FILE.html or --snapshots");
        }
        if let Some(t) = self
            .snapshots
            .iter()
            .find(|t| !(t.is_finite() && **t >= 0.0))
        {
            bail!("--snapshots: {t} is not a time >= 0 (s)");
        }
        Ok(wanted.then(|| ReplayRequest {
            page: self.replay.clone(),
            open_loop: self.replay_open,
            snapshots: self
                .snapshot_dir
                .clone()
                .map(|dir| (self.snapshots.clone(), dir)),
        }))
    }
}

#[derive(Args, Debug)]
struct PresetArgs {
    /// Experiment preset [default: slope].
    #[arg(long, value_enum)]
    experiment: Option<Experiment>,
    /// Network input [default: gyro].
    #[arg(long, value_enum)]
    sensor: Option<Sensor>,
    /// TOML file over the preset; repeat it to lay files over each other (the last one wins).
    #[arg(long, value_name = "FILE")]
    config: Vec<PathBuf>,
}

impl PresetArgs {
    /// The preset and the files over it.
    fn layers(&self) -> ConfigLayers {
        ConfigLayers::preset(self.experiment, self.sensor).files(&self.config)
    }

    /// The layers for testing the controller in `params`: the experiment and sensor it was
    /// trained with unless the flags say otherwise, and its network's shape over the file.
    fn layers_for(&self, params: &Path) -> anyhow::Result<ConfigLayers> {
        let described = Described::read(params)?;
        let experiment = self.experiment.or(described.experiment);
        let sensor = self.sensor.or(described.sensor);
        for (what, flag, file) in [
            (
                "experiment",
                self.experiment.is_none(),
                described.experiment.is_some(),
            ),
            ("sensor", self.sensor.is_none(), described.sensor.is_some()),
        ] {
            if flag && file {
                log::info!("{}: the {what} is the parameter file's", params.display());
            }
        }
        Ok(ConfigLayers::preset(experiment, sensor)
            .files(&self.config)
            .set("network.hidden", described.hidden)
            .set("network.flow_regions", described.flow_regions))
    }
}

impl TrainArgs {
    /// The configuration of a new run: the preset, the files, the flags.
    fn fresh_config(&self) -> anyhow::Result<RunConfig> {
        let cfg = ConfigLayers::preset(self.experiment, self.sensor)
            .files(&self.config)
            .set("optimizer", self.optimizer)
            .set("pso.particles", self.particles)
            .set("pso.iterations", self.iterations)
            .set("pso.workers", self.workers)
            .set("pso.seed", self.seed)
            .set(
                "network.normalize_inputs",
                self.normalize_inputs.then_some(true),
            )
            .resolve()?;
        Ok(cfg)
    }

    /// The run directory `run_dir` to resume and its configuration with the flags a resume
    /// may change; the others are refused.
    fn resumed(&self, run_dir: &Path) -> anyhow::Result<(RunDir, RunConfig)> {
        let fixed = [
            ("--experiment", self.experiment.is_some()),
            ("--sensor", self.sensor.is_some()),
            ("--optimizer", self.optimizer.is_some()),
            ("--particles", self.particles.is_some()),
            ("--seed", self.seed.is_some()),
            ("--normalize-inputs", self.normalize_inputs),
            ("--out", self.out.is_some()),
        ];
        if let Some((flag, _)) = fixed.iter().find(|(_, given)| *given) {
            bail!(
                "{flag} cannot be changed when resuming: the run's settings are in {}; only --iterations, --workers and --config files that change [validation] may be given with --resume",
                run_dir.join(RunDir::CONFIG).display()
            );
        }
        let (dir, stored) = RunDir::open_for_resume(run_dir)?;
        let config = ConfigLayers::over(&stored)
            .files(&self.config)
            .set("pso.iterations", self.iterations)
            .set("pso.workers", self.workers)
            .resolve()?;
        let changed = stored.changed_keys(&config);
        let within = |key: &str, table: &str| {
            key == table
                || key
                    .strip_prefix(table)
                    .is_some_and(|rest| rest.starts_with('.'))
        };
        // The validation race runs after training on the run's archive, which does not depend
        // on it: a new [validation] re-chooses among the same candidates. Anything else would
        // make the checkpoint's search another problem's.
        let resumable = |key: &str| {
            ["pso.iterations", "pso.workers", "validation"]
                .iter()
                .any(|table| within(key, table))
        };
        if let Some(key) = changed.iter().find(|k| !resumable(k)) {
            bail!(
                "`{key}` cannot be changed when resuming (a --config given with --resume may change the [validation] table only; the run's settings are in {}); train a new run for another `{key}`",
                run_dir.join(RunDir::CONFIG).display()
            );
        }
        let validation: Vec<&str> = changed
            .iter()
            .map(String::as_str)
            .filter(|k| within(k, "validation"))
            .collect();
        if !validation.is_empty() {
            log::info!(
                "{}: new validation settings ({}); a finished run chooses its controller again",
                run_dir.display(),
                validation.join(", ")
            );
        }
        Ok((dir, config))
    }
}

fn train(args: TrainArgs, pool: &Pool) -> anyhow::Result<ExitCode> {
    let (dir, config, start) = match &args.resume {
        Some(run_dir) => {
            let (dir, config) = args.resumed(run_dir)?;
            (Some(dir), config, Start::Resume)
        }
        None => (None, args.fresh_config()?, Start::Fresh),
    };
    // A missing FMU or an unsupported sensor fails before anything is created on disk.
    let backend = args.sim.backend()?;
    backend.check(&config)?;
    let dir = match dir {
        Some(dir) => dir,
        None => {
            let out = args
                .out
                .clone()
                .unwrap_or_else(|| RunDir::default_path(Path::new("runs"), &config));
            RunDir::create(&out)?
        }
    };
    let stop = install_stop_handler()?;
    log::info!(
        "run directory {}: {} parameters, {}, {} workers, {}",
        dir.path().display(),
        config.parameter_count(),
        config.search_description(),
        config.pso.workers,
        backend.describe()
    );
    let report = training::train(
        &backend,
        pool,
        &config,
        &dir,
        start,
        stop,
        ProgressDisplay::Auto,
    )?;
    print!("{report}");
    Ok(match report.status {
        RunStatus::Finished => ExitCode::SUCCESS,
        RunStatus::Stopped { .. } => ExitCode::from(EXIT_INTERRUPTED),
    })
}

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
        None if cli.pso => train(cli.train, pool),
        None => bail!("nothing to do: give --pso to train, or a subcommand (config, evaluate, validate, generalize, curve, reproduce, bench); see --help"),
    }
}

impl EvaluateCmd {
    fn run(self) -> anyhow::Result<ExitCode> {
        let mut cfg = self.preset.layers_for(&self.params)?.resolve()?;
        let request = EvaluationRequest {
            world: self.world,
            seed: self.seed,
            label: self.params.display().to_string(),
            csv: self.csv,
            replay: self.replay.request()?,
        };
        let params = load_params_for(&self.params, &mut cfg)?;
        let e = evaluation::evaluate(&self.sim.backend()?, &cfg, &params, &request)?;
        if self.json {
            println!("{}", serde_json::to_string_pretty(&e.result())?);
            for d in &e.drawn {
                let line = d.to_string();
                log::info!("{}", line.split_whitespace().collect::<Vec<_>>().join(" "));
            }
        } else {
            print!("{e}");
        }
        Ok(ExitCode::SUCCESS)
    }
}

impl ValidateCmd {
    fn run(self, pool: &Pool) -> anyhow::Result<ExitCode> {
        let mut cfg = self.preset.layers_for(&self.params)?.resolve()?;
        let params = load_params_for(&self.params, &mut cfg)?;
        let source = self.params.display().to_string();
        print!(
            "{}",
            validate_params(&self.sim.backend()?, pool, &cfg, source, params)?
        );
        Ok(ExitCode::SUCCESS)
    }
}

impl GeneralizeCmd {
    fn run(self, pool: &Pool) -> anyhow::Result<ExitCode> {
        let cfg = self
            .preset
            .layers_for(&self.params)?
            .set("test.worlds", self.worlds)
            .set("test.start_offset_m", self.start_offset)
            .resolve()?;
        let mut cfg = self.set.apply(&cfg).with_context(|| {
            format!(
                "the {} configuration has no test.calibrated distribution",
                serde_name(&cfg.experiment)
            )
        })?;
        let params = load_params_for(&self.params, &mut cfg)?;
        let backend = self.sim.backend()?;
        backend.check(&cfg)?;
        let seed = self.seed;
        let out = self.out.unwrap_or_else(|| {
            PathBuf::from("runs").join(format!(
                "generalize-{}-{}-s{seed}-{}",
                serde_name(&cfg.experiment),
                serde_name(&cfg.sensor),
                utc_stamp(std::time::SystemTime::now())
            ))
        });
        log::info!(
            "{} held-out worlds ({}), closed and open loop, with the {}",
            cfg.test.worlds,
            cfg.test.distribution,
            backend.describe()
        );
        print!(
            "{}",
            generalize_into(&backend, pool, &cfg, &params, seed, &out)?
        );
        Ok(ExitCode::SUCCESS)
    }
}

impl CurveCmd {
    fn run(self, pool: &Pool) -> anyhow::Result<ExitCode> {
        let request = curves::CurveRequest {
            points: self.points,
            worlds: self.worlds,
            seed: self.seed,
            set: self.set,
        };
        let backend = self.sim.backend()?;
        let points = curves::runs_curves(&backend, pool, &self.runs, &request, &self.out)?;
        let title = self.title.unwrap_or_else(|| {
            self.out
                .file_name()
                .map_or_else(String::new, |n| n.to_string_lossy().into_owned())
        });
        curves::write_curves(&self.out, &title, &points)?;
        print!("{}", curves::curves_table(&points));
        println!("curves in {}", self.out.display());
        Ok(ExitCode::SUCCESS)
    }
}

impl ReproduceCmd {
    fn run(self, pool: &Pool) -> anyhow::Result<ExitCode> {
        let (dir, spec) =
            campaign::start_or_resume(self.campaign.as_deref(), self.out, self.resume.as_deref())?;
        let report = dir.report();
        if self.report_only {
            campaign::write_report_only(&spec, &dir)?;
            println!("report in {}", report.display());
            return Ok(ExitCode::SUCCESS);
        }
        let root = dir.path().to_path_buf();
        let backend = self.sim.backend()?;
        let mut runner = CampaignRunner::new(&spec, dir, &backend, install_stop_handler()?);
        runner.pool = pool.clone();
        runner.workers = self.workers;
        runner.runs_at_once = self.runs_at_once;
        let status = runner.run()?;
        println!("report in {}", report.display());
        Ok(match status {
            CampaignStatus::Finished => ExitCode::SUCCESS,
            CampaignStatus::Stopped => {
                println!(
                    "stopped: continue with `orchestrate reproduce --resume {}`",
                    root.display()
                );
                ExitCode::from(EXIT_INTERRUPTED)
            }
        })
    }
}

impl BenchCmd {
    fn run(self, dispatcher: Option<Arc<Dispatcher>>) -> anyhow::Result<ExitCode> {
        if self.mpi.mpi {
            return self.run_mpi(dispatcher);
        }
        let config = ConfigLayers::preset(Some(Experiment::Flat), Some(Sensor::Gyro))
            .set("episode.duration_s", Some(self.seconds))
            .resolve()?;
        let native = CosimBackend::native();
        let default = PathBuf::from(DEFAULT_FMU_PATH);
        let fmu = CosimBackend::with_fmu(self.fmu.as_deref().unwrap_or(&default))?;
        let plant_default = PathBuf::from(cosim::plant_fmu::DEFAULT_PLANT_FMU_PATH);
        let both_fmus =
            (fmu.clone()).with_plant_fmu(self.plant_fmu.as_deref().unwrap_or(&plant_default))?;
        let setup = BenchSetup {
            episodes: self.episodes,
            world: self.world,
            rounds: self.rounds,
            config,
        };
        print!("{setup}");
        print!("{}", setup.run(&native, &fmu, Some(&both_fmus))?);
        Ok(ExitCode::SUCCESS)
    }

    /// `bench --mpi`: on the installed dispatcher's ranks and threads (under mpirun), else on
    /// `--workers` threads.
    fn run_mpi(self, dispatcher: Option<Arc<Dispatcher>>) -> anyhow::Result<ExitCode> {
        let backend = CosimBackend::new(ControllerKind::Fmu, self.fmu.as_deref())?;
        let text = distributed::bench::run(
            backend,
            dispatcher,
            self.mpi.workers,
            self.mpi.particles,
            self.rounds,
            &self.mpi.out,
        )?;
        print!("{text}");
        Ok(ExitCode::SUCCESS)
    }
}

/// Ctrl-C and SIGTERM set the returned flag (the run stops after its current iteration's
/// checkpoint); a second one exits at once.
fn install_stop_handler() -> anyhow::Result<Arc<AtomicBool>> {
    experiments::stop::install_handler()
}
/// Log lines on stderr, printed above the progress bar when one is drawn.
struct StderrLogger {
    level: log::LevelFilter,
    /// Level for the plant's messages: it reports every fall at `info`, one line per fallen
    /// episode, which would bury a training run's progress; shown from `-v` on.
    plant_level: log::LevelFilter,
}

impl log::Log for StderrLogger {
    fn enabled(&self, m: &log::Metadata) -> bool {
        let level =
            if m.target().starts_with("physics_ode") || m.target().starts_with("physics_mujoco") {
                self.plant_level
            } else {
                self.level
            };
        m.level() <= level
    }
    fn log(&self, r: &log::Record) {
        if self.enabled(r.metadata()) {
            let line = format!("[{} {}] {}", r.level(), r.target(), r.args());
            experiments::progress::suspend_bar(|| eprintln!("{line}"));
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
    let plant_level = if level >= log::LevelFilter::Debug {
        level
    } else {
        level.min(log::LevelFilter::Warn)
    };
    let logger = Box::leak(Box::new(StderrLogger { level, plant_level }));
    if log::set_logger(logger).is_ok() {
        log::set_max_level(level);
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
