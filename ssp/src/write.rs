//! A resolved scenario written as a `.ssp` archive (see the crate docs for the layout).

use std::collections::BTreeMap;
use std::io::Write as _;
use std::path::PathBuf;

use roxmltree::Document;
use uavtrack_master::fmu::{Causality, FmuInstance, VarInfo, VarType, describe};
use uavtrack_master::{
    FmuError, MasterError, Scenario, SimOptions, Value, expand_connection, locate,
    resolved_parameters,
};

use crate::xml::Xml;
use crate::{MASTER_ANNOTATION, NS_SSC, NS_SSD, NS_SSV, SSD_NAME, SspError, UAVTRACK_NS};

/// One unit as an FMU's `<UnitDefinitions>` defines it: the `<BaseUnit>` attributes in
/// the order SSP lists them.
type UnitDef = Vec<(String, String)>;

const BASE_UNIT_ATTRS: [&str; 10] =
    ["kg", "m", "s", "A", "K", "mol", "cd", "rad", "factor", "offset"];

struct Component {
    name: String,
    resource: String,
    step_s: Option<f64>,
    vars: BTreeMap<String, VarInfo>,
    bindings: BTreeMap<String, Value>,
}

/// A real in xs:double form: shortest round trip, `INF`, `-INF`, `NaN`.
fn real(x: f64) -> String {
    if x.is_nan() {
        "NaN".to_owned()
    } else if x.is_infinite() {
        if x > 0.0 { "INF".to_owned() } else { "-INF".to_owned() }
    } else {
        format!("{x:?}")
    }
}

fn ssc_type(ty: VarType) -> &'static str {
    match ty {
        VarType::Float64 => "Real",
        VarType::Int32 => "Integer",
        VarType::Boolean => "Boolean",
        VarType::String => "String",
    }
}

fn units_of(xml: &str, path: &std::path::Path) -> Result<BTreeMap<String, UnitDef>, SspError> {
    let doc = Document::parse(xml)
        .map_err(|e| SspError::Export(format!("{}: modelDescription.xml: {e}", path.display())))?;
    let mut out = BTreeMap::new();
    let Some(defs) = doc.root_element().children().find(|n| n.has_tag_name("UnitDefinitions"))
    else {
        return Ok(out);
    };
    for u in defs.children().filter(|n| n.has_tag_name("Unit")) {
        let Some(name) = u.attribute("name") else { continue };
        let mut def = Vec::new();
        if let Some(b) = u.children().find(|n| n.has_tag_name("BaseUnit")) {
            for a in BASE_UNIT_ATTRS {
                if let Some(v) = b.attribute(a) {
                    def.push((a.to_owned(), v.to_owned()));
                }
            }
        }
        out.insert(name.to_owned(), def);
    }
    Ok(out)
}

/// A binding's value in the FMU variable's type (an integer given for a real becomes that
/// real; anything else that does not fit is an error naming the variable).
fn typed(instance: &str, name: &str, ty: VarType, v: &Value) -> Result<Value, SspError> {
    let bad = || {
        SspError::Export(format!(
            "{instance}.{name} is {} but the scenario gives {}",
            ty.name(),
            v.to_text()
        ))
    };
    Ok(match (ty, v) {
        (VarType::Float64, Value::Real(x)) => Value::Real(*x),
        (VarType::Float64, Value::Int(i)) => Value::Real(*i as f64),
        (VarType::Int32, Value::Int(i)) if i32::try_from(*i).is_ok() => Value::Int(*i),
        (VarType::Boolean, Value::Bool(b)) => Value::Bool(*b),
        (VarType::String, Value::Str(s)) => Value::Str(s.clone()),
        _ => return Err(bad()),
    })
}

