//! `cargo xtask docs [--check]`: the FMU interface tables of `docs/fmus.md` and the
//! parameter tables of `README.md`, generated from the committed
//! `modelDescription/<id>.fmi3.xml`; and the scenario key table of `README.md`, generated
//! from [`uavtrack_scenarios::keys_markdown`] (the same list `--set` validates
//! against). xtask links the `uavtrack-scenarios` library (and through it the master), never an FMU crate.
//!
//! Source of truth: the committed FMI 3.0 modelDescriptions rather than the
//! `describe-<id>` binaries. They are what a user's importer reads, they need no build
//! (the check runs in `cargo test -p xtask` in well under a second), and each FMU crate
//! already fails its test `committed_model_descriptions_are_current` when they drift
//! from its variable table. So the chain is variable table → modelDescription (checked
//! by the FMU crate) → docs (checked here).
//!
//! Slot arrays (`target[0].x_m` … `target[15].x_m`) are collapsed into one row,
//! `target[0..15].x_m` (indices inclusive); a column that differs between the slots
//! (the camera's `point[…]` starts) shows the values per slot.

use std::fmt::Write as _;
use std::path::Path;

use anyhow::{Context, Result, bail};

/// The FMUs documented, in the registry's order (`documented = true` in the root
/// `Cargo.toml`; the demo-model test FMU is not).
pub fn doc_fmus() -> Vec<String> {
    crate::fmus().into_iter().filter(|f| f.documented).map(|f| f.identifier).collect()
}

/// The README block between these markers holds the parameter tables.
pub const README_BEGIN: &str = "<!-- fmu-parameters:begin -->";
/// End marker of the README block.
pub const README_END: &str = "<!-- fmu-parameters:end -->";

/// The README block between these markers holds the scenario key table.
pub const KEYS_BEGIN: &str = "<!-- scenario-keys:begin -->";
/// End marker of the scenario key block.
pub const KEYS_END: &str = "<!-- scenario-keys:end -->";

const STALE_HINT: &str = "run `cargo xtask docs`";

/// One row of a table: a variable, or a slot array collapsed into one row.
#[derive(Debug, Clone, PartialEq)]
struct Row {
    name: String,
    ty: String,
    unit: String,
    start: String,
    range: String,
    description: String,
}

/// One FMU's interface as documented.
#[derive(Debug)]
struct FmuDoc {
    id: String,
    description: String,
    interfaces: Vec<&'static str>,
    default_experiment: Option<(String, String)>,
    parameters: Vec<Row>,
    inputs: Vec<Row>,
    outputs: Vec<Row>,
}

/// A variable as read from the XML, before collapsing.
struct Var {
    name: String,
    causality: String,
    row: Row,
}

/// `target[3].x_m` → ("target", 3, "x_m").
fn split_slot(name: &str) -> Option<(&str, usize, &str)> {
    let open = name.find('[')?;
    let close = name[open..].find("].")? + open;
    let base = &name[..open];
    let index = name[open + 1..close].parse().ok()?;
    let field = &name[close + 2..];
    let ident = |s: &str| !s.is_empty() && s.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
    (ident(base) && !field.is_empty()).then_some((base, index, field))
}

/// Degrees of a value in radians, for the start column (`0.5236` → `30°`).
fn with_degrees(value: &str, unit: &str) -> String {
    match value.parse::<f64>() {
        Ok(x) if unit == "rad" && x != 0.0 => {
            let deg = x.to_degrees();
            let shown = format!("{:.2}", deg);
            let shown = shown.trim_end_matches('0').trim_end_matches('.');
            format!("{value} ({shown}°)")
        }
        _ => value.to_string(),
    }
}

