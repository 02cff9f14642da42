//! What the top view and the profile draw besides terrain and paths: no-fly zones (outline and
//! hatch), via points, a coverage field and its spray lines, a prescription's zones and the
//! sorties (`spray.rs`); in the profile, the spray band `agl_m ± agl_tolerance_m` above the ground
//! along the spray segments.

use super::frame::{err, Entry, Swatch};
use super::spray::{self, SortieLines};
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use std::sync::Arc;
use uavplan_core::coverage::prescription::Prescription;
use uavplan_core::terrain::Extent;

/// A horizontal point (m).
pub type P2 = [f64; 2];

/// Things drawn over the top view's terrain (local metres).
#[derive(Clone, Debug, Default)]
pub struct Overlay {
    /// No-fly zones: each one's widened outline.
    pub zones: Vec<Vec<P2>>,
    /// Via points.
    pub via: Vec<P2>,
    /// A field's rings (boundary first, then exclusions).
    pub field: Vec<Vec<P2>>,
    /// Spray lines, as horizontal polylines, drawn in the spray colour (leave it empty when
    /// `sorties` draws them).
    pub spray: Vec<Vec<P2>>,
    /// A prescription: its zones shaded by rate under everything else.
    pub rates: Option<Arc<Prescription>>,
    /// The first path's sorties, each in its turn colour; when there are any, they draw that path
    /// instead of its own colour.
    pub sorties: Vec<SortieLines>,
}

/// The spray band of a profile: `[agl_lo, agl_hi]` above the ground over the waypoint ranges
/// `spans` of the first path.
#[derive(Clone, Debug)]
pub struct AglBand {
    /// Lowest height above the ground (m).
    pub lo: f64,
    /// Highest height above the ground (m).
    pub hi: f64,
    /// Waypoint index ranges `from..=to`.
    pub spans: Vec<(usize, usize)>,
}

pub(super) const ZONE: RGBColor = RGBColor(214, 28, 28);
pub(super) const FIELD: RGBColor = RGBColor(224, 155, 60);
pub(super) const SPRAY: RGBColor = RGBColor(34, 180, 34);
pub(super) const VIA: RGBColor = RGBColor(120, 40, 160);

pub(super) type Chart<'a, 'b> =
    ChartContext<'a, SVGBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

impl Overlay {
    /// The legend entries of what is present.
    pub(super) fn legend(&self) -> Vec<Entry> {
        let mut out = Vec::new();
        if !self.zones.is_empty() {
            out.push(Entry::new(
                "no-fly zone (buffer included)",
                ZONE.mix(0.5),
                Swatch::Band,
            ));
        }
        if !self.via.is_empty() {
            out.push(Entry::new("via point", VIA.to_rgba(), Swatch::Dot));
        }
        if !self.field.is_empty() {
            out.push(Entry::new(
                "field (and exclusions)",
                FIELD.to_rgba(),
                Swatch::Line,
            ));
        }
        if !self.spray.is_empty() {
            let name = "spray line (the path's colour: transit, approach, turn)";
            out.push(Entry::new(name, SPRAY.to_rgba(), Swatch::Line));
        }
        if let Some(rx) = &self.rates {
            out.extend(spray::rate_legend(rx));
        }
        if !self.sorties.is_empty() {
            out.extend(spray::sortie_legend(self.sorties.len()));
        }
        out
    }

    /// A prescription's zones, no-fly zones and the field, under the paths, over the terrain `e`.
    pub(super) fn draw_under(&self, chart: &mut Chart, e: &Extent) -> Result<(), String> {
        if let Some(rx) = &self.rates {
            spray::draw_rates(chart, rx, e)?;
        }
        let step = e.x.max(e.y) / 80.0;
        for z in &self.zones {
            let hatch = hatch(z, step);
            chart
                .draw_series(
                    hatch
                        .into_iter()
                        .map(|s| PathElement::new(s, ZONE.mix(0.6).stroke_width(1))),
                )
                .map_err(err)?;
            chart
                .draw_series(std::iter::once(PathElement::new(
                    closed(z),
                    ZONE.stroke_width(2),
                )))
                .map_err(err)?;
        }
        chart
            .draw_series(
                self.field
                    .iter()
                    .map(|r| PathElement::new(closed(r), FIELD.stroke_width(2))),
            )
            .map_err(err)?;
        Ok(())
    }

    /// Spray lines, the sorties and via points, over the paths.
    pub(super) fn draw_over(&self, chart: &mut Chart) -> Result<(), String> {
        spray::draw_sorties(chart, &self.sorties)?;
        chart
            .draw_series(self.spray.iter().map(|l| {
                PathElement::new(
                    l.iter().map(|p| (p[0], p[1])).collect::<Vec<_>>(),
                    SPRAY.stroke_width(3),
                )
            }))
            .map_err(err)?;
        chart
            .draw_series(
                self.via
                    .iter()
                    .map(|p| Circle::new((p[0], p[1]), 5, VIA.filled())),
            )
            .map_err(err)?;
        Ok(())
    }
}

fn closed(r: &[P2]) -> Vec<(f64, f64)> {
    r.iter().chain(r.first()).map(|p| (p[0], p[1])).collect()
}

/// Diagonal hatch lines (`y − x` = const, every `step` m measured along x) clipped to the ring.
pub(super) fn hatch(r: &[P2], step: f64) -> Vec<Vec<(f64, f64)>> {
    let f = |p: &P2| p[1] - p[0];
    let (lo, hi) = r
        .iter()
        .map(f)
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    let mut out = Vec::new();
    if !(step > 0.0 && lo.is_finite()) {
        return out;
    }
    let mut c = (lo / step).floor() * step + step / 2.0;
    while c < hi {
        let mut xs: Vec<f64> = (0..r.len())
            .filter_map(|i| {
                let (a, b) = (r[i], r[(i + 1) % r.len()]);
                let (fa, fb) = (f(&a) - c, f(&b) - c);
                ((fa > 0.0) != (fb > 0.0)).then(|| a[0] + fa / (fa - fb) * (b[0] - a[0]))
            })
            .collect();
        xs.sort_by(f64::total_cmp);
        out.extend(
            xs.chunks_exact(2)
                .map(|w| vec![(w[0], w[0] + c), (w[1], w[1] + c)]),
        );
        c += step;
    }
    out
}
