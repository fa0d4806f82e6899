//! Static checks: the archive's layout and the modelDescription's structure and semantic
//! rules, each check reporting every offender it finds (never stopping at the first).

use std::collections::{BTreeMap, BTreeSet};
use std::io::Read as _;
use std::path::Path;

use crate::model::{self, Model, TYPES3};
use crate::{Category, Check, Status};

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

/// Element and attribute structure of the schema (the parts a tool relies on).
fn schema(out: &mut Out, doc: &roxmltree::Document<'_>, version: &str) {
    let v3 = out.v3;
    let root = doc.root_element();
    let mut p = Vec::new();
    if root.tag_name().name() != "fmiModelDescription" {
        p.push(format!(
            "the root element is <{}>, not <fmiModelDescription>",
            root.tag_name().name()
        ));
    }
    if !(version == "2.0" || version.starts_with("3.")) {
        p.push(format!("fmiVersion {version:?} is neither 2.0 nor 3.x"));
    }
    for a in ["modelName", if v3 { "instantiationToken" } else { "guid" }] {
        if root.attribute(a).is_none() {
            p.push(format!("<fmiModelDescription> lacks the required attribute {a}"));
        }
    }
    let allowed: &[&str] = if v3 {
        &[
            "ModelExchange",
            "CoSimulation",
            "ScheduledExecution",
            "UnitDefinitions",
            "TypeDefinitions",
            "LogCategories",
            "DefaultExperiment",
            "Annotations",
            "ModelVariables",
            "ModelStructure",
        ]
    } else {
        &[
            "ModelExchange",
            "CoSimulation",
            "UnitDefinitions",
            "TypeDefinitions",
            "LogCategories",
            "DefaultExperiment",
            "VendorAnnotations",
            "ModelVariables",
            "ModelStructure",
        ]
    };
    let mut seen = BTreeMap::new();
    for c in root.children().filter(roxmltree::Node::is_element) {
        let n = c.tag_name().name();
        if !allowed.contains(&n) {
            p.push(format!("unknown element <{n}> in <fmiModelDescription> ({})", pos(doc, c)));
        }
        *seen.entry(n).or_insert(0) += 1;
        if ["ModelExchange", "CoSimulation", "ScheduledExecution"].contains(&n)
            && c.attribute("modelIdentifier").is_none_or(str::is_empty)
        {
            p.push(format!("<{n}> lacks modelIdentifier"));
        }
    }
    for (n, k) in &seen {
        if *k > 1 {
            p.push(format!("<{n}> appears {k} times (at most once)"));
        }
    }
    if !["ModelExchange", "CoSimulation", "ScheduledExecution"].iter().any(|n| seen.contains_key(n))
    {
        p.push("no interface element (ModelExchange, CoSimulation or ScheduledExecution)".into());
    }
    for req in ["ModelVariables", "ModelStructure"] {
        if !seen.contains_key(req) {
            p.push(format!("no <{req}>"));
        }
    }
    // Variables: element names, required attributes, enumerated attribute values.
    let causalities: &[&str] = if v3 {
        &[
            "parameter",
            "calculatedParameter",
            "structuralParameter",
            "input",
            "output",
            "local",
            "independent",
        ]
    } else {
        &["parameter", "calculatedParameter", "input", "output", "local", "independent"]
    };
    let variabilities = ["constant", "fixed", "tunable", "discrete", "continuous"];
    let initials = ["exact", "approx", "calculated"];
    for mv in root.children().filter(|c| c.has_tag_name("ModelVariables")) {
        for v in mv.children().filter(roxmltree::Node::is_element) {
            let tag = v.tag_name().name();
            let at = pos(doc, v);
            if v3 && !TYPES3.contains(&tag) || !v3 && tag != "ScalarVariable" {
                p.push(format!("unknown element <{tag}> in <ModelVariables> ({at})"));
                continue;
            }
            if v.attribute("name").is_none() {
                p.push(format!("<{tag}> without name ({at})"));
            }
            match v.attribute("valueReference") {
                None => p.push(format!("<{tag}> without valueReference ({at})")),
                Some(s) if s.trim().parse::<u32>().is_err() => {
                    p.push(format!(
                        "valueReference {s:?} is not an unsigned 32-bit integer ({at})"
                    ));
                }
                _ => {}
            }
            for (a, vals) in [
                ("causality", causalities),
                ("variability", &variabilities[..]),
                ("initial", &initials[..]),
            ] {
                if let Some(x) = v.attribute(a).filter(|x| !vals.contains(x)) {
                    p.push(format!("{a}=\"{x}\" is not one of {} ({at})", vals.join(", ")));
                }
            }
            if !v3 && model::type_child2(v).is_none() {
                p.push(format!("<ScalarVariable> needs exactly one of Real, Integer, Boolean, String, Enumeration ({at})"));
            }
        }
    }
    out.add(
        "schema",
        "xml",
        &p,
        "elements, required attributes and attribute values as the schema says",
    );
}