/// Parses one FMI 3.0 modelDescription.
fn parse(id: &str, xml: &str) -> Result<FmuDoc> {
    let doc = roxmltree::Document::parse(xml).with_context(|| format!("parsing {id}.fmi3.xml"))?;
    let root = doc.root_element();
    if root.tag_name().name() != "fmiModelDescription" {
        bail!("{id}.fmi3.xml: root element is not fmiModelDescription");
    }
    let description = root.attribute("description").unwrap_or("").to_string();
    let mut interfaces = Vec::new();
    let mut default_experiment = None;
    let mut vars = Vec::new();
    for child in root.children().filter(roxmltree::Node::is_element) {
        match child.tag_name().name() {
            "CoSimulation" => interfaces.push("Co-Simulation"),
            "ModelExchange" => interfaces.push("Model Exchange"),
            "ScheduledExecution" => interfaces.push("Scheduled Execution"),
            "DefaultExperiment" => {
                if let (Some(stop), Some(step)) =
                    (child.attribute("stopTime"), child.attribute("stepSize"))
                {
                    default_experiment = Some((stop.to_string(), step.to_string()));
                }
            }
            "ModelVariables" => {
                for v in child.children().filter(roxmltree::Node::is_element) {
                    let name = v
                        .attribute("name")
                        .with_context(|| format!("{id}.fmi3.xml: a variable without a name"))?;
                    let unit = v.attribute("unit").unwrap_or("").to_string();
                    let start = v.attribute("start").map(str::to_string).or_else(|| {
                        // String variables carry their start in a <Start value=".."/> child.
                        v.children()
                            .find(|c| c.has_tag_name("Start"))
                            .and_then(|c| c.attribute("value"))
                            .map(|s| format!("\"{s}\""))
                    });
                    let range = match (v.attribute("min"), v.attribute("max")) {
                        (Some(lo), Some(hi)) => format!("{lo} … {hi}"),
                        (Some(lo), None) => format!("≥ {lo}"),
                        (None, Some(hi)) => format!("≤ {hi}"),
                        (None, None) => String::new(),
                    };
                    vars.push(Var {
                        name: name.to_string(),
                        causality: v.attribute("causality").unwrap_or("local").to_string(),
                        row: Row {
                            name: name.to_string(),
                            ty: v.tag_name().name().to_string(),
                            start: start.map(|s| with_degrees(&s, &unit)).unwrap_or_default(),
                            unit,
                            range,
                            description: v.attribute("description").unwrap_or("").to_string(),
                        },
                    });
                }
            }
            _ => {}
        }
    }
    let table = |causalities: &[&str]| {
        collapse(vars.iter().filter(|v| causalities.contains(&v.causality.as_str())))
    };
    Ok(FmuDoc {
        id: id.to_string(),
        description,
        interfaces,
        default_experiment,
        parameters: table(&["parameter", "calculatedParameter", "structuralParameter"]),
        inputs: table(&["input"]),
        outputs: table(&["output"]),
    })
}

/// Collapses slot arrays into one row each, keeping the order of first appearance.
fn collapse<'a>(vars: impl Iterator<Item = &'a Var>) -> Vec<Row> {
    // (key, members with their slot index); key = the name, or `base[].field` of a slot.
    type Members<'r> = Vec<(Option<usize>, &'r Row)>;
    let mut groups: Vec<(String, Members)> = Vec::new();
    for v in vars {
        let (key, index) = match split_slot(&v.name) {
            Some((base, i, field)) => (format!("{base}[].{field}"), Some(i)),
            None => (v.name.clone(), None),
        };
        match groups.iter_mut().find(|(k, _)| *k == key) {
            Some((_, members)) => members.push((index, &v.row)),
            None => groups.push((key, vec![(index, &v.row)])),
        }
    }
    groups
        .into_iter()
        .map(|(_, members)| {
            let first = members[0].1;
            if members.len() == 1 {
                return first.clone();
            }
            let (base, _, field) = split_slot(&first.name).expect("a slot group");
            let mut indices: Vec<usize> = members.iter().filter_map(|(i, _)| *i).collect();
            indices.sort_unstable();
            let contiguous = indices.windows(2).all(|w| w[1] == w[0] + 1);
            let slots = if contiguous {
                format!("{}..{}", indices[0], indices[indices.len() - 1])
            } else {
                indices.iter().map(usize::to_string).collect::<Vec<_>>().join(",")
            };
            // A column equal in every slot is shown once, else per slot in index order.
            let mut by_index = members.clone();
            by_index.sort_by_key(|(i, _)| *i);
            let column = |get: fn(&Row) -> &String| {
                let values: Vec<&String> = by_index.iter().map(|(_, r)| get(r)).collect();
                if values.iter().all(|v| *v == values[0]) {
                    values[0].clone()
                } else {
                    let list: Vec<&str> = values.iter().map(|s| s.as_str()).collect();
                    format!("per slot: {}", list.join(", "))
                }
            };
            Row {
                name: format!("{base}[{slots}].{field}"),
                ty: column(|r| &r.ty),
                unit: column(|r| &r.unit),
                start: column(|r| &r.start),
                range: column(|r| &r.range),
                description: column(|r| &r.description),
            }
        })
        .collect()
}

