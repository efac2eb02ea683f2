//! sep-CMA-ES as a user sees it: it converges on the benchmark functions, its uncertainty
//! handling raises sigma on noise only, it stays in its bounds, and a run is the same on any
//! threads, executor and after a resume. (tests/python compares it with pycma.)

mod common;

use common::{check_bounds, check_determinism, noise, on_benchmark_box, refusal, ContextFn};
use optim::benchmarks::{rosenbrock, sphere};
use optim::{Driver, FnProblem, SearchSpace, SepCma, SepCmaConfig};

fn sep_cma(dim: usize, seed: u64, noise_handling: bool) -> SepCma {
    let config = SepCmaConfig {
        seed,
        noise_handling,
        ..SepCmaConfig::default()
    };
    on_benchmark_box(config, dim)
}

#[test]
fn sep_cma_es_converges_on_sphere_and_rosenbrock() {
    let mut d = Driver::new(sep_cma(10, 1, false), 400);
    let r = d.run(&FnProblem::new(sphere)).unwrap();
    assert!(r.best_fitness < 1e-12, "sphere {}", r.best_fitness);
    assert!(sphere(d.optimizer().mean()) < 1e-12);
    // Rosenbrock's valley is not separable: the diagonal learns it slowly (pycma's
    // CMA_diagonal ends near 7e-3 at this budget), but it leaves the local minimum near
    // (-1, 1, ..., 1), where f is about 4, for the global one.
    let space = SearchSpace::uniform(10, -2.048, 2.048).unwrap();
    let cma = SepCma::new(SepCmaConfig::default(), space, vec![-1.0; 10], None).unwrap();
    let mut d = Driver::new(cma, 3000);
    let r = d.run(&FnProblem::new(rosenbrock)).unwrap();
    assert!(r.best_fitness < 1e-2, "rosenbrock {}", r.best_fitness);
    assert!(r
        .history
        .windows(2)
        .all(|w| w[1].best_so_far <= w[0].best_so_far));
}

#[test]
fn uncertainty_handling_raises_sigma_on_noise_only() {
    // Noise-free: re-evaluations rank exactly as the first evaluations, the measure stays
    // negative, and the run is the one without noise handling's sigma factor.
    let mut d = Driver::new(sep_cma(8, 2, true), 60);
    let r = d.run(&FnProblem::new(sphere)).unwrap();
    assert!(d.optimizer().noise_measure() < 0.0);
    assert!(r.best_fitness < 1e-3, "{}", r.best_fitness);
    // lambda = 10 at n = 8, plus 2 re-evaluations per iteration.
    assert_eq!(r.evaluations, 60 * 12);
    // Pure noise: the ranking is random, the measure turns positive, sigma grows where plain
    // sep-CMA-ES lets it shrink.
    let pure_noise = ContextFn(|_: &[f64], ctx| noise(ctx));
    let mut with = Driver::new(sep_cma(8, 2, true), 40);
    with.run(&pure_noise).unwrap();
    let mut without = Driver::new(sep_cma(8, 2, false), 40);
    without.run(&pure_noise).unwrap();
    assert!(with.optimizer().noise_measure() > 0.0);
    assert!(
        with.optimizer().sigma() > 2.0 * without.optimizer().sigma(),
        "{} vs {}",
        with.optimizer().sigma(),
        without.optimizer().sigma()
    );
}

#[test]
fn sep_cma_es_is_the_same_run_on_any_threads_executor_and_after_a_resume() {
    check_determinism(|| sep_cma(6, 5, true), 12);
    check_determinism(|| sep_cma(6, 5, false), 12);
}

#[test]
fn sep_cma_es_keeps_every_candidate_and_the_mean_in_the_bounds() {
    let wide = SepCmaConfig {
        sigma: 1.0,
        noise_handling: true,
        ..SepCmaConfig::default()
    };
    // sep-CMA-ES's recommendation is its mean.
    check_bounds::<SepCma>("sep-cma-es", wide);
}

#[test]
fn bad_sep_cma_es_settings_name_the_setting() {
    // With a valid start: sep-CMA-ES's refusals of the settings and the scale.
    let refusal = |change, scale| refusal::<SepCma>(change, vec![0.0; 2], scale);
    let e = refusal(|_| (), Some(vec![1.0]));
    assert!(e.contains("`scale`"), "{e}");
    let e = refusal(|c| c.sigma = -1.0, None);
    assert!(e.contains("`sigma`"), "{e}");
    let e = refusal(|c| c.population = 2, None);
    assert!(
        e.contains("`population`") && e.contains("at least 4"),
        "{e}"
    );
}