fn parse_ok(ty: &str, s: &str) -> bool {
    let ok1 = |t: &str| match ty {
        "Float32" | "Float64" => t.parse::<f64>().is_ok() || ["INF", "-INF", "NaN"].contains(&t),
        "Int8" => t.parse::<i8>().is_ok(),
        "UInt8" => t.parse::<u8>().is_ok(),
        "Int16" => t.parse::<i16>().is_ok(),
        "UInt16" => t.parse::<u16>().is_ok(),
        "Int32" | "Enumeration" => t.parse::<i32>().is_ok(),
        "UInt32" => t.parse::<u32>().is_ok(),
        "Int64" => t.parse::<i64>().is_ok(),
        "UInt64" => t.parse::<u64>().is_ok(),
        "Boolean" => ["true", "false", "1", "0"].contains(&t),
        _ => true,
    };
    if ty == "String" || ty == "Binary" {
        return true;
    }
    let parts: Vec<&str> = s.split_whitespace().collect();
    !parts.is_empty() && parts.iter().all(|t| ok1(t))
}

/// Names, value references, combinations, start values, units, type definitions.
fn variables(out: &mut Out, doc: &roxmltree::Document<'_>, m: &Model) {
    let v3 = m.v3;
    let root = doc.root_element();
    // Units and display units.
    let mut units: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    let mut unit_problems = Vec::new();
    for ud in root.children().filter(|c| c.has_tag_name("UnitDefinitions")) {
        for u in ud.children().filter(|c| c.has_tag_name("Unit")) {
            let name = u.attribute("name").unwrap_or("").to_owned();
            if units.contains_key(&name) {
                unit_problems.push(format!("unit {name:?} defined twice"));
            }
            let du = u
                .children()
                .filter(|c| c.has_tag_name("DisplayUnit"))
                .filter_map(|c| c.attribute("name").map(str::to_owned))
                .collect();
            units.insert(name, du);
        }
    }
    // Type definitions (FMI 2.0 SimpleType/<Real…>; FMI 3.0 <Float64Type …>).
    let mut types: BTreeMap<String, (String, roxmltree::Node<'_, '_>)> = BTreeMap::new();
    let mut type_problems = Vec::new();
    for td in root.children().filter(|c| c.has_tag_name("TypeDefinitions")) {
        for t in td.children().filter(roxmltree::Node::is_element) {
            let (name, base, node) = if v3 {
                let tag = t.tag_name().name();
                (
                    t.attribute("name").unwrap_or(""),
                    tag.strip_suffix("Type").unwrap_or(tag).to_owned(),
                    t,
                )
            } else {
                let Some(c) = t.children().find(roxmltree::Node::is_element) else {
                    type_problems.push(format!(
                        "SimpleType {:?} without a type element",
                        t.attribute("name")
                    ));
                    continue;
                };
                let b = match c.tag_name().name() {
                    "Real" => "Float64",
                    "Integer" => "Int32",
                    n => n,
                };
                (t.attribute("name").unwrap_or(""), b.to_owned(), c)
            };
            if types.insert(name.to_owned(), (base, node)).is_some() {
                type_problems.push(format!("type {name:?} defined twice"));
            }
        }
    }
    // `inherited`: the unit of the variable's declared type, when the variable has none.
    let check_unit =
        |node: roxmltree::Node<'_, '_>, inherited: Option<&str>, who: &str, p: &mut Vec<String>| {
            let own = node.attribute("unit");
            if let Some(u) = own {
                if !units.contains_key(u) {
                    p.push(format!("{who}: unit {u:?} is not in <UnitDefinitions>"));
                }
            }
            let unit = own.or(inherited);
            if let Some(d) = node.attribute("displayUnit") {
                match unit.and_then(|u| units.get(u)) {
                    Some(ds) if ds.contains(d) => {}
                    Some(_) => p.push(format!(
                        "{who}: displayUnit {d:?} is not a <DisplayUnit> of unit {:?}",
                        unit.unwrap_or("")
                    )),
                    // No unit: a display unit needs one. An undeclared unit is reported above.
                    None if unit.is_none() => {
                        p.push(format!("{who}: displayUnit {d:?} without a unit"))
                    }
                    None => {}
                }
            }
        };
    for (name, (_, node)) in &types {
        check_unit(*node, None, &format!("type {name}"), &mut unit_problems);
    }

    let mut names: BTreeMap<&str, usize> = BTreeMap::new();
    // (type, value reference) → the variables of it: (name, has a start, variability).
    type Users = Vec<(String, bool, String)>;
    let mut vrs: BTreeMap<(String, u32), Users> = BTreeMap::new();
    let (mut p_names, mut p_vr, mut p_combo, mut p_start, mut p_deriv) =
        (vec![], vec![], vec![], vec![], vec![]);
    let mut w_start = vec![];
    let elements: Vec<roxmltree::Node<'_, '_>> = root
        .children()
        .filter(|c| c.has_tag_name("ModelVariables"))
        .flat_map(|mv| mv.children().filter(roxmltree::Node::is_element))
        .collect();
    // FMI 2.0 derivative= is a 1-based index; FMI 3.0 a value reference.
    let by_vr3: BTreeMap<u32, roxmltree::Node<'_, '_>> = elements
        .iter()
        .filter_map(|e| Some((e.attribute("valueReference")?.trim().parse().ok()?, *e)))
        .collect();
    for (i, v) in elements.iter().enumerate() {
        let name = v.attribute("name").unwrap_or("");
        let who = format!("{name:?}");
        *names.entry(name).or_insert(0) += 1;
        let (t, ty) = if v3 {
            (*v, v.tag_name().name().to_owned())
        } else {
            let Some(t) = model::type_child2(*v) else { continue };
            let n = match t.tag_name().name() {
                "Real" => "Float64",
                "Integer" => "Int32",
                n => n,
            };
            (t, n.to_owned())
        };
        let causality = v.attribute("causality").unwrap_or("local");
        let variability = v.attribute("variability").unwrap_or(model::default_variability(&ty));
        let initial = v.attribute("initial");
        // Declared type: exists and has the same base type; its unit is checked above.
        let declared = t.attribute("declaredType");
        if let Some(d) = declared {
            match types.get(d) {
                None => type_problems
                    .push(format!("{who}: declaredType {d:?} is not in <TypeDefinitions>")),
                Some((base, _)) if *base != ty => {
                    type_problems.push(format!(
                        "{who}: declaredType {d:?} is a {base} type, the variable is {ty}"
                    ));
                }
                _ => {}
            }
        }
        let inherited = declared.and_then(|d| types.get(d)).and_then(|(_, n)| n.attribute("unit"));
        check_unit(t, inherited, &who, &mut unit_problems);
        if let Some(vr) = v.attribute("valueReference").and_then(|s| s.trim().parse::<u32>().ok()) {
            // FMI 3.0: unique over all variables; FMI 2.0: per base type (same VR = alias).
            let key = if v3 { (String::new(), vr) } else { (ty.clone(), vr) };
            vrs.entry(key).or_default().push((
                name.to_owned(),
                t.attribute("start").is_some(),
                variability.to_owned(),
            ));
        }
        if ty == "Clock" {
            continue;
        }
        // Causality × variability (the standard's table).
        let legal = match variability {
            "constant" => ["output", "local"].contains(&causality),
            "fixed" | "tunable" => {
                ["parameter", "calculatedParameter", "structuralParameter", "local"]
                    .contains(&causality)
            }
            "discrete" => ["input", "output", "local"].contains(&causality),
            "continuous" => ["input", "output", "local", "independent"].contains(&causality),
            _ => true,
        };
        if !legal {
            p_combo.push(format!(
                "{who}: causality {causality} with variability {variability} is not allowed"
            ));
        }
        if variability == "continuous" && !ty.starts_with("Float") {
            p_combo.push(format!("{who}: a {ty} variable cannot be continuous"));
        }
        // Initial: allowed values and default per (causality, variability).
        let (allowed, default): (&[&str], Option<&str>) = match (causality, variability) {
            (_, "constant") => (&["exact"], Some("exact")),
            ("parameter" | "structuralParameter", _) => (&["exact"], Some("exact")),
            ("calculatedParameter", _) => (&["approx", "calculated"], Some("calculated")),
            ("local", "fixed" | "tunable") => (&["approx", "calculated"], Some("calculated")),
            ("output" | "local", _) => (&["exact", "approx", "calculated"], Some("calculated")),
            ("input", _) => (if v3 { &["exact"] } else { &[] }, None),
            ("independent", _) => (&[], None),
            _ => (&["exact", "approx", "calculated"], Some("calculated")),
        };
        if let Some(init) = initial {
            if !allowed.contains(&init) {
                p_combo.push(format!(
                    "{who}: initial={init} is not allowed for causality {causality}, variability {variability} (allowed: {})",
                    if allowed.is_empty() { "none".to_owned() } else { allowed.join(", ") }
                ));
            }
        }
        let effective = initial.or(default);
        // FMI 3.0 String and Binary start values are <Start value=…/> children.
        let start = t.attribute("start").or_else(|| {
            (v3 && (ty == "String" || ty == "Binary"))
                .then(|| {
                    t.children()
                        .find(|c| c.has_tag_name("Start"))
                        .map(|c| c.attribute("value").unwrap_or(""))
                })
                .flatten()
        });
        let needs_start = causality == "input" || matches!(effective, Some("exact" | "approx"));
        let forbids_start = causality == "independent" || effective == Some("calculated");
        match start {
            None if needs_start => {
                p_start.push(format!(
                    "{who} ({causality}, {variability}, initial {}) needs a start value",
                    effective.unwrap_or("-")
                ));
            }
            Some(_) if forbids_start => p_start.push(format!(
                "{who} ({causality}, initial {}) must not have a start value",
                effective.unwrap_or("-")
            )),
            Some(s) if !parse_ok(&ty, s) => {
                p_start.push(format!("{who}: start {s:?} is not a {ty} value"))
            }
            Some(s) if ty.starts_with("Float") || ty.contains("Int") => {
                let (lo, hi) = (
                    t.attribute("min").and_then(|x| x.parse::<f64>().ok()),
                    t.attribute("max").and_then(|x| x.parse::<f64>().ok()),
                );
                for x in s.split_whitespace().filter_map(|x| x.parse::<f64>().ok()) {
                    if lo.is_some_and(|lo| x < lo) || hi.is_some_and(|hi| x > hi) {
                        p_start.push(format!(
                            "{who}: start {x} outside [min, max] = [{lo:?}, {hi:?}]"
                        ));
                    }
                }
                if let (Some(lo), Some(hi)) = (lo, hi) {
                    if lo > hi {
                        p_start.push(format!("{who}: min {lo} > max {hi}"));
                    }
                }
            }
            _ => {}
        }
        if causality == "independent" && !ty.starts_with("Float") {
            p_combo.push(format!("{who}: the independent variable must be a float"));
        }
        let _ = &mut w_start;
        // derivative=: a continuous float state.
        if let Some(d) = t.attribute("derivative") {
            let state = if v3 {
                d.trim().parse::<u32>().ok().and_then(|r| by_vr3.get(&r).copied())
            } else {
                d.trim()
                    .parse::<usize>()
                    .ok()
                    .filter(|k| *k >= 1)
                    .and_then(|k| elements.get(k - 1).copied())
            };
            match state {
                None => p_deriv.push(format!("{who}: derivative=\"{d}\" names no variable")),
                Some(s) => {
                    let sty = if v3 {
                        s.tag_name().name().to_owned()
                    } else {
                        model::type_child2(s)
                            .map(|c| c.tag_name().name().to_owned())
                            .unwrap_or_default()
                    };
                    if !(sty.starts_with("Float") || sty == "Real") {
                        p_deriv.push(format!(
                            "{who}: derivative=\"{d}\" names a {sty} variable, not a float state"
                        ));
                    }
                    if s.attribute("variability").is_some_and(|x| x != "continuous") {
                        p_deriv.push(format!(
                            "{who}: its state {:?} is not continuous",
                            s.attribute("name").unwrap_or("")
                        ));
                    }
                }
            }
            if !ty.starts_with("Float") {
                p_deriv.push(format!("{who}: a {ty} variable cannot be a derivative"));
            }
        }
        let _ = i;
    }
    for (n, k) in &names {
        if *k > 1 {
            p_names.push(format!("name {n:?} used by {k} variables"));
        }
    }
    for ((ty, vr), vs) in &vrs {
        if vs.len() < 2 {
            continue;
        }
        let list = vs.iter().map(|v| format!("{:?}", v.0)).collect::<Vec<_>>().join(", ");
        if v3 {
            p_vr.push(format!("valueReference {vr} used by {} variables: {list}", vs.len()));
        } else {
            // An FMI 2.0 alias set: at most one variable with a start value (unless all
            // are constants), all of one variability class.
            let starts = vs.iter().filter(|v| v.1).count();
            if starts > 1 && !vs.iter().all(|v| v.2 == "constant") {
                p_vr.push(format!("{ty} valueReference {vr} (an alias set: {list}) has {starts} start values, at most one allowed"));
            }
        }
    }
    let tag = if v3 { "over all variables" } else { "per type (aliases allowed)" };
    out.add(
        "variables.names",
        "vars",
        &p_names,
        &format!("{} variable names, all unique", names.len()),
    );
    out.add("variables.value-references", "vars", &p_vr, &format!("value references unique {tag}"));
    out.add(
        "variables.causality-variability-initial",
        "combos",
        &p_combo,
        "every combination allowed",
    );
    out.add_w(
        "variables.start",
        "start",
        &p_start,
        &w_start,
        "start values present where required, absent where forbidden, parse, within [min, max]",
    );
    out.add(
        "variables.units",
        "units",
        &unit_problems,
        &format!("{} units; every unit and displayUnit referenced is declared", units.len()),
    );
    out.add(
        "variables.declared-types",
        "types",
        &type_problems,
        &format!(
            "{} type definitions; every declaredType exists with the variable's type",
            types.len()
        ),
    );
    out.add(
        "variables.derivatives",
        "vars",
        &p_deriv,
        "every derivative attribute names a continuous float state",
    );
}

