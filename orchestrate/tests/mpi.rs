//! The `orchestrate` binary across MPI ranks (`mpirun --oversubscribe`, cargo feature `mpi`):
//! the same answers for threads only and 1, 2 or 3 ranks, stops and deaths that lose nothing,
//! and ranks started differently refused at start-up.
//!
//! Runs as root need Open MPI's consent (`OMPI_ALLOW_RUN_AS_ROOT=1`,
//! `OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1`, which `make test` sets); without it mpirun says so and
//! these tests fail with its message.

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};
use std::time::{Duration, Instant};

mod support;

use support::{assert_mentions, orchestrate_args, TempDir};

const BIN: &str = env!("CARGO_BIN_EXE_orchestrate");

/// Short episodes and a small validation, so that a run takes seconds.
const SHORT: &str = "[episode]\nduration_s = 2.0\n[validation]\nworlds = 3\ncandidates = 2\n[ars]\ndirections = 2\ntop = 1\n[sep_cma]\npopulation = 4\n";

/// A small noise-resistant slope run of the native controller (real plant, uneven episodes).
fn train_args(out: &str, iterations: usize) -> Vec<String> {
    let it = iterations.to_string();
    [
        "--pso",
        "--experiment",
        "slope",
        "--particles",
        "5",
        "--iterations",
        &it,
        "--seed",
        "7",
        "--controller",
        "native",
        "--config",
        "short.toml",
        "--out",
        out,
    ]
    .iter()
    .map(|s| s.to_string())
    .collect()
}

fn with_workers(mut args: Vec<String>, workers: usize) -> Vec<String> {
    args.extend(["--workers".to_string(), workers.to_string()]);
    args
}

fn mpirun_command(ranks: usize, args: &[String], cwd: &Path) -> Command {
    let mut c = Command::new("mpirun");
    c.args(["-n", &ranks.to_string(), "--oversubscribe", BIN])
        .args(args)
        .current_dir(cwd);
    c
}

