//! The child's context: the FMU loaded once, instances made, initialized, stepped and
//! sampled, results written as CSV.

use super::*;

impl Ctx {
    pub(super) fn load(fmu: &Path, opts: &Options) -> Result<Self, String> {
        let dir = tempfile::tempdir().map_err(|e| e.to_string())?;
        uavtrack_master::fmu::extract_archive(fmu, dir.path()).map_err(|e| e.to_string())?;
        let xml = std::fs::read_to_string(dir.path().join("modelDescription.xml"))
            .map_err(|e| e.to_string())?;
        let doc = roxmltree::Document::parse(&xml).map_err(|e| e.to_string())?;
        let m = crate::model::read(&doc);
        let open = |i: &Option<crate::model::Interface>| -> Result<Option<Lib>, String> {
            let Some(i) = i else { return Ok(None) };
            let p = crate::binary::library_path(dir.path(), &m, &i.model_identifier)
                .ok_or_else(|| format!("no binary for {} on this platform", i.model_identifier))?;
            Lib::open(&p, m.v3).map(Some)
        };
        let cs = open(&m.cs)?;
        let me = open(&m.me)?;
        let start = m.start.unwrap_or(0.0);
        let mut stop = opts.stop.or(m.stop).unwrap_or(start + 1.0);
        // A default experiment far longer than the FMU's fixed internal step can cover in a
        // check (Roberts: 1e8 s of 1e-3 s steps) is shortened to MAX_INTERNAL_STEPS steps.
        let mut note = String::new();
        if let (None, Some(f)) = (opts.stop, m.cs.as_ref().and_then(|c| c.fixed_internal_step)) {
            if f > 0.0 && (stop - start) / f > MAX_INTERNAL_STEPS {
                stop = start + MAX_INTERNAL_STEPS * f;
                note = format!(
                    "; stop time shortened to {stop} s ({MAX_INTERNAL_STEPS:e} internal steps of the fixedInternalStepSize {f} s; --stop-time overrides)"
                );
            }
        }
        let h = opts.step.or(m.step).unwrap_or((stop - start) / 500.0);
        let n = if h > 0.0 { ((stop - start) / h).round().max(0.0) as usize } else { 0 };
        let rec = m
            .vars
            .iter()
            .filter(|v| v.causality == "output" && !v.array)
            .filter(|v| {
                matches!(v.ty.as_str(), "Float64" | "Int32" | "Boolean")
                    || (!m.v3 && v.ty == "Enumeration")
            })
            .cloned()
            .collect();
        Ok(Self {
            m,
            fmu: fmu.to_owned(),
            dir,
            cs,
            me,
            start,
            stop,
            h,
            n,
            out_dir: opts.out_dir.clone(),
            rec,
            note,
        })
    }

    pub(super) fn check(&self, id: &str) -> Check {
        let v3 = self.m.v3;
        let r = match id {
            "run-cs" => self.run_cs(),
            "run-me" => self.run_me(),
            "nan-inputs" => self.bad_inputs(&[f64::NAN], "NaN"),
            "inf-inputs" => self.bad_inputs(&[f64::INFINITY, f64::NEG_INFINITY], "±inf"),
            "param-range" => self.param_range(),
            "call-order" => self.call_order(),
            "bad-vr" => self.bad_vr(),
            "wrong-type" => self.wrong_type(),
            "state" => self.state(),
            "reset" => self.reset(),
            "two-instances" => self.two_instances(),
            _ => Err(format!("unknown check {id}")),
        };
        match r {
            Ok((s, msg)) => mk(v3, id, s, msg),
            Err(e) => mk(v3, id, Status::Fail, e),
        }
    }

    pub(super) fn f(&self, v3: &str, v2: &str) -> String {
        if self.m.v3 { format!("fmi3{v3}") } else { format!("fmi2{v2}") }
    }

