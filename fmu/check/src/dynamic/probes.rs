//! The misuse probes, the state round trip, reset and rerun, two instances.

use super::*;

impl Ctx {
    pub(super) fn bad_inputs(
        &self,
        values: &[f64],
        what: &str,
    ) -> Result<(Status, String), String> {
        let lib = match self.cs_or_skip() {
            Ok(l) => l,
            Err(s) => return Ok(s),
        };
        let inputs: Vec<&Var> = self
            .m
            .vars
            .iter()
            .filter(|v| v.causality == "input" && v.ty == "Float64" && !v.array)
            .collect();
        if inputs.is_empty() {
            return Ok((Status::Skip, "not applicable: no Float64 inputs".into()));
        }
        let (mut accepted, mut rejected) = (Vec::new(), Vec::new());
        for &x in values {
            let mut i = self.start_cs(lib, "probe")?;
            let vrs: Vec<u32> = inputs.iter().map(|v| v.vr).collect();
            let r = i.set_real(&vrs, &vec![x; vrs.len()]);
            let (s, _) = r?;
            if !st(s) {
                rejected.push(format!(
                    "{} of {x} returned {}",
                    self.f("SetFloat64", "SetReal"),
                    status_name(s)
                ));
                continue;
            }
            let (s, _) = i.do_step(self.start, self.h)?;
            if !st(s) {
                rejected.push(format!(
                    "{x}: {} returned {}",
                    self.f("DoStep", "DoStep"),
                    status_name(s)
                ));
                continue;
            }
            let row = self.sample(&mut i, self.start + self.h).unwrap_or_default();
            let bad = row.iter().skip(1).filter(|y| !y.is_finite()).count();
            accepted.push(format!("{x} (then {bad} of {} outputs non-finite)", self.rec.len()));
        }
        let n = inputs.len();
        if accepted.is_empty() {
            Ok((
                Status::Pass,
                format!("{what} on all {n} Float64 inputs rejected: {}", rejected.join("; ")),
            ))
        } else {
            Ok((
                Status::Warn,
                format!(
                    "{what} on all {n} Float64 inputs accepted silently (status OK from set and doStep): {}",
                    accepted.join(", ")
                ),
            ))
        }
    }

    pub(super) fn param_range(&self) -> Result<(Status, String), String> {
        let lib = match self.cs_or_skip() {
            Ok(l) => l,
            Err(s) => return Ok(s),
        };
        let Some(p) = self.m.vars.iter().find(|v| {
            v.causality == "parameter"
                && !v.array
                && matches!(v.ty.as_str(), "Float64" | "Int32")
                && (v.max.is_some() || v.min.is_some())
        }) else {
            return Ok((
                Status::Skip,
                "not applicable: no Float64/Int32 parameter with min or max".into(),
            ));
        };
        let x = match (p.max, p.min) {
            (Some(hi), _) => hi + hi.abs().max(1.0),
            (None, Some(lo)) => lo - lo.abs().max(1.0),
            _ => unreachable!(),
        };
        let mut i = self.new_inst(lib, Kind::Cs, "probe")?;
        let (s, _) = if p.ty == "Float64" {
            i.set_real(&[p.vr], &[x])?
        } else {
            i.set_int(&[p.vr], &[x.clamp(f64::from(i32::MIN), f64::from(i32::MAX)) as i32])?
        };
        let bound = |b: Option<f64>| b.map_or("-".to_owned(), |x| x.to_string());
        let range = format!("[{}, {}]", bound(p.min), bound(p.max));
        if !st(s) {
            return Ok((
                Status::Pass,
                format!("{:?} = {x} outside {range}: set returned {}", p.name, status_name(s)),
            ));
        }
        let (s1, _) = i.enter_init(self.start, Some(self.stop))?;
        let s2 = if st(s1) { i.exit_init()?.0 } else { s1 };
        if !st(s2) {
            return Ok((
                Status::Pass,
                format!(
                    "{:?} = {x} outside {range}: initialization returned {}",
                    p.name,
                    status_name(s2)
                ),
            ));
        }
        Ok((
            Status::Warn,
            format!("{:?} = {x} outside {range} accepted (set and initialization OK)", p.name),
        ))
    }

