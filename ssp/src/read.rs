//! A `.ssp` archive read into the master's [`Scenario`] (see the crate docs for what is
//! supported and what is refused).

use std::collections::BTreeMap;
use std::io::Read as _;
use std::path::{Path, PathBuf};

use roxmltree::{Document, Node};
use uavtrack_master::fmu::{Causality, FmiVersion, VarInfo, VarType, describe};
use uavtrack_master::scenario::{ConnectionSpec, InstanceSpec};
use uavtrack_master::{Keys, Scenario, Stepping, Value};

use crate::{MASTER_ANNOTATION, NS_SSC, NS_SSD, NS_SSV, SSD_NAME, SspError, UAVTRACK_NS, limits};

/// Options of [`open`].
#[derive(Clone, Debug, Default)]
pub struct ReadOptions {
    /// The project's keys for `--set` on the system read ([`uavtrack_master::KeyHook`]).
    pub keys: Option<Keys>,
}

/// A `.ssp` read: the scenario the master runs, the `.ssd` text, and the directory the FMUs
/// were extracted to (removed when this is dropped, so keep it until the simulation is
/// built).
#[derive(Debug)]
pub struct SspSystem {
    /// The system as a scenario: instances in the `.ssd`'s component order (= the
    /// Gauss–Seidel order), every binding as a parameter or constant input, every connection.
    pub scenario: Scenario,
    /// The `SystemStructure.ssd` bytes as read (attached to logs).
    pub ssd: Vec<u8>,
    /// Whether the `.ssd` gave the macro step (the uavtrack annotation); without it the
    /// caller must set `step_s`.
    pub has_step: bool,
    /// Whether the `.ssd` gave the scenario kind (the uavtrack annotation).
    pub has_kind: bool,
    _dir: tempfile::TempDir,
}

struct Ctx<'a> {
    file: String,
    doc: &'a Document<'a>,
}

impl Ctx<'_> {
    fn at(&self, n: Node<'_, '_>) -> String {
        let p = self.doc.text_pos_at(n.range().start);
        let name = ["name", "startConnector"]
            .iter()
            .find_map(|a| n.attribute(*a).map(|v| format!(" {a}=\"{v}\"")))
            .unwrap_or_default();
        format!("<{}{name}> (line {})", n.tag_name().name(), p.row)
    }
    fn invalid(&self, n: Node<'_, '_>, reason: impl Into<String>) -> SspError {
        SspError::Invalid { file: self.file.clone(), at: self.at(n), reason: reason.into() }
    }
    fn unsupported(&self, n: Node<'_, '_>, what: impl Into<String>) -> SspError {
        SspError::Unsupported { file: self.file.clone(), at: self.at(n), what: what.into() }
    }
    fn attr<'a>(&self, n: Node<'a, '_>, a: &str) -> Result<&'a str, SspError> {
        n.attribute(a).ok_or_else(|| self.invalid(n, format!("no {a} attribute")))
    }
}

fn is(n: Node<'_, '_>, ns: &str, name: &str) -> bool {
    n.is_element() && n.tag_name().name() == name && n.tag_name().namespace() == Some(ns)
}

fn elements<'a, 'i>(n: Node<'a, 'i>) -> impl Iterator<Item = Node<'a, 'i>> {
    n.children().filter(Node::is_element)
}

