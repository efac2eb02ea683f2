//! `orchestrate`: train, evaluate and generalize CPG feedback controllers (see `--help`).

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

use anyhow::{bail, Context};
use clap::{Args, Parser, Subcommand};
use orchestrator::config::{Experiment, RunConfig, Sensor, TestSet};
use orchestrator::cosim::{ControllerKind, CosimBackend, DEFAULT_FMU_PATH};
use orchestrator::episode::EpisodeSpec;
use orchestrator::fitness::score;
use orchestrator::replay::{self, TrackRecorder};
use orchestrator::report::{generalization_csv, generalization_svg};
use orchestrator::rundir::{serde_name, utc_stamp, write_atomic, RunDir};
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
    /// The plant: in-process (physics-ode) or the plant FMU; both give the same episodes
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
}

impl SimArgs {
    /// The simulation backend: loads and checks the FMU (unless native).
    fn backend(&self) -> anyhow::Result<CosimBackend> {
        let kind = self.controller.unwrap_or(ControllerKind::Fmu);
        let mut backend = CosimBackend::new(kind, self.fmu.as_deref())?;
        if self.plant == Some(PlantKind::Fmu) || self.plant_fmu.is_some() {
            let default = PathBuf::from(orchestrator::cosim::plant_fmu::DEFAULT_PLANT_FMU_PATH);
            backend = backend.with_plant_fmu(self.plant_fmu.as_deref().unwrap_or(&default))?;
        }
        log::debug!("simulating with the {}", backend.describe());
        Ok(backend)
    }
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
    #[command(flatten)]
    sim: SimArgs,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Print the resolved configuration of a preset (and a file over it) as TOML.
    Config(PresetArgs),
    /// Run one parameter vector in one world and print the episode's figures.
    Evaluate {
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
    },
    /// Score a parameter vector on a run's validation worlds: reproduces the run's
    /// `validation.csv` (give the run's --config RUN/config.toml).
    Validate {
        /// Parameter file, as for `evaluate`.
        params: PathBuf,
        #[command(flatten)]
        preset: PresetArgs,
        #[command(flatten)]
        sim: SimArgs,
    },
    /// Run a parameter vector and the open loop in N held-out worlds (paper Fig. 10 / 12).
    Generalize {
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
    },
    /// Run the paper's experiments as one campaign (a checked-in TOML: experiments x sensors x
    /// repetitions at a scale) and write REPORT.md with its figures; resumable.
    Reproduce {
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
        /// Only rewrite REPORT.md and the figures from what the directory holds.
        #[arg(long)]
        report_only: bool,
        #[command(flatten)]
        sim: SimArgs,
    },
    /// Measure the co-simulation's speed: episodes/s and simulated s per wall s, for 1 and 2
    /// workers, FMU and native controller.
    Bench {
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
    },
}

/// `evaluate`'s 3-D replay and snapshots (see `orchestrator::replay`).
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
    /// Whether anything is to be drawn.
    fn wanted(&self) -> bool {
        self.replay.is_some() || !self.snapshots.is_empty()
    }

    /// Checks the flags before anything runs.
    fn check(&self) -> anyhow::Result<()> {
        if self.replay_open && !self.wanted() {
            bail!("--replay-open overlays the open loop in a replay: give --replay FILE.html or --snapshots");
        }
        if let Some(t) = self
            .snapshots
            .iter()
            .find(|t| !(t.is_finite() && **t >= 0.0))
        {
            bail!("--snapshots: {t} is not a time >= 0 (s)");
        }
        Ok(())
    }
}

