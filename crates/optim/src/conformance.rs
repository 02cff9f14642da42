//! Contract tests run over every registered algorithm from one generic function.

use super::{
    run, Algorithm, AlgorithmSpec, Bounds, Budget, NoObserver, Objective, RunConfig, RunResult,
    Snapshot, StopReason,
};
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};

/// Sphere Σ x² on [−100, 100]^d that counts evaluations and records any out-of-bounds candidate.
struct Probe {
    bounds: Bounds,
    evals: AtomicU64,
    out_of_bounds: AtomicBool,
    infinite: bool,
}

impl Probe {
    fn new(d: usize, infinite: bool) -> Self {
        Self {
            bounds: Bounds::uniform(d, -100.0, 100.0),
            evals: AtomicU64::new(0),
            out_of_bounds: AtomicBool::new(false),
            infinite,
        }
    }
}

impl Objective for Probe {
    fn dim(&self) -> usize {
        self.bounds.dim()
    }
    fn bounds(&self) -> &Bounds {
        &self.bounds
    }
    fn cost(&self, x: &[f64]) -> f64 {
        self.evals.fetch_add(1, Ordering::Relaxed);
        if !self.bounds.contains(x) {
            self.out_of_bounds.store(true, Ordering::Relaxed);
        }
        if self.infinite {
            f64::INFINITY
        } else {
            x.iter().map(|v| v * v).sum()
        }
    }
}

fn cfg(n: usize, iters: u64, seed: u64) -> RunConfig {
    RunConfig {
        population: n,
        budget: Budget {
            max_iters: iters,
            max_evals: None,
            max_time: None,
        },
        seed,
        initial: vec![],
    }
}

fn go(a: Algorithm, f: &Probe, c: &RunConfig) -> RunResult {
    run(
        AlgorithmSpec::default_for(a).build().as_mut(),
        f,
        c,
        &mut NoObserver,
        &AtomicBool::new(false),
    )
}

fn check(a: Algorithm) {
    let name = a.name();
    // bounds, exact counts, monotone best
    let f = Probe::new(10, false);
    let r = go(a, &f, &cfg(30, 200, 7));
    assert!(
        !f.out_of_bounds.load(Ordering::Relaxed),
        "{name}: evaluated a candidate outside the bounds"
    );
    assert!(
        f.bounds.contains(&r.best),
        "{name}: best outside the bounds"
    );
    assert_eq!(
        r.evaluations,
        f.evals.load(Ordering::Relaxed),
        "{name}: reported evaluations differ from the objective's count"
    );
    if a != Algorithm::Coa {
        assert_eq!(
            r.evaluations,
            30 * 201,
            "{name}: N per iteration plus N initial"
        );
    } else {
        assert!(r.evaluations >= 30 * 201, "{name}");
    }
    assert_eq!(
        (r.iterations, r.stop, r.convergence.len()),
        (200, StopReason::MaxIters, 201),
        "{name}"
    );
    assert!(
        r.convergence.windows(2).all(|w| w[1] <= w[0]),
        "{name}: best cost increased"
    );
    assert_eq!(*r.convergence.last().unwrap(), r.best_cost, "{name}");
    assert_eq!(
        f.cost(&r.best),
        r.best_cost,
        "{name}: best cost is not the cost of the best candidate"
    );
    // determinism
    let again = go(a, &Probe::new(10, false), &cfg(30, 200, 7));
    assert_eq!(
        again.best.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
        r.best.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
        "{name}: same seed, different result"
    );
    assert_eq!(again.convergence, r.convergence, "{name}");
    let other = go(a, &Probe::new(10, false), &cfg(30, 200, 8));
    assert_ne!(
        other.best, r.best,
        "{name}: different seeds gave the same result"
    );
    // cancel before the start: zero iterations
    let cancel = AtomicBool::new(true);
    let c = run(
        AlgorithmSpec::default_for(a).build().as_mut(),
        &Probe::new(10, false),
        &cfg(30, 200, 1),
        &mut NoObserver,
        &cancel,
    );
    assert_eq!(
        (c.iterations, c.stop, c.evaluations),
        (0, StopReason::Cancelled, 30),
        "{name}"
    );
    // cancel during the run: honoured at the next iteration boundary
    let cancel = AtomicBool::new(false);
    let mut obs = |s: &Snapshot<'_>| {
        if s.iter == 5 {
            cancel.store(true, Ordering::Relaxed);
        }
    };
    let c = run(
        AlgorithmSpec::default_for(a).build().as_mut(),
        &Probe::new(10, false),
        &cfg(30, 200, 1),
        &mut obs,
        &cancel,
    );
    assert_eq!((c.iterations, c.stop), (5, StopReason::Cancelled), "{name}");
    // evaluation budget
    let mut e = cfg(30, 10_000, 1);
    e.budget.max_evals = Some(1000);
    let b = go(a, &Probe::new(10, false), &e);
    assert!(
        b.evaluations <= 1000 && b.stop == StopReason::MaxEvals,
        "{name}: {} evaluations, {:?}",
        b.evaluations,
        b.stop
    );
    // degenerate inputs do not panic
    go(a, &Probe::new(1, false), &cfg(1, 20, 1));
    go(a, &Probe::new(3, false), &cfg(4, 20, 1));
    let inf = go(a, &Probe::new(5, true), &cfg(10, 20, 1));
    assert!(inf.best_cost.is_infinite(), "{name}");
}

/// Sphere solved: the median best over 5 seeds (D = 10, N = 30, T = 500) is below `tol`.
fn sphere(a: Algorithm, tol: f64) {
    let mut best: Vec<f64> = (0..5)
        .map(|s| go(a, &Probe::new(10, false), &cfg(30, 500, s)).best_cost)
        .collect();
    best.sort_by(f64::total_cmp);
    assert!(
        best[2] < tol,
        "{}: median best {:e} on the sphere (all {best:?})",
        a.name(),
        best[2]
    );
}

macro_rules! contract {
    ($($test:ident => $alg:expr, $tol:expr;)*) => {$(
        #[test]
        fn $test() {
            check($alg);
            sphere($alg, $tol);
        }
    )*};
}

contract! {
    hmsdbo_keeps_the_contract_and_solves_the_sphere => Algorithm::Hmsdbo, 1e-6;
    dbo_keeps_the_contract_and_solves_the_sphere => Algorithm::Dbo, 1e-6;
    agdbo_keeps_the_contract_and_solves_the_sphere => Algorithm::Agdbo, 1e-6;
    aldbo_keeps_the_contract_and_solves_the_sphere => Algorithm::Aldbo, 1e-6;
    gldbo_keeps_the_contract_and_solves_the_sphere => Algorithm::Gldbo, 1e-6;
    acgwo_keeps_the_contract_and_solves_the_sphere => Algorithm::Acgwo, 1e-6;
    woa_keeps_the_contract_and_solves_the_sphere => Algorithm::Woa, 1e-6;
    coa_keeps_the_contract_and_solves_the_sphere => Algorithm::Coa, 1e-6;
    hhwoa_keeps_the_contract_and_solves_the_sphere => Algorithm::Hhwoa, 1e-6;
}

#[test]
fn every_registered_algorithm_has_a_contract_test() {
    // The macro above lists nine; the registry must list the same nine.
    assert_eq!(Algorithm::ALL.len(), 9);
}
