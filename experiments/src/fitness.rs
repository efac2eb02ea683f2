//! The fitness of paper Eq. (19)-(21):
//!
//! `F = rho * Theta_P * Theta_R`, `Theta_X = (1 / (1 + (1/tau) * integral_0^tau |theta_X(t)| dt))^beta_X`
//!
//! with `rho` the travelled distance in m (capped at the world's finish line), `tau` the
//! episode's duration in s, `theta_P`/`theta_R` the trunk's pitch and roll **in radians**, and
//! `beta_P`, `beta_R` the weights of the angle terms (`beta = 0` ignores the angles: the slope
//! experiment's fitness is the distance alone). A particle's fitness is the mean of `F` over
//! the worlds it is evaluated in.
//!
//! What the optimizer and the validation race maximize is the **objective**: `F`, plus
//! `finish_bonus_m` for an episode that reached its finish line ([`EpisodeScore::objective`];
//! the bonus is 0 unless configured, and then the objective is `F`). Held-out tests compare
//! `F` itself.

pub use cosim::EpisodeRecorder;
use serde::{Deserialize, Serialize};

/// The unit the angles of Eq. (20)-(21) are measured in. The paper does not say; it matters,
/// since `1 / (1 + mean |angle|)` is nearly 1 for a mean of 0.025 rad but 0.41 for the same
/// 1.4 degrees.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum AngleUnit {
    /// Radians (the default).
    #[default]
    Rad,
    /// Degrees (the paper's figures show degrees).
    Deg,
}

impl AngleUnit {
    /// `angle_rad` in this unit.
    pub fn of(self, angle_rad: f64) -> f64 {
        match self {
            AngleUnit::Rad => angle_rad,
            AngleUnit::Deg => angle_rad.to_degrees(),
        }
    }
}

/// The exponents of Eq. (20)-(21) and the unit of their angles.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FitnessWeights {
    /// `beta_P`.
    pub beta_pitch: f64,
    /// `beta_R`.
    pub beta_roll: f64,
    /// The angles' unit in Eq. (20)-(21).
    #[serde(default)]
    pub angle_unit: AngleUnit,
    /// Added to the objective of an episode that reached its finish line, in the units of `F`
    /// (m when `beta = 0`); 0, the paper's objective, is left out of a written configuration.
    /// With `F` the distance capped at the finish, an episode that falls 0.3 m before the line
    /// scores 94 % of one that crosses it, while a held-out test counts only crossings: the
    /// bonus makes a fall cost what the test charges for it.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub finish_bonus_m: f64,
}

fn is_zero(x: &f64) -> bool {
    *x == 0.0
}

/// One episode's fitness and its factors.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct EpisodeScore {
    /// `rho`: forward distance, clamped to `[0, finish]`, m.
    pub rho: f64,
    /// `Theta_P`, Eq. (20).
    pub theta_pitch: f64,
    /// `Theta_R`, Eq. (21).
    pub theta_roll: f64,
    /// `F`, Eq. (19).
    pub fitness: f64,
    /// Mean |pitch|, rad (whatever the fitness's unit).
    pub mean_abs_pitch: f64,
    /// Mean |roll|, rad.
    pub mean_abs_roll: f64,
    /// `tau`, s.
    pub duration_s: f64,
    /// The finish line was reached.
    pub finished: bool,
}

impl EpisodeScore {
    /// What the optimizer and the validation race maximize: `F`, plus the weights' finish
    /// bonus when the finish line was reached (module docs).
    pub fn objective(&self, weights: &FitnessWeights) -> f64 {
        if self.finished && weights.finish_bonus_m != 0.0 {
            self.fitness + weights.finish_bonus_m
        } else {
            self.fitness
        }
    }
}

/// `Theta = (1 / (1 + mean |angle|))^beta`, Eq. (20)/(21), where `mean |angle|` is
/// `(1/tau) * integral |angle| dt` in rad.
pub fn theta(mean_abs_angle_rad: f64, beta: f64) -> f64 {
    (1.0 / (1.0 + mean_abs_angle_rad)).powf(beta)
}

