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
    let xml =
        v3(&format!(r#"{Y}<Int32 name="n" valueReference="2" variability="continuous"/>"#), Y_OUT);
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
    let xml = v3(r#"<Float64 name="y" valueReference="1" causality="output" start="1"/>"#, Y_OUT);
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
    fails_with(&xml, "variables.units", r#"displayUnit "mi" is not a <DisplayUnit> of unit "m""#);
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
        f[0].1.contains(r#""y" (output, initial calculated) is not listed as an InitialUnknown"#),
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
    fails_with(&xml, "model-structure", r#""der(x)" has a derivative attribute but is not listed"#);
    // Listed as InitialUnknown although an exact output: a warning.
    let e =
        r#"<Float64 name="y" valueReference="1" causality="output" initial="exact" start="0"/>"#;
    let c = check(&v3(e, Y_OUT));
    let ms = c.iter().find(|c| c.0 == "static.model-structure").unwrap();
    assert_eq!(ms.1, Status::Warn, "{ms:?}");
}

#[test]
fn schema_structure() {
    let xml =
        v3(Y, Y_OUT).replace(r#" modelName="m""#, "").replace("<CoSimulation", "<CoSimulationX");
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
