//! Classic test functions (all minimized, all with minimum 0).

use std::f64::consts::PI;

/// Sphere: `sum x_i^2`; minimum 0 at the origin. Usual box `[-5.12, 5.12]^n`.
pub fn sphere(x: &[f64]) -> f64 {
    x.iter().map(|v| v * v).sum()
}

/// Rastrigin: `10 n + sum (x_i^2 - 10 cos(2 pi x_i))`; minimum 0 at the origin, a regular grid of
/// local minima. Usual box `[-5.12, 5.12]^n`.
pub fn rastrigin(x: &[f64]) -> f64 {
    10.0 * x.len() as f64
        + x.iter()
            .map(|v| v * v - 10.0 * (2.0 * PI * v).cos())
            .sum::<f64>()
}

/// Rosenbrock: `sum 100 (x_{i+1} - x_i^2)^2 + (1 - x_i)^2`; minimum 0 at (1, ..., 1), at the end
/// of a long curved valley. Usual box `[-2.048, 2.048]^n` or `[-5, 10]^n`.
pub fn rosenbrock(x: &[f64]) -> f64 {
    x.windows(2)
        .map(|w| 100.0 * (w[1] - w[0] * w[0]).powi(2) + (1.0 - w[0]).powi(2))
        .sum()
}

/// Ackley: minimum 0 at the origin. Usual box `[-32.768, 32.768]^n`.
pub fn ackley(x: &[f64]) -> f64 {
    let n = x.len() as f64;
    let sq = x.iter().map(|v| v * v).sum::<f64>() / n;
    let cs = x.iter().map(|v| (2.0 * PI * v).cos()).sum::<f64>() / n;
    -20.0 * (-0.2 * sq.sqrt()).exp() - cs.exp() + 20.0 + std::f64::consts::E
}

/// A named benchmark: its function and its usual box.
#[derive(Clone, Copy, Debug)]
pub struct Benchmark {
    /// Lower-case name.
    pub name: &'static str,
    /// The function.
    pub f: fn(&[f64]) -> f64,
    /// Usual lower bound in every dimension.
    pub lower: f64,
    /// Usual upper bound in every dimension.
    pub upper: f64,
}

/// All benchmarks of this module.
pub const ALL: [Benchmark; 4] = [
    Benchmark {
        name: "sphere",
        f: sphere,
        lower: -5.12,
        upper: 5.12,
    },
    Benchmark {
        name: "rastrigin",
        f: rastrigin,
        lower: -5.12,
        upper: 5.12,
    },
    Benchmark {
        name: "rosenbrock",
        f: rosenbrock,
        lower: -2.048,
        upper: 2.048,
    },
    Benchmark {
        name: "ackley",
        f: ackley,
        lower: -32.768,
        upper: 32.768,
    },
];

/// The benchmark called `name`.
pub fn by_name(name: &str) -> Option<Benchmark> {
    ALL.iter().copied().find(|b| b.name == name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn known_values() {
        assert_eq!(sphere(&[1.0, 2.0]), 5.0);
        assert!(rastrigin(&[0.0; 30]).abs() < 1e-12);
        // At x = 1 (integer), cos(2 pi) = 1: each term is 1 - 10 + 10 = 1.
        assert!((rastrigin(&[1.0, 1.0]) - 2.0).abs() < 1e-9);
        assert_eq!(rosenbrock(&[1.0; 30]), 0.0);
        assert_eq!(rosenbrock(&[0.0, 0.0]), 1.0);
        assert!(ackley(&[0.0; 10]).abs() < 1e-12);
    }
}
