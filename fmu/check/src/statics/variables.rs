//! The model variables: names, value references, causality / variability / initial,
//! start values, units and display units, declared types, `derivative` references.

use super::schema::parse_ok;
use super::*;

/// Names, value references, combinations, start values, units, type definitions.
pub(super) fn variables(out: &mut Out, doc: &roxmltree::Document<'_>, m: &Model) {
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
