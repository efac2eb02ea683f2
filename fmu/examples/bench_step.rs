//! Cost of one `fmi2DoStep` of 6 ms through the C ABI (the built shared library, loaded with
//! dlopen) against the same step called in Rust directly. Prints microseconds per step and the ABI
//! overhead, measured in the same run.
//!
//! Usage: `bench_step [STEPS]` (after `cargo build --release -p fmu`). Both loops run 5 times,
//! interleaved, and the best round of each is reported, so that load from other processes on a
//! shared machine disturbs the ratio as little as possible.

use controller::{Controller, ControllerConfig};
use cpg_feedback_controller::fmi2::*;
use cpg_feedback_controller::variables::{guid, variables};
use libloading::{Library, Symbol};
use std::ffi::{c_int, CString};
use std::hint::black_box;
use std::time::Instant;

type Instantiate = unsafe extern "C" fn(
    Fmi2String,
    c_int,
    Fmi2String,
    Fmi2String,
    *const Fmi2CallbackFunctions,
    Fmi2Boolean,
    Fmi2Boolean,
) -> Fmi2Component;
type Simple = unsafe extern "C" fn(Fmi2Component) -> Fmi2Status;
type Setup =
    unsafe extern "C" fn(Fmi2Component, Fmi2Boolean, f64, f64, Fmi2Boolean, f64) -> Fmi2Status;
type DoStep = unsafe extern "C" fn(Fmi2Component, f64, f64, Fmi2Boolean) -> Fmi2Status;
type SetReal = unsafe extern "C" fn(Fmi2Component, *const u32, usize, *const f64) -> Fmi2Status;
type GetReal = unsafe extern "C" fn(Fmi2Component, *const u32, usize, *mut f64) -> Fmi2Status;

fn main() -> anyhow::Result<()> {
    let steps: usize = std::env::args()
        .nth(1)
        .map(|s| s.parse())
        .transpose()?
        .unwrap_or(200_000);
    let lib_path = std::env::current_exe()?
        .parent()
        .and_then(|p| p.parent())
        .map(|p| p.join("libcpg_feedback_controller.so"))
        .ok_or_else(|| anyhow::anyhow!("cannot locate the target folder"))?;
    let lib = unsafe { Library::new(&lib_path) }?;
    let cfg = ControllerConfig::paper_open_loop();
    let g = CString::new(guid(&variables(&cfg)?))?;
    let name = CString::new("bench")?;
    let callbacks = Fmi2CallbackFunctions {
        logger: None,
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: std::ptr::null_mut(),
    };
    // inputs (gyro) are set and the 12 targets read back every step, as a master would
    let gyro_vrs: Vec<u32> = (16..19).collect();
    let target_vrs: Vec<u32> = (0..12).collect();
    let mut out = [0.0; 12];
    let h = 0.006;
    let mut ctl = Controller::new(&cfg)?;
    let mut best_abi = f64::INFINITY;
    let mut best_native = f64::INFINITY;
    for _round in 0..5 {
        let abi_us = unsafe {
            let instantiate: Symbol<Instantiate> = lib.get(b"fmi2Instantiate")?;
            let setup: Symbol<Setup> = lib.get(b"fmi2SetupExperiment")?;
            let enter: Symbol<Simple> = lib.get(b"fmi2EnterInitializationMode")?;
            let exit: Symbol<Simple> = lib.get(b"fmi2ExitInitializationMode")?;
            let do_step: Symbol<DoStep> = lib.get(b"fmi2DoStep")?;
            let set_real: Symbol<SetReal> = lib.get(b"fmi2SetReal")?;
            let get_real: Symbol<GetReal> = lib.get(b"fmi2GetReal")?;
            let free: Symbol<unsafe extern "C" fn(Fmi2Component)> = lib.get(b"fmi2FreeInstance")?;
            let c = instantiate(
                name.as_ptr(),
                FMI2_CO_SIMULATION,
                g.as_ptr(),
                std::ptr::null(),
                &callbacks,
                0,
                0,
            );
            anyhow::ensure!(!c.is_null(), "fmi2Instantiate failed");
            setup(c, 0, 0.0, 0.0, 0, 0.0);
            enter(c);
            exit(c);
            let start = Instant::now();
            let mut t = 0.0;
            for k in 0..steps {
                let gyro = [0.01 * (k % 7) as f64, 0.0, 0.0];
                set_real(c, gyro_vrs.as_ptr(), 3, gyro.as_ptr());
                let s = do_step(c, t, h, 1);
                debug_assert_eq!(s, Fmi2Status::Ok);
                t += h;
                get_real(c, target_vrs.as_ptr(), 12, out.as_mut_ptr());
                black_box(&out);
            }
            let us = start.elapsed().as_secs_f64() * 1e6 / steps as f64;
            free(c);
            us
        };
        ctl.reset();
        let start = Instant::now();
        for k in 0..steps {
            let gyro = [0.01 * (k % 7) as f64, 0.0, 0.0];
            out = ctl.step(h, black_box(&gyro), true)?;
            black_box(&out);
        }
        let native_us = start.elapsed().as_secs_f64() * 1e6 / steps as f64;
        best_abi = best_abi.min(abi_us);
        best_native = best_native.min(native_us);
    }
    let (abi_us, native_us) = (best_abi, best_native);
    println!("steps: {steps} of {h} s (feedback on, 3 gyro inputs, 12 hidden neurons)");
    println!("fmi2SetReal + fmi2DoStep + fmi2GetReal through the C ABI: {abi_us:.3} us/step");
    println!("Controller::step in Rust:                              {native_us:.3} us/step");
    println!(
        "ABI overhead: {:.1} % (target <= 10 %); target <= 2 us/step",
        (abi_us / native_us - 1.0) * 100.0
    );
    println!(
        "real-time factor of the controller alone: {:.0}x",
        h * 1e6 / abi_us
    );
    Ok(())
}
