//! Writes the Oncilla's MJCF (the default `RobotSpec` and `MjcfOptions`, see
//! `physics_ode::mjcf`) to `--out FILE`, or to standard output without it.
//!
//! `cargo run -p physics-ode --bin oncilla-mjcf -- --out mujoco-plant/oncilla.xml` regenerates
//! the checked-in model the MuJoCo plant reads (a test fails when it is stale).

use physics_ode::mjcf::{mjcf, MjcfOptions};
use physics_ode::RobotSpec;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let out = match args.as_slice() {
        [] => None,
        [flag, path] if flag == "--out" => Some(path.clone()),
        _ => {
            eprintln!("usage: oncilla-mjcf [--out FILE]");
            std::process::exit(2);
        }
    };
    let xml = mjcf(&RobotSpec::default(), &MjcfOptions::default());
    match out {
        None => print!("{xml}"),
        Some(path) => {
            if let Err(e) = std::fs::write(&path, xml) {
                eprintln!("cannot write {path}: {e}");
                std::process::exit(1);
            }
            eprintln!("wrote {path}");
        }
    }
}
