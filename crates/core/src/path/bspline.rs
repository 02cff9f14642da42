//! Clamped (open uniform) B-spline of degree `min(3, m − 1)` through `m` control points (paper Eqs. 2–11).
//!
//! The knot vector repeats 0 and 1 `p + 1` times and spaces the interior knots evenly, so the curve starts
//! exactly at the first control point and ends exactly at the last (the paper's uniform spline does not pass
//! through its end points; see READING P-1 in `../../docs/algorithms.md`). Basis functions by Cox–de Boor
//! (Eq. 3), evaluated with the triangular scheme of Piegl & Tiller, *The NURBS Book*, algorithm A2.2.
//! The basis at fixed sample parameters does not depend on the control points, so [`SplineBasis`]
//! precomputes it once per problem and the hot path is a weighted sum of four control points per sample.

use crate::geom::dist;

/// Highest supported degree (cubic).
pub const DEGREE: usize = 3;

/// Degree used for `m` control points.
pub fn degree_for(m: usize) -> usize {
    DEGREE.min(m.saturating_sub(1))
}

/// The clamped uniform knot vector for `m` control points and degree `p`.
fn knots(m: usize, p: usize) -> Vec<f64> {
    let spans = m - p;
    let mut t = vec![0.0; p + 1];
    t.extend((1..spans).map(|j| j as f64 / spans as f64));
    t.extend(std::iter::repeat_n(1.0, p + 1));
    t
}

/// Span index `k` with `t[k] ≤ u < t[k+1]` (the last span for `u = 1`).
fn span(t: &[f64], m: usize, p: usize, u: f64) -> usize {
    if u >= 1.0 {
        return m - 1;
    }
    let mut k = p;
    while k < m - 1 && u >= t[k + 1] {
        k += 1;
    }
    k
}

/// Non-zero basis functions `N[k−p..=k]` at `u` (A2.2), in `out[0..=p]`.
fn basis(t: &[f64], k: usize, p: usize, u: f64, out: &mut [f64; DEGREE + 1]) {
    let mut left = [0.0; DEGREE + 1];
    let mut right = [0.0; DEGREE + 1];
    out[0] = 1.0;
    for j in 1..=p {
        left[j] = u - t[k + 1 - j];
        right[j] = t[k + j] - u;
        let mut saved = 0.0;
        for r in 0..j {
            let denom = right[r + 1] + left[j - r];
            let tmp = if denom == 0.0 { 0.0 } else { out[r] / denom };
            out[r] = saved + right[r + 1] * tmp;
            saved = left[j - r] * tmp;
        }
        out[j] = saved;
    }
}

/// Evaluates the spline of `cps` at parameter `u ∈ [0, 1]`.
pub fn eval(cps: &[[f64; 3]], u: f64) -> [f64; 3] {
    let m = cps.len();
    let p = degree_for(m);
    let t = knots(m, p);
    let k = span(&t, m, p, u.clamp(0.0, 1.0));
    let mut w = [0.0; DEGREE + 1];
    basis(&t, k, p, u.clamp(0.0, 1.0), &mut w);
    combine(cps, k - p, &w[..=p])
}

#[inline]
fn combine(cps: &[[f64; 3]], first: usize, w: &[f64]) -> [f64; 3] {
    let mut q = [0.0; 3];
    for (r, &wr) in w.iter().enumerate() {
        let c = &cps[first + r];
        q[0] += wr * c[0];
        q[1] += wr * c[1];
        q[2] += wr * c[2];
    }
    q
}

/// Basis weights precomputed for `samples` evenly spaced parameters `u_s = s / (samples − 1)`.
#[derive(Clone, Debug)]
pub struct SplineBasis {
    m: usize,
    p: usize,
    taps: Vec<Tap>,
    /// The cubic case in power form, per knot span holding samples (empty below degree 3).
    spans: Vec<Span>,
    /// Per sample, its parameter in its span's local coordinate `τ ∈ [−1, 1]`.
    tau: Vec<f64>,
}

/// One knot span of a curve in power form, as [`SplineBasis::fill`] last converted it: `coef[a]`
/// is the coefficient of `τ^a` by coordinate (x, y, z and a zero lane, so that the conversion runs
/// on all coordinates per instruction).
#[derive(Clone, Debug)]
pub struct PowerForm {
    span: usize,
    coef: [[f64; 4]; 4],
}

impl PowerForm {
    /// No span yet (for a new set of control points).
    pub fn new() -> Self {
        Self {
            span: usize::MAX,
            coef: [[0.0; 4]; 4],
        }
    }

