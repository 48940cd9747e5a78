//! One source of truth: the guid written in modelDescription.xml must be the content hash
//! of the file (guid blanked), docs/variables.md must be the table generated from it, and
//! the interface names the project promises (docs/model.md#fmu-interface-conventions) must
//! all be declared.

use fmi_build::guid;
use helical_gear_rotor::rotor_fmu::variables::{
    Causality, GUID, MODEL_IDENTIFIER, VARIABLES, VarType, Variability, XML_GUID, variable_by_name,
};

fn xml() -> String {
    std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/modelDescription/modelDescription.xml"
    ))
    .expect("modelDescription/modelDescription.xml")
}

#[test]
fn xml_guid_is_the_content_hash() {
    let xml = xml();
    let written = guid::written_guid(&xml).expect("a guid attribute");
    let computed = guid::computed_guid(&xml);
    assert_eq!(
        written,
        computed,
        "modelDescription.xml guid is stale: {}",
        guid::REGENERATE_HINT
    );
    assert_eq!(
        GUID, computed,
        "the library was built from another XML: rebuild"
    );
    assert_eq!(XML_GUID, written);
}

#[test]
fn guid_ignores_its_own_value_and_line_endings() {
    let xml = xml();
    let crlf = xml.replace('\n', "\r\n");
    assert_eq!(guid::computed_guid(&xml), guid::computed_guid(&crlf));
    let other = guid::with_computed_guid(&xml.replacen(" guid=\"{", " guid=\"{x", 1)).unwrap();
    assert_eq!(
        guid::written_guid(&other),
        Some(guid::computed_guid(&xml).as_str()),
        "regenerate writes the hash whatever the old value"
    );
    let changed = xml.replacen("start=\"126\"", "start=\"127\"", 1);
    assert_ne!(guid::computed_guid(&changed), guid::computed_guid(&xml));
}

#[test]
fn docs_variables_md_is_generated_from_the_xml() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/variables.md");
    let written = std::fs::read_to_string(path).unwrap_or_default();
    assert!(
        written
            == fmi_tools::variables_markdown(std::path::Path::new(env!("CARGO_MANIFEST_DIR")))
                .unwrap(),
        "docs/variables.md is stale: run `bash fmu_scripts/regenerate.sh`"
    );
}

/// The FMU's interface as the project names it ("names are part of the product").
#[test]
fn interface_names_are_declared() {
    assert_eq!(MODEL_IDENTIFIER, "HelicalGearRotor");
    let mut outputs: Vec<String> = vec![];
    for g in ["gear1", "gear2"] {
        for d in ["x", "y", "z", "theta_x", "theta_y", "theta_z"] {
            outputs.push(format!("{g}.{d}"));
        }
    }
    for b in 1..=4 {
        outputs.push(format!("bearing{b}.Fy"));
        outputs.push(format!("bearing{b}.Fz"));
    }
    for n in [
        "mesh.stiffness",
        "mesh.force",
        "mesh.dte",
        "stress.von_mises_max",
        "stress.twin_shear_max",
        "stress.unified_max",
        "stress.tresca_max",
        "stress.safety_factor",
        "stress.fatigue_safety",
        "gear.contact_stress",
        "gear.contact_safety",
        "gear1.root_stress",
        "gear2.root_stress",
        "gear1.bending_safety",
        "gear2.bending_safety",
        "mesh.force_peak",
        "gear.dynamic_factor",
        "mesh.contact",
        "output_torque",
    ] {
        outputs.push(n.into());
    }
    for o in &outputs {
        let v = variable_by_name(o).unwrap_or_else(|| panic!("output {o} missing"));
        assert_eq!(v.causality, Causality::Output, "{o}");
        assert_eq!(v.variability, Variability::Continuous, "{o}");
    }
    let mut calc: Vec<String> = [
        "mesh.frequency",
        "mesh.contact_ratio",
        "mesh.overlap_ratio",
        "mesh.stiffness_mean",
    ]
    .map(String::from)
    .to_vec();
    calc.extend((1..=10).map(|i| format!("modal.f{i}")));
    for c in &calc {
        assert_eq!(
            variable_by_name(c).map(|v| v.causality),
            Some(Causality::CalculatedParameter),
            "{c}"
        );
    }
    let reals = [
        ("shaft.length", 1.0),
        ("shaft.radius", 0.015),
        ("material.E", 2.1e11),
        ("material.nu", 0.3),
        ("material.rho", 7850.0),
        ("material.yield_strength", 835e6),
        ("material.endurance_limit", 540e6),
        ("material.tensile_strength", 1080e6),
        ("gear.contact_limit", 1500e6),
        ("gear.bending_limit", 500e6),
        ("mesh.backlash", 0.0),
        ("gear.application_factor", 1.0),
        ("gear.face_load_factor", 1.0),
        ("gear.transverse_load_factor", 1.0),
        ("bearing.kyy", 2e8),
        ("bearing.kzz", 4e8),
        ("bearing.kyz", 0.0),
        ("bearing.kzy", 0.0),
        ("bearing.cyy", 0.0),
        ("bearing.czz", 0.0),
        ("bearing.kx_stop", 1e8),
        ("gear1.mass", 9.2),
        ("gear1.Id", 0.03),
        ("gear1.Ip", 0.06),
        ("gear2.mass", 46.2),
        ("gear2.Id", 0.5),
        ("gear2.Ip", 0.98),
        ("gear.normal_module", 0.003),
        ("gear.helix_angle", 20.0),
        ("gear.normal_pressure_angle", 20.0),
        ("gear.face_width", 0.03),
        ("gear.mesh_damping_ratio", 0.05),
        ("unbalance1.mass", 0.2),
        ("unbalance1.eccentricity", 0.02),
        ("unbalance2.mass", 0.2),
        ("unbalance2.eccentricity", 0.02),
        ("load.torsional_stiffness", 1e5),
        ("load.torsional_damping", 0.0),
        ("damping.ratio", 0.02),
        ("damping.f_i", 0.0),
        ("damping.f_j", 0.0),
        ("ust.b", 0.5),
        ("ust.alpha", 1.0),
        ("solver.dt", 0.0),
        ("newmark.gamma", 0.5),
        ("newmark.beta", 0.25),
        ("input_torque", 126.0),
        ("input_speed", 10000.0),
    ];
    for (n, start) in reals {
        let v = variable_by_name(n).unwrap_or_else(|| panic!("{n} missing"));
        assert_eq!(v.ty, VarType::Real, "{n}");
        assert_eq!(
            v.start,
            helical_gear_rotor::rotor_fmu::variables::Start::Real(start),
            "{n}"
        );
    }
    for (n, start) in [
        ("shaft.elements", 8),
        ("gear1.teeth", 17),
        ("gear2.teeth", 60),
        ("mesh.model", 1),
        ("unbalance.model", 2),
        ("unbalance.paper_faithful", 0),
    ] {
        let v = variable_by_name(n).unwrap_or_else(|| panic!("{n} missing"));
        assert_eq!(
            v.start,
            helical_gear_rotor::rotor_fmu::variables::Start::Integer(start),
            "{n}"
        );
    }
    assert_eq!(
        variable_by_name("model.config").map(|v| v.start),
        Some(helical_gear_rotor::rotor_fmu::variables::Start::String(""))
    );
    assert_eq!(variable_by_name("input_speed").unwrap().unit, "rpm");
    assert!(
        VARIABLES.iter().all(|v| !v.description.is_empty()),
        "every variable has a description"
    );
}
