//! Drift check of `uavtrack-fmi-abi` (the project's own FMI 3.0 / 2.0.4 C declarations)
//! against the official headers, through `fmi-sys` (bindgen on the headers it vendors; a
//! test-only dependency, so libclang is needed to run this test, never to build an FMU or
//! the master).
//!
//! - **Same types, at compile time.** For every platform type, callback type and function
//!   type `X`, `same::<ours::X, fmi_sys::X>()` only compiles when the two are one Rust type
//!   (a type alias is transparent: `Option<unsafe extern "C" fn(f64) -> u32>` written
//!   twice is the same type). A changed parameter, return type or pointer constness makes
//!   this file fail to build. The two structs are nominal types, so each field is checked
//!   the same way, with its offset, and the size and alignment of the struct; the two
//!   function types that take a struct pointer are checked through one generic signature
//!   instantiated with each crate's struct.
//! - **Same values.** Every enumerator and `#define` constant has the same value.
//! - **Nothing left out.** The headers themselves are read (from the `fmi-sys` source, found
//!   with `cargo metadata`): every name they declare by `typedef`, every enumerator, every
//!   struct field and every literal `#define` must be one this file checks.

#![allow(non_camel_case_types)]

use std::collections::BTreeSet;
use std::mem::{align_of, offset_of, size_of};
use std::path::PathBuf;

use fmi_sys::{fmi2 as s2, fmi3 as s3};
use uavtrack_fmi_abi::{fmi2 as o2, fmi3 as o3};

/// Implemented for `(T, T)` only: `A: Same<B>` holds exactly when `A` and `B` are one type.
#[diagnostic::on_unimplemented(
    message = "uavtrack-fmi-abi drifted from the official FMI headers: `{Self}` is not `{T}`",
    label = "this declaration of uavtrack-fmi-abi differs from fmi-sys's"
)]
trait Same<T> {}
impl<T> Same<T> for T {}

/// Compiles only when `A` and `B` are the same type.
const fn same<A: Same<B>, B>() {}

/// Compiles only when the two fields have the same type.
fn same_field<A, B, F: Same<G>, G>(_: impl Fn(&A) -> &F, _: impl Fn(&B) -> &G) {}

/// For each name: a compile-time type equality of `$o::name` and `$s::name`; returns the
/// names (for the completeness check).
macro_rules! same_types {
    ($o:ident, $s:ident; $($name:ident),* $(,)?) => {{
        // An identity function from ours to theirs: compiles only when the two are one
        // type (no coercion applies inside `Option`), and a mismatch error shows both.
        $( #[allow(non_upper_case_globals, dead_code)]
        const $name: fn($o::$name) -> $s::$name = |ours| ours; )*
        vec![$(stringify!($name)),*]
    }};
}

