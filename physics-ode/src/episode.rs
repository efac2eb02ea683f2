//! Running a policy on a plant for a while, its summary figures, and trajectory CSV files.

use crate::plant::{Observation, Plant, Status};
use std::io::{self, Write};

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
    /// Mean |pitch| (rad) over control steps.
    pub mean_abs_pitch: f64,
    /// Mean |roll| (rad) over control steps.
    pub mean_abs_roll: f64,
    /// Direction of travel (rad, atan2(dy, dx)) from start to end: 0 = straight ahead.
    pub travel_heading: f64,
    /// Final yaw (rad).
    pub final_yaw: f64,
    /// How it ended.
    pub status: Status,
}

/// Runs `policy` every `control_dt` seconds for `seconds` (or until the episode ends): each
/// control step observes (gyro noise drawn once), asks the policy for targets, applies them
/// and advances the plant by `control_dt`. `on_obs` sees every observation (e.g. to log CSV).
pub fn run_episode(
    plant: &mut Plant,
    seconds: f64,
    control_dt: f64,
    policy: impl FnMut(&Observation) -> [f64; 12],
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
    mut policy: impl FnMut(&Observation) -> [f64; 12],
    mut on_obs: impl FnMut(&Plant, &Observation),
) -> EpisodeStats {
    let n = (seconds / control_dt).round() as usize;
    let first = plant.observe();
    let (x0, y0) = (first.position[0], first.position[1]);
    let (mut sp, mut sr, mut k) = (0.0, 0.0, 0usize);
    let mut at2: Option<(f64, f64)> = None;
    let mut last = first;
    for _ in 0..n {
        let obs = plant.observe();
        if obs.time >= 2.0 && at2.is_none() {
            at2 = Some((obs.time, obs.position[0]));
        }
        sp += obs.rpy[1].abs();
        sr += obs.rpy[0].abs();
        k += 1;
        on_obs(plant, &obs);
        let targets = policy(&obs);
        plant.set_targets(&targets);
        plant.advance(control_dt);
        last = obs;
        if *plant.status() != Status::Running {
            break;
        }
    }
    let end = plant.observe();
    if end.time > last.time {
        on_obs(plant, &end);
    }
    let distance = end.position[0] - x0;
    let duration = end.time;
    let steady_speed = match at2 {
        Some((t2, x2)) if end.time > t2 + 1.0 => (end.position[0] - x2) / (end.time - t2),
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
        mean_abs_pitch: if k > 0 { sp / k as f64 } else { 0.0 },
        mean_abs_roll: if k > 0 { sr / k as f64 } else { 0.0 },
        travel_heading: (end.position[1] - y0).atan2(distance),
        final_yaw: end.rpy[2],
        status: end.status,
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
