//! Shared operators: sampling the initial population, clamping, random draws.

use super::{Bounds, Init, Rng};
use rand::seq::SliceRandom;
use rand::Rng as _;

/// Uniform `U(0, 1)`.
#[inline]
pub fn uniform(rng: &mut Rng) -> f64 {
    rng.random::<f64>()
}

/// Standard normal `N(0, 1)`.
#[inline]
pub fn normal(rng: &mut Rng) -> f64 {
    rng.sample(rand_distr::StandardNormal)
}

/// Uniform integer in `lo..=hi`.
#[inline]
pub fn int(rng: &mut Rng, lo: usize, hi: usize) -> usize {
    rng.random_range(lo..=hi)
}

/// `min(max(v, l), u)` elementwise, lower bound first (the DBO reference `Bounds()`); with `l > u` it
/// returns `u`. Never `f64::clamp`, which panics when `l > u`.
#[inline]
pub fn clamp(x: &mut [f64], lo: &[f64], hi: &[f64]) {
    for ((v, l), u) in x.iter_mut().zip(lo).zip(hi) {
        *v = v.max(*l).min(*u);
    }
}

/// Samples `n` candidates (row-major) with the given strategy.
pub fn sample(init: Init, n: usize, b: &Bounds, rng: &mut Rng) -> Vec<f64> {
    let d = b.dim();
    match init {
        Init::Uniform => {
            let mut x = vec![0.0; n * d];
            for i in 0..n {
                for j in 0..d {
                    x[i * d + j] = b.lo[j] + uniform(rng) * (b.hi[j] - b.lo[j]);
                }
            }
            x
        }
        Init::Lhs { maximin_iters } => {
            let mut best = lhs(n, b, rng);
            let mut best_score = min_pair_distance(&best, n, d);
            for _ in 1..maximin_iters.max(1) {
                let cand = lhs(n, b, rng);
                let s = min_pair_distance(&cand, n, d);
                if s > best_score {
                    best = cand;
                    best_score = s;
                }
            }
            best
        }
        Init::Logistic => {
            let mut z = uniform(rng);
            while [0.0, 0.25, 0.5, 0.75, 1.0].contains(&z) {
                z = uniform(rng);
            }
            let mut x = vec![0.0; n * d];
            for i in 0..n {
                for j in 0..d {
                    z = 4.0 * z * (1.0 - z);
                    x[i * d + j] = b.lo[j] + z * (b.hi[j] - b.lo[j]);
                }
            }
            x
        }
    }
}

/// Latin hypercube (Eq. 31): per dimension a random permutation π of `0..n`, `z = (π(i) + U)/n`.
fn lhs(n: usize, b: &Bounds, rng: &mut Rng) -> Vec<f64> {
    let d = b.dim();
    let mut x = vec![0.0; n * d];
    let mut perm: Vec<usize> = (0..n).collect();
    for j in 0..d {
        perm.shuffle(rng);
        for i in 0..n {
            let z = (perm[i] as f64 + uniform(rng)) / n as f64;
            x[i * d + j] = b.lo[j] + z * (b.hi[j] - b.lo[j]);
        }
    }
    x
}

fn min_pair_distance(x: &[f64], n: usize, d: usize) -> f64 {
    let mut best = f64::INFINITY;
    for i in 0..n {
        for k in i + 1..n {
            let s: f64 = (0..d).map(|j| (x[i * d + j] - x[k * d + j]).powi(2)).sum();
            best = best.min(s);
        }
    }
    best.sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn latin_hypercube_puts_exactly_one_sample_in_every_stratum_of_every_coordinate() {
        let b = Bounds::new(vec![0.0, -10.0, 5.0], vec![1.0, 10.0, 6.0]);
        let mut rng = Rng::seed_from_u64(7);
        let n = 30;
        let x = sample(Init::Lhs { maximin_iters: 1 }, n, &b, &mut rng);
        for j in 0..3 {
            let mut seen = vec![0; n];
            for i in 0..n {
                let z = (x[i * 3 + j] - b.lo[j]) / (b.hi[j] - b.lo[j]);
                seen[(z * n as f64).floor() as usize] += 1;
            }
            assert!(seen.iter().all(|&c| c == 1), "coordinate {j}: {seen:?}");
        }
    }

    #[test]
    fn maximin_lhs_is_still_a_latin_hypercube() {
        let b = Bounds::uniform(4, 0.0, 1.0);
        let mut rng = Rng::seed_from_u64(3);
        let x = sample(Init::Lhs { maximin_iters: 5 }, 10, &b, &mut rng);
        for j in 0..4 {
            let mut s: Vec<usize> = (0..10)
                .map(|i| (x[i * 4 + j] * 10.0).floor() as usize)
                .collect();
            s.sort();
            assert_eq!(s, (0..10).collect::<Vec<_>>());
        }
    }

    #[test]
    fn clamp_takes_the_upper_bound_when_bounds_cross() {
        let mut x = [5.0, -5.0, 0.5];
        clamp(&mut x, &[0.0, 0.0, 1.0], &[1.0, 1.0, 0.0]);
        assert_eq!(x, [1.0, 0.0, 0.0]);
    }

    #[test]
    fn logistic_initialisation_stays_inside_the_bounds() {
        let b = Bounds::uniform(5, -2.0, 3.0);
        let mut rng = Rng::seed_from_u64(1);
        let x = sample(Init::Logistic, 20, &b, &mut rng);
        assert!(x.iter().all(|v| (-2.0..=3.0).contains(v)));
    }
}