/// What `evaluate` runs and writes, besides the parameters and the configuration.
struct EvaluateArgs {
    world: World,
    seed: u64,
    csv: Option<PathBuf>,
    json: bool,
    replay: ReplayArgs,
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
            // Fail on a missing FMU or an unsupported sensor before creating anything on disk.
            args.sim.backend()?.check(&config)?;
            let out = args
                .out
                .clone()
                .unwrap_or_else(|| RunDir::default_path(Path::new("runs"), &config));
            (RunDir::create(&out)?, config, Start::Fresh)
        }
    };
    let backend = args.sim.backend()?;
    backend.check(&config)?;
    let stop = install_stop_handler()?;
    log::info!(
        "run directory {}: {} parameters, {} particles x {} iterations, {} workers, {}",
        dir.path().display(),
        config.parameter_count(),
        config.pso.particles,
        config.pso.iterations,
        config.pso.workers,
        backend.describe()
    );
    let report = training::train(&backend, &config, &dir, start, stop, None)?;
    print!("{}", report.summary.text());
    println!("results in {}", dir.path().display());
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
        Some(Command::Evaluate {
            params,
            world,
            seed,
            csv,
            json,
            replay,
            preset,
            sim,
        }) => evaluate(
            &params,
            &EvaluateArgs {
                world,
                seed,
                csv,
                json,
                replay,
            },
            &preset,
            &sim,
        ),
        Some(Command::Validate {
            params,
            preset,
            sim,
        }) => validate(&params, &preset, &sim),
        Some(Command::Generalize {
            params,
            worlds,
            seed,
            start_offset,
            set,
            out,
            preset,
            sim,
        }) => generalize(
            &params,
            GeneralizeArgs {
                worlds,
                seed,
                start_offset,
                set,
            },
            out,
            &preset,
            &sim,
        ),
        Some(Command::Reproduce {
            campaign,
            out,
            resume,
            workers,
            report_only,
            sim,
        }) => reproduce(campaign, out, resume, workers, report_only, &sim),
        Some(Command::Bench {
            episodes,
            seconds,
            world,
            rounds,
            fmu,
            plant_fmu,
        }) => bench(episodes, seconds, &world, rounds, fmu, plant_fmu),
        None if cli.pso => train(cli.train),
        None => bail!("nothing to do: give --pso to train, or a subcommand (config, evaluate, validate, generalize, reproduce, bench); see --help"),
    }
}

/// Reads a parameter file for `cfg`, checking that its network is the one `cfg` trains.
fn load_params_for(path: &Path, cfg: &RunConfig) -> anyhow::Result<Vec<f64>> {
    let file = training::load_param_file(path)?;
    let expected = CosimBackend::base_controller(cfg);
    if let Some(c) = &file.controller {
        if c.network != expected.network {
            bail!(
                "{} holds a controller whose network reads {} input(s) through {} hidden neuron(s), but --sensor {} with network.hidden = {} reads {} through {}; give the matching --sensor (and --config with [network] hidden)",
                path.display(),
                c.network.inputs.len(),
                c.network.hidden,
                serde_name(&cfg.sensor),
                cfg.network.hidden,
                expected.network.inputs.len(),
                expected.network.hidden
            );
        }
        if c.gait != expected.gait {
            log::warn!(
                "{}: its gait differs from the paper's open-loop gait; only its learned vector (weights and gains) is used",
                path.display()
            );
        }
    }
    if file.params.len() != cfg.parameter_count() {
        bail!(
            "{} has {} parameters, but --sensor {} with {} hidden neurons needs {}; give the run's --sensor and --config",
            path.display(),
            file.params.len(),
            serde_name(&cfg.sensor),
            cfg.network.hidden,
            cfg.parameter_count()
        );
    }
    Ok(file.params)
}

