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

/// The seed functions of the generator libode's calls actually reach.
type SeedFns = (extern "C" fn(c_ulong), extern "C" fn() -> c_ulong);

/// Which `dRandSetSeed`/`dRandGetSeed` control libode's draws in this process, found once.
///
/// Usually they are the ones above. But when libode is shared by several copies of this crate
/// (the plant FMU loaded by a program that links physics-ode itself, or two extractions of the
/// FMU in one master), libode's calls are bound to the copy the dynamic linker found first, and
/// seeding our own generator would change nothing QuickStep draws. So the candidates (the
/// default lookup, then every loaded object that defines the functions) are probed, and the
/// first whose seed controls libode's `dMakeRandomVector` is used.
static ACTIVE: std::sync::OnceLock<Option<SeedFns>> = std::sync::OnceLock::new();

fn active() -> Option<SeedFns> {
    *ACTIVE.get_or_init(|| {
        let own: SeedFns = (dRandSetSeed, dRandGetSeed);
        std::iter::once(Some(own))
            .chain(loaded_candidates().into_iter().map(Some))
            .flatten()
            .find(|&(set, _)| controls_libode(set))
    })
}

/// Whether seeding through `set` makes libode's next draws those of ODE's LCG from that seed.
fn controls_libode(set: extern "C" fn(c_ulong)) -> bool {
    const PROBE: u32 = 12345;
    set(c_ulong::from(PROBE));
    let mut v = [0.0f64; 2];
    crate::ode::make_random_vector(&mut v, 1.0);
    let first = PROBE.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
    let second = first.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
    let real = |x: u32| f64::from(x) / f64::from(u32::MAX) * 2.0 - 1.0;
    v == [real(first), real(second)]
}

/// The seed functions of every loaded object that defines both (the executable and the
/// shared objects, in load order), libode itself excepted.
fn loaded_candidates() -> Vec<SeedFns> {
    unsafe extern "C" fn visit(
        info: *mut libc::dl_phdr_info,
        _size: usize,
        data: *mut std::ffi::c_void,
    ) -> std::ffi::c_int {
        // SAFETY: dl_iterate_phdr passes a valid info record and our Vec as data.
        let (info, out) = unsafe { (&*info, &mut *(data as *mut Vec<SeedFns>)) };
        let name = if info.dlpi_name.is_null() {
            c"".as_ptr()
        } else {
            info.dlpi_name
        };
        // libode's own definitions share one process-wide state: never per thread.
        // SAFETY: dlpi_name is a NUL-terminated path (or the empty string).
        if unsafe { std::ffi::CStr::from_ptr(name) }
            .to_bytes()
            .windows(6)
            .any(|w| w == b"libode")
        {
            return 0;
        }
        // SAFETY: RTLD_NOLOAD only returns a handle to an object already loaded (the empty
        // name is the executable); dlsym reads its symbol table; the handle is released.
        unsafe {
            let handle = libc::dlopen(name, libc::RTLD_NOW | libc::RTLD_NOLOAD);
            if handle.is_null() {
                return 0;
            }
            let set = libc::dlsym(handle, c"dRandSetSeed".as_ptr());
            let get = libc::dlsym(handle, c"dRandGetSeed".as_ptr());
            if !set.is_null() && !get.is_null() {
                out.push((
                    std::mem::transmute::<*mut std::ffi::c_void, extern "C" fn(c_ulong)>(set),
                    std::mem::transmute::<*mut std::ffi::c_void, extern "C" fn() -> c_ulong>(get),
                ));
            }
            libc::dlclose(handle);
        }
        0
    }
    let mut out: Vec<SeedFns> = Vec::new();
    // SAFETY: the callback only reads the records it is given and pushes into `out`.
    unsafe { libc::dl_iterate_phdr(Some(visit), &mut out as *mut Vec<SeedFns> as *mut _) };
    out
}

/// Seeds this thread's ODE generator (QuickStep's row shuffling); call at every episode start.
pub fn set_seed(seed: u32) {
    match active() {
        Some((set, _)) => set(c_ulong::from(seed)),
        None => dRandSetSeed(c_ulong::from(seed)),
    }
}

/// True when libode's internal calls reach a per-thread generator that [`set_seed`] seeds.
///
/// `dMakeRandomVector` lives inside libode and draws through `dRandReal`/`dRand` via the PLT;
/// if those calls are bound to definitions [`set_seed`] controls, its output follows the seed.
pub fn interposition_active() -> bool {
    active().is_some()
}

/// This thread's generator state (to save it around a plant's step).
pub fn seed() -> u32 {
    match active() {
        Some((_, get)) => get() as u32,
        None => dRandGetSeed() as u32,
    }
}