/// Markdown-safe table cell.
fn cell(s: &str) -> String {
    if s.is_empty() {
        return "—".to_string();
    }
    s.replace('\\', "\\\\").replace('|', "\\|").replace('*', "\\*").replace('<', "&lt;")
}

/// One Markdown table of rows.
fn write_table(out: &mut String, rows: &[Row]) {
    out.push_str("| name | type | unit | start | min … max | description |\n");
    out.push_str("|---|---|---|---|---|---|\n");
    for r in rows {
        let _ = writeln!(
            out,
            "| `{}` | {} | {} | {} | {} | {} |",
            r.name,
            cell(&r.ty),
            cell(&r.unit),
            cell(&r.start),
            cell(&r.range),
            cell(&r.description)
        );
    }
}

fn read_docs(root: &Path) -> Result<Vec<FmuDoc>> {
    doc_fmus()
        .iter()
        .map(|id| {
            let path = root.join("modelDescription").join(format!("{id}.fmi3.xml"));
            let xml = std::fs::read_to_string(&path)
                .with_context(|| format!("reading {}", path.display()))?;
            parse(id, &xml)
        })
        .collect()
}

/// The full text of `docs/fmus.md`.
fn render_fmus_md(docs: &[FmuDoc]) -> String {
    let mut out = String::new();
    out.push_str(
        "<!-- Generated by `cargo xtask docs` from modelDescription/<id>.fmi3.xml; do not edit. -->\n\
         # The FMUs: parameters, inputs and outputs\n\n\
         Every FMU is built by `cargo xtask fmu` into `target/fmu/fmi3/<id>.fmu` and \
         `target/fmu/fmi2/<id>.fmu` (one binary, FMI 3.0 and 2.0; the FMI 2.0 types are \
         Real, Integer, Boolean, String for Float64, Int32, Boolean, String). The tables \
         list the FMI 3.0 variables as declared in `modelDescription/<id>.fmi3.xml`; the \
         semantics (step order, slots, status codes) are in the crate doc of \
         `fmu/<id>/src/lib.rs`.\n\n\
         Slot arrays are one row each: `target[0..15].x_m` stands for `target[0].x_m` … \
         `target[15].x_m` (indices inclusive). A start in radians is followed by its value \
         in degrees. Unit `1` is dimensionless; `—` means none.\n\n",
    );
    for d in docs {
        out.push_str(&format!("- [{id}](#{id})\n", id = d.id));
    }
    for d in docs {
        let _ = write!(out, "\n## {}\n\n{}.", d.id, d.description);
        if !d.interfaces.is_empty() {
            let _ = write!(out, " Interfaces: {}.", d.interfaces.join(", "));
        }
        if let Some((stop, step)) = &d.default_experiment {
            let _ = write!(out, " Default experiment: stop time {stop} s, step {step} s.");
        }
        let _ = writeln!(
            out,
            " Semantics: `fmu/{id}/src/lib.rs`; model description: \
             `modelDescription/{id}.fmi3.xml`.",
            id = d.id
        );
        for (title, rows) in
            [("Parameters", &d.parameters), ("Inputs", &d.inputs), ("Outputs", &d.outputs)]
        {
            let _ = writeln!(out, "\n### {} {}\n", d.id, title.to_lowercase());
            if rows.is_empty() {
                out.push_str("None.\n");
            } else {
                write_table(&mut out, rows);
            }
        }
    }
    out
}

/// The README block between the markers (markers included).
fn render_readme_block(docs: &[FmuDoc]) -> String {
    let mut out = String::new();
    out.push_str(README_BEGIN);
    out.push_str("\n<!-- Generated by `cargo xtask docs`; do not edit. -->\n");
    for d in docs {
        let _ = writeln!(out, "\n### {} parameters\n", d.id);
        // Test-only switches stay in docs/fmus.md but not in the user-facing README tables.
        let user: Vec<Row> = d
            .parameters
            .iter()
            .filter(|r| !r.description.starts_with("Test only"))
            .cloned()
            .collect();
        write_table(&mut out, &user);
    }
    out.push('\n');
    out.push_str(README_END);
    out
}

