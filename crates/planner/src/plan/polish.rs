//! Local polish: Nelder–Mead on the path cost (with a clearance margin), from the optimizer's best.
//! Lagarias et al., "Convergence properties of the Nelder–Mead simplex method in low dimensions",
//! SIAM J. Optim. 9(1):112–147 (1998): reflection 1, expansion 2, contraction ½, shrink ½.
//! Bounds are kept by clamping every trial. The caller verifies the result on the exact terrain.

use uavplan_optim::{ops, Objective};

/// Minimises `f` from `x0` with initial steps `step` (per coordinate) for at most `max_evals`.
/// Returns the best point, its cost and the evaluations spent.
pub fn nelder_mead(
    f: &dyn Objective,
    x0: &[f64],
    step: &[f64],
    max_evals: usize,
) -> (Vec<f64>, f64, usize) {
    let d = x0.len();
    let b = f.bounds();
    let mut evals = 0usize;
    let eval = |x: &mut [f64], evals: &mut usize| {
        ops::clamp(x, &b.lo, &b.hi);
        *evals += 1;
        let c = f.cost(x);
        if c.is_nan() {
            f64::INFINITY
        } else {
            c
        }
    };
    let mut simplex: Vec<Vec<f64>> = Vec::with_capacity(d + 1);
    let mut costs = Vec::with_capacity(d + 1);
    let mut v0 = x0.to_vec();
    costs.push(eval(&mut v0, &mut evals));
    simplex.push(v0);
    for j in 0..d {
        let mut v = x0.to_vec();
        v[j] += if x0[j] + step[j] <= b.hi[j] {
            step[j]
        } else {
            -step[j]
        };
        costs.push(eval(&mut v, &mut evals));
        simplex.push(v);
    }
    let mut centroid = vec![0.0; d];
    let mut xr = vec![0.0; d];
    let mut xe = vec![0.0; d];
    let mut xc = vec![0.0; d];
    let mut order: Vec<usize> = (0..=d).collect();
    while evals < max_evals {
        order.sort_unstable_by(|&a, &c| costs[a].total_cmp(&costs[c]).then(a.cmp(&c)));
        let (best, worst, second) = (order[0], order[d], order[d - 1]);
        let spread = (costs[worst] - costs[best]).abs();
        if spread < 1e-10 * costs[best].abs().max(1e-10) {
            break;
        }
        centroid.iter_mut().for_each(|c| *c = 0.0);
        for &i in &order[..d] {
            for (c, v) in centroid.iter_mut().zip(&simplex[i]) {
                *c += v / d as f64;
            }
        }
        let point = |out: &mut Vec<f64>, t: f64, simplex: &Vec<Vec<f64>>| {
            let w = simplex[worst].iter().zip(&centroid);
            for (o, (v, c)) in out.iter_mut().zip(w) {
                *o = c + t * (v - c);
            }
        };
        point(&mut xr, -1.0, &simplex);
        let fr = eval(&mut xr, &mut evals);
        if fr < costs[best] {
            point(&mut xe, -2.0, &simplex);
            let fe = eval(&mut xe, &mut evals);
            if fe < fr {
                simplex[worst].copy_from_slice(&xe);
                costs[worst] = fe;
            } else {
                simplex[worst].copy_from_slice(&xr);
                costs[worst] = fr;
            }
        } else if fr < costs[second] {
            simplex[worst].copy_from_slice(&xr);
            costs[worst] = fr;
        } else {
            let outside = fr < costs[worst];
            point(&mut xc, if outside { -0.5 } else { 0.5 }, &simplex);
            let fc = eval(&mut xc, &mut evals);
            if fc < if outside { fr } else { costs[worst] } {
                simplex[worst].copy_from_slice(&xc);
                costs[worst] = fc;
            } else {
                let xb = simplex[best].clone();
                for &i in &order[1..] {
                    for (v, b) in simplex[i].iter_mut().zip(&xb) {
                        *v = b + 0.5 * (*v - b);
                    }
                    costs[i] = eval(&mut simplex[i], &mut evals);
                }
            }
        }
    }
    let k = (0..=d)
        .min_by(|&a, &c| costs[a].total_cmp(&costs[c]))
        .unwrap_or(0);
    (simplex[k].clone(), costs[k], evals)
}

#[cfg(test)]
mod tests {
    use super::*;
    use uavplan_optim::functions::FunctionId;

    #[test]
    fn nelder_mead_finds_the_rosenbrock_valley_floor() {
        struct Rosen(uavplan_optim::Bounds);
        impl Objective for Rosen {
            fn dim(&self) -> usize {
                2
            }
            fn bounds(&self) -> &uavplan_optim::Bounds {
                &self.0
            }
            fn cost(&self, x: &[f64]) -> f64 {
                100.0 * (x[1] - x[0] * x[0]).powi(2) + (1.0 - x[0]).powi(2)
            }
        }
        let f = Rosen(uavplan_optim::Bounds::uniform(2, -5.0, 5.0));
        let (x, c, _) = nelder_mead(&f, &[-1.2, 1.0], &[0.1, 0.1], 5000);
        assert!(c < 1e-8 && (x[0] - 1.0).abs() < 1e-3, "{x:?} {c}");
    }

    #[test]
    fn nelder_mead_keeps_the_bounds() {
        let f = FunctionId::F1.function();
        let (x, _, _) = nelder_mead(&f, &[99.0; 10], &[5.0; 10], 3000);
        assert!(f.bounds().contains(&x));
    }
}