    /// Span `index` of the curve of `cps`: each coefficient `Σ_r mono[a][r]·P[first + r]`,
    /// summed over `r` in order.
    #[inline(always)]
    fn of(span: &Span, cps: &[[f64; 3]], index: usize) -> Self {
        let c = &cps[span.first..span.first + 4];
        let pad = |q: [f64; 3]| [q[0], q[1], q[2], 0.0];
        let p = [pad(c[0]), pad(c[1]), pad(c[2]), pad(c[3])];
        let mut coef = [[0.0; 4]; 4];
        for (a, row) in coef.iter_mut().zip(&span.mono) {
            for (k, v) in a.iter_mut().enumerate() {
                *v = row[0] * p[0][k] + row[1] * p[1][k] + row[2] * p[2][k] + row[3] * p[3][k];
            }
        }
        Self { span: index, coef }
    }
}

impl Default for PowerForm {
    fn default() -> Self {
        Self::new()
    }
}

/// A knot span in power form: on it the curve is `Σ_k τ^k Σ_r mono[k][r]·P[first + r]`, for the
/// samples `begin..end`.
#[derive(Clone, Debug)]
struct Span {
    first: usize,
    begin: usize,
    end: usize,
    mono: [[f64; 4]; 4],
}

/// One sample's non-zero basis weights and the index of the first control point they weigh (in one
/// record, so the hot loop reads one table).
#[derive(Clone, Copy, Debug)]
struct Tap {
    w: [f64; DEGREE + 1],
    first: usize,
}

impl SplineBasis {
    /// Precomputes the basis for `m ≥ 2` control points at `samples ≥ 2` parameters.
    pub fn new(m: usize, samples: usize) -> Self {
        assert!(
            m >= 2 && samples >= 2,
            "spline needs ≥ 2 control points and ≥ 2 samples"
        );
        let p = degree_for(m);
        let t = knots(m, p);
        let taps = (0..samples)
            .map(|s| {
                let u = s as f64 / (samples - 1) as f64;
                let k = span(&t, m, p, u);
                let mut w = [0.0; DEGREE + 1];
                basis(&t, k, p, u, &mut w);
                Tap { w, first: k - p }
            })
            .collect();
        let mut b = Self {
            m,
            p,
            taps,
            spans: Vec::new(),
            tau: Vec::new(),
        };
        if p == DEGREE {
            b.power_form(&t);
        }
        b
    }

    /// Fills `spans` and `tau`: each span's basis polynomials in the local coordinate
    /// `τ = (u − mid) / half`, interpolated exactly (they are cubics) at four Chebyshev-like nodes.
    fn power_form(&mut self, t: &[f64]) {
        const NODES: [f64; 4] = [-1.0, -0.5, 0.5, 1.0];
        let lagrange = lagrange_monomials(&NODES);
        let n = self.taps.len();
        let mut begin = 0;
        while begin < n {
            let first = self.taps[begin].first;
            let end = (begin..n)
                .find(|&s| self.taps[s].first != first)
                .unwrap_or(n);
            let k = first + DEGREE;
            let (mid, half) = ((t[k] + t[k + 1]) / 2.0, (t[k + 1] - t[k]) / 2.0);
            let mut mono = [[0.0; 4]; 4];
            for (i, node) in NODES.iter().enumerate() {
                let mut w = [0.0; DEGREE + 1];
                basis(t, k, DEGREE, mid + half * node, &mut w);
                for (deg, row) in mono.iter_mut().enumerate() {
                    for r in 0..4 {
                        row[r] += w[r] * lagrange[i][deg];
                    }
                }
            }
            self.tau.extend((begin..end).map(|s| {
                let u = s as f64 / (n - 1) as f64;
                (u - mid) / half
            }));
            self.spans.push(Span {
                first,
                begin,
                end,
                mono,
            });
            begin = end;
        }
    }

    /// Number of sample points.
    pub fn samples(&self) -> usize {
        self.taps.len()
    }

    /// Number of control points this basis was built for.
    pub fn control_points(&self) -> usize {
        self.m
    }

    /// The curve point of sample `s` for control points `cps` (`cps.len() == control_points()`).
    #[inline]
    pub fn point(&self, cps: &[[f64; 3]], s: usize) -> [f64; 3] {
        self.combine(cps, &self.taps[s])
    }

