//! The in-air probe of paper Section III-C, Fig. 8: what feedback has the network learned?
//!
//! "To analyze this feedback, we actuate the robot in the air": the trunk is held 0.5 m above
//! flat ground (the feet cannot reach it) on a prescribed pitch trajectory while the
//! controller runs on its gyro, and every control step records the trunk pitch, the gyro, the
//! 28 feedback values `F`, the CPG radii and offsets and the 12 joint commands. The default
//! trajectory is the paper's: level until t = 4 s, a 0.5 s rotation to 0.4 rad (23 deg), held,
//! a 0.5 s rotation back starting at t = 6 s, level until 10 s.
//!
//! The loop is the co-simulation's own ([`cosim::Episode`]): at each communication point t_k
//! the controller reads the sensors of the last observation and steps over `[t_k, t_k + h]`,
//! while the plant applies the targets of t_k over the same step (Jacobi coupling, 6 ms). The
//! controller runs in-process ([`cosim::NativeController`]), so its feedback and CPG state can
//! be read at every step.
//!
//! Inputs: the gyro's three body-frame rates for a network that reads the gyro; the feet are
//! in the air, so contacts and forces are zero. The probe has no camera: a network that reads
//! optical flow gets **zeros for every flow input** (so a camera-only network gives no
//! feedback here, and a fused one only its gyro part).

use anyhow::{bail, Context};
use controller::cpg::{FEEDBACK_NAMES, STATE_NAMES, STATE_PER_LEG};
use controller::{Controller, ControllerConfig, Feedback, JointTargets, Leg, JOINTS};
use cosim::{
    Episode, EpisodeSettings, EpisodeSpec, NativeController, NetworkSettings, Sensor, StepResult,
    World,
};
use physics_ode::geometry::Vector;
use physics_ode::{
    HeldPose, Observation, Plant, PlantConfig, RobotSpec, Status, TerrainSpec, TrunkHold,
};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Indices in a leg's CPG state ([`STATE_NAMES`]) that the trace records: every value but the
/// hip phase, i.e. `r_h, o_h, r_k1, r_k2, o_k, r_a, o_a`.
const CPG_RECORDED: [usize; 7] = [0, 2, 3, 4, 5, 6, 7];

/// Names of the joints in a leg's commands.
const JOINT_NAMES: [&str; 3] = ["hip", "knee", "abd"];

/// What the probe does: the pitch trajectory, the control step and the plant.
///
/// Sign: `pitch_rad` follows [`physics_ode::Observation::rpy`], positive = **nose down**. The
/// default is +0.4 rad: the paper rotates the robot "to simulate the transitions from flat
/// ground to slope and back", and its slope experiment (Section III-C) walks *down* a slope;
/// a robot heading +x onto a descending slope pitches nose down, and the gyro's y rate is then
/// positive during the first rotation and negative during the rotation back.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ProbeSpec {
    /// Probe length (s). Paper: 10 s.
    pub duration_s: f64,
    /// Control (communication) step (s), a whole number of plant steps. Paper: 6 ms.
    pub control_step_s: f64,
    /// Pitch reached by the first rotation (rad, positive = nose down). Paper: 0.4 rad.
    pub pitch_rad: f64,
    /// Start of the rotation to `pitch_rad` (s). Paper: 4 s.
    pub tilt_start_s: f64,
    /// Duration of that rotation (s). Paper: 0.5 s.
    pub tilt_duration_s: f64,
    /// Start of the rotation back to level (s). Paper: 6 s.
    pub return_start_s: f64,
    /// Duration of the rotation back (s). Paper: 0.5 s.
    pub return_duration_s: f64,
    /// The robot.
    pub robot: RobotSpec,
    /// The plant: its `start_height` is the height of the feet above the ground (default
    /// 0.5 m); `camera` is not used (the probe has none; flow inputs are zero); `gyro_noise`
    /// and `seed` as in an episode (default: no noise).
    pub plant: PlantConfig,
}

