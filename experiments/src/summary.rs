//! `summary.txt`: the facts of a training run in a few lines.

/// The facts `summary.txt` is made of.
#[derive(Debug, Clone)]
pub struct Summary {
    /// "finished" or "stopped after iteration N (continue with ...)".
    pub status: String,
    /// Experiment and sensor, e.g. "slope / gyro".
    pub experiment: String,
    /// The worlds, one per line.
    pub worlds: Vec<String>,
    /// The chosen controller and its validation score (none: the PSO's best, unvalidated).
    pub validation: Option<String>,
    /// The optimizer and its evaluations per iteration: `None` for the PSO (its particles are
    /// `particles`), e.g. `Some(("ars", 32))`.
    pub optimizer: Option<(String, usize)>,
    /// Particles x iterations done / configured.
    pub particles: usize,
    /// Iterations done.
    pub iterations_done: usize,
    /// Iterations configured.
    pub iterations: usize,
    /// Parameter vector length.
    pub dimension: usize,
    /// Best fitness.
    pub best_fitness: f64,
    /// First iteration that reached it.
    pub best_iteration: Option<usize>,
    /// Evaluations (particles x iterations done).
    pub evaluations: u64,
    /// Episodes of the training and of the validation.
    pub episodes: (u64, u64),
    /// Wall-clock time of this session, s.
    pub elapsed_s: f64,
    /// Run seed.
    pub seed: u64,
}

impl Summary {
    /// The text of `summary.txt`.
    pub fn text(&self) -> String {
        let mut s = String::new();
        s += &format!("status:        {}\n", self.status);
        s += &format!("experiment:    {}\n", self.experiment);
        s += &format!("worlds:        {}\n", self.worlds.join("; "));
        match &self.optimizer {
            None => {
                s += &format!(
                    "swarm:         {} particles x {}/{} iterations, {} parameters, seed {}\n",
                    self.particles, self.iterations_done, self.iterations, self.dimension, self.seed
                )
            }
            Some((name, per_iteration)) => {
                s += &format!(
                    "search:        {name}, {per_iteration} evaluations x {}/{} iterations, {} parameters, seed {}\n",
                    self.iterations_done, self.iterations, self.dimension, self.seed
                )
            }
        }
        s += &format!("best fitness:  {}\n", self.best_fitness);
        if let Some(i) = self.best_iteration {
            s += &format!("first reached: iteration {i}\n");
        }
        match &self.validation {
            Some(v) => s += &format!("chosen:        {v}\n"),
            None if self.optimizer.is_none() => {
                s += "chosen:        the PSO's best (not validated)\n"
            }
            None => s += "chosen:        the optimizer's recommendation (not validated)\n",
        }
        s += &format!(
            "evaluations:   {} ({:.1} s this session)\n",
            self.evaluations, self.elapsed_s
        );
        s += &format!(
            "episodes:      {} training + {} validation\n",
            self.episodes.0, self.episodes.1
        );
        s
    }
}