fn text(out: &Output) -> (i32, String, String) {
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// Runs `orchestrate ARGS` on `ranks` ranks: (exit code, stdout, stderr).
fn mpirun(ranks: usize, args: &[String], cwd: &Path) -> (i32, String, String) {
    text(
        &mpirun_command(ranks, args, cwd)
            .output()
            .expect("mpirun is installed (make deps)"),
    )
}

fn setup(name: &str) -> TempDir {
    let dir = TempDir::new(name);
    std::fs::write(dir.join("short.toml"), SHORT).unwrap();
    dir
}

/// The files of a run directory that must be bit-identical between two ways of running it.
const RUN_FILES: [&str; 6] = [
    "checkpoint.json",
    "history.csv",
    "best_params.json",
    "pso_best_params.json",
    "validation.csv",
    "best_history.json",
];

fn assert_same_run(a: &Path, b: &Path) {
    for f in RUN_FILES {
        let (x, y) = (std::fs::read(a.join(f)), std::fs::read(b.join(f)));
        assert!(
            x.as_ref().ok() == y.as_ref().ok() && x.is_ok(),
            "{f} differs between {} and {}",
            a.display(),
            b.display()
        );
    }
}

/// The number of iterations in a run directory's history.
fn iterations_done(dir: &Path) -> usize {
    std::fs::read_to_string(dir.join("history.csv"))
        .map(|t| t.lines().count().saturating_sub(1))
        .unwrap_or(0)
}

/// Waits until the run in `dir` has written its first iteration's checkpoint.
fn wait_for_first_iteration(child: &mut Child, dir: &Path) {
    let started = Instant::now();
    while iterations_done(dir) < 1 {
        assert!(
            child.try_wait().unwrap().is_none(),
            "the run ended before its first iteration"
        );
        assert!(
            started.elapsed() < Duration::from_secs(300),
            "no first iteration in 300 s"
        );
        std::thread::sleep(Duration::from_millis(50));
    }
}

/// mpirun's children (the ranks) and their rank numbers.
fn ranks_of(mpirun: &Child) -> Vec<(u32, usize)> {
    let out = Command::new("pgrep")
        .args(["-P", &mpirun.id().to_string()])
        .output()
        .unwrap();
    String::from_utf8_lossy(&out.stdout)
        .split_whitespace()
        .filter_map(|pid| {
            let environ = std::fs::read(format!("/proc/{pid}/environ")).ok()?;
            let rank = environ
                .split(|&b| b == 0)
                .find_map(|kv| kv.strip_prefix(b"OMPI_COMM_WORLD_RANK="))?;
            Some((
                pid.parse().ok()?,
                std::str::from_utf8(rank).ok()?.parse().ok()?,
            ))
        })
        .collect()
}

fn signal(pid: u32, name: &str) {
    let ok = Command::new("kill")
        .args([&format!("-{name}"), &pid.to_string()])
        .status()
        .unwrap()
        .success();
    assert!(ok, "kill -{name} {pid}");
}

fn spawn_quiet(mut c: Command) -> Child {
    c.stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap()
}

/// The run `run` started on 2 ranks x 1 thread, past its first iteration's checkpoint.
fn running(dir: &TempDir, run: &str) -> Child {
    running_args(dir, run, train_args(run, 4))
}

/// The run `run` of `args` started on 2 ranks x 1 thread, past its first iteration's
/// checkpoint.
fn running_args(dir: &TempDir, run: &str, args: Vec<String>) -> Child {
    let args = with_workers(args, 1);
    let mut job = spawn_quiet(mpirun_command(2, &args, &dir.join("")));
    wait_for_first_iteration(&mut job, &dir.join(run));
    job
}

/// Kills rank 1 of the running `job` and waits for mpirun, which must fail: its stderr.
fn kill_rank_one(job: Child) -> String {
    let (victim, _) = *ranks_of(&job)
        .iter()
        .find(|(_, rank)| *rank == 1)
        .expect("rank 1 is running");
    signal(victim, "KILL");
    let (code, _, err) = text(&job.wait_with_output().unwrap());
    assert_ne!(code, 0, "the run survived its rank 1: {err}");
    err
}

/// `--resume RUN` with `workers` threads (the controller is not part of the run directory).
fn resume_args(run: &str, workers: usize) -> Vec<String> {
    let args = ["--pso", "--resume", run, "--controller", "native"];
    with_workers(args.map(String::from).to_vec(), workers)
}

/// The reference: the uninterrupted run on threads only, in `dir/name`.
fn reference(dir: &TempDir, name: &str, iterations: usize) -> PathBuf {
    reference_of(dir, name, train_args(name, iterations))
}

/// The reference of the run of `args` (which name `dir/name`): uninterrupted, threads only.
fn reference_of(dir: &TempDir, name: &str, args: Vec<String>) -> PathBuf {
    let (code, _, err) = orchestrate_args(with_workers(args, 2), dir.path());
    assert_eq!(code, 0, "{err}");
    dir.join(name)
}

#[test]
fn threads_and_one_two_three_ranks_give_bit_identical_runs() {
    let dir = setup("identical");
    let threads = reference(&dir, "threads", 3);
    for (ranks, workers) in [(1, 2), (2, 1), (3, 1)] {
        let name = format!("ranks{ranks}");
        let (code, out, err) = mpirun(
            ranks,
            &with_workers(train_args(&name, 3), workers),
            &dir.join(""),
        );
        assert_eq!(code, 0, "{ranks} ranks: {err}");
        // The MPI path ran (not threads behind mpirun's back).
        assert!(
            err.contains(&format!(
                "MPI: {ranks} rank(s), {} worker thread(s)",
                ranks * workers
            )),
            "{err}"
        );
        assert!(out.contains("results in"), "{out}");
        assert_same_run(&threads, &dir.join(&name));
    }
}

#[test]
fn stopped_runs_resume_on_other_ranks_with_nothing_lost() {
    let dir = setup("stop");
    let whole = reference(&dir, "whole", 4);
    // SIGTERM to every rank (what SLURM sends), then resume on 3 ranks.
    let job = running(&dir, "term");
    let ranks = ranks_of(&job);
    assert_eq!(ranks.len(), 2, "{ranks:?}");
    for (pid, _) in &ranks {
        signal(*pid, "TERM");
    }
    let (code, out, err) = text(&job.wait_with_output().unwrap());
    assert_eq!(code, 130, "{out}\n{err}");
    assert!(out.contains("stopped after iteration"), "{out}");
    let done = iterations_done(&dir.join("term"));
    assert!((1..4).contains(&done), "{done} iterations before the stop");
    let (code, _, err) = mpirun(3, &resume_args("term", 1), &dir.join(""));
    assert_eq!(code, 0, "{err}");
    assert_same_run(&whole, &dir.join("term"));

    // SIGUSR1 to mpirun (it forwards it to every rank), then resume on threads only.
    let job = running(&dir, "usr1");
    signal(job.id(), "USR1");
    let (code, out, err) = text(&job.wait_with_output().unwrap());
    assert_eq!(code, 130, "{out}\n{err}");
    assert!(iterations_done(&dir.join("usr1")) < 4);
    let (code, _, err) = orchestrate_args(resume_args("usr1", 2), dir.path());
    assert_eq!(code, 0, "{err}");
    assert_same_run(&whole, &dir.join("usr1"));
}

#[test]
fn a_rank_that_dies_is_named_and_the_resumed_run_loses_nothing() {
    let dir = setup("death");
    let whole = reference(&dir, "whole", 4);
    let err = kill_rank_one(running(&dir, "dead"));
    assert_mentions(&err, &["rank 1", "signal 9"]);
    // The last checkpoint is whole: the run continues from it, on one rank.
    let (code, _, err) = mpirun(1, &resume_args("dead", 2), &dir.join(""));
    assert_eq!(code, 0, "{err}");
    assert_same_run(&whole, &dir.join("dead"));
}

/// [`train_args`] trained by `optimizer` (`[ars]` and `[sep_cma]` of [`SHORT`]).
fn optimizer_args(out: &str, iterations: usize, optimizer: &str) -> Vec<String> {
    let mut args = train_args(out, iterations);
    args.extend(["--optimizer".to_string(), optimizer.to_string()]);
    args
}

#[test]
fn ars_and_sep_cma_es_on_ranks_equal_threads_and_a_killed_rank_loses_nothing() {
    let dir = setup("optimizers");
    for optimizer in ["ars", "sep-cma-es"] {
        let whole = reference_of(
            &dir,
            &format!("{optimizer}-threads"),
            optimizer_args(&format!("{optimizer}-threads"), 4, optimizer),
        );
        let ranks = format!("{optimizer}-ranks");
        let args = with_workers(optimizer_args(&ranks, 4, optimizer), 1);
        let (code, _, err) = mpirun(2, &args, &dir.join(""));
        assert_eq!(code, 0, "{optimizer} on 2 ranks: {err}");
        assert!(err.contains("MPI: 2 rank(s)"), "{err}");
        assert_same_run(&whole, &dir.join(&ranks));

        let dead = format!("{optimizer}-dead");
        kill_rank_one(running_args(
            &dir,
            &dead,
            optimizer_args(&dead, 4, optimizer),
        ));
        let (code, _, err) = orchestrate_args(resume_args(&dead, 2), dir.path());
        assert_eq!(code, 0, "{optimizer}: {err}");
        assert_same_run(&whole, &dir.join(&dead));
    }
}

/// A directory with the two working directories `a` and `b` of [`two_programs`].
fn two_dirs(name: &str) -> TempDir {
    let dir = TempDir::new(name);
    for sub in ["a", "b"] {
        std::fs::create_dir_all(dir.join(sub)).unwrap();
        std::fs::write(dir.join(sub).join("short.toml"), SHORT).unwrap();
    }
    dir
}

/// `mpirun -n 1 A : -n 1 B`, A in `dir/a`, B in `dir/b`.
fn two_programs(
    dir: &TempDir,
    a: (&str, &[String]),
    b: (&str, &[String]),
) -> (i32, String, String) {
    let mut c = Command::new("mpirun");
    c.arg("--oversubscribe");
    for (k, (program, args)) in [a, b].into_iter().enumerate() {
        if k > 0 {
            c.arg(":");
        }
        c.args(["-n", "1", "-wdir"])
            .arg(dir.join(if k == 0 { "a" } else { "b" }))
            .arg(program)
            .args(args);
    }
    text(&c.output().unwrap())
}

#[test]
fn ranks_started_differently_are_refused_saying_which() {
    let dir = two_dirs("refuse");
    let args = train_args("run", 2);
    let refused = |(code, _, err): (i32, String, String), what: &str| {
        assert_ne!(code, 0, "{err}");
        assert!(
            err.contains("refusing to start: rank 1") && err.contains(what),
            "{what}: {err}"
        );
        assert!(!dir.join("a/run").exists(), "nothing was created");
    };
    // Another build: the same program with a byte appended (it still runs).
    let other = dir.join("orchestrate-other");
    let mut bytes = std::fs::read(BIN).unwrap();
    bytes.push(0);
    std::fs::write(&other, bytes).unwrap();
    std::fs::set_permissions(&other, std::os::unix::fs::PermissionsExt::from_mode(0o755)).unwrap();
    refused(
        two_programs(&dir, (BIN, &args), (other.to_str().unwrap(), &args)),
        "a different build",
    );
    // Other arguments.
    let mut seed8 = args.clone();
    seed8[8] = "8".into();
    refused(two_programs(&dir, (BIN, &args), (BIN, &seed8)), "--seed 8");
    // The same arguments, but another configuration file behind them.
    std::fs::write(
        dir.join("b/short.toml"),
        format!("{SHORT}[pso]\nchi = 0.7\n"),
    )
    .unwrap();
    refused(two_programs(&dir, (BIN, &args), (BIN, &args)), "short.toml");
    // The native controller on one rank, the FMU on the other.
    let mut fmu = args.clone();
    fmu.truncate(9);
    fmu.extend(["--fmu", "missing.fmu"].map(String::from));
    let (code, _, err) = two_programs(&dir, (BIN, &args), (BIN, &fmu));
    assert_ne!(code, 0);
    assert!(err.contains("missing.fmu"), "{err}");
}

#[test]
fn generalize_and_validate_across_ranks_equal_threads() {
    let dir = setup("generalize");
    let open = serde_json::to_string(&controller::ControllerConfig::paper_open_loop()).unwrap();
    std::fs::write(dir.join("open.json"), open).unwrap();
    let args = |out: &str| {
        [
            "generalize",
            "open.json",
            "--worlds",
            "5",
            "--config",
            "short.toml",
            "--controller",
            "native",
            "--out",
            out,
        ]
        .map(String::from)
        .to_vec()
    };
    let (code, _, err) = orchestrate_args(args("threads"), dir.path());
    assert_eq!(code, 0, "{err}");
    let (code, _, err) = mpirun(3, &args("ranks"), &dir.join(""));
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("MPI: 3 rank(s)"), "{err}");
    for f in ["generalization.json", "generalization.csv"] {
        assert_eq!(
            std::fs::read(dir.join("threads").join(f)).unwrap(),
            std::fs::read(dir.join("ranks").join(f)).unwrap(),
            "{f}"
        );
    }
    let validate = [
        "validate",
        "open.json",
        "--config",
        "short.toml",
        "--controller",
        "native",
    ]
    .map(String::from);
    let (code, threads, err) = orchestrate_args(&validate, dir.path());
    assert_eq!(code, 0, "{err}");
    let (code, ranks, err) = mpirun(2, &validate, &dir.join(""));
    assert_eq!(code, 0, "{err}");
    assert!(threads.contains("validation fitness"), "{threads}");
    assert_eq!(threads, ranks);
}

