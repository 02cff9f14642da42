//! SVG figures (plotters, SVG backend only): convergence curves, box plots, top views over terrain
//! contours and vertical profiles. Shared by `uavplan experiment` and the service's `plot.svg`.
//!
//! Every figure puts its title, legend and notes in a header above the chart, so nothing covers the
//! data. Convergence plots clip a penalty-dominated start (above 3 × the best cost the y axis stops
//! near the curve's median, see `frame::clip_cap`) and say so on the plot, rather than using a log
//! scale: the costs are metres plus penalties, and the differences that matter (tens of metres on a
//! kilometre) read best on a linear axis.

mod frame;
mod overlay;
mod spray;
mod terrain;
#[cfg(test)]
mod tests;
#[cfg(test)]
mod tests_spray;

use frame::{clip_cap, err, header, span, tick, Entry, Swatch};
pub use overlay::{AglBand, Overlay};
use plotters::prelude::*;
pub use spray::{classes, shade, turn, SortieLines, SHADE_OPACITY, TURNS};
pub use terrain::{profile, profile_datum, profile_with, top_view, top_view_with, Datum};
use uavplan_planner::plan::PlanResult;

type Res = Result<String, String>;

/// A horizontal mark across a line chart, with a dot at `x`.
struct Mark {
    label: String,
    x: f64,
    y: f64,
}

/// A line chart: named series, an optional top of the y axis (points above it are not drawn),
/// notes under the legend and an optional mark.
struct LineChart<'s> {
    title: &'s str,
    xlabel: &'s str,
    ylabel: &'s str,
    series: &'s [(String, Vec<(f64, f64)>)],
    y_cap: Option<f64>,
    notes: Vec<String>,
    mark: Option<Mark>,
}

/// Lines `(x, y)` per named series.
pub fn lines(title: &str, xlabel: &str, ylabel: &str, series: &[(String, Vec<(f64, f64)>)]) -> Res {
    draw_lines(&LineChart {
        title,
        xlabel,
        ylabel,
        series,
        y_cap: None,
        notes: Vec::new(),
        mark: None,
    })
}

fn draw_lines(c: &LineChart) -> Res {
    let cap = c.y_cap.unwrap_or(f64::INFINITY);
    let shown: Vec<Vec<(f64, f64)>> = c
        .series
        .iter()
        .map(|(_, p)| {
            let ok = |q: &&(f64, f64)| q.0.is_finite() && q.1.is_finite() && q.1 <= cap;
            p.iter().filter(ok).copied().collect()
        })
        .collect();
    // x spans every point, clipped ones too: the axis still starts at the first iteration.
    let all_x = c.series.iter().flat_map(|(_, p)| p.iter().map(|q| q.0));
    let (x0, x1) = span(all_x.chain(c.mark.as_ref().map(|m| m.x)));
    let (y0, y1) = span(
        shown
            .iter()
            .flatten()
            .map(|q| q.1)
            .chain(c.mark.as_ref().map(|m| m.y)),
    );
    let y1 = c.y_cap.unwrap_or(y1);
    let colour = |i: usize| Palette99::pick(i).to_rgba();
    let mut legend: Vec<Entry> = (c.series.iter().enumerate())
        .map(|(i, (n, _))| Entry::new(n.clone(), colour(i), Swatch::Line))
        .collect();
    if let Some(m) = &c.mark {
        legend.push(Entry::new(m.label.clone(), BLACK.to_rgba(), Swatch::Dashed));
    }
    let mut s = String::new();
    {
        let root = SVGBackend::with_string(&mut s, (900, 540)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let body = header(&root, c.title, &legend, &c.notes)?;
        let mut chart = ChartBuilder::on(&body)
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_desc(c.xlabel)
            .y_desc(c.ylabel)
            .x_label_formatter(&tick)
            .y_label_formatter(&tick)
            .draw()
            .map_err(err)?;
        for (i, pts) in shown.iter().enumerate() {
            let style = colour(i).stroke_width(2);
            chart
                .draw_series(LineSeries::new(pts.iter().copied(), style))
                .map_err(err)?;
        }
        if let Some(m) = &c.mark {
            let line = [(x0, m.y), (x1, m.y)];
            chart
                .draw_series(DashedLineSeries::new(line, 6, 4, BLACK.stroke_width(2)))
                .map_err(err)?;
            chart
                .draw_series(std::iter::once(Circle::new((m.x, m.y), 5, BLACK.filled())))
                .map_err(err)?;
        }
        root.present().map_err(err)?;
    }
    Ok(s)
}

/// What a plan returned, to mark on its optimizer's convergence curve.
pub struct Returned<'a> {
    /// The stage whose path was returned (`polish`, `optimize` or `route_seed`).
    pub stage: &'a str,
    /// Its cost on the optimizer's objective.
    pub cost: f64,
    /// Its verified length (m).
    pub length_m: f64,
    /// Whether the route seed was in the optimizer's initial population.
    pub seeded: bool,
}

