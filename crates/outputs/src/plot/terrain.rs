//! Figures over terrain: the top view (contours and paths) and the vertical profile.

use super::frame::{err, header, span, tick, Area, Entry, Swatch};
use super::overlay::{AglBand, Chart, Overlay, SPRAY};
use super::Res;
use plotters::prelude::*;
use uavplan_core::geom::dist;
use uavplan_core::terrain::{Extent, Terrain, TerrainModel};
use uavplan_planner::scenario::PlanSpec;

/// Heights of `terrain` on an `n × n` sampling of its extent, with None where there is no data.
struct Sampling {
    n: usize,
    step: (f64, f64),
    h: Vec<Option<f64>>,
}

impl Sampling {
    fn of(terrain: &dyn Terrain, n: usize) -> Self {
        let e = terrain.extent();
        let step = (e.x / (n - 1) as f64, e.y / (n - 1) as f64);
        let h = (0..n * n)
            .map(|k| {
                let p = [(k % n) as f64 * step.0, (k / n) as f64 * step.1];
                terrain
                    .nodata_along(p, p)
                    .is_none()
                    .then(|| terrain.height(p[0], p[1]))
            })
            .collect();
        Self { n, step, h }
    }

    /// Lowest and highest sampled height with data.
    fn range(&self) -> Option<(f64, f64)> {
        let v = self.h.iter().flatten();
        let lo = v.clone().copied().fold(f64::INFINITY, f64::min);
        let hi = v.copied().fold(f64::NEG_INFINITY, f64::max);
        (lo <= hi).then_some((lo, hi))
    }

    /// The sampling cells one of whose corners has no data, as rectangles.
    fn nodata_cells(&self) -> Vec<[(f64, f64); 2]> {
        let (n, (dx, dy)) = (self.n, self.step);
        let mut out = Vec::new();
        for r in 0..n - 1 {
            for c in 0..n - 1 {
                let idx = [
                    r * n + c,
                    r * n + c + 1,
                    (r + 1) * n + c,
                    (r + 1) * n + c + 1,
                ];
                if idx.iter().any(|&k| self.h[k].is_none()) {
                    let (x, y) = (c as f64 * dx, r as f64 * dy);
                    out.push([(x, y), (x + dx, y + dy)]);
                }
            }
        }
        out
    }
}

/// One contour segment: its height and its two ends.
type ContourSegment = (f64, [(f64, f64); 2]);

/// The contour levels: lowest, highest and spacing.
type Levels = (f64, f64, f64);

/// Contour segments at `levels` heights evenly between the lowest and highest sampled ground, by
/// marching squares (cells without data are skipped); with the levels' range and spacing.
fn contours(s: &Sampling, levels: usize) -> (Vec<ContourSegment>, Option<Levels>) {
    let Some((lo, hi)) = s.range().filter(|(lo, hi)| hi > lo) else {
        return (Vec::new(), None);
    };
    let (n, (dx, dy)) = (s.n, s.step);
    let every = (hi - lo) / (levels + 1) as f64;
    let mut out = Vec::new();
    for l in 1..=levels {
        let lv = lo + every * l as f64;
        for r in 0..n - 1 {
            for c in 0..n - 1 {
                let corners = [(c, r), (c + 1, r), (c + 1, r + 1), (c, r + 1)];
                let Some(val) = corners
                    .iter()
                    .map(|&(x, y)| s.h[y * n + x])
                    .collect::<Option<Vec<f64>>>()
                else {
                    continue;
                };
                let mut pts = Vec::with_capacity(4);
                for k in 0..4 {
                    let (a, b) = (val[k], val[(k + 1) % 4]);
                    if (a < lv) != (b < lv) {
                        let t = (lv - a) / (b - a);
                        let (p, q) = (corners[k], corners[(k + 1) % 4]);
                        pts.push((
                            (p.0 as f64 + t * (q.0 as f64 - p.0 as f64)) * dx,
                            (p.1 as f64 + t * (q.1 as f64 - p.1 as f64)) * dy,
                        ));
                    }
                }
                for pair in pts.chunks(2) {
                    if pair.len() == 2 {
                        out.push((lv, [pair[0], pair[1]]));
                    }
                }
            }
        }
    }
    (out, Some((lo + every, hi - every, every)))
}

