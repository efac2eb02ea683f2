//! Progress of a training run: an indicatif bar on a terminal (iteration, evaluations/s, best
//! and mean fitness, ETA), plain log lines otherwise (CI, `nohup`, a pipe).

use std::collections::VecDeque;
use std::io::IsTerminal;
use std::sync::Mutex;
use std::time::Duration;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use optim::{BoxError, Observer, Progress, RunResult, RunStart};

/// The bar being drawn, if any, so that log lines are printed above it instead of through it.
static ACTIVE_BAR: Mutex<Option<ProgressBar>> = Mutex::new(None);

/// Runs `print` with the progress bar (if one is drawn) hidden, so output does not tear it.
pub fn suspend_bar<R>(print: impl FnOnce() -> R) -> R {
    let bar = ACTIVE_BAR.lock().ok().and_then(|b| b.clone());
    match bar {
        Some(bar) => bar.suspend(print),
        None => print(),
    }
}

/// How a training run shows its progress.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ProgressDisplay {
    /// A bar if stderr is a terminal, log lines otherwise.
    #[default]
    Auto,
    /// A bar on stderr (log lines are printed above it).
    Bar,
    /// Log lines only.
    Log,
}

impl ProgressDisplay {
    /// Whether a bar is drawn.
    fn draws_bar(self) -> bool {
        match self {
            ProgressDisplay::Auto => std::io::stderr().is_terminal(),
            ProgressDisplay::Bar => true,
            ProgressDisplay::Log => false,
        }
    }
}

/// The progress observer.
pub struct ProgressReporter {
    particles: usize,
    /// Evaluations per iteration after the first (twice the particles when the personal bests
    /// are re-evaluated), so that the ETA counts evaluations, not iterations.
    per_iteration: u64,
    /// Evaluations done before this session.
    evaluations_before: u64,
    /// (seconds into the session, evaluations) at the ends of the latest iterations, the
    /// session's start first: the log line's ETA comes from this window.
    recent: VecDeque<(f64, u64)>,
    bar: Option<ProgressBar>,
}

/// Iterations the log line's ETA is measured over. Episodes grow longer as a gait learns to
/// stay up (a learned slope gait walks its whole course), so the session's average rate
/// promises too early an end; the rate of the last few iterations follows the change.
const ETA_WINDOW: usize = 3;

/// Seconds left for `left` evaluations at the rate between the window's first and last
/// (seconds, evaluations) points; `None` before the window spans any time or evaluations.
fn eta_seconds(window: &VecDeque<(f64, u64)>, left: u64) -> Option<f64> {
    let (&(t0, e0), &(t1, e1)) = (window.front()?, window.back()?);
    (t1 > t0 && e1 > e0).then(|| (t1 - t0) / (e1 - e0) as f64 * left as f64)
}

impl ProgressReporter {
    /// The observer of a run, shown as `display` says (the evaluations per iteration are
    /// the run's, told at its start).
    pub fn new(display: ProgressDisplay) -> Self {
        let bar = display.draws_bar().then(|| {
            let b = ProgressBar::with_draw_target(None, ProgressDrawTarget::stderr());
            b.set_style(
                ProgressStyle::with_template(
                    "{elapsed_precise} [{bar:30.cyan/blue}] {msg}  ETA {eta_precise}",
                )
                .expect("a valid template")
                .progress_chars("=> "),
            );
            b
        });
        ProgressReporter {
            particles: 0,
            per_iteration: 0,
            evaluations_before: 0,
            recent: VecDeque::new(),
            bar,
        }
    }

    /// Evaluations of a whole run of `iterations`.
    fn total_evaluations(&self, iterations: usize) -> u64 {
        self.particles as u64 + self.per_iteration * iterations.saturating_sub(1) as u64
    }

    fn message(&self, p: &Progress<'_>) -> String {
        let done = p.stats.evaluations - self.evaluations_before;
        format!(
            "it {}/{}  best {:.4}  mean {:.4}  {:.1} eval/s",
            p.stats.iteration + 1,
            p.total_iterations,
            p.stats.best_so_far,
            p.stats.mean,
            done as f64 / p.elapsed.as_secs_f64().max(1e-9)
        )
    }
}

