//! The path cost (paper Eqs. 16–20): `total = Vc + Tc + Dc + w_E·E`.
//!
//! The only place where geometry meets optimization: [`PathProblem`] implements
//! [`uavplan_optim::Objective`] by decoding a candidate into control points, sampling its B-spline at
//! precomputed parameters, and summing the terms in one pass with no allocation.
//!
//! - `Vc` (Eq. 18–19): length of the sampled polyline.
//! - `Tc` (Eq. 17): terrain term over the samples (except the two end points, which the mission
//!   validated). A sample violates when it is below terrain + clearance, or above terrain + `max_agl_m`.
//!   Graded (default): `Σ (VIOLATION + DEPTH_WEIGHT · depth)`. Indicator (the paper's form): `INDICATOR`
//!   once if any sample violates. READING P-2: the paper's "∞" is a large finite constant so that
//!   population updates never see `inf − inf`.
//! - `Dc` (Eq. 20): the same for samples outside the box (zero for any candidate within the bounds,
//!   by the convex-hull property of B-splines; kept for completeness).
//! - `Zc`: no-fly zones ([`crate::airspace`]), priced like `Tc`: a sample violates when it is inside a
//!   zone grown by the zone margin; its depth is the shortest way out (sideways, over or under).
//! - `E`: the energy estimate of [`crate::energy`] (weight 0 by default, so a feasible cost is the
//!   length, as the paper reports).
//!
//! With `collision: segments` ([`crate::cost_segments`]) `Tc` and `Zc` are charged per segment between
//! samples, at its deepest point, instead of per sample.
//!
//! Samples are taken on the terrain's fast field ([`crate::terrain::Terrain::fast_field`]); the
//! returned path is judged separately on the exact terrain by [`crate::verify`].

use crate::airspace::Airspace;
pub use crate::cost_segments::Collision;
use crate::energy::Vehicle;
use crate::mission::Mission;
use crate::path::bspline::{PowerForm, SplineBasis};
use crate::path::{PathCodec, MAX_CONTROL_POINTS};
use crate::terrain::{Extent, Grid, Terrain, TerrainModel};
use crate::via::Joints;
use std::sync::Arc;
use tally::{Samples, Tally, BLOCK};
use uavplan_optim::{Bounds, Objective};

/// Cost of one violating sample in graded mode.
pub const VIOLATION: f64 = 1.0e4;
/// Cost per metre of violation depth in graded mode.
pub const DEPTH_WEIGHT: f64 = 100.0;
/// Cost of any violation in indicator mode.
pub const INDICATOR: f64 = 1.0e8;
/// Fewest and most curve samples per evaluation.
pub const SAMPLES_RANGE: (usize, usize) = (64, 512);

/// How constraint violations are priced.
#[derive(
    Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize, utoipa::ToSchema,
)]
#[serde(rename_all = "snake_case")]
pub enum PenaltyMode {
    /// Per violating sample a large constant plus the depth (default).
    Graded,
    /// The paper's indicator: one large constant if anything violates.
    Indicator,
}

/// Weights of the cost terms.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CostWeights {
    /// Weight of the energy estimate per joule (0 = pure length, as in the paper).
    pub energy_per_j: f64,
    /// Penalty form.
    pub penalty: PenaltyMode,
    /// Where the terrain and zone terms look: at the samples or along the segments between them.
    pub collision: Collision,
}

impl Default for CostWeights {
    fn default() -> Self {
        Self {
            energy_per_j: 0.0,
            penalty: PenaltyMode::Graded,
            collision: Collision::Samples,
        }
    }
}