/// Children of `n` other than the listed SSD elements and presentation (geometry) are
/// refused: `allowed` are local names in the SSD namespace.
fn only(ctx: &Ctx<'_>, n: Node<'_, '_>, allowed: &[&str]) -> Result<(), SspError> {
    for c in elements(n) {
        let ok = c.tag_name().namespace() == Some(NS_SSD) && allowed.contains(&c.tag_name().name());
        if !ok {
            let what = match (c.tag_name().namespace(), c.tag_name().name()) {
                (Some(NS_SSD), "System") => "a nested system".to_owned(),
                (Some(NS_SSD), "SignalDictionaryReference" | "SignalDictionaries") => {
                    "a signal dictionary".to_owned()
                }
                (Some(NS_SSD), "ParameterMapping") => "a parameter mapping".to_owned(),
                (Some(NS_SSD), "Connectors") => "connectors of a system (its boundary)".to_owned(),
                (Some(NS_SSD), "Enumerations") | (Some(NS_SSC), "Enumerations") => {
                    "enumerations".to_owned()
                }
                (
                    Some(NS_SSC),
                    t @ ("LinearTransformation"
                    | "BooleanMappingTransformation"
                    | "IntegerMappingTransformation"
                    | "EnumerationMappingTransformation"),
                ) => {
                    format!("a connection transformation ({t})")
                }
                (ns, t) => format!("the element {t} (namespace {})", ns.unwrap_or("none")),
            };
            return Err(ctx.unsupported(c, what));
        }
    }
    Ok(())
}

fn parse_f64(ctx: &Ctx<'_>, n: Node<'_, '_>, a: &str) -> Result<f64, SspError> {
    let v = ctx.attr(n, a)?;
    let x = match v.trim() {
        "INF" => f64::INFINITY,
        "-INF" => f64::NEG_INFINITY,
        "NaN" => f64::NAN,
        t => t.parse().map_err(|_| ctx.invalid(n, format!("{a}=\"{v}\" is not a number")))?,
    };
    Ok(x)
}

/// The bounded archive: entries checked for count, paths and declared sizes up front.
struct Archive {
    path: PathBuf,
    zip: zip::ZipArchive<std::fs::File>,
}

impl Archive {
    fn err(&self, reason: impl Into<String>) -> SspError {
        SspError::Archive { path: self.path.display().to_string(), reason: reason.into() }
    }

    fn open(path: &Path) -> Result<Self, SspError> {
        let err = |reason: String| SspError::Archive { path: path.display().to_string(), reason };
        let (file, _) = uavtrack_io::open(path, "SSP archive").map_err(|e| err(e.detail()))?;
        let mut zip =
            zip::ZipArchive::new(file).map_err(|e| err(format!("not a zip archive: {e}")))?;
        if zip.len() > limits::ENTRIES {
            return Err(err(format!(
                "{} entries, more than the limit of {} in an SSP archive",
                zip.len(),
                limits::ENTRIES
            )));
        }
        let mut declared: u64 = 0;
        for i in 0..zip.len() {
            let e = zip.by_index_raw(i).map_err(|e| err(format!("entry {i}: {e}")))?;
            if e.enclosed_name().is_none() {
                return Err(err(format!("entry {:?} has a path outside the archive", e.name())));
            }
            declared = declared.saturating_add(e.size());
        }
        if declared > limits::EXTRACTED_BYTES {
            return Err(err(format!(
                "the entries declare {declared} bytes uncompressed, more than the limit of {} \
                 bytes (a zip bomb, or not an SSP)",
                limits::EXTRACTED_BYTES
            )));
        }
        Ok(Self { path: path.to_owned(), zip })
    }

    /// Index of the entry `name` (a path relative to the archive root), if any.
    fn index(&self, name: &str) -> Option<usize> {
        self.zip.index_for_name(name)
    }

    /// Reads entry `i` into memory within `limit` bytes (declared size checked first,
    /// inflated bytes counted).
    fn read(&mut self, i: usize, limit: u64) -> Result<Vec<u8>, SspError> {
        let path = self.path.display().to_string();
        let err = |reason: String| SspError::Archive { path: path.clone(), reason };
        let (name, size) = {
            let e = self.zip.by_index_raw(i).map_err(|e| err(format!("entry {i}: {e}")))?;
            (e.name().to_owned(), e.size())
        };
        if size > limit {
            return Err(err(format!("{name}: {size} bytes, more than the limit of {limit}")));
        }
        let mut out = Vec::with_capacity(usize::try_from(size).unwrap_or(0));
        let r = self.zip.by_index(i).map_err(|e| err(format!("{name}: {e}")))?;
        r.take(limit + 1).read_to_end(&mut out).map_err(|e| err(format!("{name}: {e}")))?;
        if out.len() as u64 > limit {
            return Err(err(format!("{name}: inflates past the limit of {limit} bytes")));
        }
        Ok(out)
    }
}

