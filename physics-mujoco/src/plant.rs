//! The MuJoCo plant: the Oncilla of the model table on flat ground or a slope, stepped with 12
//! joint targets, observed as the ODE plant is.
//!
//! What the static MJCF cannot say, done at every physics step as the ODE plant does:
//!
//! - the knee cable: a one-way stop at the cable's end point, wound towards the commanded
//!   flexion at `knee_speed`; it is the knee's lower range bound, which MuJoCo reads at every
//!   step;
//! - the servos' speed limit: the hip and abduction actuators are position actuators whose law
//!   is kv (gain x error - speed); clamping the control to within speed / gain of the joint
//!   clamps the commanded speed gain x error at the limit, as the ODE servo does.
//!
//! The episode ends for the ODE plant's reasons ([`physics_ode::FallReason`]), checked after
//! every step in its order: a non-finite target (before the step); a non-finite state, or one
//! MuJoCo found non-finite and reset (its `mjWARN_BADQACC`), both [`FallReason::NonFiniteState`];
//! a body faster than `max_speed` or `max_angular_speed`; the trunk centre off the terrain's box
//! or 0.5 m below the ground; the trunk box touching the ground; a tilt past `fall_tilt` from
//! the terrain's reference normal; a slope's finish line ends it as finished.
//!
//! Grounds: flat worlds are MuJoCo's plane at z = 0; a slope world is the plane at the
//! run-out's level with two boxes whose top faces are the run-up (z = 0) and the slope, the
//! same surface as `physics_ode`'s profile. A height map is a MuJoCo height field of the same
//! grid (`physics_ode`'s heights, node for node, over the plane at z = 0 that is the flat skirt
//! around it); MuJoCo splits each cell into two triangles along the same diagonal as the ODE
//! plant's mesh ((ix, iy) to (ix + 1, iy + 1)), so the surfaces are the same (tested by casting
//! rays). The camera is refused ([`MujocoError::Unsupported`]).
//!
//! Of [`PlantConfig`], the MuJoCo plant uses the step, the seed (gyro noise), the gyro noise,
//! the start pose and the fall thresholds; the ODE solver's settings (`iterations`, `sor_w`,
//! `erp`, `cfm`) have no MuJoCo counterpart (its Newton solver iterates to its tolerance; its
//! contact softness is [`MjcfOptions`]'s) and are ignored.

use geometry::{roll_pitch_yaw, Point, Rotation, Vector};
use nalgebra::Matrix3;
use physics_ode::mjcf::{mjcf, MjcfOptions};
use physics_ode::model::LEG_NAMES;
use physics_ode::rules;
use physics_ode::{
    FallReason, Joints, Observation, PlantConfig, RobotSpec, Status, Terrain, TerrainSpec,
};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use crate::mujoco::{Obj, Sim};
use crate::MujocoError;

/// Thickness (m) of the slope world's ground boxes: far more than a foot sinks.
const BOX_THICKNESS: f64 = 0.5;

/// The controller's joints of a leg, in the targets' order.
const JOINTS: [&str; 3] = ["hip", "knee", "abduction"];

/// Model addresses the plant reads and writes every step.
struct Index {
    trunk: usize,
    trunk_geom: usize,
    feet: [usize; 4],
    /// qpos and dof addresses of the trunk's free joint.
    free_q: usize,
    free_v: usize,
    /// qpos address of each target's joint (leg-major, hip, knee, abduction).
    q: [usize; 12],
    /// Joint ids of the knees (their lower range bound is the cable).
    knees: [usize; 4],
    /// Actuators of each leg's hip and abduction.
    hip_act: [usize; 4],
    abd_act: [usize; 4],
    /// Address of the gyro in sensordata.
    gyro: usize,
}