impl Default for ProbeSpec {
    fn default() -> Self {
        ProbeSpec {
            duration_s: 10.0,
            control_step_s: 0.006,
            pitch_rad: 0.4,
            tilt_start_s: 4.0,
            tilt_duration_s: 0.5,
            return_start_s: 6.0,
            return_duration_s: 0.5,
            robot: RobotSpec::default(),
            plant: PlantConfig {
                start_height: 0.5,
                ..PlantConfig::default()
            },
        }
    }
}

/// A smooth 0 -> 1 step over `[start, start + duration]`: `(1 - cos(pi x)) / 2` with x the
/// fraction of the window elapsed, and its time derivative (zero at both ends).
fn cosine_step(t: f64, start: f64, duration: f64) -> (f64, f64) {
    if t <= start {
        (0.0, 0.0)
    } else if t >= start + duration {
        (1.0, 0.0)
    } else {
        let x = PI * (t - start) / duration;
        ((1.0 - x.cos()) / 2.0, PI / (2.0 * duration) * x.sin())
    }
}

impl ProbeSpec {
    /// The prescribed pitch (rad, positive = nose down) and pitch rate (rad/s) at time `t`:
    /// cosine profiles, so angle and rate are continuous and the rate peaks at
    /// `pi pitch / (2 duration)` mid-rotation (1.26 rad/s with the defaults).
    pub fn pitch_at(&self, t: f64) -> (f64, f64) {
        let (up, d_up) = cosine_step(t, self.tilt_start_s, self.tilt_duration_s);
        let (back, d_back) = cosine_step(t, self.return_start_s, self.return_duration_s);
        (
            self.pitch_rad * (up - back),
            self.pitch_rad * (d_up - d_back),
        )
    }

    /// Checks the numbers; the error names the field.
    pub fn validate(&self) -> anyhow::Result<()> {
        let positive = [
            ("duration_s", self.duration_s),
            ("control_step_s", self.control_step_s),
            ("tilt_duration_s", self.tilt_duration_s),
            ("return_duration_s", self.return_duration_s),
        ];
        for (name, v) in positive {
            if !(v.is_finite() && v > 0.0) {
                bail!("probe.{name} is {v}; it must be > 0");
            }
        }
        for (name, v) in [
            ("pitch_rad", self.pitch_rad),
            ("tilt_start_s", self.tilt_start_s),
            ("return_start_s", self.return_start_s),
        ] {
            if !v.is_finite() {
                bail!("probe.{name} is {v}; it must be finite");
            }
        }
        if self.pitch_rad.abs() >= 1.5 {
            bail!(
                "probe.pitch_rad is {}; keep |pitch| < 1.5 rad",
                self.pitch_rad
            );
        }
        if self.return_start_s < self.tilt_start_s + self.tilt_duration_s {
            bail!(
                "probe.return_start_s ({}) is before the end of the first rotation ({} s)",
                self.return_start_s,
                self.tilt_start_s + self.tilt_duration_s
            );
        }
        let ratio = self.control_step_s / self.plant.dt;
        if (ratio - ratio.round()).abs() > 1e-9 {
            bail!(
                "probe.control_step_s ({} s) is not a whole number of plant steps (dt = {} s)",
                self.control_step_s,
                self.plant.dt
            );
        }
        Ok(())
    }
}

/// One control step of the probe: the values at the communication point `t` and the feedback
/// the controller applied over the step that starts there.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ProbeSample {
    /// Time (s) of the communication point (the plant's clock).
    pub t: f64,
    /// Trunk pitch (rad, positive = nose down), measured.
    pub pitch: f64,
    /// Gyro: body-frame rates x (roll), y (pitch), z (yaw) in rad/s, the network's input.
    pub gyro: [f64; 3],
    /// The 28 feedback values computed from `gyro` and held over `[t, t + h]`, leg-major, per
    /// leg hip `F^r, F^phi, F^o`, knee `F^r, F^o`, abduction `F^r, F^o`.
    pub feedback: Feedback,
    /// CPG state at `t` per leg (LF, RF, LH, RH): `r_h, o_h, r_k1, r_k2, o_k, r_a, o_a`.
    pub cpg: [[f64; 7]; 4],
    /// The joint commands at `t` (the controller's targets, applied over `[t, t + h]`),
    /// leg-major `[hip, knee, abduction]`.
    pub commands: [f64; JOINTS],
}

