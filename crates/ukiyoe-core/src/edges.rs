//! The welded edge graph: unique undirected edges, their faces, and each vertex's edges.

/// Marks a missing face in [`Edge::faces`].
pub const NO_FACE: u32 = u32::MAX;

/// One undirected edge between welded vertices `v[0] < v[1]`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Edge {
    pub v: [u32; 2],
    /// The first two adjacent faces; [`NO_FACE`] where there are fewer.
    pub faces: [u32; 2],
    /// How many faces share this edge. Anything but 2 makes it a boundary.
    pub face_count: u32,
    /// Whether its first two faces run it in opposite directions, as neighbours wound alike
    /// do. Only across a seam of a non-orientable surface (see [`crate::repair`]) do they
    /// not: there one face's normal is turned round before the two are compared.
    pub wound_alike: bool,
}

impl Edge {
    /// Fewer than two faces, or more than two (non-manifold): drawn as a boundary.
    pub fn is_boundary(&self) -> bool {
        self.face_count != 2
    }

    /// The end that is not `v`, if `v` is an end.
    pub fn other(&self, v: u32) -> Option<u32> {
        match v {
            _ if v == self.v[0] => Some(self.v[1]),
            _ if v == self.v[1] => Some(self.v[0]),
            _ => None,
        }
    }
}

/// Per vertex, the smallest vertex joined to it through `edges` (a union-find, each root the
/// smallest of its set).
fn connected_parts(edges: &[Edge], vertex_count: usize) -> Vec<u32> {
    let mut parent: Vec<u32> = (0..vertex_count as u32).collect();
    fn root(parent: &mut [u32], mut v: u32) -> u32 {
        while parent[v as usize] != v {
            let up = parent[parent[v as usize] as usize];
            parent[v as usize] = up;
            v = up;
        }
        v
    }
    for e in edges {
        let (a, b) = (root(&mut parent, e.v[0]), root(&mut parent, e.v[1]));
        parent[a.max(b) as usize] = a.min(b);
    }
    (0..vertex_count as u32)
        .map(|v| root(&mut parent, v))
        .collect()
}

/// Edges sorted by `(v0, v1)`, with vertex → incident edges in ascending edge order.
#[derive(Debug, Clone)]
pub struct EdgeGraph {
    edges: Vec<Edge>,
    vertex_offsets: Vec<u32>,
    vertex_edges: Vec<u32>,
    /// Per vertex: the smallest vertex of its connected part.
    parts: Vec<u32>,
}

impl EdgeGraph {
    /// Builds the graph of `triangles` over `vertex_count` vertices.
    pub fn build(triangles: &[[u32; 3]], vertex_count: usize) -> Self {
        // (low vertex, high vertex, face, whether the face runs it from low to high).
        let mut half: Vec<(u32, u32, u32, bool)> = Vec::with_capacity(triangles.len() * 3);
        for (f, t) in triangles.iter().enumerate() {
            for (a, b) in [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])] {
                half.push((a.min(b), a.max(b), f as u32, a < b));
            }
        }
        half.sort_unstable();
        let mut edges: Vec<Edge> = Vec::with_capacity(half.len() / 2 + 1);
        let mut first_forward = false;
        for (a, b, f, forward) in half {
            match edges.last_mut() {
                Some(e) if e.v == [a, b] => {
                    if e.face_count == 1 {
                        e.faces[1] = f;
                        e.wound_alike = forward != first_forward;
                    }
                    e.face_count += 1;
                }
                _ => {
                    first_forward = forward;
                    edges.push(Edge {
                        v: [a, b],
                        faces: [f, NO_FACE],
                        face_count: 1,
                        wound_alike: true,
                    })
                }
            }
        }

        let mut vertex_offsets = vec![0u32; vertex_count + 1];
        for e in &edges {
            vertex_offsets[e.v[0] as usize + 1] += 1;
            vertex_offsets[e.v[1] as usize + 1] += 1;
        }
        for i in 0..vertex_count {
            vertex_offsets[i + 1] += vertex_offsets[i];
        }
        let mut fill = vertex_offsets.clone();
        let mut vertex_edges = vec![0u32; edges.len() * 2];
        // Edges are visited in ascending id, so each vertex's list comes out sorted.
        for (id, e) in edges.iter().enumerate() {
            for v in e.v {
                vertex_edges[fill[v as usize] as usize] = id as u32;
                fill[v as usize] += 1;
            }
        }
        let parts = connected_parts(&edges, vertex_count);
        Self {
            edges,
            vertex_offsets,
            vertex_edges,
            parts,
        }
    }

    /// The connected part of vertex `v` (named by its smallest vertex), if it is a vertex.
    pub fn part(&self, v: u32) -> Option<u32> {
        self.parts.get(v as usize).copied()
    }

    /// All edges; an edge's index is its local id.
    pub fn edges(&self) -> &[Edge] {
        &self.edges
    }

    /// Number of edges.
    pub fn len(&self) -> usize {
        self.edges.len()
    }

    /// True when there are no edges.
    pub fn is_empty(&self) -> bool {
        self.edges.is_empty()
    }

    /// Ids of the edges at vertex `v`, ascending.
    pub fn vertex_edges(&self, v: u32) -> &[u32] {
        let v = v as usize;
        if v + 1 >= self.vertex_offsets.len() {
            return &[];
        }
        &self.vertex_edges[self.vertex_offsets[v] as usize..self.vertex_offsets[v + 1] as usize]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::tests::unwelded_cube;

    #[test]
    fn cube_has_18_manifold_edges() {
        let cube = unwelded_cube();
        let g = cube.edges();
        assert_eq!(g.len(), 18);
        assert!(g
            .edges()
            .iter()
            .all(|e| e.face_count == 2 && !e.is_boundary()));
        let degree: usize = (0..8).map(|v| g.vertex_edges(v).len()).sum();
        assert_eq!(degree, 36);
    }

    #[test]
    fn adjacency_is_sorted_and_consistent() {
        let cube = unwelded_cube();
        let g = cube.edges();
        for v in 0..8u32 {
            let list = g.vertex_edges(v);
            assert!(list.windows(2).all(|w| w[0] < w[1]));
            assert!(list
                .iter()
                .all(|&e| g.edges()[e as usize].other(v).is_some()));
        }
        assert!(g.vertex_edges(99).is_empty());
    }

    #[test]
    fn non_manifold_fan_edges_are_boundaries() {
        // Three triangles share edge (0, 1).
        let g = EdgeGraph::build(&[[0, 1, 2], [1, 0, 3], [0, 1, 4]], 5);
        let shared = g.edges().iter().find(|e| e.v == [0, 1]).unwrap();
        assert_eq!(shared.face_count, 3);
        assert!(shared.is_boundary());
    }

    #[test]
    fn open_quad_has_four_boundaries_and_one_inner_edge() {
        let g = EdgeGraph::build(&[[0, 1, 2], [0, 2, 3]], 4);
        assert_eq!(g.len(), 5);
        assert_eq!(g.edges().iter().filter(|e| e.is_boundary()).count(), 4);
    }
}
