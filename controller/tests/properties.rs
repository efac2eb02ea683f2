//! Properties of the CPG equations (paper Section II-A/B, Fig. 1 and Fig. 3).

use controller::cpg::{FEEDBACK_PER_LEG, STATE_PER_LEG};
use controller::oscillator::wrap_phase;
use controller::{
    Controller, ControllerConfig, Cpg, Feedback, Gains, GaitParams, GaitPattern, FEEDBACK_LEN,
};
use rand::{Rng, SeedableRng};
use std::f64::consts::{PI, TAU};

const ZERO: Feedback = [0.0; FEEDBACK_LEN];

fn angle_diff(a: f64, b: f64) -> f64 {
    // signed a - b in (-pi, pi]
    let d = wrap_phase(a - b);
    if d > PI {
        d - TAU
    } else {
        d
    }
}

#[test]
fn radii_converge_to_sqrt_mu_from_perturbed_starts() {
    let gait = GaitParams::paper();
    let (mu_h, mu_k1, mu_k2) = gait.mu();
    for scale in [0.3, 1.7] {
        let mut cpg = Cpg::new(&gait, Gains::DEFAULT);
        let mut s = *cpg.state();
        for leg in 0..4 {
            for k in [0, 3, 4] {
                s[leg * STATE_PER_LEG + k] *= scale;
            }
        }
        cpg.set_state(s);
        // slowest mode: the stance radius, rate 2 gamma mu_k1 = 0.5/s -> 20 s is 10 time constants
        for _ in 0..20_000 {
            cpg.step(1e-3, &ZERO).unwrap();
        }
        let s = cpg.state();
        for leg in 0..4 {
            let b = leg * STATE_PER_LEG;
            assert!(
                (s[b] - mu_h.sqrt()).abs() < 1e-6 * mu_h.sqrt(),
                "hip {}",
                s[b]
            );
            assert!(
                (s[b + 3] - mu_k1.sqrt()).abs() < 1e-3 * mu_k1.sqrt(),
                "k1 {}",
                s[b + 3]
            );
            assert!(
                (s[b + 4] - mu_k2.sqrt()).abs() < 1e-6 * mu_k2.sqrt(),
                "k2 {}",
                s[b + 4]
            );
        }
    }
}

/// Fraction of the cycle during which the hip retracts (its command decreases): the duty factor.
#[test]
fn hip_retraction_lasts_duty_of_cycle() {
    for duty in [0.3, 0.5, 0.7] {
        let gait = GaitParams {
            duty,
            ..GaitParams::paper()
        };
        let mut cpg = Cpg::new(&gait, Gains::DEFAULT);
        let dt = 1e-4;
        let cycles = 4.0;
        let n = (cycles / gait.frequency_hz / dt).round() as usize;
        let mut prev = cpg.outputs();
        let mut decreasing = [0usize; 4];
        for _ in 0..n {
            cpg.step(dt, &ZERO).unwrap();
            let out = cpg.outputs();
            for leg in 0..4 {
                if out[3 * leg] < prev[3 * leg] {
                    decreasing[leg] += 1;
                }
            }
            prev = out;
        }
        for (leg, count) in decreasing.iter().enumerate() {
            let fraction = *count as f64 / n as f64;
            assert!(
                (fraction - duty).abs() < 2e-3,
                "d = {duty}: leg {leg} retracts {fraction} of the cycle"
            );
        }
    }
}

#[test]
fn knee_command_is_continuous_and_peaks_once_per_half() {
    for duty in [0.3, 0.6] {
        for psi_hk in [0.0, 1.0] {
            let gait = GaitParams {
                duty,
                psi_hk,
                ..GaitParams::paper()
            };
            let mut cpg = Cpg::new(&gait, Gains::DEFAULT);
            let dt = 1e-5;
            let n = (1.0 / gait.frequency_hz / dt).round() as usize * 2;
            let mut samples = Vec::with_capacity(n);
            for _ in 0..n {
                cpg.step(dt, &ZERO).unwrap();
                samples.push(cpg.outputs()[1]); // LF knee
            }
            let max_jump = samples
                .windows(2)
                .map(|w| (w[1] - w[0]).abs())
                .fold(0.0, f64::max);
            // largest slope of the swing peak: 0.5 * 3 per half-phase over (1-d)/2 of a 0.4 s cycle
            let bound = 0.5 * 3.0 / ((1.0 - duty.max(1.0 - duty)) / 2.0 * 0.4) * dt * 1.5;
            assert!(
                max_jump < bound,
                "jump {max_jump} > {bound} (d={duty}, psi={psi_hk})"
            );
            let peaks: Vec<f64> = samples
                .windows(3)
                .filter(|w| w[1] > w[0] && w[1] >= w[2])
                .map(|w| w[1])
                .collect();
            assert_eq!(peaks.len(), 4, "two cycles -> four peaks, got {peaks:?}");
            let o = gait.knee_offset[0];
            let mut sorted = peaks.clone();
            sorted.sort_by(f64::total_cmp);
            assert!(
                (sorted[0] - (o + 0.05)).abs() < 1e-4,
                "stance peak {}",
                sorted[0]
            );
            assert!(
                (sorted[3] - (o + 0.5)).abs() < 1e-4,
                "swing peak {}",
                sorted[3]
            );
        }
    }
}

