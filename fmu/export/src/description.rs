//! modelDescription.xml for FMI 3.0 and FMI 2.0, generated from the variable table.
//! Deterministic: the same table gives the same bytes (no date, fixed order).

use std::fmt::Write as _;

use crate::model::{Causality, FmuModel, Initial, Start, VarType, Variable};
use crate::table::UnitDef;

/// Escapes the five XML special characters in attribute text.
#[must_use]
pub fn xml_escape(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => o.push_str("&amp;"),
            '<' => o.push_str("&lt;"),
            '>' => o.push_str("&gt;"),
            '"' => o.push_str("&quot;"),
            '\'' => o.push_str("&apos;"),
            '\n' => o.push_str("&#10;"),
            c => o.push(c),
        }
    }
    o
}

fn num(x: f64) -> String {
    // Debug formatting is the shortest representation that round-trips; it is a
    // valid xs:double for every finite value ("1.0", "0.1", "1e-5").
    format!("{x:?}")
}

fn bound(v: &Variable, x: f64) -> String {
    if v.ty == VarType::Int32 { format!("{}", x as i64) } else { num(x) }
}

fn units_used(vars: &[Variable]) -> Vec<&'static UnitDef> {
    crate::table::KNOWN_UNITS
        .iter()
        .filter(|u| vars.iter().any(|v| v.unit == Some(u.name)))
        .collect()
}

fn write_units(o: &mut String, units: &[&UnitDef]) {
    if units.is_empty() {
        return;
    }
    o.push_str("  <UnitDefinitions>\n");
    for u in units {
        let mut base = String::new();
        for (name, e) in
            [("kg", u.kg), ("m", u.m), ("s", u.s), ("A", u.a), ("K", u.k), ("rad", u.rad)]
        {
            if e != 0 {
                let _ = write!(base, " {name}=\"{e}\"");
            }
        }
        if u.factor != 1.0 {
            let _ = write!(base, " factor=\"{}\"", num(u.factor));
        }
        let _ = writeln!(
            o,
            "    <Unit name=\"{}\">\n      <BaseUnit{base}/>\n    </Unit>",
            xml_escape(u.name)
        );
    }
    o.push_str("  </UnitDefinitions>\n");
}

fn write_log_categories<M: FmuModel>(o: &mut String) {
    if M::INFO.log_categories.is_empty() {
        return;
    }
    o.push_str("  <LogCategories>\n");
    for c in M::INFO.log_categories {
        let _ = writeln!(
            o,
            "    <Category name=\"{}\" description=\"{}\"/>",
            xml_escape(c.name),
            xml_escape(c.description)
        );
    }
    o.push_str("  </LogCategories>\n");
}

fn write_default_experiment<M: FmuModel>(o: &mut String) {
    let d = M::INFO.default_experiment;
    let _ = writeln!(
        o,
        "  <DefaultExperiment startTime=\"{}\" stopTime=\"{}\" stepSize=\"{}\"/>",
        num(d.start_time_s),
        num(d.stop_time_s),
        num(d.step_size_s)
    );
}

/// The attribute `initial` is written only where it may differ from the default
/// (outputs, locals, calculated parameters).
fn initial_attr(v: &Variable) -> String {
    match (v.causality, v.effective_initial()) {
        (Causality::Output | Causality::Local | Causality::CalculatedParameter, Some(i)) => {
            format!(" initial=\"{}\"", i.as_str())
        }
        _ => String::new(),
    }
}

fn common_attrs(v: &Variable) -> String {
    let mut a = format!(" name=\"{}\" valueReference=\"{}\"", xml_escape(&v.name), v.vr);
    if !v.description.is_empty() {
        let _ = write!(a, " description=\"{}\"", xml_escape(v.description));
    }
    let _ = write!(
        a,
        " causality=\"{}\" variability=\"{}\"",
        v.causality.as_str(),
        v.variability.as_str()
    );
    a.push_str(&initial_attr(v));
    a
}