/// A component `source` or binding `source` as an archive entry name: a relative path
/// inside the archive (no scheme, no `..`, not absolute).
fn entry_name(source: &str) -> Option<String> {
    let s = source.strip_prefix("./").unwrap_or(source);
    let bad = s.is_empty()
        || s.contains(':')
        || s.contains('\\')
        || s.contains('%')
        || s.starts_with('/')
        || s.split('/').any(|p| p == ".." || p == "." || p.is_empty());
    (!bad).then(|| s.to_owned())
}

fn connector_type(
    ctx: &Ctx<'_>,
    c: Node<'_, '_>,
) -> Result<Option<(VarType, Option<String>)>, SspError> {
    let Some(t) = elements(c).find(|t| t.tag_name().namespace() == Some(NS_SSC)) else {
        return Ok(None);
    };
    let ty = match t.tag_name().name() {
        "Real" => VarType::Float64,
        "Integer" => VarType::Int32,
        "Boolean" => VarType::Boolean,
        "String" => VarType::String,
        other => return Err(ctx.unsupported(t, format!("a connector of type {other}"))),
    };
    Ok(Some((ty, t.attribute("unit").map(str::to_owned))))
}

/// A declared connector: kind, type, unit.
type ConnectorInfo = (Causality, VarType, Option<String>);
/// A binding as read: variable, value, unit, where.
type Binding = (String, Value, Option<String>, String);

struct Comp {
    name: String,
    entry: String,
    vars: BTreeMap<String, VarInfo>,
    /// Declared connectors: name → (kind, type, unit); `None` when the component declares
    /// no `<Connectors>` (the FMU's variables are its connectors).
    connectors: Option<BTreeMap<String, ConnectorInfo>>,
    bindings: Vec<Binding>,
    step_s: Option<f64>,
}