/// ModelStructure against the variables.
fn structure(out: &mut Out, doc: &roxmltree::Document<'_>, m: &Model) {
    let v3 = m.v3;
    let root = doc.root_element();
    let Some(ms) = root.children().find(|c| c.has_tag_name("ModelStructure")) else {
        out.add("model-structure", "structure", &["no <ModelStructure>".into()], "");
        return;
    };
    let elements: Vec<roxmltree::Node<'_, '_>> = root
        .children()
        .filter(|c| c.has_tag_name("ModelVariables"))
        .flat_map(|mv| mv.children().filter(roxmltree::Node::is_element))
        .collect();
    let mut p = Vec::new();
    // key → variable element; FMI 2.0 keys are 1-based indices, FMI 3.0 value references.
    let lookup = |key: &str| -> Option<roxmltree::Node<'_, '_>> {
        if v3 {
            let r: u32 = key.trim().parse().ok()?;
            elements
                .iter()
                .find(|e| {
                    e.attribute("valueReference").and_then(|s| s.trim().parse().ok()) == Some(r)
                })
                .copied()
        } else {
            let k: usize = key.trim().parse().ok()?;
            elements.get(k.checked_sub(1)?).copied()
        }
    };
    let key_attr = if v3 { "valueReference" } else { "index" };
    let derivative_of = |e: roxmltree::Node<'_, '_>| -> Option<String> {
        if v3 {
            e.attribute("derivative").map(str::to_owned)
        } else {
            model::type_child2(e).and_then(|t| t.attribute("derivative")).map(str::to_owned)
        }
    };
    let mut listed: BTreeMap<&str, Vec<String>> = BTreeMap::new();
    let unknowns: Vec<(&str, roxmltree::Node<'_, '_>)> = if v3 {
        ms.children()
            .filter(roxmltree::Node::is_element)
            .map(|c| (c.tag_name().name(), c))
            .collect()
    } else {
        ms.children()
            .filter(roxmltree::Node::is_element)
            .flat_map(|g| {
                let gn = match g.tag_name().name() {
                    "Outputs" => "Output",
                    "Derivatives" => "ContinuousStateDerivative",
                    "InitialUnknowns" => "InitialUnknown",
                    n => n,
                };
                g.children().filter(|u| u.has_tag_name("Unknown")).map(move |u| (gn, u))
            })
            .collect()
    };
    for (kind, u) in &unknowns {
        let Some(key) = u.attribute(key_attr) else {
            p.push(format!("<{kind}> without {key_attr}"));
            continue;
        };
        let Some(var) = lookup(key) else {
            p.push(format!("<{kind}> {key_attr}=\"{key}\" names no variable"));
            continue;
        };
        let name = var.attribute("name").unwrap_or("");
        listed.entry(kind).or_default().push(key.trim().to_owned());
        match *kind {
            "Output" if var.attribute("causality") != Some("output") => {
                p.push(format!("Output {name:?} is not an output variable"));
            }
            "ContinuousStateDerivative" if derivative_of(var).is_none() => {
                p.push(format!("Derivative {name:?} has no derivative attribute"));
            }
            _ => {}
        }
        if let Some(deps) = u.attribute("dependencies") {
            for d in deps.split_whitespace() {
                if lookup(d).is_none() {
                    p.push(format!("{kind} {name:?}: dependency {d} names no variable"));
                }
            }
            if let Some(kinds) = u.attribute("dependenciesKind") {
                if kinds.split_whitespace().count() != deps.split_whitespace().count() {
                    p.push(format!(
                        "{kind} {name:?}: dependenciesKind and dependencies differ in length"
                    ));
                }
            }
        }
    }
    // Every output listed, every derivative listed.
    for (i, e) in elements.iter().enumerate() {
        let key = if v3 {
            e.attribute("valueReference").unwrap_or("").trim().to_owned()
        } else {
            (i + 1).to_string()
        };
        let name = e.attribute("name").unwrap_or("");
        let has = |k: &str| listed.get(k).is_some_and(|l| l.contains(&key));
        if e.attribute("causality") == Some("output") && !has("Output") {
            p.push(format!("output {name:?} is not listed as a ModelStructure Output"));
        }
        if derivative_of(*e).is_some()
            && e.attribute("causality") != Some("independent")
            && !has("ContinuousStateDerivative")
        {
            p.push(format!("{name:?} has a derivative attribute but is not listed as a ModelStructure derivative"));
        }
    }
    // InitialUnknowns: the standard lists what it consists of — outputs and continuous states
    // and derivatives with initial approx or calculated, and calculated parameters.
    let mut w = Vec::new();
    let key_of = |i: usize, e: roxmltree::Node<'_, '_>| {
        if v3 {
            e.attribute("valueReference").unwrap_or("").trim().to_owned()
        } else {
            (i + 1).to_string()
        }
    };
    let derivs: BTreeSet<String> =
        listed.get("ContinuousStateDerivative").cloned().unwrap_or_default().into_iter().collect();
    let states: BTreeSet<String> = elements
        .iter()
        .enumerate()
        .filter(|(i, e)| derivs.contains(&key_of(*i, **e)))
        .filter_map(|(_, e)| derivative_of(*e))
        .map(|d| d.trim().to_owned())
        .collect();
    let initial_unknowns: BTreeSet<&String> =
        listed.get("InitialUnknown").map(|l| l.iter().collect()).unwrap_or_default();
    for (i, e) in elements.iter().enumerate() {
        let key = key_of(i, *e);
        let causality = e.attribute("causality").unwrap_or("local");
        let ty = if v3 {
            e.tag_name().name().to_owned()
        } else {
            model::type_child2(*e).map(|t| t.tag_name().name().to_owned()).unwrap_or_default()
        };
        let variability = e
            .attribute("variability")
            .unwrap_or(model::default_variability(if ty == "Real" { "Float64" } else { &ty }));
        let initial = e.attribute("initial").or(match (causality, variability) {
            (_, "constant") | ("parameter" | "structuralParameter", _) => Some("exact"),
            ("input" | "independent", _) => None,
            _ => Some("calculated"),
        });
        let not_exact = matches!(initial, Some("approx" | "calculated"));
        let required = (causality == "output" && not_exact)
            || causality == "calculatedParameter"
            || ((states.contains(&key) || derivs.contains(&key)) && not_exact);
        let name = e.attribute("name").unwrap_or("");
        // Clocks and clocked variables (FMI 3.0 `clocks=`) are computed at clock ticks, not in
        // Initialization Mode (the Reference FMU Clocks lists none of them).
        if ty == "Clock" || e.attribute("clocks").is_some() {
            continue;
        }
        if required && !initial_unknowns.contains(&key) {
            p.push(format!(
                "{name:?} ({causality}, initial {}) is not listed as an InitialUnknown",
                initial.unwrap_or("-")
            ));
        } else if !required && initial_unknowns.contains(&key) {
            w.push(format!(
                "{name:?} ({causality}, initial {}) is listed as an InitialUnknown but is none",
                initial.unwrap_or("-")
            ));
        }
    }
    for (k, l) in &listed {
        let set: BTreeSet<&String> = l.iter().collect();
        if set.len() != l.len() {
            p.push(format!("a variable is listed twice among the {k} unknowns"));
        }
    }
    out.add_w(
        "model-structure",
        "structure",
        &p,
        &w,
        &format!(
            "{} outputs, {} derivatives, {} initial unknowns consistent with the variables",
            listed.get("Output").map_or(0, Vec::len),
            listed.get("ContinuousStateDerivative").map_or(0, Vec::len),
            listed.get("InitialUnknown").map_or(0, Vec::len)
        ),
    );
}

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

