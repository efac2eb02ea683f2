//! The command line: what `orchestrate` accepts (clap), and the configuration each flag set
//! stands for.

use std::path::{Path, PathBuf};

use anyhow::bail;
use clap::{Args, Parser, Subcommand};
use cosim::{ControllerKind, CosimBackend, World};
use experiments::config::{ConfigLayers, Experiment, OptimizerName, RunConfig, Sensor, TestSet};
use experiments::evaluation::ReplayRequest;
use experiments::params_file::Described;
use experiments::rundir::RunDir;

/// Learn CPG sensory feedback for the Oncilla quadruped by PSO (the paper "Learning Robot Gait
/// Stability using Neural Networks as Sensory Feedback Function for Central Pattern Generators").
#[derive(Parser, Debug)]
#[command(name = "orchestrate", version, args_conflicts_with_subcommands = true)]
pub(crate) struct Cli {
    /// Run (or resume) a training run (the PSO, ARS or sep-CMA-ES: --optimizer).
    #[arg(long)]
    pub(crate) pso: bool,
    #[command(flatten)]
    pub(crate) train: TrainArgs,
    /// More log output (-v debug, -vv trace); RUST_LOG=level works too.
    #[arg(short, long, action = clap::ArgAction::Count, global = true)]
    pub(crate) verbose: u8,
    #[command(subcommand)]
    pub(crate) command: Option<Command>,
}

/// Which controller runs in the co-simulation.
#[derive(Args, Debug, Clone, Default)]
pub(crate) struct SimArgs {
    /// The controller: the packaged FMU (loaded with an FMI 2.0 importer) or the same
    /// controller in-process; both give bit-identical results [default: fmu].
    #[arg(long, value_enum)]
    pub(crate) controller: Option<ControllerKind>,
    /// The controller FMU [default: target/fmu/CpgFeedbackController.fmu, built by `make fmu`].
    #[arg(long, value_name = "FMU")]
    pub(crate) fmu: Option<PathBuf>,
    /// The plant: in-process (physics-ode) or the plant FMU; both give the same episodes
    /// [default: native].
    #[arg(long, value_enum)]
    pub(crate) plant: Option<PlantKind>,
    /// The plant FMU for `--plant fmu` [default: target/fmu/OncillaPlant.fmu, built by `make fmu`].
    #[arg(long, value_name = "FMU")]
    pub(crate) plant_fmu: Option<PathBuf>,
}

/// Where the plant runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub(crate) enum PlantKind {
    /// physics-ode in this process.
    Native,
    /// The plant FMU (`OncillaPlant.fmu`), loaded with the FMI 2.0 importer.
    Fmu,
}

impl SimArgs {
    /// The simulation backend: loads and checks the FMU (unless native).
    pub(crate) fn backend(&self) -> anyhow::Result<CosimBackend> {
        let kind = self.controller.unwrap_or(ControllerKind::Fmu);
        let mut backend = CosimBackend::new(kind, self.fmu.as_deref())?;
        if self.plant == Some(PlantKind::Fmu) || self.plant_fmu.is_some() {
            let default = PathBuf::from(cosim::plant_fmu::DEFAULT_PLANT_FMU_PATH);
            backend = backend.with_plant_fmu(self.plant_fmu.as_deref().unwrap_or(&default))?;
        }
        log::debug!("simulating with the {}", backend.describe());
        Ok(backend)
    }
}

