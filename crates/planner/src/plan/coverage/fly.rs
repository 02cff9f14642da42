//! Flying a stretch of the lifted layout: transit to it, approach, the spray lines and turns, and
//! back up; the same assembly serves the straight-line energy estimate of the sortie split and the
//! real plan (transit legs flown straight where that verifies, else through the pipeline).

use super::around::around;
use super::reuse::Known;
use super::straight::straight;
use super::{Segment, SegmentKind};
use crate::plan::{plan, PlanResult};
use crate::scenario::PlanSpec;
use std::sync::atomic::AtomicBool;
use uavplan_core::coverage::follow::Lifted;
use uavplan_core::coverage::LegKind;
use uavplan_core::energy::Energy;
use uavplan_core::mission::Mission;
use uavplan_core::terrain::Terrain;
use uavplan_core::verify::verify_band;
use uavplan_optim::Observer;

/// A polyline under construction with its segments.
#[derive(Default)]
pub(super) struct Assembly {
    pub points: Vec<[f64; 3]>,
    pub segments: Vec<Segment>,
    /// False once a part failed its check.
    pub infeasible: bool,
}

impl Assembly {
    /// Appends `pts` (its first point equals the last one so far, except for the very first part).
    pub fn push(&mut self, kind: SegmentKind, pts: &[[f64; 3]]) {
        if pts.len() < 2 {
            return;
        }
        let from = self.points.len().saturating_sub(1);
        let skip = usize::from(!self.points.is_empty());
        self.points.extend_from_slice(&pts[skip..]);
        self.segments
            .push(Segment::new(kind, from, self.points.len() - 1));
    }

    /// Appends another assembly that starts where this one ends.
    pub fn append(&mut self, other: Assembly) {
        let off = self.points.len().saturating_sub(1);
        let skip = usize::from(!self.points.is_empty());
        self.points
            .extend_from_slice(&other.points[skip.min(other.points.len())..]);
        self.segments
            .extend(other.segments.into_iter().map(|s| Segment {
                from: s.from + off * skip,
                to: s.to + off * skip,
                ..s
            }));
        self.infeasible |= other.infeasible;
    }
}

/// A transit leg: its polyline and whether it verified; None when there is nothing to fly.
pub(super) type Leg = Result<Option<(Vec<[f64; 3]>, bool)>, String>;

/// How transit legs are made.
pub(super) trait Transits {
    /// The polyline `a → b` and whether it verified; None when there is nothing to fly.
    fn leg(&mut self, a: [f64; 3], b: [f64; 3]) -> Leg;
}

/// Straight lines (for the energy estimate only).
pub(super) struct Straight;

impl Transits for Straight {
    fn leg(&mut self, a: [f64; 3], b: [f64; 3]) -> Leg {
        Ok((uavplan_core::geom::dist(&a, &b) >= 1e-6).then(|| (vec![a, b], true)))
    }
}

/// Legs at `min_clearance_m`, kept in `results`: flown again ([`Known`]), else flown straight when
/// the straight line verifies ([`straight`]), else planned by the pipeline.
pub(super) struct Planned<'a> {
    pub spec: &'a PlanSpec,
    pub obs: &'a mut dyn Observer,
    pub cancel: &'a AtomicBool,
    pub known: &'a mut Known,
    pub results: Vec<PlanResult>,
}

impl Transits for Planned<'_> {
    fn leg(&mut self, a: [f64; 3], b: [f64; 3]) -> Leg {
        if uavplan_core::geom::dist(&a, &b) < 1e-6 {
            return Ok(None);
        }
        let spec = self.spec;
        let m = &spec.mission;
        let mission = Mission::new(&spec.terrain, a, b, m.min_clearance_m(), m.max_agl_m())
            .map_err(|e| {
                let why: Vec<String> = e.iter().map(|e| e.detail.clone()).collect();
                format!("transit leg to or from the field: {}", why.join("; "))
            })?;
        let sub = PlanSpec {
            mission,
            coverage: None,
            ..spec.clone()
        };
        let r = self.known.again(&sub).unwrap_or_else(|| {
            let r = (straight(&sub).or_else(|| around(&sub)))
                .unwrap_or_else(|| plan(&sub, self.obs, self.cancel));
            self.known.add(&sub, &r);
            r
        });
        let out = (r.waypoints.clone(), r.feasible);
        self.results.push(r);
        Ok(Some(out))
    }
}

/// One spray segment of a run: what sorties are made of.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Block {
    pub run: usize,
    pub seg: usize,
}