    /// The curve points of samples `1 .. samples − 1` (the end points are the first and last control
    /// points), without per-sample index checks on the basis tables.
    #[inline]
    pub fn interior_points<'a>(
        &'a self,
        cps: &'a [[f64; 3]],
    ) -> impl Iterator<Item = [f64; 3]> + 'a {
        let n = self.taps.len() - 1;
        self.taps[1..n].iter().map(move |t| self.combine(cps, t))
    }

    /// Writes the curve points of samples `from .. from + n` into `out` by coordinate (`out[k][i]`
    /// is coordinate `k` of sample `from + i`; the three slices have the same length `n`): the
    /// values of [`Self::point`] to rounding (≈ 1e-15 relative), by Horner's rule on each span's
    /// power form, which is the cost function's hot path (six multiply-adds per coordinate, no
    /// weight table; one coordinate at a time, so the loop runs on two samples per instruction).
    /// `form` keeps the last span's power form for the next call with the same `cps` (a span
    /// straddling two blocks is converted once).
    #[inline(never)]
    pub fn fill(
        &self,
        cps: &[[f64; 3]],
        from: usize,
        mut out: [&mut [f64]; 3],
        form: &mut PowerForm,
    ) {
        let to = from + out[0].len();
        if self.p < DEGREE {
            for (i, t) in self.taps[from..to].iter().enumerate() {
                let q = combine(cps, t.first, &t.w[..=self.p]);
                for k in 0..3 {
                    out[k][i] = q[k];
                }
            }
            return;
        }
        for (index, span) in self.spans.iter().enumerate() {
            let (b, e) = (span.begin.max(from), span.end.min(to));
            if b >= e {
                continue;
            }
            if form.span != index {
                *form = PowerForm::of(span, cps, index);
            }
            let coef = form.coef;
            let [xs, ys, zs] = &mut out;
            let (xs, ys, zs) = (
                &mut xs[b - from..e - from],
                &mut ys[b - from..e - from],
                &mut zs[b - from..e - from],
            );
            let taus = &self.tau[b..e];
            let (ys, zs) = (&mut ys[..taus.len()], &mut zs[..taus.len()]);
            let horner = |k: usize, tau: f64| {
                coef[0][k] + tau * (coef[1][k] + tau * (coef[2][k] + tau * coef[3][k]))
            };
            for (i, (x, &tau)) in xs.iter_mut().zip(taus).enumerate() {
                *x = horner(0, tau);
                ys[i] = horner(1, tau);
                zs[i] = horner(2, tau);
            }
        }
    }

    #[inline(always)]
    fn combine(&self, cps: &[[f64; 3]], t: &Tap) -> [f64; 3] {
        if self.p == DEGREE {
            return cubic(cps, t);
        }
        combine(cps, t.first, &t.w[..=self.p])
    }
}

/// `lagrange[i][k]`: the coefficient of `τ^k` in the Lagrange polynomial of node `i` of `nodes`.
fn lagrange_monomials(nodes: &[f64; 4]) -> [[f64; 4]; 4] {
    let mut out = [[0.0; 4]; 4];
    for (i, li) in out.iter_mut().enumerate() {
        li[0] = 1.0;
        let mut deg = 0;
        for (j, &xj) in nodes.iter().enumerate() {
            if j == i {
                continue;
            }
            // li ← li · (τ − xj) / (x_i − xj)
            let d = nodes[i] - xj;
            for k in (0..=deg + 1).rev() {
                let shifted = if k > 0 { li[k - 1] } else { 0.0 };
                li[k] = (shifted - xj * li[k]) / d;
            }
            deg += 1;
        }
    }
    out
}

/// The cubic case, unrolled: one bounds check for the four control points.
#[inline(always)]
fn cubic(cps: &[[f64; 3]], t: &Tap) -> [f64; 3] {
    let c = &cps[t.first..t.first + 4];
    let w = &t.w;
    let mut q = [0.0; 3];
    for k in 0..3 {
        q[k] = w[0] * c[0][k] + w[1] * c[1][k] + w[2] * c[2][k] + w[3] * c[3][k];
    }
    q
}

