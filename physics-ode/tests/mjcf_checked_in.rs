//! The checked-in MJCF that the MuJoCo plant reads is the one the model table makes now.

use physics_ode::mjcf::{mjcf, MjcfOptions};
use physics_ode::RobotSpec;
use std::path::Path;

#[test]
fn checked_in_mjcf_is_current() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../mujoco-plant/oncilla.xml");
    let checked_in = std::fs::read_to_string(&path).expect("mujoco-plant/oncilla.xml exists");
    assert!(
        checked_in == mjcf(&RobotSpec::default(), &MjcfOptions::default()),
        "mujoco-plant/oncilla.xml is stale: regenerate it with \
         `cargo run -p physics-ode --bin oncilla-mjcf -- --out mujoco-plant/oncilla.xml`"
    );
}
