//! SSP 1.0 (System Structure and Parameterization, Modelica Association) for the master: a
//! resolved [`Scenario`](uavtrack_master::Scenario) written as a `.ssp` archive ([`export`]), and a `.ssp` written by any
//! tool read back into a scenario the master runs ([`open`]).
//!
//! # What is written
//!
//! A zip archive (entries in a fixed order, every timestamp 1980-01-01 00:00, so the same
//! scenario gives the same bytes): `SystemStructure.ssd`, then each distinct FMU archive
//! once under `resources/` (its file name kept). The `.ssd`:
//!
//! - `<ssd:System>` named after the scenario, one `<ssd:Component>` per instance in the
//!   scenario's order (`source="resources/<file>.fmu"`), each with one `<ssd:Connector>` per
//!   parameter, input and output of its FMU (kind, `ssc:Real`/`Integer`/`Boolean`/`String`,
//!   the FMU's unit on reals) and one inline `<ssd:ParameterBinding>` whose
//!   `<ssv:ParameterSet>` (named after the scenario) holds every parameter the master would set
//!   — the scenario's, the derived seeds and the scaled parameters
//!   ([`uavtrack_master::resolved_parameters`]) — and every constant input;
//! - one `<ssd:Connection>` per connected variable pair (`[*]` expanded);
//! - `<ssd:Units>`: every unit a connector uses, with the base-unit exponents, factor and
//!   offset of the FMU's `<UnitDefinitions>`;
//! - `<ssd:DefaultExperiment startTime="0" stopTime="duration_s">` with the annotation
//!   [`MASTER_ANNOTATION`] (`<uavtrack:Master step_s seed kind stepping/>`): SSP 1.0 has no
//!   step size, seed or stepping order; other tools ignore it. An instance whose step is not
//!   the macro step carries `<uavtrack:Component step_s/>` in its own annotations.
//!
//! # What is read
//!
//! Exactly the subset above, from any tool: components of type
//! `application/x-fmu-sharedlibrary` whose `source` is a relative path inside the archive,
//! connectors, parameter bindings inline or from an `.ssv` file in the archive (optionally
//! with a `prefix`), connections between two components, units (identical units on both
//! ends of a connection and on a parameter value), the default experiment and the
//! `uavtrack` annotations (other annotations are tool data that SSP lets a reader ignore;
//! geometry is presentation). Everything else that would change the run — nested systems,
//! signal dictionaries, system connectors, parameter mappings, connection transformations,
//! unit conversions, enumeration and binary types, `inout` connectors, Model Exchange
//! components, a start time other than 0, SSP versions other than 1.0 — is an
//! [`SspError::Unsupported`] naming the element and its line, never skipped. Unlike SSP's
//! default, a binding of a name the FMU does not have is an error too.
//!
//! The archive is read bounded ([`limits`]): a regular file only, the entry count, the
//! `.ssd`/`.ssv` sizes and the bytes extracted are checked against the sizes the entries
//! declare before anything is inflated, and counted while inflating (a zip bomb stops at the
//! limit); entries with paths leaving the archive (absolute, `..`) are refused.

mod read;
mod write;
mod xml;

pub use read::{ReadOptions, SspSystem, open};
pub use write::export;

/// The system description's name inside the archive (SSP 1.0).
pub const SSD_NAME: &str = "SystemStructure.ssd";
/// Media type of an `.ssd` (SSP 1.0), used for the log attachment.
pub const SSD_MEDIA_TYPE: &str = "application/x-ssp-definition";
/// The annotation type of the master's settings in `<ssd:DefaultExperiment>` and of an
/// instance's step in `<ssd:Component>`.
pub const MASTER_ANNOTATION: &str = "org.uavtrack.master";
/// The namespace of the elements inside [`MASTER_ANNOTATION`] annotations.
pub const UAVTRACK_NS: &str = "urn:uavtrack:ssp:1";
/// SSP 1.0 namespaces.
pub const NS_SSD: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
/// SSP 1.0 common namespace.
pub const NS_SSC: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
/// SSP 1.0 parameter values namespace.
pub const NS_SSV: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";

/// Limits of reading a `.ssp` archive.
pub mod limits {
    /// Most entries in an archive.
    pub const ENTRIES: usize = 10_000;
    /// Largest `SystemStructure.ssd` or `.ssv` file, bytes (16 MiB).
    pub const XML_BYTES: u64 = 16 << 20;
    /// Most bytes extracted (the FMUs) from one archive, all together (1 GiB).
    pub const EXTRACTED_BYTES: u64 = 1 << 30;
}

/// What can go wrong writing or reading an SSP.
#[derive(Debug, thiserror::Error)]
pub enum SspError {
    /// The archive cannot be read or is refused (not a file, not a zip, limits, paths).
    #[error("{path}: {reason}")]
    Archive {
        /// The `.ssp` file.
        path: String,
        /// Why.
        reason: String,
    },
    /// A malformed system description: bad XML, a missing attribute, an unknown component
    /// or connector, a type mismatch, a missing FMU.
    #[error("{file}: {at}: {reason}")]
    Invalid {
        /// `SYS.ssp: SystemStructure.ssd` (or the `.ssv`).
        file: String,
        /// The element and line, e.g. `<Connection> (line 12)`.
        at: String,
        /// Why.
        reason: String,
    },
    /// Something valid in SSP 1.0 that this master does not do.
    #[error("{file}: {at}: {what} is not supported by the uavtrack master")]
    Unsupported {
        /// As in [`SspError::Invalid`].
        file: String,
        /// The element and line.
        at: String,
        /// What.
        what: String,
    },
    /// Writing: the scenario cannot be expressed (or an FMU cannot be found or read).
    #[error("{0}")]
    Export(String),
    /// The master refused something (an FMU that does not load, a bad scenario).
    #[error(transparent)]
    Master(#[from] uavtrack_master::MasterError),
    /// Writing the archive.
    #[error("writing {path}: {reason}")]
    Write {
        /// The output.
        path: String,
        /// Why.
        reason: String,
    },
}
