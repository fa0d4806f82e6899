//! Checked getters and setters: type, causality, variability, state and range checked
//! before the model sees a value.

use super::*;

impl<M: FmuModel> Instance<M> {
    /// Reads Float64 (FMI 2.0 Real) variables.
    ///
    /// # Errors
    /// Illegal state, unknown reference, wrong type, length mismatch.
    pub fn get_f64(
        &mut self,
        fname: &str,
        vrs: &[ValueRef],
        out: &mut [f64],
    ) -> Result<Status, String> {
        self.require(fname, StateSet::ANY)?;
        Self::check_lengths(vrs.len(), out.len())?;
        for (vr, o) in vrs.iter().zip(out.iter_mut()) {
            let (pos, v) = self.typed_pos(*vr, VarType::Float64)?;
            *o = if v.causality == Causality::Independent {
                self.layer.time_s
            } else {
                self.read_f64_at(pos, *vr)
                    .ok_or_else(|| format!("model has no value for \"{}\" (vr {vr})", v.name))?
            };
        }
        Ok(self.done())
    }

    /// Reads Int32 (FMI 2.0 Integer) variables.
    ///
    /// # Errors
    /// As [`Self::get_f64`].
    pub fn get_i32(
        &mut self,
        fname: &str,
        vrs: &[ValueRef],
        out: &mut [i32],
    ) -> Result<Status, String> {
        self.require(fname, StateSet::ANY)?;
        Self::check_lengths(vrs.len(), out.len())?;
        for (vr, o) in vrs.iter().zip(out.iter_mut()) {
            let (pos, v) = self.typed_pos(*vr, VarType::Int32)?;
            *o = self
                .read_i32_at(pos, *vr)
                .ok_or_else(|| format!("model has no value for \"{}\" (vr {vr})", v.name))?;
        }
        Ok(self.done())
    }

    /// Reads Boolean variables.
    ///
    /// # Errors
    /// As [`Self::get_f64`].
    pub fn get_bool(
        &mut self,
        fname: &str,
        vrs: &[ValueRef],
        out: &mut [bool],
    ) -> Result<Status, String> {
        self.require(fname, StateSet::ANY)?;
        Self::check_lengths(vrs.len(), out.len())?;
        for (vr, o) in vrs.iter().zip(out.iter_mut()) {
            let (pos, v) = self.typed_pos(*vr, VarType::Boolean)?;
            *o = self
                .read_bool_at(pos, *vr)
                .ok_or_else(|| format!("model has no value for \"{}\" (vr {vr})", v.name))?;
        }
        Ok(self.done())
    }

    /// Reads String variables into C string pointers that stay valid until the next
    /// string getter call on this instance (or its reset / free).
    ///
    /// # Errors
    /// As [`Self::get_f64`]; a string with an interior NUL.
    pub fn get_str(
        &mut self,
        fname: &str,
        vrs: &[ValueRef],
        out: &mut [*const c_char],
    ) -> Result<Status, String> {
        self.require(fname, StateSet::ANY)?;
        Self::check_lengths(vrs.len(), out.len())?;
        let mut fresh = Vec::with_capacity(vrs.len());
        for vr in vrs {
            let v = self.typed_var(*vr, VarType::String)?;
            let s = self
                .model
                .get_str(*vr)
                .ok_or_else(|| format!("model has no value for \"{}\" (vr {vr})", v.name))?;
            fresh.push(
                CString::new(s)
                    .map_err(|_| format!("value of \"{}\" contains a NUL character", v.name))?,
            );
        }
        for (o, c) in out.iter_mut().zip(&fresh) {
            // The heap buffer of a CString does not move when the Vec holding it moves.
            *o = c.as_ptr();
        }
        self.strings = fresh;
        Ok(self.done())
    }

    // ---------------------------------------------------------------- setters

    /// Sets Float64 variables. All values are checked (state, causality, finite,
    /// `[min, max]`) before any is stored; on error nothing changes.
    ///
    /// # Errors
    /// The first violation, naming the variable and the value.
    pub fn set_f64(
        &mut self,
        fname: &str,
        vrs: &[ValueRef],
        vals: &[f64],
    ) -> Result<Status, String> {
        self.require(fname, StateSet::NOT_ERROR)?;
        Self::check_lengths(vrs.len(), vals.len())?;
        for (vr, x) in vrs.iter().zip(vals) {
            let v = self.typed_var(*vr, VarType::Float64)?;
            self.check_settable(v)?;
            Self::check_range(v, *x)?;
        }
        for (vr, x) in vrs.iter().zip(vals) {
            self.write_f64(*vr, *x).map_err(|e| self.refused("variable", *vr, &e))?;
        }
        Ok(self.done())
    }

    /// Sets Int32 variables (checked like [`Self::set_f64`]).
    ///
    /// # Errors
    /// The first violation.
    pub fn set_i32(
        &mut self,
        fname: &str,
        vrs: &[ValueRef],
        vals: &[i32],
    ) -> Result<Status, String> {
        self.require(fname, StateSet::NOT_ERROR)?;
        Self::check_lengths(vrs.len(), vals.len())?;
        for (vr, x) in vrs.iter().zip(vals) {
            let v = self.typed_var(*vr, VarType::Int32)?;
            self.check_settable(v)?;
            Self::check_range(v, f64::from(*x))?;
        }
        for (vr, x) in vrs.iter().zip(vals) {
            self.write_i32(*vr, *x).map_err(|e| self.refused("variable", *vr, &e))?;
        }
        Ok(self.done())
    }

    /// Sets Boolean variables.
    ///
    /// # Errors
    /// The first violation.
    pub fn set_bool(
        &mut self,
        fname: &str,
        vrs: &[ValueRef],
        vals: &[bool],
    ) -> Result<Status, String> {
        self.require(fname, StateSet::NOT_ERROR)?;
        Self::check_lengths(vrs.len(), vals.len())?;
        for vr in vrs {
            let v = self.typed_var(*vr, VarType::Boolean)?;
            self.check_settable(v)?;
        }
        for (vr, x) in vrs.iter().zip(vals) {
            self.write_bool(*vr, *x).map_err(|e| self.refused("variable", *vr, &e))?;
        }
        Ok(self.done())
    }

    /// Sets String variables.
    ///
    /// # Errors
    /// The first violation.
    pub fn set_str(
        &mut self,
        fname: &str,
        vrs: &[ValueRef],
        vals: &[&str],
    ) -> Result<Status, String> {
        self.require(fname, StateSet::NOT_ERROR)?;
        Self::check_lengths(vrs.len(), vals.len())?;
        for vr in vrs {
            let v = self.typed_var(*vr, VarType::String)?;
            self.check_settable(v)?;
        }
        for (vr, x) in vrs.iter().zip(vals) {
            self.model.set_str(*vr, x).map_err(|e| self.refused("variable", *vr, &e))?;
        }
        Ok(self.done())
    }
}