#[cfg(test)]
mod tests {
    use std::io::Write as _;

    use super::*;

    /// An FMU archive with this modelDescription and an empty Co-Simulation binary of this
    /// platform (the static checks never load it).
    fn fmu(xml: &str) -> tempfile::NamedTempFile {
        let f = tempfile::Builder::new().suffix(".fmu").tempfile().unwrap();
        let mut z = zip::ZipWriter::new(f.reopen().unwrap());
        let o = zip::write::SimpleFileOptions::default();
        z.start_file("modelDescription.xml", o).unwrap();
        z.write_all(xml.as_bytes()).unwrap();
        let v3 = xml.contains("fmiVersion=\"3.0\"");
        let v = if v3 { uavtrack_master::FmiVersion::V3 } else { uavtrack_master::FmiVersion::V2 };
        let dir = uavtrack_master::fmu::platform_dir(v).unwrap();
        z.start_file(format!("binaries/{dir}/m.so"), o).unwrap();
        z.finish().unwrap();
        f
    }

    fn v3(vars: &str, structure: &str) -> String {
        format!(
            r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="m" instantiationToken="{{x}}">
  <CoSimulation modelIdentifier="m"/>
  <UnitDefinitions><Unit name="m"><DisplayUnit name="km" factor="1000"/></Unit></UnitDefinitions>
  <TypeDefinitions><Float64Type name="Length" unit="m"/></TypeDefinitions>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.1"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
{vars}
  </ModelVariables>
  <ModelStructure>
{structure}
  </ModelStructure>
</fmiModelDescription>"#
        )
    }

