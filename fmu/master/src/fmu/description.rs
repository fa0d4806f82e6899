//! What the master reads from a `modelDescription.xml` (FMI 3.0 or 2.0), with `roxmltree`:
//! the FMI version, the Co-Simulation model identifier, the instantiation token (FMI 2.0:
//! guid) and, per variable, its value reference, type and causality. Everything else
//! (units, ranges, start values, structure) is the FMU's business and is not read, so an
//! attribute the master does not know is never an error.
//!
//! Errors are plain text naming the element (with its line) and the attribute; the caller
//! prefixes the archive and file.

use std::collections::BTreeMap;

use roxmltree::{Document, Node};

use super::{Causality, FmiVersion, VarInfo, VarType};

/// The parts of a modelDescription the master uses ([`super::describe`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Description {
    /// `fmiVersion` (3.0 or 2.0).
    pub version: FmiVersion,
    /// `modelIdentifier` of `<CoSimulation>`: the name of the binary and its symbols.
    pub model_identifier: String,
    /// FMI 3.0 `instantiationToken`, FMI 2.0 `guid`.
    pub token: String,
    /// Every Float64 / Int32 / Boolean / String variable (FMI 2.0: Real / Integer and
    /// Enumeration / Boolean / String) by name; variables of other types are left out.
    pub vars: BTreeMap<String, VarInfo>,
}

fn at(doc: &Document<'_>, n: Node<'_, '_>) -> String {
    let p = doc.text_pos_at(n.range().start);
    let name = n.attribute("name").map(|v| format!(" name=\"{v}\"")).unwrap_or_default();
    format!("<{}{name}> (line {})", n.tag_name().name(), p.row)
}

fn required<'a>(doc: &Document<'_>, n: Node<'a, '_>, attr: &str) -> Result<&'a str, String> {
    n.attribute(attr).ok_or_else(|| format!("{} has no {attr} attribute", at(doc, n)))
}

fn parse_doc(xml: &str) -> Result<Document<'_>, String> {
    Document::parse(xml).map_err(|e| format!("not well-formed XML: {e}"))
}

fn version_of(doc: &Document<'_>) -> Result<FmiVersion, String> {
    let root = doc.root_element();
    if root.tag_name().name() != "fmiModelDescription" {
        return Err(format!("the root element is {}, not <fmiModelDescription>", at(doc, root)));
    }
    let v = required(doc, root, "fmiVersion")?;
    // FMI 3.0 writes "3.0" (later versions "3.0.x" would still be 3); FMI 2.0 writes "2.0".
    match v.split('.').next() {
        Some("3") => Ok(FmiVersion::V3),
        Some("2") => Ok(FmiVersion::V2),
        _ => Err(format!("{}: fmiVersion=\"{v}\" is neither FMI 3.0 nor FMI 2.0", at(doc, root))),
    }
}

/// The FMI version of a modelDescription.
pub(super) fn version(xml: &str) -> Result<FmiVersion, String> {
    version_of(&parse_doc(xml)?)
}

fn causality(doc: &Document<'_>, n: Node<'_, '_>, v: FmiVersion) -> Result<Causality, String> {
    Ok(match (n.attribute("causality").unwrap_or("local"), v) {
        ("parameter" | "calculatedParameter", _) => Causality::Parameter,
        ("structuralParameter", FmiVersion::V3) => Causality::Parameter,
        ("input", _) => Causality::Input,
        ("output", _) => Causality::Output,
        ("local" | "independent", _) => Causality::Other,
        (c, _) => {
            return Err(format!(
                "{}: causality=\"{c}\" is not one of FMI {}",
                at(doc, n),
                v.as_str()
            ));
        }
    })
}

