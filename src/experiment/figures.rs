//! The SVG figures of a suite: convergence curves per function; convergence, box plot, top view and
//! vertical profiles per scenario.

use super::runs::{Problem, Record};
use super::suites::Suite;
use super::summary::{mean_curve, Cells};
use std::path::Path;
use uavplan_optim::functions::FunctionId;
use uavplan_outputs::plot;
use uavplan_planner::scenario::PlanSpec;

/// Named curves of a line plot.
type Series = Vec<(String, Vec<(f64, f64)>)>;

fn write_figure(dir: &Path, name: &str, svg: &str) -> Result<(), String> {
    std::fs::write(dir.join("figures").join(name), svg).map_err(|e| format!("{name}: {e}"))
}

/// Per function of a function suite: the mean best error over the runs, log scale.
pub(super) fn functions(
    dir: &Path,
    s: &Suite,
    recs: &[&Record],
    pnames: &[String],
) -> Result<(), String> {
    let suite = &s.name;
    for pn in pnames {
        let f = FunctionId::ALL
            .iter()
            .find(|f| f.name() == pn)
            .expect("function");
        let opt = f.optimum();
        let series: Series = s
            .algs
            .iter()
            .map(|a| {
                (
                    a.name().to_string(),
                    mean_curve(recs, pn, a.name(), |v| (v - opt).max(1e-16).log10()),
                )
            })
            .collect();
        let svg = plot::lines(
            &format!("{pn}: mean best error over runs ({suite})"),
            "iteration",
            "log10(best − optimum)",
            &series,
        )?;
        write_figure(dir, &format!("{suite}_{pn}_convergence.svg"), &svg)?;
    }
    Ok(())
}

/// Per scenario of a scenario suite: convergence, box plot of the feasible lengths, and the
/// shortest feasible path of every algorithm from above and in profile.
pub(super) fn scenarios(
    dir: &Path,
    s: &Suite,
    recs: &[&Record],
    m: &Cells,
    pnames: &[String],
    problems: &[Problem],
) -> Result<(), String> {
    for pn in pnames {
        convergence(dir, s, recs, pn)?;
        box_plot(dir, s, m, pn)?;
        let Some(Problem::Scenario { spec, .. }) = problems.iter().find(|p| &p.name() == pn) else {
            continue;
        };
        paths(dir, s, recs, pn, spec)?;
    }
    Ok(())
}

fn convergence(dir: &Path, s: &Suite, recs: &[&Record], pn: &str) -> Result<(), String> {
    let suite = &s.name;
    let series: Series = s
        .algs
        .iter()
        .map(|a| (a.name().to_string(), mean_curve(recs, pn, a.name(), |v| v)))
        .collect();
    // Clip the y-range to where the curves are informative (early penalties are huge).
    let cap = series
        .iter()
        .filter_map(|(_, s)| s.get(s.len() / 10).map(|p| p.1))
        .fold(0.0, f64::max);
    let clipped: Series = series
        .into_iter()
        .map(|(n, s)| (n, s.into_iter().filter(|p| p.1 <= cap).collect()))
        .collect();
    let svg = plot::lines(
        &format!("{pn}: mean best cost over runs ({suite})"),
        "iteration",
        "cost",
        &clipped,
    )?;
    write_figure(dir, &format!("{suite}_{pn}_convergence.svg"), &svg)
}

fn box_plot(dir: &Path, s: &Suite, m: &Cells, pn: &str) -> Result<(), String> {
    let suite = &s.name;
    let groups: Vec<(String, Vec<f64>)> = s
        .algs
        .iter()
        .map(|a| {
            let v = m
                .get(&(pn.to_string(), a.name()))
                .map(|c| c.values.clone())
                .unwrap_or_default();
            (format!("{} ({} feasible)", a.name(), v.len()), v)
        })
        .collect();
    let svg = plot::boxes(
        &format!("{pn}: verified path length of feasible runs ({suite})"),
        "length (m)",
        &groups,
    )?;
    write_figure(dir, &format!("{suite}_{pn}_box.svg"), &svg)
}

/// The shortest feasible run of every algorithm on `pn`, labelled with its length.
fn shortest_paths(s: &Suite, recs: &[&Record], pn: &str) -> Vec<(String, Vec<[f64; 3]>)> {
    s.algs
        .iter()
        .filter_map(|a| {
            recs.iter()
                .filter(|r| r.problem == pn && r.algorithm == a.name() && r.feasible == Some(true))
                .min_by(|x, y| {
                    x.length_m
                        .unwrap_or(f64::INFINITY)
                        .total_cmp(&y.length_m.unwrap_or(f64::INFINITY))
                })
                .and_then(|r| {
                    r.waypoints.clone().map(|w| {
                        let label = format!("{} ({:.1} m)", a.name(), r.length_m.unwrap_or(0.0));
                        (label, w)
                    })
                })
        })
        .collect()
}

fn paths(dir: &Path, s: &Suite, recs: &[&Record], pn: &str, spec: &PlanSpec) -> Result<(), String> {
    let suite = &s.name;
    let best_paths = shortest_paths(s, recs, pn);
    let svg = plot::top_view(
        &format!("{pn}: shortest feasible path per algorithm, top view ({suite})"),
        &spec.terrain,
        &best_paths,
    )?;
    write_figure(dir, &format!("{suite}_{pn}_top.svg"), &svg)?;
    let svg = plot::profile(
        &format!("{pn}: vertical profiles ({suite})"),
        &spec.terrain,
        &best_paths,
        spec.mission.min_clearance_m(),
        plot::profile_datum(spec),
    )?;
    write_figure(dir, &format!("{suite}_{pn}_profile.svg"), &svg)
}

/// `to` expressed relative to the directory `from` (both relative to the same working directory).
pub(super) fn relative(to: &Path, from: &Path) -> String {
    let t: Vec<_> = to.components().collect();
    let f: Vec<_> = from
        .components()
        .filter(|c| !matches!(c, std::path::Component::CurDir))
        .collect();
    let common = t.iter().zip(&f).take_while(|(a, b)| a == b).count();
    let mut parts: Vec<String> = std::iter::repeat_n("..".to_string(), f.len() - common).collect();
    parts.extend(
        t[common..]
            .iter()
            .map(|c| c.as_os_str().to_string_lossy().into_owned()),
    );
    if parts.is_empty() {
        ".".into()
    } else {
        parts.join("/")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn relative_figure_links_point_from_the_report_to_the_figures() {
        assert_eq!(
            relative(Path::new("docs/results/figures"), Path::new("docs")),
            "results/figures"
        );
        assert_eq!(
            relative(Path::new("out/x/figures"), Path::new("out/x")),
            "figures"
        );
        assert_eq!(
            relative(Path::new("a/figures"), Path::new("b")),
            "../a/figures"
        );
    }
}
