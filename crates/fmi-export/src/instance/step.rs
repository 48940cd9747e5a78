//! Co-simulation: input derivatives, output derivatives and fmi2DoStep with its rollback of
//! a failed step.

use super::{Instance, OK, lookup, same_time};
use crate::error::{FmiError, FmiResult};
use crate::mode::Mode;
use crate::model::FmuModel;
use crate::model::Inputs;
use crate::variables::{Causality, VarType};

impl<M: FmuModel> Instance<M> {
    // ---- co-simulation ------------------------------------------------------------------

    pub fn set_real_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        vals: &[f64],
    ) -> FmiResult {
        for ((&vr, &order), &x) in vrs.iter().zip(orders).zip(vals) {
            let info = lookup(M::INFO, vr, VarType::Real)?;
            if info.causality != Causality::Input {
                return Err(FmiError::error(format!(
                    "{} (vr {vr}) is not an input",
                    info.name
                )));
            }
            if order != 1 {
                return Err(FmiError::error(format!(
                    "derivative order {order} of {} is not supported (inputs are interpolated linearly: order 1 only)",
                    info.name
                )));
            }
            if !x.is_finite() {
                return Err(FmiError::error(format!(
                    "derivative of {} = {x} is not finite",
                    info.name
                )));
            }
        }
        for (&vr, &x) in vrs.iter().zip(vals) {
            if let Some(i) = self.inputs.iter_mut().find(|i| i.vr == vr) {
                i.slope = x;
            }
        }
        OK
    }

    pub fn get_real_output_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        out: &mut [f64],
    ) -> FmiResult {
        let mut vals = Vec::with_capacity(vrs.len());
        for (&vr, &order) in vrs.iter().zip(orders) {
            let info = lookup(M::INFO, vr, VarType::Real)?;
            if info.causality != Causality::Output {
                return Err(FmiError::error(format!(
                    "{} (vr {vr}) is not an output",
                    info.name
                )));
            }
            if !(1..=M::INFO.max_output_derivative_order).contains(&order) {
                return Err(FmiError::error(format!(
                    "derivative order {order} of {} is outside 1..={} (maxOutputDerivativeOrder)",
                    info.name,
                    M::INFO.max_output_derivative_order
                )));
            }
            let model = self
                .model
                .as_mut()
                .ok_or_else(|| FmiError::error("no model in this state"))?;
            match model.real_derivative(vr, order) {
                Some(d) => vals.push(d),
                None => {
                    return Err(FmiError::error(format!(
                        "the model provides no derivative of order {order} for {} (vr {vr})",
                        info.name
                    )));
                }
            }
        }
        out.copy_from_slice(&vals);
        OK
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> FmiResult {
        if !t.is_finite() || !same_time(t, self.time) {
            return Err(FmiError::error(format!(
                "currentCommunicationPoint = {t:e} but the FMU is at t = {:e}",
                self.time
            )));
        }
        if !(h.is_finite() && h > 0.0) {
            return Err(FmiError::error(format!(
                "communicationStepSize = {h:e} must be finite and > 0"
            )));
        }
        let t0 = self.time;
        let t1 = t0 + h;
        if let Some(stop) = self.stop_time.filter(|&s| t1 > s && !same_time(t1, s)) {
            return Err(FmiError::error(format!(
                "a step from {t0:e} by {h:e} ends after stopTime = {stop:e}"
            )));
        }
        let model = self
            .model
            .as_mut()
            .ok_or_else(|| FmiError::error("no model (not initialized)"))?;
        model.check_step(t0, h).map_err(|e| {
            FmiError::error(format!(
                "communicationStepSize = {h:e} from t = {t0:e} is refused: {e}"
            ))
        })?;
        model.checkpoint(&mut self.rollback);
        let inputs = Inputs {
            t0,
            items: &self.inputs,
        };
        match model.do_step(t0, h, &inputs) {
            Ok(()) => {
                self.time = t1;
                self.last_successful_time = t1;
                self.inputs.iter_mut().for_each(|i| i.slope = 0.0);
                self.last_step_failed = false;
                Ok(self.log_warnings())
            }
            Err(failure) => {
                if let Err(e) = model.rollback(&self.rollback) {
                    return Err(FmiError::error(format!(
                        "step from t = {t0:e} by {h:e} failed at t = {:e} ({}) and the rollback failed: {e}",
                        failure.time, failure.message
                    ))
                    .into_error_state());
                }
                self.last_step_failed = true;
                Err(FmiError {
                    enter: Some(Mode::StepFailed),
                    ..FmiError::discard(format!(
                        "step from t = {t0:e} by {h:e} failed at t = {:e}: {}; the state was rolled back to t = {t0:e} \
                         (the last successful time); restore a saved FMU state or retry the step",
                        failure.time, failure.message
                    ))
                })
            }
        }
    }

    pub fn last_successful_time(&self) -> f64 {
        self.last_successful_time
    }
    pub fn last_step_failed(&self) -> bool {
        self.last_step_failed
    }
}
