//! Finds the three.js build that `orchestrate evaluate --replay` embeds in its HTML pages.
//!
//! three.js comes from the npm registry, pinned by `web/package-lock.json` and installed into
//! `web/node_modules` by `npm ci` (the Makefile's `web` target); it is not committed. The files
//! are handed to `src/replay.rs` as paths (`include_str!`), so the binary and the pages it
//! writes need no network.

use std::path::{Path, PathBuf};

/// The files embedded, relative to `web/node_modules/three`, and the variable naming each.
const FILES: [(&str, &str); 3] = [
    ("REPLAY_THREE_CORE", "build/three.core.min.js"),
    ("REPLAY_THREE_MODULE", "build/three.module.min.js"),
    (
        "REPLAY_THREE_ORBIT",
        "examples/jsm/controls/OrbitControls.js",
    ),
];

fn main() {
    let manifest = std::env::var_os("CARGO_MANIFEST_DIR").expect("cargo sets CARGO_MANIFEST_DIR");
    let web = Path::new(&manifest).join("web");
    println!(
        "cargo:rerun-if-changed={}",
        web.join("package-lock.json").display()
    );
    let three = web.join("node_modules").join("three");
    println!(
        "cargo:rerun-if-changed={}",
        three.join("package.json").display()
    );
    let installed = version_after(&read(&three.join("package.json")), "\"name\"");
    let pinned = version_after(
        &read(&web.join("package-lock.json")),
        "\"node_modules/three\"",
    );
    if installed.is_some() && installed != pinned {
        fail(&format!(
            "{} holds three.js {}, but package-lock.json pins {}",
            three.display(),
            installed.as_deref().unwrap_or("?"),
            pinned.as_deref().unwrap_or("?")
        ));
    }
    println!(
        "cargo:rustc-env=REPLAY_THREE_VERSION={}",
        installed.as_deref().unwrap_or("?")
    );
    for (var, rel) in FILES {
        let path: PathBuf = three.join(rel);
        if !path.is_file() {
            fail(&format!(
                "three.js is not installed: {} is missing",
                path.display()
            ));
        }
        println!("cargo:rerun-if-changed={}", path.display());
        println!("cargo:rustc-env={var}={}", path.display());
    }
}

/// Stops the build, saying how to install three.js.
fn fail(what: &str) -> ! {
    eprintln!(
        "error: {what}.\n\
         The 3-D replay (orchestrate evaluate --replay) embeds three.js from the npm registry, \
         pinned in replay/web/package-lock.json. Install it with `make web` (or \
         `npm ci --prefix replay/web`), then build again."
    );
    std::process::exit(1);
}

fn read(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_default()
}

/// The first `"version": "X"` after `key` in a JSON text (package.json, package-lock.json).
fn version_after(json: &str, key: &str) -> Option<String> {
    let rest = &json[json.find(key)?..];
    let rest = &rest[rest.find("\"version\"")? + "\"version\"".len()..];
    let rest = &rest[rest.find('"')? + 1..];
    Some(rest[..rest.find('"')?].to_string())
}
