//! The plant: the Oncilla on a terrain in an ODE world, stepped with 12 joint targets.
//!
//! One [`Plant::step`] is one physics step of `dt` seconds: servo updates (position servos
//! as ODE velocity motors with torque and speed limits; the knee's spring torque and cable
//! stop), collision of the feet and the trunk with the ground, `dWorldQuickStep`, contact
//! forces read back, then the health checks that end an episode as fallen (never a panic):
//!
//! | check | threshold |
//! |---|---|
//! | non-finite joint target | any NaN or infinity |
//! | non-finite body state | any NaN/inf position or velocity of any body |
//! | exploding body | linear speed > `max_speed` (20 m/s) or angular speed > `max_angular_speed` (200 rad/s) |
//! | fell through the ground | trunk centre more than 0.5 m below the ground under it |
//! | left the terrain | trunk centre outside the terrain's box ([`Terrain::extent`]) |
//! | ODE reported a problem | a `dMessage` of libode during the step (see `ode.rs`) |
//! | trunk contact | the trunk box touches the ground |
//! | tilt | angle between the trunk's up axis and the terrain's reference normal > `fall_tilt` (1.0 rad = 57 deg); not checked while the trunk is held ([`Plant::hold_trunk`]) |
//!
//! Reproducibility: the same robot spec, terrain, config and targets give bit-identical
//! trajectories in a fresh plant, on any thread and with other plants stepping in parallel
//! threads: ODE's per-thread data, and QuickStep's random row shuffle drawing from a
//! generator that is per thread (see `rng.rs`) and whose state each plant saves and restores
//! around its own steps (so even plants interleaved on one thread do not disturb each other).

use crate::bodies::{BodyPose, BodyShape};
use crate::camera::{self, CameraSensor};
use crate::hold::{HeldPose, TrunkHold};
use crate::joints::Joints;
use crate::model::{self, knee_sign, RobotParts, RobotSpec, HIP_SIGN};
use crate::ode::{
    self, Axis, ContactBuffer, ContactForces, ContactSurface, Geom, JointGroup, Param, TriMesh,
    World,
};
use crate::rng;
use crate::rules;
use crate::terrain::{Terrain, TerrainError, TerrainSpec};
use geometry::{roll_pitch_yaw, Isometry, Point, Pose, Rotation, Vector};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use std::sync::atomic::{AtomicBool, Ordering};
use vision::{CameraSpec, TextureSpec};

/// Most contact points kept per (robot geom, ground geom) pair.
const CONTACTS_PER_PAIR: usize = 4;
/// Most contact joints whose forces are read back in one step (5 geoms x 2 grounds x 4).
const MAX_FEEDBACK: usize = 40;
/// Gravity (m/s^2).
pub const GRAVITY: f64 = 9.81;

/// Simulation settings that are not the robot: step, solver, sensors, start pose, fall rules.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PlantConfig {
    /// Physics step (s), default 1.5 ms: the stiffest element (contact ERP/CFM, servo gain
    /// 100/s, knee spring with the light shank, about 110 rad/s) stays inside the explicit
    /// stability bound, and the 6 ms control step is a whole number (4) of steps. (Why 1.5
    /// and not 1 ms: crate README, "Step and solver".)
    pub dt: f64,
    /// QuickStep (PGS) iterations per step; 20 keeps the pantograph loops closed to < 1 mm.
    pub iterations: u32,
    /// QuickStep's successive over-relaxation factor (ODE default 1.3).
    pub sor_w: f64,
    /// Global constraint ERP.
    pub erp: f64,
    /// Global constraint CFM.
    pub cfm: f64,
    /// Episode seed: QuickStep's row shuffle and the sensor noise derive from it.
    pub seed: u64,
    /// Gyro noise: standard deviation (rad/s) of white Gaussian noise on each axis.
    pub gyro_noise: f64,
    /// Start position of the trunk centre in x (m); the robot starts heading +x.
    pub start_x: f64,
    /// Start position in y (m).
    pub start_y: f64,
    /// Start heading (rad about +z).
    pub start_yaw: f64,
    /// Extra height (m) above the standing pose at the start (0: feet 1 mm above the ground).
    pub start_height: f64,
    /// Tilt (rad) relative to the terrain beyond which the robot has fallen.
    pub fall_tilt: f64,
    /// Linear speed (m/s) beyond which a body is exploding.
    pub max_speed: f64,
    /// Angular speed (rad/s) beyond which a body is exploding.
    pub max_angular_speed: f64,
    /// The trunk camera (optical flow, paper Section II-C); `None` (the default) for no camera,
    /// which then costs nothing. Frames are taken at the first physics step at or after each
    /// multiple of its period; [`Plant::flow`] holds the latest values in between. A camera
    /// centre at or below the ground ends the episode ([`FallReason::CameraBelowTerrain`]).
    pub camera: Option<CameraSpec>,
    /// The camera's ground texture. Its seed is mixed with `seed` (see
    /// [`camera::texture_seed`]), so every episode seed sees its own ground pattern.
    pub camera_texture: TextureSpec,
}

