//! A `$ORIGIN` run path (DT_RUNPATH), so `OncillaMujoco.so` loads the libmujoco shipped next to
//! it in the FMU's `binaries/linux64/` (see plant-mujoco-fmu's `src/package.rs`).

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    println!("cargo:rustc-cdylib-link-arg=-Wl,--enable-new-dtags,-rpath,$ORIGIN");
}