impl Observer for ProgressReporter {
    fn on_start(&mut self, start: &RunStart<'_>) -> Result<(), BoxError> {
        self.particles = start.config.particles;
        self.per_iteration =
            self.particles as u64 * if start.config.reevaluate_bests { 2 } else { 1 };
        self.evaluations_before = start.history.last().map_or(0, |s| s.evaluations);
        self.recent = VecDeque::from([(0.0, self.evaluations_before)]);
        if let Some(bar) = &self.bar {
            bar.set_length(self.total_evaluations(start.config.iterations));
            bar.set_position(self.evaluations_before);
            // The ETA is estimated from this session's rate only.
            bar.reset_eta();
            bar.enable_steady_tick(Duration::from_millis(500));
            if let Ok(mut active) = ACTIVE_BAR.lock() {
                *active = Some(bar.clone());
            }
        } else {
            let first = match start.start_iteration {
                0 => format!("{} evaluations in iteration 0", start.config.particles),
                _ => format!("{} evaluations per iteration", self.per_iteration),
            };
            log::info!(
                "{first}, iterations {}..{} of {}",
                start.start_iteration,
                start.config.iterations,
                start.config.iterations
            );
        }
        Ok(())
    }

    fn on_iteration(&mut self, p: &Progress<'_>) -> Result<(), BoxError> {
        match &self.bar {
            Some(bar) => {
                bar.set_position(p.stats.evaluations);
                bar.set_message(self.message(p));
            }
            None => {
                self.recent
                    .push_back((p.elapsed.as_secs_f64(), p.stats.evaluations));
                if self.recent.len() > ETA_WINDOW + 1 {
                    self.recent.pop_front();
                }
                let left = self
                    .total_evaluations(p.total_iterations)
                    .saturating_sub(p.stats.evaluations);
                let eta = eta_seconds(&self.recent, left)
                    .map_or_else(|| "unknown".to_string(), |s| format!("{s:.0} s"));
                log::info!(
                    "{} (max {:.4}, min {:.4}), ETA {eta}",
                    self.message(p),
                    p.stats.max,
                    p.stats.min,
                );
            }
        }
        Ok(())
    }

    fn on_finish(&mut self, result: &RunResult) -> Result<(), BoxError> {
        if let Some(bar) = &self.bar {
            match result.status {
                // `finish` would draw the bar full: leave it where the run stopped.
                optim::RunStatus::Stopped { .. } => bar.abandon(),
                optim::RunStatus::Finished => bar.finish(),
            }
            if let Ok(mut active) = ACTIVE_BAR.lock() {
                *active = None;
            }
        }
        Ok(())
    }
}

impl Drop for ProgressReporter {
    fn drop(&mut self) {
        // Also on an error path: leave the terminal clean and stop routing logs through the bar.
        if let Some(bar) = self.bar.take() {
            if !bar.is_finished() {
                bar.abandon();
            }
            if let Ok(mut active) = ACTIVE_BAR.lock() {
                *active = None;
            }
        }
    }
}

/// Writes `line` to stderr in one piece: under mpirun a process may be ended right after, and
/// the lines of several ranks must not interleave.
pub fn eprint_line(line: &str) {
    use std::io::Write;
    let _ = std::io::stderr().write_all(format!("{line}\n").as_bytes());
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_eta_follows_the_latest_iterations_rate_not_the_sessions_average() {
        // Iterations of 32 evaluations that took 5 s, then 10 s, 10 s and 10 s: the session
        // averaged 32 / 8.75 s, the last three iterations 32 / 10 s.
        let window = VecDeque::from([(5.0, 32), (15.0, 64), (25.0, 96), (35.0, 128)]);
        let eta = eta_seconds(&window, 64).expect("the window spans time");
        assert!((eta - 20.0).abs() < 1e-9, "{eta}");
    }

    #[test]
    fn no_eta_before_an_iteration_is_timed() {
        assert_eq!(eta_seconds(&VecDeque::from([(0.0, 0)]), 10), None);
        assert_eq!(eta_seconds(&VecDeque::new(), 10), None);
    }
}