/// Every term of one evaluation.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize, utoipa::ToSchema)]
pub struct CostTerms {
    /// Vc: length of the sampled curve (m).
    pub length: f64,
    /// Tc: terrain (clearance and ceiling) penalty.
    pub terrain: f64,
    /// Dc: boundary penalty.
    pub boundary: f64,
    /// Zc: no-fly zone penalty.
    #[serde(default)]
    pub zones: f64,
    /// Via-point joint penalty (a leg leaving or arriving too far from the joint direction).
    #[serde(default)]
    pub joints: f64,
    /// Energy term `w_E · E` as added to the total.
    pub energy: f64,
    /// Energy estimate E of the sampled curve (J), whatever its weight.
    pub energy_j: f64,
    /// Violating samples.
    pub violations: u32,
    /// Total cost.
    pub total: f64,
}

/// The path-planning objective for one terrain, mission, vehicle and weighting. Cloning is cheap:
/// the height field is shared.
#[derive(Clone)]
pub struct PathProblem {
    codec: PathCodec,
    basis: SplineBasis,
    field: Arc<Grid>,
    extent: Extent,
    mission: Mission,
    vehicle: Vehicle,
    weights: CostWeights,
    bounds: Bounds,
    margin: f64,
    vertical_j: f64,
    airspace: Arc<Airspace>,
    /// Each zone's [`crate::airspace::Zone::polygon_box`], computed once.
    zone_boxes: Vec<Option<[f64; 4]>>,
    zone_margin: f64,
    joints: Joints,
    /// The field's [`Grid::height_range`] and the rounding tolerance of the skip test of
    /// [`PathProblem::terrain_block`].
    height_range: [f64; 2],
    skip_tol: f64,
    /// With `collision: segments`, the field's slope bound ([`crate::cost_segments::field_slope`]).
    segment_slope: Option<f64>,
}

/// The default number of curve samples: about four per narrowest terrain feature along the straight line.
pub fn auto_samples(terrain: &dyn Terrain, mission: &Mission) -> usize {
    let per = terrain.feature_scale() / 4.0;
    ((mission.straight_distance() / per).ceil() as usize).clamp(SAMPLES_RANGE.0, SAMPLES_RANGE.1)
}

impl PathProblem {
    /// A problem with `n` intermediate control points and `samples` curve samples.
    pub fn new(
        terrain: &TerrainModel,
        field: Arc<Grid>,
        mission: Mission,
        vehicle: Vehicle,
        weights: CostWeights,
        n: usize,
        samples: usize,
    ) -> Self {
        assert!(n <= MAX_CONTROL_POINTS);
        let codec = PathCodec::new(n, mission.start(), mission.goal());
        let extent = terrain.extent();
        let (lo, hi) = codec.bounds(&extent);
        let s = mission.start();
        let g = mission.goal();
        let start_agl = s[2] - terrain.height(s[0], s[1]);
        let goal_agl = g[2] - terrain.height(g[0], g[1]);
        let vertical_j = vehicle.vertical_j(start_agl, goal_agl);
        let height_range = field.height_range();
        let scale = 1.0 + height_range[0].abs() + height_range[1].abs() + extent.z.abs();
        let segment_slope = (weights.collision == Collision::Segments)
            .then(|| crate::cost_segments::field_slope(&field));
        Self {
            height_range,
            skip_tol: 1e-9 * (scale + mission.min_clearance_m().abs()),
            codec,
            basis: SplineBasis::new(n + 2, samples),
            field,
            extent,
            mission,
            vehicle,
            weights,
            bounds: Bounds::new(lo, hi),
            margin: 0.0,
            vertical_j,
            airspace: Arc::default(),
            zone_boxes: Vec::new(),
            zone_margin: 0.0,
            joints: Joints::default(),
            segment_slope,
        }
    }

    /// The same problem as one leg of a via mission: its end directions are priced (degrees beyond
    /// [`crate::via::LEG_COST_DEG`], like terrain depth).
    pub fn with_joints(mut self, joints: Joints) -> Self {
        self.joints = joints;
        self
    }

