//! `vehicle.kind = "multirotor"` through the service: the energy of a plan recomputed here from its
//! waypoints with Zeng, Xu & Zhang's Eq. 12 and the defaults docs/energy.md lists (nothing from the
//! crates), and the kind's refusals as 422s with pointers.

use crate::helpers::*;
use crate::planning::ground;
use serde_json::{json, Value};

const G: f64 = 9.8;
/// docs/energy.md: rotors, radius, coefficients, and the take-off mass 50 kg + 40 L × 1 kg/L.
const ROTORS: f64 = 8.0;
const RADIUS_M: f64 = 0.686;
const DELTA: f64 = 0.012;
const SOLIDITY: f64 = 0.05;
const TIP_MPS: f64 = 120.0;
const K: f64 = 1.05;
const D0: f64 = 1.2;
const RHO: f64 = 1.225;
const MASS_KG: f64 = 90.0;
const CRUISE_MPS: f64 = 10.0;
const VERTICAL_MPS: f64 = 3.0;

/// Eq. 12 as printed, at horizontal air speed `v` and mass `m` (W).
fn power(v: f64, m: f64) -> f64 {
    let a = ROTORS * std::f64::consts::PI * RADIUS_M * RADIUS_M;
    let w = m * G;
    let p0 = DELTA / 8.0 * RHO * SOLIDITY * a * TIP_MPS.powi(3);
    let pi = (1.0 + K) * w.powf(1.5) / (2.0 * RHO * a).sqrt();
    let v0 = (w / (2.0 * RHO * a)).sqrt();
    p0 * (1.0 + 3.0 * v * v / (TIP_MPS * TIP_MPS))
        + pi * ((1.0 + v.powi(4) / (4.0 * v0.powi(4))).sqrt() - v * v / (2.0 * v0 * v0)).sqrt()
        + 0.5 * D0 * RHO * SOLIDITY * a * v.powi(3)
}

/// `[along the path, take-off + landing, climb]` energy (J) and the flight time (s) of `pts`.
fn recomputed(pts: &[[f64; 3]], start_agl: f64, goal_agl: f64) -> ([f64; 3], f64) {
    let (mut along, mut climb, mut time) = (0.0, 0.0, 0.0);
    for w in pts.windows(2) {
        let d = [w[1][0] - w[0][0], w[1][1] - w[0][1], w[1][2] - w[0][2]];
        let (h, len) = (
            d[0].hypot(d[1]),
            (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt(),
        );
        if len == 0.0 {
            continue;
        }
        // cruise speed, slower where it would climb or sink faster than the vertical speed
        let v = CRUISE_MPS.min(VERTICAL_MPS * len / d[2].abs());
        along += power(v * h / len, MASS_KG) * len / v;
        climb += MASS_KG * G * d[2].max(0.0);
        time += len / v;
    }
    let up_down = (start_agl + goal_agl) / VERTICAL_MPS;
    let vertical = power(0.0, MASS_KG) * up_down + MASS_KG * G * start_agl;
    ([along, vertical, climb], time + up_down)
}

#[tokio::test]
async fn a_multirotor_plan_reports_the_energy_of_eq_12_along_its_waypoints_at_take_off_mass() {
    let app = spawn().await;
    let mut body = quick_s1(40);
    body["vehicle"] = json!({"kind": "multirotor"});
    let job = app.plan_now(&body).await;
    let r = &job["result"];
    assert_eq!(r["feasible"], true, "{r}");
    let pts: Vec<[f64; 3]> = serde_json::from_value(r["waypoints"].clone()).unwrap();
    let agl = |p: &[f64; 3]| p[2] - ground(&body["terrain"], p[0], p[1]);
    let ([along, vertical, climb], time) = recomputed(&pts, agl(&pts[0]), agl(&pts[pts.len() - 1]));
    let e = &r["energy"];
    let close = |k: &str, want: f64| {
        let got = e[k].as_f64().unwrap();
        assert!((got - want).abs() <= 1e-6 * want, "{k}: {got} vs {want}");
    };
    close("cruise_j", along);
    close("vertical_j", vertical);
    close("climb_j", climb);
    close("total_j", along + vertical + climb);
    close("flight_time_s", time);
    close("cruise_power_w", power(CRUISE_MPS, MASS_KG));
    close("vertical_power_w", power(0.0, MASS_KG));
    app.shutdown().await.unwrap();
}

#[tokio::test]
async fn an_unknown_kind_and_fields_of_the_other_kind_are_422_naming_them() {
    let app = spawn().await;
    let mut body = quick_s1(10);
    let cases: [(Value, &[&str]); 3] = [
        (json!({"kind": "helicopter"}), &["#/vehicle/kind"]),
        (
            json!({"kind": "multirotor", "span_m": 3, "speed_mps": 9}),
            &["#/vehicle/span_m", "#/vehicle/speed_mps"],
        ),
        (json!({"tank_l": 20}), &["#/vehicle/tank_l"]),
    ];
    for (vehicle, want) in cases {
        body["vehicle"] = vehicle.clone();
        let (s, v) = status_json(app.post("/v1/plans").json(&body)).await;
        assert_eq!(s, 422, "{vehicle}: {v}");
        let ptrs: Vec<&str> = v["errors"]
            .as_array()
            .unwrap()
            .iter()
            .map(|e| e["pointer"].as_str().unwrap())
            .collect();
        assert_eq!(ptrs, want, "{vehicle}: {v}");
    }
    app.shutdown().await.unwrap();
}
