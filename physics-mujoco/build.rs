//! Generates the raw MuJoCo bindings from the headers of the `mujoco` wheel on PyPI, which ships
//! the C library beside them (`mujoco/include/mujoco/mujoco.h`, `mujoco/libmujoco.so.X.Y.Z`).
//!
//! The wheel's directory is `MUJOCO_DIR` if set, else the one in the workspace's Python venv
//! (`.venv/lib/python3*/site-packages/mujoco`, made by `make venv`, which pins the version).
//!
//! Linking: the wheel has only the versioned library (its soname), so a `libmujoco.so` symlink
//! to it in `OUT_DIR` lets the linker find it by `-lmujoco`; the program then needs
//! `libmujoco.so.X.Y.Z` at run time. This crate's own tests and examples get a run path to the
//! wheel's directory here; a crate that links this one into its own program (cosim's and
//! orchestrate's tests and binaries) reads the directory from `DEP_MUJOCO_LIB_DIR` (the
//! `links = "mujoco"` metadata) and gives its program the same run path; the FMU ships the
//! library beside its binary and finds it through `$ORIGIN`.

use std::env;
use std::path::{Path, PathBuf};

fn wheel_dir() -> PathBuf {
    println!("cargo:rerun-if-env-changed=MUJOCO_DIR");
    if let Some(dir) = env::var_os("MUJOCO_DIR") {
        return PathBuf::from(dir);
    }
    let manifest =
        PathBuf::from(env::var("CARGO_MANIFEST_DIR").expect("cargo sets CARGO_MANIFEST_DIR"));
    let lib = manifest.join("../.venv/lib");
    let lib = lib.canonicalize().unwrap_or(lib);
    println!("cargo:rerun-if-changed={}", lib.display());
    let mut found: Vec<PathBuf> = std::fs::read_dir(&lib)
        .into_iter()
        .flatten()
        .flatten()
        .filter(|e| e.file_name().to_string_lossy().starts_with("python3"))
        .map(|e| e.path().join("site-packages/mujoco"))
        .filter(|p| p.join("include/mujoco/mujoco.h").is_file())
        .collect();
    found.sort();
    found.pop().unwrap_or_else(|| {
        panic!(
            "physics-mujoco needs MuJoCo's C headers and library from the `mujoco` wheel: none in \
             the workspace's .venv (run `make venv`, which installs tests/python/requirements.txt), \
             or set MUJOCO_DIR to a directory holding include/mujoco/mujoco.h and libmujoco.so.*"
        )
    })
}

/// The versioned library in `dir` (`libmujoco.so.X.Y.Z`).
fn library(dir: &Path) -> PathBuf {
    let mut libs: Vec<PathBuf> = std::fs::read_dir(dir)
        .into_iter()
        .flatten()
        .flatten()
        .map(|e| e.path())
        .filter(|p| {
            p.file_name()
                .and_then(|n| n.to_str())
                .and_then(|n| n.strip_prefix("libmujoco.so."))
                .is_some_and(|v| !v.is_empty() && v.chars().all(|c| c.is_ascii_digit() || c == '.'))
        })
        .collect();
    libs.sort();
    libs.pop().unwrap_or_else(|| {
        panic!(
            "{} has MuJoCo's headers but no libmujoco.so.X.Y.Z (reinstall the wheel: `make venv`)",
            dir.display()
        )
    })
}

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    let dir = wheel_dir();
    let include = dir.join("include");
    let header = include.join("mujoco/mujoco.h");
    if !header.is_file() {
        panic!(
            "MUJOCO_DIR = {} has no include/mujoco/mujoco.h (it should be the `mujoco` wheel's package directory; unset it to use the workspace venv's, made by `make venv`)",
            dir.display()
        );
    }
    println!("cargo:rerun-if-changed={}", header.display());
    let lib = library(&dir);
    let out = PathBuf::from(env::var("OUT_DIR").expect("cargo sets OUT_DIR"));

    let link = out.join("libmujoco.so");
    let _ = std::fs::remove_file(&link);
    std::os::unix::fs::symlink(&lib, &link).unwrap_or_else(|e| {
        panic!(
            "could not link {} to {}: {e}",
            link.display(),
            lib.display()
        )
    });
    println!("cargo:rustc-link-search=native={}", out.display());
    println!("cargo:rustc-link-lib=dylib=mujoco");
    println!("cargo:rustc-link-arg=-Wl,-rpath,{}", dir.display());
    // For dependents: DEP_MUJOCO_LIB_DIR (run path) and DEP_MUJOCO_LIBRARY (the file the FMU ships).
    println!("cargo:lib_dir={}", dir.display());
    println!("cargo:library={}", lib.display());

    let bindings = bindgen::Builder::default()
        .header_contents("wrapper.h", "#include <mujoco/mujoco.h>\n")
        .clang_arg(format!("-I{}", include.display()))
        .allowlist_function(
            "mjs_getError|mj_(parseXMLString|compile|deleteSpec|makeData|deleteData|deleteModel|step|forward|name2id|contactForce|objectVelocity|versionString|ray)",
        )
        .allowlist_var("mju_user_(error|warning)")
        .allowlist_type("mjModel|mjData|mjContact|mjtObj|mjtWarning|mjtNum")
        .derive_default(false)
        .layout_tests(false)
        .generate_comments(false)
        .generate()
        .expect("bindgen failed on <mujoco/mujoco.h> (is libclang-dev installed?)");
    bindings
        .write_to_file(out.join("mujoco_bindings.rs"))
        .expect("could not write the MuJoCo bindings");
}
