//! The FMU adapter in-process: the table generated from the XML, the layer's categories,
//! the build from the start values and the state bytes.

use dc_motor_pi::fmu::DcMotorFmu;
use dc_motor_pi::variables::*;
use fmi_export::{BuildEnv, FmuModel, ParameterValues};

#[test]
fn the_xml_guid_is_the_content_hash() {
    assert_eq!(
        MODEL_INFO.xml_guid, MODEL_INFO.guid,
        "fmu_scripts/dc_motor/modelDescription/modelDescription.xml: stale guid; run `bash fmu_scripts/regenerate.sh`"
    );
}

#[test]
fn every_category_the_layer_uses_is_declared() {
    let missing = fmi_export::logging::undeclared_categories(&MODEL_INFO);
    assert!(
        missing.is_empty(),
        "modelDescription.xml must declare {missing:?}"
    );
}

#[test]
fn builds_at_rest_from_the_start_values() {
    let p = ParameterValues::from_start_values(&MODEL_INFO);
    let env = BuildEnv::default();
    let mut m = DcMotorFmu::build(&p, &env).unwrap();
    assert_eq!(m.real(VR_SPEED), 0.0);
    assert_eq!(m.real(VR_TORQUE), 0.0);
    let mut bytes = Vec::new();
    m.save_state(&mut bytes);
    m.restore_state(&bytes).unwrap();
    assert!(m.restore_state(&bytes[1..]).is_err());
}
