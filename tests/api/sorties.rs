//! A coverage mission split into sorties by `vehicle.battery_wh`, exported one mission file per
//! sortie and all of them in `sorties.zip`; each file read back item by item, its positions taken
//! back to local metres through the origin's tangent plane and compared with the job's waypoints.

use crate::helpers::*;
use serde_json::{json, Value};
use std::io::Read as _;
use uavplan_core::geo::Origin;

const ORIGIN: Origin = Origin {
    lat: 47.0,
    lon: 8.5,
    alt_m: 400.0,
};
const TAKEOFF: u64 = 22;
const WAYPOINT: u64 = 16;
const LAND: u64 = 21;
const SET_ACTUATOR: u64 = 187;

/// coverage-ridge with an origin and a battery that takes two sorties or more (600 Wh).
fn battery_ridge() -> Value {
    let mut b = scenario("coverage-ridge");
    b["mission"]["origin"] = json!(ORIGIN);
    b["vehicle"] = json!({"battery_wh": 600});
    b
}

fn p3(v: &Value) -> [f64; 3] {
    [0, 1, 2].map(|k| v[k].as_f64().unwrap())
}

/// Waypoint ranges `(from, to)`.
type Ranges = Vec<(usize, usize)>;

/// `(from, to)` of each sortie, and the spray segments' `(from, to)` of the whole mission.
fn layout(res: &Value) -> (Ranges, Ranges) {
    let pair = |s: &Value| {
        let at = |k: &str| s[k].as_u64().unwrap() as usize;
        (at("from"), at("to"))
    };
    let sorties = res["sorties"]["list"].as_array().unwrap();
    let segs = res["segments"].as_array().unwrap();
    (
        sorties.iter().map(pair).collect(),
        (segs.iter())
            .filter(|s| s["kind"] == "spray")
            .map(pair)
            .collect(),
    )
}

/// The `.plan` items as `(command, local position)`; DO commands have no position.
fn plan_items(plan: &Value) -> Vec<(u64, Option<[f64; 3]>)> {
    (plan["mission"]["items"].as_array().unwrap().iter())
        .map(|it| {
            let p = &it["params"];
            let pos = (it["frame"] == 0).then(|| {
                let [la, lo, al] = [4, 5, 6].map(|k| p[k].as_f64().unwrap());
                ORIGIN.to_local(la, lo, al)
            });
            (it["command"].as_u64().unwrap(), pos)
        })
        .collect()
}

/// The commands of a `.waypoints` text, home (row 0) first.
fn wpl_commands(text: &str) -> Vec<u64> {
    (text.lines().skip(1))
        .map(|l| l.split('\t').nth(3).unwrap().parse().unwrap())
        .collect()
}

/// The local positions of a `.waypoints` text's NAV_WAYPOINT rows after home.
fn wpl_waypoints(text: &str) -> Vec<[f64; 3]> {
    (text.lines().skip(2))
        .map(|l| l.split('\t').collect::<Vec<_>>())
        .filter(|r| r[3] == "16")
        .map(|r| {
            let [la, lo, al] = [8, 9, 10].map(|k| r[k].parse::<f64>().unwrap());
            ORIGIN.to_local(la, lo, al)
        })
        .collect()
}

/// True when every point of `got` is (within `tol` m) a point of `of`, in order, and both ends are
/// `of`'s.
pub(crate) fn is_subsequence(got: &[[f64; 3]], of: &[[f64; 3]], tol: f64) -> bool {
    let near = |a: &[f64; 3], b: &[f64; 3]| uavplan_core::geom::dist(a, b) < tol;
    let mut rest = of.iter();
    let ends = near(&got[0], &of[0]) && near(&got[got.len() - 1], &of[of.len() - 1]);
    ends && got.iter().all(|g| rest.any(|w| near(g, w)))
}

fn count(cmds: impl IntoIterator<Item = u64>, c: u64) -> usize {
    cmds.into_iter().filter(|&x| x == c).count()
}