/// The README block of the scenario keys (markers included).
fn render_keys_block() -> String {
    format!(
        "{KEYS_BEGIN}\n<!-- Generated by `cargo xtask docs` from uavtrack_scenarios::keys(); do not edit. -->\n\n{}\n{KEYS_END}",
        uavtrack_scenarios::keys_markdown()
    )
}

/// `readme` with the block between `begin` and `end` (markers included) replaced by
/// `block`, which carries the markers itself.
fn splice(readme: &str, begin: &str, end: &str, block: &str) -> Result<String> {
    let b = readme.find(begin);
    let e = readme.find(end);
    match (b, e) {
        (Some(b), Some(e)) if b < e => {
            Ok(format!("{}{}{}", &readme[..b], block, &readme[e + end.len()..]))
        }
        _ => bail!("README.md: the markers {begin} … {end} are missing or out of order"),
    }
}

/// `readme` with its FMU parameter block replaced by `block`.
fn splice_readme(readme: &str, block: &str) -> Result<String> {
    splice(readme, README_BEGIN, README_END, block)
}

/// The generated files: (path relative to the root, expected contents).
fn expected(root: &Path) -> Result<Vec<(&'static str, String)>> {
    let docs = read_docs(root)?;
    let readme_path = root.join("README.md");
    let readme = std::fs::read_to_string(&readme_path)
        .with_context(|| format!("reading {}", readme_path.display()))?;
    Ok(vec![
        ("docs/fmus.md", render_fmus_md(&docs)),
        (
            "README.md",
            splice(
                &splice_readme(&readme, &render_readme_block(&docs))?,
                KEYS_BEGIN,
                KEYS_END,
                &render_keys_block(),
            )?,
        ),
    ])
}

/// The generated files that differ from what is on disk (paths relative to the root).
pub fn stale(root: &Path) -> Result<Vec<&'static str>> {
    let mut out = Vec::new();
    for (rel, text) in expected(root)? {
        if std::fs::read_to_string(root.join(rel)).ok().as_deref() != Some(text.as_str()) {
            out.push(rel);
        }
    }
    Ok(out)
}