fn fmi3_types() -> Vec<&'static str> {
    same_types!(o3, s3;
        // fmi3PlatformTypes.h
        fmi3Instance, fmi3InstanceEnvironment, fmi3FMUState, fmi3ValueReference,
        fmi3Float32, fmi3Float64, fmi3Int8, fmi3UInt8, fmi3Int16, fmi3UInt16, fmi3Int32,
        fmi3UInt32, fmi3Int64, fmi3UInt64, fmi3Boolean, fmi3Char, fmi3String, fmi3Byte,
        fmi3Binary, fmi3Clock,
        // enumerations
        fmi3Status, fmi3DependencyKind, fmi3IntervalQualifier,
        // callbacks
        fmi3LogMessageCallback, fmi3ClockUpdateCallback, fmi3IntermediateUpdateCallback,
        fmi3LockPreemptionCallback, fmi3UnlockPreemptionCallback,
        // common functions
        fmi3GetVersionTYPE, fmi3SetDebugLoggingTYPE, fmi3InstantiateModelExchangeTYPE,
        fmi3InstantiateCoSimulationTYPE, fmi3InstantiateScheduledExecutionTYPE,
        fmi3FreeInstanceTYPE, fmi3EnterInitializationModeTYPE, fmi3ExitInitializationModeTYPE,
        fmi3EnterEventModeTYPE, fmi3TerminateTYPE, fmi3ResetTYPE,
        // getters and setters
        fmi3GetFloat32TYPE, fmi3GetFloat64TYPE, fmi3GetInt8TYPE, fmi3GetUInt8TYPE,
        fmi3GetInt16TYPE, fmi3GetUInt16TYPE, fmi3GetInt32TYPE, fmi3GetUInt32TYPE,
        fmi3GetInt64TYPE, fmi3GetUInt64TYPE, fmi3GetBooleanTYPE, fmi3GetStringTYPE,
        fmi3GetBinaryTYPE, fmi3GetClockTYPE,
        fmi3SetFloat32TYPE, fmi3SetFloat64TYPE, fmi3SetInt8TYPE, fmi3SetUInt8TYPE,
        fmi3SetInt16TYPE, fmi3SetUInt16TYPE, fmi3SetInt32TYPE, fmi3SetUInt32TYPE,
        fmi3SetInt64TYPE, fmi3SetUInt64TYPE, fmi3SetBooleanTYPE, fmi3SetStringTYPE,
        fmi3SetBinaryTYPE, fmi3SetClockTYPE,
        // dependencies, FMU state, derivatives
        fmi3GetNumberOfVariableDependenciesTYPE, fmi3GetVariableDependenciesTYPE,
        fmi3GetFMUStateTYPE, fmi3SetFMUStateTYPE, fmi3FreeFMUStateTYPE,
        fmi3SerializedFMUStateSizeTYPE, fmi3SerializeFMUStateTYPE, fmi3DeserializeFMUStateTYPE,
        fmi3GetDirectionalDerivativeTYPE, fmi3GetAdjointDerivativeTYPE,
        // configuration mode, clocks
        fmi3EnterConfigurationModeTYPE, fmi3ExitConfigurationModeTYPE,
        fmi3GetIntervalDecimalTYPE, fmi3GetIntervalFractionTYPE, fmi3GetShiftDecimalTYPE,
        fmi3GetShiftFractionTYPE, fmi3SetIntervalDecimalTYPE, fmi3SetIntervalFractionTYPE,
        fmi3SetShiftDecimalTYPE, fmi3SetShiftFractionTYPE, fmi3EvaluateDiscreteStatesTYPE,
        fmi3UpdateDiscreteStatesTYPE,
        // Model Exchange
        fmi3EnterContinuousTimeModeTYPE, fmi3CompletedIntegratorStepTYPE, fmi3SetTimeTYPE,
        fmi3SetContinuousStatesTYPE, fmi3GetContinuousStateDerivativesTYPE,
        fmi3GetEventIndicatorsTYPE, fmi3GetContinuousStatesTYPE,
        fmi3GetNominalsOfContinuousStatesTYPE, fmi3GetNumberOfEventIndicatorsTYPE,
        fmi3GetNumberOfContinuousStatesTYPE,
        // Co-Simulation, Scheduled Execution
        fmi3EnterStepModeTYPE, fmi3GetOutputDerivativesTYPE, fmi3DoStepTYPE,
        fmi3ActivateModelPartitionTYPE,
    )
}

