//! Rotor specification: the paper's case (Section 4; docs/model.md#the-papers-case), JSON round trip, and one
//! typed error per invalid field.

use helical_gear_rotor::spec::RotorSpec;
use helical_gear_rotor::{RotorModel, SpecError};

#[test]
fn paper_case_is_the_papers_numbers() {
    let s = RotorSpec::paper();
    s.validate().unwrap();
    assert_eq!(s.node_count(), 18);
    assert_eq!(s.shaft_nodes(0), 1..=9);
    assert_eq!(s.shaft_nodes(1), 10..=18);
    let nodes: Vec<usize> = s.bearings.iter().map(|b| b.node).collect();
    assert_eq!(nodes, [1, 9, 10, 18]);
    assert!(
        s.bearings
            .iter()
            .all(|b| b.kyy == 2.0e8 && b.kzz == 4.0e8 && b.kyz == 0.0)
    );
    assert_eq!(
        (s.disks[0].node, s.disks[0].mass, s.disks[0].ip),
        (5, 9.20, 0.06)
    );
    assert_eq!(
        (s.disks[1].node, s.disks[1].mass, s.disks[1].id),
        (14, 46.20, 0.50)
    );
    assert!(
        (s.speed_ratio(1) + 17.0 / 60.0).abs() < 1e-15,
        "driven shaft turns the other way"
    );
    let model = RotorModel::new(&s).unwrap();
    assert_eq!(model.dof_count(), 108);
    // Node-major numbering keeps each shaft a band: an element couples DOF 6i+1 (y_a) with
    // 6i+11 (θz_b) at most, so the half-bandwidth is 10, and nothing couples the shafts.
    assert_eq!(model.half_bandwidth(), 10);
}

#[test]
fn json_round_trip_and_defaults() {
    let s = RotorSpec::paper();
    let text = serde_json::to_string_pretty(&s).unwrap();
    assert_eq!(RotorSpec::from_json(&text).unwrap(), s);
    // Optional fields may be left out.
    let minimal = r#"{
        "shafts": [{"material": {"E": 2.1e11, "nu": 0.3, "rho": 7850, "yield_strength": 835e6},
                    "elements": [{"length": 0.5, "outer_radius": 0.02}]}],
        "bearings": [{"node": 1, "kyy": 1e8, "kzz": 1e8}],
        "drive_node": 1
    }"#;
    let m = RotorSpec::from_json(minimal).unwrap();
    assert_eq!(m.shafts[0].elements[0].inner_radius, 0.0);
    // A file without fatigue data gets the 17CrNiMo6 defaults.
    assert_eq!(m.shafts[0].material.endurance_limit, 540e6);
    assert_eq!(m.shafts[0].material.tensile_strength, 1080e6);
    assert!(matches!(
        RotorSpec::from_json(r#"{"shafts": [], "drive_node": 1, "typo": 3}"#),
        Err(SpecError::Json(_))
    ));
}

