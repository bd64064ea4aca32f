//! Triangle meshes: validation, welding by exact position, degenerate-triangle removal, repair
//! (duplicate faces, winding; see [`crate::repair`]), face normals.

use std::collections::HashMap;
use std::sync::atomic::{AtomicU64, Ordering};

use glam::Vec3;

use crate::edges::EdgeGraph;
use crate::error::{number, Error, Result};
use crate::repair::{self, Repairs};

static NEXT_MESH_ID: AtomicU64 = AtomicU64::new(1);

/// The smallest and largest mesh radius drawn: light strengths (squared units) and face
/// normals must stay within f32 for everything derived from the scene.
pub const MIN_RADIUS: f32 = 1e-15;
pub const MAX_RADIUS: f32 = 1e15;

/// A welded, validated triangle mesh with its edge graph. Immutable once built, so GPU copies
/// can be keyed by [`Mesh::id`].
#[derive(Debug)]
pub struct Mesh {
    id: u64,
    positions: Vec<Vec3>,
    triangles: Vec<[u32; 3]>,
    face_normals: Vec<Vec3>,
    edges: EdgeGraph,
    dropped_degenerate: usize,
    repairs: Repairs,
    centre: Vec3,
    radius: f32,
}

impl Mesh {
    /// Builds a mesh from positions and triangles.
    ///
    /// Vertices at exactly the same position are welded, so UV seams and split normals in a
    /// file do not become false boundaries. Triangles that repeat a (welded) vertex or have
    /// zero area are dropped and counted in [`Mesh::dropped_degenerate`]. Repeated faces are
    /// dropped and windings made consistent, counted in [`Mesh::repairs`].
    pub fn new(positions: &[[f32; 3]], triangles: &[[u32; 3]]) -> Result<Self> {
        if positions.is_empty() {
            return Err(Error::mesh("no vertices"));
        }
        if triangles.is_empty() {
            return Err(Error::mesh("no triangles"));
        }
        if positions.len() > u32::MAX as usize {
            return Err(Error::mesh("more than 2^32 - 1 vertices"));
        }
        if let Some(i) = positions
            .iter()
            .position(|p| !p.iter().all(|c| c.is_finite()))
        {
            return Err(Error::mesh(format!(
                "vertex {i} has a non-finite coordinate {:?}",
                positions[i]
            )));
        }
        for (t, tri) in triangles.iter().enumerate() {
            if let Some(&bad) = tri.iter().find(|&&v| v as usize >= positions.len()) {
                return Err(Error::mesh(format!(
                    "triangle {t} refers to vertex {bad}, but there are only {} vertices",
                    positions.len()
                )));
            }
        }

        let (welded, remap) = weld(positions);
        // In f64, so that neither tiny nor huge meshes lose their normals to f32 range.
        let normal_of = |t: [u32; 3]| {
            let [a, b, c] = t.map(|v| welded[v as usize].as_dvec3());
            (b - a).cross(c - a)
        };
        let mut kept = Vec::with_capacity(triangles.len());
        for tri in triangles {
            let t = tri.map(|v| remap[v as usize]);
            if t[0] == t[1] || t[1] == t[2] || t[0] == t[2] {
                continue;
            }
            let len = normal_of(t).length();
            if len > 0.0 && len.is_finite() {
                kept.push(t);
            }
        }
        if kept.is_empty() {
            return Err(Error::mesh(format!(
                "all {} triangles are degenerate (zero area or repeated vertices)",
                triangles.len()
            )));
        }
        let dropped_degenerate = triangles.len() - kept.len();
        let duplicate_faces = repair::drop_duplicate_faces(&mut kept);
        let mut edges = EdgeGraph::build(&kept, welded.len());
        let (flipped_faces, non_orientable_parts) = repair::orient(&welded, &mut kept, &edges);
        if flipped_faces > 0 {
            edges = EdgeGraph::build(&kept, welded.len());
        }
        let normals = kept
            .iter()
            .map(|&t| normal_of(t).normalize().as_vec3())
            .collect();

        let (min, max) = welded.iter().fold(
            (Vec3::splat(f32::MAX), Vec3::splat(f32::MIN)),
            |(lo, hi), &p| (lo.min(p), hi.max(p)),
        );
        let centre = (min + max) * 0.5;
        // In f64: squared distances of huge meshes overflow f32.
        let radius = welded
            .iter()
            .map(|p| p.as_dvec3().distance(centre.as_dvec3()))
            .fold(0.0f64, f64::max);
        if !(f64::from(MIN_RADIUS)..=f64::from(MAX_RADIUS)).contains(&radius) {
            return Err(Error::mesh(format!(
                "its radius is {} units; meshes of radius {} to {} units can be drawn \
                 (scale the positions into that range)",
                number(radius),
                number(MIN_RADIUS.into()),
                number(MAX_RADIUS.into()),
            )));
        }
        Ok(Self {
            id: NEXT_MESH_ID.fetch_add(1, Ordering::Relaxed),
            dropped_degenerate,
            repairs: Repairs {
                duplicate_faces,
                flipped_faces,
                non_orientable_parts,
            },
            positions: welded,
            triangles: kept,
            face_normals: normals,
            edges,
            centre,
            radius: radius as f32,
        })
    }

