//! The crate's one error type.
//!
//! Every fallible function of the crate returns [`Result`]; the Python bindings
//! convert an [`Error`] once, at the boundary, into a `ValueError` subclass.

use thiserror::Error;

/// Everything that can go wrong in the controller core.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum Error {
    /// A parameter broke a rule at construction time.
    #[error("invalid parameter `{name}` = {value}: {rule}")]
    InvalidParameter {
        /// The parameter's name, as in the TOML file and the Python keywords.
        name: String,
        /// The offending value, formatted.
        value: String,
        /// The rule it broke.
        rule: String,
    },

    /// A vector had the wrong number of elements.
    #[error("`{name}` has length {got}, expected {expected}")]
    WrongLength {
        /// Which input.
        name: String,
        /// The required length.
        expected: usize,
        /// The length received.
        got: usize,
    },

    /// An input was NaN or infinite.
    #[error("`{name}` is not finite: element {index} = {value}")]
    NonFinite {
        /// Which input.
        name: String,
        /// First offending element.
        index: usize,
        /// Its value.
        value: f64,
    },

    /// A normalised tracking error left the prescribed band (eq. 14): the error
    /// transformation (eq. 17) is undefined there.
    #[error(
        "envelope exit at t = {t} s on joint {joint}: e = {e}, psi = {psi}, v = e/psi = {v} \
         outside (-{delta_l}, {delta_u})"
    )]
    EnvelopeExit {
        /// Joint number, 1-based.
        joint: usize,
        /// Time of the call.
        t: f64,
        /// Tracking error q - q_d.
        e: f64,
        /// Performance bound psi(t).
        psi: f64,
        /// Normalised error e / psi.
        v: f64,
        /// Lower band factor.
        delta_l: f64,
        /// Upper band factor.
        delta_u: f64,
    },

    /// A controller was called at a time not after its previous call.
    #[error("time must increase between calls: got t = {t} after t = {previous}")]
    TimeNotIncreasing {
        /// This call's time.
        t: f64,
        /// The previous call's time.
        previous: f64,
    },

    /// A point of a Cartesian path has no inverse kinematics solution.
    #[error("unreachable point at t = {t} s: ({x}, {y}, {z}): {reason}")]
    Unreachable {
        /// Time on the path.
        t: f64,
        /// Cartesian x.
        x: f64,
        /// Cartesian y.
        y: f64,
        /// Cartesian z.
        z: f64,
        /// Why.
        reason: String,
    },

    /// The Jacobian (or another matrix) is singular where it must be inverted.
    #[error("singular configuration at t = {t} s: {what} (|det| = {det:e})")]
    Singular {
        /// Time on the path.
        t: f64,
        /// What was singular.
        what: String,
        /// The determinant found.
        det: f64,
    },

    /// A flat state array did not fit the controller.
    #[error("state array has length {got}, expected {expected} for this controller")]
    StateLength {
        /// The length the controller needs.
        expected: usize,
        /// The length given.
        got: usize,
    },

    /// A TOML document could not be read.
    #[error("{source_name}: {message}")]
    Toml {
        /// File path, or `<string>`.
        source_name: String,
        /// The parser's message, with line and column.
        message: String,
    },

    /// A file could not be read or written.
    #[error("{path}: {message}")]
    Io {
        /// The file.
        path: String,
        /// What the OS said.
        message: String,
    },

    /// The model is not of the structure a function needs.
    #[error("model structure: {0}")]
    Structure(String),
}

/// The crate's result type.
pub type Result<T> = std::result::Result<T, Error>;

impl Error {
    /// Shorthand for [`Error::InvalidParameter`].
    pub fn invalid(name: &str, value: impl std::fmt::Display, rule: &str) -> Self {
        Error::InvalidParameter {
            name: name.to_string(),
            value: value.to_string(),
            rule: rule.to_string(),
        }
    }
}

/// Checks that a slice has length `n`.
pub fn check_len(name: &str, v: &[f64], n: usize) -> Result<()> {
    if v.len() != n {
        return Err(Error::WrongLength {
            name: name.to_string(),
            expected: n,
            got: v.len(),
        });
    }
    Ok(())
}

/// Checks that every element is finite.
pub fn check_finite(name: &str, v: &[f64]) -> Result<()> {
    match v.iter().position(|x| !x.is_finite()) {
        Some(index) => Err(Error::NonFinite {
            name: name.to_string(),
            index,
            value: v[index],
        }),
        None => Ok(()),
    }
}

/// Checks length and finiteness together.
pub fn check_vector(name: &str, v: &[f64], n: usize) -> Result<()> {
    check_len(name, v, n)?;
    check_finite(name, v)
}

/// Validation helpers for scalar parameters; each names the parameter.
pub mod rule {
    use super::{Error, Result};

    /// `x` must be finite and > 0.
    pub fn positive(name: &str, x: f64) -> Result<()> {
        if !x.is_finite() {
            return Err(Error::invalid(name, x, "must be finite"));
        }
        if x <= 0.0 {
            return Err(Error::invalid(name, x, "must be > 0"));
        }
        Ok(())
    }

    /// `x` must be finite and >= 0.
    pub fn non_negative(name: &str, x: f64) -> Result<()> {
        if !x.is_finite() {
            return Err(Error::invalid(name, x, "must be finite"));
        }
        if x < 0.0 {
            return Err(Error::invalid(name, x, "must be >= 0"));
        }
        Ok(())
    }

    /// `x` must be finite.
    pub fn finite(name: &str, x: f64) -> Result<()> {
        if !x.is_finite() {
            return Err(Error::invalid(name, x, "must be finite"));
        }
        Ok(())
    }

    /// `x` must lie strictly inside (lo, hi).
    pub fn open_interval(name: &str, x: f64, lo: f64, hi: f64) -> Result<()> {
        if !x.is_finite() || x <= lo || x >= hi {
            return Err(Error::invalid(
                name,
                x,
                &format!("must lie strictly inside ({lo}, {hi})"),
            ));
        }
        Ok(())
    }
}