/// Samples the curve as a polyline whose vertices lie on the curve about `spacing` metres apart
/// (by arc length, from a dense table), always including both end points.
pub fn sample_by_spacing(cps: &[[f64; 3]], spacing: f64, max_points: usize) -> Vec<[f64; 3]> {
    let dense = SplineBasis::new(cps.len(), (64 * cps.len()).max(256));
    let n = dense.samples();
    let mut cum = Vec::with_capacity(n);
    let mut prev = dense.point(cps, 0);
    let mut acc = 0.0;
    for s in 0..n {
        let q = dense.point(cps, s);
        acc += dist(&prev, &q);
        cum.push(acc);
        prev = q;
    }
    let total = acc;
    let count = ((total / spacing).ceil() as usize + 1).clamp(2, max_points.max(2));
    let mut out = Vec::with_capacity(count);
    let mut j = 0;
    for i in 0..count {
        let target = total * i as f64 / (count - 1) as f64;
        while j + 1 < n - 1 && cum[j + 1] < target {
            j += 1;
        }
        let seg = cum[j + 1] - cum[j];
        let f = if seg > 0.0 {
            ((target - cum[j]) / seg).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let u = (j as f64 + f) / (n - 1) as f64;
        out.push(if i == 0 {
            cps[0]
        } else if i == count - 1 {
            cps[cps.len() - 1]
        } else {
            eval(cps, u)
        });
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    const CPS: [[f64; 3]; 5] = [
        [0.0, 0.0, 0.0],
        [10.0, 20.0, 5.0],
        [30.0, 25.0, 40.0],
        [50.0, 0.0, 10.0],
        [60.0, 10.0, 0.0],
    ];

    #[test]
    fn the_curve_starts_and_ends_exactly_at_the_end_control_points() {
        assert_eq!(eval(&CPS, 0.0), CPS[0]);
        assert_eq!(eval(&CPS, 1.0), CPS[4]);
        let b = SplineBasis::new(5, 17);
        assert_eq!(b.point(&CPS, 0), CPS[0]);
        assert_eq!(b.point(&CPS, 16), CPS[4]);
    }

    #[test]
    fn basis_weights_sum_to_one_everywhere() {
        let b = SplineBasis::new(7, 101);
        for t in &b.taps {
            let w = &t.w;
            assert!((w.iter().sum::<f64>() - 1.0).abs() < 1e-12);
            assert!(w.iter().all(|&x| x >= -1e-15));
        }
    }

    #[test]
    fn four_control_points_give_the_cubic_bezier_curve() {
        // With m = 4 the clamped cubic B-spline is the Bézier curve: at u = 1/2 it is (P0 + 3P1 + 3P2 + P3)/8.
        let c = [
            [0.0, 0.0, 0.0],
            [8.0, 16.0, 0.0],
            [24.0, 8.0, 8.0],
            [32.0, 0.0, 16.0],
        ];
        let q = eval(&c, 0.5);
        assert_eq!(q, [16.0, 9.0, 5.0]);
    }

    #[test]
    fn the_cubic_curve_is_twice_continuously_differentiable_at_interior_knots() {
        // m = 5, p = 3: one interior knot at u = 1/2. One-sided differences from each span.
        let u0 = 0.5;
        let p = |u: f64| eval(&CPS, u);
        let h = 1e-5;
        for k in 0..3 {
            let left = (p(u0)[k] - p(u0 - h)[k]) / h;
            let right = (p(u0 + h)[k] - p(u0)[k]) / h;
            assert!(
                (left - right).abs() < 0.05,
                "first derivative jumps in coordinate {k}: {left} vs {right}"
            );
        }
        let h = 1e-4;
        for k in 0..3 {
            let left = (p(u0)[k] - 2.0 * p(u0 - h)[k] + p(u0 - 2.0 * h)[k]) / (h * h);
            let right = (p(u0 + 2.0 * h)[k] - 2.0 * p(u0 + h)[k] + p(u0)[k]) / (h * h);
            assert!(
                (left - right).abs() < 2.0,
                "second derivative jumps in coordinate {k}: {left} vs {right}"
            );
        }
    }

    #[test]
    fn the_precomputed_basis_equals_direct_evaluation_at_every_sample() {
        for m in 2..=9 {
            let cps: Vec<[f64; 3]> = (0..m)
                .map(|i| {
                    let f = i as f64;
                    [
                        10.0 * f,
                        30.0 * (0.7 * f).sin(),
                        5.0 + 20.0 * (1.3 * f).cos(),
                    ]
                })
                .collect();
            let b = SplineBasis::new(m, 53);
            let mut filled = [[f64::NAN; 40]; 3];
            let [fx, fy, fz] = &mut filled;
            b.fill(&cps, 7, [fx, fy, fz], &mut PowerForm::new());
            for s in 0..53 {
                let direct = eval(&cps, s as f64 / 52.0);
                let q = b.point(&cps, s);
                for k in 0..3 {
                    assert!((q[k] - direct[k]).abs() < 1e-12, "m {m} sample {s}");
                    if (7..47).contains(&s) {
                        let f = filled[k][s - 7];
                        assert!((f - direct[k]).abs() < 1e-12, "fill, m {m} sample {s}: {f}");
                    }
                }
            }
        }
    }

    #[test]
    fn two_control_points_give_the_straight_segment() {
        let c = [[0.0, 0.0, 0.0], [10.0, 0.0, 0.0]];
        assert_eq!(eval(&c, 0.25), [2.5, 0.0, 0.0]);
    }

    #[test]
    fn spacing_sampling_keeps_end_points_and_spacing() {
        let pts = sample_by_spacing(&CPS, 2.0, 10_000);
        assert_eq!(pts[0], CPS[0]);
        assert_eq!(*pts.last().unwrap(), CPS[4]);
        let lens: Vec<f64> = pts.windows(2).map(|w| dist(&w[0], &w[1])).collect();
        assert!(
            lens.iter().all(|&l| l <= 2.0 + 1e-6),
            "max {}",
            lens.iter().cloned().fold(0.0, f64::max)
        );
    }
}