#[test]
fn coupled_phases_lock_to_the_pattern_from_random_starts() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
    for pattern in [
        GaitPattern::Trot,
        GaitPattern::Walk,
        GaitPattern::Bound,
        GaitPattern::Pace,
    ] {
        for _ in 0..5 {
            let gait = GaitParams {
                pattern,
                ..GaitParams::paper()
            };
            let mut cpg = Cpg::new(&gait, Gains::DEFAULT);
            let mut s = *cpg.state();
            for leg in 0..4 {
                s[leg * STATE_PER_LEG + 1] = rng.gen_range(0.0..TAU);
            }
            cpg.set_state(s);
            for _ in 0..10_000 {
                cpg.step(1e-3, &ZERO).unwrap();
            }
            let phases = cpg.phases();
            let want = pattern.phase_offsets();
            for leg in 1..4 {
                let got = angle_diff(phases[leg], phases[0]);
                let expected = angle_diff(want[leg], want[0]);
                assert!(
                    angle_diff(got, expected).abs() < 1e-3,
                    "{pattern:?} leg {leg}: {got} vs {expected}"
                );
            }
        }
    }
}

/// Run `seconds` with feedback `fb` on LF between 5 s and 6 s (paper Fig. 3), returning the
/// final CPG and the LF hip amplitude observed around 5.9 s.
fn fig3_run(component: usize, all_legs: bool, seconds: f64) -> (Cpg, f64) {
    let mut cpg = Cpg::new(&GaitParams::paper(), Gains::DEFAULT);
    let dt = 1e-3;
    let mut peak: f64 = 0.0;
    let n = (seconds / dt).round() as usize;
    for k in 0..n {
        let t = k as f64 * dt;
        let mut fb = ZERO;
        if (5.0..6.0).contains(&t) {
            let legs = if all_legs { 0..4 } else { 0..1 };
            for leg in legs {
                fb[leg * FEEDBACK_PER_LEG + component] = 1.0;
            }
        }
        cpg.step(dt, &fb).unwrap();
        if (5.5..6.0).contains(&t) {
            peak = peak.max(cpg.state()[0]);
        }
    }
    (cpg, peak)
}

#[test]
fn fig3_radius_feedback_raises_amplitude_then_decays_back() {
    let gait = GaitParams::paper();
    let g = Gains::DEFAULT;
    let (mu_h, _, _) = gait.mu();
    let (cpg, during) = fig3_run(0, false, 12.0);
    // during the feedback the radius approaches sqrt(mu_h + kappa_r)
    let target = (mu_h + g.kappa_r).sqrt();
    assert!(
        during > mu_h.sqrt() + 0.8 * (target - mu_h.sqrt()),
        "during {during}"
    );
    assert!(during <= target + 1e-9);
    // 6 s later it is back on the open-loop amplitude
    assert!((cpg.state()[0] - mu_h.sqrt()).abs() < 1e-6);
}

#[test]
fn fig3_offset_feedback_persists() {
    let gait = GaitParams::paper();
    let (cpg, _) = fig3_run(2, false, 12.0);
    let shift = cpg.state()[2] - gait.hip_offset[0];
    assert!(
        (shift - Gains::DEFAULT.kappa_o * 1.0).abs() < 1e-9,
        "offset shift {shift}"
    );
}

