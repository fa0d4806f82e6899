//! FMU states: snapshots, the handles given to the master, and their byte format
//! (magic, version, token hash, layer state, then the model's own bytes).

use super::*;

/// Largest serialized FMU state accepted by `fmi3DeserializeFMUState` /
/// `fmi2DeSerializeFMUstate`, bytes (1 GiB): larger bytes are refused with an Error status
/// before any of them is read. A model's own `deserialize` checks every count it reads
/// against the bytes left (see [`crate::ByteReader`]), so it allocates at most about the
/// size of the state it is given.
pub const MAX_SERIALIZED_STATE_BYTES: usize = 1 << 30;

fn check_state_size(len: usize, limit: usize) -> Result<(), String> {
    if len > limit {
        return Err(format!(
            "serialized FMU state of {len} bytes refused: more than the limit of {limit} bytes \
             this FMU deserializes"
        ));
    }
    Ok(())
}

const SERIAL_MAGIC: &[u8; 8] = b"UAVTFMUS";
const SERIAL_VERSION: u16 = 2;

impl<M: FmuModel> Instance<M> {
    /// A snapshot of the model and the layer state.
    ///
    /// # Errors
    /// In the Error state.
    pub fn get_fmu_state(&mut self, fname: &str) -> Result<Snapshot<M>, String> {
        self.require(fname, StateSet::NOT_ERROR)?;
        Ok(Snapshot {
            token: M::INFO.instantiation_token,
            model: self.model.clone(),
            layer: self.layer,
        })
    }

    /// Restores a snapshot (also from the Error state).
    ///
    /// # Errors
    /// A snapshot of another model.
    pub fn set_fmu_state(&mut self, fname: &str, s: &Snapshot<M>) -> Result<Status, String> {
        self.require(fname, StateSet::ANY)?;
        if s.token != M::INFO.instantiation_token {
            return Err("FMU state belongs to another model".to_owned());
        }
        self.model = s.model.clone();
        self.layer = s.layer;
        Ok(self.done())
    }

    // ------------------------------------------------- FMU states held for the master

    fn fmu_state_index(&self, p: *mut c_void) -> Result<usize, String> {
        self.fmu_states
            .iter()
            .position(|b| std::ptr::eq(&raw const **b, p.cast::<Snapshot<M>>()))
            .ok_or_else(|| {
                "FMU state pointer is not a live FMU state of this instance (freed, or \
                 from another instance)"
                    .to_owned()
            })
    }

    /// Keeps `s` as an FMU state handed to the master and returns its pointer: in
    /// place of the live state `cur` when it is not null (FMI 3.0 §2.2.6.4: a
    /// non-null `*FMUState` is reused), a new one otherwise.
    ///
    /// # Errors
    /// A non-null `cur` that is not a live state of this instance.
    pub(crate) fn store_fmu_state(
        &mut self,
        cur: *mut c_void,
        s: Snapshot<M>,
    ) -> Result<*mut c_void, String> {
        if cur.is_null() {
            let b = Box::new(s);
            let p = std::ptr::from_ref::<Snapshot<M>>(&*b).cast_mut().cast::<c_void>();
            self.fmu_states.push(b);
            Ok(p)
        } else {
            let i = self.fmu_state_index(cur)?;
            *self.fmu_states[i] = s;
            Ok(cur)
        }
    }

    /// The live FMU state behind the master's pointer `p`.
    ///
    /// # Errors
    /// `p` is not a live state of this instance.
    pub(crate) fn fmu_state(&self, p: *mut c_void) -> Result<&Snapshot<M>, String> {
        Ok(&self.fmu_states[self.fmu_state_index(p)?])
    }

    /// [`Self::set_fmu_state`] from the master's pointer `p`.
    ///
    /// # Errors
    /// `p` is not a live state of this instance.
    pub(crate) fn set_fmu_state_at(
        &mut self,
        fname: &str,
        p: *mut c_void,
    ) -> Result<Status, String> {
        self.require(fname, StateSet::ANY)?;
        let i = self.fmu_state_index(p)?;
        let (model, layer) = (self.fmu_states[i].model.clone(), self.fmu_states[i].layer);
        self.model = model;
        self.layer = layer;
        Ok(self.done())
    }

    /// Frees the FMU state behind the master's pointer `p`.
    ///
    /// # Errors
    /// `p` is not a live state of this instance.
    pub(crate) fn free_fmu_state(&mut self, p: *mut c_void) -> Result<(), String> {
        let i = self.fmu_state_index(p)?;
        drop(self.fmu_states.swap_remove(i));
        Ok(())
    }

    /// The number of FMU states handed out and not freed yet.
    #[must_use]
    pub fn live_fmu_states(&self) -> usize {
        self.fmu_states.len()
    }

