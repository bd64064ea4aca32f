//! GPU copies of meshes: welded positions and triangles, uploaded once per mesh and kept across
//! frames, keyed by [`Mesh::id`]. A copy is dropped once its mesh is dropped.

use std::collections::HashMap;
use std::ops::Range;
use std::sync::{Arc, Weak};

use wgpu::util::DeviceExt;

use crate::mesh::Mesh;
use crate::scene::Scene;

use super::pipelines::Cull;

/// One mesh on the GPU.
#[derive(Debug)]
pub(crate) struct GpuMesh {
    mesh: Weak<Mesh>,
    positions: wgpu::Buffer,
    triangles: wgpu::Buffer,
    index_count: u32,
    /// The faces that can never be seen (see [`hidden_faces`]).
    pub cull: Cull,
}

impl GpuMesh {
    /// Draws all the triangles once for each object of `objects` (the instance index is the
    /// object's), positions in vertex buffer slot 0.
    pub fn draw(&self, pass: &mut wgpu::RenderPass<'_>, objects: Range<u32>) {
        self.bind(pass);
        self.draw_bound(pass, objects);
    }

    /// Binds the positions (slot 0) and triangles for [`GpuMesh::draw_bound`].
    pub fn bind(&self, pass: &mut wgpu::RenderPass<'_>) {
        pass.set_vertex_buffer(0, self.positions.slice(..));
        pass.set_index_buffer(self.triangles.slice(..), wgpu::IndexFormat::Uint32);
    }

    /// [`GpuMesh::draw`] with this mesh already bound.
    pub fn draw_bound(&self, pass: &mut wgpu::RenderPass<'_>, objects: Range<u32>) {
        pass.draw_indexed(0..self.index_count, 0, objects);
    }
}

/// Vertex layout of [`GpuMesh::positions`]: one `vec3<f32>` at location 0.
pub(crate) const POSITION_LAYOUT: wgpu::VertexBufferLayout<'static> = wgpu::VertexBufferLayout {
    array_stride: 12,
    step_mode: wgpu::VertexStepMode::Vertex,
    attributes: &wgpu::vertex_attr_array![0 => Float32x3],
};

#[derive(Debug, Default)]
pub(crate) struct MeshCache {
    meshes: HashMap<u64, GpuMesh>,
}

impl MeshCache {
    /// Uploads the meshes of visible objects not on the GPU yet; forgets dropped meshes.
    pub fn prepare(&mut self, device: &wgpu::Device, scene: &Scene) {
        self.meshes.retain(|_, m| m.mesh.strong_count() > 0);
        for object in scene.objects.iter().filter(|o| o.visible) {
            let mesh = &object.mesh;
            self.meshes
                .entry(mesh.id())
                .or_insert_with(|| upload(device, mesh));
        }
    }

    pub fn get(&self, mesh: &Mesh) -> Option<&GpuMesh> {
        self.meshes.get(&mesh.id())
    }

    /// How many meshes are on the GPU.
    pub fn len(&self) -> usize {
        self.meshes.len()
    }
}

fn upload(device: &wgpu::Device, mesh: &Arc<Mesh>) -> GpuMesh {
    let label = format!("mesh {}", mesh.id());
    GpuMesh {
        mesh: Arc::downgrade(mesh),
        positions: device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some(&label),
            contents: bytemuck::cast_slice(mesh.positions()),
            usage: wgpu::BufferUsages::VERTEX,
        }),
        triangles: device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some(&label),
            contents: bytemuck::cast_slice(mesh.triangles()),
            usage: wgpu::BufferUsages::INDEX,
        }),
        index_count: mesh.triangles().len() as u32 * 3,
        cull: hidden_faces(mesh),
    }
}

/// For a closed mesh, the back faces, which no view from outside can see: loading winds every
/// closed part counter-clockwise seen from outside (see [`crate::repair::orient`]). `None` for
/// open, non-manifold or non-orientable meshes, which are drawn two-sided.
pub(crate) fn hidden_faces(mesh: &Mesh) -> Cull {
    let closed = mesh
        .edges()
        .edges()
        .iter()
        .all(|e| e.face_count == 2 && e.wound_alike);
    closed.then_some(wgpu::Face::Back)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tetrahedron(flip: bool) -> Mesh {
        let p = [[0., 0., 0.], [1., 0., 0.], [0., 1., 0.], [0., 0., 1.]];
        let mut t = [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]];
        if flip {
            for tri in &mut t {
                tri.swap(1, 2);
            }
        }
        Mesh::new(&p, &t).unwrap()
    }

    #[test]
    fn closed_meshes_cull_their_inner_side_and_open_ones_nothing() {
        // Wound outwards, inwards (turned outwards on load), or mixed (repaired on load).
        assert_eq!(hidden_faces(&tetrahedron(false)), Some(wgpu::Face::Back));
        assert_eq!(hidden_faces(&tetrahedron(true)), Some(wgpu::Face::Back));
        let p = [[0., 0., 0.], [1., 0., 0.], [0., 1., 0.], [0., 0., 1.]];
        let mixed = Mesh::new(&p, &[[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 3, 2]]).unwrap();
        assert_eq!(hidden_faces(&mixed), Some(wgpu::Face::Back));
        let p = [[0., 0., 0.], [1., 0., 0.], [1., 1., 0.], [0., 1., 0.]];
        let open = Mesh::new(&p, &[[0, 1, 2], [0, 2, 3]]).unwrap();
        assert_eq!(hidden_faces(&open), None);
    }
}
