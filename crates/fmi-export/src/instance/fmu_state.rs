//! FMU states: the instance as a [`Snapshot`] and back (fmi2GetFMUstate/SetFMUstate).

use super::Instance;
use crate::error::{FmiError, FmiResult};
use crate::mode::Mode;
use crate::model::BuildEnv;
use crate::model::FmuModel;
use crate::snapshot::Snapshot;

impl<M: FmuModel> Instance<M> {
    // ---- FMU state ----------------------------------------------------------------------

    pub fn snapshot(&self) -> Snapshot {
        let model = match (&self.model, &self.built_with) {
            (Some(m), Some(b)) => {
                let mut bytes = Vec::new();
                m.save_state(&mut bytes);
                Some((b.clone(), bytes))
            }
            _ => None,
        };
        Snapshot {
            mode: self.mode,
            time: self.time,
            last_successful_time: self.last_successful_time,
            start_time: self.start_time,
            stop_time: self.stop_time,
            tolerance: self.tolerance,
            values: self.values.clone(),
            inputs: self.inputs.clone(),
            model,
        }
    }

    /// Restores `s`. The model is reused when it was built from the same values, otherwise
    /// rebuilt from the snapshot's build values first. On failure nothing changes, except
    /// when even the previous model state cannot be put back (then: error state).
    pub fn restore(&mut self, s: &Snapshot) -> FmiResult {
        let mode = match s.mode {
            Mode::StepFailed | Mode::StepCanceled => Mode::StepComplete,
            m @ (Mode::Instantiated
            | Mode::InitializationMode
            | Mode::StepComplete
            | Mode::Terminated) => m,
            m => {
                return Err(FmiError::error(format!(
                    "an FMU state taken in state {m:?} cannot be restored"
                )));
            }
        };
        // FMI 3.0 enters Terminated on any error, also before a model exists.
        if mode == Mode::StepComplete && s.model.is_none() {
            return Err(FmiError::error(format!(
                "the FMU state claims state {mode:?} but holds no model state"
            )));
        }
        if s.inputs.len() != self.inputs.len()
            || s.inputs.iter().zip(&self.inputs).any(|(a, b)| a.vr != b.vr)
        {
            return Err(FmiError::error(
                "the FMU state's inputs do not match this FMU",
            ));
        }
        match &s.model {
            None => {
                self.model = None;
                self.built_with = None;
            }
            Some((built_with, bytes)) => {
                let reuse = self.model.is_some()
                    && !self.model_stale
                    && self.built_with.as_ref() == Some(built_with)
                    && self.start_time == s.start_time;
                if reuse {
                    let model = self.model.as_mut().expect("checked");
                    let mut backup = Vec::new();
                    model.save_state(&mut backup);
                    if let Err(e) = model.restore_state(bytes) {
                        if let Err(e2) = model.restore_state(&backup) {
                            return Err(FmiError::error(format!(
                                "the model rejected the FMU state ({e}) and its previous state could not be restored ({e2})"
                            ))
                            .into_error_state());
                        }
                        return Err(FmiError::error(format!(
                            "the model rejected the FMU state: {e}"
                        )));
                    }
                } else {
                    let env = BuildEnv {
                        resources: self.resources.as_deref(),
                        start_time: s.start_time,
                        stop_time: s.stop_time,
                        tolerance: s.tolerance,
                    };
                    let mut model = M::build(built_with, &env).map_err(|e| {
                        FmiError::error(format!(
                            "the model of the FMU state cannot be rebuilt: {e}"
                        ))
                    })?;
                    model.restore_state(bytes).map_err(|e| {
                        FmiError::error(format!("the model rejected the FMU state: {e}"))
                    })?;
                    self.model = Some(model);
                    self.built_with = Some(built_with.clone());
                }
            }
        }
        self.mode = mode;
        self.time = s.time;
        self.last_successful_time = s.last_successful_time;
        self.start_time = s.start_time;
        self.stop_time = s.stop_time;
        self.tolerance = s.tolerance;
        self.values = s.values.clone();
        self.inputs = s.inputs.clone();
        self.model_stale = self.built_with.as_ref() != Some(&self.values)
            && matches!(mode, Mode::Instantiated | Mode::InitializationMode);
        self.last_step_failed = false;
        self.event(&format!("FMU state restored (t = {})", self.time));
        // A model rebuilt for the state reports its configuration's warnings here.
        Ok(self.log_warnings())
    }
}
