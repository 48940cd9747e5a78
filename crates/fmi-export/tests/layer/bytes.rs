//! The byte codec of the state formats.

use fmi_export::bytes::{Reader, Writer};

#[test]
fn fields_round_trip_and_truncation_names_the_field() {
    let mut buf = Vec::new();
    let mut w = Writer(&mut buf);
    w.u8(7);
    w.u32(0xdead_beef);
    w.u64(u64::MAX);
    w.f64s(&[-0.0, f64::MIN_POSITIVE, f64::NAN]);
    w.opt_f64(Some(2.5));
    w.opt_f64(None);
    let mut r = Reader::new(&buf);
    assert_eq!(r.u8("a"), Ok(7));
    assert_eq!(r.u32("b"), Ok(0xdead_beef));
    assert_eq!(r.u64("c"), Ok(u64::MAX));
    let v = r.f64s(3, "d").unwrap();
    assert_eq!(v[0].to_bits(), (-0.0f64).to_bits());
    assert_eq!(v[1], f64::MIN_POSITIVE);
    assert!(v[2].is_nan());
    assert_eq!(r.opt_f64("e"), Ok(Some(2.5)));
    assert_eq!(r.opt_f64("f"), Ok(None));
    assert_eq!(r.finish("test"), Ok(()));
    let mut short = Reader::new(&buf[..3]);
    assert!(
        short
            .u32("count")
            .unwrap_err()
            .contains("count needs 4 bytes")
    );
    assert_eq!(short.position(), 0, "a failed read consumes nothing");
}