/// Legend entries of the terrain: the contour levels (first, last, spacing) and, when there is
/// any, nodata in `nodata_fill`.
fn terrain_legend(
    levels: Option<(f64, f64, f64)>,
    nodata: bool,
    nodata_fill: RGBColor,
) -> Vec<Entry> {
    let label = match levels {
        Some((a, b, every)) => {
            // one significant digit of the spacing after the point at most
            let d = (1.0 - every.log10().floor()).clamp(0.0, 6.0) as usize;
            format!("terrain contours {a:.d$} to {b:.d$} m, every {every:.d$} m (darker = higher)")
        }
        None => "terrain contours (flat: none)".to_string(),
    };
    let mut out = vec![Entry::new(
        label,
        RGBColor(120, 120, 120).to_rgba(),
        Swatch::Line,
    )];
    if nodata {
        out.push(Entry::new(
            "no data (not flyable)",
            nodata_fill.to_rgba(),
            Swatch::Band,
        ));
    }
    out
}

/// Top view: terrain contours and each named path (x east, y north), start ● and goal ■.
pub fn top_view(title: &str, terrain: &dyn Terrain, paths: &[(String, Vec<[f64; 3]>)]) -> Res {
    top_view_with(title, terrain, paths, &Overlay::default())
}

/// [`top_view`] with zones, via points, a field and spray lines, a prescription's zones and the
/// sorties drawn over the terrain.
pub fn top_view_with(
    title: &str,
    terrain: &dyn Terrain,
    paths: &[(String, Vec<[f64; 3]>)],
    overlay: &Overlay,
) -> Res {
    let e = terrain.extent();
    let mut legend = path_legend(paths, overlay);
    let sampling = Sampling::of(terrain, 80);
    let (segs, levels) = contours(&sampling, 8);
    let nodata = sampling.nodata_cells();
    let nodata_fill = RGBColor(235, 190, 190);
    legend.extend(terrain_legend(levels, !nodata.is_empty(), nodata_fill));
    legend.extend(overlay.legend());
    let mut s = String::new();
    {
        let root = SVGBackend::with_string(&mut s, (760, 760)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let body = header(&root, title, &legend, &[])?;
        let mut chart = ChartBuilder::on(&body)
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(50)
            .build_cartesian_2d(0.0..e.x, 0.0..e.y)
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_desc("x (m, east)")
            .y_desc("y (m, north)")
            .x_label_formatter(&tick)
            .y_label_formatter(&tick)
            .disable_mesh()
            .draw()
            .map_err(err)?;
        chart
            .draw_series(
                nodata
                    .iter()
                    .map(|r| Rectangle::new(*r, nodata_fill.filled())),
            )
            .map_err(err)?;
        let (lo, hi) = levels.map_or((0.0, 1.0), |(a, b, _)| (a, b.max(a + 1e-9)));
        chart
            .draw_series(segs.iter().map(|(lv, [a, b])| {
                let g = (200.0 - 150.0 * (lv - lo) / (hi - lo)) as u8;
                PathElement::new(vec![*a, *b], RGBColor(g, g, g).stroke_width(1))
            }))
            .map_err(err)?;
        overlay.draw_under(&mut chart, &e)?;
        draw_paths(&mut chart, paths, !overlay.sorties.is_empty())?;
        draw_ends(&mut chart, paths, &e)?;
        overlay.draw_over(&mut chart)?;
        root.present().map_err(err)?;
    }
    Ok(s)
}

/// A path's colour in the top view and the profile.
fn path_colour(i: usize) -> RGBAColor {
    Palette99::pick(i).to_rgba()
}

/// Legend entries of the paths, start and goal; the first path's in the sorties' grey when the
/// sorties draw it.
fn path_legend(paths: &[(String, Vec<[f64; 3]>)], overlay: &Overlay) -> Vec<Entry> {
    let sortied = !overlay.sorties.is_empty();
    let mut legend: Vec<Entry> = (paths.iter().enumerate())
        .map(|(i, (n, _))| match i == 0 && sortied {
            true => Entry::new(
                format!("{n}, by sortie (below)"),
                RGBColor(90, 90, 90).to_rgba(),
                Swatch::Dashed,
            ),
            false => Entry::new(n.clone(), path_colour(i), Swatch::Line),
        })
        .collect();
    if !paths.is_empty() {
        legend.push(Entry::new("start", BLACK.to_rgba(), Swatch::Dot));
        legend.push(Entry::new("goal", BLACK.to_rgba(), Swatch::Square));
    }
    legend
}

/// Each path in its colour, but the first when `sortied` (the sorties draw it).
fn draw_paths(
    chart: &mut Chart,
    paths: &[(String, Vec<[f64; 3]>)],
    sortied: bool,
) -> Result<(), String> {
    for (i, (_, p)) in paths.iter().enumerate().skip(usize::from(sortied)) {
        let line = p.iter().map(|q| (q[0], q[1])).collect::<Vec<_>>();
        chart
            .draw_series(std::iter::once(PathElement::new(
                line,
                path_colour(i).stroke_width(2),
            )))
            .map_err(err)?;
    }
    Ok(())
}

/// The first path's start ● and goal ■.
fn draw_ends(
    chart: &mut Chart,
    paths: &[(String, Vec<[f64; 3]>)],
    e: &Extent,
) -> Result<(), String> {
    let Some((a, b)) = paths.first().and_then(|(_, p)| p.first().zip(p.last())) else {
        return Ok(());
    };
    let (hx, hy) = (e.x * 0.008, e.y * 0.008);
    let goal = [(b[0] - hx, b[1] - hy), (b[0] + hx, b[1] + hy)];
    chart
        .draw_series(std::iter::once(Circle::new(
            (a[0], a[1]),
            6,
            BLACK.filled(),
        )))
        .map_err(err)?;
    chart
        .draw_series(std::iter::once(Rectangle::new(goal, BLACK.filled())))
        .map_err(err)?;
    Ok(())
}

/// Distance flown, altitude and terrain height under each point of `p`.
fn along(terrain: &dyn Terrain, p: &[[f64; 3]]) -> Vec<(f64, f64, f64)> {
    let mut d = 0.0;
    p.iter()
        .enumerate()
        .map(|(i, q)| {
            if i > 0 {
                d += dist(&p[i - 1], q);
            }
            (d, q[2], terrain.height(q[0], q[1]))
        })
        .collect()
}

/// What the heights of a profile are; the y axis says which.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Datum {
    /// The local z (an analytic or JSON grid terrain without `mission.origin`).
    Local,
    /// AMSL: local z + `mission.origin.alt_m` (this value), the datum of every export.
    Origin(f64),
    /// A DEM's own heights: its vertical datum (AMSL for usual DEMs), as in `waypoints_wgs84`.
    Dem,
}