#[tokio::test]
async fn a_mission_of_several_sorties_asked_without_sortie_answers_409_naming_the_parameter_and_the_count(
) {
    let app = spawn().await;
    let (id, res) = app.plan_feasible(&battery_ridge()).await;
    let n = res["sorties"]["count"].as_u64().unwrap();
    assert!(n >= 2, "{}", res["sorties"]);
    for f in ["mission.plan", "mission.waypoints"] {
        let (s, p) = status_json(app.get(&format!("/v1/plans/{id}/{f}"))).await;
        assert_eq!((s, p["code"].as_str()), (409, Some("conflict")), "{f}: {p}");
        let d = p["detail"].as_str().unwrap();
        assert!(
            d.contains(&format!("this mission has {n} sorties"))
                && d.contains(&format!("?sortie=1..{n}"))
                && d.contains("sorties.zip"),
            "{f}: {d}"
        );
        for k in [0, n + 1] {
            let (s, p) = status_json(app.get(&format!("/v1/plans/{id}/{f}?sortie={k}"))).await;
            assert_eq!((s, p["code"].as_str()), (400, Some("bad_parameter")), "{p}");
            let d = p["detail"].as_str().unwrap();
            assert!(
                d.contains(&format!("sortie = {k}")) && d.contains("numbered from 1"),
                "{d}"
            );
        }
    }
    app.shutdown().await.unwrap();
}

#[tokio::test]
async fn each_sortie_file_takes_off_once_at_its_base_lands_once_there_and_flies_only_its_own_waypoints(
) {
    let app = spawn().await;
    let (id, res) = app.plan_feasible(&battery_ridge()).await;
    let wps: Vec<[f64; 3]> = res["waypoints"]
        .as_array()
        .unwrap()
        .iter()
        .map(p3)
        .collect();
    let (sorties, spray) = layout(&res);
    for (k, &(from, to)) in sorties.iter().enumerate() {
        let mine = &wps[from..=to];
        let sprays = spray.iter().filter(|s| s.0 >= from && s.1 <= to).count();
        assert!(sprays > 0, "sortie {} sprays", k + 1);
        let plan = app
            .export_json(&id, &format!("mission.plan?sortie={}&tolerance_m=0", k + 1))
            .await;
        let items = plan_items(&plan);
        let cmds: Vec<u64> = items.iter().map(|i| i.0).collect();
        assert_eq!((count(cmds.clone(), TAKEOFF), cmds[0]), (1, TAKEOFF));
        assert_eq!(
            (count(cmds.clone(), LAND), *cmds.last().unwrap()),
            (1, LAND)
        );
        assert_eq!(
            count(cmds.clone(), SET_ACTUATOR),
            2 * sprays,
            "on and off per spray"
        );
        let flown: Vec<[f64; 3]> = (items.iter())
            .filter(|i| i.0 == WAYPOINT)
            .map(|i| i.1.unwrap())
            .collect();
        assert_eq!(flown.len(), mine.len(), "sortie {}: every waypoint", k + 1);
        for (a, b) in flown.iter().zip(mine) {
            assert!(uavplan_core::geom::dist(a, b) < 1e-6, "{a:?} vs {b:?}");
        }
        let (t, land) = (items[0].1.unwrap(), items.last().unwrap().1.unwrap());
        assert!(
            uavplan_core::geom::dist(&t, &mine[0]) < 1e-6,
            "takeoff at its base"
        );
        assert!(uavplan_core::geom::dist(&land, &mine[mine.len() - 1]) < 1e-6);
        let back = &res["sorties"]["list"][k]["returns_to_wgs84"];
        let at = |m: &str| back[m].as_f64().unwrap();
        let q = ORIGIN.to_local(at("lat"), at("lon"), at("alt_m"));
        assert!(
            uavplan_core::geom::dist(&q, &land) < 1e-6,
            "lands at returns_to_wgs84"
        );
        let home = &plan["mission"]["plannedHomePosition"];
        let h = ORIGIN.to_local(p3(home)[0], p3(home)[1], p3(home)[2]);
        assert!((h[0] - mine[0][0]).hypot(h[1] - mine[0][1]) < 1e-6 && h[2] < mine[0][2]);

        let text = app
            .export_text(&id, &format!("mission.waypoints?sortie={}", k + 1))
            .await;
        let c = wpl_commands(&text);
        assert_eq!(
            (c[1], count(c.clone(), TAKEOFF)),
            (TAKEOFF, 1),
            "{text:.300}"
        );
        assert_eq!((*c.last().unwrap(), count(c.clone(), LAND)), (LAND, 1));
        assert_eq!(count(c, 216), 2 * sprays, "DO_SPRAYER on and off per spray");
        let thinned = wpl_waypoints(&text);
        assert!(thinned.len() < mine.len(), "simplified by default");
        assert!(
            is_subsequence(&thinned, mine, 2e-3),
            "sortie {}'s own waypoints",
            k + 1
        );
    }
    app.shutdown().await.unwrap();
}