/// `cargo xtask docs` (writes) or `cargo xtask docs --check` (fails when stale).
pub fn run(root: &Path, check: bool) -> Result<()> {
    if check {
        let stale = stale(root)?;
        if !stale.is_empty() {
            bail!("stale: {}; {STALE_HINT}", stale.join(", "));
        }
        println!("docs/fmus.md, the README parameter tables and scenario keys are current");
        return Ok(());
    }
    for (rel, text) in expected(root)? {
        let path = root.join(rel);
        if std::fs::read_to_string(&path).ok().as_deref() != Some(text.as_str()) {
            if let Some(dir) = path.parent() {
                std::fs::create_dir_all(dir)?;
            }
            std::fs::write(&path, text).with_context(|| format!("writing {}", path.display()))?;
            println!("wrote {rel}");
        } else {
            println!("{rel} is current");
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    const XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="m" description="A test model">
  <CoSimulation modelIdentifier="m"/>
  <DefaultExperiment startTime="0.0" stopTime="5.0" stepSize="0.1"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="fov_rad" valueReference="1" description="Field of view" causality="parameter" variability="fixed" unit="rad" min="0.1" max="3.0" start="1.0471975511965976"/>
    <String name="kind" valueReference="2" description="walk | bike" causality="parameter" variability="fixed"><Start value="walk"/></String>
    <Float64 name="point[0].x_m" valueReference="3" description="Point" causality="parameter" variability="fixed" unit="m" start="-0.2"/>
    <Float64 name="point[1].x_m" valueReference="4" description="Point" causality="parameter" variability="fixed" unit="m" start="0.25"/>
    <Int32 name="slot[0].id" valueReference="10" description="Id" causality="output" variability="discrete"/>
    <Float64 name="slot[0].x_m" valueReference="11" description="East" causality="output" variability="discrete" unit="m"/>
    <Int32 name="slot[1].id" valueReference="12" description="Id" causality="output" variability="discrete"/>
    <Float64 name="slot[1].x_m" valueReference="13" description="East" causality="output" variability="discrete" unit="m"/>
    <Int32 name="slot[2].id" valueReference="14" description="Id" causality="output" variability="discrete"/>
    <Float64 name="slot[2].x_m" valueReference="15" description="East" causality="output" variability="discrete" unit="m"/>
    <Float64 name="der(x_m)" valueReference="20" causality="local" variability="continuous"/>
  </ModelVariables>
</fmiModelDescription>"#;

    #[test]
    fn slot_names_split() {
        assert_eq!(split_slot("target[12].x_meas_m"), Some(("target", 12, "x_meas_m")));
        assert_eq!(split_slot("x_m"), None);
        assert_eq!(split_slot("der(x_m)"), None);
        assert_eq!(split_slot("a[x].b"), None);
    }

    #[test]
    fn slots_collapse_and_columns_are_read() {
        let d = parse("m", XML).unwrap();
        assert_eq!(d.description, "A test model");
        assert_eq!(d.interfaces, vec!["Co-Simulation"]);
        assert_eq!(d.default_experiment, Some(("5.0".into(), "0.1".into())));
        let names: Vec<&str> = d.parameters.iter().map(|r| r.name.as_str()).collect();
        assert_eq!(names, ["fov_rad", "kind", "point[0..1].x_m"]);
        assert_eq!(d.parameters[0].start, "1.0471975511965976 (60°)");
        assert_eq!(d.parameters[0].range, "0.1 … 3.0");
        assert_eq!(d.parameters[1].start, "\"walk\"");
        assert_eq!(d.parameters[2].start, "per slot: -0.2, 0.25");
        assert!(d.inputs.is_empty());
        let outs: Vec<(&str, &str)> =
            d.outputs.iter().map(|r| (r.name.as_str(), r.description.as_str())).collect();
        assert_eq!(outs, [("slot[0..2].id", "Id"), ("slot[0..2].x_m", "East")]);
    }

    #[test]
    fn cells_are_escaped() {
        assert_eq!(cell("walk | bike"), "walk \\| bike");
        assert_eq!(cell("p* from F*"), "p\\* from F\\*");
        assert_eq!(cell(""), "—");
    }

    #[test]
    fn readme_block_is_spliced_between_the_markers() {
        let readme = format!("a\n{README_BEGIN}\nold\n{README_END}\nb\n");
        let new = splice_readme(&readme, &format!("{README_BEGIN}new{README_END}")).unwrap();
        assert_eq!(new, format!("a\n{README_BEGIN}new{README_END}\nb\n"));
        assert!(splice_readme("no markers", "x").is_err());
    }

    /// The key block lists every key of the master, between its markers.
    #[test]
    fn keys_block_lists_every_key() {
        let block = render_keys_block();
        assert!(block.starts_with(KEYS_BEGIN) && block.ends_with(KEYS_END));
        for k in uavtrack_scenarios::keys() {
            assert!(block.contains(&format!("| `{}` |", k.key)), "{}", k.key);
        }
        let readme = format!("a\n{KEYS_BEGIN}\nold\n{KEYS_END}\nb\n");
        let new = splice(&readme, KEYS_BEGIN, KEYS_END, &block).unwrap();
        assert!(new.starts_with("a\n") && new.ends_with("\nb\n") && !new.contains("old"));
    }

    /// docs/fmus.md and the README blocks match the committed modelDescriptions and the
    /// master's key list.
    #[test]
    fn committed_docs_are_current() {
        let root = crate::root();
        let stale = stale(&root).unwrap();
        assert!(stale.is_empty(), "stale: {}; {STALE_HINT}", stale.join(", "));
    }

    /// Every documented FMU has parameters, and no slot array is left uncollapsed.
    #[test]
    fn committed_fmus_have_collapsed_tables() {
        let docs = read_docs(&crate::root()).unwrap();
        assert_eq!(docs.len(), doc_fmus().len());
        for d in &docs {
            assert!(!d.parameters.is_empty() && !d.outputs.is_empty(), "{}", d.id);
            assert!(!d.description.is_empty(), "{}", d.id);
            for r in d.parameters.iter().chain(&d.inputs).chain(&d.outputs) {
                assert!(!r.name.contains("[0]."), "{}: {}", d.id, r.name);
            }
        }
    }
}