    /// The same problem keeping out of `airspace`'s zones by `zone_margin` metres (plus the polish
    /// margin) at every sample.
    pub fn with_airspace(mut self, airspace: Arc<Airspace>, zone_margin: f64) -> Self {
        self.zone_boxes = airspace.zones.iter().map(|z| z.polygon_box()).collect();
        self.airspace = airspace;
        self.zone_margin = zone_margin;
        self
    }

    /// The zone margin (without the polish margin).
    pub fn zone_margin(&self) -> f64 {
        self.zone_margin
    }

    /// Count and total depth of the zone violations of sample `q`.
    #[inline]
    fn zone_depth(&self, q: [f64; 3]) -> (u32, f64) {
        let m = self.zone_margin + self.margin;
        let (mut n, mut depth) = (0, 0.0);
        for (z, &bbox) in self.airspace.zones.iter().zip(&self.zone_boxes) {
            let d = z.depth_in_box(q, m, bbox);
            if d > 0.0 {
                n += 1;
                depth += d;
            }
        }
        (n, depth)
    }

    /// Requires `margin` extra metres of clearance (used by the polish stage).
    pub fn set_margin(&mut self, margin: f64) {
        self.margin = margin;
    }

    /// The same problem with a different number of samples.
    pub fn with_samples(mut self, samples: usize) -> Self {
        self.basis = SplineBasis::new(self.codec.m(), samples);
        self
    }

    /// The decision-vector codec.
    pub fn codec(&self) -> &PathCodec {
        &self.codec
    }
    /// The mission.
    pub fn mission(&self) -> &Mission {
        &self.mission
    }
    /// The vehicle.
    pub fn vehicle(&self) -> &Vehicle {
        &self.vehicle
    }
    /// The fast height field.
    pub fn field(&self) -> &Grid {
        &self.field
    }
    /// Curve samples per evaluation.
    pub fn samples(&self) -> usize {
        self.basis.samples()
    }

    /// All terms for candidate `x`: the curve is evaluated block by block into a buffer (the
    /// thread's, [`scratch`]), and each block is summed term by term (tight loops, little live state).
    pub fn terms(&self, x: &[f64]) -> CostTerms {
        scratch::with(|buffers| self.terms_in(x, buffers))
    }

    fn terms_in(&self, x: &[f64], buffers: &mut scratch::Scratch) -> CostTerms {
        let scratch::Scratch {
            polygon,
            block,
            steps,
            located,
        } = buffers;
        let cps = self.codec.decode(x, polygon);
        let inside = self.bounds.contains(x);
        let mut t = Tally::new(cps[0]);
        let mut form = PowerForm::new();
        let last = self.basis.samples() - 1;
        let mut s = 1;
        while s < last {
            let e = (s + BLOCK).min(last);
            let [x, y, z] = &mut *block;
            let n = e - s;
            self.basis
                .fill(cps, s, [&mut x[..n], &mut y[..n], &mut z[..n]], &mut form);
            let pts = [&x[..n], &y[..n], &z[..n]];
            t.path(pts, steps);
            if self.segment_slope.is_none() {
                self.terrain_block(pts, &mut t, located);
                if !self.airspace.is_empty() {
                    self.zone_block(pts, &mut t);
                }
            }
            // Convex hull property: a polygon inside the box gives a curve inside the box, so the
            // boundary term is only computed for candidates that leave the bounds.
            if !inside {
                self.boundary_block(pts, &mut t);
            }
            s = e;
        }
        let goal = cps[cps.len() - 1];
        t.path([&goal[0..1], &goal[1..2], &goal[2..3]], steps);
        if let Some(slope) = self.segment_slope {
            self.segments_charge(cps, slope, &mut t);
        }
        self.price(cps, &t)
    }