    pub(super) fn call_order(&self) -> Result<(Status, String), String> {
        let lib = match self.cs_or_skip() {
            Ok(l) => l,
            Err(s) => return Ok(s),
        };
        let step = self.f("DoStep", "DoStep");
        let mut accepted = Vec::new();
        let mut i = self.new_inst(lib, Kind::Cs, "probe")?;
        let (s, _) = i.do_step(self.start, self.h)?;
        let before = status_name(s);
        if st(s) {
            accepted.push(format!("{step} before initialization"));
        }
        let (s, _) = i.exit_init()?;
        let exit = status_name(s);
        if st(s) {
            accepted.push(format!(
                "{} without entering it",
                self.f("ExitInitializationMode", "ExitInitializationMode")
            ));
        }
        drop(i);
        let mut i = self.start_cs(lib, "probe")?;
        let r = i.terminate();
        self.ok(&i, r, &self.f("Terminate", "Terminate"))?;
        let (s, _) = i.do_step(self.start, self.h)?;
        let after = status_name(s);
        if st(s) {
            accepted.push(format!("{step} after Terminate"));
        }
        let msg = format!(
            "{step} before initialization: {before}; ExitInitializationMode first: {exit}; {step} after Terminate: {after}"
        );
        if accepted.is_empty() {
            Ok((Status::Pass, msg))
        } else {
            Ok((Status::Warn, format!("accepted {}: {msg}", accepted.join(", "))))
        }
    }

    pub(super) fn bad_vr(&self) -> Result<(Status, String), String> {
        let lib = match self.cs_or_skip() {
            Ok(l) => l,
            Err(s) => return Ok(s),
        };
        let used: std::collections::BTreeSet<u32> = self.m.vars.iter().map(|v| v.vr).collect();
        let Some(bad) = (0..u32::MAX).rev().find(|r| !used.contains(r)) else {
            return Ok((Status::Skip, "no unused value reference".into()));
        };
        let mut i = self.start_cs(lib, "probe")?;
        let mut x = [0.0];
        let (g, _) = i.get_real(&[bad], &mut x)?;
        let (s, _) = i.set_real(&[bad], &[1.0])?;
        let msg = format!(
            "unknown valueReference {bad}: {} returned {}, {} returned {}",
            self.f("GetFloat64", "GetReal"),
            status_name(g),
            self.f("SetFloat64", "SetReal"),
            status_name(s)
        );
        if st(g) || st(s) {
            Ok((Status::Warn, format!("accepted an {msg}")))
        } else {
            Ok((Status::Pass, msg))
        }
    }

    pub(super) fn wrong_type(&self) -> Result<(Status, String), String> {
        let lib = match self.cs_or_skip() {
            Ok(l) => l,
            Err(s) => return Ok(s),
        };
        let ints = crate::model::by_vr(&self.m);
        let Some(v) = self.m.vars.iter().find(|v| {
            v.ty == "Float64"
                && !v.array
                && !ints.contains_key(&("Int32".to_owned(), v.vr))
                && (self.m.v3 || !ints.contains_key(&("Enumeration".to_owned(), v.vr)))
        }) else {
            return Ok((
                Status::Skip,
                "not applicable: no Float64 variable without an Int32 of the same value reference"
                    .into(),
            ));
        };
        let mut i = self.start_cs(lib, "probe")?;
        let mut x = [0];
        let (s, _) = i.get_int(&[v.vr], &mut x)?;
        let msg = format!(
            "{} of the Float64 {:?} (vr {}) returned {}",
            self.f("GetInt32", "GetInteger"),
            v.name,
            v.vr,
            status_name(s)
        );
        if st(s) { Ok((Status::Warn, format!("accepted: {msg}"))) } else { Ok((Status::Pass, msg)) }
    }