/// The segments `s0..=s1` of `l` widened by the overshoot flown just before and after them (a
/// line's lead-in and lead-out: a stretch that starts or ends a sortie still enters and leaves
/// its lines on a straight course).
fn with_overshoots(l: &Lifted, s0: usize, s1: usize) -> (usize, usize) {
    let over = |k: usize| l.segments.get(k).is_some_and(|s| s.0 == LegKind::Overshoot);
    (
        s0 - usize::from(s0 > 0 && over(s0 - 1)),
        s1 + usize::from(over(s1 + 1)),
    )
}

/// The lifted layout and what flying it needs.
pub(super) struct Field<'a> {
    pub spec: &'a PlanSpec,
    /// Stretches of the layout between detours, lifted.
    pub runs: &'a [Lifted],
    /// Every spray segment, in flight order.
    pub blocks: Vec<Block>,
    /// How far above the spray band the transit legs meet the field (m).
    pub up: f64,
    /// The band's floor (m above ground) that approaches must keep.
    pub floor: f64,
}

impl Field<'_> {
    /// The spray segments of `runs`, in order.
    pub fn blocks_of(runs: &[Lifted]) -> Vec<Block> {
        let mut out = Vec::new();
        for (run, l) in runs.iter().enumerate() {
            for (seg, s) in l.segments.iter().enumerate() {
                if s.0 == LegKind::Spray {
                    out.push(Block { run, seg });
                }
            }
        }
        out
    }

    /// Blocks `i..=j` as `(run, first segment, last segment)` stretches.
    fn parts(&self, i: usize, j: usize) -> Vec<(usize, usize, usize)> {
        let mut parts: Vec<(usize, usize, usize)> = Vec::new();
        for b in &self.blocks[i..=j] {
            match parts.last_mut() {
                Some(p) if p.0 == b.run => p.2 = b.seg,
                _ => parts.push((b.run, b.seg, b.seg)),
            }
        }
        parts
    }

    fn approach(&self, a: &mut Assembly, p: [[f64; 3]; 2]) {
        let v = verify_band(
            &self.spec.terrain,
            &p,
            self.floor,
            None,
            uavplan_core::verify::CHECK_BUDGET,
        );
        a.infeasible |= !v.feasible;
        a.push(SegmentKind::Approach, &p);
    }

    fn transit(
        a: &mut Assembly,
        t: &mut dyn Transits,
        from: [f64; 3],
        to: [f64; 3],
    ) -> Result<(), String> {
        if let Some((pts, ok)) = t.leg(from, to)? {
            a.infeasible |= !ok;
            a.push(SegmentKind::Transit, &pts);
        }
        Ok(())
    }

    /// Blocks `i..=j` flown from `from` and back to `to`: transit to above each stretch, down,
    /// along it, up, and on (between stretches: a detour around a zone).
    pub fn fly(
        &self,
        i: usize,
        j: usize,
        from: [f64; 3],
        to: [f64; 3],
        t: &mut dyn Transits,
    ) -> Result<Assembly, String> {
        let mut a = Assembly::default();
        a.points.push(from);
        let mut cur = from;
        for (run, s0, s1) in self.parts(i, j) {
            let l = &self.runs[run];
            let (s0, s1) = with_overshoots(l, s0, s1);
            let (p0, p1) = (l.points[l.segments[s0].1], l.points[l.segments[s1].2]);
            let lift = |p: [f64; 3]| [p[0], p[1], p[2] + self.up];
            Self::transit(&mut a, t, cur, lift(p0))?;
            self.approach(&mut a, [lift(p0), p0]);
            for &(kind, f, to) in &l.segments[s0..=s1] {
                let k = if kind == LegKind::Spray {
                    SegmentKind::Spray
                } else {
                    SegmentKind::Turn
                };
                a.push(k, &l.points[f..=to]);
            }
            self.approach(&mut a, [p1, lift(p1)]);
            cur = lift(p1);
        }
        Self::transit(&mut a, t, cur, to)?;
        Ok(a)
    }

    /// The energy of flying `pts` (taking off under its first point, landing under its last).
    pub fn energy(&self, pts: &[[f64; 3]]) -> Energy {
        let t = &self.spec.terrain;
        let agl = |p: &[f64; 3]| p[2] - t.height(p[0], p[1]);
        let (a, b) = (pts[0], pts[pts.len() - 1]);
        self.spec.vehicle.path_energy(pts, agl(&a), agl(&b))
    }
}
