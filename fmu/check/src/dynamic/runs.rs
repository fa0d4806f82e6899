//! The runs: Co-Simulation at a fixed step, Model Exchange by explicit Euler with events.

use super::*;

impl Ctx {
    pub(super) fn run_cs(&self) -> Result<(Status, String), String> {
        let Some(lib) = &self.cs else {
            return Ok((Status::Skip, "not applicable: no Co-Simulation interface".into()));
        };
        let mut i = self.start_cs(lib, "run")?;
        let rows = self.full_cs(&mut i)?;
        let r = i.terminate();
        self.ok(&i, r, &self.f("Terminate", "Terminate"))?;
        let csv = self.write_csv("cs", &rows)?;
        self.finite(&rows)?;
        let end = if rows.len() < self.n + 1 {
            format!(
                " (the FMU terminated the simulation at t = {} s)",
                rows.last().map_or(self.start, |r| r[0])
            )
        } else {
            String::new()
        };
        Ok((
            Status::Pass,
            format!(
                "{} steps of {} s from {} to {} s{end}, {} outputs finite; results: {}{}",
                self.n,
                self.h,
                self.start,
                self.stop,
                self.rec.len(),
                csv.display(),
                self.note
            ),
        ))
    }

    pub(super) fn run_me(&self) -> Result<(Status, String), String> {
        let Some(lib) = &self.me else {
            return Ok((Status::Skip, "not applicable: no Model Exchange interface".into()));
        };
        let mut i = self.new_inst(lib, Kind::Me, "run-me")?;
        self.init(&mut i)?;
        let (nx, nz) = if self.m.v3 {
            let r = i.counts3();
            let (s, c) = r.clone()?;
            self.ok(&i, Ok((s, ())), "fmi3GetNumberOf…")?;
            c
        } else {
            (self.m.n_states, self.m.n_indicators)
        };
        let upd = self.f("UpdateDiscreteStates", "NewDiscreteStates");
        let mut next_time: Option<f64> = None;
        let mut events = 0usize;
        // Event iteration (after initialization the FMU is in event mode).
        // (terminate, the continuous states changed)
        let iterate =
            |i: &mut Inst<'_>, next_time: &mut Option<f64>| -> Result<(bool, bool), String> {
                let mut changed = false;
                for _ in 0..1000 {
                    let r = i.update_discrete();
                    let u = r.clone().map(|x| x.1).unwrap_or_default();
                    self.ok(i, r, &upd)?;
                    *next_time = u.next_time;
                    changed |= u.states_changed;
                    if u.terminate || !u.again {
                        return Ok((u.terminate, changed));
                    }
                }
                Err(format!("{upd} asked for more than 1000 event iterations"))
            };
        let mut terminated = iterate(&mut i, &mut next_time)?.0;
        let r = i.enter_ct();
        self.ok(&i, r, &self.f("EnterContinuousTimeMode", "EnterContinuousTimeMode"))?;
        let (mut x, mut dx, mut z, mut z2) =
            (vec![0.0; nx], vec![0.0; nx], vec![0.0; nz], vec![0.0; nz]);
        let r = i.get_states(&mut x);
        self.ok(&i, r, &self.f("GetContinuousStates", "GetContinuousStates"))?;
        let r = i.get_indicators(&mut z);
        self.ok(&i, r, &self.f("GetEventIndicators", "GetEventIndicators"))?;
        let mut t = self.start;
        let mut diverged = None::<f64>;
        let mut rows = vec![self.sample(&mut i, t)?];
        'grid: for k in 1..=self.n {
            let t_grid = self.time(k);
            while t < t_grid - 1e-12 * self.h.max(1.0) {
                if terminated {
                    break 'grid;
                }
                let t_next = match next_time {
                    Some(te) if te > t && te < t_grid => te,
                    _ => t_grid,
                };
                let r = i.get_derivatives(&mut dx);
                self.ok(&i, r, &self.f("GetContinuousStateDerivatives", "GetDerivatives"))?;
                let dt = t_next - t;
                for (xi, di) in x.iter_mut().zip(&dx) {
                    *xi += dt * di;
                }
                t = t_next;
                if x.iter().any(|v| v.is_nan() || v.abs() >= DIVERGED)
                    && dx.iter().all(|d| d.is_finite())
                {
                    diverged = Some(t);
                    break 'grid;
                }
                let r = i.set_time(t);
                self.ok(&i, r, &self.f("SetTime", "SetTime"))?;
                let r = i.set_states(&x);
                self.ok(&i, r, &self.f("SetContinuousStates", "SetContinuousStates"))?;
                let r = i.get_indicators(&mut z2);
                self.ok(&i, r, &self.f("GetEventIndicators", "GetEventIndicators"))?;
                let state_event = z.iter().zip(&z2).any(|(a, b)| (*a > 0.0) != (*b > 0.0));
                let time_event = next_time.is_some_and(|te| te <= t + 1e-12 * self.h.max(1.0));
                let r = i.completed_step();
                let (step_event, term) = r.clone().map(|x| x.1).unwrap_or_default();
                self.ok(&i, r, &self.f("CompletedIntegratorStep", "CompletedIntegratorStep"))?;
                if term {
                    terminated = true;
                }
                if state_event || time_event || step_event {
                    events += 1;
                    let r = i.enter_event_mode();
                    self.ok(&i, r, &self.f("EnterEventMode", "EnterEventMode"))?;
                    let (term, states_changed) = iterate(&mut i, &mut next_time)?;
                    terminated |= term;
                    let r = i.enter_ct();
                    self.ok(&i, r, &self.f("EnterContinuousTimeMode", "EnterContinuousTimeMode"))?;
                    if states_changed {
                        let r = i.get_states(&mut x);
                        self.ok(&i, r, &self.f("GetContinuousStates", "GetContinuousStates"))?;
                    }
                    let r = i.get_indicators(&mut z2);
                    self.ok(&i, r, &self.f("GetEventIndicators", "GetEventIndicators"))?;
                }
                std::mem::swap(&mut z, &mut z2);
            }
            rows.push(self.sample(&mut i, t_grid)?);
        }
        let r = i.terminate();
        self.ok(&i, r, &self.f("Terminate", "Terminate"))?;
        let csv = self.write_csv("me", &rows)?;
        if let Some(td) = diverged {
            return Ok((
                Status::Warn,
                format!(
                    "explicit Euler with a step of {} s diverged at t = {td} s (a state beyond {DIVERGED:e} while the derivatives were finite): the model is too stiff for this check's integrator at this step; rerun with a smaller --step; results up to there: {}{}",
                    self.h,
                    csv.display(),
                    self.note
                ),
            ));
        }
        self.finite(&rows)?;
        let end =
            if terminated { format!(" (the FMU terminated at t = {t} s)") } else { String::new() };
        Ok((
            Status::Pass,
            format!(
                "explicit Euler, {} steps of {} s to {} s, {nx} states, {nz} event indicators, {events} events{end}, {} outputs finite; results: {}{}",
                self.n,
                self.h,
                self.stop,
                self.rec.len(),
                csv.display(),
                self.note
            ),
        ))
    }

    pub(super) fn cs_or_skip(&self) -> Result<&Lib, (Status, String)> {
        self.cs.as_ref().ok_or((
            Status::Skip,
            "not run: the probes use Co-Simulation, which this FMU lacks".to_owned(),
        ))
    }
}