#[test]
fn fig3_phase_feedback_leaves_lasting_shift_and_reaches_other_hips() {
    let reference = {
        let mut cpg = Cpg::new(&GaitParams::paper(), Gains::DEFAULT);
        for _ in 0..15_000 {
            cpg.step(1e-3, &ZERO).unwrap();
        }
        cpg.phases()
    };
    let kphi = Gains::DEFAULT.kappa_phi;
    // on every hip: all phases advance by kappa_phi * 1 s
    let (cpg, _) = fig3_run(1, true, 15.0);
    for leg in 0..4 {
        let d = angle_diff(cpg.phases()[leg], reference[leg]);
        assert!((d - angle_diff(kphi, 0.0)).abs() < 1e-6, "leg {leg}: {d}");
    }
    // on LF only: the coupling spreads it; the mean phase gains kappa_phi / 4 (coupling terms
    // cancel in the sum) and the gait relocks, so every hip ends shifted by kappa_phi / 4
    let (cpg, _) = fig3_run(1, false, 15.0);
    for leg in 0..4 {
        let d = angle_diff(cpg.phases()[leg], reference[leg]);
        assert!(
            (d - kphi / 4.0).abs() < 1e-3,
            "leg {leg}: shift {d}, want {}",
            kphi / 4.0
        );
    }
}

#[test]
fn zero_weights_give_the_open_loop_bit_for_bit() {
    let cfg = ControllerConfig::paper_open_loop();
    let mut open = Controller::new(&cfg).unwrap();
    let mut closed = Controller::new(&cfg).unwrap();
    for k in 0..2000 {
        let gyro = [(k as f64).sin(), 0.3, -2.0];
        let a = open.step(0.006, &[], false).unwrap();
        let b = closed.step(0.006, &gyro, true).unwrap();
        assert_eq!(a, b);
    }
}

#[test]
fn nonzero_weights_change_the_gait_with_gyro_input() {
    let cfg = ControllerConfig::paper_open_loop();
    let v: Vec<f64> = (0..cfg.param_count())
        .map(|k| {
            if k < cfg.weight_count() {
                2.0 * ((k as f64) * 0.7).sin()
            } else {
                0.0
            }
        })
        .collect();
    let mut v = v;
    let g = cfg.weight_count();
    v[g..].copy_from_slice(&Gains::DEFAULT.to_array());
    let fed = cfg.with_param_vector(&v).unwrap();
    let mut open = Controller::new(&cfg).unwrap();
    let mut closed = Controller::new(&fed).unwrap();
    let mut max_diff: f64 = 0.0;
    for _ in 0..500 {
        let a = open.step(0.006, &[], false).unwrap();
        let b = closed.step(0.006, &[0.5, -0.4, 0.2], true).unwrap();
        for (x, y) in a.iter().zip(&b) {
            max_diff = max_diff.max((x - y).abs());
        }
    }
    assert!(
        max_diff > 0.01,
        "feedback changed targets by only {max_diff}"
    );
    // switching the feedback off gives the open loop again
    let mut off = Controller::new(&fed).unwrap();
    let mut open = Controller::new(&cfg).unwrap();
    for _ in 0..100 {
        assert_eq!(
            off.step(0.006, &[0.5, -0.4, 0.2], false).unwrap(),
            open.step(0.006, &[], false).unwrap()
        );
    }
}

#[test]
fn communication_step_size_does_not_change_the_trajectory_beyond_integration_error() {
    let cfg = ControllerConfig::paper_open_loop();
    let mut a = Controller::new(&cfg).unwrap();
    let mut b = Controller::new(&cfg).unwrap();
    // perturbed radii, so that the integration error of the radius dynamics shows
    let mut s = *a.cpg().state();
    for leg in 0..4 {
        s[leg * STATE_PER_LEG] *= 0.5;
        s[leg * STATE_PER_LEG + 4] *= 1.5;
    }
    a.restore(s, 0.0, ZERO, [0.0; 2]);
    b.restore(s, 0.0, ZERO, [0.0; 2]);
    let mut worst: f64 = 0.0;
    for _ in 0..200 {
        for _ in 0..5 {
            a.step(0.006, &[], false).unwrap();
        }
        for _ in 0..6 {
            b.step(0.005, &[], false).unwrap();
        }
        for (x, y) in a.targets().iter().zip(b.targets()) {
            worst = worst.max((x - y).abs());
        }
    }
    assert!(worst < 1e-6, "6 ms and 5 ms steps differ by {worst}");
}
