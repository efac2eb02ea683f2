//! Physical behaviour of the plant: free fall, weight through the contacts, fall detection,
//! determinism (fresh plants, parallel threads).

mod common;

use common::*;
use physics_ode::geometry::Vector;
use physics_ode::{
    plant::GRAVITY, FallReason, Joints, Plant, PlantConfig, RobotSpec, Status, TerrainSpec,
};

#[test]
fn free_fall_follows_g_t2_over_2() {
    let cfg = PlantConfig {
        start_height: 2.0,
        ..PlantConfig::default()
    };
    let mut p = plant(&TerrainSpec::Flat, &cfg);
    // The whole robot's centre of mass: the servos and the knee springs exert internal forces
    // only, so it falls exactly as a point mass (the trunk alone is nudged by the legs).
    let z0 = p.center_of_mass().0[2];
    let n = 300;
    for _ in 0..n {
        p.step();
    }
    let o = p.observe();
    let t = o.time;
    let (com, vel) = p.center_of_mass();
    let drop = z0 - com[2];
    // ODE integrates velocity first, then position: after n steps the drop is g dt^2 n(n+1)/2,
    // which differs from the continuous g t^2 / 2 by g dt t / 2.
    let dt = cfg.dt;
    let discrete = GRAVITY * dt * dt * (n * (n + 1)) as f64 / 2.0;
    assert!(
        (drop - discrete).abs() < 1e-9,
        "drop {drop}, expected {discrete}"
    );
    assert!((drop - 0.5 * GRAVITY * t * t).abs() <= GRAVITY * dt * t / 2.0 + 1e-9);
    assert!((vel[2] + GRAVITY * t).abs() < 1e-9, "vz {}", vel[2]);
    assert!(vel[0].abs() < 1e-9 && vel[1].abs() < 1e-9);
    assert!(o.contacts.iter().all(|c| !c));
}

#[test]
fn resting_weight_goes_through_the_feet() {
    let mut p = plant(&TerrainSpec::Flat, &PlantConfig::default());
    p.set_targets(Joints::default());
    p.advance(3.0);
    let (mut sum, mut k) = (0.0, 0);
    for _ in 0..200 {
        p.step();
        sum += p.observe().foot_forces.iter().sum::<f64>();
        k += 1;
    }
    let mean = sum / k as f64;
    let weight = 5.1 * GRAVITY;
    assert!((p.total_mass() - 5.1).abs() < 1e-9);
    assert!(
        (mean - weight).abs() < 0.01 * weight,
        "ground reaction {mean} N vs weight {weight} N"
    );
    let o = p.observe();
    assert!(
        o.contacts.iter().all(|&c| c),
        "all four feet on the ground: {:?} {:?}",
        o.contacts,
        o.foot_forces
    );
    assert_eq!(o.status, Status::Running);
    // Standing still (QuickStep at 20 iterations leaves a slow creep of a few mm/s: stated in
    // the README).
    assert!(
        o.velocity.iter().all(|v| v.abs() < 0.05),
        "at rest: {:?}",
        o.velocity
    );
    assert!(
        o.position[0].abs() < 0.05,
        "stayed in place: x = {}",
        o.position[0]
    );
    // the loops stretch a little under load (soft constraints): ~1.5 deg, i.e. < 1 mm at the rod
    assert!(
        p.max_pantograph_error() < 0.05,
        "pantograph loops closed: {}",
        p.max_pantograph_error()
    );
}

#[test]
fn nan_target_ends_the_episode_as_fallen() {
    let mut p = plant(&TerrainSpec::Flat, &PlantConfig::default());
    p.advance(0.1);
    let mut t = [0.0; 12];
    t[4] = f64::NAN;
    p.set_targets(Joints(t));
    p.advance(0.1);
    assert_eq!(*p.status(), Status::Fallen(FallReason::NonFiniteTarget(4)));
    let o = p.observe();
    assert!(o.position.iter().all(|x| x.is_finite()));
}

#[test]
fn exploding_body_ends_the_episode_as_fallen() {
    let mut p = plant(&TerrainSpec::Flat, &PlantConfig::default());
    p.set_trunk_velocity(Vector::new(1.0e3, 0.0, 0.0));
    p.step();
    assert!(
        matches!(p.status(), Status::Fallen(FallReason::Exploded(_))),
        "{:?}",
        p.status()
    );
}