/// Scores one episode in a world with finish line `finish_m` (none = no cap).
///
/// A distance below 0 (walking backwards) counts as 0: Eq. (19) is meant for forward progress,
/// and a negative `rho` would turn the angle terms' reward upside down.
pub fn score(
    recording: &EpisodeRecorder,
    finish_m: Option<f64>,
    weights: FitnessWeights,
) -> EpisodeScore {
    let mut rho = recording.distance_m.max(0.0);
    let mut finished = false;
    if let Some(finish) = finish_m {
        if rho >= finish {
            rho = finish;
            finished = true;
        }
    }
    let (mp, mr) = (recording.mean_abs_pitch(), recording.mean_abs_roll());
    let theta_pitch = theta(weights.angle_unit.of(mp), weights.beta_pitch);
    let theta_roll = theta(weights.angle_unit.of(mr), weights.beta_roll);
    EpisodeScore {
        rho,
        theta_pitch,
        theta_roll,
        fitness: rho * theta_pitch * theta_roll,
        mean_abs_pitch: mp,
        mean_abs_roll: mr,
        duration_s: recording.duration_s(),
        finished,
    }
}

/// A particle's fitness: the mean of its episodes' objective (0 for no episode), which is the
/// mean of their `F` unless `weights` has a finish bonus.
pub fn mean_objective(scores: &[EpisodeScore], weights: &FitnessWeights) -> f64 {
    if scores.is_empty() {
        0.0
    } else {
        scores.iter().map(|s| s.objective(weights)).sum::<f64>() / scores.len() as f64
    }
}

/// An evaluation's means over its episodes, kept per iteration in the history (paper Fig. 11
/// right plots the mean pitch and roll per iteration).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct EvaluationFigures {
    /// Mean |pitch|, rad.
    pub mean_abs_pitch: f64,
    /// Mean |roll|, rad.
    pub mean_abs_roll: f64,
    /// Share of episodes that reached the finish line.
    pub success: f64,
    /// Mean distance rho, m.
    pub distance_m: f64,
}