fn fmi2_types() -> Vec<&'static str> {
    let mut v = same_types!(o2, s2;
        // fmi2TypesPlatform.h
        fmi2Component, fmi2ComponentEnvironment, fmi2FMUstate, fmi2ValueReference, fmi2Real,
        fmi2Integer, fmi2Boolean, fmi2Char, fmi2String, fmi2Byte,
        // enumerations
        fmi2Status, fmi2Type, fmi2StatusKind,
        // callbacks
        fmi2CallbackLogger, fmi2CallbackAllocateMemory, fmi2CallbackFreeMemory,
        fmi2StepFinished,
        // common functions (fmi2InstantiateTYPE below)
        fmi2GetTypesPlatformTYPE, fmi2GetVersionTYPE, fmi2SetDebugLoggingTYPE,
        fmi2FreeInstanceTYPE, fmi2SetupExperimentTYPE, fmi2EnterInitializationModeTYPE,
        fmi2ExitInitializationModeTYPE, fmi2TerminateTYPE, fmi2ResetTYPE,
        fmi2GetRealTYPE, fmi2GetIntegerTYPE, fmi2GetBooleanTYPE, fmi2GetStringTYPE,
        fmi2SetRealTYPE, fmi2SetIntegerTYPE, fmi2SetBooleanTYPE, fmi2SetStringTYPE,
        fmi2GetFMUstateTYPE, fmi2SetFMUstateTYPE, fmi2FreeFMUstateTYPE,
        fmi2SerializedFMUstateSizeTYPE, fmi2SerializeFMUstateTYPE, fmi2DeSerializeFMUstateTYPE,
        fmi2GetDirectionalDerivativeTYPE,
        // Model Exchange (fmi2NewDiscreteStatesTYPE below)
        fmi2EnterEventModeTYPE, fmi2EnterContinuousTimeModeTYPE,
        fmi2CompletedIntegratorStepTYPE, fmi2SetTimeTYPE, fmi2SetContinuousStatesTYPE,
        fmi2GetDerivativesTYPE, fmi2GetEventIndicatorsTYPE, fmi2GetContinuousStatesTYPE,
        fmi2GetNominalsOfContinuousStatesTYPE,
        // Co-Simulation
        fmi2SetRealInputDerivativesTYPE, fmi2GetRealOutputDerivativesTYPE, fmi2DoStepTYPE,
        fmi2CancelStepTYPE, fmi2GetStatusTYPE, fmi2GetRealStatusTYPE, fmi2GetIntegerStatusTYPE,
        fmi2GetBooleanStatusTYPE, fmi2GetStringStatusTYPE,
    );

    // The two function types with a struct pointer: one signature, generic in the struct,
    // must give each crate's type when instantiated with that crate's struct.
    type Instantiate<F> = Option<
        unsafe extern "C" fn(
            s2::fmi2String,
            s2::fmi2Type,
            s2::fmi2String,
            s2::fmi2String,
            *const F,
            s2::fmi2Boolean,
            s2::fmi2Boolean,
        ) -> s2::fmi2Component,
    >;
    const _: () = same::<o2::fmi2InstantiateTYPE, Instantiate<o2::fmi2CallbackFunctions>>();
    const _: () = same::<s2::fmi2InstantiateTYPE, Instantiate<s2::fmi2CallbackFunctions>>();
    type NewDiscreteStates<E> =
        Option<unsafe extern "C" fn(s2::fmi2Component, *mut E) -> s2::fmi2Status>;
    const _: () = same::<o2::fmi2NewDiscreteStatesTYPE, NewDiscreteStates<o2::fmi2EventInfo>>();
    const _: () = same::<s2::fmi2NewDiscreteStatesTYPE, NewDiscreteStates<s2::fmi2EventInfo>>();
    v.extend(["fmi2InstantiateTYPE", "fmi2NewDiscreteStatesTYPE"]);
    v
}

/// Size, alignment, and each field's type and offset of a struct of both crates; returns
/// `(struct, fields)`.
macro_rules! same_struct {
    ($name:ident; $($field:ident),* $(,)?) => {{
        assert_eq!(size_of::<o2::$name>(), size_of::<s2::$name>(), "size of {}", stringify!($name));
        assert_eq!(align_of::<o2::$name>(), align_of::<s2::$name>(), "align of {}", stringify!($name));
        $(
            same_field(|x: &o2::$name| &x.$field, |x: &s2::$name| &x.$field);
            assert_eq!(
                offset_of!(o2::$name, $field),
                offset_of!(s2::$name, $field),
                "offset of {}.{}", stringify!($name), stringify!($field)
            );
        )*
        (stringify!($name), vec![$(stringify!($field)),*])
    }};
}

fn fmi2_structs() -> Vec<(&'static str, Vec<&'static str>)> {
    vec![
        same_struct!(fmi2CallbackFunctions;
            logger, allocateMemory, freeMemory, stepFinished, componentEnvironment),
        same_struct!(fmi2EventInfo;
            newDiscreteStatesNeeded, terminateSimulation, nominalsOfContinuousStatesChanged,
            valuesOfContinuousStatesChanged, nextEventTimeDefined, nextEventTime),
    ]
}

/// `(our name, our value, fmi-sys value)`; the enumerator's type is checked too (ours must
/// have the enum's type). bindgen names an enumerator `<enum>_<enumerator>`.
macro_rules! same_values {
    ($o:ident, $s:ident, $enum:ident; $($c:ident => $sys:ident),* $(,)?) => {{
        $( let _: $s::$enum = $o::$c; )*
        vec![$((stringify!($c), u64::from($o::$c), u64::from($s::$sys))),*]
    }};
}

