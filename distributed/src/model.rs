//! A model of a campaign's wall time on a cluster: list scheduling of the measured
//! per-evaluation costs on `P` worker slots, with a serial master.
//!
//! A campaign is `R` training runs of `I` iterations; iteration `i` of a run is a batch of `E`
//! evaluations (noise-resistant PSO: `E = 2 n` after the first, `n` particles), which all must
//! finish before the run's next batch exists (the swarm moves on all results). `K` runs are
//! trained side by side; their batches share the slots, and a run that is waiting on its
//! stragglers leaves its slots to the others. The master hands out one item at a time and
//! spends `c_m` seconds on each (encode, send, receive, decode), serially.
//!
//! With `W` = the work in core-seconds (`sum of t`), the wall time is bounded below by
//! `max(W / P, N c_m, sum over one run's iterations of t_max)` and, for list scheduling, above
//! by `W / P + (critical path)`; [`simulate`] computes it exactly for costs drawn (with
//! replacement, from a fixed seed) from a measured sample. Efficiency = `W / (P T)`.

use std::cmp::Reverse;
use std::collections::BinaryHeap;

/// A campaign's shape.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CampaignShape {
    /// Training runs (paper: 3 terrains x 2 sensors x 3 repetitions = 18).
    pub runs: usize,
    /// Iterations per run (paper: 300).
    pub iterations: usize,
    /// Particles (paper: 100).
    pub particles: usize,
    /// Noise-resistant PSO: every iteration after the first also re-evaluates the bests.
    pub reevaluate: bool,
}

impl CampaignShape {
    /// Evaluations of iteration `i`.
    pub fn batch(&self, i: usize) -> usize {
        if self.reevaluate && i > 0 {
            2 * self.particles
        } else {
            self.particles
        }
    }
}

/// What [`simulate`] found.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Prediction {
    /// Wall time, s.
    pub wall_s: f64,
    /// Work, core-seconds.
    pub work_s: f64,
    /// `work / (slots x wall)`.
    pub efficiency: f64,
}

/// The wall time of `shape` on `slots` workers with `side_by_side` runs at once (the others
/// queued), evaluation costs drawn from `sample` (s), `master_s` of serial master time per
/// evaluation.
pub fn simulate(
    shape: &CampaignShape,
    slots: usize,
    side_by_side: usize,
    sample: &[f64],
    master_s: f64,
) -> Prediction {
    assert!(!sample.is_empty() && slots > 0 && side_by_side > 0);
    let mut rng = seeds::rng(&[u64::from_be_bytes(*b"cl.model")]);
    let mut draw = || sample[(seeds::unit(&mut rng) * sample.len() as f64) as usize % sample.len()];
    // Free slots by the time they come free (ns, to order exactly); the master by when it is free.
    let mut free: BinaryHeap<Reverse<u64>> = (0..slots).map(|_| Reverse(0)).collect();
    let mut master_free = 0.0f64;
    let (mut work, mut end) = (0.0f64, 0.0f64);
    // Each run stream: (time its current batch may start).
    let mut next_run = side_by_side.min(shape.runs);
    let mut streams: Vec<(usize, f64)> = (0..next_run).map(|_| (0, 0.0)).collect();
    // Runs proceed batch by batch; batches of different streams interleave by start time.
    while !streams.is_empty() {
        let k = (0..streams.len())
            .min_by(|&a, &b| streams[a].1.total_cmp(&streams[b].1))
            .expect("a stream");
        let (iteration, ready) = streams[k];
        let mut batch_end = ready;
        for _ in 0..shape.batch(iteration) {
            let Reverse(slot_free) = free.pop().expect("a slot");
            let start = (slot_free as f64 * 1e-9).max(ready).max(master_free);
            master_free = start + master_s;
            let t = draw();
            work += t;
            let done = start + master_s + t;
            batch_end = batch_end.max(done);
            free.push(Reverse((done * 1e9) as u64));
        }
        end = end.max(batch_end);
        if iteration + 1 < shape.iterations {
            streams[k] = (iteration + 1, batch_end);
        } else if next_run < shape.runs {
            streams[k] = (0, batch_end);
            next_run += 1;
        } else {
            streams.swap_remove(k);
        }
    }
    Prediction {
        wall_s: end,
        work_s: work,
        efficiency: work / (slots as f64 * end),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn shape(runs: usize, particles: usize) -> CampaignShape {
        CampaignShape {
            runs,
            iterations: 10,
            particles,
            reevaluate: false,
        }
    }

    #[test]
    fn equal_costs_fill_exactly_as_many_slots_as_a_batch_has() {
        // 8 evaluations of 1 s per iteration: 8 slots are all busy, 16 half of the time.
        let p = simulate(&shape(1, 8), 8, 1, &[1.0], 0.0);
        assert!(
            (p.wall_s - 10.0).abs() < 1e-6 && (p.efficiency - 1.0).abs() < 1e-6,
            "{p:?}"
        );
        let p = simulate(&shape(1, 8), 16, 1, &[1.0], 0.0);
        assert!((p.efficiency - 0.5).abs() < 1e-6, "{p:?}");
        // Two runs side by side fill the 16 slots again.
        let p = simulate(&shape(2, 8), 16, 2, &[1.0], 0.0);
        assert!((p.wall_s - 10.0).abs() < 1e-6, "{p:?}");
    }

    #[test]
    fn a_serial_master_caps_the_throughput() {
        // 1 ms of master time per 10 ms evaluation: at most 10 slots' worth of evaluations.
        let p = simulate(&shape(4, 50), 100, 4, &[0.01], 0.001);
        assert!(p.efficiency < 0.11, "{p:?}");
        assert!(p.wall_s >= 4.0 * 10.0 * 50.0 * 0.001, "{p:?}");
    }

    #[test]
    fn uneven_costs_leave_stragglers_that_side_by_side_runs_fill() {
        let sample = [0.1, 0.1, 0.1, 1.0];
        let alone = simulate(&shape(4, 16), 16, 1, &sample, 0.0);
        let together = simulate(&shape(4, 16), 16, 4, &sample, 0.0);
        assert!(alone.efficiency < 0.8, "{alone:?}");
        assert!(
            together.efficiency > alone.efficiency + 0.1,
            "{alone:?} {together:?}"
        );
    }
}
