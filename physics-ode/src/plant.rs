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
use crate::math::{add_scaled, dot, mat_mul, mat_mul_t, mat_t_vec, mat_vec, norm, rpy, sub, Vec3};
use crate::model::{self, knee_sign, RobotParts, RobotSpec, HIP_SIGN};
use crate::ode::{self, Geom, JointGroup, JointKind, TriMesh, World};
use crate::rng;
use crate::sys;
use crate::terrain::{Terrain, TerrainError, TerrainSpec};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use std::sync::atomic::{AtomicBool, Ordering};
use vision::{CameraSpec, TextureSpec, TrunkPose};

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
    /// Physics step (s). 1 ms: the stiffest element (contact ERP/CFM, servo gain 100/s, knee
    /// spring with the light shank, about 110 rad/s) stays far inside the explicit stability
    /// bound, and the 6 ms control step is an integer number of steps.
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
}

impl std::fmt::Display for FallReason {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            FallReason::TrunkContact => write!(f, "trunk touched the ground"),
            FallReason::Tilt(a) => write!(
                f,
                "trunk tilted {:.1} deg from the terrain normal",
                a.to_degrees()
            ),
            FallReason::NonFiniteTarget(i) => write!(f, "joint target {i} is not finite"),
            FallReason::NonFiniteState => {
                write!(f, "a body's state is not finite (simulation blew up)")
            }
            FallReason::Exploded(v) => write!(f, "a body exploded (speed {v:.1})"),
            FallReason::FellThroughGround => write!(f, "the trunk fell through the ground"),
            FallReason::CameraBelowTerrain { camera_z, ground_z } => write!(
                f,
                "the camera went below the terrain (camera at z = {camera_z:.3} m, ground at \
                 {ground_z:.3} m)"
            ),
            FallReason::Camera(m) => write!(f, "the camera failed: {m}"),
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
    pub position: Vec3,
    /// Trunk centre velocity (m/s, world).
    pub velocity: Vec3,
    /// Roll, pitch, yaw (rad), Z-Y-X; pitch positive = nose down, roll positive = left side up.
    pub rpy: Vec3,
    /// Gyro: trunk angular rates in the trunk frame (rad/s) plus the configured noise.
    pub gyro: Vec3,
    /// Noise-free trunk angular rates, trunk frame (rad/s).
    pub angular_velocity: Vec3,
    /// Measured joints in the controller's convention (hip rad, knee u, abduction rad).
    pub joints: [f64; 12],
    /// The targets being applied (as given, before clamping).
    pub targets: [f64; 12],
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
    contact_buf: Vec<sys::dContact>,
    feedback: Box<[sys::dJointFeedback; MAX_FEEDBACK]>,
    feedback_owner: [usize; MAX_FEEDBACK],
    targets: [f64; 12],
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
        ode::ensure_thread();
        if !INTERPOSITION_CHECKED.swap(true, Ordering::Relaxed) && !rng::interposition_active() {
            log::error!(
                "ODE's dRand* calls are not reaching physics-ode's per-thread generator: QuickStep \
                 results may differ between runs when plants step in parallel threads"
            );
        }
        let world = World::new(GRAVITY, cfg.erp, cfg.cfm, cfg.iterations);
        // SAFETY: valid world.
        unsafe { sys::dWorldSetQuickStepW(world.id, cfg.sor_w) };

        // Stand the robot so that its lowest foot touches the ground (+1 mm).
        let yaw = cfg.start_yaw;
        let h = model::trunk_height_above_feet(spec);
        let rot = crate::math::axis_angle([0.0, 0.0, 1.0], yaw);
        let ground = model::hip_offsets(spec)
            .iter()
            .map(|o| {
                let p = mat_vec(&rot, *o);
                terrain.height_at(cfg.start_x + p[0], cfg.start_y + p[1])
            })
            .fold(f64::MIN, f64::max);
        let z = ground + h + spec.foot_radius + 0.001 + cfg.start_height;
        let robot = model::build(&world, spec, [cfg.start_x, cfg.start_y, z], yaw);

        let ground_mesh = terrain.mesh().map(|(v, t)| TriMesh::new(v, t));
        let ground_plane = terrain.is_plane().then(Geom::plane_z0);