fn evaluate(
    params: &Path,
    args: &EvaluateArgs,
    preset: &PresetArgs,
    sim: &SimArgs,
) -> anyhow::Result<ExitCode> {
    use orchestrator::episode::Backend as _;
    let cfg = preset.resolve()?;
    cfg.validate()?;
    args.replay.check()?;
    let vector = load_params_for(params, &cfg)?;
    let backend = sim.backend()?;
    let mut runner = backend.runner(0, &cfg)?;
    let spec = EpisodeSpec::from_config(&cfg, args.seed);
    let mut track = args
        .replay
        .wanted()
        .then(|| TrackRecorder::new("closed loop", replay::CLOSED_LOOP_COLOR));
    let started = std::time::Instant::now();
    let outcome = run_with_csv(&mut runner, &vector, args, &spec, track.as_mut())?;
    let wall = started.elapsed().as_secs_f64();
    let s = score(&outcome.recording, args.world.finish_m(), cfg.fitness);
    let drawn = match track {
        Some(track) => {
            let closed = track.finish(&outcome, &args.world)?;
            let open = &backend.open_loop_params(&cfg);
            let open = args.replay.replay_open.then_some(open.as_slice());
            let title = format!("{}: {}", args.world, params.display());
            let subtitle = format!("seed {}, {}", args.seed, backend.describe());
            draw_replay(&mut runner, args, &spec, closed, open, (&title, &subtitle))?
        }
        None => Vec::new(),
    };
    if args.json {
        let result = training::WorldResult {
            world: args.world.clone(),
            seed: args.seed,
            fallen: outcome.fallen,
            score: s,
        };
        println!("{}", serde_json::to_string_pretty(&result)?);
        for line in drawn {
            log::info!("{}", line.split_whitespace().collect::<Vec<_>>().join(" "));
        }
        return Ok(ExitCode::SUCCESS);
    }
    print_evaluation(&args.world, &backend, &outcome, &s, &cfg, wall);
    if let Some(p) = &args.csv {
        println!("trajectory     {}", p.display());
    }
    for line in drawn {
        println!("{line}");
    }
    Ok(ExitCode::SUCCESS)
}

/// Runs the episode, writing the trajectory CSV (`args.csv`) and recording `track` as it goes.
fn run_with_csv(
    runner: &mut orchestrator::cosim::CosimRunner<'_>,
    params: &[f64],
    args: &EvaluateArgs,
    spec: &EpisodeSpec,
    track: Option<&mut TrackRecorder>,
) -> anyhow::Result<orchestrator::episode::EpisodeOutcome> {
    let csv = args.csv.as_deref();
    let mut writer = match csv {
        Some(p) => Some(
            physics_ode::TrajectoryWriter::new(std::io::BufWriter::new(
                std::fs::File::create(p)
                    .with_context(|| format!("cannot create {}", p.display()))?,
            ))
            .with_context(|| format!("cannot write {}", p.display()))?,
        ),
        None => None,
    };
    let mut write_error = None;
    let mut write = |o: &physics_ode::Observation| {
        if let Some(w) = writer.as_mut() {
            if let Err(e) = w.write(o) {
                write_error.get_or_insert(e);
            }
        }
    };
    let outcome = match track {
        // only the replay reads the plant's bodies (and so needs the in-process plant)
        Some(t) => runner.run_inspected(params, &args.world, spec, &mut |plant, o| {
            t.record(plant, o);
            write(o);
        })?,
        None => runner.run_observed(params, &args.world, spec, &mut write)?,
    };
    if let (Some(w), Some(p)) = (writer, csv) {
        if let Some(e) = write_error {
            return Err(e).with_context(|| format!("cannot write {}", p.display()));
        }
        w.finish()
            .with_context(|| format!("cannot write {}", p.display()))?;
    }
    Ok(outcome)
}

/// Writes the replay page (and the snapshots) of the closed loop, with the open loop of
/// `open_params` overlaid when given; returns the lines that say what was written.
fn draw_replay(
    runner: &mut orchestrator::cosim::CosimRunner<'_>,
    args: &EvaluateArgs,
    spec: &EpisodeSpec,
    (closed, scene): (replay::Track, replay::Scene),
    open_params: Option<&[f64]>,
    (title, subtitle): (&str, &str),
) -> anyhow::Result<Vec<String>> {
    let r = &args.replay;
    let mut tracks = vec![closed];
    if let Some(open) = open_params {
        let mut rec = TrackRecorder::new("open loop", replay::OPEN_LOOP_COLOR);
        let outcome =
            runner.run_inspected(open, &args.world, spec, &mut |p, o| rec.record(p, o))?;
        tracks.push(rec.finish(&outcome, &args.world)?.0);
    }
    let page = replay::Replay::new(title, subtitle, &args.world, scene, tracks);
    let html = match (&r.replay, &r.snapshot_dir) {
        (Some(p), _) => p.clone(),
        (None, Some(dir)) => {
            std::fs::create_dir_all(dir)
                .with_context(|| format!("cannot create {}", dir.display()))?;
            dir.join("replay.html")
        }
        (None, None) => unreachable!("a replay is drawn only when wanted"),
    };
    page.write(&html)?;
    let size = std::fs::metadata(&html).map_or(0, |m| m.len());
    let mut lines = vec![format!(
        "replay         {} ({:.1} MB; open it in a browser)",
        html.display(),
        size as f64 / 1e6
    )];
    if let Some(dir) = &r.snapshot_dir {
        let chromium = replay::browser::Chromium::find()?;
        for f in replay::browser::snapshots(&chromium, &html, &r.snapshots, dir)? {
            lines.push(format!("snapshot       {}", f.display()));
        }
    }
    Ok(lines)
}