fn type_attrs(v: &Variable, with_string_start: bool) -> String {
    let mut a = String::new();
    if let Some(u) = v.unit {
        let _ = write!(a, " unit=\"{}\"", xml_escape(u));
    }
    if let Some(x) = v.min {
        let _ = write!(a, " min=\"{}\"", bound(v, x));
    }
    if let Some(x) = v.max {
        let _ = write!(a, " max=\"{}\"", bound(v, x));
    }
    match v.start {
        Some(Start::Float64(x)) => {
            let _ = write!(a, " start=\"{}\"", num(x));
        }
        Some(Start::Int32(x)) => {
            let _ = write!(a, " start=\"{x}\"");
        }
        Some(Start::Boolean(x)) => {
            let _ = write!(a, " start=\"{x}\"");
        }
        Some(Start::String(s)) if with_string_start => {
            let _ = write!(a, " start=\"{}\"", xml_escape(s));
        }
        _ => {}
    }
    a
}

/// Variables that are initial unknowns: outputs and derivatives/states with initial
/// approx or calculated, and calculated parameters (FMI 3.0 §2.4.8, FMI 2.0 §2.2.8).
fn is_initial_unknown(vars: &[Variable], v: &Variable) -> bool {
    let approx_or_calc =
        matches!(v.effective_initial(), Some(Initial::Approx | Initial::Calculated));
    let is_derivative = v.derivative_of.is_some();
    let is_state = vars.iter().any(|d| d.derivative_of == Some(v.vr));
    (v.causality == Causality::Output && approx_or_calc)
        || v.causality == Causality::CalculatedParameter
        || ((is_derivative || is_state) && approx_or_calc)
}

fn header(o: &mut String) {
    o.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
}

/// The FMI 3.0 modelDescription.xml of `M` (check the table with
/// [`crate::validate_table`] first; an invalid table gives an invalid description).
#[must_use]
pub fn model_description_fmi3<M: FmuModel>() -> String {
    let info = M::INFO;
    let table = M::variables();
    let vars: &[Variable] = &table;
    let mut o = String::new();
    header(&mut o);
    let _ = writeln!(
        o,
        "<fmiModelDescription fmiVersion=\"3.0\" modelName=\"{}\" instantiationToken=\"{}\" description=\"{}\" generationTool=\"{}\" variableNamingConvention=\"structured\">",
        xml_escape(info.model_name),
        xml_escape(info.instantiation_token),
        xml_escape(info.description),
        xml_escape(info.generation_tool)
    );
    let id = xml_escape(info.model_identifier);
    if info.supports_model_exchange {
        let _ = writeln!(
            o,
            "  <ModelExchange modelIdentifier=\"{id}\" canGetAndSetFMUState=\"true\" canSerializeFMUState=\"true\" needsCompletedIntegratorStep=\"false\"/>"
        );
    }
    let _ = writeln!(
        o,
        "  <CoSimulation modelIdentifier=\"{id}\" canGetAndSetFMUState=\"true\" canSerializeFMUState=\"true\" canHandleVariableCommunicationStepSize=\"{}\" hasEventMode=\"false\"/>",
        info.can_handle_variable_step
    );
    write_units(&mut o, &units_used(vars));
    write_log_categories::<M>(&mut o);
    write_default_experiment::<M>(&mut o);
    o.push_str("  <ModelVariables>\n");
    for v in vars {
        let el = v.ty.fmi3_name();
        let mut attrs = common_attrs(v);
        attrs.push_str(&type_attrs(v, false));
        if let Some(s) = v.derivative_of {
            let _ = write!(attrs, " derivative=\"{s}\"");
        }
        match v.start {
            Some(Start::String(s)) => {
                let _ = writeln!(
                    o,
                    "    <{el}{attrs}>\n      <Start value=\"{}\"/>\n    </{el}>",
                    xml_escape(s)
                );
            }
            _ => {
                let _ = writeln!(o, "    <{el}{attrs}/>");
            }
        }
    }
    o.push_str("  </ModelVariables>\n  <ModelStructure>\n");
    for v in vars.iter().filter(|v| v.causality == Causality::Output) {
        let _ = writeln!(o, "    <Output valueReference=\"{}\"/>", v.vr);
    }
    for v in vars.iter().filter(|v| v.derivative_of.is_some()) {
        let _ = writeln!(o, "    <ContinuousStateDerivative valueReference=\"{}\"/>", v.vr);
    }
    for v in vars.iter().filter(|v| is_initial_unknown(vars, v)) {
        let _ = writeln!(o, "    <InitialUnknown valueReference=\"{}\"/>", v.vr);
    }
    o.push_str("  </ModelStructure>\n</fmiModelDescription>\n");
    o
}

