//! Important edges for a view (the paper's Algorithm 1): boundaries, creases, silhouettes.

use crate::camera::Viewer;
use crate::mesh::Mesh;
use crate::params::LineParams;

/// Bit flags of an important edge's kinds.
pub mod kind {
    pub const BOUNDARY: u8 = 1;
    pub const CREASE: u8 = 2;
    pub const SILHOUETTE: u8 = 4;
}

/// The kind of line most of `flags` (edge [`kind`] flags) have, as one [`kind`] bit:
/// silhouette, then boundary, then crease on a tie; 0 for no flags. Python's `Stroke.kind`
/// follows the same rule.
pub fn dominant_kind(flags: &[u8]) -> u8 {
    let count = |k: u8| flags.iter().filter(|&&f| f & k != 0).count();
    [kind::SILHOUETTE, kind::BOUNDARY, kind::CREASE]
        .into_iter()
        .filter(|_| !flags.is_empty())
        .rev()
        .max_by_key(|&k| count(k))
        .unwrap_or(0)
}

/// The important edges of one object for one view.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ImportantEdges {
    /// Local edge ids, ascending.
    pub ids: Vec<u32>,
    /// The [`kind`] flags of each id in `ids`.
    pub kinds: Vec<u8>,
    /// The flags of every edge of the mesh, 0 for unimportant ones (for the linker's search).
    pub flags: Vec<u8>,
}

impl ImportantEdges {
    /// Whether local edge `e` is important.
    pub fn contains(&self, e: u32) -> bool {
        self.flags.get(e as usize).is_some_and(|&f| f != 0)
    }
}

