//! `mission.coverage.camera` through the request parser: the derived swath and height, and every
//! conflict and bad number named by its pointer.

use crate::scenario::{parse_request, Limits, PlanSpec, Rejection};
use serde_json::{json, Value};

/// The coverage-ridge example with `edit` applied to its coverage object, as sent.
fn ridge_text(edit: impl FnOnce(&mut Value)) -> String {
    let text = include_str!("../../../../../examples/scenarios/coverage-ridge.json");
    let mut v: Value = serde_json::from_str(text).unwrap();
    edit(&mut v["mission"]["coverage"]);
    v.to_string()
}

/// The coverage-ridge example with `edit` applied to its coverage object, parsed.
fn ridge(edit: impl FnOnce(&mut Value)) -> Result<PlanSpec, Rejection> {
    parse_request(&ridge_text(edit))
        .unwrap()
        .into_spec(&Limits::default())
}

/// Sony RX100 II (13.2 × 8.8 mm, 5472 × 3648 px, 10.4 mm) at `gsd_cm`, with the ridge's own swath
/// and height removed.
fn survey(c: &mut Value, gsd_cm: Value) {
    let o = c.as_object_mut().unwrap();
    o.remove("swath_width_m");
    o.remove("agl_m");
    c["camera"] = json!({"sensor_width_mm": 13.2, "sensor_height_mm": 8.8, "image_width_px": 5472,
        "image_height_px": 3648, "focal_length_mm": 10.4, "gsd_cm": gsd_cm, "front_overlap": 0.75});
}

fn pointers(r: Result<PlanSpec, Rejection>) -> Vec<String> {
    r.unwrap_err()
        .errors
        .into_iter()
        .map(|e| e.pointer)
        .collect()
}

#[test]
fn a_camera_sets_the_swath_to_its_side_footprint_the_height_to_its_gsd_and_the_overlap() {
    let spec = ridge(|c| survey(c, json!(0.1))).unwrap();
    let cov = spec.coverage.unwrap();
    let s = cov.survey.expect("a survey");
    // AGL = 5472 × 0.1 × 10.4 / (13.2 × 100) = 4.3113 m; side footprint 5.472 m
    assert!(
        (cov.band.agl_m - 4.311_273).abs() < 1e-5,
        "{}",
        cov.band.agl_m
    );
    assert!((cov.params.swath_width_m - 5.472).abs() < 1e-9);
    assert_eq!(
        (cov.params.overlap, s.side_overlap, s.front_overlap),
        (0.7, 0.7, 0.75)
    );
    let by_height = ridge(|c| {
        survey(c, Value::Null);
        c["camera"].as_object_mut().unwrap().remove("gsd_cm");
        c["agl_m"] = json!(4.311_272_727_272_727);
    })
    .unwrap();
    let g = by_height.coverage.unwrap().survey.unwrap().gsd_cm();
    assert!(
        (g - 0.1).abs() < 1e-9,
        "agl_m given: the GSD is derived ({g})"
    );
}

#[test]
fn a_camera_with_its_own_swath_overlap_or_both_heights_is_refused_naming_each_conflict() {
    let p = pointers(ridge(|c| {
        survey(c, json!(0.1));
        c["swath_width_m"] = json!(8);
        c["overlap"] = json!(0.2);
    }));
    assert_eq!(
        p,
        [
            "#/mission/coverage/swath_width_m",
            "#/mission/coverage/overlap"
        ]
    );
    let p = pointers(ridge(|c| {
        survey(c, json!(0.1));
        c["agl_m"] = json!(3);
    }));
    assert_eq!(
        p,
        [
            "#/mission/coverage/camera/gsd_cm",
            "#/mission/coverage/agl_m"
        ]
    );
    let p = pointers(ridge(|c| {
        survey(c, Value::Null);
        c["camera"].as_object_mut().unwrap().remove("gsd_cm");
    }));
    assert_eq!(p, ["#/mission/coverage/camera/gsd_cm"]);
    let p = pointers(ridge(|c| {
        c.as_object_mut().unwrap().remove("swath_width_m");
    }));
    assert_eq!(
        p,
        ["#/mission/coverage/swath_width_m"],
        "no camera, no swath"
    );
}

#[test]
fn bad_camera_numbers_are_refused_at_their_own_pointers() {
    let p = pointers(ridge(|c| {
        survey(c, json!(0.1));
        let cam = &mut c["camera"];
        cam["focal_length_mm"] = json!(0);
        cam["image_width_px"] = json!(0);
        cam["front_overlap"] = json!(1.0);
        cam["side_overlap"] = json!(-0.1);
    }));
    for want in [
        "focal_length_mm",
        "image_width_px",
        "front_overlap",
        "side_overlap",
    ] {
        let want = format!("#/mission/coverage/camera/{want}");
        assert!(p.contains(&want), "{want}: {p:?}");
    }
    let high = pointers(ridge(|c| survey(c, json!(500))));
    assert!(
        high.contains(&"#/mission/coverage/camera/gsd_cm".to_string()),
        "a GSD whose height is above the terrain's top: {high:?}"
    );
    let unknown = ridge_text(|c| {
        survey(c, json!(0.1));
        c["camera"]["lens"] = json!("wide");
    });
    let e = parse_request(&unknown).unwrap_err();
    assert!(
        e.contains("lens"),
        "an unknown camera field is refused by name: {e}"
    );
}