    pub(super) fn new_inst<'a>(
        &self,
        lib: &'a Lib,
        kind: Kind,
        name: &str,
    ) -> Result<Inst<'a>, String> {
        Inst::new(lib, kind, name, &self.m.token, &self.dir.path().join("resources"))
    }

    pub(super) fn ok(
        &self,
        inst: &Inst<'_>,
        r: crate::ffi::R<impl Sized>,
        call: &str,
    ) -> Result<(), String> {
        match r {
            Err(e) => Err(e),
            Ok((s, _)) if st(s) => Ok(()),
            Ok((s, _)) => {
                let log = inst.take_log();
                let log = if log.is_empty() {
                    String::new()
                } else {
                    format!("; the FMU logged: {}", log.join(" "))
                };
                Err(format!("{call} returned {}{log}", status_name(s)))
            }
        }
    }

    /// A started CS instance (instantiated, initialized).
    pub(super) fn start_cs<'a>(&self, lib: &'a Lib, name: &str) -> Result<Inst<'a>, String> {
        let mut i = self.new_inst(lib, Kind::Cs, name)?;
        self.init(&mut i)?;
        Ok(i)
    }

    pub(super) fn init(&self, i: &mut Inst<'_>) -> Result<(), String> {
        let r = i.enter_init(self.start, Some(self.stop));
        self.ok(
            i,
            r,
            &self.f("EnterInitializationMode", "SetupExperiment/EnterInitializationMode"),
        )?;
        let r = i.exit_init();
        self.ok(i, r, &self.f("ExitInitializationMode", "ExitInitializationMode"))
    }

    pub(super) fn sample(&self, i: &mut Inst<'_>, t: f64) -> Result<Vec<f64>, String> {
        let mut row = Vec::with_capacity(self.rec.len() + 1);
        row.push(t);
        for v in &self.rec {
            let x = match v.ty.as_str() {
                "Float64" => {
                    let mut x = [0.0];
                    let r = i.get_real(&[v.vr], &mut x);
                    self.ok(i, r, &self.f("GetFloat64", "GetReal"))?;
                    x[0]
                }
                "Boolean" => {
                    let mut x = [false];
                    let r = i.get_bool(&[v.vr], &mut x);
                    self.ok(i, r, &self.f("GetBoolean", "GetBoolean"))?;
                    f64::from(u8::from(x[0]))
                }
                _ => {
                    let mut x = [0];
                    let r = i.get_int(&[v.vr], &mut x);
                    self.ok(i, r, &self.f("GetInt32", "GetInteger"))?;
                    f64::from(x[0])
                }
            };
            row.push(x);
        }
        Ok(row)
    }

    pub(super) fn time(&self, k: usize) -> f64 {
        self.start + k as f64 * self.h
    }

    /// Steps `from..to` (step indices), sampling after each. When the FMU asks to terminate
    /// the simulation (FMI 3.0 `terminateSimulation`; FMI 2.0 Discard with
    /// `fmi2Terminated`), the rows stop there: fewer than `to - from` rows (FMI 3.0 includes
    /// the row of the step that asked, which completed; FMI 2.0 does not).
    pub(super) fn steps(&self, i: &mut Inst<'_>, from: usize, to: usize) -> Result<Rows, String> {
        self.steps_t(i, from, to).map(|x| x.0)
    }

    /// [`Self::steps`], and whether the FMU asked to terminate.
    pub(super) fn steps_t(
        &self,
        i: &mut Inst<'_>,
        from: usize,
        to: usize,
    ) -> Result<(Rows, bool), String> {
        let mut rows = Vec::new();
        for k in from..to {
            let t = self.time(k);
            let r = i.do_step(t, self.h);
            if let Ok((s, true)) = r {
                if st(s) {
                    rows.push(self.sample(i, self.time(k + 1))?);
                }
                if st(s) || s == 2 {
                    return Ok((rows, true));
                }
            }
            self.ok(i, r, &format!("{}({t}, {})", self.f("DoStep", "DoStep"), self.h))?;
            rows.push(self.sample(i, self.time(k + 1))?);
        }
        Ok((rows, false))
    }

    pub(super) fn full_cs(&self, i: &mut Inst<'_>) -> Result<Rows, String> {
        let mut rows = vec![self.sample(i, self.start)?];
        rows.extend(self.steps(i, 0, self.n)?);
        Ok(rows)
    }

    pub(super) fn write_csv(&self, kind: &str, rows: &Rows) -> Result<PathBuf, String> {
        std::fs::create_dir_all(&self.out_dir)
            .map_err(|e| format!("{}: {e}", self.out_dir.display()))?;
        let stem = self.fmu.file_stem().map_or("fmu".into(), |s| s.to_string_lossy().into_owned());
        let p =
            self.out_dir.join(format!("{stem}.fmi{}.{kind}.csv", if self.m.v3 { 3 } else { 2 }));
        let mut s = String::from("time");
        for v in &self.rec {
            s.push(',');
            s.push_str(&csv_field(&v.name));
        }
        s.push('\n');
        for r in rows {
            let line: Vec<String> = r.iter().map(|x| format!("{x:?}")).collect();
            s.push_str(&line.join(","));
            s.push('\n');
        }
        std::fs::write(&p, s).map_err(|e| format!("{}: {e}", p.display()))?;
        Ok(p)
    }

    pub(super) fn finite(&self, rows: &Rows) -> Result<(), String> {
        for r in rows {
            for (j, x) in r.iter().enumerate().skip(1) {
                if !x.is_finite() {
                    return Err(format!(
                        "output {:?} is {x} at t = {}",
                        self.rec[j - 1].name,
                        r[0]
                    ));
                }
            }
        }
        Ok(())
    }
}
