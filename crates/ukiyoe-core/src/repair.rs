//! Mesh repair at load. Meshes as they come from the internet, CAD exports and scanners repeat
//! faces (a doubled face makes its edges non-manifold, so they draw as boundaries) and mix
//! windings (a flipped face makes every edge around it a silhouette and a crease). Both would
//! turn a model into an ink blob without a word, so [`crate::mesh::Mesh::new`] repairs them and
//! counts what it did.

use std::collections::HashMap;

use glam::Vec3;

use crate::edges::EdgeGraph;

/// What repairing a mesh changed.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Repairs {
    /// Triangles dropped because an earlier one has the same three vertices (in any order or
    /// winding).
    pub duplicate_faces: usize,
    /// Triangles whose winding was turned round to agree with their neighbours.
    pub flipped_faces: usize,
    /// Connected parts with no consistent winding (a Möbius strip, a Klein bottle): their
    /// faces keep the winding found first, and across the edges where neighbours still
    /// disagree one normal is turned round before comparing (see [`crate::edges::Edge`]).
    pub non_orientable_parts: usize,
}

/// Drops every triangle with the same vertex set as an earlier one; returns how many.
pub fn drop_duplicate_faces(triangles: &mut Vec<[u32; 3]>) -> usize {
    let before = triangles.len();
    let mut seen: HashMap<[u32; 3], ()> = HashMap::with_capacity(triangles.len());
    triangles.retain(|t| {
        let mut key = *t;
        key.sort_unstable();
        seen.insert(key, ()).is_none()
    });
    before - triangles.len()
}

/// Whether triangle `t` runs along its edge from `a` to `b` (rather than from `b` to `a`).
pub fn runs_from(t: [u32; 3], a: u32, b: u32) -> bool {
    (0..3).any(|k| t[k] == a && t[(k + 1) % 3] == b)
}