impl Default for PlantConfig {
    fn default() -> Self {
        PlantConfig {
            dt: 0.0015,
            iterations: 20,
            sor_w: 1.3,
            erp: 0.2,
            cfm: 1e-5,
            seed: 0,
            gyro_noise: 0.0,
            start_x: 0.0,
            start_y: 0.0,
            start_yaw: 0.0,
            start_height: 0.0,
            fall_tilt: 1.0,
            max_speed: 20.0,
            max_angular_speed: 200.0,
            camera: None,
            camera_texture: TextureSpec::default(),
        }
    }
}

/// Why an episode ended early.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum FallReason {
    /// The trunk touched the ground.
    TrunkContact,
    /// The trunk tilted past `fall_tilt` relative to the terrain (angle in rad).
    Tilt(f64),
    /// A joint target was NaN or infinite (index).
    NonFiniteTarget(usize),
    /// A body's state became NaN or infinite.
    NonFiniteState,
    /// A body moved faster than the explosion thresholds (its speed, m/s or rad/s).
    Exploded(f64),
    /// The trunk went more than 0.5 m below the ground.
    FellThroughGround,
    /// The camera centre went to or below the ground under it (the trunk's front sank into
    /// the terrain): no image can be rendered.
    CameraBelowTerrain {
        /// Height of the camera centre (m).
        camera_z: f64,
        /// Height of the ground under it (m).
        ground_z: f64,
    },
    /// The camera could not render a frame for another reason (the message says which).
    Camera(String),
    /// The trunk centre left the terrain's box ([`Terrain::extent`]): there is no ground
    /// there (or, on flat worlds, no more than the plant promises to simulate).
    LeftTerrain {
        /// Trunk centre x (m).
        x: f64,
        /// Trunk centre y (m).
        y: f64,
    },
    /// libode reported a problem during the step (its message); the world may be inaccurate
    /// from here on, so the episode ends.
    Ode(String),
}

impl std::fmt::Display for FallReason {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        // A fall read back from the plant FMU's `fall_reason` code carries no figures (NaN):
        // then the reason is named without them.
        match self {
            FallReason::TrunkContact => write!(f, "trunk touched the ground"),
            FallReason::Tilt(a) if a.is_nan() => {
                write!(
                    f,
                    "trunk tilted past the fall angle from the terrain normal"
                )
            }
            FallReason::Tilt(a) => write!(
                f,
                "trunk tilted {:.1} deg from the terrain normal",
                a.to_degrees()
            ),
            FallReason::NonFiniteTarget(i) => write!(f, "joint target {i} is not finite"),
            FallReason::NonFiniteState => {
                write!(f, "a body's state is not finite (simulation blew up)")
            }
            FallReason::Exploded(v) if v.is_nan() => write!(f, "a body exploded"),
            FallReason::Exploded(v) => write!(f, "a body exploded (speed {v:.1})"),
            FallReason::FellThroughGround => write!(f, "the trunk fell through the ground"),
            FallReason::CameraBelowTerrain { camera_z, .. } if camera_z.is_nan() => {
                write!(f, "the camera went below the terrain")
            }
            FallReason::CameraBelowTerrain { camera_z, ground_z } => write!(
                f,
                "the camera went below the terrain (camera at z = {camera_z:.3} m, ground at \
                 {ground_z:.3} m)"
            ),
            FallReason::Camera(m) => write!(f, "the camera failed: {m}"),
            FallReason::LeftTerrain { x, .. } if x.is_nan() => {
                write!(f, "the trunk left the terrain")
            }
            FallReason::LeftTerrain { x, y } => {
                write!(
                    f,
                    "the trunk left the terrain (at x = {x:.2} m, y = {y:.2} m)"
                )
            }
            FallReason::Ode(m) => write!(f, "ODE reported a problem: {m}"),
        }
    }
}

