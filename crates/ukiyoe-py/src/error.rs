//! The one mapping from core errors (and panics) to Python exceptions.
//!
//! bad input → `ValueError`; no GPU adapter → `ukiyoe.errors.NoAdapterError` and no display →
//! `ukiyoe.errors.DisplayError` (both `RuntimeError`s defined in Python); everything else →
//! `RuntimeError` asking for a report.

use std::panic::{catch_unwind, AssertUnwindSafe};

use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use ukiyoe_core::Error;

pyo3::import_exception!(ukiyoe.errors, NoAdapterError);
pyo3::import_exception!(ukiyoe.errors, DisplayError);

const REPORT: &str = "this is a bug in ukiyoe, please report it with the steps that led to it";

/// A failed core call: the core's own error, or a panic caught before it reached Python.
#[derive(Debug)]
pub enum BindError {
    Core(Error),
    Panic(String),
}

/// `Result` of a guarded core call.
pub type BindResult<T> = Result<T, BindError>;

impl From<Error> for BindError {
    fn from(error: Error) -> Self {
        BindError::Core(error)
    }
}

impl From<BindError> for PyErr {
    fn from(error: BindError) -> Self {
        match error {
            BindError::Core(e) if e.is_bad_input() => PyValueError::new_err(e.to_string()),
            BindError::Core(e @ Error::NoAdapter { .. }) => NoAdapterError::new_err(e.to_string()),
            BindError::Core(e @ Error::Display(_)) => DisplayError::new_err(e.to_string()),
            BindError::Core(e) => PyRuntimeError::new_err(format!("{e}; {REPORT}")),
            BindError::Panic(message) => PyRuntimeError::new_err(format!(
                "internal error in ukiyoe-core: {message}; {REPORT}"
            )),
        }
    }
}

/// A core error as the Python exception the one mapping gives it.
pub fn core_error(error: Error) -> PyErr {
    BindError::Core(error).into()
}

/// Runs a core call, turning a panic into [`BindError::Panic`] so that Python never sees
/// a `PanicException`.
pub fn guard<T>(call: impl FnOnce() -> ukiyoe_core::Result<T>) -> BindResult<T> {
    match catch_unwind(AssertUnwindSafe(call)) {
        Ok(result) => result.map_err(BindError::Core),
        Err(payload) => Err(BindError::Panic(panic_message(payload.as_ref()))),
    }
}

fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_owned()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "a panic without a message".to_owned()
    }
}

/// Raises the exception that a given kind of core failure maps to, so the mapping can be
/// tested from Python: "bad_input", "no_adapter", "display", "device" or "panic".
#[pyfunction]
pub fn _raise_for_test(kind: &str) -> PyResult<()> {
    let result: BindResult<()> = match kind {
        "bad_input" => guard(|| Err(Error::param("width", 0, "1 to 16384 pixels"))),
        "no_adapter" => guard(|| {
            Err(Error::NoAdapter {
                tried: "test".into(),
            })
        }),
        "display" => guard(|| Err(Error::Display("test".into()))),
        "device" => guard(|| Err(Error::Device("test".into()))),
        "panic" => guard(|| -> ukiyoe_core::Result<()> { panic!("test panic") }),
        other => {
            return Err(PyValueError::new_err(format!(
                "kind must be one of bad_input, no_adapter, display, device, panic; got {other:?}"
            )))
        }
    };
    result.map_err(PyErr::from)
}