    fn v2(vars: &str, structure: &str) -> String {
        format!(
            r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="m" guid="{{x}}">
  <CoSimulation modelIdentifier="m"/>
  <ModelVariables>
{vars}
  </ModelVariables>
  <ModelStructure>
{structure}
  </ModelStructure>
</fmiModelDescription>"#
        )
    }

    /// Runs the static checks; returns (id, status, message) of each.
    fn check(xml: &str) -> Vec<(String, Status, String)> {
        let f = fmu(xml);
        run(f.path()).0.into_iter().map(|c| (c.id, c.status, c.message)).collect()
    }

    fn failed(xml: &str) -> Vec<(String, String)> {
        check(xml).into_iter().filter(|c| c.1 == Status::Fail).map(|c| (c.0, c.2)).collect()
    }

    /// Exactly one check failed, `id`, with a message containing `words`.
    fn fails_with(xml: &str, id: &str, words: &str) {
        let f = failed(xml);
        assert_eq!(f.len(), 1, "{f:?}");
        assert_eq!(f[0].0, format!("static.{id}"), "{f:?}");
        assert!(f[0].1.contains(words), "{:?} lacks {words:?}", f[0].1);
    }

    const Y: &str = r#"<Float64 name="y" valueReference="1" causality="output"/>"#;
    const Y_OUT: &str = r#"<Output valueReference="1"/><InitialUnknown valueReference="1"/>"#;