fn enumerators() -> Vec<(&'static str, u64, u64)> {
    let mut v = same_values!(o3, s3, fmi3Status;
        fmi3OK => fmi3Status_fmi3OK, fmi3Warning => fmi3Status_fmi3Warning,
        fmi3Discard => fmi3Status_fmi3Discard, fmi3Error => fmi3Status_fmi3Error,
        fmi3Fatal => fmi3Status_fmi3Fatal);
    v.extend(same_values!(o3, s3, fmi3DependencyKind;
        fmi3Independent => fmi3DependencyKind_fmi3Independent,
        fmi3Constant => fmi3DependencyKind_fmi3Constant,
        fmi3Fixed => fmi3DependencyKind_fmi3Fixed,
        fmi3Tunable => fmi3DependencyKind_fmi3Tunable,
        fmi3Discrete => fmi3DependencyKind_fmi3Discrete,
        fmi3Dependent => fmi3DependencyKind_fmi3Dependent));
    v.extend(same_values!(o3, s3, fmi3IntervalQualifier;
        fmi3IntervalNotYetKnown => fmi3IntervalQualifier_fmi3IntervalNotYetKnown,
        fmi3IntervalUnchanged => fmi3IntervalQualifier_fmi3IntervalUnchanged,
        fmi3IntervalChanged => fmi3IntervalQualifier_fmi3IntervalChanged));
    v.extend(same_values!(o2, s2, fmi2Status;
        fmi2OK => fmi2Status_fmi2OK, fmi2Warning => fmi2Status_fmi2Warning,
        fmi2Discard => fmi2Status_fmi2Discard, fmi2Error => fmi2Status_fmi2Error,
        fmi2Fatal => fmi2Status_fmi2Fatal, fmi2Pending => fmi2Status_fmi2Pending));
    v.extend(same_values!(o2, s2, fmi2Type;
        fmi2ModelExchange => fmi2Type_fmi2ModelExchange,
        fmi2CoSimulation => fmi2Type_fmi2CoSimulation));
    v.extend(same_values!(o2, s2, fmi2StatusKind;
        fmi2DoStepStatus => fmi2StatusKind_fmi2DoStepStatus,
        fmi2PendingStatus => fmi2StatusKind_fmi2PendingStatus,
        fmi2LastSuccessfulTime => fmi2StatusKind_fmi2LastSuccessfulTime,
        fmi2Terminated => fmi2StatusKind_fmi2Terminated));
    v
}

/// The `#define` constants: `(name, ours, theirs)` as text (bindgen gives a macro
/// `true` as `u32` 1 and a string as its bytes with the NUL).
fn defines() -> Vec<(&'static str, String, String)> {
    let b = |x: bool| u32::from(x).to_string();
    let s = |x: &[u8]| String::from_utf8_lossy(x).into_owned();
    vec![
        ("fmi3True", b(o3::fmi3True), s3::fmi3True.to_string()),
        ("fmi3False", b(o3::fmi3False), s3::fmi3False.to_string()),
        ("fmi3ClockActive", b(o3::fmi3ClockActive), s3::fmi3ClockActive.to_string()),
        ("fmi3ClockInactive", b(o3::fmi3ClockInactive), s3::fmi3ClockInactive.to_string()),
        ("fmi3Version", s(o3::fmi3Version.to_bytes_with_nul()), s(s3::fmi3Version)),
        ("fmi2True", o2::fmi2True.to_string(), s2::fmi2True.to_string()),
        ("fmi2False", o2::fmi2False.to_string(), s2::fmi2False.to_string()),
        ("fmi2Version", s(o2::fmi2Version.to_bytes_with_nul()), s(s2::fmi2Version)),
        (
            "fmi2TypesPlatform",
            s(o2::fmi2TypesPlatform.to_bytes_with_nul()),
            s(s2::fmi2TypesPlatform),
        ),
    ]
}

#[test]
fn every_constant_has_the_value_of_the_headers() {
    for (name, ours, theirs) in enumerators() {
        assert_eq!(ours, theirs, "{name}");
    }
    for (name, ours, theirs) in defines() {
        assert_eq!(ours, theirs, "{name}");
    }
}

