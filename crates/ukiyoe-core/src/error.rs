//! The crate's one error type. Every fallible call returns [`Result`].

use std::fmt::Display;

/// Everything that can go wrong in ukiyoe-core.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Error {
    /// The mesh data cannot be used (non-finite coordinate, index out of range, nothing left).
    #[error("invalid mesh: {reason}")]
    InvalidMesh { reason: String },
    /// A parameter is outside the range it must be in.
    #[error("invalid {name}: got {value}, expected {expected}")]
    InvalidParam {
        name: &'static str,
        value: String,
        expected: String,
    },
    /// No GPU adapter could be opened.
    #[error(
        "no GPU adapter found ({tried}); install Mesa's software Vulkan driver \
         (`apt-get install mesa-vulkan-drivers libvulkan1`) or set UKIYOE_ADAPTER \
         to the name of an available adapter"
    )]
    NoAdapter { tried: String },
    /// The device refused an operation or was lost.
    #[error("GPU device error: {0}")]
    Device(String),
    /// Reading a GPU buffer back to the CPU failed.
    #[error("GPU readback failed: {0}")]
    Readback(String),
    /// A shader failed to compile or validate.
    #[error("shader for the {pass} pass is invalid: {message}")]
    Shader { pass: &'static str, message: String },
    /// A window or display could not be opened.
    #[error("display error: {0}")]
    Display(String),
}

/// `Result` with [`Error`].
pub type Result<T> = std::result::Result<T, Error>;

impl Error {
    /// An [`Error::InvalidParam`] from anything printable.
    pub fn param(name: &'static str, value: impl Display, expected: impl Display) -> Self {
        Error::InvalidParam {
            name,
            value: value.to_string(),
            expected: expected.to_string(),
        }
    }

    /// An [`Error::InvalidMesh`] with the given reason.
    pub fn mesh(reason: impl Into<String>) -> Self {
        Error::InvalidMesh {
            reason: reason.into(),
        }
    }

    /// True for errors caused by the caller's input (mapped to ValueError in Python).
    pub fn is_bad_input(&self) -> bool {
        matches!(self, Error::InvalidMesh { .. } | Error::InvalidParam { .. })
    }
}

/// Checks that `value` lies in `[lo, hi]` and is finite.
pub(crate) fn check_range(name: &'static str, value: f32, lo: f32, hi: f32) -> Result<()> {
    if value.is_finite() && (lo..=hi).contains(&value) {
        Ok(())
    } else {
        Err(Error::param(
            name,
            number(value.into()),
            format!("a number in [{}, {}]", number(lo.into()), number(hi.into())),
        ))
    }
}

/// A number as a person writes it: plain when of everyday size, else in scientific notation
/// with at most 6 significant digits (never the 40 digits of an f32's exact value).
pub fn number(value: f64) -> String {
    let magnitude = value.abs();
    if value == 0.0 || !value.is_finite() || (1e-4..1e7).contains(&magnitude) {
        let plain = format!("{value:.6}");
        let plain = plain.trim_end_matches('0').trim_end_matches('.');
        if value.is_finite() {
            plain.to_string()
        } else {
            value.to_string()
        }
    } else {
        let e = format!("{value:.5e}");
        let (mantissa, exponent) = e.split_once('e').unwrap_or((&e, "0"));
        let mantissa = mantissa.trim_end_matches('0').trim_end_matches('.');
        format!("{mantissa}e{exponent}")
    }
}

#[cfg(test)]
mod tests {
    use super::number;

    #[test]
    fn numbers_read_as_a_person_writes_them() {
        assert_eq!(number(0.0), "0");
        assert_eq!(number(2.5), "2.5");
        assert_eq!(number(-1e6), "-1000000");
        assert_eq!(number(f32::MAX.into()), "3.40282e38");
        assert_eq!(number(1e-12), "1e-12");
        assert_eq!(number(f64::NAN), "NaN");
        assert_eq!(number(f64::INFINITY), "inf");
    }
}
