//! Rayleigh damping (paper eq. 33–34): the band edges get exactly the requested ratio, and
//! a damped complex modal analysis (second method) recovers ζ(ω) = α1/(2ω) + α2ω/2.

use std::f64::consts::PI;

use helical_gear_rotor::analysis::modal::rotor_modes_at_speed;
use helical_gear_rotor::structure::rayleigh::Rayleigh;
use helical_gear_rotor::{RotorModel, RotorSpec};

#[test]
fn band_edges_get_the_requested_ratio() {
    let r = Rayleigh::from_band(0.02, 2.0 * PI * 100.0, 2.0 * PI * 2833.33).unwrap();
    assert!((r.ratio_at(2.0 * PI * 100.0) - 0.02).abs() < 1e-15);
    assert!((r.ratio_at(2.0 * PI * 2833.33) - 0.02).abs() < 1e-15);
    assert!(
        r.ratio_at(2.0 * PI * 500.0) < 0.02,
        "inside the band the ratio dips"
    );
    assert!(Rayleigh::from_band(-0.1, 1.0, 2.0).is_err());
    assert!(Rayleigh::from_band(0.02, 0.0, 2.0).is_err());
    assert!(Rayleigh::from_band(0.02, 1.0, f64::NAN).is_err());
}

#[test]
fn damped_modes_carry_the_rayleigh_ratio() {
    let model = RotorModel::new(&RotorSpec::paper()).unwrap();
    let undamped = rotor_modes_at_speed(&model, 0.0, None, None).unwrap();
    let wi = 2.0 * PI * undamped[0].frequency_hz;
    let wj = 2.0 * PI * undamped[20].frequency_hz;
    let r = Rayleigh::from_band(0.02, wi, wj).unwrap();
    let c = r.matrix(model.mass.as_ref(), model.stiffness.as_ref());
    let damped = rotor_modes_at_speed(&model, 0.0, None, Some(c.as_ref())).unwrap();
    for (u, d) in undamped.iter().zip(&damped).take(25) {
        let w = 2.0 * PI * u.frequency_hz;
        let zeta = r.ratio_at(w);
        assert!(
            (d.damping_ratio - zeta).abs() < 1e-9,
            "{} Hz: {} vs {zeta}",
            u.frequency_hz,
            d.damping_ratio
        );
        // Damped frequency ω√(1 − ζ²).
        let wd = w * (1.0 - zeta * zeta).sqrt();
        assert!((2.0 * PI * d.frequency_hz - wd).abs() < 1e-8 * wd);
    }
}