#[test]
fn structs_have_the_layout_of_the_headers() {
    assert_eq!(fmi2_structs().len(), 2);
    // The sizes on the supported 64-bit platforms (pointers of 8 bytes, int of 4).
    assert_eq!(size_of::<o2::fmi2CallbackFunctions>(), 5 * 8);
    assert_eq!(size_of::<o2::fmi2EventInfo>(), 5 * 4 + 4 + 8);
}

// ------------------------------------------------------------------ the headers themselves

/// The directory of the fmi-sys source (with the vendored official headers).
fn fmi_sys_dir() -> PathBuf {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_owned());
    // Filtered to the host: without it cargo metadata wants the sources of every
    // platform's dependencies (e.g. Android's), which a fresh machine's offline registry
    // cache does not hold.
    let host = host_triple();
    let out = std::process::Command::new(&cargo)
        .args(["metadata", "--format-version", "1", "--offline", "--filter-platform", &host])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap_or_else(|e| panic!("running `{cargo} metadata`: {e}"));
    assert!(out.status.success(), "cargo metadata: {}", String::from_utf8_lossy(&out.stderr));
    let meta: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let package = meta["packages"]
        .as_array()
        .unwrap()
        .iter()
        .find(|p| p["name"] == "fmi-sys")
        .expect("fmi-sys in cargo metadata");
    PathBuf::from(package["manifest_path"].as_str().unwrap()).parent().unwrap().to_owned()
}

/// The host's target triple, from `rustc -vV`.
fn host_triple() -> String {
    let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".to_owned());
    let out = std::process::Command::new(&rustc)
        .arg("-vV")
        .output()
        .unwrap_or_else(|e| panic!("running `{rustc} -vV`: {e}"));
    let text = String::from_utf8_lossy(&out.stdout).into_owned();
    text.lines()
        .find_map(|l| l.strip_prefix("host: "))
        .unwrap_or_else(|| panic!("no `host:` line in `{rustc} -vV`: {text}"))
        .to_owned()
}

/// What a set of headers declares.
#[derive(Default, Debug)]
struct Declared {
    /// Names introduced by `typedef` (types, enums, structs, callbacks, function types).
    typedefs: BTreeSet<String>,
    /// Enumerators of every `typedef enum`.
    enumerators: BTreeSet<String>,
    /// `struct.field` of every `typedef struct`.
    fields: BTreeSet<String>,
    /// `#define NAME literal` (a number, a string, `true` or `false`).
    defines: BTreeSet<String>,
}

fn strip_comments(c: &str) -> String {
    let mut out = String::with_capacity(c.len());
    let mut rest = c;
    loop {
        let block = rest.find("/*");
        let line = rest.find("//");
        match (block, line) {
            (Some(b), l) if l.is_none_or(|l| b < l) => {
                out.push_str(&rest[..b]);
                let end = rest[b + 2..].find("*/").expect("unterminated comment");
                rest = &rest[b + 2 + end + 2..];
            }
            (_, Some(l)) => {
                out.push_str(&rest[..l]);
                rest = rest[l..].find('\n').map_or("", |n| &rest[l + n..]);
            }
            (None, None) => {
                out.push_str(rest);
                return out;
            }
            (Some(_), None) => unreachable!(),
        }
    }
}

