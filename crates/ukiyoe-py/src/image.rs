//! User images (pattern motifs, brushes), converted once: a ``ukiyoe.Texture`` holds one, so
//! every frame hands the core the same image and the GPU keeps its one upload.

use numpy::{PyReadonlyArray3, PyUntypedArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use ukiyoe_core::style::Image;

use crate::arrays::{contiguous, dimension};
use crate::error::core_error;

/// An RGBA image, ``(h, w, 4) uint8``, top row first (immutable).
#[pyclass(name = "Image", module = "ukiyoe._ukiyoe", frozen)]
pub struct PyImage {
    image: Image,
}

impl PyImage {
    /// The core image; its pixels are shared, not copied.
    pub fn image(&self) -> Image {
        self.image.clone()
    }
}

#[pymethods]
impl PyImage {
    #[new]
    fn new(rgba: PyReadonlyArray3<'_, u8>) -> PyResult<Self> {
        let shape = rgba.shape();
        if shape[2] != 4 {
            return Err(PyValueError::new_err(format!(
                "image must be (h, w, 4) uint8 RGBA, got shape {shape:?}"
            )));
        }
        let (height, width) = (dimension(shape[0])?, dimension(shape[1])?);
        let pixels = rgba.as_slice().map_err(contiguous)?.to_vec();
        let image = Image::new(width, height, pixels).map_err(core_error)?;
        Ok(Self { image })
    }

    /// Width in pixels.
    #[getter]
    fn width(&self) -> u32 {
        self.image.width
    }

    /// Height in pixels.
    #[getter]
    fn height(&self) -> u32 {
        self.image.height
    }
}