impl ProbeSample {
    /// The values in the order of [`ProbeTrace::column_names`].
    pub fn values(&self) -> Vec<f64> {
        let mut v = Vec::with_capacity(5 + self.feedback.len() + 28 + JOINTS);
        v.push(self.t);
        v.push(self.pitch);
        v.extend_from_slice(&self.gyro);
        v.extend_from_slice(&self.feedback);
        v.extend(self.cpg.iter().flatten());
        v.extend_from_slice(&self.commands);
        v
    }
}

/// The record of one probe, one [`ProbeSample`] per control step.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct ProbeTrace {
    /// The control step (s).
    pub control_step_s: f64,
    /// The samples, in time order.
    pub samples: Vec<ProbeSample>,
}

impl ProbeTrace {
    /// Every column name, in CSV order: `t, pitch, gyro_x, gyro_y, gyro_z`; the feedback
    /// `LF.hip.Fr, LF.hip.Fphi, LF.hip.Fo, LF.knee.Fr, LF.knee.Fo, LF.abd.Fr, LF.abd.Fo, RF...`;
    /// the CPG `LF.hip.r, LF.hip.o, LF.knee.r1, LF.knee.r2, LF.knee.o, LF.abd.r, LF.abd.o, RF...`;
    /// the commands `LF.hip.cmd, LF.knee.cmd, LF.abd.cmd, RF...`.
    pub fn column_names() -> Vec<String> {
        let mut names: Vec<String> = ["t", "pitch", "gyro_x", "gyro_y", "gyro_z"]
            .map(String::from)
            .to_vec();
        let legs = Leg::ALL.map(Leg::name);
        for leg in legs {
            names.extend(FEEDBACK_NAMES.iter().map(|f| format!("{leg}.{f}")));
        }
        for leg in legs {
            names.extend(
                CPG_RECORDED
                    .iter()
                    .map(|&i| format!("{leg}.{}", STATE_NAMES[i])),
            );
        }
        for leg in legs {
            names.extend(JOINT_NAMES.iter().map(|j| format!("{leg}.{j}.cmd")));
        }
        names
    }

    /// The trace as CSV: a header of [`Self::column_names`], one row per sample (values in
    /// Rust's shortest round-trip form).
    pub fn csv(&self) -> String {
        let mut out = Self::column_names().join(",");
        out.push('\n');
        for s in &self.samples {
            let row: Vec<String> = s.values().iter().map(f64::to_string).collect();
            out.push_str(&row.join(","));
            out.push('\n');
        }
        out
    }

    /// The column `name` (see [`Self::column_names`]) as (time, value) pairs, for plotting;
    /// `None` for an unknown name.
    pub fn column(&self, name: &str) -> Option<Vec<(f64, f64)>> {
        let index = Self::column_names().iter().position(|n| n == name)?;
        Some(
            self.samples
                .iter()
                .map(|s| (s.t, s.values()[index]))
                .collect(),
        )
    }

    /// Every column whose name ends with `suffix` (e.g. `".hip.Fo"`: the four legs' hip
    /// offset feedback), each as (name, (time, value) pairs), in column order.
    pub fn columns_ending_with(&self, suffix: &str) -> Vec<(String, Vec<(f64, f64)>)> {
        Self::column_names()
            .into_iter()
            .filter(|n| n.ends_with(suffix))
            .filter_map(|n| self.column(&n).map(|c| (n, c)))
            .collect()
    }
}