impl EvaluationFigures {
    /// The names of [`EvaluationFigures::to_vec`]'s values, as history.csv's columns.
    pub const NAMES: [&'static str; 4] = ["mean_abs_pitch", "mean_abs_roll", "success", "distance"];

    /// The means over `scores` (zeros for none).
    pub fn of(scores: &[EpisodeScore]) -> Self {
        let n = scores.len().max(1) as f64;
        let sum = |f: fn(&EpisodeScore) -> f64| scores.iter().map(f).sum::<f64>() / n;
        EvaluationFigures {
            mean_abs_pitch: sum(|s| s.mean_abs_pitch),
            mean_abs_roll: sum(|s| s.mean_abs_roll),
            success: sum(|s| f64::from(u8::from(s.finished))),
            distance_m: sum(|s| s.rho),
        }
    }

    /// As the PSO's auxiliary vector, in the order of [`EvaluationFigures::NAMES`].
    pub fn to_vec(self) -> Vec<f64> {
        vec![
            self.mean_abs_pitch,
            self.mean_abs_roll,
            self.success,
            self.distance_m,
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const BETA1: FitnessWeights = FitnessWeights {
        beta_pitch: 1.0,
        beta_roll: 1.0,
        angle_unit: AngleUnit::Rad,
        finish_bonus_m: 0.0,
    };
    const BETA0: FitnessWeights = FitnessWeights {
        beta_pitch: 0.0,
        beta_roll: 0.0,
        angle_unit: AngleUnit::Rad,
        finish_bonus_m: 0.0,
    };

    #[test]
    fn degrees_make_small_angles_count() {
        let r = constant_episode();
        let deg = FitnessWeights {
            angle_unit: AngleUnit::Deg,
            ..BETA1
        };
        let s = score(&r, None, deg);
        // mean |pitch| 0.1 rad = 5.73 deg: Theta_P = 1 / 6.73.
        assert!((s.theta_pitch - 1.0 / (1.0 + 0.1f64.to_degrees())).abs() < 1e-12);
        assert!((s.mean_abs_pitch - 0.1).abs() < 1e-12, "reported in rad");
    }

    /// 2 s at constant pitch 0.1 rad and roll -0.25 rad, 1.5 m travelled.
    fn constant_episode() -> EpisodeRecorder {
        let mut r = EpisodeRecorder::new();
        for k in 1..=400 {
            r.record(0.005, 1.5 * k as f64 / 400.0, 0.1, -0.25);
        }
        r
    }

    #[test]
    fn constant_angles_give_hand_computed_thetas() {
        let r = constant_episode();
        assert!((r.duration_s() - 2.0).abs() < 1e-12);
        assert!((r.attitude.pitch_integral - 0.2).abs() < 1e-12);
        let s = score(&r, None, BETA1);
        // Theta_P = 1 / (1 + 0.2 / 2) = 1/1.1; Theta_R = 1 / 1.25 = 0.8.
        assert!((s.theta_pitch - 1.0 / 1.1).abs() < 1e-12);
        assert!((s.theta_roll - 0.8).abs() < 1e-12);
        assert!((s.fitness - 1.5 / 1.1 * 0.8).abs() < 1e-12);
        assert!(!s.finished);
    }

    #[test]
    fn beta_scales_the_angle_terms() {
        let r = constant_episode();
        let s = score(&r, None, BETA0);
        assert_eq!((s.theta_pitch, s.theta_roll), (1.0, 1.0));
        assert!((s.fitness - 1.5).abs() < 1e-12);
        let s2 = score(
            &r,
            None,
            FitnessWeights {
                beta_pitch: 2.0,
                beta_roll: 2.0,
                angle_unit: AngleUnit::Rad,
                finish_bonus_m: 0.0,
            },
        );
        assert!((s2.theta_roll - 0.64).abs() < 1e-12);
    }

    #[test]
    fn integral_of_a_varying_angle() {
        // |pitch| = t on [0, 1]: integral 1/2, mean 1/2 -> Theta = 2/3 (rectangle rule error ~dt).
        let mut r = EpisodeRecorder::new();
        let dt = 1e-4;
        for k in 1..=10_000 {
            r.record(dt, 0.0, -(k as f64) * dt, 0.0);
        }
        assert!((theta(r.mean_abs_pitch(), 1.0) - 2.0 / 3.0).abs() < 1e-4);
    }

    #[test]
    fn rho_is_capped_at_the_finish_and_never_negative() {
        let mut r = EpisodeRecorder::new();
        r.record(1.0, 4.2, 0.0, 0.0);
        let s = score(&r, Some(3.9), BETA0);
        assert_eq!(s.rho, 3.9);
        assert!(s.finished);
        let mut back = EpisodeRecorder::new();
        back.record(1.0, -0.3, 0.0, 0.0);
        assert_eq!(score(&back, Some(3.9), BETA1).fitness, 0.0);
    }

    #[test]
    fn mean_over_worlds() {
        let mut a = EpisodeRecorder::new();
        a.record(1.0, 3.9, 0.0, 0.0);
        let mut b = EpisodeRecorder::new();
        b.record(1.0, 1.0, 0.0, 0.0);
        let c = EpisodeRecorder::new();
        let scores: Vec<_> = [a, b, c]
            .iter()
            .map(|r| score(r, Some(3.9), BETA0))
            .collect();
        // Paper Fig. 7: all three slopes crossed gives 3.9; here (3.9 + 1 + 0) / 3.
        assert!((mean_objective(&scores, &BETA0) - 4.9 / 3.0).abs() < 1e-12);
    }

    #[test]
    fn the_finish_bonus_counts_crossings_in_the_objective_but_not_in_f() {
        let bonus = FitnessWeights {
            finish_bonus_m: 2.5,
            ..BETA0
        };
        let run = |to: f64| {
            let mut r = EpisodeRecorder::new();
            r.record(1.0, to, 0.0, 0.0);
            score(&r, Some(5.0), bonus)
        };
        let (crossed, fell_short) = (run(5.2), run(4.7));
        assert_eq!((crossed.fitness, fell_short.fitness), (5.0, 4.7));
        assert_eq!(crossed.objective(&bonus), 7.5);
        assert_eq!(fell_short.objective(&bonus), 4.7);
        assert_eq!(
            crossed.objective(&BETA0),
            5.0,
            "no bonus: the objective is F"
        );
        assert!((mean_objective(&[crossed, fell_short], &bonus) - 6.1).abs() < 1e-12);
    }

    #[test]
    fn a_zero_bonus_is_left_out_of_a_written_configuration() {
        let text = serde_json::to_string(&BETA0).unwrap();
        assert!(!text.contains("finish_bonus"), "{text}");
        let with = FitnessWeights {
            finish_bonus_m: 1.0,
            ..BETA0
        };
        let text = serde_json::to_string(&with).unwrap();
        assert_eq!(serde_json::from_str::<FitnessWeights>(&text).unwrap(), with);
    }
}
