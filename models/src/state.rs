//! Saving and restoring the state of the stateful parts of the models, for an FMU's
//! serialized FMU state (FMI 3.0 `fmi3SerializeFMUState`, FMI 2.0
//! `fmi2SerializeFMUstate`).
//!
//! The state is what influences future outputs and cannot be rebuilt from the
//! settings: a target's measurement window, the rejection timers, the generator's
//! position, the MPC's previous plan, the wind estimate. Everything a constructor
//! derives from the settings (matrices, factorizations, scratch buffers) is not in it:
//! a restore goes into a value built from the same settings ([`SaveState::restore_state`]
//! works in place), so the bytes' size depends on the number of targets and the
//! horizon, never on how long the run has been going.
//!
//! The format is little-endian fields in a fixed order, written next to each struct
//! (`impl SaveState for …` in its module). A reader refuses truncated bytes, counts
//! larger than the bytes left, non-finite values where only finite ones can occur and
//! trailing bytes, with a [`StateError`] naming the field; it never panics on any input.
//!
//! **Adding a stateful field** to a struct that implements [`SaveState`]: write it in
//! that struct's `save_state` and read it in `restore_state` at the same place, and
//! raise the format version of the type that owns the bytes
//! ([`crate::tracking::tracker::TRACKER_STATE_VERSION`] for anything inside the
//! tracker), so bytes of the old layout are refused by name instead of misread.
//! The tracker's continuation tests (`tracking::tracker` tests,
//! `a_restored_tracker_continues_bit_identically`) then fail if a field that matters was
//! forgotten.

use rand_chacha::ChaCha8Rng;

/// A malformed state: which field, and what is wrong with it.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{what}: {message}")]
pub struct StateError {
    /// The field (e.g. `tracker.known.history.samples`).
    pub what: String,
    /// What is wrong (`truncated`, `not finite`, …).
    pub message: String,
}

impl StateError {
    /// An error of field `what`.
    #[must_use]
    pub fn new(what: impl Into<String>, message: impl Into<String>) -> Self {
        Self { what: what.into(), message: message.into() }
    }
}

/// Appends little-endian fields to a byte buffer.
#[derive(Debug, Default)]
pub struct StateWriter {
    bytes: Vec<u8>,
}

impl StateWriter {
    /// An empty writer.
    #[must_use]
    pub fn new() -> Self {
        Self::default()
    }

    /// The bytes written.
    #[must_use]
    pub fn into_bytes(self) -> Vec<u8> {
        self.bytes
    }

    /// One byte.
    pub fn u8(&mut self, v: u8) {
        self.bytes.push(v);
    }

    /// A flag as one byte (0 or 1).
    pub fn bool(&mut self, v: bool) {
        self.bytes.push(u8::from(v));
    }

    /// A `u32`.
    pub fn u32(&mut self, v: u32) {
        self.bytes.extend(v.to_le_bytes());
    }

    /// A `u64`.
    pub fn u64(&mut self, v: u64) {
        self.bytes.extend(v.to_le_bytes());
    }

    /// A count (as `u64`).
    pub fn len(&mut self, n: usize) {
        self.u64(n as u64);
    }

    /// A `u128`.
    pub fn u128(&mut self, v: u128) {
        self.bytes.extend(v.to_le_bytes());
    }

    /// An `f64` (its bits: NaN payloads survive).
    pub fn f64(&mut self, v: f64) {
        self.bytes.extend(v.to_le_bytes());
    }

    /// Several `f64` without a count (the reader knows how many).
    pub fn f64s(&mut self, v: &[f64]) {
        v.iter().for_each(|x| self.f64(*x));
    }

    /// The position of a ChaCha generator whose seed the settings give: stream and
    /// word position.
    pub fn rng(&mut self, rng: &ChaCha8Rng) {
        self.u64(rng.get_stream());
        self.u128(rng.get_word_pos());
    }
}

