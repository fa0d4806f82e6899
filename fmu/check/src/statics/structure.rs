//! ModelStructure: outputs, derivatives, dependencies and initial unknowns against the
//! variables.

use super::*;

/// ModelStructure against the variables.
pub(super) fn structure(out: &mut Out, doc: &roxmltree::Document<'_>, m: &Model) {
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