    /// A process-unique id, used to keep one GPU copy per mesh.
    pub fn id(&self) -> u64 {
        self.id
    }
    /// Welded vertex positions.
    pub fn positions(&self) -> &[Vec3] {
        &self.positions
    }
    /// Triangles over welded vertices, degenerate ones removed.
    pub fn triangles(&self) -> &[[u32; 3]] {
        &self.triangles
    }
    /// Unit normal of each triangle (counter-clockwise winding).
    pub fn face_normals(&self) -> &[Vec3] {
        &self.face_normals
    }
    /// The welded edge graph.
    pub fn edges(&self) -> &EdgeGraph {
        &self.edges
    }
    /// How many input triangles were dropped as degenerate.
    pub fn dropped_degenerate(&self) -> usize {
        self.dropped_degenerate
    }
    /// What loading repaired: repeated faces dropped, windings turned.
    pub fn repairs(&self) -> Repairs {
        self.repairs
    }
    /// Centre of the bounding box.
    pub fn centre(&self) -> Vec3 {
        self.centre
    }
    /// Radius of the sphere about [`Mesh::centre`] that holds every vertex.
    pub fn radius(&self) -> f32 {
        self.radius
    }
}

/// Merges vertices with bit-identical coordinates (+0.0 and -0.0 count as equal).
/// Welded ids follow first occurrence, so the result is deterministic.
fn weld(positions: &[[f32; 3]]) -> (Vec<Vec3>, Vec<u32>) {
    let mut index: HashMap<[u32; 3], u32> = HashMap::with_capacity(positions.len());
    let mut welded = Vec::with_capacity(positions.len());
    let remap = positions
        .iter()
        .map(|p| {
            let key = p.map(|c| if c == 0.0 { 0 } else { c.to_bits() });
            *index.entry(key).or_insert_with(|| {
                welded.push(Vec3::from(*p));
                (welded.len() - 1) as u32
            })
        })
        .collect();
    (welded, remap)
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// A unit cube with 24 vertices (4 per face, as exported with split normals).
    pub fn unwelded_cube() -> Mesh {
        let mut positions = Vec::new();
        let mut triangles = Vec::new();
        let faces: [([f32; 3], [f32; 3], [f32; 3]); 6] = [
            ([1., 0., 0.], [0., 1., 0.], [0., 0., 1.]),
            ([-1., 0., 0.], [0., 0., 1.], [0., 1., 0.]),
            ([0., 1., 0.], [0., 0., 1.], [1., 0., 0.]),
            ([0., -1., 0.], [1., 0., 0.], [0., 0., 1.]),
            ([0., 0., 1.], [1., 0., 0.], [0., 1., 0.]),
            ([0., 0., -1.], [0., 1., 0.], [1., 0., 0.]),
        ];
        for (n, u, v) in faces {
            let (n, u, v) = (Vec3::from(n), Vec3::from(u), Vec3::from(v));
            let base = positions.len() as u32;
            for (su, sv) in [(-1., -1.), (1., -1.), (1., 1.), (-1., 1.)] {
                positions.push((n + u * su + v * sv).to_array());
            }
            triangles.push([base, base + 1, base + 2]);
            triangles.push([base, base + 2, base + 3]);
        }
        Mesh::new(&positions, &triangles).unwrap()
    }

    #[test]
    fn welding_merges_split_vertices() {
        let cube = unwelded_cube();
        assert_eq!(cube.positions().len(), 8);
        assert_eq!(cube.triangles().len(), 12);
        assert!((cube.radius() - 3f32.sqrt()).abs() < 1e-6);
    }

    #[test]
    fn normals_follow_winding() {
        let m = Mesh::new(&[[0., 0., 0.], [1., 0., 0.], [0., 1., 0.]], &[[0, 1, 2]]).unwrap();
        assert_eq!(m.face_normals()[0], Vec3::Z);
    }

    #[test]
    fn degenerate_triangles_are_dropped_and_counted() {
        let p = [
            [0., 0., 0.],
            [1., 0., 0.],
            [0., 1., 0.],
            [2., 0., 0.],
            [0., 0., 0.],
        ];
        // Repeated index, collinear, and a repeat only after welding (4 welds onto 0).
        let t = [[0, 1, 2], [0, 0, 1], [0, 1, 3], [4, 0, 1]];
        let m = Mesh::new(&p, &t).unwrap();
        assert_eq!(m.triangles().len(), 1);
        assert_eq!(m.dropped_degenerate(), 3);
    }

    #[test]
    fn bad_input_names_the_first_bad_element() {
        let p = [[0., 0., 0.], [1., 0., 0.], [0., 1., 0.]];
        let err = Mesh::new(&p, &[[0, 1, 2], [0, 1, 7]]).unwrap_err();
        assert!(
            err.to_string().contains("triangle 1 refers to vertex 7"),
            "{err}"
        );
        let err = Mesh::new(
            &[[0., f32::NAN, 0.], [1., 0., 0.], [0., 1., 0.]],
            &[[0, 1, 2]],
        )
        .unwrap_err();
        assert!(err.to_string().contains("vertex 0"), "{err}");
        assert!(Mesh::new(&p, &[]).is_err());
        assert!(Mesh::new(&[], &[[0, 1, 2]]).is_err());
        let err = Mesh::new(&p, &[[0, 0, 1]]).unwrap_err();
        assert!(err.to_string().contains("degenerate"), "{err}");
    }

    #[test]
    fn meshes_of_any_drawable_size_keep_their_normals_and_others_are_refused() {
        let t = [[0, 1, 2]];
        for scale in [2e-15f32, 1e-9, 1.0, 1e12, 1e15] {
            let p = [[0., 0., 0.], [scale, 0., 0.], [0., scale, 0.]];
            let m = Mesh::new(&p, &t).unwrap();
            assert_eq!(m.face_normals()[0], Vec3::Z, "scale {scale}");
        }
        for scale in [1e-17f32, 1e17, 1e30] {
            let p = [[0., 0., 0.], [scale, 0., 0.], [0., scale, 0.]];
            let err = Mesh::new(&p, &t).unwrap_err().to_string();
            assert!(err.contains("radius") && !err.contains("inf"), "{err}");
        }
    }
}
