//! Model Exchange: time, continuous states, derivatives, nominals, event indicators
//! and the event / continuous-time modes.

use super::*;

impl<M: FmuModel> Instance<M> {
    fn require_me(&self, fname: &str, allowed: StateSet) -> Result<(), String> {
        self.require(fname, allowed)?;
        self.require_interface(fname, InterfaceType::ModelExchange)
    }

    fn check_n(&self, what: &str, n: usize) -> Result<(), String> {
        if n == self.states.len() {
            Ok(())
        } else {
            Err(format!("{what}: {n} given, the model has {} continuous states", self.states.len()))
        }
    }

    /// Sets the time (Model Exchange).
    ///
    /// # Errors
    /// Illegal state, non-finite time.
    pub fn set_time(&mut self, fname: &str, t_s: f64) -> Result<Status, String> {
        self.require_me(fname, StateSet::of(&[State::EventMode, State::ContinuousTimeMode]))?;
        if !t_s.is_finite() {
            return Err(format!("time {} is not finite", fmt_f64(t_s)));
        }
        self.layer.time_s = t_s;
        self.model.set_time(t_s);
        Ok(self.done())
    }

    /// Sets the continuous states (finite values only).
    ///
    /// # Errors
    /// Illegal state, wrong count, non-finite value.
    pub fn set_states(&mut self, fname: &str, x: &[f64]) -> Result<Status, String> {
        self.require_me(fname, StateSet::of(&[State::ContinuousTimeMode]))?;
        self.check_n("continuous states", x.len())?;
        for (vr, xi) in self.states.iter().zip(x) {
            if !xi.is_finite() {
                let v = self.var(*vr)?;
                return Err(format!("state \"{}\": value {} is not finite", v.name, fmt_f64(*xi)));
            }
        }
        for k in 0..self.states.len().min(x.len()) {
            let vr = self.states[k];
            self.write_f64(vr, x[k]).map_err(|e| self.refused("state", vr, &e))?;
        }
        Ok(self.done())
    }

    fn read_vrs(&self, vrs: &[ValueRef], out: &mut [f64]) -> Result<(), String> {
        for (vr, o) in vrs.iter().zip(out.iter_mut()) {
            let value = match self.var_pos(*vr) {
                Ok(pos) => self.read_f64_at(pos, *vr),
                Err(_) => self.model.get_f64(*vr),
            };
            *o = value.ok_or_else(|| format!("model has no value for vr {vr}"))?;
        }
        Ok(())
    }

    /// Reads the continuous states.
    ///
    /// # Errors
    /// Illegal state, wrong count.
    pub fn get_states(&mut self, fname: &str, out: &mut [f64]) -> Result<Status, String> {
        self.require_me(fname, StateSet::ME_EVAL)?;
        self.check_n("continuous states", out.len())?;
        self.read_vrs(&self.states, out)?;
        Ok(self.done())
    }

    /// Reads the state derivatives.
    ///
    /// # Errors
    /// Illegal state, wrong count.
    pub fn get_derivatives(&mut self, fname: &str, out: &mut [f64]) -> Result<Status, String> {
        self.require_me(fname, StateSet::ME_EVAL)?;
        self.check_n("state derivatives", out.len())?;
        self.read_vrs(&self.derivatives, out)?;
        Ok(self.done())
    }

    /// Nominal values of the states (all 1).
    ///
    /// # Errors
    /// Illegal state, wrong count.
    pub fn get_nominals(&mut self, fname: &str, out: &mut [f64]) -> Result<Status, String> {
        self.require_me(fname, StateSet::ME_EVAL)?;
        self.check_n("nominals", out.len())?;
        out.fill(1.0);
        Ok(self.done())
    }

    /// Event indicators: the models have none, so only `n = 0` is accepted.
    ///
    /// # Errors
    /// Illegal state, nonzero count.
    pub fn get_event_indicators(&mut self, fname: &str, n: usize) -> Result<Status, String> {
        self.require_me(fname, StateSet::ME_EVAL)?;
        if n != 0 {
            return Err(format!("{n} event indicators requested, the model has 0"));
        }
        Ok(self.done())
    }

    /// Continuous-time mode → event mode.
    ///
    /// # Errors
    /// Illegal state.
    pub fn enter_event_mode(&mut self, fname: &str) -> Result<Status, String> {
        self.require_me(fname, StateSet::of(&[State::ContinuousTimeMode]))?;
        self.layer.state = State::EventMode;
        Ok(self.done())
    }

    /// Event mode → continuous-time mode.
    ///
    /// # Errors
    /// Illegal state.
    pub fn enter_continuous_time_mode(&mut self, fname: &str) -> Result<Status, String> {
        self.require_me(fname, StateSet::of(&[State::EventMode]))?;
        self.layer.state = State::ContinuousTimeMode;
        Ok(self.done())
    }

    /// Event iteration: the models have no discrete states, so nothing to update.
    /// Returns whether the model asks to terminate.
    ///
    /// # Errors
    /// Illegal state.
    pub fn update_discrete_states(&mut self, fname: &str) -> Result<(Status, bool), String> {
        self.require_me(fname, StateSet::of(&[State::EventMode]))?;
        Ok((self.done(), self.layer.terminate_requested))
    }

    /// An integrator step is complete; returns whether the model asks to terminate.
    ///
    /// # Errors
    /// Illegal state, the model's error.
    pub fn completed_integrator_step(&mut self, fname: &str) -> Result<(Status, bool), String> {
        self.require_me(fname, StateSet::of(&[State::ContinuousTimeMode]))?;
        let outcome = self.model.completed_integrator_step(&mut self.log)?;
        if outcome == StepOutcome::Terminate {
            self.layer.terminate_requested = true;
        }
        Ok((self.done(), self.layer.terminate_requested))
    }

    /// A stub for a function the layer does not implement: logs and fails.
    ///
    /// # Errors
    /// Always.
    pub fn unsupported(&mut self, fname: &str) -> Result<Status, String> {
        Err(format!("{fname} is not supported by this FMU ({})", self.version_prefix()))
    }

    /// Getters / setters of a type no variable has: fine for zero references.
    ///
    /// # Errors
    /// Any reference (there is no variable of that type), or an illegal state.
    pub fn no_variables_of_type(
        &mut self,
        fname: &str,
        ty: &str,
        vrs: &[ValueRef],
    ) -> Result<Status, String> {
        self.require(fname, StateSet::ANY)?;
        match vrs.first() {
            None => Ok(self.done()),
            Some(vr) => match self.var(*vr) {
                Ok(v) => Err(format!(
                    "value reference {vr} is variable \"{}\" of type {}, not {ty} (unsupported type)",
                    v.name,
                    v.ty.fmi3_name()
                )),
                Err(_) => {
                    Err(format!("unknown value reference {vr} (this FMU has no {ty} variables)"))
                }
            },
        }
    }
}
