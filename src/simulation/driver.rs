//! The step driver shared by the full and the reduced fast paths: which factorization a
//! step uses, and the gyroscopic fixed point that makes a nearby one exact.
//!
//! A factorization made at speed Ω_c serves every speed Ω within [`GYRO_BAND`] of it: the
//! step solves M*(t) q̈ = f(Ω_c) − ΔΩ·G (ṽ + γΔt q̈), ΔΩ = Ω − Ω_c, by the fixed point
//! q̈_{k+1} = M*(t)⁻¹ (f(Ω_c) − ΔΩ G ṽ − γΔt ΔΩ G q̈_k), which contracts by
//! ≈ γΔt|ΔΩ|·‖M⁻¹G‖ ≪ 1, until two iterates agree to 1e-14; if they do not within
//! [`GYRO_ITERATIONS`], the step is redone with a factorization at Ω. A speed ramp thus
//! refactors once per 2 % of speed instead of every step.

use super::{StepContext, StepError};

/// Relative width of the band around Ω_c, of max(|Ω_c|, [`GYRO_FLOOR`]).
const GYRO_BAND: f64 = 0.02;
/// [rad/s]
const GYRO_FLOOR: f64 = 100.0;
/// Fixed-point iterations allowed before the step is redone with a factorization at Ω.
const GYRO_ITERATIONS: usize = 8;

/// One attempt at a fast step with the factorization at speed `omega_c`.
pub(super) trait FastStep {
    /// The step's result into the solver's work (taken when the step is accepted);
    /// `Ok(false)` if the gyroscopic fixed point did not settle.
    fn attempt(&mut self, ctx: &StepContext<'_>, omega_c: f64) -> Result<bool, StepError>;
}

/// A fast step to the speed Ω of `ctx.step`: with the state's Ω_c while Ω stays within the
/// band (else, or when the iteration does not settle, with a factorization at Ω). Returns
/// the Ω_c used, which the state keeps.
pub(super) fn fast_step(
    solver: &mut impl FastStep,
    ctx: &StepContext<'_>,
) -> Result<f64, StepError> {
    let omega = ctx.step.next.speed;
    let omega_c = gyro_reference(ctx.scalars.gyro_speed, omega);
    if solver.attempt(ctx, omega_c)? {
        return Ok(omega_c);
    }
    if omega_c != omega && solver.attempt(ctx, omega)? {
        return Ok(omega);
    }
    Err(StepError::Singular {
        time: ctx.scalars.time,
    })
}

/// The factorization speed for a step at Ω: the state's Ω_c while Ω stays within
/// [`GYRO_BAND`] of it, else Ω itself.
fn gyro_reference(omega_c: f64, omega: f64) -> f64 {
    if (omega - omega_c).abs() <= GYRO_BAND * omega_c.abs().max(GYRO_FLOOR) {
        omega_c
    } else {
        omega
    }
}

/// Fixed-point iteration x ← g(x) of the gyroscopic correction: `g(x, out)` writes the
/// next iterate into `out`; stops when two iterates agree to 1e-14 of their largest entry,
/// after at most [`GYRO_ITERATIONS`] rounds. `x` ends as the last iterate; `Ok(false)` if
/// it did not settle.
pub(super) fn gyro_fixed_point(
    x: &mut Vec<f64>,
    scratch: &mut Vec<f64>,
    mut g: impl FnMut(&[f64], &mut [f64]) -> Result<(), StepError>,
) -> Result<bool, StepError> {
    for _ in 0..GYRO_ITERATIONS {
        g(x, scratch)?;
        let (mut diff, mut size) = (0.0f64, 0.0f64);
        for (a, b) in x.iter().zip(scratch.iter()) {
            diff = diff.max((a - b).abs());
            size = size.max(b.abs());
        }
        std::mem::swap(x, scratch);
        if diff <= 1e-14 * size {
            return Ok(true);
        }
    }
    Ok(false)
}
