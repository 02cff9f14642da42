//! Splitting a coverage mission into sorties for `vehicle.battery_wh`.
//!
//! A sortie takes off at its base, flies a run of consecutive spray lines (with their turns and any
//! detours) and lands at the mission's end (`end`, else `start`); the next one takes off there and
//! resumes at the next spray line. Each sortie may use at most `(1 − BATTERY_RESERVE) · battery_wh`
//! by the energy model ([`uavplan_core::energy`]: cruise over the flown length, climb work, vertical take-off
//! and landing).
//!
//! Greedy, deterministic: the next sortie takes as many lines as the *estimate* allows (transit legs
//! as straight lines), then it is planned for real (transit legs through the pipeline) and measured;
//! while it exceeds the budget, lines are dropped from its end (the estimate corrected by what the
//! real transits cost more). A sortie of one line that still exceeds the budget is an error naming
//! the capacity needed.

use super::fly::{Assembly, Field, Planned, Straight};
use super::reuse::Known;
use crate::plan::PlanResult;
use std::sync::atomic::AtomicBool;
use uavplan_core::energy::{Energy, BATTERY_RESERVE};
use uavplan_optim::Observer;

/// The whole mission as flown.
#[derive(Default)]
pub(super) struct Flown {
    pub asm: Assembly,
    /// `(first waypoint, last waypoint, energy)` of each sortie.
    pub sorties: Vec<(usize, usize, Energy)>,
    /// The transit legs' pipeline results, in flight order.
    pub transits: Vec<PlanResult>,
    /// A spraying job's load of each sortie (empty without `rate_l_ha`).
    pub loads: Vec<super::rates::Load>,
}

/// Plans blocks `i..=j` from `base` for real (legs in `known` flown again, new ones added).
pub(super) fn planned(
    f: &Field,
    i: usize,
    j: usize,
    base: [f64; 3],
    (obs, cancel): (&mut dyn Observer, &AtomicBool),
    known: &mut Known,
) -> Result<(Assembly, Vec<PlanResult>), String> {
    let mut t = Planned {
        spec: f.spec,
        obs,
        cancel,
        known,
        results: Vec::new(),
    };
    let a = f.fly(i, j, base, f.spec.mission.goal(), &mut t)?;
    Ok((a, t.results))
}

fn estimate(f: &Field, i: usize, j: usize, base: [f64; 3]) -> Result<f64, String> {
    let a = f.fly(i, j, base, f.spec.mission.goal(), &mut Straight)?;
    Ok(f.energy(&a.points).total_wh)
}

/// The last block `j ≥ i` whose sortie from `base` the estimate (plus `extra` Wh) keeps within
/// `usable`, searching down from `hi`.
fn fit(
    f: &Field,
    i: usize,
    hi: usize,
    base: [f64; 3],
    usable: f64,
    extra: f64,
) -> Result<usize, String> {
    let mut j = hi;
    while j > i && estimate(f, i, j, base)? + extra > usable {
        j -= 1;
    }
    Ok(j)
}

/// The mission in sorties (one when `battery_wh` is None).
pub(super) fn split(
    f: &Field,
    battery_wh: Option<f64>,
    obs: &mut dyn Observer,
    cancel: &AtomicBool,
) -> Result<Flown, String> {
    let n = f.blocks.len();
    let mut flown = Flown::default();
    let mut known = Known::default();
    let mut base = f.spec.mission.start();
    let mut i = 0;
    while i < n {
        let (a, legs, e) = match battery_wh {
            None => {
                let (a, legs) = planned(f, 0, n - 1, base, (obs, cancel), &mut known)?;
                let e = f.energy(&a.points);
                (a, legs, e)
            }
            Some(b) => sortie(f, i, base, b, (obs, cancel), &mut known)?,
        };
        let j = i + blocks_in(&a);
        let from = flown.asm.points.len().saturating_sub(1);
        flown.asm.append(a);
        flown.sorties.push((from, flown.asm.points.len() - 1, e));
        flown.transits.extend(legs);
        i = j;
        base = f.spec.mission.goal();
    }
    Ok(flown)
}

/// How many blocks an assembly starting at block `i` sprays (its spray segments).
fn blocks_in(a: &Assembly) -> usize {
    a.segments
        .iter()
        .filter(|s| s.kind == super::SegmentKind::Spray)
        .count()
}

/// The next sortie from block `i`: `(assembly, transit results, energy)`.
fn sortie(
    f: &Field,
    i: usize,
    base: [f64; 3],
    battery_wh: f64,
    (obs, cancel): (&mut dyn Observer, &AtomicBool),
    known: &mut Known,
) -> Result<(Assembly, Vec<PlanResult>, Energy), String> {
    let usable = (1.0 - BATTERY_RESERVE) * battery_wh;
    let mut j = fit(f, i, f.blocks.len() - 1, base, usable, 0.0)?;
    loop {
        let (a, legs) = planned(f, i, j, base, (&mut *obs, cancel), known)?;
        let e = f.energy(&a.points);
        if e.total_wh <= usable {
            return Ok((a, legs, e));
        }
        if j == i {
            let p = a.points[a
                .segments
                .iter()
                .find(|s| s.kind == super::SegmentKind::Spray)
                .map_or(0, |s| s.from)];
            return Err(format!(
                "#/vehicle/battery_wh = {battery_wh} Wh is too small: the sortie to the spray line starting at ({:.1}, {:.1}) and back needs {:.1} Wh, so battery_wh must be at least {:.1} Wh with the {:.0} % reserve",
                p[0],
                p[1],
                e.total_wh,
                e.total_wh / (1.0 - BATTERY_RESERVE),
                BATTERY_RESERVE * 100.0
            ));
        }
        let extra = (e.total_wh - estimate(f, i, j, base)?).max(0.0);
        j = fit(f, i, j - 1, base, usable, extra)?;
    }
}