/// Classifies every edge of `mesh` seen by `viewer` (in the mesh's own space).
///
/// The silhouette test of Algorithm 1 uses d = <v, n> with v from the camera centre to an end
/// point of the edge. That point lies in the plane of both faces, so <v, n_f> equals
/// <p - eye, n_f> for any point p of face f: one value per face serves all its edges.
pub fn important_edges(mesh: &Mesh, params: &LineParams, viewer: Viewer) -> ImportantEdges {
    let kinds = params.kinds;
    let facing: Vec<f32> = if kinds.silhouettes {
        let positions = mesh.positions();
        mesh.triangles()
            .iter()
            .zip(mesh.face_normals())
            .map(|(t, n)| match viewer {
                Viewer::Point(eye) => (positions[t[0] as usize] - eye).dot(*n),
                Viewer::Direction(d) => d.dot(*n),
            })
            .collect()
    } else {
        Vec::new()
    };
    let crease_cos = params.crease_cos();
    let normals = mesh.face_normals();

    let mut out = ImportantEdges {
        flags: vec![0; mesh.edges().len()],
        ..Default::default()
    };
    for (id, e) in mesh.edges().edges().iter().enumerate() {
        let mut flags = 0;
        if e.is_boundary() {
            if kinds.boundaries {
                flags |= kind::BOUNDARY;
            }
        } else {
            let [f0, f1] = e.faces.map(|f| f as usize);
            // Across a non-orientable seam one normal points the other way.
            let turn = if e.wound_alike { 1.0 } else { -1.0 };
            if kinds.creases && turn * normals[f0].dot(normals[f1]) <= crease_cos {
                flags |= kind::CREASE;
            }
            if kinds.silhouettes && turn * facing[f0] * facing[f1] <= 0.0 {
                flags |= kind::SILHOUETTE;
            }
        }
        if flags != 0 {
            out.flags[id] = flags;
            out.ids.push(id as u32);
            out.kinds.push(flags);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::tests::unwelded_cube;
    use crate::params::EdgeKindSwitches;
    use glam::Vec3;

    fn count(e: &ImportantEdges, k: u8) -> usize {
        e.kinds.iter().filter(|&&f| f & k != 0).count()
    }

    fn only(boundaries: bool, creases: bool, silhouettes: bool) -> LineParams {
        LineParams {
            kinds: EdgeKindSwitches {
                boundaries,
                creases,
                silhouettes,
            },
            ..Default::default()
        }
    }

    #[test]
    fn cube_has_12_creases_and_no_face_diagonals() {
        let cube = unwelded_cube();
        let e = important_edges(
            &cube,
            &only(true, true, false),
            Viewer::Point(Vec3::splat(10.0)),
        );
        assert_eq!(count(&e, kind::CREASE), 12);
        assert_eq!(count(&e, kind::BOUNDARY), 0);
        assert_eq!(e.ids.len(), 12);
        // A crease threshold above 90° leaves the cube's right angles out.
        let none = important_edges(
            &cube,
            &LineParams {
                crease_angle_deg: 100.0,
                ..only(true, true, false)
            },
            Viewer::Point(Vec3::splat(10.0)),
        );
        assert!(none.ids.is_empty());
    }

    #[test]
    fn cube_silhouette_from_a_corner_is_a_hexagon() {
        let cube = unwelded_cube();
        let e = important_edges(
            &cube,
            &only(false, false, true),
            Viewer::Point(Vec3::splat(10.0)),
        );
        assert_eq!(count(&e, kind::SILHOUETTE), 6);
        let ortho = important_edges(
            &cube,
            &only(false, false, true),
            Viewer::Direction(Vec3::splat(-1.0)),
        );
        assert_eq!(ortho.ids, e.ids);
    }

    #[test]
    fn tetrahedron_silhouette_from_above_a_face() {
        let p = [[0., 0., 0.], [1., 0., 0.], [0., 1., 0.], [0., 0., 1.]];
        let t = [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]];
        let tet = Mesh::new(&p, &t).unwrap();
        // Far along -Z only the bottom face (z = 0) faces the viewer: its 3 edges are the silhouette.
        let e = important_edges(
            &tet,
            &only(false, false, true),
            Viewer::Point(Vec3::new(0.2, 0.2, -50.0)),
        );
        assert_eq!(e.ids.len(), 3);
        let creases = important_edges(&tet, &only(false, true, false), Viewer::Point(Vec3::Z));
        assert_eq!(creases.ids.len(), 6);
    }

    #[test]
    fn open_quad_boundaries_and_switches() {
        let p = [[0., 0., 0.], [1., 0., 0.], [1., 1., 0.], [0., 1., 0.]];
        let quad = Mesh::new(&p, &[[0, 1, 2], [0, 2, 3]]).unwrap();
        let e = important_edges(&quad, &LineParams::default(), Viewer::Point(Vec3::Z * 3.0));
        assert_eq!(count(&e, kind::BOUNDARY), 4);
        assert!(!e.contains(e.flags.iter().position(|&f| f == 0).unwrap() as u32));
        let off = important_edges(
            &quad,
            &only(false, true, true),
            Viewer::Point(Vec3::Z * 3.0),
        );
        assert!(off.ids.is_empty());
    }

    #[test]
    fn non_manifold_fan_is_boundary() {
        let p = [
            [0., 0., 0.],
            [1., 0., 0.],
            [0., 1., 0.],
            [0., -1., 0.],
            [0., 0., 1.],
        ];
        let fan = Mesh::new(&p, &[[0, 1, 2], [1, 0, 3], [0, 1, 4]]).unwrap();
        let e = important_edges(
            &fan,
            &only(true, false, false),
            Viewer::Point(Vec3::Z * 3.0),
        );
        let shared = fan
            .edges()
            .edges()
            .iter()
            .position(|e| e.v == [0, 1])
            .unwrap() as u32;
        assert!(e.contains(shared));
    }

    #[test]
    fn unwelded_cube_has_no_false_boundaries() {
        let cube = unwelded_cube();
        let e = important_edges(
            &cube,
            &only(true, false, false),
            Viewer::Point(Vec3::splat(10.0)),
        );
        assert!(e.ids.is_empty());
    }

    #[test]
    fn a_stroke_is_of_the_kind_most_of_its_edges_are() {
        use kind::{BOUNDARY, CREASE, SILHOUETTE};
        assert_eq!(dominant_kind(&[CREASE, CREASE, SILHOUETTE]), CREASE);
        assert_eq!(dominant_kind(&[CREASE, SILHOUETTE]), SILHOUETTE);
        assert_eq!(
            dominant_kind(&[BOUNDARY, BOUNDARY | CREASE, CREASE]),
            BOUNDARY
        );
        assert_eq!(dominant_kind(&[]), 0);
    }
}
