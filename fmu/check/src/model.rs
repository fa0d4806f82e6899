//! What the binary and dynamic checks need from a modelDescription, read leniently (the
//! static checks report what is wrong; this only takes what is there).

use std::collections::BTreeMap;

/// One interface (Co-Simulation, Model Exchange or Scheduled Execution).
#[derive(Clone, Debug, Default, serde::Serialize, serde::Deserialize)]
pub struct Interface {
    /// `modelIdentifier`.
    pub model_identifier: String,
    /// `canGetAndSetFMUState` / `canGetAndSetFMUstate`.
    pub can_get_set_state: bool,
    /// `canSerializeFMUState` / `canSerializeFMUstate`.
    pub can_serialize: bool,
    /// FMI 2.0 `canBeInstantiatedOnlyOncePerProcess`.
    pub only_once_per_process: bool,
    /// `providesDirectionalDerivative(s)`.
    pub directional: bool,
    /// FMI 3.0 `providesAdjointDerivatives`.
    pub adjoint: bool,
    /// FMI 3.0 CS `hasEventMode`.
    pub has_event_mode: bool,
    /// FMI 3.0 CS `fixedInternalStepSize`.
    pub fixed_internal_step: Option<f64>,
}

/// One variable (FMI 3.0 type names; FMI 2.0 Real → Float64, Integer → Int32,
/// Enumeration → Enumeration).
#[derive(Clone, Debug, Default, serde::Serialize, serde::Deserialize)]
pub struct Var {
    /// Name.
    pub name: String,
    /// Value reference.
    pub vr: u32,
    /// Type element name (FMI 3.0 names, FMI 2.0 `Real`→`Float64`, `Integer`→`Int32`).
    pub ty: String,
    /// Causality (default applied).
    pub causality: String,
    /// Variability (default applied).
    pub variability: String,
    /// Start value text.
    pub start: Option<String>,
    /// `min`.
    pub min: Option<f64>,
    /// `max`.
    pub max: Option<f64>,
    /// An array (FMI 3.0 `Dimension`).
    pub array: bool,
}

/// What the later checks need.
#[derive(Clone, Debug, Default, serde::Serialize, serde::Deserialize)]
pub struct Model {
    /// FMI 3.0 (else 2.0).
    pub v3: bool,
    /// guid / instantiationToken.
    pub token: String,
    /// Co-Simulation.
    pub cs: Option<Interface>,
    /// Model Exchange.
    pub me: Option<Interface>,
    /// Scheduled Execution.
    pub se: Option<Interface>,
    /// Variables in document order.
    pub vars: Vec<Var>,
    /// DefaultExperiment startTime, stopTime, stepSize.
    pub start: Option<f64>,
    /// Stop time.
    pub stop: Option<f64>,
    /// Step size.
    pub step: Option<f64>,
    /// Number of continuous states (FMI 2.0: ModelStructure/Derivatives).
    pub n_states: usize,
    /// Number of event indicators (FMI 2.0 root attribute; FMI 3.0 EventIndicator elements).
    pub n_indicators: usize,
    /// Clock variables present.
    pub clocks: bool,
}

fn flag(e: roxmltree::Node<'_, '_>, names: &[&str]) -> bool {
    names.iter().any(|n| e.attribute(*n) == Some("true"))
}

fn iface(e: roxmltree::Node<'_, '_>) -> Interface {
    Interface {
        model_identifier: e.attribute("modelIdentifier").unwrap_or("").to_owned(),
        can_get_set_state: flag(e, &["canGetAndSetFMUState", "canGetAndSetFMUstate"]),
        can_serialize: flag(e, &["canSerializeFMUState", "canSerializeFMUstate"]),
        only_once_per_process: flag(e, &["canBeInstantiatedOnlyOncePerProcess"]),
        directional: flag(e, &["providesDirectionalDerivative", "providesDirectionalDerivatives"]),
        adjoint: flag(e, &["providesAdjointDerivatives"]),
        has_event_mode: flag(e, &["hasEventMode"]),
        fixed_internal_step: e
            .attribute("fixedInternalStepSize")
            .and_then(|s| s.trim().parse().ok()),
    }
}

/// FMI 3.0 variable element names.
pub const TYPES3: &[&str] = &[
    "Float32",
    "Float64",
    "Int8",
    "UInt8",
    "Int16",
    "UInt16",
    "Int32",
    "UInt32",
    "Int64",
    "UInt64",
    "Boolean",
    "String",
    "Binary",
    "Enumeration",
    "Clock",
];

