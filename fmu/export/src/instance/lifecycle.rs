//! The life cycle: experiment setup, initialization, steps, terminate, reset, logging.

use super::*;

impl<M: FmuModel> Instance<M> {
    /// FMI 2.0 `fmi2SetupExperiment`: records start and stop time.
    ///
    /// # Errors
    /// Illegal state, non-finite times, stop before start.
    pub fn setup_experiment(
        &mut self,
        fname: &str,
        start_s: f64,
        stop_s: Option<f64>,
    ) -> Result<Status, String> {
        self.require(fname, StateSet::of(&[State::Instantiated]))?;
        self.set_times(start_s, stop_s)?;
        Ok(self.done())
    }

    fn set_times(&mut self, start_s: f64, stop_s: Option<f64>) -> Result<(), String> {
        if !start_s.is_finite() {
            return Err(format!("start time {} is not finite", fmt_f64(start_s)));
        }
        if let Some(stop) = stop_s {
            if stop.is_nan() || stop < start_s {
                return Err(format!(
                    "stop time {} is before start time {}",
                    fmt_f64(stop),
                    fmt_f64(start_s)
                ));
            }
        }
        self.layer.start_time_s = start_s;
        self.layer.time_s = start_s;
        self.layer.stop_time_s = stop_s;
        Ok(())
    }

    /// Enters initialization mode. `times = Some((start, stop))` for FMI 3.0 (FMI 2.0
    /// passes its times through [`Self::setup_experiment`] and gives `None`).
    ///
    /// # Errors
    /// Illegal state, bad times, model refusal.
    pub fn enter_initialization(
        &mut self,
        fname: &str,
        times: Option<(f64, Option<f64>)>,
    ) -> Result<Status, String> {
        self.require(fname, StateSet::of(&[State::Instantiated]))?;
        if let Some((start, stop)) = times {
            self.set_times(start, stop)?;
        }
        self.model.enter_initialization(self.layer.start_time_s, &mut self.log)?;
        self.layer.state = State::InitializationMode;
        Ok(self.done())
    }

    /// Leaves initialization mode: the model validates its parameters together.
    /// Co-Simulation goes to StepMode, Model Exchange to EventMode.
    ///
    /// # Errors
    /// Illegal state; the model's message for an inconsistent parameter set.
    pub fn exit_initialization(&mut self, fname: &str) -> Result<Status, String> {
        self.require(fname, StateSet::of(&[State::InitializationMode]))?;
        self.model
            .exit_initialization(&mut self.log)
            .map_err(|e| format!("initialization failed: {e}"))?;
        self.layer.state = match self.ctx.interface {
            InterfaceType::CoSimulation => State::StepMode,
            InterfaceType::ModelExchange => State::EventMode,
        };
        Ok(self.done())
    }

    /// Co-Simulation step from `t_s` (must equal the instance's time within
    /// [`TIME_TOLERANCE`] relative) by `h_s > 0`. The new time is `t_s + h_s`: the
    /// master's own communication point plus the step, never an accumulated sum.
    /// Returns the status and whether the model asks to terminate.
    ///
    /// # Errors
    /// Illegal state, time mismatch, bad step size, the model's error.
    pub fn do_step(&mut self, fname: &str, t_s: f64, h_s: f64) -> Result<(Status, bool), String> {
        self.require(fname, StateSet::of(&[State::StepMode]))?;
        self.require_interface(fname, InterfaceType::CoSimulation)?;
        if self.layer.terminate_requested {
            return Err("the model asked to terminate; call terminate".to_owned());
        }
        if !(h_s.is_finite() && h_s > 0.0) {
            return Err(format!("communication step size {} is not positive", fmt_f64(h_s)));
        }
        let now = self.layer.time_s;
        if !t_s.is_finite() || (t_s - now).abs() > TIME_TOLERANCE * now.abs().max(1.0) {
            return Err(format!(
                "currentCommunicationPoint {} does not match the FMU time {}",
                fmt_f64(t_s),
                fmt_f64(now)
            ));
        }
        let outcome = self.model.do_step(t_s, h_s, &mut self.log)?;
        self.layer.time_s = t_s + h_s;
        let terminate = outcome == StepOutcome::Terminate;
        self.layer.terminate_requested = terminate;
        if terminate {
            self.log.info(&format!(
                "{fname}: the model asks to terminate at t = {}",
                fmt_f64(t_s + h_s)
            ));
        }
        Ok((self.done(), terminate))
    }

    /// Whether the model asked to terminate (FMI 2.0 `fmi2GetBooleanStatus(fmi2Terminated)`).
    #[must_use]
    pub fn terminate_requested(&self) -> bool {
        self.layer.terminate_requested
    }

    /// Terminates the simulation.
    ///
    /// # Errors
    /// Illegal state.
    pub fn terminate(&mut self, fname: &str) -> Result<Status, String> {
        self.require(
            fname,
            StateSet::of(&[State::StepMode, State::EventMode, State::ContinuousTimeMode]),
        )?;
        self.layer.state = State::Terminated;
        Ok(self.done())
    }

    /// Back to the freshly instantiated state with start values (logging settings
    /// kept, and the FMU states handed out: they are the master's until it frees them).
    ///
    /// # Errors
    /// Model creation failure.
    pub fn reset(&mut self, fname: &str) -> Result<Status, String> {
        self.require(fname, StateSet::ANY)?;
        self.model = M::new(&self.ctx).map_err(|e| format!("model creation failed: {e}"))?;
        self.layer = LayerState::fresh();
        self.strings.clear();
        self.apply_start_values()?;
        Ok(self.done())
    }

    /// Changes debug logging.
    ///
    /// # Errors
    /// An unknown category.
    pub fn set_debug_logging(
        &mut self,
        fname: &str,
        on: bool,
        categories: &[String],
    ) -> Result<Status, String> {
        self.require(fname, StateSet::ANY)?;
        self.log.set_debug_logging(on, categories)?;
        Ok(self.done())
    }
}
