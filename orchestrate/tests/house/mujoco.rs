//! `--plant mujoco`: evaluate and generalize in the MuJoCo plant (feature `mujoco`), and the same
//! episodes through OncillaMujoco.fmu as the plant FMU; without the feature `--plant mujoco` is
//! refused with how to build it.

use crate::support::{assert_mentions, orchestrate, TempDir};

fn open_loop_file(tmp: &TempDir) {
    let open = serde_json::to_string(&controller::ControllerConfig::paper_open_loop()).unwrap();
    tmp.write("open.json", open);
}

#[cfg(feature = "mujoco")]
#[test]
fn evaluate_and_generalize_run_in_mujoco() {
    let tmp = TempDir::new("cli-mujoco");
    let dir = tmp.path();
    open_loop_file(&tmp);
    tmp.write("short.toml", "[episode]\nduration_s = 4.0\n");
    let evaluate = |plant: &str| {
        let (code, out, err) = orchestrate(
            &format!("evaluate open.json --world flat --json --config short.toml --controller native --plant {plant}"),
            dir,
        );
        assert_eq!(code, 0, "{err}");
        serde_json::from_str::<experiments::WorldResult>(&out).unwrap()
    };
    let (mj, ode) = (evaluate("mujoco"), evaluate("native"));
    // 4 s of the open loop standing in both engines, MuJoCo's distance within x1.5 of ODE's
    // and not ODE's episode
    assert!(!mj.fallen && !ode.fallen, "{mj:?} {ode:?}");
    let ratio = mj.score.rho / ode.score.rho;
    assert!(
        (1.0 / 1.5..1.5).contains(&ratio) && ratio != 1.0,
        "{mj:?} {ode:?}"
    );

    let (code, out, err) = orchestrate(
        "generalize open.json --worlds 2 --config short.toml --out gen --controller native --plant mujoco",
        dir,
    );
    assert_eq!(code, 0, "{err}");
    assert_mentions(&out, &["success at 5 m:", "gen"]);
    assert!(err.contains("MuJoCo plant"), "{err}");
    let csv = std::fs::read_to_string(dir.join("gen/generalization.csv")).unwrap();
    assert_eq!(csv.lines().count(), 3, "{csv}");

    // height maps too (as MuJoCo height fields)
    let (code, out, err) = orchestrate(
        "evaluate open.json --world heightmap:0.02:1 --controller native --plant mujoco",
        dir,
    );
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("distance"), "{out}");
    let (code, _, err) = orchestrate(
        "evaluate open.json --world flat --controller native --plant mujoco --plant-fmu x.fmu",
        dir,
    );
    assert_eq!(code, 1);
    assert_mentions(&err, &["--plant-fmu"]);
}

#[cfg(not(feature = "mujoco"))]
#[test]
fn plant_mujoco_needs_the_feature() {
    let tmp = TempDir::new("cli-mujoco");
    open_loop_file(&tmp);
    let (code, _, err) = orchestrate(
        "evaluate open.json --world flat --controller native --plant mujoco",
        tmp.path(),
    );
    assert_eq!(code, 1);
    assert_mentions(&err, &["--features mujoco", "make venv"]);
}