    /// `collision: segments`: the terrain and zone terms charged along every segment between
    /// samples ([`crate::cost_segments`]), in place of the per-sample terms.
    fn segments_charge(&self, cps: &[[f64; 3]], slope: f64, t: &mut Tally) {
        let clearance = self.mission.min_clearance_m() + self.margin;
        let ceiling = self.mission.max_agl_m();
        let m = self.zone_margin + self.margin;
        let c = crate::cost_segments::SegmentModel::new(slope, clearance, ceiling, m).charge(
            &self.field,
            &self.airspace,
            cps[0],
            self.basis.interior_points(cps),
            cps[cps.len() - 1],
        );
        (t.t_count, t.t_depth, t.z_count, t.z_depth) = c.into();
    }

    /// The terrain term of a block of samples. A sample above the field's highest node plus the
    /// clearance, and below its lowest node plus the ceiling, cannot violate, nor one likewise clear
    /// of its tile's nodes ([`crate::terrain::Tiles`]): its lookup is skipped (the tolerance covers
    /// rounding), so the sum is exactly the one of looking up every sample.
    #[inline]
    fn terrain_block(&self, pts: Samples, t: &mut Tally, located: &mut terrain::Scratch) {
        let clearance = self.mission.min_clearance_m() + self.margin;
        let ceiling = self.mission.max_agl_m().unwrap_or(f64::INFINITY);
        let [low, high] = self.height_range;
        let skip = terrain::Skip {
            field: (
                high + clearance + self.skip_tol,
                low + ceiling - self.skip_tol,
            ),
            tile: (clearance + self.skip_tol, ceiling - self.skip_tol),
        };
        let (n, depth) = terrain::violations(&self.field, pts, clearance, ceiling, &skip, located);
        t.t_count += n;
        t.t_depth += depth;
    }

    fn zone_block(&self, pts: Samples, t: &mut Tally) {
        for q in tally::points(pts) {
            let (n, d) = self.zone_depth(q);
            t.z_count += n;
            t.z_depth += d;
        }
    }

    fn boundary_block(&self, pts: Samples, t: &mut Tally) {
        let e = self.extent;
        for q in tally::points(pts) {
            let out = (-q[0]).max(q[0] - e.x).max(0.0)
                + (-q[1]).max(q[1] - e.y).max(0.0)
                + (-q[2]).max(q[2] - e.z).max(0.0);
            if out > 0.0 {
                t.b_count += 1;
                t.b_depth += out;
            }
        }
    }

    /// Prices the tallied violations and adds the joint and energy terms.
    fn price(&self, cps: &[[f64; 3]], t: &Tally) -> CostTerms {
        let price = |count: u32, depth: f64| match self.weights.penalty {
            PenaltyMode::Graded => count as f64 * VIOLATION + DEPTH_WEIGHT * depth,
            PenaltyMode::Indicator if count > 0 => INDICATOR,
            PenaltyMode::Indicator => 0.0,
        };
        let terrain = price(t.t_count, t.t_depth);
        let boundary = price(t.b_count, t.b_depth);
        let zones = price(t.z_count, t.z_depth);
        let joints = if self.joints.is_free() {
            0.0
        } else {
            let e = self.joints.excess_deg(cps, crate::via::LEG_COST_DEG);
            price((e > 0.0) as u32, e)
        };
        let length = t.length;
        let energy_j = self.vehicle.cruise_power_w() * length / self.vehicle.cruise_speed_mps()
            + self.vertical_j
            + self.vehicle.weight_n() * t.climb;
        let energy = self.weights.energy_per_j * energy_j;
        CostTerms {
            length,
            terrain,
            boundary,
            zones,
            joints,
            energy,
            energy_j,
            violations: t.t_count + t.b_count + t.z_count + (joints > 0.0) as u32,
            total: length + terrain + boundary + zones + joints + energy,
        }
    }
}

impl Objective for PathProblem {
    fn dim(&self) -> usize {
        self.codec.dim()
    }
    fn bounds(&self) -> &Bounds {
        &self.bounds
    }
    #[inline]
    fn cost(&self, x: &[f64]) -> f64 {
        self.terms(x).total
    }
}

mod scratch;
mod tally;
mod terrain;
#[cfg(test)]
mod tests;