/// Reads the `.ssp` at `path`: the archive bounded, the `.ssd` checked against the FMUs
/// (each connector's kind and type against its variable, each binding against a parameter
/// or input, each connection's ends), the FMUs extracted into a temporary directory.
///
/// # Errors
/// [`SspError::Archive`], [`SspError::Invalid`] and [`SspError::Unsupported`] naming the
/// element and line; an FMU whose modelDescription the master refuses.
#[allow(clippy::too_many_lines)]
pub fn open(path: &Path, options: &ReadOptions) -> Result<SspSystem, SspError> {
    let mut ar = Archive::open(path)?;
    let i = ar.index(SSD_NAME).ok_or_else(|| ar.err(format!("no {SSD_NAME} in the archive")))?;
    let ssd = ar.read(i, limits::XML_BYTES)?;
    let file = format!("{}: {SSD_NAME}", path.display());
    let text = std::str::from_utf8(&ssd).map_err(|e| SspError::Invalid {
        file: file.clone(),
        at: "the file".to_owned(),
        reason: format!("not UTF-8: {e}"),
    })?;
    let doc = Document::parse(text).map_err(|e| SspError::Invalid {
        file: file.clone(),
        at: "the file".to_owned(),
        reason: format!("not well-formed XML: {e}"),
    })?;
    let ctx = Ctx { file: file.clone(), doc: &doc };
    let root = doc.root_element();
    if !is(root, NS_SSD, "SystemStructureDescription") {
        return Err(ctx.invalid(
            root,
            format!("the root element must be ssd:SystemStructureDescription (namespace {NS_SSD})"),
        ));
    }
    let version = ctx.attr(root, "version")?;
    if version != "1.0" {
        return Err(ctx.unsupported(root, format!("SSP version {version} (this reader reads 1.0)")));
    }
    let name = ctx.attr(root, "name")?.to_owned();
    only(
        &ctx,
        root,
        &["System", "Units", "DefaultExperiment", "Annotations", "MetaData", "Signature"],
    )?;
    let system = elements(root)
        .find(|n| is(*n, NS_SSD, "System"))
        .ok_or_else(|| ctx.invalid(root, "no <ssd:System>"))?;
    only(
        &ctx,
        system,
        &[
            "Elements",
            "Connections",
            "SystemGeometry",
            "GraphicalElements",
            "Annotations",
            "ParameterBindings",
        ],
    )?;
    if let Some(pb) = elements(system).find(|n| is(*n, NS_SSD, "ParameterBindings")) {
        return Err(
            ctx.unsupported(pb, "parameter bindings of the system (bind them on the components)")
        );
    }
    // Units of the .ssd, by name: only compared, never converted.
    let mut units: BTreeMap<String, Vec<(String, String)>> = BTreeMap::new();
    if let Some(us) = elements(root).find(|n| is(*n, NS_SSD, "Units")) {
        for u in elements(us).filter(|n| is(*n, NS_SSC, "Unit")) {
            let def = elements(u)
                .find(|b| is(*b, NS_SSC, "BaseUnit"))
                .map(|b| {
                    b.attributes().map(|a| (a.name().to_owned(), a.value().to_owned())).collect()
                })
                .unwrap_or_default();
            units.insert(ctx.attr(u, "name")?.to_owned(), def);
        }
    }

    let dir = tempfile::Builder::new()
        .prefix("uavtrack-ssp-")
        .tempdir()
        .map_err(|e| ar.err(format!("cannot create a temporary directory: {e}")))?;
    let mut comps: Vec<Comp> = Vec::new();
    let mut fmi: Option<(FmiVersion, String)> = None;
    let mut extracted_left = limits::EXTRACTED_BYTES;
    if let Some(els) = elements(system).find(|n| is(*n, NS_SSD, "Elements")) {
        only(&ctx, els, &["Component"])?;
        for c in elements(els) {
            let cname = ctx.attr(c, "name")?.to_owned();
            if cname.is_empty() || cname.contains('.') || cname.contains(char::is_whitespace) {
                return Err(ctx.invalid(c, "a component name must be non-empty, without '.' or spaces (the master's instance names)"));
            }
            if comps.iter().any(|k| k.name == cname) {
                return Err(ctx.invalid(c, "a second component of this name"));
            }
            let ty = c.attribute("type").unwrap_or("application/x-fmu-sharedlibrary");
            if ty != "application/x-fmu-sharedlibrary" {
                return Err(ctx.unsupported(c, format!("a component of type {ty} (only FMUs)")));
            }
            if let Some(imp) = c.attribute("implementation")
                && imp != "CoSimulation"
                && imp != "any"
            {
                return Err(
                    ctx.unsupported(c, format!("implementation=\"{imp}\" (only Co-Simulation)"))
                );
            }
            only(&ctx, c, &["Connectors", "ElementGeometry", "ParameterBindings", "Annotations"])?;
            let source = ctx.attr(c, "source")?;
            let entry = entry_name(source).ok_or_else(|| {
                ctx.unsupported(
                    c,
                    format!(
                        "source=\"{source}\" (only a relative path to an FMU inside the archive)"
                    ),
                )
            })?;
            let idx = ar.index(&entry).ok_or_else(|| {
                ctx.invalid(c, format!("source=\"{source}\": the FMU is not in the archive"))
            })?;
            let out = dir.path().join(&entry);
            if !out.exists() {
                let bytes = ar.read(idx, extracted_left)?;
                extracted_left -= bytes.len() as u64;
                if let Some(p) = out.parent() {
                    std::fs::create_dir_all(p)
                        .map_err(|e| ar.err(format!("extracting {entry}: {e}")))?;
                }
                std::fs::write(&out, &bytes)
                    .map_err(|e| ar.err(format!("extracting {entry}: {e}")))?;
            }
            let (md, _) =
                describe(&out).map_err(|e| ctx.invalid(c, format!("source=\"{source}\": {e}")))?;
            match &fmi {
                Some((v, by)) if *v != md.version => {
                    return Err(ctx.unsupported(
                        c,
                        format!(
                            "FMI {} next to FMI {} ({by}): one FMI version per system",
                            md.version.as_str(),
                            v.as_str()
                        ),
                    ));
                }
                Some(_) => {}
                None => fmi = Some((md.version, cname.clone())),
            }
            let mut connectors = None;
            if let Some(cs) = elements(c).find(|n| is(*n, NS_SSD, "Connectors")) {
                let mut m = BTreeMap::new();
                only(&ctx, cs, &["Connector"])?;
                for k in elements(cs) {
                    let kname = ctx.attr(k, "name")?;
                    let kind = match ctx.attr(k, "kind")? {
                        "input" => Causality::Input,
                        "output" => Causality::Output,
                        "parameter" | "calculatedParameter" => Causality::Parameter,
                        other => {
                            return Err(ctx.unsupported(k, format!("a connector of kind {other}")));
                        }
                    };
                    let var = md.vars.get(kname).ok_or_else(|| {
                        ctx.invalid(
                            k,
                            format!(
                                "unknown connector: the FMU of `{cname}` has no variable `{kname}`"
                            ),
                        )
                    })?;
                    if var.causality != kind {
                        return Err(ctx.invalid(
                            k,
                            format!(
                                "kind does not match the FMU variable's causality ({:?})",
                                var.causality
                            ),
                        ));
                    }
                    let (ty, unit) = match connector_type(&ctx, k)? {
                        Some((ty, unit)) => (ty, unit),
                        None => (var.ty, var.unit.clone()),
                    };
                    if ty != var.ty {
                        return Err(ctx.invalid(
                            k,
                            format!(
                                "type mismatch: the connector is {} but the FMU variable is {}",
                                ty.name(),
                                var.ty.name()
                            ),
                        ));
                    }
                    if let (Some(u), Some(fu)) = (&unit, &var.unit)
                        && u != fu
                    {
                        return Err(ctx.unsupported(
                            k,
                            format!("a unit conversion (connector in {u}, FMU variable in {fu})"),
                        ));
                    }
                    m.insert(kname.to_owned(), (kind, ty, unit));
                }
                connectors = Some(m);
            }
            let mut bindings = Vec::new();
            if let Some(pbs) = elements(c).find(|n| is(*n, NS_SSD, "ParameterBindings")) {
                only(&ctx, pbs, &["ParameterBinding"])?;
                for pb in elements(pbs) {
                    only(&ctx, pb, &["ParameterValues", "Annotations"])?;
                    let prefix = pb.attribute("prefix").unwrap_or("");
                    if let Some(t) = pb.attribute("type")
                        && t != "application/x-ssp-parameter-set"
                    {
                        return Err(ctx.unsupported(pb, format!("a parameter binding of type {t}")));
                    }
                    let read_set = |ctx: &Ctx<'_>,
                                    set: Node<'_, '_>,
                                    out: &mut Vec<Binding>|
                     -> Result<(), SspError> {
                        if !is(set, NS_SSV, "ParameterSet") {
                            return Err(ctx.invalid(set, "expected ssv:ParameterSet"));
                        }
                        for e in elements(set) {
                            match (e.tag_name().namespace(), e.tag_name().name()) {
                                (Some(NS_SSV), "Parameters" | "Annotations" | "Units") => {}
                                _ => {
                                    return Err(ctx.unsupported(
                                        e,
                                        format!(
                                            "the element {} in a parameter set",
                                            e.tag_name().name()
                                        ),
                                    ));
                                }
                            }
                        }
                        let Some(ps) = elements(set).find(|n| is(*n, NS_SSV, "Parameters")) else {
                            return Ok(());
                        };
                        for p in elements(ps) {
                            if !is(p, NS_SSV, "Parameter") {
                                return Err(ctx.invalid(p, "expected ssv:Parameter"));
                            }
                            let pname = ctx.attr(p, "name")?;
                            let v = elements(p)
                                .find(|n| {
                                    n.tag_name().namespace() == Some(NS_SSV)
                                        && n.tag_name().name() != "Annotations"
                                })
                                .ok_or_else(|| ctx.invalid(p, "no value element (ssv:Real, …)"))?;
                            let value = match v.tag_name().name() {
                                "Real" => Value::Real(parse_f64(ctx, v, "value")?),
                                "Integer" => {
                                    let t = ctx.attr(v, "value")?;
                                    Value::Int(i64::from(t.trim().parse::<i32>().map_err(
                                        |_| {
                                            ctx.invalid(
                                                v,
                                                format!("value=\"{t}\" is not a 32-bit integer"),
                                            )
                                        },
                                    )?))
                                }
                                "Boolean" => match ctx.attr(v, "value")?.trim() {
                                    "true" | "1" => Value::Bool(true),
                                    "false" | "0" => Value::Bool(false),
                                    t => {
                                        return Err(ctx.invalid(
                                            v,
                                            format!("value=\"{t}\" is not a boolean"),
                                        ));
                                    }
                                },
                                "String" => Value::Str(ctx.attr(v, "value")?.to_owned()),
                                other => {
                                    return Err(
                                        ctx.unsupported(v, format!("a parameter of type {other}"))
                                    );
                                }
                            };
                            let full = pname.strip_prefix(prefix).ok_or_else(|| ctx.invalid(p, format!("the name does not start with the binding's prefix \"{prefix}\"")))?;
                            out.push((
                                full.to_owned(),
                                value,
                                v.attribute("unit").map(str::to_owned),
                                ctx.at(v),
                            ));
                        }
                        Ok(())
                    };
                    if let Some(pv) = elements(pb).find(|n| is(*n, NS_SSD, "ParameterValues")) {
                        if pb.attribute("source").is_some() {
                            return Err(ctx.invalid(pb, "both a source and inline ParameterValues"));
                        }
                        let set = elements(pv)
                            .next()
                            .ok_or_else(|| ctx.invalid(pv, "no ssv:ParameterSet"))?;
                        read_set(&ctx, set, &mut bindings)?;
                    } else if let Some(src) = pb.attribute("source") {
                        if pb.attribute("sourceBase").is_some_and(|b| b != "SSD") {
                            return Err(ctx.unsupported(pb, "sourceBase other than SSD"));
                        }
                        let entry = entry_name(src).ok_or_else(|| {
                            ctx.unsupported(
                                pb,
                                format!(
                                    "source=\"{src}\" (only a relative path inside the archive)"
                                ),
                            )
                        })?;
                        let idx = ar.index(&entry).ok_or_else(|| {
                            ctx.invalid(pb, format!("source=\"{src}\" is not in the archive"))
                        })?;
                        let bytes = ar.read(idx, limits::XML_BYTES)?;
                        let sfile = format!("{}: {entry}", path.display());
                        let stext = std::str::from_utf8(&bytes).map_err(|e| SspError::Invalid {
                            file: sfile.clone(),
                            at: "the file".to_owned(),
                            reason: format!("not UTF-8: {e}"),
                        })?;
                        let sdoc = Document::parse(stext).map_err(|e| SspError::Invalid {
                            file: sfile.clone(),
                            at: "the file".to_owned(),
                            reason: format!("not well-formed XML: {e}"),
                        })?;
                        let sctx = Ctx { file: sfile, doc: &sdoc };
                        read_set(&sctx, sdoc.root_element(), &mut bindings)?;
                    } else {
                        return Err(ctx.invalid(pb, "neither a source nor inline ParameterValues"));
                    }
                }
            }
            let mut step_s = None;
            if let Some(an) = elements(c).find(|n| is(*n, NS_SSD, "Annotations")) {
                for a in elements(an).filter(|a| a.attribute("type") == Some(MASTER_ANNOTATION)) {
                    if let Some(u) = elements(a).find(|n| is(*n, UAVTRACK_NS, "Component")) {
                        step_s = Some(parse_f64(&ctx, u, "step_s")?);
                    }
                }
            }
            comps.push(Comp { name: cname, entry, vars: md.vars, connectors, bindings, step_s });
        }
    }
    if comps.is_empty() {
        return Err(ctx.invalid(system, "no components"));
    }
    let connector = |ctx: &Ctx<'_>,
                     n: Node<'_, '_>,
                     comp: &Comp,
                     k: &str|
     -> Result<(Causality, VarType, Option<String>), SspError> {
        match &comp.connectors {
            Some(m) => m.get(k).cloned().ok_or_else(|| {
                ctx.invalid(
                    n,
                    format!(
                        "unknown connector: `{k}` is not a connector of component `{}`",
                        comp.name
                    ),
                )
            }),
            None => {
                comp.vars.get(k).map(|v| (v.causality, v.ty, v.unit.clone())).ok_or_else(|| {
                    ctx.invalid(
                        n,
                        format!(
                            "unknown connector: the FMU of `{}` has no variable `{k}`",
                            comp.name
                        ),
                    )
                })
            }
        }
    };
    // Connections.
    let mut connections = Vec::new();
    let mut driven: BTreeMap<(String, String), ()> = BTreeMap::new();
    if let Some(cs) = elements(system).find(|n| is(*n, NS_SSD, "Connections")) {
        only(&ctx, cs, &["Connection"])?;
        for c in elements(cs) {
            only(&ctx, c, &["ConnectionGeometry", "Annotations"])?;
            let (Some(se), Some(ee)) = (c.attribute("startElement"), c.attribute("endElement"))
            else {
                return Err(ctx.unsupported(
                    c,
                    "a connection to the system's own connectors (no startElement or endElement)",
                ));
            };
            let sc = ctx.attr(c, "startConnector")?;
            let ec = ctx.attr(c, "endConnector")?;
            let find = |e: &str| {
                comps
                    .iter()
                    .find(|k| k.name == e)
                    .ok_or_else(|| ctx.invalid(c, format!("unknown component `{e}`")))
            };
            let (a, b) = (find(se)?, find(ee)?);
            let (ak, at, au) = connector(&ctx, c, a, sc)?;
            let (bk, bt, bu) = connector(&ctx, c, b, ec)?;
            if ak != Causality::Output {
                return Err(ctx.invalid(c, format!("{se}.{sc} is not an output")));
            }
            if bk != Causality::Input {
                return Err(ctx.invalid(c, format!("{ee}.{ec} is not an input")));
            }
            if at != bt {
                return Err(ctx.invalid(
                    c,
                    format!(
                        "type mismatch: {se}.{sc} is {} but {ee}.{ec} is {}",
                        at.name(),
                        bt.name()
                    ),
                ));
            }
            if c.attribute("suppressUnitConversion") != Some("true")
                && let (Some(x), Some(y)) = (&au, &bu)
                && x != y
                && units.get(x) != units.get(y)
            {
                return Err(ctx.unsupported(c, format!("a unit conversion ({x} to {y})")));
            }
            if driven.insert((ee.to_owned(), ec.to_owned()), ()).is_some() {
                return Err(ctx.invalid(c, format!("{ee}.{ec} is driven by a second connection")));
            }
            connections
                .push(ConnectionSpec { from: format!("{se}.{sc}"), to: format!("{ee}.{ec}") });
        }
    }
    // Default experiment and the master's annotation.
    let mut duration_s = f64::NAN;
    let (mut step_s, mut seed, mut kind, mut stepping) = (None, 0, None, Stepping::default());
    if let Some(de) = elements(root).find(|n| is(*n, NS_SSD, "DefaultExperiment")) {
        only(&ctx, de, &["Annotations"])?;
        if de.attribute("startTime").is_some() && parse_f64(&ctx, de, "startTime")? != 0.0 {
            return Err(ctx.unsupported(de, "a start time other than 0"));
        }
        if de.attribute("stopTime").is_some() {
            duration_s = parse_f64(&ctx, de, "stopTime")?;
        }
        if let Some(an) = elements(de).find(|n| is(*n, NS_SSD, "Annotations")) {
            for a in elements(an).filter(|a| a.attribute("type") == Some(MASTER_ANNOTATION)) {
                if let Some(m) = elements(a).find(|n| is(*n, UAVTRACK_NS, "Master")) {
                    if m.attribute("step_s").is_some() {
                        step_s = Some(parse_f64(&ctx, m, "step_s")?);
                    }
                    if let Some(s) = m.attribute("seed") {
                        seed = s.trim().parse().map_err(|_| {
                            ctx.invalid(m, format!("seed=\"{s}\" is not an integer >= 0"))
                        })?;
                    }
                    kind = m.attribute("kind").map(str::to_owned);
                    if let Some(s) = m.attribute("stepping") {
                        stepping = Stepping::parse(s).ok_or_else(|| {
                            ctx.invalid(m, format!("stepping=\"{s}\": gauss-seidel | jacobi"))
                        })?;
                    }
                }
            }
        }
    }
    let has_step = step_s.is_some();
    let macro_step = step_s.unwrap_or(f64::NAN);
    let mut instances = Vec::new();
    for c in &comps {
        let mut parameters = BTreeMap::new();
        let mut inputs = BTreeMap::new();
        for (n, v, unit, at) in &c.bindings {
            let err =
                |reason: String| SspError::Invalid { file: file.clone(), at: at.clone(), reason };
            let var = c
                .vars
                .get(n)
                .ok_or_else(|| err(format!("`{n}` is no variable of the FMU of `{}`", c.name)))?;
            let fits = matches!(
                (var.ty, v),
                (VarType::Float64, Value::Real(_))
                    | (VarType::Int32, Value::Int(_))
                    | (VarType::Boolean, Value::Bool(_))
                    | (VarType::String, Value::Str(_))
            );
            if !fits {
                return Err(err(format!("type mismatch: `{}.{n}` is {}", c.name, var.ty.name())));
            }
            if let Some(u) = unit
                && var.unit.as_deref() != Some(u.as_str())
            {
                return Err(SspError::Unsupported {
                    file: file.clone(),
                    at: at.clone(),
                    what: format!(
                        "a unit conversion ({u} to the FMU's {})",
                        var.unit.as_deref().unwrap_or("no unit")
                    ),
                });
            }
            match var.causality {
                Causality::Parameter => {
                    parameters.insert(n.clone(), v.clone());
                }
                Causality::Input => {
                    if driven.contains_key(&(c.name.clone(), n.clone())) {
                        return Err(err(format!(
                            "`{}.{n}` is driven by a connection; a binding would be overwritten",
                            c.name
                        )));
                    }
                    inputs.insert(n.clone(), v.clone());
                }
                _ => {
                    return Err(err(format!(
                        "`{}.{n}` is neither a parameter nor an input",
                        c.name
                    )));
                }
            }
        }
        instances.push(InstanceSpec {
            name: c.name.clone(),
            fmu: c.entry.clone(),
            step_s: c.step_s.unwrap_or(macro_step),
            parameters,
            inputs,
        });
    }
    let has_kind = kind.is_some();
    let scenario = Scenario {
        name,
        description: root.attribute("description").unwrap_or("").to_owned(),
        kind: kind.unwrap_or_default(),
        duration_s,
        step_s: macro_step,
        seed,
        fmi_version: fmi.map_or(FmiVersion::V3, |(v, _)| v),
        stepping,
        scales: Vec::new(),
        instances,
        connections,
        base_dir: Some(dir.path().to_owned()),
        keys: options.keys,
    };
    Ok(SspSystem { scenario, ssd, has_step, has_kind, _dir: dir })
}
