use pyo3::prelude::*;
#[pymodule]
fn _ukiyoe(_m: &Bound<'_, PyModule>) -> PyResult<()> {
    Ok(())
}