impl Index {
    fn new(sim: &Sim) -> Result<Index, MujocoError> {
        let joint = |name: &str| sim.require(Obj::Joint, name);
        let free = joint("trunk")?;
        let mut q = [0; 12];
        for (i, leg) in LEG_NAMES.iter().enumerate() {
            for (j, name) in JOINTS.iter().enumerate() {
                q[3 * i + j] = sim.jnt_qposadr(joint(&format!("{leg}.{name}"))?);
            }
        }
        let per_leg = |kind, part: &str| -> Result<[usize; 4], MujocoError> {
            let mut ids = [0; 4];
            for (i, leg) in LEG_NAMES.iter().enumerate() {
                ids[i] = sim.require(kind, &format!("{leg}.{part}"))?;
            }
            Ok(ids)
        };
        Ok(Index {
            trunk: sim.require(Obj::Body, "trunk")?,
            trunk_geom: sim.require(Obj::Geom, "trunk")?,
            feet: per_leg(Obj::Geom, "foot")?,
            free_q: sim.jnt_qposadr(free),
            free_v: sim.jnt_dofadr(free),
            q,
            knees: per_leg(Obj::Joint, "knee")?,
            hip_act: per_leg(Obj::Actuator, "hip")?,
            abd_act: per_leg(Obj::Actuator, "abduction")?,
            gyro: sim.sensor_adr(sim.require(Obj::Sensor, "gyro")?),
        })
    }
}

/// The Oncilla in a MuJoCo world (see the module doc). `Send`: it may move between threads.
pub struct MujocoPlant {
    sim: Sim,
    idx: Index,
    terrain: Terrain,
    spec: RobotSpec,
    cfg: PlantConfig,
    targets: Joints,
    /// Knee cable end point (rad of knee angle from the table's `knee_min`).
    cable: [f64; 4],
    contacts: [bool; 4],
    foot_forces: [f64; 4],
    trunk_touch: bool,
    status: Status,
    steps: u64,
    /// MuJoCo's count of non-finite accelerations at the last check.
    bad_qacc: i32,
    noise: ChaCha8Rng,
    start_x: f64,
}

impl MujocoPlant {
    /// Builds the robot standing (knees extended, feet 1 mm above the ground, at rest) at the
    /// start pose of `cfg` on `terrain`, with the MuJoCo choices of [`MjcfOptions::default`].
    pub fn new(
        spec: &RobotSpec,
        terrain: &TerrainSpec,
        cfg: &PlantConfig,
    ) -> Result<MujocoPlant, MujocoError> {
        Self::with_options(spec, terrain, cfg, &MjcfOptions::default())
    }

    /// As [`Self::new`] with other MuJoCo choices (contact softness, servo velocity stiffness);
    /// the step is `cfg.dt` whatever `opts.timestep` says.
    pub fn with_options(
        spec: &RobotSpec,
        terrain: &TerrainSpec,
        cfg: &PlantConfig,
        opts: &MjcfOptions,
    ) -> Result<MujocoPlant, MujocoError> {
        spec.validate()?;
        validate_config(cfg)?;
        let terrain = Terrain::new(terrain)?;
        rules::check_start(cfg, &terrain).map_err(MujocoError::Config)?;
        let opts = MjcfOptions {
            timestep: cfg.dt,
            ..opts.clone()
        };
        let xml = world_xml(&mjcf(spec, &opts), &terrain)?;
        let sim = Sim::from_xml(&xml)?;
        let idx = Index::new(&sim)?;
        let mut plant = MujocoPlant {
            sim,
            idx,
            terrain,
            spec: spec.clone(),
            cfg: cfg.clone(),
            targets: Joints::default(),
            cable: [spec.knee_min; 4],
            contacts: [false; 4],
            foot_forces: [0.0; 4],
            trunk_touch: false,
            status: Status::Running,
            steps: 0,
            bad_qacc: 0,
            // The ODE plant's noise stream of the same seed.
            noise: ChaCha8Rng::seed_from_u64(cfg.seed ^ 0x6779_726f_6e6f_6973),
            start_x: cfg.start_x,
        };
        plant.place()?;
        plant.set_cable();
        plant.sim.forward();
        Ok(plant)
    }

    /// The start pose: the MJCF's build pose (lowest foot 1 mm above z = 0) raised by the
    /// highest ground under the hips and `start_height`, turned by `start_yaw`.
    fn place(&mut self) -> Result<(), MujocoError> {
        let c = &self.cfg;
        let (s, co) = c.start_yaw.sin_cos();
        let mut ground = f64::MIN;
        for leg in LEG_NAMES {
            let femur = self.sim.require(Obj::Body, &format!("{leg}.femur"))?;
            let [hx, hy, _] = self.sim.body_pos(femur);
            let (x, y) = (c.start_x + co * hx - s * hy, c.start_y + s * hx + co * hy);
            ground = ground.max(self.terrain.height_at(x, y));
        }
        let f = self.idx.free_q;
        let z0 = self.sim.qpos0()[f + 2];
        let pose = [
            c.start_x,
            c.start_y,
            z0 + ground + c.start_height,
            (c.start_yaw / 2.0).cos(),
            0.0,
            0.0,
            (c.start_yaw / 2.0).sin(),
        ];
        self.sim.qpos_mut()[f..f + 7].copy_from_slice(&pose);
        Ok(())
    }

