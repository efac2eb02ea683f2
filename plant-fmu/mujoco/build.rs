//! The path of the libmujoco this crate links (the `mujoco` wheel's, from physics-mujoco's
//! `DEP_MUJOCO_LIBRARY`) as `MUJOCO_LIBRARY` for the packager, which ships that file in the FMU;
//! and a run path to its directory for this crate's own programs (the packager), which link it.

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    println!("cargo:rerun-if-env-changed=DEP_MUJOCO_LIBRARY");
    let lib = std::env::var("DEP_MUJOCO_LIBRARY")
        .expect("physics-mujoco's build script passes DEP_MUJOCO_LIBRARY");
    println!("cargo:rustc-env=MUJOCO_LIBRARY={lib}");
    if let Ok(dir) = std::env::var("DEP_MUJOCO_LIB_DIR") {
        println!("cargo:rustc-link-arg=-Wl,-rpath,{dir}");
    }
}
