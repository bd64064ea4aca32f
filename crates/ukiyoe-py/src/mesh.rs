//! The native mesh: built once through the core (welded, repaired, validated) and shared by
//! every scene that draws it.

use std::sync::Arc;

use numpy::{PyArray2, PyReadonlyArray2, PyUntypedArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use ukiyoe_core::mesh::Mesh;

use crate::arrays::{points3, rows_array, vec3_out};
use crate::error::guard;

/// A welded, validated triangle mesh with its edge graph (immutable).
///
/// Built from ``positions`` ``(n, 3) float32`` and ``faces`` ``(m, 3) uint32``, both
/// C-contiguous. Vertices at the same position are welded; degenerate triangles are dropped
/// and counted.
#[pyclass(name = "Mesh", module = "ukiyoe._ukiyoe", frozen)]
pub struct PyMesh {
    mesh: Arc<Mesh>,
}

impl PyMesh {
    /// The shared core mesh (the GPU keeps one copy per mesh, keyed by its id).
    pub fn shared(&self) -> Arc<Mesh> {
        Arc::clone(&self.mesh)
    }
}

#[pymethods]
impl PyMesh {
    #[new]
    fn new(
        positions: PyReadonlyArray2<'_, f32>,
        faces: PyReadonlyArray2<'_, u32>,
    ) -> PyResult<Self> {
        let points = points3(&positions, "positions")?;
        let shape = faces.shape();
        if shape[1] != 3 {
            return Err(PyValueError::new_err(format!(
                "faces must be (m, 3) uint32, got shape {shape:?}"
            )));
        }
        let flat = faces
            .as_slice()
            .map_err(|e| PyValueError::new_err(format!("faces must be C-contiguous ({e})")))?;
        let triangles: &[[u32; 3]] = bytemuck::cast_slice(flat);
        let mesh = guard(|| Mesh::new(points, triangles))?;
        Ok(Self {
            mesh: Arc::new(mesh),
        })
    }

    /// A process-unique id of this mesh.
    #[getter]
    fn id(&self) -> u64 {
        self.mesh.id()
    }

    /// Number of welded vertices.
    #[getter]
    fn vertex_count(&self) -> usize {
        self.mesh.positions().len()
    }

    /// Number of triangles kept (degenerate ones removed).
    #[getter]
    fn triangle_count(&self) -> usize {
        self.mesh.triangles().len()
    }

    /// Number of edges in the welded edge graph.
    #[getter]
    fn edge_count(&self) -> usize {
        self.mesh.edges().len()
    }

    /// Number of input triangles dropped as degenerate.
    #[getter]
    fn dropped_degenerate(&self) -> usize {
        self.mesh.dropped_degenerate()
    }

    /// Number of triangles dropped because an earlier one has the same vertices.
    #[getter]
    fn duplicate_faces(&self) -> usize {
        self.mesh.repairs().duplicate_faces
    }

    /// Number of triangles turned round to wind like their neighbours.
    #[getter]
    fn flipped_faces(&self) -> usize {
        self.mesh.repairs().flipped_faces
    }

    /// Number of connected parts that no winding makes consistent (Möbius strips).
    #[getter]
    fn non_orientable_parts(&self) -> usize {
        self.mesh.repairs().non_orientable_parts
    }

    /// Centre of the bounding box, in object units.
    #[getter]
    fn centre(&self) -> [f32; 3] {
        vec3_out(self.mesh.centre())
    }

    /// Radius of the sphere about ``centre`` that holds every vertex.
    #[getter]
    fn radius(&self) -> f32 {
        self.mesh.radius()
    }

    /// Welded vertex positions, ``(n, 3) float32``.
    fn positions<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f32>>> {
        rows_array::<f32, 3>(py, bytemuck::cast_slice(self.mesh.positions()))
    }

    /// Triangles over welded vertices, ``(m, 3) uint32``.
    fn triangles<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<u32>>> {
        rows_array::<u32, 3>(py, bytemuck::cast_slice(self.mesh.triangles()))
    }

    /// Unit normal of each triangle, ``(m, 3) float32``.
    fn face_normals<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f32>>> {
        rows_array::<f32, 3>(py, bytemuck::cast_slice(self.mesh.face_normals()))
    }

    fn __repr__(&self) -> String {
        format!(
            "Mesh(vertices={}, triangles={}, edges={})",
            self.mesh.positions().len(),
            self.mesh.triangles().len(),
            self.mesh.edges().len()
        )
    }
}
