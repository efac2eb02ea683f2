//! What each command does: one library call on the parsed flags, its result printed.

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::atomic::AtomicBool;
use std::sync::Arc;

use anyhow::Context;
use campaigns::{runner as campaign, CampaignRunner, CampaignStatus};
use cosim::{ControllerKind, CosimBackend, DEFAULT_FMU_PATH};
use distributed::Dispatcher;
use experiments::bench::BenchSetup;
use experiments::config::{ConfigLayers, Experiment, Sensor};
use experiments::curves;
use experiments::evaluation::{self, EvaluationRequest};
use experiments::generalization::generalize_into;
use experiments::params_file::load_params_for;
use experiments::progress::ProgressDisplay;
use experiments::rundir::{serde_name, utc_stamp, RunDir};
use experiments::stop::EXIT_INTERRUPTED;
use experiments::training::{self, Start};
use experiments::validation::validate_params;
use experiments::{Backend, Pool};
use pso::RunStatus;

use crate::args::{
    BenchCmd, CurveCmd, EvaluateCmd, GeneralizeCmd, ReproduceCmd, TrainArgs, ValidateCmd,
};

pub(crate) fn train(args: TrainArgs, pool: &Pool) -> anyhow::Result<ExitCode> {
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

impl EvaluateCmd {
    pub(crate) fn run(self) -> anyhow::Result<ExitCode> {
        let cfg = self.preset.layers_for(&self.params)?.resolve()?;
        let request = EvaluationRequest {
            world: self.world,
            seed: self.seed,
            label: self.params.display().to_string(),
            csv: self.csv,
            replay: self.replay.request()?,
        };
        let params = load_params_for(&self.params, &cfg)?;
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
    pub(crate) fn run(self, pool: &Pool) -> anyhow::Result<ExitCode> {
        let cfg = self.preset.layers_for(&self.params)?.resolve()?;
        let params = load_params_for(&self.params, &cfg)?;
        let source = self.params.display().to_string();
        print!(
            "{}",
            validate_params(&self.sim.backend()?, pool, &cfg, source, params)?
        );
        Ok(ExitCode::SUCCESS)
    }
}

impl GeneralizeCmd {
    pub(crate) fn run(self, pool: &Pool) -> anyhow::Result<ExitCode> {
        let cfg = self
            .preset
            .layers_for(&self.params)?
            .set("test.worlds", self.worlds)
            .set("test.start_offset_m", self.start_offset)
            .resolve()?;
        let cfg = self.set.apply(&cfg).with_context(|| {
            format!(
                "the {} configuration has no test.calibrated distribution",
                serde_name(&cfg.experiment)
            )
        })?;
        let params = load_params_for(&self.params, &cfg)?;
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
    pub(crate) fn run(self, pool: &Pool) -> anyhow::Result<ExitCode> {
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
    pub(crate) fn run(self, pool: &Pool) -> anyhow::Result<ExitCode> {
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
    pub(crate) fn run(self, dispatcher: Option<Arc<Dispatcher>>) -> anyhow::Result<ExitCode> {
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
    pub(crate) fn run_mpi(self, dispatcher: Option<Arc<Dispatcher>>) -> anyhow::Result<ExitCode> {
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
pub(crate) fn install_stop_handler() -> anyhow::Result<Arc<AtomicBool>> {
    experiments::stop::install_handler()
}
