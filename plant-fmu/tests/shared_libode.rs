//! libode shared by three copies of physics-ode in one process: this test's own (the in-process
//! plant) and two extractions of the packaged plant FMU (`make fmu`), loaded through the `fmi`
//! importer the orchestrator uses. Stepped in parallel threads on height maps (trimesh
//! collisions, whose cache is process-wide in libode), each episode must equal its serial run
//! bit for bit, 20 times in a row.

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi_export::{Causality, Model, Value};
use oncilla_plant::model::parameter_values;
use oncilla_plant::plant_api::{Episode, PlantParams};
use oncilla_plant::PlantModel;
use std::path::Path;
use std::sync::Barrier;

const H: f64 = 0.006;
const STEPS: usize = 150;

/// A height-map episode with seed `seed`.
fn params(seed: i32) -> PlantParams {
    PlantParams {
        terrain_kind: 2,
        heightmap_seed: [seed, 0],
        seed: [seed, 0],
        ..PlantParams::default()
    }
}

/// A trotting open-loop gait: the same targets for every copy.
fn targets(k: usize) -> [f64; 12] {
    let t = k as f64 * H;
    let mut q = [0.0; 12];
    for leg in 0..4 {
        let phase = if leg == 0 || leg == 3 { 0.0 } else { 0.5 };
        let s = (std::f64::consts::TAU * (2.0 * t + phase)).sin();
        q[3 * leg] = 0.3 * s;
        q[3 * leg + 1] = 0.3 + 0.25 * s.max(0.0);
    }
    q
}

/// An episode's trunk pose after every step, as bits.
type Trace = Vec<[u64; 3]>;

fn in_process(p: &PlantParams) -> Trace {
    let mut e = Episode::new(p).unwrap();
    (0..STEPS)
        .map(|k| {
            e.step(&targets(k), H).unwrap();
            e.outputs().position.map(f64::to_bits)
        })
        .collect()
}

/// The value reference of `name` (row positions of the plant's table).
fn vr(name: &str) -> u32 {
    PlantModel::reference()
        .variables()
        .iter()
        .position(|v| v.name == name)
        .unwrap_or_else(|| panic!("no variable {name}")) as u32
}

fn through_fmu(import: &Fmi2Import, name: &str, p: &PlantParams) -> Trace {
    let mut inst = import.instantiate_cs(name, false, false).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    for (n, value) in parameter_values(p) {
        match value {
            Value::Real(x) => inst.set_real(&[vr(&n)], &[x]).map(drop),
            Value::Integer(i) => inst.set_integer(&[vr(&n)], &[i]).map(drop),
            Value::Boolean(b) => inst.set_boolean(&[vr(&n)], &[i32::from(b)]).map(drop),
        }
        .unwrap();
    }
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    let table = PlantModel::reference().variables();
    let target_refs: Vec<u32> = (0..table.len() as u32)
        .filter(|&k| table[k as usize].causality == Causality::Input)
        .collect();
    let pose = [vr("trunk.x"), vr("trunk.y"), vr("trunk.z")];
    (0..STEPS)
        .map(|k| {
            inst.set_real(&target_refs, &targets(k)).unwrap();
            inst.do_step(k as f64 * H, H, true).unwrap();
            let mut xyz = [0.0; 3];
            inst.get_real(&pose, &mut xyz).unwrap();
            xyz.map(f64::to_bits)
        })
        .collect()
}

#[test]
fn two_fmu_extractions_and_the_in_process_plant_in_parallel_equal_their_serial_runs() {
    let fmu = Path::new(env!("CARGO_MANIFEST_DIR")).join("../target/fmu/OncillaPlant.fmu");
    assert!(
        fmu.exists(),
        "{} is missing: build it with `make fmu`",
        fmu.display()
    );
    // The in-process copy initialises ODE first, as in the orchestrator with `--plant fmu`.
    let serial_own = in_process(&params(1));
    let a: Fmi2Import = fmi::import::from_path(&fmu).unwrap();
    let b: Fmi2Import = fmi::import::from_path(&fmu).unwrap();
    let serial_a = through_fmu(&a, "a", &params(2));
    let serial_b = through_fmu(&b, "b", &params(3));
    assert_ne!(
        serial_a, serial_b,
        "the episodes must differ to mean anything"
    );
    // The FMU runs the in-process plant's simulation bit for bit.
    assert_eq!(through_fmu(&a, "a", &params(1)), serial_own);
    for round in 0..20 {
        let start = Barrier::new(3);
        let (own, fa, fb) = std::thread::scope(|s| {
            let own = s.spawn(|| {
                start.wait();
                in_process(&params(1))
            });
            let fa = s.spawn(|| {
                start.wait();
                through_fmu(&a, "a", &params(2))
            });
            let fb = s.spawn(|| {
                start.wait();
                through_fmu(&b, "b", &params(3))
            });
            (own.join(), fa.join(), fb.join())
        });
        assert!(
            own.unwrap() == serial_own,
            "round {round}: in-process plant differs"
        );
        assert!(
            fa.unwrap() == serial_a,
            "round {round}: extraction A differs"
        );
        assert!(
            fb.unwrap() == serial_b,
            "round {round}: extraction B differs"
        );
    }
}