fn idents(s: &str) -> Vec<&str> {
    s.split(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
        .filter(|w| w.chars().next().is_some_and(|c| c.is_ascii_alphabetic() || c == '_'))
        .collect()
}

fn parse_header(text: &str, d: &mut Declared) {
    let text = strip_comments(text);
    for line in text.lines() {
        let w: Vec<&str> = line.split_whitespace().collect();
        if let ["#define", name, value, ..] = w[..] {
            let literal = value.starts_with('"')
                || value.starts_with(|c: char| c.is_ascii_digit())
                || value == "true"
                || value == "false";
            if literal {
                d.defines.insert(name.to_owned());
            }
        }
    }
    let code: String =
        text.lines().filter(|l| !l.trim_start().starts_with('#')).collect::<Vec<_>>().join("\n");
    let mut rest = code.as_str();
    while let Some(i) = rest.find("typedef") {
        rest = &rest[i + "typedef".len()..];
        let head = rest.trim_start();
        if head.starts_with("enum") || head.starts_with("struct") {
            let open = rest.find('{').unwrap();
            let close = rest.find('}').unwrap();
            let end = close + rest[close..].find(';').unwrap();
            let name = idents(&rest[close + 1..end]).last().unwrap().to_string();
            let body = &rest[open + 1..close];
            if head.starts_with("enum") {
                for e in body.split(',') {
                    if let Some(e) = idents(e).first() {
                        d.enumerators.insert((*e).to_owned());
                    }
                }
            } else {
                for f in body.split(';') {
                    if let Some(f) = idents(f).last() {
                        d.fields.insert(format!("{name}.{f}"));
                    }
                }
            }
            d.typedefs.insert(name);
            rest = &rest[end..];
        } else {
            let end = rest.find(';').unwrap();
            let decl = &rest[..end];
            let name = if let Some(p) = decl.find("(*") {
                // a callback pointer: typedef R (*name)(...)
                idents(&decl[p..]).first().unwrap().to_string()
            } else if let Some(p) = decl.find('(') {
                // a function type: typedef R name(...)
                idents(&decl[..p]).last().unwrap().to_string()
            } else {
                // a plain alias: typedef T name
                idents(decl).last().unwrap().to_string()
            };
            d.typedefs.insert(name);
            rest = &rest[end..];
        }
    }
}

fn declared() -> Declared {
    let dir = fmi_sys_dir();
    let mut d = Declared::default();
    for h in [
        "fmi-standard3/headers/fmi3PlatformTypes.h",
        "fmi-standard3/headers/fmi3FunctionTypes.h",
        "fmi-standard3/headers/fmi3Functions.h",
        "fmi-standard2/headers/fmi2TypesPlatform.h",
        "fmi-standard2/headers/fmi2FunctionTypes.h",
        "fmi-standard2/headers/fmi2Functions.h",
    ] {
        let path = dir.join(h);
        let text =
            std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        parse_header(&text, &mut d);
    }
    d
}

fn set<'a>(v: impl IntoIterator<Item = &'a str>) -> BTreeSet<String> {
    v.into_iter().map(str::to_owned).collect()
}

#[test]
fn everything_the_headers_declare_is_checked() {
    let d = declared();
    // Sanity of the parser: a few known declarations.
    for x in ["fmi3DoStepTYPE", "fmi3Float64", "fmi3LogMessageCallback", "fmi2CallbackFunctions"] {
        assert!(d.typedefs.contains(x), "the header parser missed {x}: {:?}", d.typedefs);
    }
    assert!(d.enumerators.contains("fmi3OK") && d.enumerators.contains("fmi2Terminated"));
    assert!(d.fields.contains("fmi2EventInfo.nextEventTime"));
    assert!(d.defines.contains("fmi3Version") && d.defines.contains("fmi2TypesPlatform"));

    let mut types = set(fmi3_types());
    types.extend(set(fmi2_types()));
    let structs = fmi2_structs();
    types.extend(structs.iter().map(|(s, _)| (*s).to_owned()));
    let fields: BTreeSet<String> =
        structs.iter().flat_map(|(s, fs)| fs.iter().map(move |f| format!("{s}.{f}"))).collect();
    let enumerators = set(enumerators().into_iter().map(|(n, _, _)| n));
    let defines = set(defines().into_iter().map(|(n, _, _)| n));

    let diff = |what: &str, headers: &BTreeSet<String>, checked: &BTreeSet<String>| {
        let missing: Vec<_> = headers.difference(checked).collect();
        let extra: Vec<_> = checked.difference(headers).collect();
        assert!(
            missing.is_empty() && extra.is_empty(),
            "{what}: declared by the headers but not checked here (add them to \
             uavtrack-fmi-abi and to this test): {missing:?}; checked here but not in the \
             headers: {extra:?}"
        );
    };
    diff("typedefs", &d.typedefs, &types);
    diff("enumerators", &d.enumerators, &enumerators);
    diff("struct fields", &d.fields, &fields);
    diff("#define constants", &d.defines, &defines);
    assert_eq!(d.typedefs.iter().filter(|t| t.ends_with("TYPE")).count(), 75 + 44);
}