/// Writes the resolved `scenario` (after every `--set`) as SSP 1.0 archive bytes: the FMUs
/// are located as [`uavtrack_master::Simulation::new`] locates them (`options.fmu_dir`,
/// …), instantiated (not initialized) to resolve the parameters exactly as a run would,
/// and copied into the archive. `generation_tool` goes into the `.ssd`.
///
/// # Errors
/// A bad scenario, an FMU that cannot be found or loaded, a parameter or connection that
/// does not fit the FMUs, an archive that cannot be written.
pub fn export(
    scenario: &Scenario,
    options: &SimOptions,
    generation_tool: &str,
) -> Result<Vec<u8>, SspError> {
    scenario.validate().map_err(MasterError::from)?;
    let version = scenario.fmi_version;
    let mut components = Vec::new();
    let mut resources: BTreeMap<String, PathBuf> = BTreeMap::new();
    let mut units: BTreeMap<String, (UnitDef, String)> = BTreeMap::new();
    let mut used_units: BTreeMap<String, ()> = BTreeMap::new();
    for spec in &scenario.instances {
        let path = locate::resolve(
            &spec.name,
            &spec.fmu,
            version,
            options.fmu_dir.as_deref(),
            scenario.base_dir.as_deref(),
        )
        .map_err(MasterError::from)?;
        let (md, xml) = describe(&path).map_err(MasterError::from)?;
        if md.version != version {
            return Err(MasterError::from(FmuError::Version {
                path: path.clone(),
                found: md.version.as_str().to_owned(),
                expected: version.as_str().to_owned(),
            })
            .into());
        }
        for (u, def) in units_of(&xml, &path)? {
            match units.get(&u) {
                Some((d, by)) if *d != def => {
                    return Err(SspError::Export(format!(
                        "unit `{u}` is defined differently by {by} and {}",
                        path.display()
                    )));
                }
                Some(_) => {}
                None => {
                    units.insert(u, (def, path.display().to_string()));
                }
            }
        }
        // One resource per archive, under its own file name (a second archive of the same
        // file name gets a numbered one).
        let file = path.file_name().map_or_else(
            || format!("{}.fmu", md.model_identifier),
            |n| n.to_string_lossy().into_owned(),
        );
        let resource = match resources.iter().find(|(_, p)| **p == path) {
            Some((r, _)) => r.clone(),
            None => {
                let mut r = format!("resources/{file}");
                let mut k = 2;
                while resources.contains_key(&r) {
                    let stem = file.strip_suffix(".fmu").unwrap_or(&file);
                    r = format!("resources/{stem}-{k}.fmu");
                    k += 1;
                }
                resources.insert(r.clone(), path.clone());
                r
            }
        };
        let mut fmu =
            FmuInstance::instantiate(&spec.name, &path, version).map_err(MasterError::from)?;
        let params = resolved_parameters(scenario, spec, &mut fmu).map_err(MasterError::from)?;
        drop(fmu);
        let mut bindings = BTreeMap::new();
        for (name, v) in params.iter().chain(&spec.inputs) {
            let var = md.vars.get(name).ok_or_else(|| {
                SspError::Export(format!(
                    "{}.{name}: the FMU {} has no such variable",
                    spec.name,
                    path.display()
                ))
            })?;
            let want = if spec.inputs.contains_key(name) {
                Causality::Input
            } else {
                Causality::Parameter
            };
            if var.causality != want {
                return Err(SspError::Export(format!(
                    "{}.{name} is not {} of {}",
                    spec.name,
                    if want == Causality::Input { "an input" } else { "a parameter" },
                    path.display()
                )));
            }
            bindings.insert(name.clone(), typed(&spec.name, name, var.ty, v)?);
        }
        for v in md.vars.values() {
            if v.causality != Causality::Other
                && let Some(u) = &v.unit
                && v.ty == VarType::Float64
            {
                used_units.insert(u.clone(), ());
            }
        }
        let step_s = (spec.step_s != scenario.step_s).then_some(spec.step_s);
        components.push(Component {
            name: spec.name.clone(),
            resource,
            step_s,
            vars: md.vars,
            bindings,
        });
    }
    // Connections, expanded in the scenario's order.
    let index = |n: &str| components.iter().position(|c| c.name == n);
    let mut connections = Vec::new();
    for c in &scenario.connections {
        let err =
            |reason: &str| SspError::Export(format!("connection {} -> {}: {reason}", c.from, c.to));
        let (fi, fv) = c.from.split_once('.').ok_or_else(|| err("no `.`"))?;
        let (ti, tv) = c.to.split_once('.').ok_or_else(|| err("no `.`"))?;
        let (Some(f), Some(t)) = (index(fi), index(ti)) else {
            return Err(err("unknown instance"));
        };
        let pairs = expand_connection(fv, tv, &components[f].vars, &components[t].vars);
        if pairs.is_empty() {
            return Err(err("no matching variables in the two FMUs"));
        }
        for (a, b) in pairs {
            let (Some(av), Some(bv)) = (components[f].vars.get(&a), components[t].vars.get(&b))
            else {
                return Err(err(&format!("{fi}.{a} or {ti}.{b} does not exist")));
            };
            if av.causality != Causality::Output || bv.causality != Causality::Input {
                return Err(err(&format!("{fi}.{a} must be an output and {ti}.{b} an input")));
            }
            if av.ty != bv.ty {
                return Err(err(&format!(
                    "{fi}.{a} is {} but {ti}.{b} is {}",
                    av.ty.name(),
                    bv.ty.name()
                )));
            }
            connections.push((fi.to_owned(), a, ti.to_owned(), b));
        }
    }
    let ssd = write_ssd(scenario, generation_tool, &components, &connections, &units, &used_units);
    let mut entries: Vec<(String, Vec<u8>)> = vec![(SSD_NAME.to_owned(), ssd.into_bytes())];
    for (r, p) in &resources {
        let bytes = uavtrack_io::read(p, "FMU archive", crate::limits::EXTRACTED_BYTES)
            .map_err(|e| SspError::Export(e.to_string()))?;
        entries.push((r.clone(), bytes));
    }
    zip_bytes(&entries)
        .map_err(|e| SspError::Write { path: "the .ssp archive".to_owned(), reason: e.to_string() })
}