    /// The cable's end point as the knees' lower range bound.
    fn set_cable(&mut self) {
        for (i, &k) in self.idx.knees.iter().enumerate() {
            self.sim
                .set_joint_lower_limit(k, self.cable[i] - self.spec.knee_min);
        }
    }

    /// Sets the 12 joint targets (leg-major LF, RF, LH, RH; each hip rad, knee u, abduction
    /// rad). Kept until the next call. A non-finite value ends the episode at the next step.
    pub fn set_targets(&mut self, targets: Joints) {
        self.targets = targets;
    }

    /// The current status.
    pub fn status(&self) -> &Status {
        &self.status
    }

    /// Simulated time (s): steps x dt.
    pub fn time(&self) -> f64 {
        self.steps as f64 * self.cfg.dt
    }

    /// The physics step (s).
    pub fn dt(&self) -> f64 {
        self.cfg.dt
    }

    /// Physics steps taken.
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// The terrain (the same heights, extent and finish line as the ODE plant's).
    pub fn terrain(&self) -> &Terrain {
        &self.terrain
    }

    /// The robot.
    pub fn robot_spec(&self) -> &RobotSpec {
        &self.spec
    }

    /// The height of the first geom below (x, y) other than the robot's, by a ray cast from
    /// 10 m above (the ground's height there, as MuJoCo collides with it).
    pub fn ground_height(&self, x: f64, y: f64) -> Option<f64> {
        let top = 10.0;
        self.sim
            .ray([x, y, top], [0.0, 0.0, -1.0], self.idx.trunk)
            .map(|d| top - d)
    }

    /// Distance travelled along x since the start (m).
    pub fn distance(&self) -> f64 {
        self.sim.xpos(self.idx.trunk)[0] - self.start_x
    }

    /// One physics step of `dt` (nothing once the episode is over).
    pub fn step(&mut self) {
        if self.status != Status::Running {
            return;
        }
        if let Some(i) = self.targets.0.iter().position(|t| !t.is_finite()) {
            self.fall(FallReason::NonFiniteTarget(i));
            return;
        }
        self.apply_servos();
        self.sim.step();
        self.steps += 1;
        self.read_contacts();
        self.check();
    }

    /// Steps for `seconds` (rounded to whole physics steps), stopping early if the episode
    /// ends. Returns the number of steps taken.
    pub fn advance(&mut self, seconds: f64) -> usize {
        let n = (seconds / self.cfg.dt).round().max(0.0) as usize;
        for k in 0..n {
            if self.status != Status::Running {
                return k;
            }
            self.step();
        }
        n
    }

    fn apply_servos(&mut self) {
        let s = &self.spec;
        let t = self.targets.0;
        let mut ctrl = [(0, 0.0); 8];
        for i in 0..4 {
            for (k, (j, act, range, gain, speed)) in [
                (0, self.idx.hip_act[i], s.hip_range, s.hip_gain, s.hip_speed),
                (2, self.idx.abd_act[i], s.abd_range, s.abd_gain, s.abd_speed),
            ]
            .into_iter()
            .enumerate()
            {
                let q = self.sim.qpos()[self.idx.q[3 * i + j]];
                let goal = t[3 * i + j].clamp(-range, range);
                let lim = speed / gain;
                ctrl[2 * i + k] = (act, q + (goal - q).clamp(-lim, lim));
            }
        }
        let u = self.sim.ctrl_mut();
        for (act, value) in ctrl {
            u[act] = value;
        }
        // The knee cable, wound towards the commanded flexion at its speed limit.
        for i in 0..4 {
            self.cable[i] = rules::cable_after_step(s, self.cable[i], t[3 * i + 1], self.cfg.dt);
        }
        self.set_cable();
    }

