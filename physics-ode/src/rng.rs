//! A per-thread replacement for ODE's random number generator.
//!
//! QuickStep shuffles its constraint rows with `dRandInt` every 8 iterations, and ODE 0.16 keeps
//! the generator state in ONE process-wide variable (an atomic LCG in `misc.cpp`). Two plants
//! stepping in parallel threads would then draw from the same stream in an order decided by
//! the scheduler, and their trajectories would no longer be reproducible. We therefore define
//! `dRand`, `dRandInt`, `dRandReal`, `dRandGetSeed` and `dRandSetSeed` here with C linkage:
//! the dynamic linker binds libode's own PLT calls to the executable's definitions (ordinary
//! ELF symbol interposition, the way malloc replacements work), so every thread gets its own
//! generator. [`interposition_active`] checks at run time that the interposition took effect;
//! if it did not (e.g. a static or unusual link), the plant logs an error once: its QuickStep
//! results may then differ between runs when plants step in parallel threads.
//!
//! The generator is ODE's own LCG (Numerical Recipes' `1664525 x + 1013904223` mod 2^32).

use std::cell::Cell;
use std::os::raw::{c_int, c_ulong};

thread_local! {
    static SEED: Cell<u32> = const { Cell::new(0) };
}

fn next() -> u32 {
    SEED.with(|s| {
        let v = s.get().wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
        s.set(v);
        v
    })
}

/// ODE's `dRand`: the next raw 32-bit value of this thread's generator.
#[no_mangle]
pub extern "C" fn dRand() -> c_ulong {
    c_ulong::from(next())
}

/// ODE's `dRandGetSeed`: this thread's generator state.
#[no_mangle]
pub extern "C" fn dRandGetSeed() -> c_ulong {
    c_ulong::from(SEED.with(|s| s.get()))
}

/// ODE's `dRandSetSeed`: set this thread's generator state (only the low 32 bits are used, as in ODE).
#[no_mangle]
pub extern "C" fn dRandSetSeed(s: c_ulong) {
    SEED.with(|c| c.set(s as u32));
}

/// ODE's `dRandInt`: a uniform integer in `[0, n)` (0 for `n <= 0`).
#[no_mangle]
pub extern "C" fn dRandInt(n: c_int) -> c_int {
    if n <= 0 {
        return 0;
    }
    // Multiply-shift maps the 32-bit draw onto [0, n) without a modulo bias worth noting here.
    ((u64::from(next()) * n as u64) >> 32) as c_int
}

/// ODE's `dRandReal`: a uniform real in `[0, 1]`.
#[no_mangle]
pub extern "C" fn dRandReal() -> f64 {
    f64::from(next()) / f64::from(u32::MAX)
}

/// Seeds this thread's ODE generator (QuickStep's row shuffling); call at every episode start.
pub fn set_seed(seed: u32) {
    dRandSetSeed(c_ulong::from(seed));
}

/// True when libode's internal calls reach the per-thread generator above.
///
/// `dMakeRandomVector` lives inside libode and draws through `dRandReal`/`dRand` via the PLT;
/// if those calls are bound to our definitions, its output follows our thread-local seed.
pub fn interposition_active() -> bool {
    set_seed(12345);
    let mut v = [0.0f64; 2];
    crate::ode::make_random_vector(&mut v, 1.0);
    set_seed(12345);
    let expect0 = dRandReal() * 2.0 - 1.0;
    let expect1 = dRandReal() * 2.0 - 1.0;
    v[0] == expect0 && v[1] == expect1
}

/// This thread's generator state (to save it around a plant's step).
pub fn seed() -> u32 {
    dRandGetSeed() as u32
}
