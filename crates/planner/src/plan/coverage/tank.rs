//! Splitting a spraying job (`mission.coverage.rate_l_ha`) into sorties: each ends when the liquid
//! (`vehicle.tank_l`) or the usable energy (`(1 − BATTERY_RESERVE) · battery_wh`) would run out,
//! whichever comes first, and may end in the middle of a line.
//!
//! A sortie is measured by `s`, the metres of (horizontal) spray line it flies from its first
//! block. Its stop is found on the *estimate* (transit legs as straight lines): `s` is at most
//! what the tank holds (`tank_l` over the litres per metre) and what is left; where the battery
//! binds first, the longest `s` within it is searched, first over whole lines, then by bisection
//! inside the line where it runs out. A stop inside a line *cuts* it: a new vertex on the line's
//! (verified) edge there, the resume point; the line becomes two blocks, and the next sortie
//! transits to the resume point and sprays on from it. The sortie is then planned for real (transit
//! legs through the pipeline) and measured ([`rates::energy`]: the multirotor model with the mass
//! draining, in wind); while it exceeds the usable energy, the search is redone with the budget
//! reduced by what the real transits cost more than the estimate. A stop that would leave less
//! than [`MIN_REST`] of a tank for the last sortie moves to half of what is left. Deterministic.
//!
//! With a prescription the spray blocks have different rates: `s` then counts each block's metres
//! weighted by its rate over the job's reference rate ([`Spraying::rate_l_ha`], the largest), so
//! that `s` stays proportional to the liquid; with a constant rate every weight is exactly 1.

use super::fly::{Assembly, Block, Field, Straight};
use super::rates::{self, Load};
use super::report::SegmentKind;
use super::reuse::Known;
use super::sorties::{planned, Flown};
use crate::plan::PlanResult;
use crate::scenario::spraying::Spraying;
use std::borrow::Cow;
use std::sync::atomic::AtomicBool;
use uavplan_core::coverage::follow::Lifted;
use uavplan_core::energy::{Energy, BATTERY_RESERVE};
use uavplan_optim::Observer;

/// Horizontal distance (m) within which a stop counts as a line's end (no cut).
const CUT_EPS_M: f64 = 1e-6;
/// The bisection inside a line stops at this width (m).
const BISECT_M: f64 = 1e-3;
/// A sortie that would leave less than this fraction of a tank's line for the last one stops
/// half-way through what is left instead: the last two share it, and no sortie flies out for a
/// sliver (the tank's small slack, 2 µm of line per sortie, would otherwise add up to one).
const MIN_REST: f64 = 0.01;
/// Most sorties a spraying job may have: each plans two transit legs through the pipeline, so a
/// tank or battery far too small for the field would otherwise keep a worker for hours.
pub const MAX_SORTIES: usize = 200;
/// How often one sortie is re-planned when its real transits cost more than the estimate.
const MAX_REPLANS: usize = 12;

fn horizontal(a: [f64; 3], b: [f64; 3]) -> f64 {
    (b[0] - a[0]).hypot(b[1] - a[1])
}

/// Horizontal length of block `b` (m).
fn block_len(runs: &[Lifted], b: Block) -> f64 {
    let l = &runs[b.run];
    let (_, from, to) = l.segments[b.seg];
    l.points[from..=to]
        .windows(2)
        .map(|w| horizontal(w[0], w[1]))
        .sum()
}

/// `runs` with block `b` cut `d` m (horizontal, `0 < d <` its length) from its start: a vertex on
/// the line's edge there (or the vertex already there), the block split into two spray segments.
pub(super) fn cut(runs: &[Lifted], b: Block, d: f64) -> Vec<Lifted> {
    let mut out = runs.to_vec();
    let l = &mut out[b.run];
    let (kind, from, to) = l.segments[b.seg];
    let (mut k, mut left) = (from, d);
    while k + 1 < to && left >= horizontal(l.points[k], l.points[k + 1]) {
        left -= horizontal(l.points[k], l.points[k + 1]);
        k += 1;
    }
    let at = if left <= CUT_EPS_M && k > from {
        k
    } else {
        let (p, q) = (l.points[k], l.points[k + 1]);
        let t = (left / horizontal(p, q)).min(1.0);
        l.points
            .insert(k + 1, std::array::from_fn(|c| p[c] + t * (q[c] - p[c])));
        for s in l.segments.iter_mut() {
            s.1 += usize::from(s.1 > k);
            s.2 += usize::from(s.2 > k);
        }
        k + 1
    };
    let end = l.segments[b.seg].2;
    l.segments[b.seg] = (kind, from, at);
    l.segments.insert(b.seg + 1, (kind, at, end));
    out
}

