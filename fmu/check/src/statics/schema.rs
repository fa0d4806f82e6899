//! The schema's structure: root attributes, allowed elements, required attributes and
//! enumerated values; value syntax of each type.

use super::*;

/// Element and attribute structure of the schema (the parts a tool relies on).
pub(super) fn schema(out: &mut Out, doc: &roxmltree::Document<'_>, version: &str) {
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

pub(super) fn parse_ok(ty: &str, s: &str) -> bool {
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