        let camera = match &cfg.camera {
            None => None,
            Some(cs) => Some(CameraSensor::new(
                &terrain,
                cs.clone(),
                TextureSpec {
                    seed: camera::texture_seed(cfg.seed, cfg.camera_texture.seed),
                    ..cfg.camera_texture.clone()
                },
                camera::flow_noise_seed(cfg.seed),
            )?),
        };
        let cable = [spec.knee_min; 4];
        let mut plant = Plant {
            robot,
            ground_mesh,
            ground_plane,
            contact_group: JointGroup::new(),
            world,
            terrain,
            spec: spec.clone(),
            cfg: cfg.clone(),
            contact_buf: vec![sys::dContact::default(); CONTACTS_PER_PAIR],
            feedback: Box::new([sys::dJointFeedback::default(); MAX_FEEDBACK]),
            feedback_owner: [0; MAX_FEEDBACK],
            targets: [0.0; 12],
            cable,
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
                .set_param(JointKind::Universal, sys::dParamLoStop2, -s.hip_range);
            leg.hip
                .set_param(JointKind::Universal, sys::dParamHiStop2, s.hip_range);
            leg.hip
                .set_param(JointKind::Universal, sys::dParamLoStop, -s.abd_range);
            leg.hip
                .set_param(JointKind::Universal, sys::dParamHiStop, s.abd_range);
            // Knee: angle = ks (delta - knee_min). Full flexion is a hard stop; the
            // other stop is the cable (set every step).
            let lo = ks * (s.knee_max - s.knee_min);
            leg.knee
                .set_param(JointKind::Hinge, sys::dParamLoStop, lo.min(0.0));
            leg.knee
                .set_param(JointKind::Hinge, sys::dParamHiStop, lo.max(0.0));
            leg.knee
                .set_param(JointKind::Hinge, sys::dParamStopCFM, s.knee_cable_cfm);
            leg.knee
                .set_param(JointKind::Hinge, sys::dParamStopERP, 0.3);
        }
        self.apply_servos();
    }

    /// Sets the 12 joint targets (leg-major LF, RF, LH, RH; each hip rad, knee u, abduction
    /// rad). Kept until the next call. A non-finite value ends the episode at the next step.
    pub fn set_targets(&mut self, targets: &[f64; 12]) {
        self.targets = *targets;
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

    /// Trunk pose: position (m) and body-to-world rotation (ODE 3x4 row-major), for cameras.
    pub fn trunk_pose(&self) -> (Vec3, [f64; 12]) {
        (self.robot.trunk.position(), self.robot.trunk.rotation())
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
            .map(|b| BodyPose {
                position: b.position(),
                quaternion: b.quaternion(),
            })
            .collect()
    }

    fn apply_servos(&mut self) {
        let s = &self.spec;
        let ks = knee_sign(s);
        let dt = self.cfg.dt;
        for (i, leg) in self.robot.legs.iter().enumerate() {
            let t = &self.targets[3 * i..3 * i + 3];
            let (a1, a2) = leg.hip.universal_angles();
            // Hip protraction/retraction (axis 2).
            let q = HIP_SIGN * a2;
            let target = t[0].clamp(-s.hip_range, s.hip_range);
            let v = (s.hip_gain * (target - q)).clamp(-s.hip_speed, s.hip_speed);
            leg.hip
                .set_param(JointKind::Universal, sys::dParamVel2, HIP_SIGN * v);
            leg.hip
                .set_param(JointKind::Universal, sys::dParamFMax2, s.hip_torque);
            // Abduction (axis 1).
            let q = leg.abd_sign * a1;
            let target = t[2].clamp(-s.abd_range, s.abd_range);
            let v = (s.abd_gain * (target - q)).clamp(-s.abd_speed, s.abd_speed);
            leg.hip
                .set_param(JointKind::Universal, sys::dParamVel, leg.abd_sign * v);
            leg.hip
                .set_param(JointKind::Universal, sys::dParamFMax, s.abd_torque);
            // Knee: the servo winds the cable towards the commanded flexion at limited speed;
            // the cable is a one-sided stop (no extension beyond it, flexion always free).
            let goal = s.knee_angle(t[1]);
            let step = s.knee_speed * dt;
            self.cable[i] += (goal - self.cable[i]).clamp(-step, step);
            let stop = ks * (self.cable[i] - s.knee_min);
            let full = ks * (s.knee_max - s.knee_min);
            // ks < 0: flexion is negative angle, so the cable bounds the angle from above.
            if ks < 0.0 {
                leg.knee
                    .set_param(JointKind::Hinge, sys::dParamHiStop, stop.max(full));
            } else {
                leg.knee
                    .set_param(JointKind::Hinge, sys::dParamLoStop, stop.min(full));
            }
            // Diagonal spring (extends the leg) and damping, as a torque in knee-angle space.
            let delta = s.knee_min + ks * leg.knee.hinge_angle();
            let rate = ks * leg.knee.hinge_rate();
            let tau =
                -(s.knee_preload + s.knee_spring * (delta - s.knee_min)) - s.knee_damping * rate;
            leg.knee.add_hinge_torque(ks * tau);
        }
    }

    fn collide(&mut self) -> usize {
        let mut n_fb = 0;
        self.trunk_touch = false;
        let grounds: [Option<(sys::dGeomID, bool)>; 2] = [
            self.ground_mesh.as_ref().map(|m| (m.geom.id, true)),
            self.ground_plane.as_ref().map(|g| (g.id, false)),
        ];
        let s = &self.spec;
        for gi in 0..5 {
            let (geom, body) = if gi < 4 {
                (&self.robot.feet[gi], self.robot.legs[gi].distal)
            } else {
                (&self.robot.trunk_geom, self.robot.trunk)
            };
            for &(g, is_mesh) in grounds.iter().flatten() {
                let n = ode::collide(geom, g, is_mesh, &mut self.contact_buf);
                if n > 0 && gi == 4 {
                    self.trunk_touch = true;
                }
                for c in self.contact_buf[..n].iter_mut() {
                    c.surface.mode =
                        (sys::dContactApprox1 | sys::dContactSoftERP | sys::dContactSoftCFM) as i32;
                    c.surface.mu = s.foot_friction;
                    c.surface.soft_erp = s.contact_erp;
                    c.surface.soft_cfm = s.contact_cfm;
                    // SAFETY: world and group are alive; the contact record is initialised
                    // by dCollide; the feedback slot lives in self (boxed, never moved or
                    // resized) until the group is emptied at the end of this step.
                    unsafe {
                        let j = sys::dJointCreateContact(self.world.id, self.contact_group.0, c);
                        sys::dJointAttach(j, body.0, std::ptr::null_mut());
                        if n_fb < MAX_FEEDBACK {
                            sys::dJointSetFeedback(j, &mut self.feedback[n_fb]);
                            self.feedback_owner[n_fb] = gi;
                            n_fb += 1;
                        }
                    }
                }
            }
        }
        n_fb
    }

    /// One physics step of `dt`. Does nothing once the episode has ended.
    pub fn step(&mut self) {
        if self.status != Status::Running {
            return;
        }
        if let Some(i) = self.targets.iter().position(|t| !t.is_finite()) {
            self.fall(FallReason::NonFiniteTarget(i));
            return;
        }
        self.apply_servos();
        let n_fb = self.collide();
        rng::set_seed(self.ode_seed);
        self.world.quick_step(self.cfg.dt);
        self.ode_seed = rng::seed();
        self.contacts = [false; 4];
        self.foot_forces = [0.0; 4];
        for k in 0..n_fb {
            let o = self.feedback_owner[k];
            if o < 4 {
                self.contacts[o] = true;
                self.foot_forces[o] += self.feedback[k].f1[2];
            }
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
        let pose = TrunkPose::from_ode(&self.robot.trunk.position(), &self.robot.trunk.rotation());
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

    /// For benchmarks: one collision + QuickStep with the motor settings left as they are
    /// (no servo update, no force read-back, no health checks).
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
        let mut vmax: f64 = 0.0;
        let mut wmax: f64 = 0.0;
        for b in &self.robot.bodies {
            let (p, v, w) = (b.position(), b.linear_vel(), b.angular_vel());
            if !(p.iter().chain(&v).chain(&w).all(|x| x.is_finite())) {
                self.fall(FallReason::NonFiniteState);
                return;
            }
            vmax = vmax.max(norm(v));
            wmax = wmax.max(norm(w));
        }
        if vmax > self.cfg.max_speed {
            self.fall(FallReason::Exploded(vmax));
            return;
        }
        if wmax > self.cfg.max_angular_speed {
            self.fall(FallReason::Exploded(wmax));
            return;
        }
        let p = self.robot.trunk.position();
        if p[2] < self.terrain.height_at(p[0], p[1]) - 0.5 {
            self.fall(FallReason::FellThroughGround);
            return;
        }
        if self.trunk_touch {
            self.fall(FallReason::TrunkContact);
            return;
        }
        let r = self.robot.trunk.rotation();
        let up = [r[2], r[6], r[10]];
        let tilt = dot(up, self.terrain.reference_normal(p[0]))
            .clamp(-1.0, 1.0)
            .acos();
        if tilt > self.cfg.fall_tilt && self.hold.is_none() {
            self.fall(FallReason::Tilt(tilt));
            return;
        }
        if let Some(f) = self.terrain.finish_line() {
            if p[0] >= f {
                self.status = Status::Finished;
            }
        }
    }

    /// Measured joints in the controller's convention.
    pub fn joint_positions(&self) -> [f64; 12] {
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
        q
    }

    /// World positions of the four foot centres.
    pub fn foot_positions(&self) -> [Vec3; 4] {
        std::array::from_fn(|i| {
            // SAFETY: the foot geom is alive and attached to its distal body.
            let p = unsafe { sys::dGeomGetPosition(self.robot.feet[i].id) };
            // SAFETY: ODE returns a pointer to the geom's 3 (4) doubles.
            unsafe { [*p, *p.add(1), *p.add(2)] }
        })
    }

    /// Senses. Draws fresh gyro noise at every call (call once per control step).
    pub fn observe(&mut self) -> Observation {
        let t = self.robot.trunk;
        let r = t.rotation();
        let w_body = mat_t_vec(&r, t.angular_vel());
        let mut gyro = w_body;
        if self.cfg.gyro_noise > 0.0 {
            for g in gyro.iter_mut() {
                *g += self.cfg.gyro_noise * gaussian(&mut self.noise);
            }
        }
        Observation {
            time: self.time,
            position: t.position(),
            velocity: t.linear_vel(),
            rpy: rpy(&r),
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
        let finite = [pose.position, pose.velocity, pose.rpy, pose.rpy_rate]
            .iter()
            .flatten()
            .all(|x| x.is_finite());
        if !finite {
            self.fall(FallReason::NonFiniteState);
            return;
        }
        let trunk = self.robot.trunk;
        let r_new = pose.rotation();
        if carry_legs {
            let (p_old, r_old) = (trunk.position(), trunk.rotation());
            let delta = mat_mul_t(&r_new, &r_old);
            for b in self.robot.bodies.iter().filter(|b| b.0 != trunk.0) {
                let rel = mat_vec(&delta, sub(b.position(), p_old));
                b.set_position(add_scaled(pose.position, 1.0, rel));
                b.set_rotation(&mat_mul(&delta, &b.rotation()));
            }
        }
        trunk.set_position(pose.position);
        trunk.set_rotation(&r_new);
        // ODE stores the rotation through a normalised quaternion, so R differs from r_new by
        // rounding: the world rate is built from ODE's own R, which the gyro's R^T undoes.
        trunk.set_angular_vel(mat_vec(&trunk.rotation(), pose.body_rate()));
        trunk.set_linear_vel(pose.velocity);
    }

    /// Sets the trunk's linear velocity (m/s): for tests of the free-flying body.
    #[doc(hidden)]
    pub fn set_trunk_velocity(&mut self, v: Vec3) {
        self.robot.trunk.set_linear_vel(v);
    }

    /// Number of physics steps taken.
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// Centre of mass of the whole robot (m, world) and its velocity (m/s).
    pub fn center_of_mass(&self) -> (Vec3, Vec3) {
        let (mut p, mut v, mut m) = ([0.0; 3], [0.0; 3], 0.0);
        for b in &self.robot.bodies {
            let mut mass = sys::dMass::default();
            // SAFETY: valid body, out-struct we own.
            unsafe { sys::dBodyGetMass(b.0, &mut mass) };
            p = crate::math::add_scaled(p, mass.mass, b.position());
            v = crate::math::add_scaled(v, mass.mass, b.linear_vel());
            m += mass.mass;
        }
        (p.map(|x| x / m), v.map(|x| x / m))
    }

    /// Total mass of all bodies (kg), read back from ODE.
    pub fn total_mass(&self) -> f64 {
        self.robot
            .bodies
            .iter()
            .map(|b| {
                let mut m = sys::dMass::default();
                // SAFETY: valid body, out-struct we own.
                unsafe { sys::dBodyGetMass(b.0, &mut m) };
                m.mass
            })
            .sum()
    }

    /// Largest angle (rad) between a femur and its distal segment: the pantograph keeps them
    /// parallel, so this measures how well the solver closes the leg loops.
    pub fn max_pantograph_error(&self) -> f64 {
        self.robot
            .legs
            .iter()
            .map(|l| {
                let (rf, rd) = (l.femur.rotation(), l.distal.rotation());
                // compare the bodies' x axes (both bodies start world-aligned)
                let (a, b) = ([rf[0], rf[4], rf[8]], [rd[0], rd[4], rd[8]]);
                dot(a, b).clamp(-1.0, 1.0).acos()
            })
            .fold(0.0, f64::max)
    }
}

fn gaussian(r: &mut ChaCha8Rng) -> f64 {
    // Box-Muller; u1 in (0, 1] so the log is finite.
    let u1: f64 = 1.0 - r.gen::<f64>();
    let u2: f64 = r.gen();
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}

fn validate_config(c: &PlantConfig) -> Result<(), PlantError> {
    let e = |m: String| Err(PlantError::Config(m));
    if !(c.dt.is_finite() && c.dt > 0.0 && c.dt <= 0.01) {
        return e(format!("dt = {} s must be in (0, 0.01]", c.dt));
    }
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
    if !(c.gyro_noise.is_finite() && c.gyro_noise >= 0.0) {
        return e(format!("gyro_noise = {} must be >= 0", c.gyro_noise));
    }
    if !(c.start_x.is_finite() && c.start_y.is_finite() && c.start_yaw.is_finite()) {
        return e("start_x/start_y/start_yaw must be finite".into());
    }
    if !(c.start_height.is_finite() && (0.0..=100.0).contains(&c.start_height)) {
        return e(format!(
            "start_height = {} m must be in [0, 100]",
            c.start_height
        ));
    }
    if !(c.fall_tilt > 0.0 && c.fall_tilt <= std::f64::consts::PI) {
        return e(format!(
            "fall_tilt = {} rad must be in (0, pi]",
            c.fall_tilt
        ));
    }
    if !(c.max_speed > 0.0 && c.max_angular_speed > 0.0) {
        return e("max_speed and max_angular_speed must be > 0".into());
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Casts a vertical ray down at (x, y) against a ground geom; returns the hit height.
    fn ray_hit(ground: sys::dGeomID, x: f64, y: f64) -> Option<f64> {
        let ray = Geom::ray([x, y, 5.0], [0.0, 0.0, -1.0], 20.0);
        let mut buf = vec![sys::dContact::default(); 4];
        let n = ode::collide(&ray, ground, true, &mut buf);
        (0..n).map(|k| buf[k].geom.pos[2]).reduce(f64::max)
    }

    #[test]
    fn trimesh_matches_height_at() {
        ode::ensure_thread();
        let mut r = ChaCha8Rng::seed_from_u64(3);
        for spec in [
            TerrainSpec::heightmap(0.06, 11),
            TerrainSpec::slope_test(0.4),
        ] {
            let t = Terrain::new(&spec).unwrap();
            let (v, i) = t.mesh().unwrap();
            let mesh = TriMesh::new(v, i);
            for _ in 0..400 {
                let x = r.gen_range(-1.0..6.0);
                let y = r.gen_range(-1.5..1.5);
                let hit = ray_hit(mesh.geom.id, x, y).expect("the ray must hit the ground");
                let h = t.height_at(x, y);
                // OPCODE (ODE's trimesh collider) works in single precision: ~1e-7 m agreement.
                assert!(
                    (hit - h).abs() < 1e-5,
                    "{spec:?} at ({x}, {y}): mesh {hit}, height_at {h}"
                );
            }
        }
    }

    #[test]
    fn interposed_generator_reaches_libode() {
        assert!(rng::interposition_active());
    }
}
