//! The settings error shared by every settings struct's `validate()`.

/// A settings value that cannot be used. `field` is the name of the struct field (as
/// written in code and, one to one, as the FMU parameter), `reason` says what is wrong.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("invalid setting `{field}` = {value}: {reason}")]
pub struct SettingsError {
    /// Field name, e.g. `thrust_min`.
    pub field: &'static str,
    /// The offending value, formatted.
    pub value: String,
    /// What is wrong and what is allowed.
    pub reason: String,
}

impl SettingsError {
    /// A new error for `field` holding `value`.
    pub fn new(
        field: &'static str,
        value: impl std::fmt::Display,
        reason: impl Into<String>,
    ) -> Self {
        Self { field, value: value.to_string(), reason: reason.into() }
    }
}

/// Checks that `value` is finite and strictly positive.
pub fn positive(field: &'static str, value: f64) -> Result<(), SettingsError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(SettingsError::new(field, value, "must be finite and > 0"))
    }
}

/// Checks that `value` is finite and ≥ 0.
pub fn non_negative(field: &'static str, value: f64) -> Result<(), SettingsError> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(SettingsError::new(field, value, "must be finite and >= 0"))
    }
}

/// Checks that `value` is finite and inside the closed interval [lo, hi].
pub fn in_range(field: &'static str, value: f64, lo: f64, hi: f64) -> Result<(), SettingsError> {
    if value.is_finite() && value >= lo && value <= hi {
        Ok(())
    } else {
        Err(SettingsError::new(field, value, format!("must be finite and in [{lo}, {hi}]")))
    }
}
