//! The paper's peak terrain, Eq. 1: `Z(x, y) = Σ h_i · exp(−((x − x_i)/xs_i)² − ((y − y_i)/ys_i)²)`.

use super::{Extent, Grid, Terrain};

/// One Gaussian peak.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Peak {
    /// Centre `(x_i, y_i)`.
    pub center: [f64; 2],
    /// Height `h_i` (metres, ≥ 0).
    pub height: f64,
    /// Spread `(xs_i, ys_i)` (metres, > 0).
    pub spread: [f64; 2],
}

/// A validated sum of peaks on a box.
#[derive(Clone, Debug)]
pub struct Peaks {
    extent: Extent,
    peaks: Vec<Peak>,
}

/// Max of `2 r e^{−r²}` over r ≥ 0 (reached at r = 1/√2).
const GAUSS_SLOPE_MAX: f64 = 0.857_763_884_960_706_8;
/// Distance (in spreads) beyond which a peak's slope bound is the constant [`SLOPE_FAR_VALUE`].
const SLOPE_FAR: f64 = 6.0;
/// `2·6·e^{−36}`, rounded up.
const SLOPE_FAR_VALUE: f64 = 2.8e-15;
/// Fast-field spacing as a fraction of the narrowest spread (bilinear error ≈ h·(Δ/σ)²/4 ≈ h/1000).
const FIELD_CELLS_PER_SPREAD: f64 = 16.0;
/// Upper limit on fast-field nodes per axis (1024² × 8 B = 8 MiB).
const FIELD_MAX_NODES: usize = 1024;

impl Peaks {
    /// Builds a peak terrain. The request parser has validated every value.
    pub fn new(extent: Extent, peaks: Vec<Peak>) -> Self {
        assert!(
            peaks.iter().all(|p| p.spread[0] > 0.0 && p.spread[1] > 0.0),
            "peak spreads"
        );
        Self { extent, peaks }
    }

    /// The peaks.
    pub fn peaks(&self) -> &[Peak] {
        &self.peaks
    }
}

impl Terrain for Peaks {
    fn extent(&self) -> Extent {
        self.extent
    }

    fn height(&self, x: f64, y: f64) -> f64 {
        let x = x.clamp(0.0, self.extent.x);
        let y = y.clamp(0.0, self.extent.y);
        self.peaks
            .iter()
            .map(|p| {
                let u = (x - p.center[0]) / p.spread[0];
                let v = (y - p.center[1]) / p.spread[1];
                p.height * (-(u * u) - v * v).exp()
            })
            .sum()
    }

    /// Per peak, `|∇| = h e^{−r²} · 2·sqrt((u/xs)² + (v/ys)²) ≤ h · 2 r e^{−r²} / min(xs, ys)` with
    /// `r² = u² + v²`; `2 r e^{−r²}` falls for `r ≥ 1/√2`, so its maximum over the rectangle is taken at the
    /// rectangle's smallest `r` (or at the global maximum when that is below `1/√2`).
    fn slope_bound(&self, x0: f64, y0: f64, x1: f64, y1: f64) -> f64 {
        self.peaks
            .iter()
            .map(|p| {
                let du = (p.center[0].clamp(x0, x1) - p.center[0]) / p.spread[0];
                let dv = (p.center[1].clamp(y0, y1) - p.center[1]) / p.spread[1];
                let r = (du * du + dv * dv).sqrt();
                // 2r·e^{−r²} falls for r ≥ 1/√2, so beyond SLOPE_FAR its value at SLOPE_FAR bounds it.
                let f = if r <= std::f64::consts::FRAC_1_SQRT_2 {
                    GAUSS_SLOPE_MAX
                } else if r >= SLOPE_FAR {
                    SLOPE_FAR_VALUE
                } else {
                    2.0 * r * (-r * r).exp()
                };
                p.height * f / p.spread[0].min(p.spread[1])
            })
            .sum()
    }

