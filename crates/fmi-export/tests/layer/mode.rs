//! The mode byte of the FMU-state format.

use fmi_export::mode::{ALL_MODES, Mode};

#[test]
fn mode_byte_round_trip() {
    for m in ALL_MODES {
        assert_eq!(Mode::from_u8(m.to_u8()), Some(m));
    }
    assert_eq!(Mode::from_u8(200), None);
}