    fn read_contacts(&mut self) {
        self.contacts = [false; 4];
        self.foot_forces = [0.0; 4];
        self.trunk_touch = false;
        let n = self.sim.contacts().len();
        for k in 0..n {
            let c = &self.sim.contacts()[k];
            let (g1, g2) = (c.geom[0] as usize, c.geom[1] as usize);
            let frame = c.frame;
            if self.idx.trunk_geom == g1 || self.idx.trunk_geom == g2 {
                self.trunk_touch = true;
                continue;
            }
            let Some(i) = self.idx.feet.iter().position(|&f| f == g1 || f == g2) else {
                continue;
            };
            let f = self.sim.contact_force(k);
            // The force on geom2 in the contact frame (rows of `frame` are its axes, the normal
            // first, pointing from geom1 to geom2); the world z component of it, negated when
            // the foot is geom1.
            let z = frame[2] * f[0] + frame[5] * f[1] + frame[8] * f[2];
            self.foot_forces[i] += if self.idx.feet[i] == g2 { z } else { -z };
            self.contacts[i] = true;
        }
    }

    fn fall(&mut self, reason: FallReason) {
        log::info!("episode ends at t = {:.3} s: {reason}", self.time());
        self.status = Status::Fallen(reason);
    }

    fn check(&mut self) {
        let bad = self.sim.bad_qacc_warnings();
        let finite = bad == self.bad_qacc
            && self
                .sim
                .qpos()
                .iter()
                .chain(self.sim.qvel())
                .all(|x| x.is_finite());
        self.bad_qacc = bad;
        let (mut vmax, mut wmax) = (0.0f64, 0.0f64);
        for b in 1..self.sim.nbody() {
            let v = self.sim.body_velocity(b);
            wmax = wmax.max(Vector::new(v[0], v[1], v[2]).norm());
            vmax = vmax.max(Vector::new(v[3], v[4], v[5]).norm());
        }
        let [x, y, z] = self.sim.xpos(self.idx.trunk);
        let after = rules::AfterStep {
            finite,
            max_speed: vmax,
            max_angular_speed: wmax,
            trunk_position: Point::new(x, y, z),
            trunk_rotation: self.trunk_rotation(),
            trunk_touch: self.trunk_touch,
            held: false,
        };
        match rules::episode_end(&after, &self.terrain, &self.cfg) {
            Some(Status::Fallen(reason)) => self.fall(reason),
            Some(status) => self.status = status,
            None => {}
        }
    }

    fn trunk_rotation(&self) -> Rotation {
        Rotation::from_matrix_unchecked(Matrix3::from_row_slice(&self.sim.xmat(self.idx.trunk)))
    }

    /// Measured joints in the controller's convention (the MJCF's joints are in it; the knee
    /// as the flexion u = angle / (knee_max - knee_min)).
    pub fn joint_positions(&self) -> Joints {
        let span = self.spec.knee_max - self.spec.knee_min;
        let q = self.sim.qpos();
        Joints(std::array::from_fn(|k| {
            let v = q[self.idx.q[k]];
            if k % 3 == 1 {
                v / span
            } else {
                v
            }
        }))
    }

    /// Senses. Draws fresh gyro noise at every call (call once per control step).
    pub fn observe(&mut self) -> Observation {
        let g = &self.sim.sensordata()[self.idx.gyro..self.idx.gyro + 3];
        let w_body = Vector::new(g[0], g[1], g[2]);
        let gyro = rules::gyro_reading(w_body, self.cfg.gyro_noise, &mut self.noise);
        let [x, y, z] = self.sim.xpos(self.idx.trunk);
        let v = &self.sim.qvel()[self.idx.free_v..self.idx.free_v + 3];
        Observation {
            time: self.time(),
            position: Point::new(x, y, z),
            // The free joint's linear velocity: the trunk centre's, in the world frame.
            velocity: Vector::new(v[0], v[1], v[2]),
            rpy: roll_pitch_yaw(&self.trunk_rotation()),
            gyro,
            angular_velocity: w_body,
            joints: self.joint_positions(),
            targets: self.targets,
            contacts: self.contacts,
            foot_forces: self.foot_forces,
            status: self.status.clone(),
        }
    }
}

/// The settings every engine checks ([`rules::check_settings`]); MuJoCo has no camera here.
fn validate_config(c: &PlantConfig) -> Result<(), MujocoError> {
    rules::check_settings(c).map_err(MujocoError::Config)?;
    if c.camera.is_some() {
        return Err(MujocoError::Unsupported(
            "the trunk camera (optical flow): use the gyro sensor".into(),
        ));
    }
    Ok(())
}

