//! The error type of every fallible operation in the core.

use thiserror::Error;

/// Everything that can go wrong in the core. Each variant names the offending
/// input (vertex index, edge pair, contact index, argument name) so that a user
/// can find and fix it.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum Error {
    /// The vertex list does not describe a valid simple polygon.
    #[error("invalid polygon: {0}")]
    InvalidPolygon(String),
    /// A contact point cannot be placed on the polygon.
    #[error("invalid contact: {0}")]
    InvalidContact(String),
    /// The computation was cancelled through its cancellation flag.
    #[error("cancelled")]
    Cancelled,
    /// An image cannot be read or decoded, or holds no object to outline.
    #[error("invalid image: {0}")]
    InvalidImage(String),
    /// A numeric or named argument is out of its admissible range.
    #[error("invalid argument `{name}`: {message}")]
    InvalidArgument {
        /// The argument's name as the caller spells it.
        name: &'static str,
        /// What is wrong and what was expected.
        message: String,
    },
}

/// Shorthand for `Result<T, fcgrasp::Error>`.
pub type Result<T> = std::result::Result<T, Error>;

impl Error {
    /// Builds an [`Error::InvalidArgument`].
    ///
    /// # Example
    /// ```
    /// let err = fcgrasp::Error::argument("mu", "must be >= 0, got -1");
    /// assert_eq!(err.to_string(), "invalid argument `mu`: must be >= 0, got -1");
    /// ```
    pub fn argument(name: &'static str, message: impl Into<String>) -> Self {
        Error::InvalidArgument {
            name,
            message: message.into(),
        }
    }
}

/// Checks that a friction coefficient is finite and non-negative.
///
/// # Errors
/// [`Error::InvalidArgument`] naming `mu` when it is negative, NaN or infinite.
///
/// # Example
/// ```
/// assert!(fcgrasp::error::check_mu(0.3).is_ok());
/// assert!(fcgrasp::error::check_mu(-0.1).is_err());
/// ```
pub fn check_mu(mu: f64) -> Result<()> {
    if mu.is_finite() && mu >= 0.0 {
        Ok(())
    } else {
        Err(Error::argument(
            "mu",
            format!("the friction coefficient must be a finite number >= 0, got {mu}"),
        ))
    }
}

/// Formats a number with 6 significant digits and no trailing zeros, for messages.
///
/// # Example
/// ```
/// use fcgrasp::error::short;
/// assert_eq!(short(0.5), "0.5");
/// assert_eq!(short(0.3141592), "0.314159");
/// assert_eq!(short(2.5e-12), "2.5e-12");
/// ```
pub fn short(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let magnitude = x.abs().log10().floor() as i32;
    if (-5..=9).contains(&magnitude) {
        let decimals = (5 - magnitude).max(0) as usize;
        let text = format!("{x:.decimals$}");
        if text.contains('.') {
            text.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            text
        }
    } else {
        let text = format!("{x:.5e}");
        let (mantissa, exponent) = text.split_once('e').unwrap_or((&text, "0"));
        let mantissa = mantissa.trim_end_matches('0').trim_end_matches('.');
        format!("{mantissa}e{exponent}")
    }
}
