//! A step split at flank crossings (docs/model.md#backlash-and-contact-loss): with backlash
//! the contact state must be constant within each part of an internal step, so a step
//! whose mesh deflection δ_n leaves the state's band is taken again to the crossing, the
//! state switches to the band entered, and the rest follows the same way.

use super::restore::Checkpoint;
use super::{Simulation, StepError};
use crate::gear::backlash::Backlash;

/// The checkpoints of a step with backlash: its start (restored when a later part fails)
/// and the start of its current part.
#[derive(Debug, Clone, Default)]
pub(super) struct ContactWork {
    start: Checkpoint,
    part: Checkpoint,
}

/// Flank crossings located within one internal step before the rest is taken whole.
const MAX_CROSSINGS: usize = 8;

/// A crossing within this fraction of a part's start or end is taken at that end.
const MIN_PART: f64 = 1e-9;

impl Simulation {
    /// One internal step of size h \[s\]: inputs ramped by their rates, φ1 += Ωh + ½Ω̇h².
    /// With backlash the step is split at each flank crossing, so that the contact state
    /// is constant within each part (docs/model.md#backlash-and-contact-loss); on error the
    /// state before the step is kept.
    pub fn step(&mut self, h: f64) -> Result<(), StepError> {
        if !(h.is_finite() && h > 0.0) {
            return Err(StepError::InvalidStep(format!("step size {h}")));
        }
        let backlash = match &self.sys.model.mesh {
            Some(m) if m.has_backlash() => m.backlash,
            _ => return self.step_in_state(h),
        };
        let mut work = std::mem::take(&mut self.contact_work);
        let result = self.split_at_crossings(h, &backlash, &mut work);
        self.contact_work = work;
        result
    }

    /// A step of size h in parts, each in one contact state: the step is taken in the
    /// current state; if the Hermite interpolant of its δ_n leaves the state's band at
    /// t < h, it is taken again to t, the state switches to the band entered, and the rest
    /// follows the same way. After [`MAX_CROSSINGS`] crossings in one step the rest is taken
    /// in one part, and the state follows where it ends.
    fn split_at_crossings(
        &mut self,
        h: f64,
        backlash: &Backlash,
        work: &mut ContactWork,
    ) -> Result<(), StepError> {
        let ContactWork { start, part } = work;
        // A failed first part leaves the state as it was; after a split the start, copied
        // then from the first part's checkpoint, is restored.
        let mut split = false;
        let mut rest = h;
        for _ in 0..MAX_CROSSINGS {
            let before = self.mesh_deflection();
            self.checkpoint(part);
            self.step_in_state(rest)
                .map_err(|e| self.restore_start(split, start, e))?;
            let after = self.mesh_deflection();
            let state = self.scalars.contact;
            let Some((t, next)) = backlash.first_crossing(state, before, after, rest) else {
                return Ok(());
            };
            if t >= rest * (1.0 - MIN_PART) {
                // The crossing is the step's end: keep it, and go on in the band entered.
                self.scalars_mut().contact = next;
                return Ok(());
            }
            if !split {
                start.copy_from(part);
                split = true;
            }
            self.rollback(part)?;
            if t > rest * MIN_PART {
                self.step_in_state(t)
                    .map_err(|e| self.restore_start(split, start, e))?;
                rest -= t;
            }
            self.scalars_mut().contact = next;
        }
        self.step_in_state(rest)
            .map_err(|e| self.restore_start(split, start, e))?;
        let (d, _) = self.mesh_deflection();
        self.scalars_mut().contact = backlash.state_of(d);
        Ok(())
    }

    /// After a failed part: the state before the step again (`start`, once `split`), and
    /// the error.
    fn restore_start(&mut self, split: bool, start: &Checkpoint, e: StepError) -> StepError {
        if split {
            self.rollback(start)
                .expect("a checkpoint of this simulation fits it");
        }
        e
    }
}