/// The heights a profile plot of `spec` shows: a stored terrain's own (its vertical datum), else
/// AMSL through `mission.origin`, else the local z.
pub fn profile_datum(spec: &PlanSpec) -> Datum {
    match (&spec.terrain, spec.origin) {
        (TerrainModel::Raster(_), _) => Datum::Dem,
        (_, Some(o)) => Datum::Origin(o.alt_m),
        (_, None) => Datum::Local,
    }
}

/// Vertical profile: altitude along each path against the distance flown, the terrain under it
/// shaded in the same colour and, when `clearance > 0`, terrain + clearance dashed, in the heights
/// `datum` names.
pub fn profile(
    title: &str,
    terrain: &dyn Terrain,
    paths: &[(String, Vec<[f64; 3]>)],
    clearance: f64,
    datum: Datum,
) -> Res {
    profile_with(title, terrain, paths, clearance, datum, None)
}

/// [`profile`] with a coverage mission's spray band shaded over its spray segments.
pub fn profile_with(
    title: &str,
    terrain: &dyn Terrain,
    paths: &[(String, Vec<[f64; 3]>)],
    clearance: f64,
    datum: Datum,
    band: Option<&AglBand>,
) -> Res {
    let base = match datum {
        Datum::Origin(a) => a,
        _ => 0.0,
    };
    let prof: Vec<Vec<(f64, f64, f64)>> = (paths.iter())
        .map(|(_, p)| {
            along(terrain, p)
                .into_iter()
                .map(|q| (q.0, q.1 + base, q.2 + base))
                .collect()
        })
        .collect();
    let colour = |i: usize| Palette99::pick(i).to_rgba();
    let mut legend: Vec<Entry> = (paths.iter().enumerate())
        .map(|(i, (n, _))| Entry::new(n.clone(), colour(i), Swatch::Line))
        .collect();
    let each = if paths.len() > 1 {
        " (in each path's colour)"
    } else {
        ""
    };
    let c0 = colour(0);
    legend.push(Entry::new(
        format!("terrain under the path{each}"),
        c0.mix(0.2),
        Swatch::Band,
    ));
    if clearance > 0.0 {
        let name = format!("terrain + min clearance {clearance} m{each}");
        legend.push(Entry::new(name, c0.mix(0.6), Swatch::Dashed));
    }
    if let Some(b) = band {
        let name = format!("spray band {}–{} m above the ground", b.lo, b.hi);
        legend.push(Entry::new(name, SPRAY.mix(0.35), Swatch::Band));
    }
    let (ylabel, note) = match datum {
        Datum::Origin(a) => (
            "altitude AMSL (m)",
            format!("altitude AMSL = local z + mission.origin.alt_m ({a} m), as in every export"),
        ),
        Datum::Local => (
            "local z (m)",
            "heights are the local z (m above the terrain datum): the mission has no origin"
                .to_string(),
        ),
        Datum::Dem => (
            "altitude (m, DEM vertical datum)",
            "heights in the DEM's vertical datum (AMSL for usual DEMs), as in waypoints_wgs84 and every export"
                .to_string(),
        ),
    };
    // A DEM's heights sit far above 0: the axis starts a little under the lowest ground instead.
    let floor = match datum {
        Datum::Dem => {
            let (lo, hi) = span(prof.iter().flatten().flat_map(|q| [q.1, q.2]));
            lo - 0.05 * (hi - lo).max(1.0)
        }
        _ => base,
    };
    let mut s = String::new();
    {
        let root = SVGBackend::with_string(&mut s, (900, 520)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let body = header(&root, title, &legend, &[note])?;
        let chart = draw_profile(&body, &prof, clearance, floor, ylabel)?;
        if let (Some(b), Some(first)) = (band, prof.first()) {
            draw_band(chart, first, b)?;
        }
        root.present().map_err(err)?;
    }
    Ok(s)
}

type ProfileChart<'a, 'b> = ChartContext<
    'a,
    SVGBackend<'b>,
    Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
>;

/// The spray band over each of its spans of `v` (distance, altitude, ground).
fn draw_band(mut chart: ProfileChart, v: &[(f64, f64, f64)], b: &AglBand) -> Result<(), String> {
    for &(from, to) in &b.spans {
        let Some(part) = v.get(from..=to) else {
            continue;
        };
        let mut ring: Vec<(f64, f64)> = part.iter().map(|q| (q.0, q.2 + b.hi)).collect();
        ring.extend(part.iter().rev().map(|q| (q.0, q.2 + b.lo)));
        chart
            .draw_series(std::iter::once(Polygon::new(
                ring,
                SPRAY.mix(0.35).filled(),
            )))
            .map_err(err)?;
    }
    Ok(())
}

fn draw_profile<'a, 'b>(
    body: &'a Area<'b>,
    prof: &[Vec<(f64, f64, f64)>],
    clearance: f64,
    base: f64,
    ylabel: &str,
) -> Result<ProfileChart<'a, 'b>, String> {
    let (x0, x1) = span(prof.iter().flatten().map(|q| q.0));
    let (_, y1) = span(prof.iter().flatten().flat_map(|q| [q.1, q.2 + clearance]));
    let mut chart = ChartBuilder::on(body)
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(x0..x1, base..y1.max(base + 1.0))
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc("distance along the path (m)")
        .y_desc(ylabel)
        .x_label_formatter(&tick)
        .y_label_formatter(&tick)
        .draw()
        .map_err(err)?;
    for (i, v) in prof.iter().enumerate() {
        let c = Palette99::pick(i).to_rgba();
        let ground = v.iter().map(|q| (q.0, q.2));
        chart
            .draw_series(AreaSeries::new(ground, base, c.mix(0.12)))
            .map_err(err)?;
        if clearance > 0.0 {
            let band = v.iter().map(|q| (q.0, q.2 + clearance));
            chart
                .draw_series(DashedLineSeries::new(
                    band,
                    4,
                    4,
                    c.mix(0.6).stroke_width(1),
                ))
                .map_err(err)?;
        }
        let flown = v.iter().map(|q| (q.0, q.1));
        chart
            .draw_series(LineSeries::new(flown, c.stroke_width(2)))
            .map_err(err)?;
    }
    Ok(chart)
}
