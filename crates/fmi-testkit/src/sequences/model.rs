//! The oracle's model of an instance, the same for both ABIs but for their states (`S`,
//! mapped onto the [`Phase`]s of the value rules): the experiment and the current
//! communication point, whether a model was built and whether the values set may make
//! building it fail; and the rules of the standards that read and update them (the
//! experiment's arguments, ExitInitializationMode, the setters and the Real getter, the
//! steps and the time they advance), each checking a call's [`Answer`]. What an ABI decides
//! differently (its state table, what an error does to the state, its own argument
//! conventions) stays with the ABI.

use super::answer::{AbiStatus, Answer, Checked, Expect, Status};
use super::logging::{NOT_BUILT, STEP_FAILED, STEP_REFUSED};
use super::oracle::{
    LONGEST_STEP, Phase, computed, integers_settable, reals_gettable, reals_settable, same_time,
    string_settable,
};
use fmi_export::variables::ModelInfo;

/// What the oracle knows about the instance (what an FMU state holds), in the ABI's
/// states `S`.
#[derive(Clone, Debug)]
pub struct Model<S> {
    pub st: S,
    /// The current communication point.
    pub time: f64,
    pub start: f64,
    pub stop: Option<f64>,
    /// A parameter, a start value or the configuration (model.config) was set to a value
    /// the physics may refuse (building or stepping the model may then fail), or a start
    /// time other than 0 was given.
    pub maybe_bad: bool,
    /// Whether a model has been built (ExitInitializationMode, or a computed value read in
    /// Initialization Mode): what computed values in FMI 3.0's Terminated come from. FMI
    /// 2.0 reaches stepping and Terminated only through ExitInitializationMode, so it has a
    /// model wherever it may read computed values or output derivatives.
    pub has_model: bool,
}

/// What a DoStep's answer was, as [`Model::step`] judged it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stepped {
    /// OK or Warning: the time advanced by the step.
    Advanced,
    /// Discard: the step failed and was rolled back; the time is where it was.
    Discarded,
    /// Error from a legal step: the model built from the values set refused it.
    Refused,
    /// Error from an illegal step.
    Illegal,
}

impl<S: Copy + Into<Phase>> Model<S> {
    /// A fresh instance in state `st` (Instantiated), at time 0 with no experiment.
    pub fn new(st: S) -> Self {
        Model {
            st,
            time: 0.0,
            start: 0.0,
            stop: None,
            maybe_bad: false,
            has_model: false,
        }
    }

    /// The phase of the value rules.
    pub fn phase(&self) -> Phase {
        self.st.into()
    }