/// The text report of one episode.
fn print_evaluation(
    world: &World,
    backend: &CosimBackend,
    outcome: &orchestrator::episode::EpisodeOutcome,
    s: &orchestrator::fitness::EpisodeScore,
    cfg: &RunConfig,
    wall: f64,
) {
    let end = if outcome.fallen {
        format!("fell: {}", outcome.note.as_deref().unwrap_or("?"))
    } else if s.finished {
        "reached the finish line".to_string()
    } else {
        "time limit".to_string()
    };
    println!("world          {world}");
    println!("controller     {}", backend.describe());
    println!("ended          {end}");
    println!("duration       {:.3} s (tau)", s.duration_s);
    println!("distance       {:.3} m (rho, capped at the finish)", s.rho);
    println!(
        "speed          {:.3} m/s",
        if s.duration_s > 0.0 {
            outcome.recording.distance_m / s.duration_s
        } else {
            0.0
        }
    );
    println!(
        "mean |pitch|   {:.4} rad ({:.2} deg) -> Theta_P {:.4} (beta_P {})",
        s.mean_abs_pitch,
        s.mean_abs_pitch.to_degrees(),
        s.theta_pitch,
        cfg.fitness.beta_pitch
    );
    println!(
        "mean |roll|    {:.4} rad ({:.2} deg) -> Theta_R {:.4} (beta_R {})",
        s.mean_abs_roll,
        s.mean_abs_roll.to_degrees(),
        s.theta_roll,
        cfg.fitness.beta_roll
    );
    println!("fitness        {} (Eq. 19)", s.fitness);
    println!(
        "wall time      {wall:.2} s ({:.0}x real time)",
        s.duration_s / wall.max(1e-9)
    );
}

fn validate(params: &Path, preset: &PresetArgs, sim: &SimArgs) -> anyhow::Result<ExitCode> {
    let cfg = preset.resolve()?;
    cfg.validate()?;
    anyhow::ensure!(
        cfg.validation.worlds > 0,
        "the configuration has validation.worlds = 0; give the run's --config RUN/config.toml"
    );
    let vector = load_params_for(params, &cfg)?;
    let backend = sim.backend()?;
    backend.check(&cfg)?;
    let scored = training::validate_candidates(
        &backend,
        &cfg,
        vec![(params.display().to_string(), f64::NAN, vector)],
    )?;
    let v = &scored[0];
    println!(
        "validation fitness {} (mean Eq. 19 over {} validation worlds of seed {}), {:.0} % finished",
        v.validation_fitness,
        cfg.validation.worlds,
        cfg.pso.seed,
        100.0 * v.validation_success
    );
    Ok(ExitCode::SUCCESS)
}

/// What `generalize` tests.
struct GeneralizeArgs {
    worlds: Option<usize>,
    seed: u64,
    start_offset: Option<f64>,
    set: TestSet,
}