#[derive(Args, Debug, Default)]
pub(crate) struct TrainArgs {
    /// Experiment preset [default: slope].
    #[arg(long, value_enum)]
    pub(crate) experiment: Option<Experiment>,
    /// Network input [default: gyro].
    #[arg(long, value_enum)]
    pub(crate) sensor: Option<Sensor>,
    /// The optimizer (preset: pso); its settings are the file's `[pso]`, `[ars]` or
    /// `[sep_cma]` (see `orchestrate config`).
    #[arg(long, value_enum)]
    pub(crate) optimizer: Option<OptimizerName>,
    /// Swarm size (preset: 100).
    #[arg(long)]
    pub(crate) particles: Option<usize>,
    /// Iterations, the initial swarm included (preset: 300).
    #[arg(long)]
    pub(crate) iterations: Option<usize>,
    /// Worker threads (preset: all cores); never changes the result.
    #[arg(long)]
    pub(crate) workers: Option<usize>,
    /// Run seed (preset: 0).
    #[arg(long)]
    pub(crate) seed: Option<u64>,
    /// Run directory to create [default: runs/EXPERIMENT-SENSOR-sSEED-TIMESTAMP].
    #[arg(long, value_name = "DIR")]
    pub(crate) out: Option<PathBuf>,
    /// TOML file with any other setting, over the experiment's preset (see `orchestrate config`).
    #[arg(long, value_name = "FILE")]
    pub(crate) config: Option<PathBuf>,
    /// Continue the run in RUN_DIR from its checkpoint (only --iterations and --workers may change).
    #[arg(long, value_name = "RUN_DIR")]
    pub(crate) resume: Option<PathBuf>,
    #[command(flatten)]
    pub(crate) sim: SimArgs,
}

#[derive(Subcommand, Debug)]
pub(crate) enum Command {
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
pub(crate) struct EvaluateCmd {
    /// Parameter file: best_params.json (a controller configuration), a JSON array, or an
    /// object with a `params` array.
    pub(crate) params: PathBuf,
    #[arg(
        long,
        help = "flat[:COURSE_M] | slope:ANGLE_RAD[:COURSE_M] | heightmap:H_MAX_M[:SEED[:COURSE_M]]"
    )]
    pub(crate) world: World,
    /// Episode seed (sensor noise, start offset).
    #[arg(long, default_value_t = 0)]
    pub(crate) seed: u64,
    /// Write the trajectory (pose, joints, targets, contacts per control step) as CSV here.
    #[arg(long, value_name = "FILE")]
    pub(crate) csv: Option<PathBuf>,
    /// Print the result as JSON instead of text.
    #[arg(long)]
    pub(crate) json: bool,
    #[command(flatten)]
    pub(crate) replay: ReplayArgs,
    #[command(flatten)]
    pub(crate) preset: PresetArgs,
    #[command(flatten)]
    pub(crate) sim: SimArgs,
}

#[derive(Args, Debug)]
pub(crate) struct ValidateCmd {
    /// Parameter file, as for `evaluate`.
    pub(crate) params: PathBuf,
    #[command(flatten)]
    pub(crate) preset: PresetArgs,
    #[command(flatten)]
    pub(crate) sim: SimArgs,
}

#[derive(Args, Debug)]
pub(crate) struct GeneralizeCmd {
    /// Parameter file, as for `evaluate`.
    pub(crate) params: PathBuf,
    /// Number of held-out worlds [default: the configuration's test.worlds, 100].
    #[arg(long)]
    pub(crate) worlds: Option<usize>,
    /// Seed of the worlds and episodes (the test stream: never a training world).
    #[arg(long, default_value_t = 0)]
    pub(crate) seed: u64,
    /// Random start position within +- this many m [default: test.start_offset_m, 0.1].
    #[arg(long)]
    pub(crate) start_offset: Option<f64>,
    /// Which test distribution: the paper's, or the one calibrated to the paper's
    /// open-loop success rate (see the README).
    #[arg(long, value_enum, default_value_t = TestSet::Paper)]
    pub(crate) set: TestSet,
    /// Directory for generalization.csv and generalization.svg
    /// [default: runs/generalize-EXPERIMENT-SENSOR-sSEED-TIMESTAMP].
    #[arg(long, value_name = "DIR")]
    pub(crate) out: Option<PathBuf>,
    #[command(flatten)]
    pub(crate) preset: PresetArgs,
    #[command(flatten)]
    pub(crate) sim: SimArgs,
}