/// Reads what a [`StateWriter`] wrote, every read bounds-checked.
#[derive(Debug)]
pub struct StateReader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl<'a> StateReader<'a> {
    /// A reader over `bytes`.
    #[must_use]
    pub fn new(bytes: &'a [u8]) -> Self {
        Self { bytes, at: 0 }
    }

    fn take(&mut self, n: usize, what: &str) -> Result<&'a [u8], StateError> {
        let end = self
            .at
            .checked_add(n)
            .filter(|&e| e <= self.bytes.len())
            .ok_or_else(|| StateError::new(what, "truncated"))?;
        let s = &self.bytes[self.at..end];
        self.at = end;
        Ok(s)
    }

    fn array<const N: usize>(&mut self, what: &str) -> Result<[u8; N], StateError> {
        let s = self.take(N, what)?;
        let mut a = [0; N];
        a.copy_from_slice(s);
        Ok(a)
    }

    /// Bytes not read yet.
    #[must_use]
    pub fn remaining(&self) -> usize {
        self.bytes.len() - self.at
    }

    /// One byte.
    ///
    /// # Errors
    /// When truncated.
    pub fn u8(&mut self, what: &str) -> Result<u8, StateError> {
        Ok(self.array::<1>(what)?[0])
    }

    /// A flag written by [`StateWriter::bool`].
    ///
    /// # Errors
    /// When truncated, or a byte other than 0 or 1.
    pub fn bool(&mut self, what: &str) -> Result<bool, StateError> {
        match self.u8(what)? {
            0 => Ok(false),
            1 => Ok(true),
            b => Err(StateError::new(what, format!("flag byte {b} (expected 0 or 1)"))),
        }
    }

    /// A `u32`.
    ///
    /// # Errors
    /// When truncated.
    pub fn u32(&mut self, what: &str) -> Result<u32, StateError> {
        Ok(u32::from_le_bytes(self.array(what)?))
    }

    /// A `u64`.
    ///
    /// # Errors
    /// When truncated.
    pub fn u64(&mut self, what: &str) -> Result<u64, StateError> {
        Ok(u64::from_le_bytes(self.array(what)?))
    }

    /// A `u128`.
    ///
    /// # Errors
    /// When truncated.
    pub fn u128(&mut self, what: &str) -> Result<u128, StateError> {
        Ok(u128::from_le_bytes(self.array(what)?))
    }

    /// A count of items of at least `item_bytes` bytes each, refused when the bytes
    /// left cannot hold that many (so a corrupt count never allocates).
    ///
    /// # Errors
    /// When truncated or too large.
    pub fn len(&mut self, what: &str, item_bytes: usize) -> Result<usize, StateError> {
        let n = self.u64(what)?;
        usize::try_from(n)
            .ok()
            .filter(|&n| n.saturating_mul(item_bytes.max(1)) <= self.remaining())
            .ok_or_else(|| StateError::new(what, format!("count {n} larger than the bytes left")))
    }

    /// A count that must equal `expected` (a length the settings fix).
    ///
    /// # Errors
    /// When truncated or different.
    pub fn len_eq(&mut self, what: &str, expected: usize) -> Result<(), StateError> {
        let n = self.u64(what)?;
        if n == expected as u64 {
            Ok(())
        } else {
            Err(StateError::new(what, format!("length {n}, the settings give {expected}")))
        }
    }

    /// An `f64`, any bits.
    ///
    /// # Errors
    /// When truncated.
    pub fn f64(&mut self, what: &str) -> Result<f64, StateError> {
        Ok(f64::from_le_bytes(self.array(what)?))
    }

    /// A finite `f64`.
    ///
    /// # Errors
    /// When truncated or not finite.
    pub fn finite(&mut self, what: &str) -> Result<f64, StateError> {
        let v = self.f64(what)?;
        if v.is_finite() { Ok(v) } else { Err(StateError::new(what, format!("{v} is not finite"))) }
    }

    /// Fills `out` with finite `f64`s.
    ///
    /// # Errors
    /// When truncated or a value is not finite.
    pub fn finite_into(&mut self, what: &str, out: &mut [f64]) -> Result<(), StateError> {
        for v in out {
            *v = self.finite(what)?;
        }
        Ok(())
    }

    /// Restores the position written by [`StateWriter::rng`] into `rng`, which must
    /// have been seeded from the settings.
    ///
    /// # Errors
    /// When truncated.
    pub fn rng(&mut self, what: &str, rng: &mut ChaCha8Rng) -> Result<(), StateError> {
        let stream = self.u64(what)?;
        let pos = self.u128(what)?;
        rng.set_stream(stream);
        rng.set_word_pos(pos);
        Ok(())
    }

    /// Succeeds when every byte was read.
    ///
    /// # Errors
    /// Trailing bytes.
    pub fn finish(&self, what: &str) -> Result<(), StateError> {
        match self.remaining() {
            0 => Ok(()),
            n => Err(StateError::new(what, format!("{n} trailing bytes"))),
        }
    }
}

