//! SVG figures (plotters, SVG backend only): convergence curves, box plots, top views over terrain
//! contours and vertical profiles. Shared by `uavplan experiment` and the service's `plot.svg`.

use crate::geom::dist;
use crate::terrain::Terrain;
use plotters::prelude::*;

type Res = Result<String, String>;

fn err<E: std::fmt::Display>(e: E) -> String {
    e.to_string()
}

fn span(vals: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = vals
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    let pad = ((hi - lo) * 0.05).max(1e-9);
    (lo - pad, hi + pad)
}

/// Lines `(x, y)` per named series.
pub fn lines(title: &str, xlabel: &str, ylabel: &str, series: &[(String, Vec<(f64, f64)>)]) -> Res {
    let mut s = String::new();
    {
        let root = SVGBackend::with_string(&mut s, (900, 540)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let (x0, x1) = span(series.iter().flat_map(|(_, p)| p.iter().map(|q| q.0)));
        let (y0, y1) = span(series.iter().flat_map(|(_, p)| p.iter().map(|q| q.1)));
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 20))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_desc(xlabel)
            .y_desc(ylabel)
            .draw()
            .map_err(err)?;
        for (i, (name, pts)) in series.iter().enumerate() {
            let c = Palette99::pick(i).to_rgba();
            chart
                .draw_series(LineSeries::new(
                    pts.iter().copied().filter(|p| p.1.is_finite()),
                    c.stroke_width(2),
                ))
                .map_err(err)?
                .label(name.clone())
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2))
                });
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .draw()
            .map_err(err)?;
        root.present().map_err(err)?;
    }
    Ok(s)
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
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 20))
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

/// Contour segments of `terrain` at `levels` heights by marching squares on an `n × n` sampling.
fn contours(terrain: &dyn Terrain, n: usize, levels: usize) -> Vec<(f64, [(f64, f64); 2])> {
    let e = terrain.extent();
    let (dx, dy) = (e.x / (n - 1) as f64, e.y / (n - 1) as f64);
    let h: Vec<f64> = (0..n * n)
        .map(|k| terrain.height((k % n) as f64 * dx, (k / n) as f64 * dy))
        .collect();
    let hmax = h.iter().copied().fold(0.0, f64::max);
    let mut out = Vec::new();
    for l in 1..=levels {
        let lv = hmax * l as f64 / (levels + 1) as f64;
        for r in 0..n - 1 {
            for c in 0..n - 1 {
                let corners = [(c, r), (c + 1, r), (c + 1, r + 1), (c, r + 1)];
                let val = |k: usize| h[corners[k].1 * n + corners[k].0];
                let mut pts = Vec::with_capacity(4);
                for k in 0..4 {
                    let (a, b) = (val(k), val((k + 1) % 4));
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
    out
}

/// Top view: terrain contours and each named path (x east, y north), start ● and goal ■.
pub fn top_view(title: &str, terrain: &dyn Terrain, paths: &[(String, Vec<[f64; 3]>)]) -> Res {
    let e = terrain.extent();
    let mut s = String::new();
    {
        let root = SVGBackend::with_string(&mut s, (760, 720)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 20))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(50)
            .build_cartesian_2d(0.0..e.x, 0.0..e.y)
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_desc("x (m, east)")
            .y_desc("y (m, north)")
            .disable_mesh()
            .draw()
            .map_err(err)?;
        let segs = contours(terrain, 80, 8);
        let hmax = segs.iter().map(|s| s.0).fold(1e-9, f64::max);
        chart
            .draw_series(segs.iter().map(|(lv, [a, b])| {
                let g = (200.0 - 150.0 * lv / hmax) as u8;
                PathElement::new(vec![*a, *b], RGBColor(g, g, g).stroke_width(1))
            }))
            .map_err(err)?;
        for (i, (name, p)) in paths.iter().enumerate() {
            let c = Palette99::pick(i).to_rgba();
            chart
                .draw_series(std::iter::once(PathElement::new(
                    p.iter().map(|q| (q[0], q[1])).collect::<Vec<_>>(),
                    c.stroke_width(2),
                )))
                .map_err(err)?
                .label(name.clone())
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2))
                });
        }
        if let Some((_, p)) = paths.first() {
            if let (Some(a), Some(b)) = (p.first(), p.last()) {
                chart
                    .draw_series(std::iter::once(Circle::new(
                        (a[0], a[1]),
                        6,
                        BLACK.filled(),
                    )))
                    .map_err(err)?;
                chart
                    .draw_series(std::iter::once(Rectangle::new(
                        [
                            (b[0] - e.x * 0.008, b[1] - e.y * 0.008),
                            (b[0] + e.x * 0.008, b[1] + e.y * 0.008),
                        ],
                        BLACK.filled(),
                    )))
                    .map_err(err)?;
            }
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .draw()
            .map_err(err)?;
        root.present().map_err(err)?;
    }
    Ok(s)
}

/// Vertical profile: altitude along each path against the distance flown, with the terrain under it
/// (thin line of the same colour) and, when `clearance > 0`, terrain + clearance dashed.
pub fn profile(
    title: &str,
    terrain: &dyn Terrain,
    paths: &[(String, Vec<[f64; 3]>)],
    clearance: f64,
) -> Res {
    let along = |p: &[[f64; 3]]| -> Vec<(f64, f64, f64)> {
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
    };
    let prof: Vec<(String, Vec<(f64, f64, f64)>)> =
        paths.iter().map(|(n, p)| (n.clone(), along(p))).collect();
    let mut s = String::new();
    {
        let root = SVGBackend::with_string(&mut s, (900, 480)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let (x0, x1) = span(prof.iter().flat_map(|(_, v)| v.iter().map(|q| q.0)));
        let (_, y1) = span(
            prof.iter()
                .flat_map(|(_, v)| v.iter().flat_map(|q| [q.1, q.2])),
        );
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 20))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(60)
            .build_cartesian_2d(x0..x1, 0.0..y1)
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_desc("distance along the path (m)")
            .y_desc("altitude (m)")
            .draw()
            .map_err(err)?;
        for (i, (name, v)) in prof.iter().enumerate() {
            let c = Palette99::pick(i).to_rgba();
            chart
                .draw_series(AreaSeries::new(
                    v.iter().map(|q| (q.0, q.2)),
                    0.0,
                    c.mix(0.12),
                ))
                .map_err(err)?;
            if clearance > 0.0 {
                chart
                    .draw_series(DashedLineSeries::new(
                        v.iter().map(|q| (q.0, q.2 + clearance)),
                        4,
                        4,
                        c.mix(0.6).stroke_width(1),
                    ))
                    .map_err(err)?;
            }
            chart
                .draw_series(LineSeries::new(
                    v.iter().map(|q| (q.0, q.1)),
                    c.stroke_width(2),
                ))
                .map_err(err)?
                .label(name.clone())
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2))
                });
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .draw()
            .map_err(err)?;
        root.present().map_err(err)?;
    }
    Ok(s)
}