/// The FMU `make fmu` packages (the workspace's target/).
fn packaged_fmu() -> PathBuf {
    let path =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../target/fmu/CpgFeedbackController.fmu");
    assert!(
        path.is_file(),
        "{} is missing: run make fmu (make test does it first)",
        path.display()
    );
    path
}

#[test]
fn a_rank_with_another_fmu_is_refused() {
    let dir = two_dirs("fmu");
    // The same FMU with one more file inside: it loads, but it is not the same file.
    let packaged = packaged_fmu();
    let mut source = zip::ZipArchive::new(std::fs::File::open(&packaged).unwrap()).unwrap();
    let other = dir.join("b/Other.fmu");
    let mut copy = zip::ZipWriter::new(std::fs::File::create(&other).unwrap());
    for i in 0..source.len() {
        copy.raw_copy_file(source.by_index(i).unwrap()).unwrap();
    }
    copy.start_file(
        "documentation/note.txt",
        zip::write::SimpleFileOptions::default(),
    )
    .unwrap();
    std::io::Write::write_all(&mut copy, b"another build of the FMU").unwrap();
    copy.finish().unwrap();
    let args = |fmu: &Path| {
        let mut a = train_args("run", 2);
        a.truncate(9);
        a.extend(["--fmu".to_string(), fmu.display().to_string()]);
        a
    };
    let (code, _, err) = two_programs(&dir, (BIN, &args(&packaged)), (BIN, &args(&other)));
    assert_ne!(code, 0);
    assert_mentions(
        &err,
        &["refusing to start: rank 1", "a different FMU", "Other.fmu"],
    );
}