/// Parses a modelDescription of either version.
pub(super) fn parse(xml: &str) -> Result<Description, String> {
    let doc = parse_doc(xml)?;
    let version = version_of(&doc)?;
    let root = doc.root_element();
    let token = required(
        &doc,
        root,
        match version {
            FmiVersion::V3 => "instantiationToken",
            FmiVersion::V2 => "guid",
        },
    )?
    .to_owned();
    let cs = root.children().find(|n| n.has_tag_name("CoSimulation")).ok_or_else(|| {
        format!("{} has no <CoSimulation> element: the FMU offers no Co-Simulation", at(&doc, root))
    })?;
    let model_identifier = required(&doc, cs, "modelIdentifier")?.to_owned();
    let mv = root
        .children()
        .find(|n| n.has_tag_name("ModelVariables"))
        .ok_or_else(|| format!("{} has no <ModelVariables> element", at(&doc, root)))?;

    let mut vars = BTreeMap::new();
    let mut lines: BTreeMap<String, u32> = BTreeMap::new();
    for n in mv.children().filter(Node::is_element) {
        // FMI 3.0: the element is the type; FMI 2.0: <ScalarVariable> with a type child.
        let ty = match version {
            FmiVersion::V3 => match n.tag_name().name() {
                "Float64" => Some(VarType::Float64),
                "Int32" => Some(VarType::Int32),
                "Boolean" => Some(VarType::Boolean),
                "String" => Some(VarType::String),
                _ => None,
            },
            FmiVersion::V2 => {
                if !n.has_tag_name("ScalarVariable") {
                    return Err(format!(
                        "{} in <ModelVariables> is no <ScalarVariable>",
                        at(&doc, n)
                    ));
                }
                let t = n.children().find(Node::is_element).ok_or_else(|| {
                    format!("{} has no type element (Real, Integer, …)", at(&doc, n))
                })?;
                match t.tag_name().name() {
                    "Real" => Some(VarType::Float64),
                    "Integer" | "Enumeration" => Some(VarType::Int32),
                    "Boolean" => Some(VarType::Boolean),
                    "String" => Some(VarType::String),
                    other => {
                        return Err(format!("{}: <{other}> is not an FMI 2.0 type", at(&doc, n)));
                    }
                }
            }
        };
        let Some(ty) = ty else { continue };
        let name = required(&doc, n, "name")?;
        let vr = required(&doc, n, "valueReference")?;
        let vr: u32 = vr.parse().map_err(|_| {
            format!("{}: valueReference=\"{vr}\" is not an unsigned 32-bit integer", at(&doc, n))
        })?;
        // The start value as written: FMI 3.0 on the element (String: a <Start value>
        // child), FMI 2.0 on the type element.
        let start = match version {
            FmiVersion::V3 => n.attribute("start").or_else(|| {
                n.children().find(|c| c.has_tag_name("Start")).and_then(|c| c.attribute("value"))
            }),
            FmiVersion::V2 => {
                n.children().find(Node::is_element).and_then(|t| t.attribute("start"))
            }
        }
        .map(str::to_owned);
        let unit = match version {
            FmiVersion::V3 => n.attribute("unit"),
            FmiVersion::V2 => n.children().find(Node::is_element).and_then(|t| t.attribute("unit")),
        }
        .map(str::to_owned);
        let info = VarInfo { vr, ty, causality: causality(&doc, n, version)?, start, unit };
        let line = doc.text_pos_at(n.range().start).row;
        if let Some(first) = lines.insert(name.to_owned(), line) {
            return Err(format!(
                "{}: a second variable of this name (the first is on line {first})",
                at(&doc, n)
            ));
        }
        vars.insert(name.to_owned(), info);
    }
    Ok(Description { version, model_identifier, token, vars })
}

#[cfg(test)]
mod tests {
    use super::*;

    const FMI3: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="m" instantiationToken="{abc}">
  <CoSimulation modelIdentifier="lag" canHandleVariableCommunicationStepSize="true"/>
  <UnitDefinitions><Unit name="m"/></UnitDefinitions>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
    <Float64 name="k" valueReference="1" causality="parameter" variability="fixed" start="1" unit="m"/>
    <Int32 name="n" valueReference="2" causality="input" start="0"/>
    <Boolean name="b" valueReference="3" causality="output"/>
    <String name="s" valueReference="4" causality="structuralParameter" variability="fixed"><Start value=""/></String>
    <Float32 name="f" valueReference="5"/>
    <Float64 name="y" valueReference="6"/>
  </ModelVariables>
</fmiModelDescription>"#;

    const FMI2: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="m" guid="{g}">
  <CoSimulation modelIdentifier="lag"/>
  <ModelVariables>
    <ScalarVariable name="k" valueReference="1" causality="parameter" variability="fixed"><Real start="1" unit="m"/></ScalarVariable>
    <ScalarVariable name="n" valueReference="2" causality="input"><Integer start="0"/></ScalarVariable>
    <ScalarVariable name="e" valueReference="3" causality="output"><Enumeration declaredType="E"/></ScalarVariable>
    <ScalarVariable name="b" valueReference="4" causality="calculatedParameter"><Boolean/></ScalarVariable>
    <ScalarVariable name="s" valueReference="5"><String start=""/></ScalarVariable>
  </ModelVariables>
</fmiModelDescription>"#;