    pub(super) fn state(&self) -> Result<(Status, String), String> {
        let lib = match self.cs_or_skip() {
            Ok(l) => l,
            Err(s) => return Ok(s),
        };
        let iface = self.m.cs.as_ref().expect("cs");
        if !iface.can_get_set_state {
            return Ok((Status::Skip, "not applicable: canGetAndSetFMUState is false".into()));
        }
        let mid = self.n / 2;
        let mut i = self.start_cs(lib, "state")?;
        self.steps(&mut i, 0, mid)?;
        let r = i.get_state();
        let s = r.clone().map(|x| x.1).unwrap_or(std::ptr::null_mut());
        self.ok(&i, r, &self.f("GetFMUState", "GetFMUstate"))?;
        let blob = if iface.can_serialize {
            let r = i.serialize(s);
            let b = r.clone().map(|x| x.1).unwrap_or_default();
            self.ok(&i, r, &self.f("SerializeFMUState", "SerializeFMUstate"))?;
            Some(b)
        } else {
            None
        };
        let a = self.steps(&mut i, mid, self.n)?;
        let r = i.set_state(s);
        self.ok(&i, r, &self.f("SetFMUState", "SetFMUstate"))?;
        let b = self.steps(&mut i, mid, self.n)?;
        if let Some(d) = first_diff(&a, &b, &self.rec) {
            return Ok((Status::Fail, format!("after SetFMUState the continuation differs: {d}")));
        }
        let r = i.free_state(s);
        self.ok(&i, r, &self.f("FreeFMUState", "FreeFMUstate"))?;
        let Some(blob) = blob else {
            return Ok((
                Status::Pass,
                format!(
                    "get/set state at step {mid} of {}: continuation bit-identical (serialization not declared)",
                    self.n
                ),
            ));
        };
        // The blob restored into the first instance and into a fresh one.
        let mut msgs = Vec::new();
        for (which, fresh) in [("the same instance", false), ("a fresh instance", true)] {
            let mut j;
            let inst = if fresh {
                j = self.start_cs(lib, "state2")?;
                &mut j
            } else {
                &mut i
            };
            let r = inst.deserialize(&blob);
            let s2 = r.clone().map(|x| x.1).unwrap_or(std::ptr::null_mut());
            if let Err(e) = self.ok(inst, r, &self.f("DeserializeFMUState", "DeSerializeFMUstate"))
            {
                return Ok((
                    Status::Fail,
                    format!(
                        "the serialized state ({} bytes) does not restore into {which}: {e}",
                        blob.len()
                    ),
                ));
            }
            let r = inst.set_state(s2);
            if let Err(e) = self.ok(inst, r, &self.f("SetFMUState", "SetFMUstate")) {
                return Ok((
                    Status::Fail,
                    format!("the deserialized state does not restore into {which}: {e}"),
                ));
            }
            let c = self.steps(inst, mid, self.n)?;
            if let Some(d) = first_diff(&a, &c, &self.rec) {
                return Ok((
                    Status::Fail,
                    format!(
                        "the serialized state ({} bytes) restored into {which}: the continuation differs: {d}",
                        blob.len()
                    ),
                ));
            }
            let _ = inst.free_state(s2);
            msgs.push(which);
        }
        Ok((
            Status::Pass,
            format!(
                "state at step {mid} of {}: get/set, and serialized ({} bytes) into {}: continuations bit-identical",
                self.n,
                blob.len(),
                msgs.join(" and ")
            ),
        ))
    }

    pub(super) fn reset(&self) -> Result<(Status, String), String> {
        let lib = match self.cs_or_skip() {
            Ok(l) => l,
            Err(s) => return Ok(s),
        };
        let mut i = self.start_cs(lib, "reset")?;
        let a = self.full_cs(&mut i)?;
        let r = i.reset();
        self.ok(&i, r, &self.f("Reset", "Reset"))?;
        self.init(&mut i)?;
        let b = self.full_cs(&mut i)?;
        match first_diff(&a, &b, &self.rec) {
            Some(d) => {
                Ok((Status::Fail, format!("the run after Reset differs from the first: {d}")))
            }
            None => Ok((
                Status::Pass,
                format!("Reset, initialize and rerun: {} rows bit-identical", a.len()),
            )),
        }
    }

    pub(super) fn two_instances(&self) -> Result<(Status, String), String> {
        let lib = match self.cs_or_skip() {
            Ok(l) => l,
            Err(s) => return Ok(s),
        };
        if self.m.cs.as_ref().is_some_and(|c| c.only_once_per_process) {
            return Ok((
                Status::Skip,
                "not applicable: canBeInstantiatedOnlyOncePerProcess".into(),
            ));
        }
        let single = {
            let mut i = self.start_cs(lib, "single")?;
            self.full_cs(&mut i)?
        };
        let mut a = self.start_cs(lib, "a")?;
        let mut b = self.start_cs(lib, "b")?;
        let (mut ra, mut rb) =
            (vec![self.sample(&mut a, self.start)?], vec![self.sample(&mut b, self.start)?]);
        for k in 0..self.n {
            let ((sa, ta), (sb, tb)) =
                (self.steps_t(&mut a, k, k + 1)?, self.steps_t(&mut b, k, k + 1)?);
            let done = ta || tb;
            ra.extend(sa);
            rb.extend(sb);
            if done {
                break;
            }
        }
        if let Some(d) = first_diff(&single, &ra, &self.rec) {
            return Ok((
                Status::Fail,
                format!("instance a, stepped beside b, differs from a single instance: {d}"),
            ));
        }
        if let Some(d) = first_diff(&single, &rb, &self.rec) {
            return Ok((
                Status::Fail,
                format!("instance b, stepped beside a, differs from a single instance: {d}"),
            ));
        }
        Ok((
            Status::Pass,
            format!(
                "two instances stepped alternately: both bit-identical to a single instance ({} rows)",
                single.len()
            ),
        ))
    }
}
