//! The one place where this crate uses `physics-ode`'s API: building a plant from the FMU's
//! parameters, stepping it with the joint targets, and reading its sensors into the FMU's
//! outputs. Everything else in the crate sees only [`PlantParams`], [`Episode`] and
//! [`Outputs`]. The plant is behind [`SimPlant`], which physics-ode's [`Plant`] implements and
//! another engine's plant can (the seam of [`crate::model::Engine`]).

use physics_ode::{
    CameraSpec, FallReason, Joints, Observation, Plant, PlantConfig, PlantError, RobotSpec, Status,
    TerrainSpec,
};

/// What an episode of the FMU needs from a plant: physics-ode's [`Plant`] API.
pub trait SimPlant {
    /// Holds `targets` from now on.
    fn set_targets(&mut self, targets: Joints);
    /// Steps for `h` s (whole physics steps; fewer if the episode ends), on the calling
    /// thread.
    fn advance(&mut self, h: f64);
    /// Senses (fresh gyro noise at every call).
    fn observe(&mut self) -> Observation;
    /// The latest camera frame's flow (none without a camera).
    fn flow(&self) -> Option<&[f64]>;
    /// Forward distance since the start (m).
    fn distance(&self) -> f64;
    /// The episode's status.
    fn status(&self) -> &Status;
}

impl SimPlant for Plant {
    fn set_targets(&mut self, targets: Joints) {
        Plant::set_targets(self, targets);
    }

    /// ODE's per-thread data are made on first use of a thread.
    fn advance(&mut self, h: f64) {
        physics_ode::ensure_thread();
        Plant::advance(self, h);
    }

    fn observe(&mut self) -> Observation {
        Plant::observe(self)
    }

    fn flow(&self) -> Option<&[f64]> {
        Plant::flow(self)
    }

    fn distance(&self) -> f64 {
        Plant::distance(self)
    }

    fn status(&self) -> &Status {
        Plant::status(self)
    }
}

/// Gyro axes, flow values (4 image parts x 2), legs: the sizes of the output arrays.
pub const FLOW_VALUES: usize = 8;

/// The FMU's parameters, as plain numbers (FMI 2.0 Integers are 32 bits, so 64-bit seeds are
/// two halves).
#[derive(Debug, Clone, PartialEq)]
pub struct PlantParams {
    /// 0 flat, 1 slope, 2 height map.
    pub terrain_kind: i32,
    /// Slope angle, run-up, length, finish (rad, m, m, m).
    pub slope: [f64; 4],
    /// Height map: largest height, grid length, width, x start, flat-until, finish (m; finish
    /// 0 = none).
    pub heightmap: [f64; 6],
    /// Height-map seed, low and high 32 bits.
    pub heightmap_seed: [i32; 2],
    /// Start x, y (m), heading (rad), extra height (m).
    pub start: [f64; 4],
    /// Physics step (s).
    pub dt: f64,
    /// QuickStep iterations.
    pub iterations: i32,
    /// Solver and sensor-noise seed, low and high 32 bits.
    pub seed: [i32; 2],
    /// Gyro noise, standard deviation per axis (rad/s).
    pub gyro_noise: f64,
    /// The trunk camera is on.
    pub camera_on: bool,
    /// Camera frame rate (Hz).
    pub camera_rate_hz: f64,
    /// Image parts the flow is averaged over (1 or 4).
    pub camera_parts: i32,
    /// Noise on each flow value (pixels per frame).
    pub flow_noise: f64,
}

fn split_seed(seed: u64) -> [i32; 2] {
    [seed as u32 as i32, (seed >> 32) as u32 as i32]
}

fn join_seed(halves: [i32; 2]) -> u64 {
    u64::from(halves[0] as u32) | (u64::from(halves[1] as u32) << 32)
}

impl Default for PlantParams {
    /// physics-ode's defaults: flat ground, [`PlantConfig::default`], the default camera off,
    /// the paper's training slope and a 5 cm height map ready to be chosen.
    fn default() -> Self {
        let pc = PlantConfig::default();
        let cam = CameraSpec::default();
        let mut p = PlantParams {
            terrain_kind: 0,
            slope: [0.0; 4],
            heightmap: [0.0; 6],
            heightmap_seed: [0; 2],
            start: [pc.start_x, pc.start_y, pc.start_yaw, pc.start_height],
            dt: pc.dt,
            iterations: pc.iterations as i32,
            seed: split_seed(pc.seed),
            gyro_noise: pc.gyro_noise,
            camera_on: pc.camera.is_some(),
            camera_rate_hz: cam.rate_hz,
            camera_parts: cam.parts as i32,
            flow_noise: cam.flow_noise_std,
        };
        // The slope's and the height map's parameters as choosing them would set them, then
        // flat ground chosen.
        p.set_terrain(&TerrainSpec::slope_training(0.4));
        p.set_terrain(&TerrainSpec::heightmap(0.05, 0));
        p.terrain_kind = 0;
        p
    }
}

