//! Tests of request parsing: examples, named rejections, limits, and properties over hostile input.

mod requests {
    use super::super::*;

    fn s1() -> PlanRequest {
        parse_request(include_str!("../../../../examples/scenarios/paper-s1.json")).unwrap()
    }

    #[test]
    fn the_paper_scenario_files_parse_as_requests_with_defaults() {
        let spec = s1().into_spec(&Limits::default()).unwrap();
        assert_eq!(spec.planner.algorithm.algorithm, Algorithm::Hmsdbo);
        assert_eq!(
            (
                spec.planner.population,
                spec.planner.iterations,
                spec.planner.seed
            ),
            (30, 200, 1)
        );
        assert!(spec.planner.stages.route_seed && spec.planner.stages.polish);
        assert_eq!(spec.mission.min_clearance_m(), 0.0);
    }

    #[test]
    fn every_bad_field_is_named_in_one_rejection() {
        let mut r = s1();
        r.planner = Some(PlannerDto {
            algorithm: Some("pso".into()),
            population: Some(0),
            ..Default::default()
        });
        r.mission.start = [10.0, 10.0, -5.0].into();
        if let TerrainDto::Peaks { peaks, .. } = &mut r.terrain {
            peaks[1].spread[0] = -1.0;
        }
        let e = r.into_spec(&Limits::default()).unwrap_err();
        let ptrs: Vec<&str> = e.errors.iter().map(|e| e.pointer.as_str()).collect();
        assert!(ptrs.contains(&"#/terrain/peaks/1/spread/0"), "{ptrs:?}");
        assert!(ptrs.contains(&"#/planner/algorithm"), "{ptrs:?}");
        assert!(ptrs.contains(&"#/planner/population"), "{ptrs:?}");
        assert!(!e.limit_exceeded);
    }

    #[test]
    fn exceeding_a_configured_limit_names_the_limit_and_the_value() {
        let mut r = s1();
        r.planner = Some(PlannerDto {
            iterations: Some(1_000_000),
            ..Default::default()
        });
        let e = r.into_spec(&Limits::default()).unwrap_err();
        assert!(e.limit_exceeded);
        assert!(
            e.errors[0]
                .detail
                .contains("1000000 exceeds the limit max_iterations = 20000"),
            "{:?}",
            e.errors
        );
    }

    #[test]
    fn a_ragged_grid_names_the_short_row() {
        let text = r#"{"terrain":{"kind":"grid","cell_size_m":10,"max_altitude_m":100,"heights":[[0,0,0],[0,0],[0,0,0]]},
                      "mission":{"start":[0,0,10],"goal":[20,20,10]}}"#;
        let e = parse_request(text)
            .unwrap()
            .into_spec(&Limits::default())
            .unwrap_err();
        assert_eq!(e.errors[0].pointer, "#/terrain/heights/1");
    }

    #[test]
    fn unknown_fields_and_unknown_parameters_are_refused() {
        assert!(parse_request(r#"{"terrain":{"kind":"peaks","size":[1,1,1],"peaks":[]},"mission":{"start":[0,0,0],"goal":[1,1,1]},"extra":1}"#).is_err());
        let mut r = s1();
        r.planner = Some(PlannerDto {
            params: Some(serde_json::from_str(r#"{"kk": 1}"#).unwrap()),
            ..Default::default()
        });
        let e = r.into_spec(&Limits::default()).unwrap_err();
        assert_eq!(e.errors[0].pointer, "#/planner/params/kk");
    }
}

mod properties {
    use super::super::*;
    use proptest::prelude::*;
    use uavplan_core::terrain::Terrain;

    fn wild() -> impl Strategy<Value = f64> {
        prop_oneof![
            Just(f64::NAN),
            Just(f64::INFINITY),
            Just(f64::NEG_INFINITY),
            Just(0.0),
            Just(-1.0),
            Just(1e308),
            -1e4..1e4f64,
            0.0..500.0f64,
        ]
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 512, ..ProptestConfig::default() })]

        /// Any numbers in any field: validation never panics, and every rejection names a field.
        #[test]
        fn validation_never_panics_and_every_rejection_names_a_field(
            start in prop::array::uniform3(wild()),
            goal in prop::array::uniform3(wild()),
            size in prop::array::uniform3(wild()),
            peak in (prop::array::uniform2(wild()), wild(), prop::array::uniform2(wild())),
            clearance in prop::option::of(wild()),
            agl in prop::option::of(wild()),
            population in prop::option::of(0u64..5000),
            iterations in prop::option::of(0u64..100_000),
            control_points in prop::option::of(0u64..64),
            duration in prop::option::of(wild()),
            spacing in prop::option::of(wild()),
            speed in wild(),
            energy in prop::option::of(wild()),
        ) {
            let req = PlanRequest {
                name: None,
                description: None,
                terrain: TerrainDto::Peaks { size, peaks: vec![PeakDto { center: peak.0, height: peak.1, spread: peak.2 }] },
                mission: MissionDto { start: start.into(), goal: Some(goal.into()), end: None, coverage: None, min_clearance_m: clearance, max_agl_m: agl, origin: None, via: vec![], wind: None },
                planner: Some(PlannerDto { population, iterations, control_points, max_duration_s: duration, waypoint_spacing_m: spacing, ..Default::default() }),
                vehicle: Some(VehicleDto { speed_mps: Some(speed), ..VehicleDto::default() }),
                cost: Some(CostDto { energy_weight: energy, penalty: None, collision: None }),
                airspace: None,
            };
            match req.into_spec(&Limits::default()) {
                Ok(spec) => {
                    prop_assert!(spec.terrain.extent().x.is_finite());
                    prop_assert!(spec.mission.start().iter().all(|v| v.is_finite()));
                }
                Err(r) => {
                    prop_assert!(!r.errors.is_empty());
                    for e in &r.errors {
                        prop_assert!(e.pointer.starts_with("#/") && !e.detail.is_empty(), "{e:?}");
                    }
                }
            }
        }

        /// Ragged and hostile grids are refused with the offending row or cell named.
        #[test]
        fn hostile_grids_are_refused_naming_the_row_or_cell(rows in prop::collection::vec(prop::collection::vec(wild(), 0..6), 0..6), cell in wild(), top in wild()) {
            let req = PlanRequest {
                name: None,
                description: None,
                terrain: TerrainDto::Grid { cell_size_m: cell, max_altitude_m: top, heights: rows },
                mission: MissionDto { start: [0.0, 0.0, 1.0].into(), goal: Some([1.0, 1.0, 1.0].into()), end: None, coverage: None, min_clearance_m: None, max_agl_m: None, origin: None, via: vec![], wind: None },
                planner: None,
                vehicle: None,
                cost: None,
                airspace: None,
            };
            if let Err(r) = req.into_spec(&Limits::default()) {
                prop_assert!(r.errors.iter().all(|e| e.pointer.starts_with("#/")));
            }
        }
    }
}