/// Turns triangles round so that, in each part connected through manifold edges, neighbours
/// run their shared edge in opposite directions. Each part keeps the winding most of its
/// input faces had, and a closed part is then wound counter-clockwise seen from outside
/// (positive volume). `graph` is the edge graph of `triangles` (unchanged by turning faces).
/// Returns (flipped faces, non-orientable parts).
pub fn orient(positions: &[Vec3], triangles: &mut [[u32; 3]], graph: &EdgeGraph) -> (usize, usize) {
    let edge_of = |a: u32, b: u32| -> Option<usize> {
        let (lo, hi) = (a.min(b), a.max(b));
        graph
            .vertex_edges(lo)
            .iter()
            .map(|&e| e as usize)
            .find(|&e| graph.edges()[e].v == [lo, hi])
    };
    let mut flip = vec![false; triangles.len()];
    let mut visited = vec![false; triangles.len()];
    let mut part = Vec::new();
    let mut queue = std::collections::VecDeque::new();
    let (mut flipped, mut non_orientable) = (0, 0);
    for seed in 0..triangles.len() {
        if visited[seed] {
            continue;
        }
        visited[seed] = true;
        part.clear();
        queue.push_back(seed);
        let (mut conflict, mut closed) = (false, true);
        while let Some(f) = queue.pop_front() {
            part.push(f);
            let t = triangles[f];
            for k in 0..3 {
                let (a, b) = (t[k], t[(k + 1) % 3]);
                let Some(e) = edge_of(a, b) else {
                    continue;
                };
                let edge = &graph.edges()[e];
                if edge.face_count != 2 {
                    closed = false;
                    continue;
                }
                let g = if edge.faces[0] as usize == f {
                    edge.faces[1]
                } else {
                    edge.faces[0]
                } as usize;
                // f runs a→b as input; as oriented it runs a→b unless flipped.
                let f_forward = !flip[f];
                let g_forward = runs_from(triangles[g], a, b) != flip[g];
                if !visited[g] {
                    visited[g] = true;
                    // Once oriented, g must run the edge against f.
                    flip[g] = runs_from(triangles[g], a, b) == f_forward;
                    queue.push_back(g);
                } else if f_forward == g_forward {
                    conflict = true;
                }
            }
        }
        let mut turned = part.iter().filter(|&&f| flip[f]).count();
        // Keep the winding most of the input had.
        if 2 * turned > part.len() {
            for &f in &part {
                flip[f] = !flip[f];
            }
            turned = part.len() - turned;
        }
        if closed && !conflict {
            // Near the part, for precision far from the origin (a closed volume is the same
            // about any point).
            let centre = positions[triangles[seed][0] as usize];
            let volume: f32 = part
                .iter()
                .map(|&f| {
                    let mut t = triangles[f];
                    if flip[f] {
                        t.swap(1, 2);
                    }
                    let [a, b, c] = t.map(|v| positions[v as usize] - centre);
                    a.dot(b.cross(c))
                })
                .sum();
            if volume < 0.0 {
                for &f in &part {
                    flip[f] = !flip[f];
                }
                turned = part.len() - turned;
            }
        }
        flipped += turned;
        non_orientable += usize::from(conflict);
    }
    for (t, &f) in triangles.iter_mut().zip(&flip) {
        if f {
            t.swap(1, 2);
        }
    }
    (flipped, non_orientable)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn graph(t: &[[u32; 3]]) -> EdgeGraph {
        EdgeGraph::build(
            t,
            1 + t.iter().flatten().copied().max().unwrap_or(0) as usize,
        )
    }

    fn tetrahedron() -> (Vec<Vec3>, Vec<[u32; 3]>) {
        let p = vec![Vec3::ZERO, Vec3::X, Vec3::Y, Vec3::Z];
        // Counter-clockwise from outside.
        let t = vec![[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]];
        (p, t)
    }

    #[test]
    fn duplicates_in_any_order_or_winding_are_dropped() {
        let mut t = vec![[0, 1, 2], [1, 2, 0], [2, 1, 0], [0, 1, 3]];
        assert_eq!(drop_duplicate_faces(&mut t), 2);
        assert_eq!(t, vec![[0, 1, 2], [0, 1, 3]]);
    }

    #[test]
    fn a_flipped_face_is_turned_back_and_a_consistent_mesh_is_left_alone() {
        let (p, good) = tetrahedron();
        let mut t = good.clone();
        assert_eq!(orient(&p, &mut t, &graph(&good)), (0, 0));
        assert_eq!(t, good);
        t[2].swap(1, 2);
        let bad = t.clone();
        assert_eq!(orient(&p, &mut t, &graph(&bad)), (1, 0));
        assert_eq!(t, good);
    }

    #[test]
    fn a_closed_mesh_wound_inwards_is_turned_outwards() {
        let (p, good) = tetrahedron();
        let mut t: Vec<[u32; 3]> = good.iter().map(|&[a, b, c]| [a, c, b]).collect();
        let inwards = t.clone();
        assert_eq!(orient(&p, &mut t, &graph(&inwards)), (4, 0));
        assert_eq!(t, good);
    }

    #[test]
    fn an_open_sheet_keeps_the_winding_most_faces_had() {
        // A strip of three triangles, the middle one flipped.
        let p = vec![
            Vec3::ZERO,
            Vec3::X,
            Vec3::Y,
            Vec3::new(1.0, 1.0, 0.0),
            Vec3::new(2.0, 0.0, 0.0),
        ];
        let mut t = vec![[0, 1, 2], [1, 2, 3], [1, 4, 3]];
        let input = t.clone();
        assert_eq!(orient(&p, &mut t, &graph(&input)), (1, 0));
        assert_eq!(t, vec![[0, 1, 2], [1, 3, 2], [1, 4, 3]]);
    }

    #[test]
    fn a_moebius_strip_is_counted_as_non_orientable() {
        // Four quads round a loop with a half twist: the last quad joins the first turned over.
        let p: Vec<Vec3> = (0..8)
            .map(|i| Vec3::new(i as f32, (i % 2) as f32, 0.0))
            .collect();
        let quads = [[0, 1, 2, 3], [2, 3, 4, 5], [4, 5, 6, 7], [6, 7, 1, 0]];
        let mut t: Vec<[u32; 3]> = quads
            .iter()
            .flat_map(|&[a, b, c, d]| [[a, b, c], [b, d, c]])
            .collect();
        let input = t.clone();
        let (_, non_orientable) = orient(&p, &mut t, &graph(&input));
        assert_eq!(non_orientable, 1);
    }
}