/// Episode status.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Status {
    /// Still going.
    Running,
    /// Ended by a fall (or a numerical failure, treated as a fall).
    Fallen(FallReason),
    /// The trunk crossed the finish line.
    Finished,
}

/// What the sensors and the simulator report at one instant.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Observation {
    /// Simulated time (s).
    pub time: f64,
    /// Trunk centre (m, world).
    pub position: Point,
    /// Trunk centre velocity (m/s, world).
    pub velocity: Vector,
    /// Roll, pitch, yaw (rad), Z-Y-X ([`geometry::attitude`]); pitch positive = nose down,
    /// roll positive = left side up.
    pub rpy: Vector,
    /// Gyro: trunk angular rates in the trunk frame (rad/s) plus the configured noise.
    pub gyro: Vector,
    /// Noise-free trunk angular rates, trunk frame (rad/s).
    pub angular_velocity: Vector,
    /// Measured joints in the controller's convention (hip rad, knee u, abduction rad).
    pub joints: Joints,
    /// The targets being applied (as given, before clamping).
    pub targets: Joints,
    /// Foot contacts during the last step, legs LF, RF, LH, RH.
    pub contacts: [bool; 4],
    /// Vertical ground reaction (N) on each foot during the last step.
    pub foot_forces: [f64; 4],
    /// Episode status.
    pub status: Status,
}