fn generalize(
    params: &Path,
    args: GeneralizeArgs,
    out: Option<PathBuf>,
    preset: &PresetArgs,
    sim: &SimArgs,
) -> anyhow::Result<ExitCode> {
    let mut cfg = preset.resolve()?;
    if let Some(n) = args.worlds {
        cfg.test.worlds = n;
    }
    if let Some(o) = args.start_offset {
        cfg.test.start_offset_m = o;
    }
    let cfg = args.set.apply(&cfg).with_context(|| {
        format!(
            "the {} configuration has no test.calibrated distribution",
            serde_name(&cfg.experiment)
        )
    })?;
    cfg.validate()?;
    let params = load_params_for(params, &cfg)?;
    let backend = sim.backend()?;
    backend.check(&cfg)?;
    let seed = args.seed;
    let out = out.unwrap_or_else(|| {
        PathBuf::from("runs").join(format!(
            "generalize-{}-{}-s{seed}-{}",
            serde_name(&cfg.experiment),
            serde_name(&cfg.sensor),
            utc_stamp(std::time::SystemTime::now())
        ))
    });
    std::fs::create_dir_all(&out).with_context(|| format!("cannot create {}", out.display()))?;
    log::info!(
        "{} held-out worlds ({}), closed and open loop, with the {}",
        cfg.test.worlds,
        cfg.test.distribution,
        backend.describe()
    );
    let g = training::generalize(&backend, &cfg, &params, cfg.test.worlds, seed)?;
    let figures = g.figures(&cfg.test.success_m);
    let csv = out.join("generalization.csv");
    let svg = out.join("generalization.svg");
    let json = out.join("generalization.json");
    write_atomic(&csv, generalization_csv(&g).as_bytes())
        .with_context(|| format!("cannot write {}", csv.display()))?;
    let title = format!(
        "{} / {}: {} held-out worlds ({}), closed vs open loop",
        serde_name(&cfg.experiment),
        serde_name(&cfg.sensor),
        cfg.test.worlds,
        cfg.test.distribution
    );
    write_atomic(&svg, generalization_svg(&g, &title).as_bytes())
        .with_context(|| format!("cannot write {}", svg.display()))?;
    write_atomic(&json, serde_json::to_string_pretty(&g)?.as_bytes())
        .with_context(|| format!("cannot write {}", json.display()))?;
    print!("{}", orchestrator::report::test_figures_text(&figures));
    println!(
        "results in {} (generalization.csv, .svg, .json)",
        out.display()
    );
    Ok(ExitCode::SUCCESS)
}

fn reproduce(
    campaign: Option<PathBuf>,
    out: Option<PathBuf>,
    resume: Option<PathBuf>,
    workers: Option<usize>,
    report_only: bool,
    sim: &SimArgs,
) -> anyhow::Result<ExitCode> {
    use orchestrator::campaign::{CampaignDir, CampaignRunner, CampaignSpec, CampaignStatus};
    let (cdir, spec) = match (resume, campaign) {
        (Some(dir), _) => CampaignDir::open(&dir)?,
        (None, Some(file)) => {
            let spec = CampaignSpec::load(&file)?;
            let dir = out.unwrap_or_else(|| {
                PathBuf::from("runs").join(format!(
                    "reproduce-{}-{}",
                    spec.scale,
                    utc_stamp(std::time::SystemTime::now())
                ))
            });
            (CampaignDir::create(&dir, &spec)?, spec)
        }
        (None, None) => bail!("give --campaign FILE or --resume DIR"),
    };
    let dir = cdir.path().to_path_buf();
    if report_only {
        let status = if orchestrator::campaign::is_complete(&spec, &cdir) {
            CampaignStatus::Finished
        } else {
            CampaignStatus::Stopped
        };
        orchestrator::reproduction::write_report(&spec, &cdir, status)?;
        println!("report in {}", dir.join("REPORT.md").display());
        return Ok(ExitCode::SUCCESS);
    }
    let backend = sim.backend()?;
    let stop = install_stop_handler()?;
    let mut runner = CampaignRunner::new(&spec, cdir, &backend, stop);
    runner.workers = workers;
    let status = runner.run()?;
    println!("report in {}", dir.join("REPORT.md").display());
    Ok(match status {
        CampaignStatus::Finished => ExitCode::SUCCESS,
        CampaignStatus::Stopped => {
            println!(
                "stopped: continue with `orchestrate reproduce --resume {}`",
                dir.display()
            );
            ExitCode::from(EXIT_INTERRUPTED)
        }
    })
}

/// Ctrl-C and SIGTERM set the returned flag (the run stops after its current iteration's
/// checkpoint); a second one exits at once.
fn install_stop_handler() -> anyhow::Result<Arc<AtomicBool>> {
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
    Ok(stop)
}