/// What a sortie needs besides the runs.
struct Job<'a> {
    field: &'a Field<'a>,
    sp: &'a Spraying,
}

impl Job<'_> {
    /// Litres per metre of block `b` relative to the reference rate (1 for a constant rate).
    fn weight(&self, runs: &[Lifted], b: Block) -> f64 {
        let l = &runs[b.run];
        let (_, from, to) = l.segments[b.seg];
        let (p, q) = (l.points[from], l.points[to]);
        let mid = [0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1])];
        self.sp.rate_at(mid) / self.sp.rate_l_ha
    }

    /// Block `b`'s share of a sortie's `s`: its horizontal length times its weight.
    fn load(&self, runs: &[Lifted], b: Block) -> f64 {
        block_len(runs, b) * self.weight(runs, b)
    }

    fn on<'r>(&'r self, runs: &'r [Lifted]) -> Field<'r> {
        Field {
            spec: self.field.spec,
            runs,
            blocks: Field::blocks_of(runs),
            up: self.field.up,
            floor: self.field.floor,
        }
    }

    /// The runs for a sortie from block `i` that stops after `s` m of spray line (block `j`
    /// cut if the stop is inside it), `j` (its last block) and whether it cut.
    fn stop<'r>(&self, runs: &'r [Lifted], i: usize, s: f64) -> (Cow<'r, [Lifted]>, usize, bool) {
        let blocks = Field::blocks_of(runs);
        let mut cum = 0.0;
        for (j, &b) in blocks.iter().enumerate().skip(i) {
            let len = self.load(runs, b);
            if s < cum + len - CUT_EPS_M {
                let d = s - cum;
                if d < CUT_EPS_M {
                    return (Cow::Borrowed(runs), j.saturating_sub(1).max(i), false);
                }
                return (Cow::Owned(cut(runs, b, d / self.weight(runs, b))), j, true);
            }
            cum += len;
        }
        (Cow::Borrowed(runs), blocks.len() - 1, false)
    }

    /// The estimated energy (Wh) of the sortie from block `i` and `base` that stops after `s` m.
    fn estimate(&self, runs: &[Lifted], i: usize, s: f64, base: [f64; 3]) -> Result<f64, String> {
        let (r, j, _) = self.stop(runs, i, s);
        let f = self.on(&r);
        let a = f.fly(i, j, base, f.spec.mission.goal(), &mut Straight)?;
        Ok(rates::energy(&f, self.sp, &a).0.total_wh)
    }

    /// The longest stop `s ≤ s_max` whose estimate is within `budget` Wh; 0 when none is.
    fn longest(
        &self,
        runs: &[Lifted],
        i: usize,
        base: [f64; 3],
        budget: f64,
        s_max: f64,
    ) -> Result<f64, String> {
        let fits =
            |s: f64| -> Result<bool, String> { Ok(self.estimate(runs, i, s, base)? <= budget) };
        if fits(s_max)? {
            return Ok(s_max);
        }
        let blocks = Field::blocks_of(runs);
        let mut ends = Vec::new();
        let mut cum = 0.0;
        for &b in &blocks[i..] {
            cum += self.load(runs, b);
            if cum >= s_max {
                break;
            }
            ends.push(cum);
        }
        let (mut lo_k, mut hi_k) = (0, ends.len()); // ends[..lo_k] fit, ends[hi_k..] do not
        while lo_k < hi_k {
            let mid = (lo_k + hi_k) / 2;
            if fits(ends[mid])? {
                lo_k = mid + 1;
            } else {
                hi_k = mid;
            }
        }
        let mut lo = if lo_k == 0 { 0.0 } else { ends[lo_k - 1] };
        let mut hi = ends.get(lo_k).copied().unwrap_or(s_max);
        while hi - lo > BISECT_M {
            let mid = 0.5 * (lo + hi);
            if fits(mid)? {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        Ok(lo)
    }
}

/// One sortie as flown.
struct Flight {
    /// The runs with the cut it made, if it ended inside a line.
    cut: Option<Vec<Lifted>>,
    /// Its last block.
    j: usize,
    asm: Assembly,
    legs: Vec<PlanResult>,
    energy: Energy,
    load: Load,
}

/// Why no sortie from block `i` fits the battery.
fn too_small(job: &Job, runs: &[Lifted], i: usize, base: [f64; 3]) -> String {
    let b = Field::blocks_of(runs)[i];
    let l = &runs[b.run];
    let p = l.points[l.segments[b.seg].1];
    let need = job.estimate(runs, i, BISECT_M, base).unwrap_or(f64::NAN);
    let battery_wh = job.sp.vehicle.battery_wh;
    format!(
        "#/vehicle/battery_wh = {battery_wh} Wh is too small: flying to the spray line at ({:.1}, {:.1}) and back needs {need:.1} Wh, so battery_wh must be at least {:.1} Wh with the {:.0} % reserve",
        p[0],
        p[1],
        need / (1.0 - BATTERY_RESERVE),
        BATTERY_RESERVE * 100.0
    )
}

/// Why the job needs more than [`MAX_SORTIES`] (`tanks`: how many tanks its liquid fills, ∞ when
/// the battery binds).
fn too_many(sp: &Spraying, tanks: f64) -> String {
    let why = if tanks.is_finite() {
        format!(
            "its liquid fills {tanks:.0} tanks of #/vehicle/tank_l = {} L",
            sp.vehicle.tank_l
        )
    } else {
        format!(
            "#/vehicle/battery_wh = {} Wh binds first",
            sp.vehicle.battery_wh
        )
    };
    format!("the job needs more than {MAX_SORTIES} sorties ({why}): give a larger tank or battery, a lower rate, or split the field")
}

/// The next sortie from block `i` and `base`.
fn sortie(
    job: &Job,
    runs: &[Lifted],
    i: usize,
    base: [f64; 3],
    (obs, cancel): (&mut dyn Observer, &AtomicBool),
    known: &mut Known,
) -> Result<Flight, String> {
    let v = &job.sp.vehicle;
    let usable = (1.0 - BATTERY_RESERVE) * v.battery_wh;
    let blocks = Field::blocks_of(runs);
    let left: f64 = blocks[i..].iter().map(|&b| job.load(runs, b)).sum();
    let tank_m = v.tank_l / job.sp.liquid_l(1.0);
    let mut s_max = left.min(tank_m - 2.0 * CUT_EPS_M);
    let mut extra = 0.0;
    for _ in 0..MAX_REPLANS {
        let mut s = job.longest(runs, i, base, usable - extra, s_max)?;
        if s < left && left - s < MIN_REST * tank_m {
            s = s.min(0.5 * left);
        }
        if s < BISECT_M {
            return Err(too_small(job, runs, i, base));
        }
        let (r, j, cut) = job.stop(runs, i, s);
        let f = job.on(&r);
        let (asm, legs) = planned(&f, i, j, base, (&mut *obs, cancel), known)?;
        let (energy, load) = rates::energy(&f, job.sp, &asm);
        if energy.total_wh <= usable {
            let cut = cut.then(|| r.into_owned());
            return Ok(Flight {
                cut,
                j,
                asm,
                legs,
                energy,
                load,
            });
        }
        extra = energy.total_wh - job.estimate(runs, i, s, base)?;
        s_max = s;
    }
    Err(format!("a sortie from spray block {i} stays above the usable {usable:.1} Wh after {MAX_REPLANS} re-plans of its transit legs"))
}

/// The spraying job in sorties.
pub(super) fn split(
    f: &Field,
    sp: &Spraying,
    obs: &mut dyn Observer,
    cancel: &AtomicBool,
) -> Result<Flown, String> {
    let job = Job { field: f, sp };
    let mut runs = f.runs.to_vec();
    let total: f64 = (f.blocks.iter()).map(|&b| job.load(&runs, b)).sum();
    let tanks = sp.liquid_l(total) / sp.vehicle.tank_l;
    if tanks > MAX_SORTIES as f64 {
        return Err(too_many(sp, tanks));
    }
    let mut flown = Flown::default();
    let mut known = Known::default();
    let mut base = f.spec.mission.start();
    let (mut i, mut resumes) = (0, false);
    while i < Field::blocks_of(&runs).len() {
        if flown.sorties.len() == MAX_SORTIES {
            return Err(too_many(sp, f64::INFINITY));
        }
        let mut s = sortie(&job, &runs, i, base, (&mut *obs, cancel), &mut known)?;
        rates::annotate(sp, &mut s.asm);
        let from = flown.asm.points.len().saturating_sub(1);
        let first = s.asm.segments.iter().find(|g| g.kind == SegmentKind::Spray);
        s.load.resume_at = first.filter(|_| resumes).map(|g| from + g.from);
        resumes = s.cut.is_some();
        if let Some(r) = s.cut {
            runs = r;
        }
        flown.asm.append(s.asm);
        flown
            .sorties
            .push((from, flown.asm.points.len() - 1, s.energy));
        flown.loads.push(s.load);
        flown.transits.extend(s.legs);
        i = s.j + 1;
        base = f.spec.mission.goal();
    }
    Ok(flown)
}
