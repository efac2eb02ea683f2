//! Pure functions of the unit oscillators (paper Section II-A).

use std::f64::consts::{PI, TAU};

/// `phi mod 2 pi`, in `[0, 2 pi)`.
pub fn wrap_phase(phi: f64) -> f64 {
    // Phases stay within one period of [0, 2 pi) between wraps; the subtraction is then exact
    // (Sterbenz) and gives what `rem_euclid` would, without a call to fmod (which the cdylib links
    // from a slow software implementation).
    if (0.0..TAU).contains(&phi) {
        return phi;
    }
    if (TAU..2.0 * TAU).contains(&phi) {
        return phi - TAU;
    }
    let w = phi.rem_euclid(TAU);
    // rem_euclid can return exactly TAU for tiny negative inputs.
    if w >= TAU {
        0.0
    } else {
        w
    }
}

/// The duty-factor phase filter `phi_L` of Eq. (3).
///
/// The first half of the filtered cycle (`phi_L < pi`, hip retraction, stance) takes the fraction
/// `duty` of the raw cycle, the second half the rest. `phi_L` is continuous and increasing, with
/// `phi_L(0) = 0`, `phi_L(2 pi d) = pi`, `phi_L(2 pi) = 2 pi`.
pub fn phase_filter(phi: f64, duty: f64) -> f64 {
    let p = wrap_phase(phi);
    if p < TAU * duty {
        p / (2.0 * duty)
    } else {
        (p + TAU * (1.0 - 2.0 * duty)) / (2.0 * (1.0 - duty))
    }
}

/// The knee's normalized half-cycle phase `phi_N` of Eq. (9): `2 ((phi_k / 2 pi) mod 0.5)`, in
/// `[0, 1)`; it runs through `[0, 1)` once in each half of the knee cycle.
pub fn knee_half_phase(phi_k: f64) -> f64 {
    let cycles = wrap_phase(phi_k) / TAU;
    // cycles is in [0, 1): `cycles mod 0.5`, exactly.
    2.0 * if cycles >= 0.5 { cycles - 0.5 } else { cycles }
}

/// Whether the knee phase is in its first half (Eq. 7: `phi_2pi < pi`), where the stance radius
/// `r_k1` applies.
pub fn knee_in_first_half(phi_k: f64) -> bool {
    wrap_phase(phi_k) < PI
}

/// The knee's double-peak shape `Gamma_k(phi_N)` of Eq. (8): rises from 0 to 1 on the first half
/// of `[0, 1)` and falls back to 0 on the second, with zero slope at 0, 1/2 and 1.
///
/// Eq. (8) as printed has `12 (x-1/2)^3 - 12 (x-1/2)^2 + 1` for the second half, which ends at
/// -0.5 instead of 0 (a jump at every half cycle). The continuous, mirror-symmetric peak is
/// `16 (x-1/2)^3 - 12 (x-1/2)^2 + 1`, used here.
pub fn knee_shape(phi_n: f64) -> f64 {
    if phi_n < 0.5 {
        -16.0 * phi_n.powi(3) + 12.0 * phi_n.powi(2)
    } else {
        let x = phi_n - 0.5;
        16.0 * x.powi(3) - 12.0 * x.powi(2) + 1.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn phase_filter_is_continuous_and_hits_pi_at_duty() {
        for &d in &[0.3, 0.5, 0.6, 0.7] {
            assert!((phase_filter(TAU * d, d) - PI).abs() < 1e-12);
            assert!((phase_filter(TAU * d - 1e-9, d) - PI).abs() < 1e-8);
            assert!(phase_filter(TAU - 1e-9, d) > TAU - 1e-8);
            assert_eq!(phase_filter(0.0, d), 0.0);
            let mut prev = -1.0;
            for i in 0..1000 {
                let v = phase_filter(TAU * i as f64 / 1000.0, d);
                assert!(v > prev, "filter must increase");
                prev = v;
            }
        }
    }

    #[test]
    fn knee_shape_is_a_continuous_unit_peak_per_half() {
        assert_eq!(knee_shape(0.0), 0.0);
        assert!((knee_shape(0.5) - 1.0).abs() < 1e-12);
        assert!(
            knee_shape(1.0 - 1e-12).abs() < 1e-9,
            "printed Eq. (8) would give -0.5 here"
        );
        let mut max_jump: f64 = 0.0;
        let n = 10_000;
        for i in 1..n {
            let a = knee_shape((i - 1) as f64 / n as f64);
            let b = knee_shape(i as f64 / n as f64);
            max_jump = max_jump.max((b - a).abs());
            assert!((0.0..=1.0).contains(&b));
        }
        assert!(max_jump < 1e-3, "largest increment {max_jump}");
    }

    #[test]
    fn knee_half_phase_covers_unit_interval_twice() {
        assert_eq!(knee_half_phase(0.0), 0.0);
        assert!((knee_half_phase(PI / 2.0) - 0.5).abs() < 1e-12);
        assert!(knee_half_phase(PI).abs() < 1e-12);
        assert!((knee_half_phase(1.5 * PI) - 0.5).abs() < 1e-12);
        assert!(knee_in_first_half(0.1) && !knee_in_first_half(PI + 0.1));
    }
}