/// The archive: entries in the order given, stored (the FMUs are compressed already) except
/// the `.ssd` (deflated), every timestamp the zip epoch.
fn zip_bytes(entries: &[(String, Vec<u8>)]) -> Result<Vec<u8>, zip::result::ZipError> {
    let mut z = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    for (name, data) in entries {
        let method = if name.ends_with(".fmu") {
            zip::CompressionMethod::Stored
        } else {
            zip::CompressionMethod::Deflated
        };
        let opts = zip::write::SimpleFileOptions::default()
            .compression_method(method)
            .last_modified_time(zip::DateTime::default())
            .unix_permissions(0o644);
        z.start_file(name.as_str(), opts)?;
        z.write_all(data)?;
    }
    Ok(z.finish()?.into_inner())
}

fn value_element(x: &mut Xml, v: &Value) {
    match v {
        Value::Real(r) => x.empty("ssv:Real", &[("value", &real(*r))]),
        Value::Int(i) => x.empty("ssv:Integer", &[("value", &i.to_string())]),
        Value::Bool(b) => x.empty("ssv:Boolean", &[("value", if *b { "true" } else { "false" })]),
        Value::Str(s) => x.empty("ssv:String", &[("value", s)]),
    }
}

fn write_ssd(
    scenario: &Scenario,
    generation_tool: &str,
    components: &[Component],
    connections: &[(String, String, String, String)],
    units: &BTreeMap<String, (UnitDef, String)>,
    used_units: &BTreeMap<String, ()>,
) -> String {
    let mut x = Xml::new();
    let mut root = vec![
        ("xmlns:ssd", NS_SSD),
        ("xmlns:ssc", NS_SSC),
        ("xmlns:ssv", NS_SSV),
        ("version", "1.0"),
        ("name", scenario.name.as_str()),
        ("generationTool", generation_tool),
    ];
    if !scenario.description.is_empty() {
        root.push(("description", scenario.description.as_str()));
    }
    x.open("ssd:SystemStructureDescription", &root);
    x.open("ssd:System", &[("name", &scenario.name)]);
    x.open("ssd:Elements", &[]);
    for c in components {
        x.open(
            "ssd:Component",
            &[
                ("name", &c.name),
                ("type", "application/x-fmu-sharedlibrary"),
                ("source", &c.resource),
            ],
        );
        let connectors: Vec<(&String, &VarInfo)> =
            c.vars.iter().filter(|(_, v)| v.causality != Causality::Other).collect();
        if !connectors.is_empty() {
            x.open("ssd:Connectors", &[]);
            for (name, v) in connectors {
                let kind = match v.causality {
                    Causality::Parameter => "parameter",
                    Causality::Input => "input",
                    _ => "output",
                };
                x.open("ssd:Connector", &[("name", name), ("kind", kind)]);
                let ty = format!("ssc:{}", ssc_type(v.ty));
                match (&v.unit, v.ty) {
                    (Some(u), VarType::Float64) => x.empty(&ty, &[("unit", u)]),
                    _ => x.empty(&ty, &[]),
                }
                x.close();
            }
            x.close();
        }
        if !c.bindings.is_empty() {
            x.open("ssd:ParameterBindings", &[]);
            x.open("ssd:ParameterBinding", &[]);
            x.open("ssd:ParameterValues", &[]);
            x.open("ssv:ParameterSet", &[("version", "1.0"), ("name", &scenario.name)]);
            x.open("ssv:Parameters", &[]);
            for (name, v) in &c.bindings {
                x.open("ssv:Parameter", &[("name", name)]);
                value_element(&mut x, v);
                x.close();
            }
            x.close();
            x.close();
            x.close();
            x.close();
            x.close();
        }
        if let Some(step) = c.step_s {
            x.open("ssd:Annotations", &[]);
            x.open("ssc:Annotation", &[("type", MASTER_ANNOTATION)]);
            x.empty(
                "uavtrack:Component",
                &[("xmlns:uavtrack", UAVTRACK_NS), ("step_s", &real(step))],
            );
            x.close();
            x.close();
        }
        x.close();
    }
    x.close();
    if !connections.is_empty() {
        x.open("ssd:Connections", &[]);
        for (fe, fc, te, tc) in connections {
            x.empty(
                "ssd:Connection",
                &[
                    ("startElement", fe),
                    ("startConnector", fc),
                    ("endElement", te),
                    ("endConnector", tc),
                ],
            );
        }
        x.close();
    }
    x.close();
    let used: Vec<(&String, &UnitDef)> =
        used_units.keys().filter_map(|u| units.get(u).map(|(d, _)| (u, d))).collect();
    if !used.is_empty() {
        x.open("ssd:Units", &[]);
        for (u, def) in used {
            x.open("ssc:Unit", &[("name", u)]);
            let attrs: Vec<(&str, &str)> =
                def.iter().map(|(k, v)| (k.as_str(), v.as_str())).collect();
            x.empty("ssc:BaseUnit", &attrs);
            x.close();
        }
        x.close();
    }
    x.open(
        "ssd:DefaultExperiment",
        &[("startTime", "0.0"), ("stopTime", &real(scenario.duration_s))],
    );
    x.open("ssd:Annotations", &[]);
    x.open("ssc:Annotation", &[("type", MASTER_ANNOTATION)]);
    x.empty(
        "uavtrack:Master",
        &[
            ("xmlns:uavtrack", UAVTRACK_NS),
            ("step_s", &real(scenario.step_s)),
            ("seed", &scenario.seed.to_string()),
            ("kind", &scenario.kind),
            ("stepping", scenario.stepping.as_str()),
        ],
    );
    x.close();
    x.close();
    x.close();
    x.close();
    x.finish()
}
