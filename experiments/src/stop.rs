//! Stop requests: Ctrl-C, SIGTERM (what a cluster scheduler sends before it kills a job) and,
//! under MPI, SIGUSR1 (what `mpirun` forwards to every rank) or any rank's request, all set
//! one process-wide flag; a run stops after the current iteration's checkpoint.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, OnceLock};

use anyhow::Context;

/// Exit code of a run stopped by a stop request (after its checkpoint was written), as shells
/// expect of Ctrl-C.
pub const EXIT_INTERRUPTED: u8 = 130;

/// This process's stop flag.
pub fn flag() -> Arc<AtomicBool> {
    static FLAG: OnceLock<Arc<AtomicBool>> = OnceLock::new();
    FLAG.get_or_init(|| Arc::new(AtomicBool::new(false)))
        .clone()
}

/// Whether a stop was requested.
pub fn requested() -> bool {
    flag().load(Ordering::SeqCst)
}

/// Makes Ctrl-C and SIGTERM set [`flag`] (once per process; later calls return the flag); a
/// second one exits at once.
pub fn install_handler() -> anyhow::Result<Arc<AtomicBool>> {
    static INSTALLED: OnceLock<Result<(), String>> = OnceLock::new();
    let stop = flag();
    let flag = stop.clone();
    INSTALLED
        .get_or_init(|| {
            ctrlc::set_handler(move || {
                if flag.swap(true, Ordering::SeqCst) {
                    eprintln!("\nsecond stop request: exiting now (the last finished iteration's checkpoint is on disk)");
                    std::process::exit(i32::from(EXIT_INTERRUPTED));
                }
                eprintln!("\nCtrl-C or SIGTERM: stopping after this iteration's checkpoint (again to quit at once)");
            })
            .map_err(|e| e.to_string())
        })
        .clone()
        .map_err(anyhow::Error::msg)
        .context("installing the Ctrl-C handler")?;
    Ok(stop)
}
