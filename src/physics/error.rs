//! Errors of the physics library.

use thiserror::Error;

/// A value outside what the model accepts, named as the user knows it: "`field`: `value` is
/// out of range; accepted `accepted`", or, for two values that cannot be given together
/// ([`InputError::conflict`], `value` empty), "`field`: `accepted`".
#[derive(Clone, Debug, PartialEq)]
pub struct InputError {
    /// The field or flag, as the user wrote it (`speed_kmh`, `surface.mu`, …).
    pub field: String,
    /// The rejected value, as text.
    pub value: String,
    /// The accepted range or values, with the unit.
    pub accepted: String,
}

impl std::fmt::Display for InputError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.value.is_empty() {
            write!(f, "{}: {}", self.field, self.accepted)
        } else {
            write!(
                f,
                "{}: {} is out of range; accepted {}",
                self.field, self.value, self.accepted
            )
        }
    }
}

impl std::error::Error for InputError {}

impl InputError {
    /// `field` given together with `other`, which says the same thing another way (a raw
    /// velocity and a speed): one of them must go.
    pub fn conflict(field: impl Into<String>, other: &str) -> Self {
        Self {
            field: field.into(),
            value: String::new(),
            accepted: format!("not together with {other}; give one of the two"),
        }
    }

    /// An error for `field` with the rejected `value` and the `accepted` range.
    pub fn new(
        field: impl Into<String>,
        value: impl ToString,
        accepted: impl Into<String>,
    ) -> Self {
        Self {
            field: field.into(),
            value: value.to_string(),
            accepted: accepted.into(),
        }
    }
}

/// Checks that `value` is finite and within `[min, max]`, naming `field` and `unit` otherwise.
pub fn check_range(
    field: &str,
    value: f64,
    min: f64,
    max: f64,
    unit: &str,
) -> Result<(), InputError> {
    if value.is_finite() && value >= min && value <= max {
        Ok(())
    } else {
        let unit = if unit.is_empty() {
            String::new()
        } else {
            format!(" {unit}")
        };
        Err(InputError::new(
            field,
            value,
            format!("{min} to {max}{unit}"),
        ))
    }
}

/// Why a simulation could not run.
#[derive(Clone, Debug, Error, PartialEq)]
pub enum SimError {
    /// An input outside the model's range.
    #[error(transparent)]
    Input(#[from] InputError),
    /// The seed bounce took the square root of a negative number (the original program
    /// crashed here; PHYSICS.md §4, branch 4).
    #[error("the seed bounce model has no answer for this impact (square root of a negative number at t = {t_s} s)")]
    SeedNanRoot {
        /// Time of the impact (s).
        t_s: f64,
    },
}