    /// The experiment of fmi2SetupExperiment (FMI 2.0.4 §2.1.6) or of
    /// fmi3EnterInitializationMode (FMI 3.0.2 §2.3.2): OK for a finite startTime, a
    /// stopTime (if defined) that is a number not before it and a tolerance (if defined)
    /// finite and > 0, else Error. An accepted experiment sets the start time, the current
    /// time and the stop time; a start time other than 0 may be refused by the model.
    /// Whether it was accepted.
    pub fn experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
        ans: &Answer<impl AbiStatus>,
    ) -> Checked<bool> {
        let good = start.is_finite()
            && stop.is_none_or(|t| !t.is_nan() && t >= start)
            && tolerance.is_none_or(|t| t.is_finite() && t > 0.0);
        ans.expect(Expect::ok_if(good))?;
        if good {
            self.start = start;
            self.time = start;
            self.stop = stop;
            if start != 0.0 {
                self.maybe_bad = true; // the model may refuse a start time
            }
        }
        Ok(good)
    }

    /// ExitInitializationMode (FMI 2.0.4 §2.1.6; FMI 3.0.2 §2.3.3) builds the model:
    /// initialized (OK, or Warning with the model's validity warnings: the paper's case has
    /// them, the parameters set may remove them), or, where the values set may make building
    /// fail, Error with [`NOT_BUILT`] logged. Success enters `stepping` at the start time,
    /// with a model. Whether it succeeded.
    pub fn exit_initialization(
        &mut self,
        stepping: S,
        ans: &Answer<impl AbiStatus>,
    ) -> Checked<bool> {
        ans.expect(Expect::Initialized.or_error_if(self.maybe_bad))?;
        let built = Expect::Initialized.admits(ans.status());
        if built {
            self.st = stepping;
            self.time = self.start;
            self.has_model = true;
        } else {
            ans.error_logged(NOT_BUILT)?;
        }
        Ok(built)
    }

    /// A Real get of `vrs` (fmi2GetReal, fmi3GetFloat64; FMI 2.0.4 §2.1.7, FMI 3.0.2
    /// §2.3.2): Error unless the ABI's own argument checks hold (`args`) and every variable
    /// can be read now ([`reals_gettable`]); a computed value read in Initialization Mode
    /// builds the model, which may fail where the values set may make it (Error), and
    /// then is built; else OK.
    pub fn get_reals(
        &mut self,
        info: &ModelInfo,
        vrs: &[u32],
        args: bool,
        ans: &Answer<impl AbiStatus>,
    ) -> Checked {
        let valid = args && reals_gettable(info, vrs, self.phase(), self.has_model);
        let builds =
            self.phase() == Phase::Initialization && vrs.iter().any(|&v| computed(info, v));
        ans.expect(if valid {
            Expect::Ok.or_error_if(builds && self.maybe_bad)
        } else {
            Expect::Error
        })?;
        if builds && ans.status() == Status::Ok {
            self.has_model = true;
        }
        Ok(())
    }

    /// A Real set of `items` (fmi2SetReal, fmi3SetFloat64): OK if the ABI's own argument
    /// checks hold (`args`) and [`reals_settable`], else Error. Parameters and the inputs'
    /// start values set before stepping are what the model is built from.
    pub fn set_reals(
        &mut self,
        info: &ModelInfo,
        items: &[(u32, f64)],
        args: bool,
        ans: &Answer<impl AbiStatus>,
    ) -> Checked {
        let valid = args && reals_settable(info, items, self.phase());
        ans.expect(Expect::ok_if(valid))?;
        if valid
            && !items.is_empty()
            && matches!(self.phase(), Phase::Instantiated | Phase::Initialization)
        {
            self.maybe_bad = true;
        }
        Ok(())
    }

    /// An Integer set of `items` (fmi2SetInteger, fmi3SetInt32): OK if
    /// [`integers_settable`], else Error; the values set may make building or stepping
    /// the model fail.
    pub fn set_integers(
        &mut self,
        info: &ModelInfo,
        items: &[(u32, i32)],
        ans: &Answer<impl AbiStatus>,
    ) -> Checked {
        let valid = integers_settable(info, items, self.phase());
        ans.expect(Expect::ok_if(valid))?;
        if valid && !items.is_empty() {
            self.maybe_bad = true;
        }
        Ok(())
    }

    /// A String set of `vr` (fmi2SetString, fmi3SetString; a model.config): OK if
    /// [`string_settable`], else Error; the configuration set may make building or
    /// stepping the model fail.
    pub fn set_string(
        &mut self,
        info: &ModelInfo,
        vr: u32,
        ans: &Answer<impl AbiStatus>,
    ) -> Checked {
        let valid = string_settable(info, vr, self.phase());
        ans.expect(Expect::ok_if(valid))?;
        if valid {
            self.maybe_bad = true;
        }
        Ok(())
    }

    /// Whether DoStep(`t`, `h`) is a legal step (FMI 2.0.4 §4.2.2 fmi2DoStep, §2.1.6
    /// stopTime; FMI 3.0.2 §4.2.1 fmi3DoStep, §2.3.2 stopTime): `t` is the current
    /// communication point ([`same_time`]), `h` is finite and > 0, the step does not end
    /// past the stop time (beyond [`same_time`]), and `h` is below [`LONGEST_STEP`] (the
    /// model's internal step limit refuses huge steps).
    pub fn step_legal(&self, t: f64, h: f64) -> bool {
        let t1 = self.time + h;
        t.is_finite()
            && same_time(t, self.time)
            && h.is_finite()
            && h > 0.0
            && !self
                .stop
                .is_some_and(|stop| t1 > stop && !same_time(t1, stop))
            && h < LONGEST_STEP
    }

    /// Judges DoStep's answer to a step of `h`, legal or not (`legal`: [`Model::step_legal`]
    /// and the ABI's own argument checks), and advances the time. An illegal step: Error.
    /// A legal one: OK or Warning (an explicit solver.dt that aliases the mesh), the time
    /// advanced by `h` (FMI 3.0.2 §4.2.1: only DoStep changes the time); Discard (a
    /// diverging step, rolled back) with [`STEP_FAILED`] logged; or, where the values set
    /// may make the model refuse it (its internal step limit), Error with [`STEP_REFUSED`]
    /// logged.
    pub fn step(&mut self, legal: bool, h: f64, ans: &Answer<impl AbiStatus>) -> Checked<Stepped> {
        if !legal {
            ans.expect(Expect::Error)?;
            return Ok(Stepped::Illegal);
        }
        match ans.status() {
            Status::Ok | Status::Warning => {
                self.time += h;
                Ok(Stepped::Advanced)
            }
            Status::Discard => {
                ans.discard_logged(STEP_FAILED)?;
                Ok(Stepped::Discarded)
            }
            Status::Error if self.maybe_bad => {
                ans.error_logged(STEP_REFUSED)?;
                Ok(Stepped::Refused)
            }
            _ => Err(ans.fail("a legal step: expected OK, Warning or Discard")),
        }
    }
}
