//! The FMU-state format: round trip, every corruption refused, the checksum.

use crate::model::TEST_INFO as MODEL_INFO;
use fmi_export::mode::Mode;
use fmi_export::snapshot::{Snapshot, fnv1a_64};
use fmi_export::{ParameterValues, Value};

fn sample() -> Snapshot {
    let mut values = ParameterValues::from_start_values(&MODEL_INFO);
    if let Some(v) = MODEL_INFO
        .variables
        .iter()
        .find(|v| v.ty == fmi_export::variables::VarType::String && v.is_known())
    {
        values.set(v.vr, Value::String("{\"a\": 1} é".into()));
    }
    Snapshot {
        mode: Mode::StepComplete,
        time: 0.125,
        last_successful_time: 0.125,
        start_time: 0.0,
        stop_time: Some(1.0),
        tolerance: None,
        values,
        inputs: vec![],
        model: Some((
            ParameterValues::from_start_values(&MODEL_INFO),
            vec![1, 2, 3, 255],
        )),
    }
}

#[test]
fn round_trip() {
    let s = sample();
    assert_eq!(Snapshot::from_bytes(&s.to_bytes(), &MODEL_INFO).unwrap(), s);
}

#[test]
fn every_truncation_and_every_bit_flip_is_refused() {
    let b = sample().to_bytes();
    for n in 0..b.len() {
        assert!(
            Snapshot::from_bytes(&b[..n], &MODEL_INFO).is_err(),
            "truncated to {n}"
        );
    }
    for i in 0..b.len() {
        let mut c = b.clone();
        c[i] ^= 0x10;
        assert!(
            Snapshot::from_bytes(&c, &MODEL_INFO).is_err(),
            "flip at {i}"
        );
    }
    let mut longer = b.clone();
    longer.push(0);
    assert!(Snapshot::from_bytes(&longer, &MODEL_INFO).is_err());
}

#[test]
fn fnv_reference_values() {
    // FNV reference test vectors (Fowler/Noll/Vo, "FNV-1a 64": "" and "a").
    assert_eq!(fnv1a_64(b""), 0xcbf29ce484222325);
    assert_eq!(fnv1a_64(b"a"), 0xaf63dc4c8601ec8c);
}
