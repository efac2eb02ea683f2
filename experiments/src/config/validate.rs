//! [`RunConfig::validate`]: every value checked against its domain, in the order of the file; the
//! first bad one is named with its dotted key and the fix.

use super::{ConfigError, RunConfig, TopologyName};

/// The error for `key`.
fn invalid(key: &str, message: String) -> Result<(), ConfigError> {
    Err(ConfigError::Invalid {
        key: key.to_string(),
        message,
    })
}

/// `v` is a finite number >= 0.
fn non_negative(v: f64) -> bool {
    v.is_finite() && v >= 0.0
}

impl RunConfig {
    /// Checks every value; the error names the key and the fix.
    pub fn validate(&self) -> Result<(), ConfigError> {
        self.check_swarm()?;
        self.check_optimizer()?;
        self.check_episode()?;
        self.check_fitness()?;
        self.check_world_sources()?;
        self.check_held_out()?;
        for (i, w) in self.worlds.iter().enumerate() {
            if let Err(m) = w.validate() {
                return invalid(&format!("worlds[{i}]"), m);
            }
        }
        Ok(())
    }

    /// `[ars]`, `[sep_cma]` and `[start]` (checked whichever optimizer is chosen, so that a file
    /// is either valid or not, whatever `--optimizer` says).
    fn check_optimizer(&self) -> Result<(), ConfigError> {
        let named = |section: &str, e: optim::OptimError| match e {
            optim::OptimError::InvalidConfig { field, reason } => {
                invalid(&format!("{section}.{field}"), reason)
            }
            other => invalid(section, other.to_string()),
        };
        if let Err(e) = self.ars_config().validate() {
            return named("ars", e);
        }
        if let Err(e) = self.sep_cma_config().validate() {
            return named("sep_cma", e);
        }
        let sd = self.start.input_weights_sd;
        if !non_negative(sd) {
            return invalid(
                "start.input_weights_sd",
                format!("is {sd}; it must be a finite number >= 0 (0 starts from all weights 0)"),
            );
        }
        Ok(())
    }

    /// `pso.*` and the network's shape.
    fn check_swarm(&self) -> Result<(), ConfigError> {
        let p = &self.pso;
        for (key, v, min) in [
            ("pso.particles", p.particles, 1),
            ("pso.iterations", p.iterations, 1),
            ("pso.workers", p.workers, 1),
            ("network.hidden", self.network.hidden, 1),
        ] {
            if v < min {
                return invalid(key, format!("is {v}; it must be at least {min}"));
            }
        }
        if self.sensor.uses_camera() && self.network.flow_regions == 0 {
            return invalid(
                "network.flow_regions",
                "is 0; the camera needs at least 1 region (paper: 4)".into(),
            );
        }
        if p.seed > i64::MAX as u64 {
            return invalid(
                "pso.seed",
                format!(
                    "is {}; TOML integers stop at {} — use a smaller seed",
                    p.seed,
                    i64::MAX
                ),
            );
        }
        for (key, v) in [("pso.chi", p.chi), ("pso.c1", p.c1), ("pso.c2", p.c2)] {
            if !non_negative(v) {
                return invalid(key, format!("is {v}; it must be a finite number >= 0 (anchor: chi 0.729, c1 = c2 = 2.05)"));
            }
        }
        if p.topology == TopologyName::Ring && p.ring_radius == 0 {
            return invalid(
                "pso.ring_radius",
                "is 0; a ring needs at least 1 neighbour per side".into(),
            );
        }
        Ok(())
    }

    /// `episode.*`.
    fn check_episode(&self) -> Result<(), ConfigError> {
        let e = &self.episode;
        for (key, v) in [
            ("episode.duration_s", e.duration_s),
            ("episode.control_step_s", e.control_step_s),
            ("episode.camera_period_s", e.camera_period_s),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return invalid(key, format!("is {v}; it must be a number of seconds > 0"));
            }
        }
        if e.control_step_s > e.duration_s {
            return invalid(
                "episode.control_step_s",
                format!("is {} s, longer than the episode", e.control_step_s),
            );
        }
        if !non_negative(e.gyro_noise_rad_s) {
            return invalid(
                "episode.gyro_noise_rad_s",
                format!("is {}; it must be >= 0 rad/s", e.gyro_noise_rad_s),
            );
        }
        if !non_negative(e.start_offset_m) {
            return invalid(
                "episode.start_offset_m",
                format!("is {}; it must be >= 0 m", e.start_offset_m),
            );
        }
        Ok(())
    }

    /// `fitness.*`: the exponents of Eq. (20)-(21) and the finish bonus.
    fn check_fitness(&self) -> Result<(), ConfigError> {
        let bonus = self.fitness.finish_bonus_m;
        if !non_negative(bonus) {
            return invalid(
                "fitness.finish_bonus_m",
                format!("is {bonus}; it must be >= 0 (0 is the paper's objective)"),
            );
        }
        for (key, v) in [
            ("fitness.beta_pitch", self.fitness.beta_pitch),
            ("fitness.beta_roll", self.fitness.beta_roll),
        ] {
            if !non_negative(v) {
                return invalid(
                    key,
                    format!("is {v}; it must be >= 0 (0 ignores the angle)"),
                );
            }
        }
        Ok(())
    }

    /// Some training world, fixed or drawn, and a valid `draw.distribution`.
    fn check_world_sources(&self) -> Result<(), ConfigError> {
        let drawn = self.draw.as_ref().map_or(0, |d| d.per_evaluation);
        if self.worlds.is_empty() && drawn == 0 {
            return invalid(
                "worlds",
                "is empty and no worlds are drawn; give at least one [[worlds]] table or set draw.per_evaluation > 0".into(),
            );
        }
        if let Some(d) = &self.draw {
            if let Err(m) = d.distribution.validate() {
                return invalid("draw.distribution", m);
            }
        }
        Ok(())
    }

    /// `test.*` and `validation.*`.
    fn check_held_out(&self) -> Result<(), ConfigError> {
        if let Err(m) = self.test.distribution.validate() {
            return invalid("test.distribution", m);
        }
        if let Some(Err(m)) = self.test.calibrated.as_ref().map(|d| d.validate()) {
            return invalid("test.calibrated", m);
        }
        if let Some(Err(m)) = self.validation.distribution.as_ref().map(|d| d.validate()) {
            return invalid("validation.distribution", m);
        }
        if self.test.worlds == 0 {
            return invalid("test.worlds", "is 0; give at least 1 (paper: 100)".into());
        }
        if !non_negative(self.test.start_offset_m) {
            return invalid(
                "test.start_offset_m",
                format!("is {}; it must be >= 0 m", self.test.start_offset_m),
            );
        }
        if self.validation.worlds > 0 && self.validation.candidates == 0 {
            return invalid(
                "validation.candidates",
                "is 0; give at least 1, or set validation.worlds = 0 to keep the PSO's best".into(),
            );
        }
        Ok(())
    }
}
