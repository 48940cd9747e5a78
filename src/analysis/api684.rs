//! Separation margins of API RP 684 (the tutorial to API 617's lateral analysis, §SP6.8.2):
//! how far a critical speed must lie from the operating range for its amplification factor.
//!
//! ```text
//! AF = N_c / (N_2 − N_1)                   half-power points of the unbalance response
//!    ≈ 1/(2ζ) = π/δ                         from the damped mode (light damping)
//! AF < 2.5:  critically damped, no margin required
//! below the operating range:  SM_req = min(16, 17 (1 − 1/(AF − 1.5)))          [%]
//! above the operating range:  SM_req = min(26, 10 + 17 (1 − 1/(AF − 1.5)))     [%]
//! SM = (N_min − N_c)/N_c  below,  (N_c − N_max)/N_max  above                   [%]
//! ```
//! A critical inside the operating range with AF ≥ 2.5 fails.

/// Amplification factor of a mode with damping ratio ζ (AF = 1/(2ζ), ∞ for ζ = 0) [-].
pub fn amplification_factor(zeta: f64) -> f64 {
    1.0 / (2.0 * zeta)
}

/// Where a critical speed lies against the operating range.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Position {
    Below,
    Inside,
    Above,
}

/// The separation check of one critical speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Separation {
    /// Critical speed N_c \[rpm\] and its amplification factor AF [-].
    pub critical_rpm: f64,
    pub amplification: f64,
    pub position: Position,
    /// Actual margin SM [%] (0 inside the range).
    pub margin: f64,
    /// Required margin [%], `None` for AF < 2.5.
    pub required: Option<f64>,
    pub pass: bool,
}

/// The required separation margin [%] of a critical with amplification factor `af`
/// (module docs); `None` when AF < 2.5. Inside the range any AF ≥ 2.5 needs one.
pub fn required_margin(af: f64, position: Position) -> Option<f64> {
    if af < 2.5 {
        return None;
    }
    let base = if af.is_finite() {
        17.0 * (1.0 - 1.0 / (af - 1.5))
    } else {
        17.0
    };
    Some(match position {
        Position::Below | Position::Inside => base.min(16.0),
        Position::Above => (10.0 + base).min(26.0),
    })
}

/// The separation of the critical speed `critical_rpm` with amplification factor `af` from
/// the operating range [`min_rpm`, `max_rpm`] \[rpm\].
pub fn separation(critical_rpm: f64, af: f64, (min_rpm, max_rpm): (f64, f64)) -> Separation {
    let (position, margin) = if critical_rpm < min_rpm {
        (
            Position::Below,
            100.0 * (min_rpm - critical_rpm) / critical_rpm,
        )
    } else if critical_rpm > max_rpm {
        (Position::Above, 100.0 * (critical_rpm - max_rpm) / max_rpm)
    } else {
        (Position::Inside, 0.0)
    };
    let required = required_margin(af, position);
    let pass = match required {
        None => true,
        Some(r) => position != Position::Inside && margin >= r,
    };
    Separation {
        critical_rpm,
        amplification: af,
        position,
        margin,
        required,
        pass,
    }
}