/// `robot` with the height field of `grid` next to its floor (the floor's element ends at
/// `robot[end..]`'s `/>`, `attrs` are its contact attributes). MuJoCo rows run along y, columns
/// along x; its compiler scales the elevations to [0, 1] and then by the
/// field's height, so the field spans the grid's lowest to highest node.
fn with_height_field(
    robot: &str,
    end: usize,
    attrs: &str,
    grid: &physics_ode::HeightGrid,
) -> String {
    let (nx, ny, s) = (grid.nx(), grid.ny(), grid.spacing());
    let h = grid.heights();
    let lo = h.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = h.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let (rx, ry) = ((nx - 1) as f64 * s / 2.0, (ny - 1) as f64 * s / 2.0);
    let (x0, y0) = grid.origin();
    // MuJoCo's row 0 is the field's +y edge (image order): the grid's rows from the last.
    let elevation: Vec<String> = (0..ny)
        .rev()
        .flat_map(|iy| h[iy * nx..(iy + 1) * nx].iter())
        .map(|v| format!("{}", v - lo))
        .collect();
    // A field needs a height above 0; a grid all at one level is flat and needs none.
    let (field, asset) = if hi > lo {
        (
            format!(
                "\n    <geom name=\"ground\" type=\"hfield\" hfield=\"ground\" pos=\"{} {} {lo}\" {attrs}/>",
                x0 + rx,
                y0 + ry
            ),
            format!(
                "  <asset>\n    <hfield name=\"ground\" nrow=\"{ny}\" ncol=\"{nx}\" size=\"{rx} {ry} {} {}\" elevation=\"{}\"/>\n  </asset>\n",
                hi - lo,
                BOX_THICKNESS,
                elevation.join(" ")
            ),
        )
    } else {
        (String::new(), String::new())
    };
    let body = format!("{}{field}{}", &robot[..end + 2], &robot[end + 2..]);
    match body.find("  <worldbody>") {
        Some(w) => format!("{}{asset}{}", &body[..w], &body[w..]),
        None => body,
    }
}

/// The MJCF `robot` (the generator's, on a floor at z = 0) in the world of `terrain`: the
/// floor moved to the ground's far level, and a slope's run-up and slope as boxes with the
/// floor's contact attributes.
fn world_xml(robot: &str, terrain: &Terrain) -> Result<String, MujocoError> {
    const FLOOR: &str = "<geom name=\"floor\" type=\"plane\" size=\"0 0 1\" ";
    let changed = || MujocoError::Compile("the MJCF generator's floor geom changed".into());
    let start = robot.find(FLOOR).ok_or_else(changed)?;
    let end = start + robot[start..].find("/>").ok_or_else(changed)?;
    let attrs = &robot[start + FLOOR.len()..end];
    let geoms = match *terrain.spec() {
        TerrainSpec::Flat => return Ok(robot.to_string()),
        TerrainSpec::Slope {
            angle,
            run_up,
            length,
            ..
        } => {
            let t = BOX_THICKNESS;
            let half_width = terrain.extent().y.1;
            let drop = length * angle.tan();
            let x0 = terrain.extent().x.0 - 1.0;
            let run = format!(
                "<geom name=\"run_up\" type=\"box\" size=\"{} {half_width} {}\" pos=\"{} 0 {}\" {attrs}/>",
                (run_up - x0) / 2.0,
                t / 2.0,
                (x0 + run_up) / 2.0,
                -t / 2.0
            );
            // The slope box's top face runs from (run_up, 0) to (run_up + length, -drop); its
            // centre lies half a thickness below the face's midpoint, along the face's normal.
            let (sa, ca) = angle.sin_cos();
            let (cx, cz) = (
                run_up + length / 2.0 - sa * t / 2.0,
                -drop / 2.0 - ca * t / 2.0,
            );
            let slope = format!(
                "<geom name=\"slope\" type=\"box\" size=\"{} {half_width} {}\" pos=\"{cx} 0 {cz}\" quat=\"{} 0 {} 0\" {attrs}/>",
                length / ca / 2.0,
                t / 2.0,
                (angle / 2.0).cos(),
                (angle / 2.0).sin()
            );
            let floor = format!("{FLOOR}pos=\"0 0 {}\" {attrs}/>", -drop);
            format!("{floor}\n    {run}\n    {slope}")
        }
        TerrainSpec::Heightmap { .. } => {
            let grid = terrain
                .height_grid()
                .ok_or_else(|| MujocoError::Compile("a height map without a grid".into()))?;
            return Ok(with_height_field(robot, end, attrs, grid));
        }
    };
    Ok(format!("{}{geoms}{}", &robot[..start], &robot[end + 2..]))
}
