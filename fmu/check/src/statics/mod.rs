//! Static checks: the archive's layout and the modelDescription's structure and semantic
//! rules, each check reporting every offender it finds (never stopping at the first).

use std::collections::{BTreeMap, BTreeSet};
use std::io::Read as _;
use std::path::Path;

use crate::model::{self, Model, TYPES3};
use crate::{Category, Check, Status};

mod schema;
mod structure;
#[cfg(test)]
mod tests;
mod variables;

use schema::schema;
use structure::structure;
use variables::variables;

/// The section of the standard a check comes from.
pub(crate) fn clause(v3: bool, topic: &str) -> String {
    let (s3, s2) = match topic {
        "archive" => ("§2.5 FMU distribution", "§2.3 FMU distribution"),
        "xml" => ("§2.4 model description", "§2.2 model description"),
        "root" => ("§2.4.1 fmiModelDescription", "§2.2.1 fmiModelDescription"),
        "units" => ("§2.4.2 unit definitions", "§2.2.2 unit definitions"),
        "types" => ("§2.4.3 type definitions", "§2.2.3 type definitions"),
        "experiment" => ("§2.4.5 default experiment", "§2.2.5 default experiment"),
        "vars" => ("§2.4.7 model variables", "§2.2.7 model variables"),
        "combos" => (
            "§2.4.7.4 causality × variability × initial",
            "§2.2.7 causality × variability × initial",
        ),
        "start" => ("§2.4.7.5 start values", "§2.2.7 start values"),
        "structure" => ("§2.4.8 model structure", "§2.2.8 model structure"),
        "api" => ("§2.3 API, §3 ME, §4 CS", "§2.1 API, §3.2 ME, §4.2 CS"),
        "cs" => ("§4 Co-Simulation", "§4.2 Co-Simulation"),
        "me" => ("§3 Model Exchange", "§3.2 Model Exchange"),
        "state" => ("§2.3.6 FMU state", "§2.1.8 FMU state"),
        "lifecycle" => ("§2.3.1 state machine", "§2.1.5/§4.2.4 state machine"),
        "getset" => ("§2.3.4 getting and setting values", "§2.1.7 getting and setting values"),
        "reset" => ("§2.3.2 fmi3Reset", "§2.1.6 fmi2Reset"),
        "clocks" => ("§2.4.7.1 clocks, §5 Scheduled Execution", ""),
        _ => ("", ""),
    };
    format!("FMI {} {}", if v3 { "3.0" } else { "2.0" }, if v3 { s3 } else { s2 })
}

struct Out {
    v3: bool,
    checks: Vec<Check>,
}

impl Out {
    fn add(&mut self, id: &str, topic: &str, problems: &[String], ok: &str) {
        self.add_w(id, topic, problems, &[], ok);
    }

    fn add_w(&mut self, id: &str, topic: &str, problems: &[String], warnings: &[String], ok: &str) {
        let (status, message) = if !problems.is_empty() {
            (Status::Fail, summarize(problems))
        } else if !warnings.is_empty() {
            (Status::Warn, summarize(warnings))
        } else {
            (Status::Pass, ok.to_owned())
        };
        self.checks.push(Check {
            id: format!("static.{id}"),
            category: Category::Static,
            status,
            clause: clause(self.v3, topic),
            message,
        });
    }
}

fn summarize(p: &[String]) -> String {
    let mut s = p.iter().take(8).cloned().collect::<Vec<_>>().join("; ");
    if p.len() > 8 {
        s.push_str(&format!("; … and {} more", p.len() - 8));
    }
    s
}

/// The archive's entries and the modelDescription text, or why not.
fn read_archive(path: &Path) -> Result<(Vec<String>, Option<String>), String> {
    let file = std::fs::File::open(path).map_err(|e| format!("cannot open: {e}"))?;
    let mut z = zip::ZipArchive::new(file).map_err(|e| format!("not a zip archive: {e}"))?;
    let names: Vec<String> = z.file_names().map(str::to_owned).collect();
    let xml = match z.by_name("modelDescription.xml") {
        Ok(e) => {
            let mut s = String::new();
            e.take(64 << 20)
                .read_to_string(&mut s)
                .map_err(|e| format!("modelDescription.xml: {e}"))?;
            Some(s)
        }
        Err(_) => None,
    };
    Ok((names, xml))
}