    #[test]
    fn a_valid_model_passes_every_static_check() {
        let xml = v3(
            &format!(
                r#"{Y}
    <Float64 name="u" valueReference="2" causality="input" start="0" declaredType="Length" displayUnit="km"/>
    <Float64 name="x" valueReference="3" causality="local" initial="exact" start="1" unit="m"/>
    <Float64 name="der(x)" valueReference="4" derivative="3"/>
    <Int32 name="n" valueReference="5" causality="parameter" variability="fixed" start="3" min="0" max="5"/>"#
            ),
            &format!(
                r#"{Y_OUT}<ContinuousStateDerivative valueReference="4"/><InitialUnknown valueReference="4"/>"#
            ),
        );
        let c = check(&xml);
        assert!(c.iter().all(|c| c.1 == Status::Pass), "{c:?}");
        assert!(c.len() >= 12);
    }

    #[test]
    fn missing_model_description_and_broken_xml() {
        let f = tempfile::Builder::new().suffix(".fmu").tempfile().unwrap();
        let mut z = zip::ZipWriter::new(f.reopen().unwrap());
        z.start_file("readme.txt", zip::write::SimpleFileOptions::default()).unwrap();
        z.finish().unwrap();
        let (c, m) = run(f.path());
        assert!(m.is_none());
        assert!(c[0].status == Status::Fail && c[0].message.contains("no modelDescription.xml"));
        let xml = v3(Y, Y_OUT).replace("</ModelVariables>", "<Float64 name=</ModelVariables>");
        fails_with(&xml, "xml.well-formed", "not well-formed");
    }

    #[test]
    fn fmi3_value_references_are_unique_over_all_types() {
        let xml = v3(
            &format!(
                r#"{Y}<Int32 name="k" valueReference="1" causality="parameter" variability="fixed" start="1"/>"#
            ),
            Y_OUT,
        );
        fails_with(
            &xml,
            "variables.value-references",
            r#"valueReference 1 used by 2 variables: "y", "k""#,
        );
    }