#[test]
fn lying_on_its_back_is_a_fall() {
    let cfg = PlantConfig {
        start_yaw: 0.0,
        start_height: 0.3,
        ..PlantConfig::default()
    };
    let mut p = plant(&TerrainSpec::Flat, &cfg);
    // Legs fully protracted and abducted make it topple from the drop; whatever happens,
    // a fall must be reported within 3 s or the robot must still be upright.
    p.set_targets(Joints([
        0.9, 1.0, 0.25, 0.9, 1.0, 0.25, -0.9, 1.0, 0.25, -0.9, 1.0, 0.25,
    ]));
    p.advance(3.0);
    let o = p.observe();
    let r = p.trunk_pose().rotation;
    let upright = r[(2, 2)] > 0.54; // cos(57 deg)
    assert!(
        upright || matches!(o.status, Status::Fallen(_)),
        "tilted without a fall: {:?}",
        o.status
    );
}

/// A hand-written trot (no controller): enough to exercise contacts and motors.
fn sine_targets(t: f64) -> [f64; 12] {
    let mut q = [0.0; 12];
    for leg in 0..4 {
        let ph = if leg == 0 || leg == 3 {
            0.0
        } else {
            std::f64::consts::PI
        };
        let w = std::f64::consts::TAU * 2.5 * t + ph;
        q[3 * leg] = 0.26 * w.cos();
        q[3 * leg + 1] = (0.5 * (w - 1.0).sin()).max(0.0);
        q[3 * leg + 2] = 0.05 * w.sin();
    }
    q
}

/// Appends the bits of an observation's pose, rates and joints (what determinism compares).
fn push_bits(bits: &mut Vec<u64>, o: &physics_ode::Observation) {
    bits.extend(
        o.position
            .iter()
            .chain(&o.rpy)
            .chain(&o.gyro)
            .chain(&o.joints)
            .map(|x| x.to_bits()),
    );
}

fn trajectory(terrain: &TerrainSpec, seed: u64) -> Vec<u64> {
    let cfg = PlantConfig {
        seed,
        gyro_noise: 0.02,
        ..PlantConfig::default()
    };
    let mut p = plant(terrain, &cfg);
    let mut bits = Vec::new();
    for k in 0..300 {
        let o = p.observe();
        push_bits(&mut bits, &o);
        p.set_targets(sine_targets(k as f64 * 0.006).into());
        p.advance(0.006);
    }
    bits
}

#[test]
fn fresh_plants_are_bit_identical_also_in_parallel_threads() {
    let world = TerrainSpec::heightmap(0.05, 4);
    let reference = trajectory(&world, 9);
    assert_eq!(reference, trajectory(&world, 9), "same thread, fresh plant");
    let handles: Vec<_> = (0..3)
        .map(|_| {
            let w = world.clone();
            std::thread::spawn(move || trajectory(&w, 9))
        })
        .collect();
    for h in handles {
        assert_eq!(reference, h.join().unwrap(), "parallel thread");
    }
    assert_ne!(
        reference,
        trajectory(&world, 10),
        "the seed matters (gyro noise, row shuffle)"
    );
}

#[test]
fn interleaved_plants_on_one_thread_do_not_disturb_each_other() {
    let world = TerrainSpec::heightmap(0.05, 4);
    let reference = trajectory(&world, 5);
    let cfg = PlantConfig {
        seed: 5,
        gyro_noise: 0.02,
        ..PlantConfig::default()
    };
    let mut a = plant(&world, &cfg);
    let mut b = plant(
        &world,
        &PlantConfig {
            seed: 77,
            ..cfg.clone()
        },
    );
    let mut bits = Vec::new();
    for k in 0..300 {
        let o = a.observe();
        push_bits(&mut bits, &o);
        a.set_targets(sine_targets(k as f64 * 0.006).into());
        b.set_targets(sine_targets(k as f64 * 0.004).into());
        a.advance(0.006);
        b.advance(0.006);
    }
    assert_eq!(reference, bits);
}

#[test]
fn bad_config_is_named() {
    let e = Plant::new(
        &RobotSpec::default(),
        &TerrainSpec::Flat,
        &PlantConfig {
            dt: -1.0,
            ..PlantConfig::default()
        },
    )
    .err()
    .unwrap();
    assert!(e.to_string().contains("dt"), "{e}");
    let e = Plant::new(
        &RobotSpec {
            foot_radius: 0.0,
            ..RobotSpec::default()
        },
        &TerrainSpec::Flat,
        &PlantConfig::default(),
    )
    .err()
    .unwrap();
    assert!(e.to_string().contains("foot_radius"), "{e}");
}
