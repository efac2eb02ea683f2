//! Running a policy on a plant for a while, its summary figures, the paper's attitude measure
//! (Eq. 20-21) and trajectory CSV files.

use crate::joints::Joints;
use crate::plant::{Observation, Plant, Status};
use serde::{Deserialize, Serialize};
use std::io::{self, Write};

/// The attitude measure of the paper's fitness, Eq. (20)-(21): the mean absolute pitch and
/// roll over an episode, `(1/tau) * integral_0^tau |theta(t)| dt`, from the time integrals
/// of |pitch| and |roll| and the duration tau, taken in one control step at a time. The one
/// definition of the measure: the orchestrator's fitness and [`run_episode`] both use it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct AttitudeIntegral {
    /// Simulated time taken in, s (tau).
    pub duration_s: f64,
    /// Integral of |pitch| over time, rad s.
    pub pitch_integral: f64,
    /// Integral of |roll| over time, rad s.
    pub roll_integral: f64,
}

impl AttitudeIntegral {
    /// Takes in a step of `dt` s that ends at `pitch_rad`, `roll_rad`: the rectangle rule on
    /// the step's end values, exact enough at the 6 ms control step.
    pub fn add(&mut self, dt: f64, pitch_rad: f64, roll_rad: f64) {
        self.duration_s += dt;
        self.pitch_integral += pitch_rad.abs() * dt;
        self.roll_integral += roll_rad.abs() * dt;
    }

    /// Mean |pitch|, rad (0 before any time was taken in).
    pub fn mean_abs_pitch(&self) -> f64 {
        mean(self.pitch_integral, self.duration_s)
    }

    /// Mean |roll|, rad (0 before any time was taken in).
    pub fn mean_abs_roll(&self) -> f64 {
        mean(self.roll_integral, self.duration_s)
    }
}

fn mean(integral: f64, duration: f64) -> f64 {
    if duration > 0.0 {
        integral / duration
    } else {
        0.0
    }
}

/// Summary of one episode.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct EpisodeStats {
    /// Simulated time (s) until the end or the fall.
    pub duration: f64,
    /// Forward distance (m) in x.
    pub distance: f64,
    /// Mean forward speed (m/s) = distance / duration.
    pub speed: f64,
    /// Mean forward speed (m/s) after the first 2 s (gait settled); NaN if shorter.
    pub steady_speed: f64,
    /// Mean |pitch| (rad) over the episode ([`AttitudeIntegral`], Eq. 20).
    pub mean_abs_pitch: f64,
    /// Mean |roll| (rad) over the episode ([`AttitudeIntegral`], Eq. 21).
    pub mean_abs_roll: f64,
    /// Direction of travel (rad, atan2(dy, dx)) from start to end: 0 = straight ahead.
    pub travel_heading: f64,
    /// Final yaw (rad).
    pub final_yaw: f64,
    /// How it ended.
    pub status: Status,
}

/// Runs `policy` every `control_dt` seconds for `seconds` (or until the episode ends): each
/// control step asks the policy for targets from the latest observation, applies them,
/// advances the plant by `control_dt` and observes (gyro noise drawn once per observation).
/// `on_obs` sees every observation, the first one at the start included (e.g. to log CSV).
pub fn run_episode(
    plant: &mut Plant,
    seconds: f64,
    control_dt: f64,
    policy: impl FnMut(&Observation) -> Joints,
    mut on_obs: impl FnMut(&Observation),
) -> EpisodeStats {
    run_episode_with(plant, seconds, control_dt, policy, |_, o| on_obs(o))
}