/// The FMI 2.0 type child of a ScalarVariable, if exactly one.
pub fn type_child2<'a, 'i>(sv: roxmltree::Node<'a, 'i>) -> Option<roxmltree::Node<'a, 'i>> {
    let mut it = sv.children().filter(|c| {
        c.is_element()
            && ["Real", "Integer", "Boolean", "String", "Enumeration"]
                .contains(&c.tag_name().name())
    });
    let first = it.next()?;
    it.next().is_none().then_some(first)
}

/// Variability default: FMI 3.0 continuous for floats, discrete otherwise; FMI 2.0
/// continuous for Real, discrete otherwise.
#[must_use]
pub fn default_variability(ty: &str) -> &'static str {
    if ty.starts_with("Float") { "continuous" } else { "discrete" }
}

/// Reads the model leniently from a parsed document.
#[must_use]
pub fn read(doc: &roxmltree::Document<'_>) -> Model {
    let root = doc.root_element();
    let v3 = root.attribute("fmiVersion").is_some_and(|v| v.starts_with('3'));
    let mut m = Model {
        v3,
        token: root
            .attribute(if v3 { "instantiationToken" } else { "guid" })
            .unwrap_or("")
            .to_owned(),
        ..Model::default()
    };
    let num = |e: roxmltree::Node<'_, '_>, a: &str| {
        e.attribute(a).and_then(|s| s.trim().parse::<f64>().ok())
    };
    for e in root.children().filter(roxmltree::Node::is_element) {
        match e.tag_name().name() {
            "CoSimulation" => m.cs = Some(iface(e)),
            "ModelExchange" => m.me = Some(iface(e)),
            "ScheduledExecution" => m.se = Some(iface(e)),
            "DefaultExperiment" => {
                m.start = num(e, "startTime");
                m.stop = num(e, "stopTime");
                m.step = num(e, "stepSize");
            }
            "ModelVariables" => {
                for v in e.children().filter(roxmltree::Node::is_element) {
                    let (t, tyname) = if v3 {
                        (v, v.tag_name().name().to_owned())
                    } else {
                        let Some(t) = type_child2(v) else { continue };
                        let n = match t.tag_name().name() {
                            "Real" => "Float64",
                            "Integer" => "Int32",
                            n => n,
                        };
                        (t, n.to_owned())
                    };
                    if tyname == "Clock" {
                        m.clocks = true;
                    }
                    let Some(vr) =
                        v.attribute("valueReference").and_then(|s| s.trim().parse().ok())
                    else {
                        continue;
                    };
                    m.vars.push(Var {
                        name: v.attribute("name").unwrap_or("").to_owned(),
                        vr,
                        causality: v.attribute("causality").unwrap_or("local").to_owned(),
                        variability: v
                            .attribute("variability")
                            .unwrap_or(default_variability(&tyname))
                            .to_owned(),
                        start: t
                            .attribute("start")
                            .or_else(|| {
                                t.children()
                                    .find(|c| c.has_tag_name("Start"))
                                    .and_then(|c| c.attribute("value"))
                            })
                            .map(str::to_owned),
                        min: num(t, "min"),
                        max: num(t, "max"),
                        array: v.children().any(|c| c.has_tag_name("Dimension")),
                        ty: tyname,
                    });
                }
            }
            "ModelStructure" => {
                for c in e.children().filter(roxmltree::Node::is_element) {
                    match c.tag_name().name() {
                        "Derivatives" => {
                            m.n_states = c.children().filter(|u| u.has_tag_name("Unknown")).count()
                        }
                        "ContinuousStateDerivative" => m.n_states += 1,
                        "EventIndicator" => m.n_indicators += 1,
                        _ => {}
                    }
                }
            }
            _ => {}
        }
    }
    if !v3 {
        m.n_indicators = root
            .attribute("numberOfEventIndicators")
            .and_then(|s| s.trim().parse().ok())
            .unwrap_or(0);
    }
    m
}

/// Variables by value reference and type (for the probes).
#[must_use]
pub fn by_vr(m: &Model) -> BTreeMap<(String, u32), usize> {
    m.vars.iter().enumerate().map(|(i, v)| ((v.ty.clone(), v.vr), i)).collect()
}