/// Builds the plant with its feet `spec.plant.start_height` above flat ground and holds the
/// trunk at its start position on the pitch trajectory of `spec`.
fn held_plant(spec: &ProbeSpec) -> anyhow::Result<Plant> {
    let cfg = PlantConfig {
        camera: None,
        ..spec.plant.clone()
    };
    let mut plant = Plant::new(&spec.robot, &TerrainSpec::Flat, &cfg)
        .context("cannot build the plant for the in-air probe")?;
    let start = plant.observe();
    let (position, yaw) = (start.position, start.rpy[2]);
    let profile = spec.clone();
    plant.hold_trunk(TrunkHold::path(move |t| {
        let (pitch, rate) = profile.pitch_at(t);
        HeldPose {
            rpy_rate: Vector::new(0.0, rate, 0.0),
            ..HeldPose::at_rest(position, Vector::new(0.0, pitch, yaw))
        }
    }));
    Ok(plant)
}

/// The sample of communication point `obs.time`.
fn sample(obs: &Observation, c: &Controller, state: &[f64], commands: JointTargets) -> ProbeSample {
    ProbeSample {
        t: obs.time,
        pitch: obs.rpy[1],
        gyro: obs.gyro.into(),
        feedback: *c.feedback(),
        cpg: std::array::from_fn(|leg| CPG_RECORDED.map(|i| state[leg * STATE_PER_LEG + i])),
        commands,
    }
}

/// Fails if the held robot fell (numerically) or a foot touched the ground.
fn check_in_air(obs: &Observation, spec: &ProbeSpec) -> anyhow::Result<()> {
    if let Status::Fallen(reason) = &obs.status {
        bail!("in-air probe stopped at t = {:.3} s: {reason}", obs.time);
    }
    if let Some(leg) = obs.contacts.iter().position(|&c| c) {
        bail!(
            "in-air probe: foot {} touched the ground at t = {:.3} s; raise probe.plant.start_height \
             (now {} m)",
            Leg::ALL[leg].name(),
            obs.time,
            spec.plant.start_height
        );
    }
    Ok(())
}