/// Runs every static check; the model (for the later checks) when the XML parsed.
pub fn run(path: &Path) -> (Vec<Check>, Option<Model>) {
    // The version is not known yet for the first checks: guess 3.0 for the clause text and
    // fix it once the root is read.
    let mut out = Out { v3: true, checks: Vec::new() };
    let (names, xml) = match read_archive(path) {
        Ok(x) => x,
        Err(e) => {
            out.add("archive", "archive", &[e], "");
            return (out.checks, None);
        }
    };
    let Some(xml) = xml else {
        out.add(
            "archive",
            "archive",
            &["the archive has no modelDescription.xml at its root".into()],
            "",
        );
        return (out.checks, None);
    };
    let doc = match roxmltree::Document::parse_with_options(
        &xml,
        roxmltree::ParsingOptions { allow_dtd: false, ..Default::default() },
    ) {
        Ok(d) => d,
        Err(e) => {
            out.v3 = !xml.contains("fmiVersion=\"2.0\"");
            archive_layout(&mut out, &names, None);
            out.add(
                "xml.well-formed",
                "xml",
                &[format!("modelDescription.xml is not well-formed XML: {e}")],
                "",
            );
            return (out.checks, None);
        }
    };
    let root = doc.root_element();
    let version = root.attribute("fmiVersion").unwrap_or("");
    out.v3 = !version.starts_with('2');
    let m = model::read(&doc);
    archive_layout(&mut out, &names, Some(&m));
    out.add("xml.well-formed", "xml", &[], "modelDescription.xml is well-formed XML");
    schema(&mut out, &doc, version);
    if !(version == "2.0" || version.starts_with("3.")) {
        return (out.checks, None);
    }
    variables(&mut out, &doc, &m);
    structure(&mut out, &doc, &m);
    experiment(&mut out, &m);
    if m.clocks {
        out.checks.push(Check {
            id: "static.clocks".into(),
            category: Category::Static,
            status: Status::Skip,
            clause: clause(true, "clocks"),
            message: "unsupported: the Clock variables' own attributes (intervals, priorities) are not checked"
                .into(),
        });
    }
    (out.checks, Some(m))
}

fn archive_layout(out: &mut Out, names: &[String], m: Option<&Model>) {
    let mut problems = Vec::new();
    let mut warnings = Vec::new();
    let has_sources = names.iter().any(|n| n.starts_with("sources/"));
    let bin_dirs: BTreeSet<&str> = names
        .iter()
        .filter_map(|n| n.strip_prefix("binaries/"))
        .filter_map(|r| r.split('/').next())
        .filter(|d| !d.is_empty())
        .collect();
    if let Some(m) = m {
        let platform = uavtrack_master::fmu::platform_dir(if m.v3 {
            uavtrack_master::FmiVersion::V3
        } else {
            uavtrack_master::FmiVersion::V2
        })
        .unwrap_or_default();
        let ext = if cfg!(target_os = "macos") {
            "dylib"
        } else if cfg!(windows) {
            "dll"
        } else {
            "so"
        };
        for (what, i) in
            [("CoSimulation", &m.cs), ("ModelExchange", &m.me), ("ScheduledExecution", &m.se)]
        {
            let Some(i) = i else { continue };
            let want = format!("binaries/{platform}/{}.{ext}", i.model_identifier);
            if !names.contains(&want) {
                let msg = format!("{what}: no {want} (binaries for: {})", fmt_set(&bin_dirs));
                if has_sources {
                    warnings.push(format!("{msg}; sources/ present"))
                } else {
                    problems.push(msg)
                }
            }
        }
    }
    if bin_dirs.is_empty() && !has_sources {
        problems.push("neither binaries/ nor sources/".into());
    }
    for n in names {
        if n.starts_with('/') || n.split('/').any(|c| c == "..") {
            problems.push(format!("entry {n:?} leaves the archive"));
        }
    }
    let res = if names.iter().any(|n| n.starts_with("resources/")) {
        "resources/ present"
    } else {
        "no resources/"
    };
    out.add_w(
        "archive",
        "archive",
        &problems,
        &warnings,
        &format!("zip with modelDescription.xml, binaries for {}, {res}", fmt_set(&bin_dirs)),
    );
}

fn fmt_set(s: &BTreeSet<&str>) -> String {
    if s.is_empty() { "none".into() } else { s.iter().copied().collect::<Vec<_>>().join(", ") }
}

fn pos(doc: &roxmltree::Document<'_>, n: roxmltree::Node<'_, '_>) -> String {
    let p = doc.text_pos_at(n.range().start);
    format!("line {}", p.row)
}

/// The default experiment: stop time not before the start time, a positive step size.
fn experiment(out: &mut Out, m: &Model) {
    let mut p = Vec::new();
    if let (Some(a), Some(b)) = (m.start, m.stop) {
        if b < a {
            p.push(format!("stopTime {b} < startTime {a}"));
        }
    }
    if let Some(h) = m.step {
        if h.is_nan() || h <= 0.0 {
            p.push(format!("stepSize {h} is not positive"));
        }
    }
    out.add(
        "default-experiment",
        "experiment",
        &p,
        &format!("start {:?}, stop {:?}, step {:?}", m.start, m.stop, m.step),
    );
}
