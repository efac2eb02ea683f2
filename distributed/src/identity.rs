//! What a rank was started with, compared at start-up: a rank with another build, FMU or
//! configuration would compute other answers, so the job is refused with a message that
//! says which rank differs and in what.

use std::path::Path;

use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

/// Command-line options not compared as text: `--workers` is a rank's own business (it never
/// changes a result) and the FMU is compared by content, wherever each node keeps it.
const RANK_LOCAL_OPTIONS: [&str; 2] = ["--workers", "--fmu"];

/// A rank's start-up identity.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Identity {
    /// SHA-256 of the running executable.
    pub build: String,
    /// The controller: `native`, or the FMU's path and SHA-256.
    pub controller: Controller,
    /// The command line, without the rank-local options (`--workers`, `--fmu`, `-v`).
    pub arguments: Vec<String>,
    /// SHA-256 of every argument that names a readable file (configuration, campaign,
    /// parameter files), in argument order; `None` where this rank cannot read it.
    pub files: Vec<(String, Option<String>)>,
}

/// Which controller a rank runs.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Controller {
    /// The in-process controller.
    Native,
    /// The controller FMU.
    Fmu {
        /// Its path on that rank.
        path: String,
        /// SHA-256 of the file.
        sha256: String,
    },
}

impl Identity {
    /// This process's identity: its executable, `controller` (the FMU at `fmu`, if any) and
    /// its command line `args` (program name first).
    pub fn of_this_process(fmu: Option<&Path>, args: &[String]) -> anyhow::Result<Self> {
        let exe = std::env::current_exe()?;
        let build = file_sha256(&exe).ok_or_else(|| {
            anyhow::anyhow!("cannot read this program's executable {}", exe.display())
        })?;
        let controller = match fmu {
            None => Controller::Native,
            Some(p) => Controller::Fmu {
                path: p.display().to_string(),
                sha256: file_sha256(p)
                    .ok_or_else(|| anyhow::anyhow!("cannot read the FMU {}", p.display()))?,
            },
        };
        let arguments = shared_arguments(args.get(1..).unwrap_or_default());
        let files = arguments
            .iter()
            .filter(|a| Path::new(a).is_file())
            .map(|a| (a.clone(), file_sha256(Path::new(a))))
            .collect();
        Ok(Identity {
            build,
            controller,
            arguments,
            files,
        })
    }

    /// What `other` (a rank's identity) differs in from this one (rank 0's), as the sentence
    /// of a refusal; none when they agree.
    pub fn difference(&self, other: &Identity) -> Option<String> {
        if self.build != other.build {
            return Some(format!(
                "a different build of orchestrate (executable SHA-256 {} vs {} on rank 0); start every rank with the same binary",
                short(&other.build),
                short(&self.build)
            ));
        }
        let same_controller = match (&self.controller, &other.controller) {
            (Controller::Fmu { sha256: a, .. }, Controller::Fmu { sha256: b, .. }) => a == b,
            (a, b) => a == b,
        };
        if !same_controller {
            return Some(match (&self.controller, &other.controller) {
                (Controller::Fmu { path, sha256 }, Controller::Fmu { path: p, sha256: s }) => format!(
                    "a different FMU: {p} (SHA-256 {}) vs {path} (SHA-256 {}) on rank 0; give every rank the same FMU file",
                    short(s),
                    short(sha256)
                ),
                (mine, theirs) => format!(
                    "a different controller ({}) from rank 0's ({}); give every rank the same --controller and --fmu",
                    describe(theirs),
                    describe(mine)
                ),
            });
        }
        if self.arguments != other.arguments {
            return Some(format!(
                "a different configuration: arguments `{}` vs `{}` on rank 0; start every rank with the same command line (only --workers may differ)",
                other.arguments.join(" "),
                self.arguments.join(" ")
            ));
        }
        for ((file, mine), (_, theirs)) in self.files.iter().zip(&other.files) {
            if let (Some(m), Some(t)) = (mine, theirs) {
                if m != t {
                    return Some(format!(
                        "a different configuration: its {file} has SHA-256 {} vs {} on rank 0; give every rank the same file",
                        short(t),
                        short(m)
                    ));
                }
            }
        }
        None
    }
}

fn describe(c: &Controller) -> String {
    match c {
        Controller::Native => "native".into(),
        Controller::Fmu { path, .. } => format!("FMU {path}"),
    }
}

fn short(hash: &str) -> &str {
    &hash[..hash.len().min(12)]
}

/// `args` without the rank-local options and verbosity flags.
fn shared_arguments(args: &[String]) -> Vec<String> {
    let mut out = Vec::new();
    let mut skip_value = false;
    for a in args {
        if std::mem::take(&mut skip_value) {
            continue;
        }
        let name = a.split('=').next().unwrap_or(a);
        if RANK_LOCAL_OPTIONS.contains(&name) {
            skip_value = !a.contains('=');
            continue;
        }
        let verbosity = a == "--verbose"
            || (a.starts_with('-') && !a.starts_with("--") && a[1..].chars().all(|c| c == 'v'));
        if !verbosity {
            out.push(a.clone());
        }
    }
    out
}

/// SHA-256 of a file, in hex (none if it cannot be read).
fn file_sha256(path: &Path) -> Option<String> {
    use std::io::Read;
    let mut file = std::fs::File::open(path).ok()?;
    let mut hasher = Sha256::new();
    let mut chunk = vec![0u8; 1 << 20];
    loop {
        match file.read(&mut chunk).ok()? {
            0 => break,
            n => hasher.update(&chunk[..n]),
        }
    }
    Some(
        hasher
            .finalize()
            .iter()
            .map(|b| format!("{b:02x}"))
            .collect(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(s: &str) -> Vec<String> {
        s.split_whitespace().map(String::from).collect()
    }

    #[test]
    fn rank_local_options_are_not_compared() {
        assert_eq!(
            shared_arguments(&args(
                "--pso --workers 3 -vv --seed 1 --workers=2 --verbose --fmu x.fmu"
            )),
            args("--pso --seed 1")
        );
    }

    #[test]
    fn each_difference_is_named() {
        let base = Identity {
            build: "a".repeat(64),
            controller: Controller::Fmu {
                path: "x.fmu".into(),
                sha256: "b".repeat(64),
            },
            arguments: args("--pso --seed 1"),
            files: vec![("c.toml".into(), Some("c".repeat(64)))],
        };
        assert_eq!(base.difference(&base.clone()), None);
        let mut other = base.clone();
        other.build = "d".repeat(64);
        assert!(base.difference(&other).unwrap().contains("different build"));
        let mut other = base.clone();
        other.controller = Controller::Fmu {
            path: "elsewhere/x.fmu".into(),
            sha256: "b".repeat(64),
        };
        assert_eq!(base.difference(&other), None, "same FMU at another path");
        other.controller = Controller::Fmu {
            path: "x.fmu".into(),
            sha256: "f".repeat(64),
        };
        assert!(base.difference(&other).unwrap().contains("different FMU"));
        other.controller = Controller::Native;
        assert!(base
            .difference(&other)
            .unwrap()
            .contains("different controller"));
        let mut other = base.clone();
        other.arguments = args("--pso --seed 2");
        assert!(base.difference(&other).unwrap().contains("--seed 2"));
        let mut other = base.clone();
        other.files[0].1 = Some("e".repeat(64));
        assert!(base.difference(&other).unwrap().contains("c.toml"));
        // A file this rank cannot read is not a difference (it is never read here).
        other.files[0].1 = None;
        assert_eq!(base.difference(&other), None);
    }
}
