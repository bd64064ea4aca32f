//! numpy arrays ↔ the core's slices and images: shapes, contiguity and sizes checked here,
//! so every other binding module converts through one place.

use glam::Vec3;
use numpy::ndarray::{Array2, Array3, Dimension};
use numpy::npyffi::objects::_PyArray_GET_ITEM_DATA;
use numpy::npyffi::NPY_ARRAY_WRITEABLE;
use numpy::{
    Element, IntoPyArray, PyArray, PyArray2, PyArray3, PyReadonlyArray2, PyUntypedArrayMethods,
};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use ukiyoe_core::scan::IdImage;

use crate::error::{core_error, BindError};

/// A `(h, w)` uint32 array as a core id image.
pub fn id_image_from(array: PyReadonlyArray2<'_, u32>) -> PyResult<IdImage> {
    let shape = array.shape();
    let (height, width) = (dimension(shape[0])?, dimension(shape[1])?);
    let ids = array.as_slice().map_err(contiguous)?.to_vec();
    IdImage::new(width, height, ids).map_err(core_error)
}

pub fn dimension(n: usize) -> PyResult<u32> {
    u32::try_from(n).map_err(|_| PyValueError::new_err(format!("array side {n} is too large")))
}

pub fn contiguous(e: numpy::AsSliceError) -> PyErr {
    PyValueError::new_err(format!("array must be C-contiguous ({e})"))
}

/// An `(n, 3)` float32 array as a slice of points.
pub fn points3<'a>(array: &'a PyReadonlyArray2<'_, f32>, name: &str) -> PyResult<&'a [[f32; 3]]> {
    let shape = array.shape();
    if shape[1] != 3 {
        return Err(PyValueError::new_err(format!(
            "{name} must be (n, 3) float32, got shape {shape:?}"
        )));
    }
    let flat = array.as_slice().map_err(contiguous)?;
    Ok(bytemuck::cast_slice(flat))
}

/// RGBA8 bytes as a `(height, width, 4)` uint8 array.
pub fn rgba_array<'py>(
    py: Python<'py>,
    width: u32,
    height: u32,
    rgba: Vec<u8>,
) -> PyResult<Bound<'py, PyArray3<u8>>> {
    let array = Array3::from_shape_vec((height as usize, width as usize, 4), rgba)
        .map_err(|e| internal(format!("image of {width}x{height} has the wrong size: {e}")))?;
    Ok(array.into_pyarray(py))
}

/// An id image as a `(height, width)` uint32 array.
pub fn id_array(py: Python<'_>, ids: IdImage) -> PyResult<Bound<'_, PyArray2<u32>>> {
    let (width, height) = (ids.width, ids.height);
    let array =
        Array2::from_shape_vec((height as usize, width as usize), ids.ids).map_err(|e| {
            internal(format!(
                "id image of {width}x{height} has the wrong size: {e}"
            ))
        })?;
    Ok(array.into_pyarray(py))
}

/// A flat slice as an `(n, DIMS)` array (points, triangles, normals).
pub fn rows_array<'py, T: Element + Clone, const DIMS: usize>(
    py: Python<'py>,
    flat: &[T],
) -> PyResult<Bound<'py, PyArray2<T>>> {
    let array = Array2::from_shape_vec((flat.len() / DIMS, DIMS), flat.to_vec())
        .map_err(|e| internal(format!("array of {DIMS}-rows: {e}")))?;
    Ok(array.into_pyarray(py))
}

/// A new `array` made read-only, as the Python package hands out every array it returns:
/// here it costs clearing a flag, there a `setflags` call per array (four for every stroke of
/// every frame), and the numpy crate's own `make_nonwriteable` goes through its borrow
/// tracking, which costs as much.
pub fn read_only<'py, T: Element, D: Dimension>(
    array: Bound<'py, PyArray<T, D>>,
) -> Bound<'py, PyArray<T, D>> {
    // SAFETY: `array` is attached to this thread and new, so nothing borrows it mutably; only
    // its writeable flag changes, as numpy's PyArray_CLEARFLAGS does.
    unsafe {
        (*_PyArray_GET_ITEM_DATA(array.as_array_ptr())).flags &= !NPY_ARRAY_WRITEABLE;
    }
    array
}

/// A point as a plain array.
pub fn vec3_out(v: Vec3) -> [f32; 3] {
    v.to_array()
}

/// A size that should always fit, reported as a bug when it does not.
fn internal(message: String) -> PyErr {
    BindError::Panic(message).into()
}
