//! Link flags that make `OncillaPlant.so` load the ODE libraries shipped next to it in the
//! FMU's `binaries/linux64/` (see plant-fmu's `src/package.rs`): a `$ORIGIN` run path (DT_RUNPATH), and
//! libccd as a direct dependency, because a run path applies to the object that has it and
//! not to the dependencies of its dependencies (libode's own need for libccd would otherwise
//! be looked up in the system only).

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    println!("cargo:rustc-cdylib-link-arg=-Wl,--enable-new-dtags,-rpath,$ORIGIN");
    println!(
        "cargo:rustc-cdylib-link-arg=-Wl,--push-state,--no-as-needed,-l:libccd.so.2,--pop-state"
    );
}