    fn var(vr: u32, ty: VarType, causality: Causality, start: Option<&str>) -> VarInfo {
        VarInfo { vr, ty, causality, start: start.map(str::to_owned), unit: None }
    }

    #[test]
    fn fmi3_variables_types_and_causalities() {
        let d = parse(FMI3).unwrap();
        assert_eq!(d.version, FmiVersion::V3);
        assert_eq!(d.model_identifier, "lag");
        assert_eq!(d.token, "{abc}");
        let names: Vec<&str> = d.vars.keys().map(String::as_str).collect();
        assert_eq!(names, ["b", "k", "n", "s", "time", "y"], "Float32 is left out");
        let k = VarInfo {
            unit: Some("m".to_owned()),
            ..var(1, VarType::Float64, Causality::Parameter, Some("1"))
        };
        assert_eq!(d.vars["k"], k, "the unit attribute is read");
        assert_eq!(d.vars["n"], var(2, VarType::Int32, Causality::Input, Some("0")));
        assert_eq!(d.vars["b"], var(3, VarType::Boolean, Causality::Output, None));
        assert_eq!(d.vars["s"], var(4, VarType::String, Causality::Parameter, Some("")));
        assert_eq!(d.vars["time"], var(0, VarType::Float64, Causality::Other, None));
        assert_eq!(d.vars["y"], var(6, VarType::Float64, Causality::Other, None), "default local");
    }

    #[test]
    fn fmi2_variables_types_and_causalities() {
        let d = parse(FMI2).unwrap();
        assert_eq!(d.version, FmiVersion::V2);
        assert_eq!((d.model_identifier.as_str(), d.token.as_str()), ("lag", "{g}"));
        let k = VarInfo {
            unit: Some("m".to_owned()),
            ..var(1, VarType::Float64, Causality::Parameter, Some("1"))
        };
        assert_eq!(d.vars["k"], k, "the type element's unit is read");
        assert_eq!(d.vars["n"], var(2, VarType::Int32, Causality::Input, Some("0")));
        assert_eq!(d.vars["e"], var(3, VarType::Int32, Causality::Output, None));
        assert_eq!(d.vars["b"], var(4, VarType::Boolean, Causality::Parameter, None));
        assert_eq!(d.vars["s"], var(5, VarType::String, Causality::Other, Some("")));
    }

    #[test]
    fn errors_name_the_element_and_attribute() {
        let e = |xml: &str| parse(xml).unwrap_err();
        assert!(e("<fmiModelDescription").starts_with("not well-formed XML"), "{}", e("<a"));
        let m = e(r#"<fmiModel fmiVersion="3.0"/>"#);
        assert!(
            m.contains("<fmiModel> (line 1)") && m.contains("not <fmiModelDescription>"),
            "{m}"
        );
        let m = e(r#"<fmiModelDescription modelName="m"/>"#);
        assert!(m.contains("<fmiModelDescription> (line 1) has no fmiVersion attribute"), "{m}");
        let m = e(r#"<fmiModelDescription fmiVersion="1.0"/>"#);
        assert!(m.contains("fmiVersion=\"1.0\" is neither FMI 3.0 nor FMI 2.0"), "{m}");
        let m = e(&FMI3.replace("instantiationToken=\"{abc}\"", ""));
        assert!(m.contains("has no instantiationToken attribute"), "{m}");
        let m = e(&FMI3.replace(r#"<CoSimulation modelIdentifier="lag" canHandleVariableCommunicationStepSize="true"/>"#, ""));
        assert!(m.contains("has no <CoSimulation> element"), "{m}");
        let m = e(&FMI3.replace(r#"valueReference="2""#, r#"valueReference="two""#));
        assert!(m.contains(r#"<Int32 name="n"> (line 8): valueReference="two" is not"#), "{m}");
        let m = e(&FMI3.replace(r#"name="y""#, r#"name="k""#));
        assert!(
            m.contains(r#"<Float64 name="k"> (line 12): a second variable"#)
                && m.contains("line 7"),
            "{m}"
        );
        let m = e(&FMI2.replace(r#"causality="input""#, r#"causality="structuralParameter""#));
        assert!(m.contains(r#"causality="structuralParameter" is not one of FMI 2.0"#), "{m}");
        let m = e(&FMI2.replace("<Integer start=\"0\"/>", "<Int32/>"));
        assert!(m.contains("<Int32> is not an FMI 2.0 type"), "{m}");
        assert_eq!(version(FMI2), Ok(FmiVersion::V2));
    }
}