/// The files of a zip, in order, as `(name, bytes)`.
fn unzipped(bytes: Vec<u8>) -> Vec<(String, Vec<u8>)> {
    let mut z = zip::ZipArchive::new(std::io::Cursor::new(bytes)).expect("a zip");
    (0..z.len())
        .map(|i| {
            let mut f = z.by_index(i).unwrap();
            let mut b = Vec::new();
            f.read_to_end(&mut b).unwrap();
            (f.name().to_string(), b)
        })
        .collect()
}

async fn zip_of(app: &TestApp, id: &str, q: &str) -> (Option<String>, Vec<(String, Vec<u8>)>) {
    let r = app.export(id, &format!("sorties.zip{q}")).await;
    assert_eq!(r.status().as_u16(), 200);
    assert_eq!(r.headers()["content-type"], "application/zip");
    let n = r.headers().get("x-uavplan-sorties");
    let n = n.map(|v| v.to_str().unwrap().to_string());
    (n, unzipped(r.bytes().await.unwrap().to_vec()))
}

#[tokio::test]
async fn sorties_zip_holds_each_sorties_plan_and_waypoints_exactly_as_the_single_exports_give_them()
{
    let app = spawn().await;
    let (id, res) = app.plan_feasible(&battery_ridge()).await;
    let n = res["sorties"]["count"].as_u64().unwrap() as usize;
    // the options reach every file (`.waypoints` is ArduPilot's and takes no `firmware`)
    let opts = "end=rtl&tolerance_m=0.25";
    let plan_opts = format!("{opts}&firmware=ardupilot");
    let (header, files) = zip_of(&app, &id, &format!("?{plan_opts}")).await;
    assert_eq!(header, Some(n.to_string()));
    assert_eq!(files.len(), 2 * n);
    for k in 1..=n {
        for (ext, i, q) in [
            ("plan", 2 * k - 2, &*plan_opts),
            ("waypoints", 2 * k - 1, opts),
        ] {
            assert_eq!(files[i].0, format!("sortie-{k}.{ext}"));
            let single = app
                .export(&id, &format!("mission.{ext}?sortie={k}&{q}"))
                .await;
            assert_eq!(
                single.bytes().await.unwrap(),
                files[i].1,
                "sortie-{k}.{ext}"
            );
        }
    }
    // a plan that flies once: one sortie, the same file as without ?sortie
    let (one, _) = app.plan_feasible(&scenario("farm-grid")).await;
    let (header, files) = zip_of(&app, &one, "").await;
    assert_eq!(header.as_deref(), Some("1"));
    let names: Vec<&str> = files.iter().map(|f| f.0.as_str()).collect();
    assert_eq!(names, ["sortie-1.plan", "sortie-1.waypoints"]);
    let plain = app
        .export(&one, "mission.plan")
        .await
        .bytes()
        .await
        .unwrap();
    assert_eq!(plain, files[0].1);
    app.shutdown().await.unwrap();
}