    /// The versioned byte format of a snapshot: magic `UAVTFMUS`, format version
    /// (u16 LE), token (u32 LE length + bytes), layer state (state code u8, time,
    /// start time as f64 LE bits, stop-time flag u8 + f64, terminate flag u8), model
    /// bytes (u64 LE length + bytes), FNV-1a 64 checksum of all preceding bytes.
    #[must_use]
    pub fn serialize_snapshot(s: &Snapshot<M>) -> Vec<u8> {
        let model = s.model.serialize();
        let mut b = Vec::with_capacity(64 + s.token.len() + model.len());
        b.extend_from_slice(SERIAL_MAGIC);
        b.extend_from_slice(&SERIAL_VERSION.to_le_bytes());
        b.extend_from_slice(&(s.token.len() as u32).to_le_bytes());
        b.extend_from_slice(s.token.as_bytes());
        b.push(s.layer.state.code());
        b.extend_from_slice(&s.layer.time_s.to_le_bytes());
        b.extend_from_slice(&s.layer.start_time_s.to_le_bytes());
        b.push(u8::from(s.layer.stop_time_s.is_some()));
        b.extend_from_slice(&s.layer.stop_time_s.unwrap_or(0.0).to_le_bytes());
        b.push(u8::from(s.layer.terminate_requested));
        b.extend_from_slice(&(model.len() as u64).to_le_bytes());
        b.extend_from_slice(&model);
        let sum = fnv1a(&b);
        b.extend_from_slice(&sum.to_le_bytes());
        b
    }

    /// Parses bytes written by [`Self::serialize_snapshot`] into a snapshot (the model
    /// part through [`FmuModel::deserialize`] on a clone of this instance's model).
    ///
    /// # Errors
    /// Any malformed input (never panics on garbage).
    pub fn deserialize_snapshot(
        &mut self,
        fname: &str,
        bytes: &[u8],
    ) -> Result<Snapshot<M>, String> {
        self.require(fname, StateSet::ANY)?;
        check_state_size(bytes.len(), MAX_SERIALIZED_STATE_BYTES)?;
        if bytes.len() < 8 + 8 {
            return Err(format!("serialized FMU state too short ({} bytes)", bytes.len()));
        }
        let (body, sum) = bytes.split_at(bytes.len() - 8);
        let mut r = Reader { b: body };
        if r.take(8)? != SERIAL_MAGIC {
            return Err("serialized FMU state: bad magic".to_owned());
        }
        if fnv1a(body).to_le_bytes() != sum {
            return Err("serialized FMU state: checksum mismatch (corrupted bytes)".to_owned());
        }
        let version = u16::from_le_bytes(r.array()?);
        if version != SERIAL_VERSION {
            return Err(format!("serialized FMU state: unsupported format version {version}"));
        }
        let tlen = u32::from_le_bytes(r.array()?) as usize;
        if r.take(tlen)? != M::INFO.instantiation_token.as_bytes() {
            return Err("serialized FMU state belongs to another model".to_owned());
        }
        let state = State::from_code(r.array::<1>()?[0])
            .ok_or_else(|| "serialized FMU state: bad state code".to_owned())?;
        let time_s = f64::from_le_bytes(r.array()?);
        let start_time_s = f64::from_le_bytes(r.array()?);
        let has_stop = r.array::<1>()?[0] != 0;
        let stop = f64::from_le_bytes(r.array()?);
        let terminate_requested = r.array::<1>()?[0] != 0;
        let mlen = usize::try_from(u64::from_le_bytes(r.array()?))
            .map_err(|_| "serialized FMU state: model length overflows".to_owned())?;
        let mbytes = r.take(mlen)?;
        if !r.b.is_empty() {
            return Err("serialized FMU state: trailing bytes".to_owned());
        }
        let mut model = self.model.clone();
        model.deserialize(mbytes).map_err(|e| format!("serialized FMU state: model: {e}"))?;
        Ok(Snapshot {
            token: M::INFO.instantiation_token,
            model,
            layer: LayerState {
                state,
                time_s,
                start_time_s,
                stop_time_s: has_stop.then_some(stop),
                terminate_requested,
            },
        })
    }
}

fn fnv1a(b: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &x in b {
        h ^= u64::from(x);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

struct Reader<'a> {
    b: &'a [u8],
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        if n > self.b.len() {
            return Err("serialized FMU state truncated".to_owned());
        }
        let (h, t) = self.b.split_at(n);
        self.b = t;
        Ok(h)
    }

    fn array<const N: usize>(&mut self) -> Result<[u8; N], String> {
        let s = self.take(N)?;
        let mut a = [0; N];
        a.copy_from_slice(s);
        Ok(a)
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn states_above_the_limit_are_refused_before_reading() {
        assert!(super::check_state_size(10, 10).is_ok());
        let e = super::check_state_size(11, 10).unwrap_err();
        assert_eq!(
            e,
            "serialized FMU state of 11 bytes refused: more than the limit of 10 bytes this FMU deserializes"
        );
        assert_eq!(super::MAX_SERIALIZED_STATE_BYTES, 1 << 30);
    }
}