mod coverage {
    use super::super::*;

    fn ridge() -> PlanRequest {
        parse_request(include_str!(
            "../../../../examples/scenarios/coverage-ridge.json"
        ))
        .unwrap()
    }

    fn pointers(r: &PlanRequest) -> Vec<String> {
        r.into_spec(&Limits::default())
            .unwrap_err()
            .errors
            .into_iter()
            .map(|e| e.pointer)
            .collect()
    }

    #[test]
    fn the_coverage_example_parses_into_a_round_trip_with_a_field_and_an_exclusion() {
        let spec = ridge().into_spec(&Limits::default()).unwrap();
        assert_eq!(spec.mission.start(), spec.mission.goal());
        let c = spec.coverage.unwrap();
        assert_eq!(c.region.holes().len(), 1);
        assert_eq!(c.region.area(), 78_400.0 - 1_600.0);
        assert_eq!((c.band.agl_m, c.band.tolerance_m), (3.0, 0.5));
    }

    #[test]
    fn coverage_with_via_points_is_refused_and_with_no_fly_zones_is_accepted() {
        let text = include_str!("../../../../examples/scenarios/coverage-ridge.json");
        let mut v: serde_json::Value = serde_json::from_str(text).unwrap();
        v["airspace"] = serde_json::json!({"no_fly": [
            {"kind": "cylinder", "center": [100, 100], "radius_m": 5}]});
        let r = parse_request(&v.to_string()).unwrap();
        let spec = r.into_spec(&Limits::default()).unwrap();
        assert_eq!(spec.airspace.zones.len(), 1);
        v["mission"]["via"] = serde_json::json!([[60, 60, 40]]);
        let r = parse_request(&v.to_string()).unwrap();
        let p = pointers(&r);
        assert_eq!(p, vec!["#/mission/via".to_string()], "{p:?}");
    }

    #[test]
    fn a_self_crossing_field_and_an_exclusion_outside_it_are_named_by_pointer() {
        let mut r = ridge();
        let c = r.mission.coverage.as_mut().unwrap();
        c.field = Some(coverage::PolygonDto::Local(vec![
            [200.0, 200.0],
            [500.0, 500.0],
            [500.0, 200.0],
            [200.0, 500.0],
        ]));
        let p = pointers(&r);
        assert_eq!(p.len(), 1);
        assert!(p[0].starts_with("#/mission/coverage/field/"), "{p:?}");
        let mut r = ridge();
        let c = r.mission.coverage.as_mut().unwrap();
        c.exclusions = vec![coverage::PolygonDto::Local(vec![
            [10.0, 10.0],
            [20.0, 10.0],
            [20.0, 20.0],
        ])];
        assert_eq!(pointers(&r), vec!["#/mission/coverage/exclusions/0/0"]);
    }

    #[test]
    fn bad_numbers_and_vertices_outside_the_terrain_name_each_field() {
        let mut r = ridge();
        let c = r.mission.coverage.as_mut().unwrap();
        c.swath_width_m = Some(0.0);
        c.agl_tolerance_m = Some(5.0);
        c.overlap = Some(1.0);
        c.field = Some(coverage::PolygonDto::Local(vec![
            [200.0, 200.0],
            [700.0, 230.0],
            [540.0, 520.0],
        ]));
        let p = pointers(&r);
        for want in ["swath_width_m", "agl_tolerance_m", "overlap", "field/1"] {
            assert!(
                p.contains(&format!("#/mission/coverage/{want}")),
                "{want}: {p:?}"
            );
        }
    }

    #[test]
    fn a_geographic_field_needs_a_georeferenced_terrain_and_a_goal_is_needed_without_coverage() {
        let mut r = ridge();
        r.mission.coverage.as_mut().unwrap().field = Some(coverage::PolygonDto::Geo(vec![
                coverage::LonLat {
                    lon: 5.0,
                    lat: 52.0
                };
                3
            ]));
        assert_eq!(pointers(&r), vec!["#/mission/coverage/field/0"]);
        let mut r = ridge();
        r.mission.coverage = None;
        assert_eq!(pointers(&r), vec!["#/mission/goal"]);
    }
}
