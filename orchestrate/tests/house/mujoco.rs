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

/// A run trained in MuJoCo names its engine in the checkpoint: resumed in ODE it is refused
/// (the run directory does not record the plant, so a forgotten `--plant mujoco` would
/// otherwise go on in another engine), resumed in MuJoCo it goes on.
#[cfg(feature = "mujoco")]
#[test]
fn a_mujoco_run_resumes_in_mujoco_only() {
    use crate::support::{small_slope_config, train_in, train_on};
    use experiments::rundir::RunDir;
    use experiments::training::Start;
    let tmp = TempDir::new("mujoco-resume");
    let dir = tmp.join("run");
    let mujoco = cosim::CosimBackend::native().with_mujoco_plant();
    let mut cfg = small_slope_config(2, (2, 2), 1, 3, 0.6);
    cfg.validation.worlds = 0;
    let stopped = train_in(&mujoco, &cfg, &dir, Start::Fresh, true);
    assert_eq!(
        stopped.status,
        optim::RunStatus::Stopped { next_iteration: 1 }
    );
    let (rd, resumed) = RunDir::open_for_resume(&dir).unwrap();
    let err = train_on(
        &cosim::CosimBackend::native(),
        &resumed,
        &rd,
        Start::Resume,
        false,
    )
    .unwrap_err();
    assert_mentions(&format!("{err:#}"), &["different run", "in MuJoCo"]);
    // The directory is locked while `rd` holds it.
    drop(rd);
    let done = train_in(&mujoco, &resumed, &dir, Start::Resume, false);
    assert_eq!(done.status, optim::RunStatus::Finished);
}