/// Errors building a plant.
#[derive(Debug, thiserror::Error)]
pub enum PlantError {
    /// Bad terrain spec.
    #[error(transparent)]
    Terrain(#[from] TerrainError),
    /// Bad robot spec.
    #[error(transparent)]
    Robot(#[from] model::RobotError),
    /// Bad plant config (field named).
    #[error("invalid plant config: {0}")]
    Config(String),
    /// Bad camera spec or camera texture (field named).
    #[error("invalid plant config: camera: {0}")]
    Camera(#[from] vision::VisionError),
}

static INTERPOSITION_CHECKED: AtomicBool = AtomicBool::new(false);

/// The Oncilla in an ODE world. Not `Send`: ODE objects stay on the thread that made them.
pub struct Plant {
    // Field order is drop order: geoms and meshes, then the contact group, then the world.
    robot: RobotParts,
    ground_mesh: Option<TriMesh>,
    ground_plane: Option<Geom>,
    contact_group: JointGroup,
    world: World,
    terrain: Terrain,
    spec: RobotSpec,
    cfg: PlantConfig,
    contacts_scratch: ContactBuffer,
    /// Forces of this step's contact joints, tagged with the robot geom (0-3 feet, 4 trunk).
    contact_forces: ContactForces,
    targets: Joints,
    /// Knee cable end point (rad of knee angle), moved towards the command at `knee_speed`.
    cable: [f64; 4],
    contacts: [bool; 4],
    foot_forces: [f64; 4],
    trunk_touch: bool,
    status: Status,
    time: f64,
    steps: u64,
    ode_seed: u32,
    noise: ChaCha8Rng,
    start_x: f64,
    camera: Option<CameraSensor>,
    /// The trunk's prescribed trajectory while it is held (kinematic), else `None`.
    hold: Option<TrunkHold>,
}

impl Plant {
    /// Builds the robot standing (knees extended, feet on the ground, at rest) at the start
    /// pose of `cfg` on the terrain of `terrain`.
    pub fn new(
        spec: &RobotSpec,
        terrain: &TerrainSpec,
        cfg: &PlantConfig,
    ) -> Result<Plant, PlantError> {
        spec.validate()?;
        validate_config(cfg)?;
        let terrain = Terrain::new(terrain)?;
        rules::check_start(cfg, &terrain).map_err(PlantError::Config)?;
        ode::ensure_thread();
        if !INTERPOSITION_CHECKED.swap(true, Ordering::Relaxed) && !rng::interposition_active() {
            log::error!(
                "ODE's dRand* calls are not reaching physics-ode's per-thread generator: QuickStep \
                 results may differ between runs when plants step in parallel threads"
            );
        }
        let world = World::new(GRAVITY, cfg.erp, cfg.cfm, cfg.iterations, cfg.sor_w);
        let start = Point::new(cfg.start_x, cfg.start_y, start_height(spec, &terrain, cfg));
        let robot = model::build(&world, spec, start, cfg.start_yaw);
        let ground_mesh = terrain.collision_mesh().map(TriMesh::new);
        let ground_plane = terrain.is_plane().then(Geom::plane_z0);
        let camera = build_camera(cfg, &terrain)?;
        let mut plant = Plant {
            robot,
            ground_mesh,
            ground_plane,
            contact_group: JointGroup::new(),
            world,
            terrain,
            spec: spec.clone(),
            cfg: cfg.clone(),
            contacts_scratch: ContactBuffer::new(CONTACTS_PER_PAIR),
            contact_forces: ContactForces::new(MAX_FEEDBACK),
            targets: Joints::default(),
            cable: [spec.knee_min; 4],
            contacts: [false; 4],
            foot_forces: [0.0; 4],
            trunk_touch: false,
            status: Status::Running,
            time: 0.0,
            steps: 0,
            // 32-bit state of ODE's LCG; fold the 64-bit seed so every bit matters.
            ode_seed: (cfg.seed ^ (cfg.seed >> 32)) as u32 ^ 0x9E37_79B9,
            noise: ChaCha8Rng::seed_from_u64(cfg.seed ^ 0x6779_726f_6e6f_6973),
            start_x: cfg.start_x,
            camera,
            hold: None,
        };
        plant.init_joints();
        // Frame 0 at t = 0 (its flow is zero: no previous frame).
        plant.sample_camera();
        Ok(plant)
    }

    fn init_joints(&mut self) {
        let s = &self.spec;
        let ks = knee_sign(s);
        for leg in &self.robot.legs {
            // Hip/abduction stops at the ranges (angle space; the signs are +-1 so a symmetric
            // range maps onto itself).
            leg.hip
                .set_universal_param(Axis::Second, Param::LoStop, -s.hip_range);
            leg.hip
                .set_universal_param(Axis::Second, Param::HiStop, s.hip_range);
            leg.hip
                .set_universal_param(Axis::First, Param::LoStop, -s.abd_range);
            leg.hip
                .set_universal_param(Axis::First, Param::HiStop, s.abd_range);
            // Knee: angle = ks (delta - knee_min). Full flexion is a hard stop; the
            // other stop is the cable (set every step).
            let lo = ks * (s.knee_max - s.knee_min);
            leg.knee.set_hinge_param(Param::LoStop, lo.min(0.0));
            leg.knee.set_hinge_param(Param::HiStop, lo.max(0.0));
            leg.knee.set_hinge_param(Param::StopCfm, s.knee_cable_cfm);
            leg.knee.set_hinge_param(Param::StopErp, 0.3);
        }
        self.apply_servos();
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

    /// Simulated time (s).
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Physics step (s).
    pub fn dt(&self) -> f64 {
        self.cfg.dt
    }

    /// The terrain (exact geometry, for cameras and fitness).
    pub fn terrain(&self) -> &Terrain {
        &self.terrain
    }

    /// The robot spec the plant was built from.
    pub fn robot_spec(&self) -> &RobotSpec {
        &self.spec
    }

    /// The plant config.
    pub fn config(&self) -> &PlantConfig {
        &self.cfg
    }

    /// Forward distance (m) travelled in x since the start.
    pub fn distance(&self) -> f64 {
        self.robot.trunk.position()[0] - self.start_x
    }

    /// Trunk pose: position (m) and body-to-world rotation (ODE's matrix), for cameras.
    pub fn trunk_pose(&self) -> Pose {
        let t = self.robot.trunk;
        Pose::from_parts(t.position().coords.into(), t.rotation())
    }

    /// Every rigid body's shape in its own frame (for drawing the robot; see
    /// [`crate::bodies`]): the trunk, then femur, tibia and distal segment of LF, RF, LH, RH,
    /// the order of [`Self::body_poses`]. Fixed for the plant's life.
    pub fn body_shapes(&self) -> &[BodyShape] {
        &self.robot.shapes
    }

    /// Every rigid body's pose now (centre of mass and ODE's orientation quaternion), in the
    /// order of [`Self::body_shapes`]. Read-only: it changes nothing in the simulation.
    pub fn body_poses(&self) -> Vec<BodyPose> {
        self.robot
            .bodies
            .iter()
            .map(|b| Isometry::from_parts(b.position().coords.into(), b.quaternion()))
            .collect()
    }

    fn apply_servos(&mut self) {
        let s = &self.spec;
        let ks = knee_sign(s);
        let dt = self.cfg.dt;
        for (i, leg) in self.robot.legs.iter().enumerate() {
            let t = self.targets.leg(i);
            let (a1, a2) = leg.hip.universal_angles();
            // Hip protraction/retraction (axis 2).
            let q = HIP_SIGN * a2;
            let target = t[0].clamp(-s.hip_range, s.hip_range);
            let v = (s.hip_gain * (target - q)).clamp(-s.hip_speed, s.hip_speed);
            leg.hip
                .set_universal_param(Axis::Second, Param::Vel, HIP_SIGN * v);
            leg.hip
                .set_universal_param(Axis::Second, Param::FMax, s.hip_torque);
            // Abduction (axis 1).
            let q = leg.abd_sign * a1;
            let target = t[2].clamp(-s.abd_range, s.abd_range);
            let v = (s.abd_gain * (target - q)).clamp(-s.abd_speed, s.abd_speed);
            leg.hip
                .set_universal_param(Axis::First, Param::Vel, leg.abd_sign * v);
            leg.hip
                .set_universal_param(Axis::First, Param::FMax, s.abd_torque);
            // Knee: the servo winds the cable towards the commanded flexion at limited speed;
            // the cable is a one-sided stop (no extension beyond it, flexion always free).
            self.cable[i] = rules::cable_after_step(s, self.cable[i], t[1], dt);
            let stop = ks * (self.cable[i] - s.knee_min);
            let full = ks * (s.knee_max - s.knee_min);
            // ks < 0: flexion is negative angle, so the cable bounds the angle from above.
            if ks < 0.0 {
                leg.knee.set_hinge_param(Param::HiStop, stop.max(full));
            } else {
                leg.knee.set_hinge_param(Param::LoStop, stop.min(full));
            }
            // Diagonal spring (extends the leg) and damping, as a torque in knee-angle space.
            let delta = s.knee_min + ks * leg.knee.hinge_angle();
            let rate = ks * leg.knee.hinge_rate();
            let tau =
                -(s.knee_preload + s.knee_spring * (delta - s.knee_min)) - s.knee_damping * rate;
            leg.knee.add_hinge_torque(ks * tau);
        }
    }

    /// Collides the feet and the trunk with the ground and makes this step's contact joints
    /// (their forces recorded in `contact_forces`); notes whether the trunk touches.
    fn collide(&mut self) {
        self.trunk_touch = false;
        self.contact_forces.clear();
        let grounds: [Option<&Geom>; 2] = [
            self.ground_mesh.as_ref().map(|m| &m.geom),
            self.ground_plane.as_ref(),
        ];
        let s = &self.spec;
        let surface = ContactSurface {
            mu: s.foot_friction,
            soft_erp: s.contact_erp,
            soft_cfm: s.contact_cfm,
        };
        for gi in 0..5 {
            let (geom, body) = if gi < 4 {
                (&self.robot.feet[gi], self.robot.legs[gi].distal)
            } else {
                (&self.robot.trunk_geom, self.robot.trunk)
            };
            for &g in grounds.iter().flatten() {
                let n = self.contacts_scratch.collide(geom, g);
                if n > 0 && gi == 4 {
                    self.trunk_touch = true;
                }
                self.contact_group.add_contacts(
                    &self.world,
                    &mut self.contacts_scratch,
                    body,
                    &surface,
                    &mut self.contact_forces,
                    gi,
                );
            }
        }
    }

    /// One physics step of `dt`. Does nothing once the episode has ended.
    pub fn step(&mut self) {
        if self.status != Status::Running {
            return;
        }
        if let Some(i) = self.targets.first_non_finite() {
            self.fall(FallReason::NonFiniteTarget(i));
            return;
        }
        self.apply_servos();
        let _ = ode::take_ode_report();
        self.collide();
        rng::set_seed(self.ode_seed);
        self.world.quick_step(self.cfg.dt);
        self.ode_seed = rng::seed();
        if let Some(message) = ode::take_ode_report() {
            self.contact_group.empty();
            self.fall(FallReason::Ode(message));
            return;
        }
        self.contacts = [false; 4];
        self.foot_forces = [0.0; 4];
        for (foot, force) in self.contact_forces.forces().filter(|(gi, _)| *gi < 4) {
            self.contacts[foot] = true;
            self.foot_forces[foot] += force.z;
        }
        self.contact_group.empty();
        self.time = (self.steps + 1) as f64 * self.cfg.dt;
        self.steps += 1;
        if let Some(pose) = self.hold.as_ref().map(|h| h.at(self.time)) {
            self.apply_hold(&pose, false);
        }
        if self.status != Status::Running {
            return;
        }
        self.check();
        if self.camera.as_ref().is_some_and(|c| c.is_due(self.time)) {
            self.sample_camera();
        }
    }

    /// Takes a camera frame now (if there is a camera and the episode is running); a camera
    /// that cannot render ends the episode as fallen.
    fn sample_camera(&mut self) {
        if self.status != Status::Running {
            return;
        }
        let Some(cam) = self.camera.as_mut() else {
            return;
        };
        let t = self.robot.trunk;
        let pose = Pose::from_parts(t.position().coords.into(), t.rotation());
        match cam.sample(self.time, &pose) {
            Ok(_) => {}
            Err(vision::VisionError::CameraBelowTerrain {
                camera_z, ground_z, ..
            }) => self.fall(FallReason::CameraBelowTerrain { camera_z, ground_z }),
            Err(e) => self.fall(FallReason::Camera(e.to_string())),
        }
    }

    /// The camera's latest 2K optical-flow values (see [`crate::camera`]: part-major x, y,
    /// pixels per camera period), held between frames; zeros until the second frame (at
    /// t >= one period). `None` without a camera ([`PlantConfig::camera`]).
    pub fn flow(&self) -> Option<&[f64]> {
        self.camera.as_ref().map(CameraSensor::flow)
    }

    /// The camera sensor, if configured (frame count, last image and dense flow for dumps).
    pub fn camera(&self) -> Option<&CameraSensor> {
        self.camera.as_ref()
    }

    /// Test support (feature `test-support`), for benchmarks: one collision + QuickStep with
    /// the motor settings left as they are (no servo update, no force read-back, no health
    /// checks).
    #[cfg(feature = "test-support")]
    pub fn step_physics_only(&mut self) {
        self.collide();
        self.world.quick_step(self.cfg.dt);
        self.contact_group.empty();
        self.steps += 1;
        self.time = self.steps as f64 * self.cfg.dt;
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

    fn fall(&mut self, reason: FallReason) {
        log::info!("episode ends at t = {:.3} s: {reason}", self.time);
        self.status = Status::Fallen(reason);
    }

    fn check(&mut self) {
        let (mut finite, mut vmax, mut wmax) = (true, 0.0f64, 0.0f64);
        for b in &self.robot.bodies {
            let (p, v, w) = (b.position(), b.linear_vel(), b.angular_vel());
            finite &= p.iter().chain(&v).chain(&w).all(|x| x.is_finite());
            vmax = vmax.max(v.norm());
            wmax = wmax.max(w.norm());
        }
        let after = rules::AfterStep {
            finite,
            max_speed: vmax,
            max_angular_speed: wmax,
            trunk_position: self.robot.trunk.position(),
            trunk_rotation: self.robot.trunk.rotation(),
            trunk_touch: self.trunk_touch,
            held: self.hold.is_some(),
        };
        match rules::episode_end(&after, &self.terrain, &self.cfg) {
            Some(Status::Fallen(reason)) => self.fall(reason),
            Some(status) => self.status = status,
            None => {}
        }
    }

    /// Measured joints in the controller's convention.
    pub fn joint_positions(&self) -> Joints {
        let s = &self.spec;
        let ks = knee_sign(s);
        let mut q = [0.0; 12];
        for (i, leg) in self.robot.legs.iter().enumerate() {
            let (a1, a2) = leg.hip.universal_angles();
            let delta = s.knee_min + ks * leg.knee.hinge_angle();
            q[3 * i] = HIP_SIGN * a2;
            q[3 * i + 1] = (delta - s.knee_min) / (s.knee_max - s.knee_min);
            q[3 * i + 2] = leg.abd_sign * a1;
        }
        Joints(q)
    }

    /// World positions of the four foot centres.
    pub fn foot_positions(&self) -> [Point; 4] {
        std::array::from_fn(|i| self.robot.feet[i].position())
    }

    /// Senses. Draws fresh gyro noise at every call (call once per control step).
    pub fn observe(&mut self) -> Observation {
        let t = self.robot.trunk;
        let r = t.rotation();
        let w_body = r.inverse_transform_vector(&t.angular_vel());
        let gyro = rules::gyro_reading(w_body, self.cfg.gyro_noise, &mut self.noise);
        Observation {
            time: self.time,
            position: t.position(),
            velocity: t.linear_vel(),
            rpy: roll_pitch_yaw(&r),
            gyro,
            angular_velocity: w_body,
            joints: self.joint_positions(),
            targets: self.targets,
            contacts: self.contacts,
            foot_forces: self.foot_forces,
            status: self.status.clone(),
        }
    }

    /// Holds the trunk on the trajectory `hold` from now on (see [`crate::hold`]): the trunk
    /// body becomes kinematic and, now and after every physics step, its position,
    /// orientation, linear and angular velocity are set to `hold.at(time)`, so the gyro reads
    /// the trajectory's body-frame rate ([`HeldPose::body_rate`]) and
    /// [`Observation::rpy`] its attitude (to rounding). The legs stay dynamic and follow the
    /// joint targets. At this call the legs are carried rigidly with the trunk to its new pose
    /// (their velocities are kept). While held, the tilt fall check is off (the attitude is
    /// prescribed); the numerical checks and trunk contact still end the episode. A new call
    /// replaces the trajectory; a non-finite pose ends the episode
    /// ([`FallReason::NonFiniteState`]).
    ///
    /// To actuate the robot in the air, build the plant with [`PlantConfig::start_height`]
    /// high enough that the feet cannot reach the ground (e.g. 0.5 m) and hold the trunk at
    /// its start position.
    pub fn hold_trunk(&mut self, hold: TrunkHold) {
        let pose = hold.at(self.time);
        self.robot.trunk.set_kinematic(true);
        self.hold = Some(hold);
        self.apply_hold(&pose, true);
    }

    /// Lets the trunk go (dynamic again, its mass restored, keeping its last velocity) and
    /// returns the trajectory it was held on, if any.
    pub fn release_trunk(&mut self) -> Option<TrunkHold> {
        self.robot.trunk.set_kinematic(false);
        self.hold.take()
    }

    /// Whether the trunk is held ([`Self::hold_trunk`]).
    pub fn is_trunk_held(&self) -> bool {
        self.hold.is_some() && self.robot.trunk.is_kinematic()
    }

    /// Puts the held trunk at `pose`; with `carry_legs`, moves every other body rigidly with it.
    fn apply_hold(&mut self, pose: &HeldPose, carry_legs: bool) {
        if !pose.is_finite() {
            self.fall(FallReason::NonFiniteState);
            return;
        }
        let trunk = self.robot.trunk;
        let r_new = pose.rotation();
        if carry_legs {
            let (p_old, r_old) = (trunk.position(), trunk.rotation());
            let delta: Rotation = r_new * r_old.inverse();
            for b in self.robot.bodies.iter().filter(|b| b.0 != trunk.0) {
                let rel = delta * (b.position() - p_old);
                b.set_position(pose.position + rel);
                b.set_rotation(&(delta * b.rotation()));
            }
        }
        trunk.set_position(pose.position);
        trunk.set_rotation(&r_new);
        // ODE stores the rotation through a normalised quaternion, so R differs from r_new by
        // rounding: the world rate is built from ODE's own R, which the gyro's R^T undoes.
        trunk.set_angular_vel(trunk.rotation() * pose.body_rate());
        trunk.set_linear_vel(pose.velocity);
    }

    /// Test support (feature `test-support`): sets the trunk's linear velocity (m/s), for
    /// tests of the free-flying body.
    #[cfg(feature = "test-support")]
    pub fn set_trunk_velocity(&mut self, v: Vector) {
        self.robot.trunk.set_linear_vel(v);
    }

    /// Number of physics steps taken.
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// Centre of mass of the whole robot (m, world) and its velocity (m/s).
    pub fn center_of_mass(&self) -> (Point, Vector) {
        let (mut p, mut v, mut m) = (Vector::zeros(), Vector::zeros(), 0.0);
        for b in &self.robot.bodies {
            let mass = b.mass();
            p += b.position().coords * mass;
            v += b.linear_vel() * mass;
            m += mass;
        }
        (Point::from(p / m), v / m)
    }

    /// Total mass of all bodies (kg), read back from ODE.
    pub fn total_mass(&self) -> f64 {
        self.robot.bodies.iter().map(|b| b.mass()).sum()
    }

    /// Largest angle (rad) between a femur and its distal segment: the pantograph keeps them
    /// parallel, so this measures how well the solver closes the leg loops.
    pub fn max_pantograph_error(&self) -> f64 {
        self.robot
            .legs
            .iter()
            .map(|l| {
                // compare the bodies' x axes (both bodies start world-aligned)
                let (a, b) = (
                    l.femur.rotation() * Vector::x(),
                    l.distal.rotation() * Vector::x(),
                );
                a.dot(&b).clamp(-1.0, 1.0).acos()
            })
            .fold(0.0, f64::max)
    }
}

/// Height (m) of the trunk centre at the start: the robot standing with its lowest foot 1 mm
/// above the ground under the hips, plus `start_height`.
fn start_height(spec: &RobotSpec, terrain: &Terrain, cfg: &PlantConfig) -> f64 {
    let rot = Rotation::from_axis_angle(&Vector::z_axis(), cfg.start_yaw);
    let ground = model::hip_offsets(spec)
        .iter()
        .map(|o| {
            let p = rot * o;
            terrain.height_at(cfg.start_x + p.x, cfg.start_y + p.y)
        })
        .fold(f64::MIN, f64::max);
    ground + model::trunk_height_above_feet(spec) + spec.foot_radius + 0.001 + cfg.start_height
}

/// The trunk camera of `cfg`, if any, over `terrain`.
fn build_camera(cfg: &PlantConfig, terrain: &Terrain) -> Result<Option<CameraSensor>, PlantError> {
    let Some(cs) = &cfg.camera else {
        return Ok(None);
    };
    let texture = TextureSpec {
        seed: camera::texture_seed(cfg.seed, cfg.camera_texture.seed),
        ..cfg.camera_texture.clone()
    };
    Ok(Some(CameraSensor::new(
        terrain,
        cs.clone(),
        texture,
        camera::flow_noise_seed(cfg.seed),
    )?))
}

pub use crate::rules::{MAX_DT, MIN_DT, START_MARGIN};

/// The settings every engine checks ([`rules::check_settings`]), then ODE's solver's.
fn validate_config(c: &PlantConfig) -> Result<(), PlantError> {
    rules::check_settings(c).map_err(PlantError::Config)?;
    let e = |m: String| Err(PlantError::Config(m));
    if c.iterations == 0 || c.iterations > 1000 {
        return e(format!("iterations = {} must be in 1..=1000", c.iterations));
    }
    if !(c.sor_w > 0.0 && c.sor_w < 2.0) {
        return e(format!("sor_w = {} must be in (0, 2)", c.sor_w));
    }
    if !(c.erp > 0.0 && c.erp <= 1.0 && c.cfm.is_finite() && c.cfm >= 0.0) {
        return e(format!(
            "erp = {} must be in (0, 1] and cfm = {} >= 0",
            c.erp, c.cfm
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interposed_generator_reaches_libode() {
        assert!(rng::interposition_active());
    }

    #[test]
    fn a_start_off_the_terrain_or_a_step_too_small_is_refused_by_name() {
        let build = |terrain: &TerrainSpec, cfg: PlantConfig| {
            Plant::new(&RobotSpec::default(), terrain, &cfg).map(|_| ())
        };
        for (terrain, x) in [
            (TerrainSpec::Flat, 1e6),
            (TerrainSpec::Flat, 1e308),
            (TerrainSpec::slope_training(0.3), 10.0),
            (TerrainSpec::heightmap(0.05, 1), -60.0),
        ] {
            let cfg = PlantConfig {
                start_x: x,
                ..PlantConfig::default()
            };
            let e = build(&terrain, cfg).unwrap_err().to_string();
            assert!(
                e.contains("start_x") && e.contains("off this terrain"),
                "{e}"
            );
        }
        for dt in [1e-300, 0.0, 0.05] {
            let e = build(
                &TerrainSpec::Flat,
                PlantConfig {
                    dt,
                    ..PlantConfig::default()
                },
            )
            .unwrap_err()
            .to_string();
            assert!(e.contains("dt = "), "{e}");
        }
        let e = build(
            &TerrainSpec::Flat,
            PlantConfig {
                start_yaw: 1e300,
                ..PlantConfig::default()
            },
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("start_yaw"), "{e}");
    }

    #[test]
    fn a_robot_that_leaves_the_terrain_ends_its_episode() {
        // A height map: no finish line before the end of its ground.
        let terrain = TerrainSpec::heightmap(0.05, 3);
        let end = Terrain::new(&terrain).unwrap().extent().x.1;
        let cfg = PlantConfig {
            start_x: end - START_MARGIN - 0.05,
            ..PlantConfig::default()
        };
        let mut plant = Plant::new(&RobotSpec::default(), &terrain, &cfg).unwrap();
        plant.set_trunk_velocity(Vector::new(15.0, 0.0, 0.0));
        plant.advance(0.5);
        assert!(
            matches!(plant.status(), Status::Fallen(FallReason::LeftTerrain { x, .. }) if *x > end),
            "{:?}",
            plant.status()
        );
    }
}