fn bench(
    episodes: usize,
    seconds: f64,
    world: &World,
    rounds: usize,
    fmu: Option<PathBuf>,
    plant_fmu: Option<PathBuf>,
) -> anyhow::Result<ExitCode> {
    use orchestrator::bench::{bench_params, run, BenchResult};
    let mut cfg = RunConfig::preset(Experiment::Flat, Sensor::Gyro);
    cfg.episode.duration_s = seconds;
    cfg.validate()?;
    let native = CosimBackend::native();
    let default = PathBuf::from(DEFAULT_FMU_PATH);
    let fmu_backend = CosimBackend::with_fmu(fmu.as_deref().unwrap_or(&default))?;
    let plant_default = PathBuf::from(orchestrator::cosim::plant_fmu::DEFAULT_PLANT_FMU_PATH);
    let both_fmus = CosimBackend::with_fmu(fmu.as_deref().unwrap_or(&default))?
        .with_plant_fmu(plant_fmu.as_deref().unwrap_or(&plant_default))?;
    let params = bench_params(&native, &cfg);
    let cases: [(&str, &CosimBackend, usize); 6] = [
        ("native", &native, 1),
        ("fmu", &fmu_backend, 1),
        ("native", &native, 2),
        ("fmu", &fmu_backend, 2),
        ("fmu+plant", &both_fmus, 1),
        ("fmu+plant", &both_fmus, 2),
    ];
    println!(
        "{episodes} episodes of {seconds} s in {world} per case, fastest of {} round(s); {} cores",
        rounds.max(1),
        std::thread::available_parallelism().map_or(1, |n| n.get())
    );
    let mut best: Vec<Option<BenchResult>> = vec![None; cases.len()];
    // Rounds interleave the cases, so a burst of load on the shared machine hits all alike.
    for _ in 0..rounds.max(1) {
        for (k, (_, backend, workers)) in cases.iter().enumerate() {
            let r = run(*backend, &cfg, &params, world, episodes, *workers)?;
            if best[k].as_ref().map_or(true, |b| r.wall_s < b.wall_s) {
                best[k] = Some(r);
            }
        }
    }
    let best: Vec<BenchResult> = best
        .into_iter()
        .map(|b| b.expect("one round at least"))
        .collect();
    println!("controller  workers  episodes/s  simulated s / wall s  CPU ms / simulated s   (fmu+plant: the plant FMU too)");
    for ((name, _, workers), r) in cases.iter().zip(&best) {
        println!(
            "{name:<10}  {workers:>7}  {:>10.2}  {:>20.1}  {:>20.2}",
            r.episodes_per_s(),
            r.realtime_factor(),
            r.cpu_ms_per_simulated_s()
        );
    }
    let overhead = |fmu: &BenchResult, nat: &BenchResult| 100.0 * (fmu.wall_s / nat.wall_s - 1.0);
    println!(
        "FMU overhead over native: {:+.1}% (1 worker), {:+.1}% (2 workers)   [target <= 5%]",
        overhead(&best[1], &best[0]),
        overhead(&best[3], &best[2])
    );
    let cpu_overhead = |a: &BenchResult, b: &BenchResult| {
        100.0 * (a.cpu_ms_per_simulated_s() / b.cpu_ms_per_simulated_s() - 1.0)
    };
    println!(
        "plant FMU over in-process plant: {:+.1}% wall, {:+.1}% CPU (1 worker); {:+.1}% wall, {:+.1}% CPU (2 workers)   [target <= 5%]",
        overhead(&best[4], &best[1]),
        cpu_overhead(&best[4], &best[1]),
        overhead(&best[5], &best[3]),
        cpu_overhead(&best[5], &best[3])
    );
    println!(
        "2 workers / 1 worker:     {:.2}x (native), {:.2}x (FMU)           [target >= 1.8x]",
        best[2].episodes_per_s() / best[0].episodes_per_s(),
        best[3].episodes_per_s() / best[1].episodes_per_s()
    );
    Ok(ExitCode::SUCCESS)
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
        let level = if m.target().starts_with("physics_ode") {
            self.plant_level
        } else {
            self.level
        };
        m.level() <= level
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
    match run(cli) {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}