/// Runs the in-air probe (paper Fig. 8): the controller of `controller_cfg` on the held plant of
/// `spec`, one sample per control step (see [`ProbeSample`] for what each holds and when).
///
/// Errors: an invalid spec or controller configuration, a diverging controller, a plant that
/// fails numerically, or a foot touching the ground.
pub fn run_probe(
    controller_cfg: &ControllerConfig,
    spec: &ProbeSpec,
) -> anyhow::Result<ProbeTrace> {
    spec.validate()?;
    let mut native = NativeController::new();
    // The held plant is built here; the spec only times the loop.
    let episode = EpisodeSpec {
        seed: 0,
        plant_seed: 0,
        episode: EpisodeSettings {
            duration_s: spec.duration_s,
            control_step_s: spec.control_step_s,
            ..EpisodeSettings::default()
        },
        sensor: Sensor::Gyro,
        network: NetworkSettings::default(),
    };
    let world = World::Flat { course_m: None };
    let mut run = Episode::start(
        held_plant(spec)?,
        &mut native,
        controller_cfg,
        &world,
        &episode,
    )
    .context("in-air probe: controller")?;
    let mut trace = ProbeTrace {
        control_step_s: spec.control_step_s,
        samples: Vec::new(),
    };
    while !run.is_over() {
        let obs = run.observation().clone();
        let c = run
            .controller()
            .native()
            .expect("the probe's controller runs in-process");
        let (targets, state) = (c.targets(), *c.cpg().state());
        if run.step()? == StepResult::ControllerDiverged {
            bail!(
                "in-air probe: the controller diverged after t = {:.3} s",
                obs.time
            );
        }
        let c = run
            .controller()
            .native()
            .expect("the probe's controller runs in-process");
        trace.samples.push(sample(&obs, c, &state, targets));
        check_in_air(run.observation(), spec)?;
    }
    Ok(trace)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Samples whose time lies in `[a, b]`.
    fn within(trace: &ProbeTrace, a: f64, b: f64) -> impl Iterator<Item = &ProbeSample> {
        trace.samples.iter().filter(move |s| s.t >= a && s.t <= b)
    }

    /// Whether `t` is inside one of the default probe's rotations (with a margin `m`).
    fn rotating(t: f64, m: f64) -> bool {
        (4.0 - m..=4.5 + m).contains(&t) || (6.0 - m..=6.5 + m).contains(&t)
    }

    #[test]
    fn open_loop_probe_has_zero_feedback_fixed_offsets_and_the_prescribed_pitch() {
        let spec = ProbeSpec::default();
        let cfg = ControllerConfig::paper_open_loop();
        let trace = run_probe(&cfg, &spec).unwrap();
        assert_eq!(trace.samples.len(), 1667);
        let start = trace.samples[0].cpg;
        let g = &cfg.gait;
        for (leg, c) in start.iter().enumerate() {
            assert_eq!(
                [c[1], c[4], c[6]],
                [g.hip_offset[leg], g.knee_offset[leg], 0.0]
            );
        }
        for s in &trace.samples {
            assert!(s.feedback.iter().all(|&f| f == 0.0), "F at t = {}", s.t);
            for (now, first) in s.cpg.iter().zip(&start) {
                for i in [1, 4, 6] {
                    assert_eq!(now[i], first[i], "offset {i} at t = {}", s.t);
                }
            }
            let (pitch, rate) = spec.pitch_at(s.t);
            assert!(
                (s.pitch - pitch).abs() < 1e-9,
                "pitch {} at {}",
                s.pitch,
                s.t
            );
            assert!(
                (s.gyro[1] - rate).abs() < 1e-9,
                "gyro {:?} at {}",
                s.gyro,
                s.t
            );
            assert!(s.gyro[0].abs() < 1e-12 && s.gyro[2].abs() < 1e-12);
            if !rotating(s.t, 1e-6) {
                assert!(s.gyro[1].abs() < 1e-6, "gyro {:?} at {}", s.gyro, s.t);
            }
        }
        // Nose down first (positive rate), back up second; level 0.4 rad in between.
        assert!(within(&trace, 4.05, 4.45).all(|s| s.gyro[1] > 0.1));
        assert!(within(&trace, 6.05, 6.45).all(|s| s.gyro[1] < -0.1));
        assert!(within(&trace, 4.6, 5.9).all(|s| (s.pitch - 0.4).abs() < 1e-9));
        // The open-loop commands keep moving (the legs trot in the air).
        let hip = trace.column("LF.hip.cmd").unwrap();
        let (lo, hi) = hip
            .iter()
            .fold((f64::MAX, f64::MIN), |(a, b), p| (a.min(p.1), b.max(p.1)));
        assert!(hi - lo > 0.4, "LF hip command range {lo}..{hi}");
    }

    /// The open loop with a few nonzero weights: gyro_y -> hidden 1 -> a handful of outputs.
    fn probed_controller() -> ControllerConfig {
        let base = ControllerConfig::paper_open_loop();
        let mut v = base.param_vector();
        let names: Vec<String> = base.param_specs().into_iter().map(|s| s.name).collect();
        let mut set = |name: &str, w: f64| {
            let i = names.iter().position(|n| n == name).expect(name);
            v[i] = w;
        };
        set("nn.W1[1,2]", 2.0); // gyro_y -> hidden 1
        set("nn.W2[1,1]", 3.0); // -> LF hip F^r
        set("nn.W2[3,1]", 3.0); // -> LF hip F^o
        set("nn.W2[12,1]", -2.0); // -> RF knee F^o
        set("nn.W2[28,1]", 2.0); // -> RH abduction F^o
        base.with_param_vector(&v).unwrap()
    }

    #[test]
    fn learned_style_feedback_acts_only_during_the_rotations_and_offsets_follow_eq_13() {
        let cfg = probed_controller();
        let trace = run_probe(&cfg, &ProbeSpec::default()).unwrap();
        let (h, kappa_o) = (trace.control_step_s, cfg.gains.kappa_o);
        let fo = |leg: usize| [7 * leg + 2, 7 * leg + 4, 7 * leg + 6];
        // Held level or at a constant angle, the gyro reads exactly 0 and so does F.
        for s in trace.samples.iter().filter(|s| !rotating(s.t, 0.01)) {
            assert!(
                s.feedback.iter().all(|f| f.abs() < 1e-6),
                "F at t = {}",
                s.t
            );
        }
        assert!(within(&trace, 0.0, 3.99).all(|s| s.feedback.iter().all(|&f| f == 0.0)));
        let peak = |a: f64, b: f64, k: usize| {
            within(&trace, a, b)
                .map(|s| s.feedback[k])
                .fold(0.0, |m: f64, f| m.max(f.abs()))
        };
        for k in [0, 2, 7 + 4, 21 + 6] {
            assert!(peak(4.0, 4.5, k) > 0.3 && peak(6.0, 6.5, k) > 0.3, "F[{k}]");
        }
        // Eq. (13)/(16)/(18): o' = kappa_o F^o, F held over the step: o_{k+1} = o_k + h kappa_o F^o_k,
        // exactly unchanged where F^o_k = 0.
        for w in trace.samples.windows(2) {
            for leg in 0..4 {
                for (j, &k) in fo(leg).iter().enumerate() {
                    let (o0, o1) = (w[0].cpg[leg][[1, 4, 6][j]], w[1].cpg[leg][[1, 4, 6][j]]);
                    if w[0].feedback[k] == 0.0 {
                        assert_eq!(o1, o0, "offset moved without feedback at t = {}", w[0].t);
                    } else {
                        assert!((o1 - o0 - h * kappa_o * w[0].feedback[k]).abs() < 1e-12);
                    }
                }
            }
        }
        // A new offset between the rotations; the odd network (F of -gyro is -F) brings it back
        // after the symmetric rotation back. Offsets without feedback never move.
        let o = trace.column("LF.hip.o").unwrap();
        let at = |t: f64| o.iter().find(|p| p.0 >= t).unwrap().1;
        let shift = at(5.0) - at(3.9);
        assert!(shift > 0.05, "LF hip offset shifted by {shift} rad");
        assert!(
            (at(9.9) - at(3.9)).abs() < 0.05 * shift,
            "{} vs {}",
            at(9.9),
            at(3.9)
        );
        let rf = trace.column("RF.hip.o").unwrap();
        assert!(rf.iter().all(|p| p.1 == rf[0].1));
    }

    #[test]
    fn csv_header_names_every_column_and_columns_read_back() {
        let names = ProbeTrace::column_names();
        assert_eq!(names.len(), 5 + 28 + 28 + 12);
        for n in [
            "t",
            "gyro_y",
            "LF.hip.Fr",
            "RH.abd.Fo",
            "LH.knee.r2",
            "RF.abd.o",
            "RH.abd.cmd",
        ] {
            assert!(names.iter().any(|c| c == n), "{n}");
        }
        let spec = ProbeSpec {
            duration_s: 0.06,
            ..ProbeSpec::default()
        };
        let trace = run_probe(&ControllerConfig::paper_open_loop(), &spec).unwrap();
        let csv = trace.csv();
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(lines.len(), 1 + 10);
        assert_eq!(lines[0], names.join(","));
        assert!(lines[1..]
            .iter()
            .all(|l| l.split(',').count() == names.len()));
        let cmd = trace.column("LF.knee.cmd").unwrap();
        assert_eq!(cmd[3], (trace.samples[3].t, trace.samples[3].commands[1]));
        assert!(trace.column("nope").is_none());
        assert_eq!(trace.columns_ending_with(".hip.Fo").len(), 4);
        let bad = ProbeSpec {
            return_start_s: 4.2,
            ..ProbeSpec::default()
        };
        assert!(run_probe(&ControllerConfig::paper_open_loop(), &bad).is_err());
    }
}
