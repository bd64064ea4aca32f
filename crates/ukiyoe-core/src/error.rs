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
            value,
            format!("a number in [{lo}, {hi}]"),
        ))
    }
}