/// The parameters do not make a plant.
#[derive(Debug, thiserror::Error)]
pub enum ParamsError {
    /// A plant setting the FMU has no parameter for (it keeps physics-ode's default).
    #[error("the plant FMU has no parameter for `{0}` (it simulates physics-ode's default); use the in-process plant for other values")]
    NotAParameter(&'static str),
    /// An unknown terrain code.
    #[error("terrain.kind = {0} is not a terrain (0 flat, 1 slope, 2 height map)")]
    TerrainKind(i32),
    /// physics-ode refused the world or the settings (the message names the field).
    #[error("cannot build the plant: {0}")]
    Plant(#[from] PlantError),
    /// Another engine's plant refused the world or the settings (its message).
    #[error("cannot build the plant: {0}")]
    Engine(Box<dyn std::error::Error + Send + Sync>),
    /// A communication step that would take more work than one call may.
    #[error("a step of {h} s is {steps} physics steps of physics.dt = {dt} s with {iterations} solver iterations each and {frames} camera frames; one fmi2DoStep may take at most {MAX_PHYSICS_STEPS_PER_CALL} physics steps, {MAX_SOLVER_ITERATIONS_PER_CALL} solver iterations (100000 steps at the default 20) and {MAX_CAMERA_FRAMES_PER_CALL} camera frames, so that no call takes unbounded time: make the step shorter")]
    StepTooLong {
        /// The communication step (s).
        h: f64,
        /// Its physics steps.
        steps: f64,
        /// The physics step (s).
        dt: f64,
        /// Solver iterations per physics step.
        iterations: i32,
        /// Camera frames it would take.
        frames: f64,
    },
    /// libode reported a problem during the step; the episode has ended.
    #[error("the simulation failed: {0}; the episode has ended (fall_reason 10): fmi2Reset starts a new one")]
    Ode(String),
}

/// Most physics steps one `fmi2DoStep` may take (150 s at the default 1.5 ms).
pub const MAX_PHYSICS_STEPS_PER_CALL: f64 = 1.0e5;
/// Most QuickStep iterations (physics steps x `physics.iterations`) one `fmi2DoStep` may
/// take: 100 000 physics steps at the default 20 iterations (5.9 s measured here, machine
/// shared).
pub const MAX_SOLVER_ITERATIONS_PER_CALL: f64 = 2.0e6;
/// Most camera frames one `fmi2DoStep` may render (40 s at the default 50 Hz).
pub const MAX_CAMERA_FRAMES_PER_CALL: f64 = 2000.0;

impl PlantParams {
    /// Whether one `fmi2DoStep` of `h` seconds stays within the bounds of work per call
    /// ([`MAX_PHYSICS_STEPS_PER_CALL`], [`MAX_SOLVER_ITERATIONS_PER_CALL`],
    /// [`MAX_CAMERA_FRAMES_PER_CALL`]).
    pub fn check_step(&self, h: f64) -> Result<(), ParamsError> {
        let steps = (h / self.dt).round();
        let frames = if self.camera_on {
            (h * self.camera_rate_hz).ceil()
        } else {
            0.0
        };
        if steps <= MAX_PHYSICS_STEPS_PER_CALL
            && steps * f64::from(self.iterations) <= MAX_SOLVER_ITERATIONS_PER_CALL
            && frames <= MAX_CAMERA_FRAMES_PER_CALL
        {
            return Ok(());
        }
        Err(ParamsError::StepTooLong {
            h,
            steps,
            dt: self.dt,
            iterations: self.iterations,
            frames,
        })
    }

    /// The world.
    pub fn terrain(&self) -> Result<TerrainSpec, ParamsError> {
        let [angle, run_up, length, finish] = self.slope;
        let [h_max, hm_length, width, x_start, flat_until, hm_finish] = self.heightmap;
        match self.terrain_kind {
            0 => Ok(TerrainSpec::Flat),
            1 => Ok(TerrainSpec::Slope {
                angle,
                run_up,
                length,
                finish,
            }),
            2 => Ok(TerrainSpec::Heightmap {
                h_max,
                seed: join_seed(self.heightmap_seed),
                length: hm_length,
                width,
                x_start,
                flat_until,
                finish: (hm_finish != 0.0).then_some(hm_finish),
            }),
            k => Err(ParamsError::TerrainKind(k)),
        }
    }

    /// The simulation settings.
    pub fn plant_config(&self) -> PlantConfig {
        let [start_x, start_y, start_yaw, start_height] = self.start;
        let camera = self.camera_on.then(|| CameraSpec {
            rate_hz: self.camera_rate_hz,
            parts: self.camera_parts.max(0) as u32,
            flow_noise_std: self.flow_noise,
            ..CameraSpec::default()
        });
        PlantConfig {
            dt: self.dt,
            iterations: self.iterations.max(0) as u32,
            seed: join_seed(self.seed),
            gyro_noise: self.gyro_noise,
            start_x,
            start_y,
            start_yaw,
            start_height,
            camera,
            ..PlantConfig::default()
        }
    }

    /// Sets the world's parameters from `terrain` (the inverse of [`Self::terrain`]).
    fn set_terrain(&mut self, terrain: &TerrainSpec) {
        match *terrain {
            TerrainSpec::Flat => self.terrain_kind = 0,
            TerrainSpec::Slope {
                angle,
                run_up,
                length,
                finish,
            } => {
                self.terrain_kind = 1;
                self.slope = [angle, run_up, length, finish];
            }
            TerrainSpec::Heightmap {
                h_max,
                seed,
                length,
                width,
                x_start,
                flat_until,
                finish,
            } => {
                self.terrain_kind = 2;
                self.heightmap = [
                    h_max,
                    length,
                    width,
                    x_start,
                    flat_until,
                    finish.unwrap_or(0.0),
                ];
                self.heightmap_seed = split_seed(seed);
            }
        }
    }

    /// The parameters of an episode on `terrain` with settings `cfg` of the default robot:
    /// the inverse of [`Self::terrain`] and [`Self::plant_config`]. Settings the FMU has no
    /// parameter for must keep physics-ode's defaults.
    pub fn from_plant(terrain: &TerrainSpec, cfg: &PlantConfig) -> Result<Self, ParamsError> {
        let mut p = PlantParams::default();
        p.set_terrain(terrain);
        p.start = [cfg.start_x, cfg.start_y, cfg.start_yaw, cfg.start_height];
        p.dt = cfg.dt;
        p.iterations =
            i32::try_from(cfg.iterations).map_err(|_| ParamsError::NotAParameter("iterations"))?;
        p.seed = split_seed(cfg.seed);
        p.gyro_noise = cfg.gyro_noise;
        p.camera_on = cfg.camera.is_some();
        if let Some(cam) = &cfg.camera {
            p.camera_rate_hz = cam.rate_hz;
            p.camera_parts =
                i32::try_from(cam.parts).map_err(|_| ParamsError::NotAParameter("camera.parts"))?;
            p.flow_noise = cam.flow_noise_std;
        }
        // Everything else must be what the FMU simulates.
        let back = p.plant_config();
        let same_camera = match (&back.camera, &cfg.camera) {
            (Some(a), Some(b)) => a == b,
            (None, None) => true,
            _ => false,
        };
        if !same_camera {
            return Err(ParamsError::NotAParameter(
                "camera (a field other than rate_hz, parts, flow_noise_std)",
            ));
        }
        if back != *cfg {
            return Err(ParamsError::NotAParameter(
                "a PlantConfig field other than dt, iterations, seed, gyro_noise, start_*, camera",
            ));
        }
        Ok(p)
    }
}

/// Episode status codes of the `status` output.
pub const STATUS_CODES: [&str; 3] = ["running", "fallen", "finished"];

/// Fall reasons of the `fall_reason` output, by code (0: not fallen).
pub const FALL_REASONS: [&str; 11] = [
    "none",
    "trunk touched the ground",
    "tilted past the fall angle",
    "non-finite joint target",
    "non-finite body state",
    "a body exploded",
    "fell through the ground",
    "camera below the terrain",
    "camera failed",
    "left the terrain's ground",
    "ODE reported a problem (fmi2DoStep failed, naming it)",
];

/// The `fall_reason` output of a fall (`FALL_REASONS` names each code).
pub fn fall_code(reason: &FallReason) -> i32 {
    match reason {
        FallReason::TrunkContact => 1,
        FallReason::Tilt(_) => 2,
        FallReason::NonFiniteTarget(_) => 3,
        FallReason::NonFiniteState => 4,
        FallReason::Exploded(_) => 5,
        FallReason::FellThroughGround => 6,
        FallReason::CameraBelowTerrain { .. } => 7,
        FallReason::Camera(_) => 8,
        FallReason::LeftTerrain { .. } => 9,
        FallReason::Ode(_) => 10,
    }
}

/// The fall a master reads back from the `fall_reason` output: [`fall_code`]'s inverse, with
/// the figures the code does not carry (an angle, a position) unknown (NaN) and the message of
/// a camera or ODE failure in the FMU's log instead.
pub fn fall_reason_of(code: i32) -> FallReason {
    let unknown = f64::NAN;
    match code {
        1 => FallReason::TrunkContact,
        2 => FallReason::Tilt(unknown),
        3 => FallReason::NonFiniteTarget(0),
        5 => FallReason::Exploded(unknown),
        6 => FallReason::FellThroughGround,
        7 => FallReason::CameraBelowTerrain {
            camera_z: unknown,
            ground_z: unknown,
        },
        8 => FallReason::Camera("reported by the plant FMU (see its log)".into()),
        9 => FallReason::LeftTerrain {
            x: unknown,
            y: unknown,
        },
        10 => FallReason::Ode("reported by the plant FMU (see its log)".into()),
        _ => FallReason::NonFiniteState,
    }
}

/// What the plant's sensors report, as the FMU's outputs.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Outputs {
    /// Gyro (rad/s, trunk frame, with noise).
    pub gyro: [f64; 3],
    /// Optical flow of the camera's latest frame, part-major (x, y); zeros without a camera.
    pub flow: [f64; FLOW_VALUES],
    /// Trunk centre (m, world).
    pub position: [f64; 3],
    /// Roll, pitch, yaw (rad).
    pub rpy: [f64; 3],
    /// Trunk velocity (m/s, world).
    pub velocity: [f64; 3],
    /// Measured joints in the targets' convention (hip rad, knee flexion u, abduction rad).
    pub joints: [f64; 12],
    /// Foot contacts LF, RF, LH, RH.
    pub contacts: [bool; 4],
    /// Vertical ground reaction per foot (N).
    pub foot_forces: [f64; 4],
    /// Forward distance since the start (m).
    pub distance: f64,
    /// Simulated time of the physics (s): physics steps x dt; it stops when the episode ends.
    pub physics_time: f64,
    /// Index into [`STATUS_CODES`].
    pub status: i32,
    /// Index into [`FALL_REASONS`].
    pub fall_reason: i32,
}

impl Outputs {
    fn is_finite(&self) -> bool {
        [
            &self.gyro[..],
            &self.flow,
            &self.position,
            &self.rpy,
            &self.velocity,
            &self.foot_forces,
            &[self.distance],
        ]
        .iter()
        .all(|a| a.iter().all(|x| x.is_finite()))
    }
}

/// How an engine builds the plant of an episode (see [`crate::model::Engine::build`]).
pub type BuildPlant =
    fn(&RobotSpec, &TerrainSpec, &PlantConfig) -> Result<Box<dyn SimPlant>, ParamsError>;

/// One episode: the plant built from the parameters, and its latest outputs.
pub struct Episode {
    plant: Box<dyn SimPlant>,
    outputs: Outputs,
}

impl Episode {
    /// Builds the robot standing at its start on the parameters' world in ODE and takes the
    /// observation at t = 0.
    pub fn new(params: &PlantParams) -> Result<Episode, ParamsError> {
        Self::with_engine(params, |spec, terrain, cfg| {
            Ok(Box::new(Plant::new(spec, terrain, cfg)?))
        })
    }

