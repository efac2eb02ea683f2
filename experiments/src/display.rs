//! What every command prints: the `Display` of each result (a training run's summary, an
//! evaluated episode, a validation score, a held-out test's figures, the benchmark's table),
//! kept apart from the code that computes them.

use std::fmt;

use crate::bench::{BenchResult, BenchSetup, BenchTable};
use crate::evaluation::{Drawn, Evaluation};
use crate::generalization::{GeneralizationReport, TestFigures};
use crate::training::TrainingReport;
use crate::validation::ValidationScore;

/// A held-out test's figures as lines of text (what `generalize` prints).
impl fmt::Display for TestFigures {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use crate::generalization::relative_change as change;
        for (d, c, o) in &self.success {
            writeln!(
                f,
                "success at {d} m: closed loop {:.0} %, open loop {:.0} % ({} worlds)",
                100.0 * c,
                100.0 * o,
                self.worlds
            )?;
        }
        writeln!(
            f,
            "closed loop >= open loop in {:.0} % of the worlds, better in {:.0} %",
            100.0 * self.closed_at_least_open,
            100.0 * self.closed_better
        )?;
        let (dc, dopen) = self.distance_m;
        writeln!(
            f,
            "distance: closed loop {dc:.3} m, open loop {dopen:.3} m on average ({:+.0} %)",
            100.0 * change(dc, dopen)
        )?;
        for (name, (c, o)) in [("pitch", self.mean_abs_pitch), ("roll", self.mean_abs_roll)] {
            writeln!(
                f,
                "mean |{name}|: closed loop {c:.4} rad, open loop {o:.4} rad ({:+.0} %)",
                100.0 * change(c, o)
            )?;
        }
        let (vc, vo) = self.speed_m_s;
        writeln!(
            f,
            "speed: closed loop {vc:.3} m/s, open loop {vo:.3} m/s ({:+.1} %)",
            100.0 * change(vc, vo)
        )
    }
}

/// The figures, then where the files are.
impl fmt::Display for GeneralizationReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.figures)?;
        writeln!(
            f,
            "results in {} (generalization.csv, .svg, .json)",
            self.dir.display()
        )
    }
}

/// The text report of one episode (what `evaluate` prints), then the files it wrote.
impl fmt::Display for Evaluation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (s, outcome) = (&self.score, &self.outcome);
        let end = if outcome.fallen {
            format!("fell: {}", outcome.note.as_deref().unwrap_or("?"))
        } else if s.finished {
            "reached the finish line".to_string()
        } else {
            "time limit".to_string()
        };
        let speed = if s.duration_s > 0.0 {
            outcome.recording.distance_m / s.duration_s
        } else {
            0.0
        };
        writeln!(f, "world          {}", self.world)?;
        writeln!(f, "controller     {}", self.controller)?;
        writeln!(f, "ended          {end}")?;
        writeln!(f, "duration       {:.3} s (tau)", s.duration_s)?;
        writeln!(
            f,
            "distance       {:.3} m (rho, capped at the finish)",
            s.rho
        )?;
        writeln!(f, "speed          {speed:.3} m/s")?;
        for (name, mean, theta, axis, beta) in [
            (
                "pitch",
                s.mean_abs_pitch,
                s.theta_pitch,
                "P",
                self.weights.beta_pitch,
            ),
            (
                "roll",
                s.mean_abs_roll,
                s.theta_roll,
                "R",
                self.weights.beta_roll,
            ),
        ] {
            let label = format!("mean |{name}|");
            writeln!(
                f,
                "{label:<15}{mean:.4} rad ({:.2} deg) -> Theta_{axis} {theta:.4} (beta_{axis} {beta})",
                mean.to_degrees(),
            )?;
        }
        writeln!(f, "fitness        {} (Eq. 19)", s.fitness)?;
        writeln!(
            f,
            "wall time      {:.2} s ({:.0}x real time)",
            self.wall_s,
            s.duration_s / self.wall_s.max(1e-9)
        )?;
        if let Some(p) = &self.trajectory {
            writeln!(f, "trajectory     {}", p.display())?;
        }
        for d in &self.drawn {
            writeln!(f, "{d}")?;
        }
        Ok(())
    }
}

/// A file of a replay, as `evaluate` lists it.
impl fmt::Display for Drawn {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Drawn::Page(p, bytes) => write!(
                f,
                "replay         {} ({:.1} MB; open it in a browser)",
                p.display(),
                *bytes as f64 / 1e6
            ),
            Drawn::Snapshot(p) => write!(f, "snapshot       {}", p.display()),
        }
    }
}

/// What `validate` prints.
impl fmt::Display for ValidationScore {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "validation fitness {} (mean Eq. 19 over {} validation worlds of seed {}), {:.0} % finished",
            self.candidate.validation_fitness,
            self.worlds,
            self.seed,
            100.0 * self.candidate.validation_success
        )
    }
}

/// The line `bench` prints before it measures.
impl fmt::Display for BenchSetup {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "{} episodes of {} s in {} per case, fastest of {} round(s); {} cores",
            self.episodes,
            self.config.episode.duration_s,
            self.world,
            self.rounds.max(1),
            std::thread::available_parallelism().map_or(1, |n| n.get())
        )
    }
}

/// The benchmark's table, then the FMU's overhead and the scaling to 2 workers with their
/// targets.
impl fmt::Display for BenchTable {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "controller  workers  episodes/s  simulated s / wall s  CPU ms / simulated s   (fmu+plant: the plant FMU too)"
        )?;
        for (name, r) in &self.cases {
            writeln!(
                f,
                "{name:<10}  {:>7}  {:>10.2}  {:>20.1}  {:>20.2}",
                r.workers,
                r.episodes_per_s(),
                r.realtime_factor(),
                r.cpu_ms_per_simulated_s()
            )?;
        }
        let (Some(n1), Some(f1), Some(n2), Some(f2)) = (
            self.case("native", 1),
            self.case("fmu", 1),
            self.case("native", 2),
            self.case("fmu", 2),
        ) else {
            return Ok(());
        };
        let overhead =
            |fmu: &BenchResult, nat: &BenchResult| 100.0 * (fmu.wall_s / nat.wall_s - 1.0);
        writeln!(
            f,
            "FMU overhead over native: {:+.1}% (1 worker), {:+.1}% (2 workers)   [target <= 5%]",
            overhead(f1, n1),
            overhead(f2, n2)
        )?;
        if let (Some(p1), Some(p2)) = (self.case("fmu+plant", 1), self.case("fmu+plant", 2)) {
            let cpu = |a: &BenchResult, b: &BenchResult| {
                100.0 * (a.cpu_ms_per_simulated_s() / b.cpu_ms_per_simulated_s() - 1.0)
            };
            writeln!(
                f,
                "plant FMU over in-process plant: {:+.1}% wall, {:+.1}% CPU (1 worker); {:+.1}% wall, {:+.1}% CPU (2 workers)   [target <= 5%]",
                overhead(p1, f1),
                cpu(p1, f1),
                overhead(p2, f2),
                cpu(p2, f2)
            )?;
        }
        writeln!(
            f,
            "2 workers / 1 worker:     {:.2}x (native), {:.2}x (FMU)           [target >= 1.8x]",
            n2.episodes_per_s() / n1.episodes_per_s(),
            f2.episodes_per_s() / f1.episodes_per_s()
        )
    }
}

/// `summary.txt`'s text, then where the run directory is (what a training run prints).
impl fmt::Display for TrainingReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.summary.text())?;
        writeln!(f, "results in {}", self.dir.display())
    }
}
