//! The `orchestrate` binary as a user runs it.

use std::process::Command;

fn orchestrate(args: &[&str], cwd: &std::path::Path) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_orchestrate"))
        .args(args)
        .current_dir(cwd)
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn tempdir(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("orchestrate-cli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn config_prints_a_preset_that_reads_back() {
    let dir = tempdir("config");
    let (code, out, err) = orchestrate(
        &["config", "--experiment", "heightmap", "--sensor", "both"],
        &dir,
    );
    assert_eq!(code, 0, "{err}");
    let path = dir.join("c.toml");
    std::fs::write(&path, &out).unwrap();
    let cfg = orchestrator::config::RunConfig::from_resolved_file(&path).unwrap();
    assert_eq!(cfg.worlds.len(), 3);
    assert_eq!(cfg.inputs(), 11);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_input_gets_a_clear_error() {
    let dir = tempdir("errors");
    std::fs::write(dir.join("bad.toml"), "[pso]\nparticles = 0\n").unwrap();
    let (code, _, err) = orchestrate(&["--pso", "--config", "bad.toml"], &dir);
    assert_eq!(code, 1);
    assert!(err.contains("`pso.particles` is 0"), "{err}");
    let (code, _, err) = orchestrate(&["--pso", "--resume", "nowhere"], &dir);
    assert_eq!(code, 1);
    assert!(err.contains("not a run directory"), "{err}");
    let (code, _, err) = orchestrate(&["--pso", "--resume", "nowhere", "--seed", "3"], &dir);
    assert_eq!(code, 1);
    assert!(
        err.contains("--seed cannot be changed when resuming"),
        "{err}"
    );
    let (code, _, err) = orchestrate(&[], &dir);
    assert_eq!(code, 1);
    assert!(err.contains("nothing to do"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn an_unwired_build_says_so_and_leaves_nothing_behind() {
    let dir = tempdir("unwired");
    let (code, _, err) = orchestrate(&["--pso", "--experiment", "flat", "--particles", "4"], &dir);
    assert_eq!(code, 1);
    assert!(err.contains("not wired"), "{err}");
    assert!(!dir.join("runs").exists());
    let _ = std::fs::remove_dir_all(&dir);
}