/// The FMI 2.0 modelDescription.xml of `M`.
#[must_use]
pub fn model_description_fmi2<M: FmuModel>() -> String {
    let info = M::INFO;
    let table = M::variables();
    let vars: &[Variable] = &table;
    let index_of = |vr: u32| vars.iter().position(|v| v.vr == vr).map_or(0, |i| i + 1);
    let mut o = String::new();
    header(&mut o);
    let _ = writeln!(
        o,
        "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"{}\" guid=\"{}\" description=\"{}\" generationTool=\"{}\" variableNamingConvention=\"structured\" numberOfEventIndicators=\"0\">",
        xml_escape(info.model_name),
        xml_escape(info.instantiation_token),
        xml_escape(info.description),
        xml_escape(info.generation_tool)
    );
    let id = xml_escape(info.model_identifier);
    let common = "canBeInstantiatedOnlyOncePerProcess=\"false\" canNotUseMemoryManagementFunctions=\"true\" canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"true\" providesDirectionalDerivative=\"false\"";
    if info.supports_model_exchange {
        let _ = writeln!(
            o,
            "  <ModelExchange modelIdentifier=\"{id}\" completedIntegratorStepNotNeeded=\"true\" {common}/>"
        );
    }
    let _ = writeln!(
        o,
        "  <CoSimulation modelIdentifier=\"{id}\" canHandleVariableCommunicationStepSize=\"{}\" canInterpolateInputs=\"false\" maxOutputDerivativeOrder=\"0\" canRunAsynchronuously=\"false\" {common}/>",
        info.can_handle_variable_step
    );
    write_units(&mut o, &units_used(vars));
    write_log_categories::<M>(&mut o);
    write_default_experiment::<M>(&mut o);
    o.push_str("  <ModelVariables>\n");
    for (i, v) in vars.iter().enumerate() {
        let mut type_a = type_attrs(v, true);
        if let Some(s) = v.derivative_of {
            let _ = write!(type_a, " derivative=\"{}\"", index_of(s));
        }
        let _ = writeln!(
            o,
            "    <!-- index=\"{}\" -->\n    <ScalarVariable{}>\n      <{}{type_a}/>\n    </ScalarVariable>",
            i + 1,
            common_attrs(v),
            v.ty.fmi2_name()
        );
    }
    o.push_str("  </ModelVariables>\n  <ModelStructure>\n");
    let section = |o: &mut String, tag: &str, pick: &dyn Fn(&Variable) -> bool| {
        let idx: Vec<usize> =
            vars.iter().enumerate().filter(|(_, v)| pick(v)).map(|(i, _)| i + 1).collect();
        if idx.is_empty() {
            return;
        }
        let _ = writeln!(o, "    <{tag}>");
        for i in idx {
            let _ = writeln!(o, "      <Unknown index=\"{i}\"/>");
        }
        let _ = writeln!(o, "    </{tag}>");
    };
    section(&mut o, "Outputs", &|v| v.causality == Causality::Output);
    section(&mut o, "Derivatives", &|v| v.derivative_of.is_some());
    section(&mut o, "InitialUnknowns", &|v| is_initial_unknown(vars, v));
    o.push_str("  </ModelStructure>\n</fmiModelDescription>\n");
    o
}