#[test]
fn every_invalid_field_gives_its_own_error() {
    type Mutation = (&'static str, fn(&mut RotorSpec));
    let cases: Vec<Mutation> = vec![
        ("shafts[0].elements[2].length", |s| {
            s.shafts[0].elements[2].length = -0.1
        }),
        ("shafts[0].elements[2].length", |s| {
            s.shafts[0].elements[2].length = 0.0
        }),
        ("shafts[1].elements[0].outer_radius", |s| {
            s.shafts[1].elements[0].outer_radius = 0.0
        }),
        ("shafts[1].elements[0].inner_radius", |s| {
            s.shafts[1].elements[0].inner_radius = 0.015
        }),
        ("shafts[1].elements[0].inner_radius", |s| {
            s.shafts[1].elements[0].inner_radius = -1e-3
        }),
        ("shafts[0].material.E", |s| {
            s.shafts[0].material.youngs_modulus = 0.0
        }),
        ("shafts[0].material.E", |s| {
            s.shafts[0].material.youngs_modulus = f64::NAN
        }),
        ("shafts[0].material.nu", |s| s.shafts[0].material.nu = 0.5),
        ("shafts[0].material.nu", |s| s.shafts[0].material.nu = -1.0),
        ("shafts[1].material.rho", |s| {
            s.shafts[1].material.rho = -7850.0
        }),
        ("shafts[1].material.yield_strength", |s| {
            s.shafts[1].material.yield_strength = 0.0
        }),
        ("shafts[0].material.tensile_strength", |s| {
            s.shafts[0].material.tensile_strength = -1.0
        }),
        ("shafts[1].material.endurance_limit", |s| {
            s.shafts[1].material.endurance_limit = 0.0
        }),
        // The fatigue limit cannot exceed the tensile strength.
        ("shafts[0].material.endurance_limit", |s| {
            s.shafts[0].material.endurance_limit = 1.2e9
        }),
        ("shafts[1].speed_ratio", |s| {
            s.shafts[1].speed_ratio = Some(f64::INFINITY)
        }),
        ("shafts[0].elements", |s| s.shafts[0].elements.clear()),
        ("disks[1].node", |s| s.disks[1].node = 19),
        ("disks[0].node", |s| s.disks[0].node = 0),
        ("disks[0].mass", |s| s.disks[0].mass = 0.0),
        ("disks[1].ip", |s| s.disks[1].ip = -0.98),
        ("bearings[3].node", |s| s.bearings[3].node = 40),
        ("bearings[0].kyy", |s| s.bearings[0].kyy = -2e8),
        ("bearings[2].czz", |s| s.bearings[2].czz = f64::NAN),
        ("bearings[1].kyz", |s| s.bearings[1].kyz = f64::INFINITY),
        ("axial_stops[1].stiffness", |s| {
            s.axial_stops[1].stiffness = 0.0
        }),
        ("axial_stops[0].node", |s| s.axial_stops[0].node = 99),
        ("load_coupling.stiffness", |s| {
            s.load_coupling.as_mut().unwrap().stiffness = -1.0
        }),
        ("load_coupling.node", |s| {
            s.load_coupling.as_mut().unwrap().node = 19
        }),
        ("drive_node", |s| s.drive_node = 0),
        ("unbalances[1].node", |s| s.unbalances[1].node = 30),
        ("unbalances[0].mass", |s| s.unbalances[0].mass = -0.2),
        ("unbalances[1].eccentricity", |s| {
            s.unbalances[1].eccentricity = f64::NAN
        }),
        ("unbalances[0].phase", |s| {
            s.unbalances[0].phase = f64::INFINITY
        }),
        ("gear_pair.gear1_node", |s| {
            s.gear_pair.as_mut().unwrap().gear1_node = 14
        }),
        ("gear_pair.gear2_node", |s| {
            s.gear_pair.as_mut().unwrap().gear2_node = 5
        }),
        ("gear_pair.gears", |s| {
            s.gear_pair.as_mut().unwrap().gears.teeth[1] = 0
        }),
        ("gear_pair.gears", |s| {
            s.gear_pair.as_mut().unwrap().gears.normal_module = -3e-3
        }),
        ("gear_pair.drive_direction", |s| {
            s.gear_pair.as_mut().unwrap().drive_direction = 0.5
        }),
        ("gear_pair.mesh_damping_ratio", |s| {
            s.gear_pair.as_mut().unwrap().mesh_damping_ratio = -0.05
        }),
        ("gear_pair.mesh_model", |s| {
            s.gear_pair.as_mut().unwrap().mesh_model = 7
        }),
        ("gear_pair.nominal_torque", |s| {
            s.gear_pair.as_mut().unwrap().nominal_torque = f64::NAN
        }),
        ("gear_pair.centre_line_angle", |s| {
            s.gear_pair.as_mut().unwrap().centre_line_angle = f64::INFINITY
        }),
    ];
    for (field, mutate) in cases {
        let mut s = RotorSpec::paper();
        mutate(&mut s);
        let err = s.validate().expect_err(field);
        assert_eq!(path(&err).as_deref(), Some(field), "{err}");
        assert!(
            err.to_string().starts_with(field),
            "message names the field: {err}"
        );
        assert!(RotorModel::new(&s).is_err(), "assembly refuses it too");
    }
    let mut s = RotorSpec::paper();
    s.shafts.push(s.shafts[0].clone());
    assert_eq!(s.validate(), Err(SpecError::ShaftCount(3)));
    let mut s = RotorSpec::paper();
    s.gear_pair = None;
    assert_eq!(
        path(&s.validate().unwrap_err()).as_deref(),
        Some("shafts[1].speed_ratio")
    );
}

/// The JSON path of the offending field, as a user reads it in the message.
fn path(e: &SpecError) -> Option<String> {
    e.field().map(|f| f.to_string())
}