    /// As [`Self::new`], the plant built by `build` (another engine's).
    pub fn with_engine(params: &PlantParams, build: BuildPlant) -> Result<Episode, ParamsError> {
        let plant = build(
            &RobotSpec::default(),
            &params.terrain()?,
            &params.plant_config(),
        )?;
        let mut episode = Episode {
            plant,
            outputs: Outputs::default(),
        };
        episode.observe();
        Ok(episode)
    }

    /// The latest outputs.
    pub fn outputs(&self) -> &Outputs {
        &self.outputs
    }

    /// The episode has ended (fallen or finished).
    pub fn ended(&self) -> bool {
        *self.plant.status() != Status::Running
    }

    /// Holds `targets` for `h` seconds of physics steps (none once the episode has ended), then
    /// observes. Steps on any thread (ODE's per-thread data are made on first use). A problem
    /// libode reported during these steps ends the episode and is the error.
    pub fn step(&mut self, targets: &[f64; 12], h: f64) -> Result<(), ParamsError> {
        self.plant.set_targets((*targets).into());
        self.plant.advance(h);
        self.observe();
        match self.plant.status() {
            Status::Fallen(FallReason::Ode(message)) => Err(ParamsError::Ode(message.clone())),
            _ => Ok(()),
        }
    }

    /// Reads the sensors (fresh gyro noise). A blown-up simulation ends the episode as fallen;
    /// its non-finite state never reaches the outputs, which keep the last finite values.
    fn observe(&mut self) {
        let o = self.plant.observe();
        let mut flow = [0.0; FLOW_VALUES];
        if let Some(f) = self.plant.flow() {
            flow[..f.len()].copy_from_slice(f);
        }
        let (status, fall_reason) = match &o.status {
            Status::Running => (0, 0),
            Status::Fallen(r) => (1, fall_code(r)),
            Status::Finished => (2, 0),
        };
        let next = Outputs {
            gyro: o.gyro.into(),
            flow,
            position: o.position.into(),
            rpy: o.rpy.into(),
            velocity: o.velocity.into(),
            joints: o.joints.into(),
            contacts: o.contacts,
            foot_forces: o.foot_forces,
            distance: self.plant.distance(),
            physics_time: o.time,
            status,
            fall_reason,
        };
        if next.is_finite() {
            self.outputs = next;
        } else {
            self.outputs.status = 1;
            self.outputs.fall_reason = fall_code(&FallReason::NonFiniteState);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parameters_round_trip_the_plants_settings_and_refuse_the_others() {
        let camera = CameraSpec {
            rate_hz: 25.0,
            flow_noise_std: 0.3,
            ..CameraSpec::default()
        };
        let cfg = PlantConfig {
            dt: 0.001,
            iterations: 30,
            seed: 0xDEAD_BEEF_0123_4567,
            gyro_noise: 0.02,
            start_x: -0.04,
            start_yaw: 0.1,
            camera: Some(camera),
            ..PlantConfig::default()
        };
        for terrain in [
            TerrainSpec::Flat,
            TerrainSpec::slope_test(0.3),
            TerrainSpec::heightmap(0.06, u64::MAX - 7),
        ] {
            let p = PlantParams::from_plant(&terrain, &cfg).unwrap();
            assert_eq!(p.terrain().unwrap(), terrain);
            assert_eq!(p.plant_config(), cfg);
        }
        let other = PlantConfig {
            fall_tilt: 0.5,
            ..cfg.clone()
        };
        assert!(matches!(
            PlantParams::from_plant(&TerrainSpec::Flat, &other),
            Err(ParamsError::NotAParameter(_))
        ));
        let wide = PlantConfig {
            camera: Some(CameraSpec {
                width: 80,
                ..CameraSpec::default()
            }),
            ..cfg
        };
        assert!(PlantParams::from_plant(&TerrainSpec::Flat, &wide).is_err());
    }

    #[test]
    fn an_unknown_terrain_code_is_named() {
        let p = PlantParams {
            terrain_kind: 7,
            ..PlantParams::default()
        };
        let e = p.terrain().unwrap_err().to_string();
        assert!(e.contains("terrain.kind = 7"), "{e}");
    }

    #[test]
    fn every_fall_code_reads_back_as_its_kind_of_fall() {
        for code in 1..FALL_REASONS.len() as i32 {
            assert_eq!(
                fall_code(&fall_reason_of(code)),
                code,
                "{}",
                FALL_REASONS[code as usize]
            );
        }
    }

    #[test]
    fn a_fall_read_back_is_named_without_the_figures_it_lacks() {
        for code in 1..FALL_REASONS.len() as i32 {
            let text = fall_reason_of(code).to_string();
            assert!(!text.contains("NaN"), "code {code}: {text}");
        }
        assert_eq!(
            fall_reason_of(2).to_string(),
            "trunk tilted past the fall angle from the terrain normal"
        );
    }
}