    /// Samples Eq. 1 on a grid of spacing `min spread / 16`, using `exp(−u² − v²) = exp(−u²)·exp(−v²)`
    /// so that each node costs two multiplications per peak instead of an `exp`.
    fn fast_field(&self) -> Grid {
        let cell = self.feature_scale() / FIELD_CELLS_PER_SPREAD;
        let (rows, cols, d) = Grid::lattice(self.extent, cell, FIELD_MAX_NODES);
        let mut heights = vec![0.0; rows * cols];
        let mut ex = vec![0.0; cols];
        let mut ey = vec![0.0; rows];
        for p in &self.peaks {
            for (c, e) in ex.iter_mut().enumerate() {
                let u = (c as f64 * d - p.center[0]) / p.spread[0];
                *e = (-u * u).exp();
            }
            for (r, e) in ey.iter_mut().enumerate() {
                let v = (r as f64 * d - p.center[1]) / p.spread[1];
                *e = p.height * (-v * v).exp();
            }
            for (r, &wy) in ey.iter().enumerate() {
                if wy < 1e-12 {
                    continue;
                }
                let row = &mut heights[r * cols..(r + 1) * cols];
                for (h, &wx) in row.iter_mut().zip(&ex) {
                    *h += wy * wx;
                }
            }
        }
        Grid::new(rows, cols, d, self.extent.z, heights)
    }
    fn feature_scale(&self) -> f64 {
        let s = self
            .peaks
            .iter()
            .flat_map(|p| p.spread)
            .fold(f64::INFINITY, f64::min);
        if s.is_finite() {
            s
        } else {
            self.extent.x.max(self.extent.y)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn one_peak() -> Peaks {
        let e = Extent {
            x: 100.0,
            y: 100.0,
            z: 400.0,
        };
        Peaks::new(
            e,
            vec![Peak {
                center: [40.0, 50.0],
                height: 100.0,
                spread: [10.0, 5.0],
            }],
        )
    }

    #[test]
    fn height_at_a_peak_centre_is_its_height() {
        assert!((one_peak().height(40.0, 50.0) - 100.0).abs() < 1e-12);
    }

    #[test]
    fn height_one_spread_away_is_h_over_e() {
        let t = one_peak();
        let want = 100.0 * (-1.0f64).exp();
        assert!((t.height(50.0, 50.0) - want).abs() < 1e-12);
        assert!((t.height(40.0, 55.0) - want).abs() < 1e-12);
        // both axes: e^-2
        assert!((t.height(50.0, 55.0) - 100.0 * (-2.0f64).exp()).abs() < 1e-12);
    }

    #[test]
    fn slope_bound_is_never_below_a_numerical_gradient() {
        let t = one_peak();
        let h = 1e-5;
        for i in 0..50 {
            for j in 0..50 {
                let (x, y) = (20.0 + i as f64 * 0.8, 30.0 + j as f64 * 0.8);
                let gx = (t.height(x + h, y) - t.height(x - h, y)) / (2.0 * h);
                let gy = (t.height(x, y + h) - t.height(x, y - h)) / (2.0 * h);
                let b = t.slope_bound(x, y, x, y);
                assert!(
                    gx.hypot(gy) <= b * (1.0 + 1e-9) + 1e-9,
                    "({x},{y}) {} > {b}",
                    gx.hypot(gy)
                );
            }
        }
    }

    #[test]
    fn fast_field_agrees_with_exact_height_to_a_small_fraction_of_the_peak() {
        let t = one_peak();
        let f = t.fast_field();
        let mut worst: f64 = 0.0;
        for i in 0..400 {
            let (x, y) = (i as f64 * 0.2491, (i * 7 % 400) as f64 * 0.2503);
            worst = worst.max((f.height(x, y) - t.height(x, y)).abs());
        }
        assert!(worst < 0.2, "worst {worst}"); // 0.2 % of the 100 m peak
    }
}
