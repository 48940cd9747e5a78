//! The FMU-state slots of both call-sequence oracles: what each of the [`SLOTS`] FMU states
//! a sequence juggles holds (the oracle's model when it was taken, and the bytes it was
//! serialized to), and what the standards expect of the six FMU-state functions (FMI 2.0.4
//! §2.1.8; FMI 3.0.2 §2.2.7.4), which both allow in every state. The ABI holds the C
//! pointers and makes the calls.

use super::answer::{AbiStatus, Answer, Checked, Expect};

/// The number of FMU-state slots.
pub const SLOTS: usize = 3;

/// What each slot holds: `M` is the oracle's model.
#[derive(Debug)]
pub struct Slots<M> {
    /// The model at the time the slot's FMU state was taken (or deserialized).
    taken: [Option<M>; SLOTS],
    /// The bytes the slot's FMU state was serialized to, and the model they hold.
    bytes: [Option<(Vec<u8>, M)>; SLOTS],
}

impl<M: Clone> Default for Slots<M> {
    fn default() -> Self {
        Slots {
            taken: [None, None, None],
            bytes: [None, None, None],
        }
    }
}

impl<M: Clone> Slots<M> {
    /// GetFMUstate into `slot`: OK, and the slot holds `m`.
    pub fn get(&mut self, slot: usize, m: &M, ans: &Answer<impl AbiStatus>) -> Checked {
        ans.expect(Expect::Ok)?;
        self.taken[slot] = Some(m.clone());
        Ok(())
    }

    /// SetFMUstate from `slot`: Error for a slot that holds no state (NULL, or freed);
    /// else initialized (OK, or Warning when the model rebuilt for the state reports its
    /// validity warnings) and the model it holds, which the instance continues from.
    pub fn set(&self, slot: usize, ans: &Answer<impl AbiStatus>) -> Checked<Option<M>> {
        match &self.taken[slot] {
            None => ans.expect(Expect::Error).map(|()| None),
            Some(m) => ans.expect(Expect::Initialized).map(|()| Some(m.clone())),
        }
    }

    /// FreeFMUstate of `slot`: OK, the pointer set to NULL (`nulled`), the slot empty.
    pub fn free(&mut self, slot: usize, nulled: bool, ans: &Answer<impl AbiStatus>) -> Checked {
        ans.expect(Expect::Ok)?;
        if !nulled {
            return Err(ans.fail("the freed FMU state is not NULL"));
        }
        self.taken[slot] = None;
        Ok(())
    }

    /// SerializedFMUstateSize of `slot`: Error for a slot that holds no state, else OK.
    /// Whether the slot holds one (the ABI then serializes it).
    pub fn size(&self, slot: usize, ans: &Answer<impl AbiStatus>) -> Checked<bool> {
        let held = self.taken[slot].is_some();
        ans.expect(Expect::ok_if(held))?;
        Ok(held)
    }

    /// SerializeFMUstate of `slot` (which holds a state) into `buf`: OK for a buffer of
    /// the size SerializedFMUstateSize said (`right_size`), after which the slot's bytes
    /// are `buf`; Error for any other size.
    pub fn serialize(
        &mut self,
        slot: usize,
        buf: &[u8],
        right_size: bool,
        ans: &Answer<impl AbiStatus>,
    ) -> Checked {
        ans.expect(Expect::ok_if(right_size))?;
        if right_size {
            let Some(m) = &self.taken[slot] else {
                return Err(ans.fail("serialized a slot that holds no state"));
            };
            self.bytes[slot] = Some((buf.to_vec(), m.clone()));
        }
        Ok(())
    }

    /// The bytes DeSerializeFMUstate of `slot` passes: `None` when nothing was serialized
    /// from the slot (the ABI passes NULL); with `flip`, the lowest bit of one byte
    /// flipped (a corrupted state).
    pub fn bytes(&self, slot: usize, flip: Option<usize>) -> Option<Vec<u8>> {
        let (b, _) = self.bytes[slot].as_ref()?;
        let mut b = b.clone();
        if let Some(i) = flip {
            let i = i % b.len();
            b[i] ^= 0x01;
        }
        Some(b)
    }

    /// DeSerializeFMUstate into `slot` of [`Slots::bytes`]`(slot, flip)`: Error without
    /// bytes (NULL) and for corrupted bytes; else OK, and the slot holds the model the
    /// bytes were serialized from.
    pub fn deserialize(
        &mut self,
        slot: usize,
        flip: Option<usize>,
        ans: &Answer<impl AbiStatus>,
    ) -> Checked {
        match &self.bytes[slot] {
            None => ans.expect(Expect::Error),
            Some(_) if flip.is_some() => {
                ans.expect_because(Expect::Error, "corrupted bytes accepted")
            }
            Some((_, m)) => {
                ans.expect(Expect::Ok)?;
                self.taken[slot] = Some(m.clone());
                Ok(())
            }
        }
    }
}