/// The optimizer's best cost per iteration (`curve[i]` after iteration `i`, 0 = initialisation), with
/// the returned path's cost marked at the last iteration. A start that would flatten the rest (an
/// infeasible, penalty-dominated start) is clipped (`frame::clip_cap`) and a note on the plot says
/// what is off the chart.
pub fn convergence(title: &str, name: &str, curve: &[f64], returned: Option<&Returned>) -> Res {
    let pts: Vec<(f64, f64)> = (curve.iter().enumerate())
        .map(|(i, c)| (i as f64, *c))
        .filter(|p| p.1.is_finite())
        .collect();
    let cap = clip_cap(curve, returned.map(|r| r.cost));
    let mut notes = Vec::new();
    if let Some(cap) = cap {
        let above: Vec<&(f64, f64)> = pts.iter().filter(|p| p.1 > cap).collect();
        let last = above.iter().map(|p| p.0).fold(0.0, f64::max);
        let top = above.iter().map(|p| p.1).fold(cap, f64::max);
        notes.push(format!(
            "y axis clipped at {cap:.1}: penalties dominate iterations 0–{last} (up to {top:.3e}), above it"
        ));
    }
    let finite = || pts.iter().map(|p| p.1);
    let (lo, hi) = (
        finite().fold(f64::INFINITY, f64::min),
        finite().fold(f64::NEG_INFINITY, f64::max),
    );
    if pts.len() > 1 && hi - lo <= 1e-9 * hi.abs().max(1.0) {
        let why = if returned.is_some_and(|r| r.seeded) {
            ": its initial population held the route seed"
        } else {
            ""
        };
        notes.push(format!(
            "flat: the optimizer never improved on its initial best {lo:.1}{why}"
        ));
    }
    let mark = returned.map(|r| Mark {
        label: format!(
            "returned path ({}): cost {:.1}, length {:.1} m",
            r.stage, r.cost, r.length_m
        ),
        x: pts.last().map_or(0.0, |p| p.0),
        y: r.cost,
    });
    draw_lines(&LineChart {
        title,
        xlabel: "iteration",
        ylabel: "best cost (length + penalties)",
        series: &[(format!("{name}: optimizer best cost"), pts)],
        y_cap: cap,
        notes,
        mark,
    })
}

/// [`convergence`] of a finished plan, marking the path it returned.
pub fn plan_convergence(title: &str, r: &PlanResult) -> Res {
    let returned = Returned {
        stage: &r.chosen,
        cost: r.cost.total,
        length_m: r.length_m,
        seeded: (r.stages.iter()).any(|s| s.stage == "route_seed" && s.length_m.is_some()),
    };
    convergence(title, &r.algorithm, &r.convergence, Some(&returned))
}

/// One box per named group (quartiles, whiskers at min/max).
pub fn boxes(title: &str, ylabel: &str, groups: &[(String, Vec<f64>)]) -> Res {
    let mut s = String::new();
    {
        let root = SVGBackend::with_string(&mut s, (900, 540)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let (y0, y1) = span(groups.iter().flat_map(|(_, v)| v.iter().copied()));
        let names: Vec<String> = groups.iter().map(|g| g.0.clone()).collect();
        let n = groups.len() as i32;
        let body = header(&root, title, &[], &[])?;
        let mut chart = ChartBuilder::on(&body)
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d((0..n - 1).into_segmented(), y0 as f32..y1 as f32)
            .map_err(err)?;
        chart
            .configure_mesh()
            .y_desc(ylabel)
            .x_label_formatter(&|v| match v {
                SegmentValue::CenterOf(i) | SegmentValue::Exact(i) => {
                    names.get(*i as usize).cloned().unwrap_or_default()
                }
                SegmentValue::Last => String::new(),
            })
            .draw()
            .map_err(err)?;
        for (i, (_, v)) in groups.iter().enumerate() {
            if v.is_empty() {
                continue;
            }
            let q = Quartiles::new(v);
            chart
                .draw_series(std::iter::once(
                    Boxplot::new_vertical(SegmentValue::CenterOf(i as i32), &q)
                        .style(Palette99::pick(i)),
                ))
                .map_err(err)?;
        }
        root.present().map_err(err)?;
    }
    Ok(s)
}
