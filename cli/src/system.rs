//! What `simulate` and `sweep` run: a built-in scenario, a scenario TOML, or an SSP system
//! (`.ssp`, read by `uavtrack-ssp`), with the project's keys for `--set` in every case.

use anyhow::Context as _;
use uavtrack_master::Scenario;
use uavtrack_recorder::SourceFile;

/// A scenario ready for `--set`, and, for an SSP, the extracted archive (kept alive until
/// the run ends) and the `.ssd` to attach to the log in place of `scenario.toml`.
#[derive(Debug)]
pub struct Loaded {
    /// The scenario.
    pub scenario: Scenario,
    /// The `.ssd`, for an SSP.
    pub source: Option<SourceFile>,
    ssp: Option<uavtrack_ssp::SspSystem>,
}

/// Whether `arg` names an SSP archive (by its extension).
#[must_use]
pub fn is_ssp(arg: &str) -> bool {
    std::path::Path::new(arg).extension().is_some_and(|e| e.eq_ignore_ascii_case("ssp"))
}

/// The kind of a system that does not say it (an SSP from another tool), from the models it
/// contains: the project's tracking loop has a `tracker`, the servo loop a `servo`.
fn kind_of(scenario: &Scenario) -> Option<&'static str> {
    let has = |id: &str| {
        scenario.instances.iter().any(|i| {
            std::path::Path::new(&i.fmu).file_stem().is_some_and(|s| s.to_string_lossy() == id)
        })
    };
    if has("tracker") {
        Some("tracking")
    } else if has("servo") {
        Some("servo")
    } else {
        None
    }
}

/// Loads a built-in, a TOML file or an `.ssp`, then applies `--fmi` and `--set`.
///
/// # Errors
/// Unknown scenario, unreadable or refused file, bad key or value.
pub fn load(arg: &str, fmi: Option<&str>, sets: &[String]) -> anyhow::Result<Loaded> {
    if !is_ssp(arg) {
        let mut scenario = uavtrack_scenarios::load(arg)?;
        if let Some(v) = fmi {
            scenario.set("fmi_version", v)?;
        }
        scenario.apply_sets(sets)?;
        return Ok(Loaded { scenario, source: None, ssp: None });
    }
    let ssp = uavtrack_ssp::open(
        std::path::Path::new(arg),
        &uavtrack_ssp::ReadOptions { keys: Some(uavtrack_scenarios::KEYS) },
    )?;
    let mut scenario = ssp.scenario.clone();
    if let Some(v) = fmi
        && v != scenario.fmi_version.major().to_string()
    {
        anyhow::bail!(
            "{arg}: --fmi {v}, but the FMUs in the archive are FMI {} (an SSP carries its own FMUs)",
            scenario.fmi_version.as_str()
        );
    }
    let sets_step =
        sets.iter().any(|s| s.split_once('=').is_some_and(|(k, _)| k.trim() == "step_s"));
    if !ssp.has_step && !sets_step {
        anyhow::bail!(
            "{arg}: the system gives no macro step (SSP 1.0 has none; uavtrack writes it in the \
             {} annotation): give one with --set step_s=…",
            uavtrack_ssp::MASTER_ANNOTATION
        );
    }
    if !ssp.has_kind {
        scenario.kind = kind_of(&scenario)
            .with_context(|| {
                format!(
                    "{arg}: the system says no kind ({} annotation) and has neither a tracker nor \
                     a servo FMU: the recorder knows the tracking and servo loops only",
                    uavtrack_ssp::MASTER_ANNOTATION
                )
            })?
            .to_owned();
    }
    // Without the annotation every instance took the (missing) macro step; a --set step_s
    // gives it to them too.
    if sets_step && !ssp.has_step {
        let mut probe = scenario.clone();
        for s in sets {
            if let Some((k, v)) = s.split_once('=')
                && k.trim() == "step_s"
            {
                probe.set("step_s", v)?;
            }
        }
        for i in &mut scenario.instances {
            if i.step_s.is_nan() {
                i.step_s = probe.step_s;
            }
        }
    }
    if scenario.duration_s.is_nan()
        && !sets.iter().any(|s| s.split_once('=').is_some_and(|(k, _)| k.trim() == "duration_s"))
    {
        anyhow::bail!(
            "{arg}: the system's DefaultExperiment gives no stopTime: give one with --set duration_s=…"
        );
    }
    scenario.apply_sets(sets)?;
    let source = SourceFile {
        name: uavtrack_ssp::SSD_NAME.to_owned(),
        media_type: uavtrack_ssp::SSD_MEDIA_TYPE.to_owned(),
        data: ssp.ssd.clone(),
    };
    Ok(Loaded { scenario, source: Some(source), ssp: Some(ssp) })
}

impl Loaded {
    /// Whether the scenario came from an SSP.
    #[must_use]
    pub fn is_ssp(&self) -> bool {
        self.ssp.is_some()
    }
}