    #[test]
    fn fmi2_aliases_are_allowed_with_at_most_one_start() {
        let a = r#"<ScalarVariable name="p" valueReference="1" causality="parameter" variability="fixed"><Real start="1"/></ScalarVariable>"#;
        let b = r#"<ScalarVariable name="q" valueReference="1" causality="parameter" variability="fixed"><Real/></ScalarVariable>"#;
        let c = r#"<ScalarVariable name="r" valueReference="1" causality="parameter" variability="fixed"><Real start="2"/></ScalarVariable>"#;
        // An Integer of the same value reference is another type: not an alias.
        let i = r#"<ScalarVariable name="i" valueReference="1" causality="parameter" variability="fixed"><Integer start="2"/></ScalarVariable>"#;
        assert!(
            failed(&v2(&format!("{a}{i}"), "")).is_empty(),
            "{:?}",
            failed(&v2(&format!("{a}{i}"), ""))
        );
        // q has no start although a parameter needs one: that is the start check's finding,
        // not an alias problem.
        let f = failed(&v2(&format!("{a}{b}"), ""));
        assert!(f.iter().all(|c| c.0 != "static.variables.value-references"), "{f:?}");
        fails_with(&v2(&format!("{a}{c}"), ""), "variables.value-references", "2 start values");
    }

