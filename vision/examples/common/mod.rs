//! Shared by the benchmark examples: the clock they time with.

use std::time::Instant;

/// CPU time of this thread in seconds, from Linux's schedstat (time spent running, not
/// waiting for a core: the machine may be busy with other work); wall time since `wall0`
/// elsewhere.
pub fn cpu_seconds(wall0: Instant) -> f64 {
    std::fs::read_to_string("/proc/thread-self/schedstat")
        .ok()
        .and_then(|s| s.split_whitespace().next()?.parse::<f64>().ok())
        .map_or_else(|| wall0.elapsed().as_secs_f64(), |ns| ns * 1e-9)
}