/// The committed modelDescription files of a model, for a drift test in the model's
/// crate: `(generated, path, committed)` for FMI 3.0 and FMI 2.0, where `path` is
/// `<dir>/<modelIdentifier>.fmi3.xml` / `.fmi2.xml` and `committed` is its content
/// (empty when the file is missing).
#[must_use]
pub fn committed_descriptions<M: FmuModel>(
    dir: &std::path::Path,
) -> Vec<(String, std::path::PathBuf, String)> {
    let id = M::INFO.model_identifier;
    [(model_description_fmi3::<M>(), "fmi3"), (model_description_fmi2::<M>(), "fmi2")]
        .into_iter()
        .map(|(xml, v)| {
            let path = dir.join(format!("{id}.{v}.xml"));
            let committed = std::fs::read_to_string(&path).unwrap_or_default();
            (xml, path, committed)
        })
        .collect()
}

/// `main` of a model crate's `describe-<model>` binary: prints the FMI 3.0 or 2.0
/// modelDescription (argument `fmi3` or `fmi2`) of `M` on standard output, after
/// validating its variable table. Returns the process exit code.
#[must_use]
pub fn describe_main<M: FmuModel>() -> i32 {
    if let Err(e) = crate::validate_table::<M>() {
        eprintln!("invalid variable table: {e}");
        return 1;
    }
    match std::env::args().nth(1).as_deref() {
        Some("fmi3") => print!("{}", model_description_fmi3::<M>()),
        Some("fmi2") => print!("{}", model_description_fmi2::<M>()),
        _ => {
            eprintln!("usage: describe-{} fmi3|fmi2", M::INFO.model_identifier);
            return 2;
        }
    }
    0
}

/// Panics with a message telling what to run when a committed modelDescription of `M`
/// under `dir` differs from what the code generates (the body of every FMU crate's
/// drift test, see [`crate::model_description_drift_test!`]).
pub fn assert_descriptions_current<M: FmuModel>(dir: &std::path::Path) {
    for (generated, path, committed) in committed_descriptions::<M>(dir) {
        // The committed files are the golden list of value references: a variable that
        // kept its name but not its value reference breaks every master wired to it.
        let before = value_references(&committed);
        for (name, vr) in value_references(&generated) {
            if let Some((_, old)) = before.iter().find(|(n, _)| *n == name) {
                assert!(
                    *old == vr,
                    "{}: value reference of `{name}` changed from {old} to {vr}; value \
                     references are stable (restore it, or give a new variable a new one)",
                    path.display()
                );
            }
        }
        assert!(
            generated == committed,
            "{} is stale: run `cargo xtask fmu` and commit modelDescription/",
            path.display()
        );
    }
}

/// `(name, valueReference)` of every variable element of a modelDescription.
pub(crate) fn value_references(xml: &str) -> Vec<(&str, &str)> {
    fn attr<'a>(tag: &'a str, key: &str) -> Option<&'a str> {
        let i = tag.find(&format!(" {key}=\""))? + key.len() + 3;
        tag[i..].split('"').next()
    }
    xml.split('<')
        .filter_map(|tag| Some((attr(tag, "name")?, attr(tag, "valueReference")?)))
        .collect()
}

/// Emits the drift test of an FMU crate: the committed
/// `<workspace>/modelDescription/<id>.fmi{3,2}.xml` must equal the generated ones.
/// Use it in the crate root, after the model type: `model_description_drift_test!(MyModel);`.
#[macro_export]
macro_rules! model_description_drift_test {
    ($model:ty) => {
        #[cfg(test)]
        mod model_description_drift {
            #[allow(unused_imports)]
            use super::*;

            /// The committed `modelDescription/` files are what this code generates.
            #[test]
            fn committed_model_descriptions_are_current() {
                let dir = ::std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
                    .join("../../modelDescription");
                $crate::assert_descriptions_current::<$model>(&dir);
            }
        }
    };
}