#[test]
fn a_campaign_across_ranks_with_runs_side_by_side_writes_the_results_of_threads() {
    let dir = setup("campaign");
    std::fs::write(
        dir.join("tiny.toml"),
        "scale = \"tiny\"\nparticles = 3\niterations = 2\nrepetitions = 2\ntest_worlds = 2\n\
         [[experiments]]\nexperiment = \"slope\"\nsensors = [\"gyro\"]\nconfig = \"short.toml\"\n",
    )
    .unwrap();
    let args = |out: &str, workers: usize| {
        [
            "reproduce",
            "--campaign",
            "tiny.toml",
            "--controller",
            "native",
            "--out",
            out,
            "--workers",
            &workers.to_string(),
        ]
        .map(String::from)
        .to_vec()
    };
    let (code, _, err) = orchestrate_args(args("threads", 2), dir.path());
    assert_eq!(code, 0, "{err}");
    // Both repetitions side by side on the ranks.
    let mut side_by_side = args("ranks", 1);
    side_by_side.extend(["--runs-at-once".to_string(), "2".to_string()]);
    let (code, _, err) = mpirun(2, &side_by_side, &dir.join(""));
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("MPI: 2 rank(s)"), "{err}");
    let results: Vec<_> = std::fs::read_dir(dir.join("threads/results"))
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .filter(|n| n.to_str() != Some("wall-time.json"))
        .collect();
    assert!(
        results
            .iter()
            .any(|n| n.to_string_lossy().starts_with("test-slope-gyro-r0")),
        "{results:?}"
    );
    for name in &results {
        let read = |side: &str| std::fs::read(dir.join(side).join("results").join(name)).unwrap();
        assert_eq!(read("threads"), read("ranks"), "{name:?}");
    }
    for run in ["slope-gyro-r0", "slope-gyro-r1"] {
        assert_same_run(
            &dir.join("threads/runs").join(run),
            &dir.join("ranks/runs").join(run),
        );
    }
}