    #[test]
    fn names_are_unique() {
        let xml = v3(
            &format!(
                r#"{Y}<Float64 name="y" valueReference="2" causality="parameter" variability="fixed" start="1"/>"#
            ),
            Y_OUT,
        );
        fails_with(&xml, "variables.names", r#"name "y" used by 2 variables"#);
    }

    #[test]
    fn illegal_causality_variability_initial() {
        for (attrs, words) in [
            (
                r#"causality="parameter" variability="continuous" start="1""#,
                "causality parameter with variability continuous",
            ),
            (
                r#"causality="input" variability="constant" start="1""#,
                "causality input with variability constant",
            ),
            (
                r#"causality="parameter" variability="fixed" initial="calculated""#,
                "initial=calculated is not allowed",
            ),
        ] {
            let xml = v3(&format!(r#"{Y}<Float64 name="p" valueReference="2" {attrs}/>"#), Y_OUT);
            fails_with(&xml, "variables.causality-variability-initial", words);
        }
        let xml = v3(
            &format!(r#"{Y}<Int32 name="n" valueReference="2" variability="continuous"/>"#),
            Y_OUT,
        );
        fails_with(
            &xml,
            "variables.causality-variability-initial",
            "a Int32 variable cannot be continuous",
        );
    }

    #[test]
    fn start_values_required_forbidden_and_in_range() {
        let cases = [
            (r#"<Float64 name="u" valueReference="2" causality="input"/>"#, "needs a start value"),
            (
                r#"<Float64 name="p" valueReference="2" causality="parameter" variability="fixed"/>"#,
                "needs a start value",
            ),
            (
                r#"<Float64 name="l" valueReference="2" initial="calculated" start="1"/>"#,
                "must not have a start value",
            ),
            (
                r#"<Int32 name="n" valueReference="2" causality="parameter" variability="fixed" start="1.5"/>"#,
                "is not a Int32 value",
            ),
            (
                r#"<Float64 name="p" valueReference="2" causality="parameter" variability="fixed" start="7" max="5"/>"#,
                "outside [min, max]",
            ),
            (
                r#"<Boolean name="b" valueReference="2" causality="parameter" variability="fixed" start="yes"/>"#,
                "is not a Boolean value",
            ),
        ];
        for (var, words) in cases {
            fails_with(&v3(&format!("{Y}{var}"), Y_OUT), "variables.start", words);
        }
        // An output with start but default initial (calculated): forbidden too.
        let xml =
            v3(r#"<Float64 name="y" valueReference="1" causality="output" start="1"/>"#, Y_OUT);
        fails_with(&xml, "variables.start", "must not have a start value");
        // FMI 3.0 String start values are <Start> children.
        let s = r#"<String name="s" valueReference="2" causality="parameter" variability="fixed"><Start value="a"/></String>"#;
        assert!(failed(&v3(&format!("{Y}{s}"), Y_OUT)).is_empty());
    }

    #[test]
    fn units_and_display_units_must_be_declared() {
        let xml = v3(&format!(r#"{Y}<Float64 name="l" valueReference="2" unit="ft"/>"#), Y_OUT);
        fails_with(&xml, "variables.units", r#"unit "ft" is not in <UnitDefinitions>"#);
        let xml = v3(
            &format!(r#"{Y}<Float64 name="l" valueReference="2" unit="m" displayUnit="mi"/>"#),
            Y_OUT,
        );
        fails_with(
            &xml,
            "variables.units",
            r#"displayUnit "mi" is not a <DisplayUnit> of unit "m""#,
        );
        // The unit of the declared type.
        let xml = v3(
            &format!(
                r#"{Y}<Float64 name="l" valueReference="2" declaredType="Length" displayUnit="mi"/>"#
            ),
            Y_OUT,
        );
        fails_with(&xml, "variables.units", r#"displayUnit "mi""#);
        let xml =
            v3(&format!(r#"{Y}<Float64 name="l" valueReference="2" declaredType="Area"/>"#), Y_OUT);
        fails_with(
            &xml,
            "variables.declared-types",
            r#"declaredType "Area" is not in <TypeDefinitions>"#,
        );
    }

    #[test]
    fn derivative_references() {
        let der = |d: &str| {
            format!(
                r#"{Y}<Int32 name="n" valueReference="2" initial="exact" start="0"/><Float64 name="d" valueReference="3" derivative="{d}"/>"#
            )
        };
        let st = r#"<ContinuousStateDerivative valueReference="3"/>"#;
        let xml = v3(&der("9"), &format!("{Y_OUT}{st}<InitialUnknown valueReference=\"3\"/>"));
        fails_with(&xml, "variables.derivatives", r#"derivative="9" names no variable"#);
        let xml = v3(&der("2"), &format!("{Y_OUT}{st}<InitialUnknown valueReference=\"3\"/>"));
        fails_with(&xml, "variables.derivatives", "names a Int32 variable, not a float state");
        // FMI 2.0: derivative is the 1-based index of the state.
        let x = r#"<ScalarVariable name="x" valueReference="1" initial="exact"><Real start="1"/></ScalarVariable>"#;
        let d = r#"<ScalarVariable name="der(x)" valueReference="2"><Real derivative="1"/></ScalarVariable>"#;
        let ms = r#"<Derivatives><Unknown index="2"/></Derivatives><InitialUnknowns><Unknown index="2"/></InitialUnknowns>"#;
        assert!(
            failed(&v2(&format!("{x}{d}"), ms)).is_empty(),
            "{:?}",
            failed(&v2(&format!("{x}{d}"), ms))
        );
        let d5 = d.replace("derivative=\"1\"", "derivative=\"5\"");
        fails_with(
            &v2(&format!("{x}{d5}"), ms),
            "variables.derivatives",
            r#"derivative="5" names no variable"#,
        );
    }

    #[test]
    fn model_structure_against_the_variables() {
        // An output not listed as Output (nor as InitialUnknown).
        let f = failed(&v3(Y, ""));
        assert_eq!(f.len(), 1, "{f:?}");
        assert!(f[0].1.contains(r#"output "y" is not listed as a ModelStructure Output"#), "{f:?}");
        assert!(
            f[0].1
                .contains(r#""y" (output, initial calculated) is not listed as an InitialUnknown"#),
            "{f:?}"
        );
        // An Output naming a non-output, an unknown value reference, a bad dependency.
        let l = r#"<Float64 name="l" valueReference="2"/>"#;
        let xml = v3(&format!("{Y}{l}"), &format!(r#"{Y_OUT}<Output valueReference="2"/>"#));
        fails_with(&xml, "model-structure", r#"Output "l" is not an output variable"#);
        let xml = v3(Y, &format!(r#"{Y_OUT}<Output valueReference="7"/>"#));
        fails_with(&xml, "model-structure", r#"valueReference="7" names no variable"#);
        let xml = v3(
            Y,
            r#"<Output valueReference="1" dependencies="0 8"/><InitialUnknown valueReference="1"/>"#,
        );
        fails_with(&xml, "model-structure", "dependency 8 names no variable");
        // A derivative attribute without a ContinuousStateDerivative.
        let d = r#"<Float64 name="x" valueReference="2" initial="exact" start="0"/><Float64 name="der(x)" valueReference="3" derivative="2"/>"#;
        let xml = v3(&format!("{Y}{d}"), Y_OUT);
        fails_with(
            &xml,
            "model-structure",
            r#""der(x)" has a derivative attribute but is not listed"#,
        );
        // Listed as InitialUnknown although an exact output: a warning.
        let e = r#"<Float64 name="y" valueReference="1" causality="output" initial="exact" start="0"/>"#;
        let c = check(&v3(e, Y_OUT));
        let ms = c.iter().find(|c| c.0 == "static.model-structure").unwrap();
        assert_eq!(ms.1, Status::Warn, "{ms:?}");
    }

    #[test]
    fn schema_structure() {
        let xml = v3(Y, Y_OUT)
            .replace(r#" modelName="m""#, "")
            .replace("<CoSimulation", "<CoSimulationX");
        let f = failed(&xml);
        let schema = f.iter().find(|c| c.0 == "static.schema").expect("schema fails");
        assert!(schema.1.contains("lacks the required attribute modelName"), "{schema:?}");
        assert!(schema.1.contains("unknown element <CoSimulationX>"), "{schema:?}");
        assert!(schema.1.contains("no interface element"), "{schema:?}");
        let xml = v3(r#"<Float64 name="y" valueReference="-1" causality="outputs"/>"#, "");
        let f = failed(&xml);
        let schema = f.iter().find(|c| c.0 == "static.schema").expect("schema fails");
        assert!(
            schema.1.contains(r#"valueReference "-1" is not an unsigned 32-bit integer"#),
            "{schema:?}"
        );
        assert!(schema.1.contains(r#"causality="outputs" is not one of"#), "{schema:?}");
    }

    #[test]
    fn archive_without_this_platforms_binary() {
        let xml = v3(Y, Y_OUT).replace(r#"modelIdentifier="m""#, r#"modelIdentifier="other""#);
        fails_with(&xml, "archive", "CoSimulation: no binaries/");
    }
}