#[derive(Args, Debug)]
pub(crate) struct CurveCmd {
    /// Run directories (of one experiment; any optimizers).
    #[arg(required = true)]
    pub(crate) runs: Vec<PathBuf>,
    /// Points per run, spread evenly from the first iteration to the last.
    #[arg(long, default_value_t = 4)]
    pub(crate) points: usize,
    /// Held-out worlds per point.
    #[arg(long, default_value_t = 100)]
    pub(crate) worlds: usize,
    /// Seed of the worlds and episodes (the test stream: never a training world).
    #[arg(long, default_value_t = 0)]
    pub(crate) seed: u64,
    /// Which test distribution (as for `generalize`).
    #[arg(long, value_enum, default_value_t = TestSet::Paper)]
    pub(crate) set: TestSet,
    /// Directory for curves.csv, curves.svg and the points kept per run.
    #[arg(long, value_name = "DIR")]
    pub(crate) out: PathBuf,
    /// The chart's title [default: the directory's name].
    #[arg(long)]
    pub(crate) title: Option<String>,
    #[command(flatten)]
    pub(crate) sim: SimArgs,
}

#[derive(Args, Debug)]
pub(crate) struct ReproduceCmd {
    /// The campaign file (e.g. campaigns/small.toml).
    #[arg(long, value_name = "FILE", required_unless_present = "resume")]
    pub(crate) campaign: Option<PathBuf>,
    /// Campaign directory to create [default: runs/reproduce-SCALE-TIMESTAMP].
    #[arg(long, value_name = "DIR", conflicts_with = "resume")]
    pub(crate) out: Option<PathBuf>,
    /// Continue the campaign in DIR (after Ctrl-C or a crash): nothing done is redone.
    #[arg(long, value_name = "DIR")]
    pub(crate) resume: Option<PathBuf>,
    /// Worker threads [default: all cores]; never changes a result.
    #[arg(long)]
    pub(crate) workers: Option<usize>,
    /// Training runs trained at once, sharing the workers (what keeps many MPI ranks busy:
    /// see docs/cluster/README.md); never changes a result.
    #[arg(long, default_value_t = 1)]
    pub(crate) runs_at_once: usize,
    /// Only rewrite REPORT.md and the figures from what the directory holds.
    #[arg(long)]
    pub(crate) report_only: bool,
    #[command(flatten)]
    pub(crate) sim: SimArgs,
}

#[derive(Args, Debug)]
pub(crate) struct BenchCmd {
    /// Episodes per case.
    #[arg(long, default_value_t = 8)]
    pub(crate) episodes: usize,
    /// Simulated seconds per episode.
    #[arg(long, default_value_t = 5.0)]
    pub(crate) seconds: f64,
    /// The world.
    #[arg(long, default_value = "flat")]
    pub(crate) world: World,
    /// Repetitions of every case (the fastest counts: the machine may be shared).
    #[arg(long, default_value_t = 2)]
    pub(crate) rounds: usize,
    /// The controller FMU [default: target/fmu/CpgFeedbackController.fmu].
    #[arg(long, value_name = "FMU")]
    pub(crate) fmu: Option<PathBuf>,
    /// The plant FMU [default: target/fmu/OncillaPlant.fmu].
    #[arg(long, value_name = "FMU")]
    pub(crate) plant_fmu: Option<PathBuf>,
    #[command(flatten)]
    pub(crate) mpi: BenchMpiArgs,
}

/// `bench --mpi`: the distributed layer's figures (run it as docs/cluster/bench-mpi.sh does).
#[derive(Args, Debug, Clone)]
pub(crate) struct BenchMpiArgs {
    /// Measure the distributed layer instead, on the ranks x threads this was started with
    /// (threads only outside mpirun): evaluations/s of slope controllers spread over the
    /// search space (uneven episodes), the MPI overhead, dynamic vs static scheduling, and the
    /// cluster model of the paper's campaign.
    #[arg(long)]
    pub(crate) mpi: bool,
    /// Worker threads of this rank (threads only: in all).
    #[arg(long, default_value_t = 2)]
    pub(crate) workers: usize,
    /// Particles of the measured swarm.
    #[arg(long, default_value_t = 40)]
    pub(crate) particles: usize,
    /// The JSON file the record is added to (its summary covers every record in it).
    #[arg(long, value_name = "FILE", default_value = "runs/bench-mpi.json")]
    pub(crate) out: PathBuf,
}