/// As [`run_episode`], but the observer also sees the plant (e.g. its camera, to dump the
/// frames of a walk).
pub fn run_episode_with(
    plant: &mut Plant,
    seconds: f64,
    control_dt: f64,
    mut policy: impl FnMut(&Observation) -> Joints,
    mut on_obs: impl FnMut(&Plant, &Observation),
) -> EpisodeStats {
    let n = (seconds / control_dt).round() as usize;
    let mut obs = plant.observe();
    on_obs(plant, &obs);
    let (x0, y0) = (obs.position.x, obs.position.y);
    let mut attitude = AttitudeIntegral::default();
    let mut at2: Option<(f64, f64)> = None;
    for _ in 0..n {
        if obs.status != Status::Running {
            break;
        }
        plant.set_targets(policy(&obs));
        let before = obs.time;
        plant.advance(control_dt);
        obs = plant.observe();
        on_obs(plant, &obs);
        attitude.add(obs.time - before, obs.rpy.y, obs.rpy.x);
        if obs.time >= 2.0 && at2.is_none() {
            at2 = Some((obs.time, obs.position.x));
        }
    }
    let distance = obs.position.x - x0;
    let duration = obs.time;
    let steady_speed = match at2 {
        Some((t2, x2)) if obs.time > t2 + 1.0 => (obs.position.x - x2) / (obs.time - t2),
        _ => f64::NAN,
    };
    EpisodeStats {
        duration,
        distance,
        speed: if duration > 0.0 {
            distance / duration
        } else {
            0.0
        },
        steady_speed,
        mean_abs_pitch: attitude.mean_abs_pitch(),
        mean_abs_roll: attitude.mean_abs_roll(),
        travel_heading: (obs.position.y - y0).atan2(distance),
        final_yaw: obs.rpy.z,
        status: obs.status,
    }
}

/// Writes observations as CSV rows: time, trunk pose, joint angles and targets, contacts.
pub struct TrajectoryWriter<W: Write> {
    out: W,
}

impl<W: Write> TrajectoryWriter<W> {
    /// Writes the header line.
    pub fn new(mut out: W) -> io::Result<Self> {
        let mut h = String::from("time,x,y,z,roll,pitch,yaw,vx,vy,vz,gyro_x,gyro_y,gyro_z");
        for leg in crate::model::LEG_NAMES {
            for j in ["hip", "knee", "abd"] {
                h.push_str(&format!(",q_{leg}_{j}"));
            }
        }
        for leg in crate::model::LEG_NAMES {
            for j in ["hip", "knee", "abd"] {
                h.push_str(&format!(",target_{leg}_{j}"));
            }
        }
        for leg in crate::model::LEG_NAMES {
            h.push_str(&format!(",contact_{leg}"));
        }
        for leg in crate::model::LEG_NAMES {
            h.push_str(&format!(",force_{leg}"));
        }
        writeln!(out, "{h}")?;
        Ok(TrajectoryWriter { out })
    }

    /// Writes one observation.
    pub fn write(&mut self, o: &Observation) -> io::Result<()> {
        let mut s = format!("{:.4}", o.time);
        for v in o
            .position
            .iter()
            .chain(&o.rpy)
            .chain(&o.velocity)
            .chain(&o.gyro)
        {
            s.push_str(&format!(",{v:.6}"));
        }
        for v in o.joints.iter().chain(&o.targets) {
            s.push_str(&format!(",{v:.6}"));
        }
        for c in o.contacts {
            s.push_str(if c { ",1" } else { ",0" });
        }
        for f in o.foot_forces {
            s.push_str(&format!(",{f:.3}"));
        }
        writeln!(self.out, "{s}")
    }

    /// Flushes and returns the writer.
    pub fn finish(mut self) -> io::Result<W> {
        self.out.flush()?;
        Ok(self.out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn constant_angles_average_to_themselves_and_steps_weigh_by_their_length() {
        let mut a = AttitudeIntegral::default();
        for _ in 0..400 {
            a.add(0.005, 0.1, -0.25);
        }
        assert!((a.duration_s - 2.0).abs() < 1e-12);
        assert!((a.mean_abs_pitch() - 0.1).abs() < 1e-12);
        assert!((a.mean_abs_roll() - 0.25).abs() < 1e-12);
        // A time integral, not a mean over samples: a 3 s step counts three times a 1 s one.
        let mut b = AttitudeIntegral::default();
        b.add(1.0, 0.4, 0.0);
        b.add(3.0, 0.0, 0.0);
        assert!((b.mean_abs_pitch() - 0.1).abs() < 1e-15);
        assert_eq!(AttitudeIntegral::default().mean_abs_roll(), 0.0);
    }
}
