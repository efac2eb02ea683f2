//! Generates the raw ODE bindings from the system's `ode/ode.h` (Debian's libode-dev 0.16).
//!
//! ODE is located with pkg-config, so its include path and link flags come from the
//! distribution's `ode.pc`, never from a path written here. The library must be built in
//! double precision: we check the `precision` variable and refuse anything else, because
//! every `dReal` in this crate is an `f64` (we never define dSINGLE).

use std::env;
use std::path::PathBuf;

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    let lib = pkg_config::Config::new()
        .atleast_version("0.16")
        .probe("ode")
        .unwrap_or_else(|e| {
            panic!("physics-ode needs ODE >= 0.16 found through pkg-config (Debian: apt-get install libode-dev pkg-config): {e}")
        });
    let precision = pkg_config::get_variable("ode", "precision").unwrap_or_default();
    if precision != "dDOUBLE" {
        panic!("physics-ode needs ODE built in double precision (pkg-config precision = dDOUBLE), found {precision:?}");
    }

    let mut builder = bindgen::Builder::default()
        .header_contents("wrapper.h", "#include <ode/ode.h>\n")
        .clang_arg("-DdDOUBLE")
        .allowlist_function("d[A-Z].*")
        .allowlist_type("d[A-Z].*")
        .allowlist_var("d[A-Z].*")
        .allowlist_var("ODE_.*")
        // These five are defined in Rust (src/rng.rs) with a per-thread state; binding the C
        // declarations as well would make two items of the same name.
        .blocklist_function("dRand(Int|Real|GetSeed|SetSeed)?")
        .derive_default(true)
        .layout_tests(false)
        .generate_comments(false);
    for p in &lib.include_paths {
        builder = builder.clang_arg(format!("-I{}", p.display()));
    }
    let bindings = builder
        .generate()
        .expect("bindgen failed on <ode/ode.h> (is libclang-dev installed?)");
    let out = PathBuf::from(env::var("OUT_DIR").expect("cargo sets OUT_DIR"));
    bindings
        .write_to_file(out.join("ode_bindings.rs"))
        .expect("could not write the ODE bindings");
}