/// `evaluate`'s 3-D replay and snapshots (see the `replay` crate).
#[derive(Args, Debug, Clone, Default)]
pub(crate) struct ReplayArgs {
    /// Write a 3-D replay of the episode here: one self-contained HTML file (three.js embedded,
    /// no network needed) with the terrain, every body at every control step, contacts, the
    /// camera's field of view, a time slider and plots of pitch, roll and distance.
    #[arg(long, value_name = "FILE.html")]
    pub(crate) replay: Option<PathBuf>,
    /// Also run the open loop in the same world with the same seed and start, and overlay it
    /// in the replay (blue trunk; the closed loop's is orange).
    #[arg(long)]
    pub(crate) replay_open: bool,
    /// Write PNG snapshots of the 3-D scene at these times (s), seen from the robot's left side
    /// (the paper's Fig. 9), e.g. --snapshots 2,5.5,9; needs headless Chromium.
    #[arg(
        long,
        value_name = "T1,T2,...",
        value_delimiter = ',',
        requires = "snapshot_dir"
    )]
    pub(crate) snapshots: Vec<f64>,
    /// Directory for the snapshots (snapshot-T.TTTs.png), and for replay.html without --replay.
    #[arg(long, value_name = "DIR", requires = "snapshots")]
    pub(crate) snapshot_dir: Option<PathBuf>,
}

impl ReplayArgs {
    /// Checks the flags before anything runs; the replay asked for, if any.
    pub(crate) fn request(&self) -> anyhow::Result<Option<ReplayRequest>> {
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
pub(crate) struct PresetArgs {
    /// Experiment preset [default: slope].
    #[arg(long, value_enum)]
    pub(crate) experiment: Option<Experiment>,
    /// Network input [default: gyro].
    #[arg(long, value_enum)]
    pub(crate) sensor: Option<Sensor>,
    /// TOML file over the preset.
    #[arg(long, value_name = "FILE")]
    pub(crate) config: Option<PathBuf>,
}

impl PresetArgs {
    /// The preset and the file over it.
    pub(crate) fn layers(&self) -> ConfigLayers {
        ConfigLayers::preset(self.experiment, self.sensor).file(self.config.as_deref())
    }

    /// The layers for testing the controller in `params`: the experiment and sensor it was
    /// trained with unless the flags say otherwise, and its network's shape over the file.
    pub(crate) fn layers_for(&self, params: &Path) -> anyhow::Result<ConfigLayers> {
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
            .file(self.config.as_deref())
            .set("network.hidden", described.hidden)
            .set("network.flow_regions", described.flow_regions))
    }
}

impl TrainArgs {
    /// The configuration of a new run: the preset, the file, the flags.
    pub(crate) fn fresh_config(&self) -> anyhow::Result<RunConfig> {
        let cfg = ConfigLayers::preset(self.experiment, self.sensor)
            .file(self.config.as_deref())
            .set("optimizer", self.optimizer)
            .set("pso.particles", self.particles)
            .set("pso.iterations", self.iterations)
            .set("pso.workers", self.workers)
            .set("pso.seed", self.seed)
            .resolve()?;
        Ok(cfg)
    }

    /// The run directory `run_dir` to resume and its configuration with the flags a resume
    /// may change; the others are refused.
    pub(crate) fn resumed(&self, run_dir: &Path) -> anyhow::Result<(RunDir, RunConfig)> {
        let fixed = [
            ("--experiment", self.experiment.is_some()),
            ("--sensor", self.sensor.is_some()),
            ("--optimizer", self.optimizer.is_some()),
            ("--particles", self.particles.is_some()),
            ("--seed", self.seed.is_some()),
            ("--out", self.out.is_some()),
            ("--config", self.config.is_some()),
        ];
        if let Some((flag, _)) = fixed.iter().find(|(_, given)| *given) {
            bail!(
                "{flag} cannot be changed when resuming: the run's settings are in {}; only --iterations and --workers may be given with --resume",
                run_dir.join(RunDir::CONFIG).display()
            );
        }
        let (dir, config) = RunDir::open_for_resume(run_dir)?;
        let config = ConfigLayers::over(&config)
            .set("pso.iterations", self.iterations)
            .set("pso.workers", self.workers)
            .resolve()?;
        Ok((dir, config))
    }
}
