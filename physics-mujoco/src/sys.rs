//! The raw bindgen output of `<mujoco/mujoco.h>` (only the items build.rs allowlists), called
//! from `mujoco.rs` only.
#![allow(
    non_upper_case_globals,
    non_camel_case_types,
    non_snake_case,
    dead_code,
    unused_imports,
    clippy::all
)]
include!(concat!(env!("OUT_DIR"), "/mujoco_bindings.rs"));
