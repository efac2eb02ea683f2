//! With the feature `mujoco`: a run path to libmujoco (the `mujoco` wheel's directory, which
//! physics-mujoco's build script passes on as `DEP_MUJOCO_LIB_DIR`) for the binary and the
//! tests, which link it; without the feature, nothing.

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    println!("cargo:rerun-if-env-changed=DEP_MUJOCO_LIB_DIR");
    if let Ok(dir) = std::env::var("DEP_MUJOCO_LIB_DIR") {
        println!("cargo:rustc-link-arg=-Wl,-rpath,{dir}");
    }
}