/// A part of a model whose state can be saved and restored. `restore_state` goes into
/// a value built from the same settings as the saved one. When it fails, `self` is a
/// valid value in an unspecified state (restore into a copy to keep the original; an
/// FMU does, since the export layer deserializes into a copy of the model).
pub trait SaveState {
    /// Appends the state.
    fn save_state(&self, w: &mut StateWriter);

    /// Reads the state written by [`SaveState::save_state`].
    ///
    /// # Errors
    /// Malformed bytes, naming the field.
    fn restore_state(&mut self, r: &mut StateReader<'_>) -> Result<(), StateError>;
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{RngCore, SeedableRng};

    #[test]
    fn fields_round_trip_and_malformed_bytes_are_named() {
        let mut w = StateWriter::new();
        w.u8(7);
        w.bool(true);
        w.len(2);
        w.f64s(&[1.5, -0.0]);
        w.u32(9);
        let b = w.into_bytes();
        let mut r = StateReader::new(&b);
        assert_eq!(r.u8("a"), Ok(7));
        assert_eq!(r.bool("b"), Ok(true));
        assert_eq!(r.len("n", 8), Ok(2));
        assert_eq!(r.finite("x"), Ok(1.5));
        assert_eq!(r.finite("x").map(f64::to_bits), Ok((-0.0f64).to_bits()));
        assert_eq!(r.u32("c"), Ok(9));
        assert!(r.finish("end").is_ok());
        assert_eq!(r.u8("d").unwrap_err().to_string(), "d: truncated");
        // A count larger than the bytes left, a bad flag, a NaN, trailing bytes.
        let mut r = StateReader::new(&b);
        r.u8("a").unwrap();
        r.bool("b").unwrap();
        assert!(r.len("n", 1000).unwrap_err().to_string().starts_with("n: count 2 larger"));
        let mut r = StateReader::new(&[2]);
        assert_eq!(r.bool("flag").unwrap_err().to_string(), "flag: flag byte 2 (expected 0 or 1)");
        let nan = f64::NAN.to_le_bytes();
        assert!(StateReader::new(&nan).finite("w").unwrap_err().to_string().contains("not finite"));
        assert!(StateReader::new(&[0]).finish("end").unwrap_err().to_string().contains("trailing"));
    }

    #[test]
    fn the_generator_position_round_trips() {
        let mut a = ChaCha8Rng::seed_from_u64(3);
        for _ in 0..37 {
            a.next_u32(); // inside a block, not at a boundary
        }
        let mut w = StateWriter::new();
        w.rng(&a);
        let b = w.into_bytes();
        let mut c = ChaCha8Rng::seed_from_u64(3);
        StateReader::new(&b).rng("rng", &mut c).unwrap();
        let xs: Vec<u64> = (0..100).map(|_| a.next_u64()).collect();
        let ys: Vec<u64> = (0..100).map(|_| c.next_u64()).collect();
        assert_eq!(xs, ys);
    }
}
