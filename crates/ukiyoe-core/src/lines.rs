//! A frame's line art over a whole scene: important edges per object, then the analysis of
//! the reference image (scan → trace → link → strips). Each stage is callable on its own.

use std::time::Instant;

use glam::{Vec2, Vec3};

use crate::camera::{Camera, PixelGrid, Projection, Projector};
use crate::edges::Edge;
use crate::error::{Error, Result};
use crate::frame::{ms_since, Timings};
use crate::hidden::{arc_at_edges, hidden_polylines};
use crate::important::{important_edges, ImportantEdges};
use crate::join::join_meeting_ends;
use crate::link::{link, LinkObject, LinkParams, Polyline, VertexPixels};
use crate::memory::ChainMemory;
use crate::mesh::Mesh;
use crate::scan::{scan, IdImage, VisibleEdges};
use crate::scene::Scene;
use crate::strips::{build_strips, resolution_scale, StripParams, Strips};
use crate::trace::{TraceParams, TracedEdges};

/// One object's important edges for a view, with where its ids start.
#[derive(Debug, Clone, PartialEq)]
pub struct ObjectEdges {
    /// Index of the object in the scene.
    pub object: u32,
    /// Local edge `e` has id `id_offset + e + 1` in the reference image.
    pub id_offset: u32,
    pub important: ImportantEdges,
}

impl ObjectEdges {
    /// Each important edge of `mesh` (this object's) with its global id, in ascending order.
    pub fn with_ids<'a>(&'a self, mesh: &'a Mesh) -> impl Iterator<Item = (u32, &'a Edge)> + 'a {
        let graph = mesh.edges().edges();
        self.important.ids.iter().filter_map(move |&local| {
            Some((self.id_offset + local + 1, graph.get(local as usize)?))
        })
    }
}

/// What the analysis gives back.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct LineArt {
    /// The drawn polylines (those long enough for a ribbon), in output pixels.
    pub polylines: Vec<Polyline>,
    /// Their ribbons; `StripVertex::polyline` indexes `polylines`.
    pub strips: Strips,
}

/// The important edges of every object for `camera`, in scene order.
///
/// Id offsets count the edges of all earlier objects, hidden or not, so ids stay stable when
/// an object is hidden. Hidden objects and objects with lines disabled get no important
/// edges.
pub fn scene_important_edges(scene: &Scene, camera: &Camera) -> Result<Vec<ObjectEdges>> {
    scene.validate()?;
    camera.validate()?;
    let mut id_offset = 0u32;
    let mut out = Vec::with_capacity(scene.objects.len());
    for (index, object) in scene.objects.iter().enumerate() {
        let important = if object.visible && object.lines.enabled {
            important_edges(
                &object.mesh,
                &object.lines.params,
                camera.viewer_in_object(object.transform),
            )
        } else {
            ImportantEdges::default()
        };
        out.push(ObjectEdges {
            object: index as u32,
            id_offset,
            important,
        });
        // Scene::validate caps the total below u32::MAX.
        id_offset += object.mesh.edges().len() as u32;
    }
    Ok(out)
}

/// The largest edge id of the scene (ids run from 1 to this).
pub fn max_edge_id(scene: &Scene) -> u32 {
    let total: u64 = scene
        .objects
        .iter()
        .map(|o| o.mesh.edges().len() as u64)
        .sum();
    total.min(u32::MAX as u64) as u32
}

/// `edges` ordered by id offset, each with its scene object, for the id → object lookup.
fn objects_by_offset<'a>(scene: &Scene, edges: &'a [ObjectEdges]) -> Vec<&'a ObjectEdges> {
    let mut sorted: Vec<&ObjectEdges> = edges
        .iter()
        .filter(|e| (e.object as usize) < scene.objects.len())
        .collect();
    sorted.sort_by_key(|e| (e.id_offset, e.object));
    sorted
}

/// Traces every visible important edge once, in ascending id order, each with its own
/// object's trace parameters, projected into the id image's grid; near each end the pixels of
/// the important edges meeting it there keep it connected (see
/// [`crate::trace::trace_joined_into`]).
pub fn trace_visible(
    scene: &Scene,
    camera: &Camera,
    edges: &[ObjectEdges],
    ids: &IdImage,
    visible: &VisibleEdges,
) -> TracedEdges {
    let sorted = objects_by_offset(scene, edges);
    let projectors: Vec<Projector> = sorted
        .iter()
        .map(|e| {
            Projector::new(
                camera,
                scene.objects[e.object as usize].transform,
                ids.grid(),
            )
        })
        .collect();
    let mut traced = TracedEdges::new();
    let mut end_ids: [Vec<u32>; 2] = [Vec::new(), Vec::new()];
    for &id in visible.ids() {
        let after = sorted.partition_point(|e| e.id_offset < id);
        let Some(k) = after.checked_sub(1) else {
            continue;
        };
        let object_edges = sorted[k];
        let object = &scene.objects[object_edges.object as usize];
        let local = id - object_edges.id_offset - 1;
        if !object_edges.important.contains(local) {
            continue;
        }
        let Some(edge) = object.mesh.edges().edges().get(local as usize) else {
            continue;
        };
        let positions = object.mesh.positions();
        let [a, b] = edge.v.map(|v| positions[v as usize]);
        if let Some(projected) = projectors[k].project_edge(a, b) {
            // The important edges meeting this one at each end.
            for (ends, &v) in end_ids.iter_mut().zip(&edge.v) {
                ends.clear();
                ends.extend(
                    object
                        .mesh
                        .edges()
                        .vertex_edges(v)
                        .iter()
                        .filter(|&&x| x != local && object_edges.important.contains(x))
                        .map(|&x| object_edges.id_offset + x + 1),
                );
            }
            traced.trace_joined(
                ids,
                id,
                &projected,
                TraceParams::from(&object.lines.params),
                [&end_ids[0], &end_ids[1]],
            );
        }
    }
    traced
}

/// Links traced edges into polylines (pixels of `grid`, the id image's), each object with its
/// own params, following edges shorter than a pixel by their projection, then joins outline
/// pieces that meet on screen (see [`crate::join`]). With `memory`, each
/// object's chains of the previous frame seed and steer the linking (see [`link`]); without,
/// it depends on scene and camera alone.
pub fn link_traced(
    scene: &Scene,
    camera: &Camera,
    edges: &[ObjectEdges],
    traced: &TracedEdges,
    visible: &VisibleEdges,
    grid: PixelGrid,
    memory: Option<&ChainMemory>,
) -> Vec<Polyline> {
    let objects: Vec<LinkObject> = edges
        .iter()
        .filter_map(|e| {
            let index = e.object as usize;
            let object = scene.objects.get(index)?;
            Some(LinkObject {
                object: e.object,
                graph: object.mesh.edges(),
                important: &e.important,
                id_offset: e.id_offset,
                params: LinkParams::from(&object.lines.params),
                vertices: Some(VertexPixels {
                    positions: object.mesh.positions(),
                    projector: Projector::new(camera, object.transform, grid),
                }),
                previous: memory.map(|m| m.chains_for(index, object)),
            })
        })
        .collect();
    let mut linked = link(&objects, traced, visible);
    join_meeting_ends(&objects, &mut linked);
    linked
}

/// Polylines moved from `reference` to `output` pixels (x and y scaled separately), in place.
pub fn scale_polylines(
    mut polylines: Vec<Polyline>,
    reference: PixelGrid,
    output: PixelGrid,
) -> Vec<Polyline> {
    let scale = resolution_scale(reference, output);
    if scale != Vec2::ONE {
        for q in polylines.iter_mut().flat_map(|p| &mut p.points) {
            *q *= scale;
        }
    }
    polylines
}

/// Ribbons of polylines in `reference` pixels, built in `output` pixels with each object's
/// stroke width, minimum length and scale limit.
pub fn line_strips(
    scene: &Scene,
    polylines: &[Polyline],
    reference: PixelGrid,
    output: PixelGrid,
) -> Strips {
    let params: Vec<StripParams> = scene
        .objects
        .iter()
        .map(|o| StripParams {
            hidden_width_scale: o.lines.hidden.width_scale,
            ..StripParams::from(&o.lines.params)
        })
        .collect();
    build_strips(polylines, reference, output, &params)
}

/// Drops the polylines that got no ribbon (too short to draw), renumbering the ribbons'
/// polyline indices to match.
fn keep_drawn(polylines: &mut Vec<Polyline>, strips: &mut Strips) {
    let mut index = vec![None; polylines.len()];
    for v in &strips.vertices {
        if let Some(slot) = index.get_mut(v.polyline as usize) {
            *slot = Some(0u32);
        }
    }
    for (kept, slot) in index.iter_mut().flatten().enumerate() {
        *slot = kept as u32;
    }
    for v in &mut strips.vertices {
        if let Some(Some(i)) = index.get(v.polyline as usize) {
            v.polyline = *i;
        }
    }
    let mut k = 0;
    polylines.retain(|_| {
        k += 1;
        index[k - 1].is_some()
    });
}

/// Important edges, scan and trace, one after another: what every later stage starts from
/// (`ukiyoe.stages.trace` and `link` run the paper's stages one by one through these).
pub fn traced_stages(
    scene: &Scene,
    camera: &Camera,
    ids: &IdImage,
) -> Result<(Vec<ObjectEdges>, VisibleEdges, TracedEdges)> {
    let edges = scene_important_edges(scene, camera)?;
    let visible = scan(ids, max_edge_id(scene));
    let traced = trace_visible(scene, camera, &edges, ids, &visible);
    Ok((edges, visible, traced))
}

/// [`traced_stages`] then the stateless link: polylines in the id image's pixels, with their
/// edges' kinds.
pub fn linked_stages(scene: &Scene, camera: &Camera, ids: &IdImage) -> Result<Vec<Polyline>> {
    let (edges, visible, traced) = traced_stages(scene, camera, ids)?;
    let mut polylines = link_traced(scene, camera, &edges, &traced, &visible, ids.grid(), None);
    assign_edge_kinds(&mut polylines, &edges);
    Ok(polylines)
}

/// `edges` by scene object index, so that per-polyline lookups cost the same for one object
/// as for thousands ([`analyse`] refuses an object listed twice).
pub(crate) fn by_object(edges: &[ObjectEdges]) -> Vec<Option<&ObjectEdges>> {
    let count = edges
        .iter()
        .map(|e| e.object as usize + 1)
        .max()
        .unwrap_or(0);
    let mut of = vec![None; count];
    for e in edges {
        of[e.object as usize].get_or_insert(e);
    }
    of
}

/// Gives each polyline its edges' kind flags this frame (from `edges`, the frame's important
/// edges), which choose the stroke's width by kind.
pub fn assign_edge_kinds(polylines: &mut [Polyline], edges: &[ObjectEdges]) {
    let edges_of = by_object(edges);
    for p in polylines {
        let Some(&Some(e)) = edges_of.get(p.object as usize) else {
            continue;
        };
        p.edge_kinds = p
            .edges
            .iter()
            .map(|&id| {
                let local = id.wrapping_sub(e.id_offset).wrapping_sub(1);
                e.important.flags.get(local as usize).copied().unwrap_or(0)
            })
            .collect();
    }
}

/// Gives each polyline of an object whose stroke weight varies with depth (see
/// [`crate::style::StrokeWeight::depth_factors`]) its per-point width factors: the view depth
/// of each point, interpolated along its edge as the projection does (1 / depth linearly on
/// screen for a perspective camera), placed between the object's nearest and farthest depth.
/// `polylines` are in `output` pixels.
pub fn assign_depth_widths(
    scene: &Scene,
    camera: &Camera,
    edges: &[ObjectEdges],
    output: PixelGrid,
    polylines: &mut [Polyline],
) {
    let forward = (camera.target - camera.eye).normalize_or_zero();
    let perspective = matches!(camera.projection, Projection::Perspective { .. });
    let edges_of = by_object(edges);
    for p in polylines {
        let (Some(object), Some(&Some(e))) = (
            scene.objects.get(p.object as usize),
            edges_of.get(p.object as usize),
        ) else {
            continue;
        };
        let weight = &object.lines.weight;
        if !weight.by_depth() {
            continue;
        }
        let depth_of = |world: Vec3| (world - camera.eye).dot(forward);
        let centre = depth_of(object.world_centre());
        let radius = object.world_radius().max(f32::MIN_POSITIVE);
        let [near_factor, far_factor] = weight.depth_factors;
        let factor = |depth: f32| {
            let t = ((depth - (centre - radius)) / (2.0 * radius)).clamp(0.0, 1.0);
            near_factor + (far_factor - near_factor) * t
        };
        let projector = Projector::new(camera, object.transform, output);
        let positions = object.mesh.positions();
        let graph = object.mesh.edges().edges();
        let mut factors = vec![factor(centre); p.points.len()];
        for (&id, span) in p.edges.iter().zip(&p.edge_spans) {
            let local = id.wrapping_sub(e.id_offset).wrapping_sub(1);
            let Some(edge) = graph.get(local as usize) else {
                continue;
            };
            let ends = edge.v.map(|v| {
                let position = positions[v as usize];
                let world = object.transform.transform_point3(position);
                Some((
                    projector.project_point(position)?.truncate(),
                    depth_of(world),
                ))
            });
            let [Some((a, da)), Some((b, db))] = ends else {
                continue;
            };
            let length_sq = a.distance_squared(b);
            for j in span[0].min(span[1])..=span[0].max(span[1]) {
                let Some(q) = p.points.get(j as usize) else {
                    continue;
                };
                let t = if length_sq > 0.0 {
                    ((*q - a).dot(b - a) / length_sq).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                let depth = if perspective && da > 0.0 && db > 0.0 {
                    1.0 / ((1.0 - t) / da + t / db)
                } else {
                    da + (db - da) * t
                };
                factors[j as usize] = factor(depth);
            }
        }
        p.width_factors = factors;
    }
}

/// The whole analysis of a reference image `ids` rendered from `scene` and `camera` with the
/// ids of `edges` (from [`scene_important_edges`]), for an output image of `output` pixels.
///
/// With `memory` (the chains of the frame before), linking is seeded and steered by it,
/// strokes keep their ids and brush coordinates, and the memory then holds this frame's
/// chains; without, the result depends on scene and camera alone (stroke ids count from 1).
/// Fills `timings.scan`, `trace`, `link` (with the chain memory) and `strips` in
/// milliseconds.
pub fn analyse(
    scene: &Scene,
    camera: &Camera,
    edges: &[ObjectEdges],
    ids: &IdImage,
    output: PixelGrid,
    memory: Option<&mut ChainMemory>,
    timings: &mut Timings,
) -> Result<LineArt> {
    scene.validate()?;
    camera.validate()?;
    analyse_validated(scene, camera, edges, ids, output, memory, timings)
}

/// [`analyse`] of a scene and camera validated already, as [`scene_important_edges`] does for
/// the renderer's frame: checking thousands of objects' styles once a frame is enough.
pub(crate) fn analyse_validated(
    scene: &Scene,
    camera: &Camera,
    edges: &[ObjectEdges],
    ids: &IdImage,
    output: PixelGrid,
    memory: Option<&mut ChainMemory>,
    timings: &mut Timings,
) -> Result<LineArt> {
    PixelGrid::output(output.width, output.height)?;
    if edges.len() != scene.objects.len() {
        return Err(Error::param(
            "edges",
            format!("{} objects", edges.len()),
            format!("one per scene object ({})", scene.objects.len()),
        ));
    }
    let mut listed = vec![false; scene.objects.len()];
    for e in edges {
        let Some(object) = scene.objects.get(e.object as usize) else {
            return Err(Error::param(
                "edges",
                format!("object {}", e.object),
                "a scene object",
            ));
        };
        if std::mem::replace(&mut listed[e.object as usize], true) {
            return Err(Error::param(
                "edges",
                format!("object {} twice", e.object),
                "each scene object once",
            ));
        }
        let count = object.mesh.edges().len();
        if !(e.important.flags.is_empty() || e.important.flags.len() == count) {
            return Err(Error::param(
                "edges",
                format!("{} flags for object {}", e.important.flags.len(), e.object),
                format!("{count}, one per mesh edge"),
            ));
        }
    }

    let start = Instant::now();
    let visible = scan(ids, max_edge_id(scene));
    timings.scan = ms_since(start);

    let start = Instant::now();
    let traced = trace_visible(scene, camera, edges, ids, &visible);
    timings.trace = ms_since(start);

    let start = Instant::now();
    let coherent = memory.is_some();
    let mut fresh = ChainMemory::default();
    let memory = memory.unwrap_or(&mut fresh);
    let reference_polylines = link_traced(
        scene,
        camera,
        edges,
        &traced,
        &visible,
        ids.grid(),
        coherent.then_some(&*memory),
    );
    let mut polylines = scale_polylines(reference_polylines, ids.grid(), output);
    let vertices: Vec<VertexPixels> = scene
        .objects
        .iter()
        .map(|o| VertexPixels {
            positions: o.mesh.positions(),
            projector: Projector::new(camera, o.transform, output),
        })
        .collect();
    memory.carry(
        scene,
        edges,
        &|o, v| vertices.get(o)?.pixel(v),
        &mut polylines,
    );
    assign_edge_kinds(&mut polylines, edges);
    timings.link = ms_since(start);

    let start = Instant::now();
    let mut hidden = scale_polylines(
        hidden_polylines(scene, camera, edges, ids, &traced),
        ids.grid(),
        output,
    );
    assign_edge_kinds(&mut hidden, edges);
    let first = memory.take_ids(hidden.len());
    for (k, p) in hidden.iter_mut().enumerate() {
        p.id = first + k as u64;
        p.edge_arc_px = arc_at_edges(p);
    }
    polylines.append(&mut hidden);
    timings.hidden = ms_since(start);

    let start = Instant::now();
    assign_depth_widths(scene, camera, edges, output, &mut polylines);
    // Already in output pixels.
    let mut strips = line_strips(scene, &polylines, output, output);
    keep_drawn(&mut polylines, &mut strips);
    memory.set_drawn(polylines.iter().map(|p| p.id));
    // The offset is the memory's word to the strips stage, not part of the stroke.
    for p in &mut polylines {
        p.min_length_offset_px = 0.0;
    }
    timings.strips = ms_since(start);

    Ok(LineArt { polylines, strips })
}

#[cfg(test)]
mod tests {
    use std::sync::Arc;

    use glam::{Mat4, Vec2, Vec3};

    use super::*;
    use crate::camera::Projection;
    use crate::important::{kind, ImportantEdges};
    use crate::mesh::Mesh;
    use crate::scene::Object;
    use crate::trace::testing::paint_line;

    /// A 2 × 2 square in the z = 0 plane: four boundary edges and one diagonal.
    fn square() -> Arc<Mesh> {
        let p = [[-1., -1., 0.], [1., -1., 0.], [1., 1., 0.], [-1., 1., 0.]];
        Arc::new(Mesh::new(&p, &[[0, 1, 2], [0, 2, 3]]).unwrap())
    }

    fn front_camera() -> Camera {
        Camera::look_at(
            Vec3::new(0.0, 0.0, 5.0),
            Vec3::ZERO,
            Vec3::Y,
            Projection::Perspective { fov_y_deg: 45.0 },
            0.1,
            100.0,
        )
        .unwrap()
    }

    /// Two squares side by side, corners at 90° (so linking needs a wide angle).
    fn two_squares() -> Scene {
        let mut left = Object::new(square());
        left.transform = Mat4::from_translation(Vec3::new(-1.2, 0.0, 0.0));
        left.lines.params.max_link_angle_deg = 100.0;
        let mut right = Object::new(square());
        right.transform = Mat4::from_translation(Vec3::new(1.2, 0.0, 0.0));
        right.lines.params.max_link_angle_deg = 100.0;
        Scene {
            objects: vec![left, right],
            lights: vec![],
        }
    }

    /// The id image of the scene's important edges, drawn without occlusion.
    fn reference(
        scene: &Scene,
        camera: &Camera,
        edges: &[ObjectEdges],
        grid: PixelGrid,
    ) -> IdImage {
        let mut ids = vec![0u32; (grid.width * grid.height) as usize];
        for e in edges {
            let object = &scene.objects[e.object as usize];
            let projector = Projector::new(camera, object.transform, grid);
            for &local in &e.important.ids {
                let edge = object.mesh.edges().edges()[local as usize];
                let [a, b] = edge.v.map(|v| object.mesh.positions()[v as usize]);
                let p = projector.project_edge(a, b).unwrap();
                paint_line(
                    &mut ids,
                    grid.width,
                    p.p[0],
                    p.p[1],
                    e.id_offset + local + 1,
                );
            }
        }
        IdImage::new(grid.width, grid.height, ids).unwrap()
    }

    const REFERENCE: PixelGrid = PixelGrid {
        width: 160,
        height: 90,
    };
    const OUTPUT: PixelGrid = PixelGrid {
        width: 320,
        height: 270,
    };

    #[test]
    fn important_edges_are_per_object_with_stable_offsets() {
        let mut scene = two_squares();
        let edges = scene_important_edges(&scene, &front_camera()).unwrap();
        assert_eq!(edges.len(), 2);
        assert_eq!((edges[0].object, edges[0].id_offset), (0, 0));
        assert_eq!((edges[1].object, edges[1].id_offset), (1, 5));
        assert_eq!(edges[0].important.ids.len(), 4);
        // Hiding or disabling keeps the offsets and empties the edges.
        scene.objects[0].visible = false;
        scene.objects[1].lines.enabled = false;
        let edges = scene_important_edges(&scene, &front_camera()).unwrap();
        assert_eq!(edges[1].id_offset, 5);
        assert!(edges.iter().all(|e| e.important.ids.is_empty()));
        assert_eq!(max_edge_id(&scene), 10);
        // Bad input is refused.
        scene.objects[0].lines.params.scale_limit = 0.0;
        assert!(scene_important_edges(&scene, &front_camera()).is_err());
        let mut camera = front_camera();
        camera.near = -1.0;
        assert!(scene_important_edges(&two_squares(), &camera).is_err());
    }

    #[test]
    fn analyse_refuses_edges_that_do_not_list_each_object_once() {
        let scene = two_squares();
        let camera = front_camera();
        let edges = scene_important_edges(&scene, &camera).unwrap();
        let ids = reference(&scene, &camera, &edges, REFERENCE);
        let refusal = |edges: &[ObjectEdges]| {
            let mut timings = Timings::default();
            match analyse(&scene, &camera, edges, &ids, OUTPUT, None, &mut timings) {
                Err(Error::InvalidParam { name, value, .. }) => (name, value),
                other => panic!("{:?}", other.map(|art| art.polylines.len())),
            }
        };
        let twice = [edges[0].clone(), edges[0].clone()];
        assert_eq!(refusal(&twice), ("edges", "object 0 twice".into()));
        let mut elsewhere = edges.clone();
        elsewhere[1].object = 2;
        assert_eq!(refusal(&elsewhere), ("edges", "object 2".into()));
        assert_eq!(refusal(&edges[..1]), ("edges", "1 objects".into()));
        // Listed in another order, the objects are still each found.
        let reversed = [edges[1].clone(), edges[0].clone()];
        let mut timings = Timings::default();
        let art = analyse(&scene, &camera, &reversed, &ids, OUTPUT, None, &mut timings).unwrap();
        assert_eq!(art.polylines.len(), 2);
    }

    #[test]
    fn analyse_links_each_square_into_one_closed_stroke() {
        let scene = two_squares();
        let camera = front_camera();
        let edges = scene_important_edges(&scene, &camera).unwrap();
        let ids = reference(&scene, &camera, &edges, REFERENCE);
        let mut timings = Timings::default();
        let art = analyse(&scene, &camera, &edges, &ids, OUTPUT, None, &mut timings).unwrap();
        assert_eq!(art.polylines.len(), 2, "{:?}", art.polylines);
        for (k, line) in art.polylines.iter().enumerate() {
            assert_eq!(line.object, k as u32);
            assert_eq!(line.edges.len(), 4);
            assert_eq!(line.points.len(), 5);
            assert!(line.points[0].distance(line.points[4]) < 1e-3);
            for p in &line.points {
                assert!(
                    p.x >= 0.0 && p.y >= 0.0 && p.x < 320.0 && p.y < 270.0,
                    "{p}"
                );
            }
        }
        // Output pixels: the reference is scaled by (2, 3).
        let scale = Vec2::new(2.0, 3.0);
        let projector = Projector::new(&camera, scene.objects[0].transform, REFERENCE);
        let corner = projector
            .project_point(Vec3::new(-1.0, -1.0, 0.0))
            .unwrap()
            .truncate();
        assert!(art.polylines[0]
            .points
            .iter()
            .any(|p| p.distance(corner * scale) < 1e-3));
        // Four segments of two triangles each, per square.
        assert_eq!(art.strips.indices.len(), 2 * 4 * 6);
        assert!(timings.scan >= 0.0 && timings.trace >= 0.0);
        assert!(timings.link >= 0.0 && timings.strips >= 0.0);
    }

    #[test]
    fn stages_one_by_one_match_analyse() {
        let scene = two_squares();
        let camera = front_camera();
        let edges = scene_important_edges(&scene, &camera).unwrap();
        let ids = reference(&scene, &camera, &edges, REFERENCE);
        let visible = scan(&ids, max_edge_id(&scene));
        assert_eq!(visible.len(), 8);
        let traced = trace_visible(&scene, &camera, &edges, &ids, &visible);
        assert_eq!(traced.ids(), visible.ids());
        let mut linked = link_traced(&scene, &camera, &edges, &traced, &visible, ids.grid(), None);
        assign_edge_kinds(&mut linked, &edges);
        let strips = line_strips(&scene, &linked, ids.grid(), OUTPUT);
        let scaled = scale_polylines(linked, ids.grid(), OUTPUT);
        let art = analyse(
            &scene,
            &camera,
            &edges,
            &ids,
            OUTPUT,
            None,
            &mut Timings::default(),
        )
        .unwrap();
        // Without memory, the chain memory stage only numbers the strokes and measures them.
        assert_eq!(scaled.len(), art.polylines.len());
        for (k, (a, b)) in scaled.iter().zip(&art.polylines).enumerate() {
            assert_eq!((&a.points, &a.edges), (&b.points, &b.edges));
            assert_eq!((b.id, b.arc_origin_px), (k as u64 + 1, 0.0));
            assert_eq!(b.edge_arc_px.len(), b.edges.len());
        }
        assert_eq!(strips, art.strips);
    }

    #[test]
    fn the_default_angle_limit_breaks_square_corners() {
        let mut scene = two_squares();
        for o in &mut scene.objects {
            o.lines.params.max_link_angle_deg = 60.0;
        }
        let camera = front_camera();
        let edges = scene_important_edges(&scene, &camera).unwrap();
        let ids = reference(&scene, &camera, &edges, REFERENCE);
        let art = analyse(
            &scene,
            &camera,
            &edges,
            &ids,
            OUTPUT,
            None,
            &mut Timings::default(),
        )
        .unwrap();
        assert_eq!(art.polylines.len(), 8);
    }

    #[test]
    fn mismatched_edges_are_refused() {
        let scene = two_squares();
        let camera = front_camera();
        let edges = scene_important_edges(&scene, &camera).unwrap();
        let ids = reference(&scene, &camera, &edges, REFERENCE);
        let mut t = Timings::default();
        assert!(analyse(&scene, &camera, &edges[..1], &ids, OUTPUT, None, &mut t).is_err());
        let mut wrong = edges.clone();
        wrong[1].object = 9;
        assert!(analyse(&scene, &camera, &wrong, &ids, OUTPUT, None, &mut t).is_err());
        let mut wrong = edges.clone();
        wrong[0].important.flags.push(1);
        assert!(analyse(&scene, &camera, &wrong, &ids, OUTPUT, None, &mut t).is_err());
        let empty = PixelGrid {
            width: 0,
            height: 10,
        };
        assert!(analyse(&scene, &camera, &edges, &ids, empty, None, &mut t).is_err());
        // The stage functions skip what they cannot place instead of failing.
        let visible = scan(&ids, max_edge_id(&scene));
        let traced = trace_visible(&scene, &camera, &wrong[..1], &ids, &visible);
        assert_eq!(traced.len(), 4);
    }

    #[test]
    fn each_polyline_takes_the_kinds_of_its_own_objects_edges_in_any_order() {
        let edges: Vec<ObjectEdges> = [(0, 0, kind::SILHOUETTE), (1, 4, kind::CREASE)]
            .into_iter()
            .rev()
            .map(|(object, id_offset, flag)| ObjectEdges {
                object,
                id_offset,
                important: ImportantEdges {
                    ids: vec![0, 1, 2, 3],
                    kinds: vec![flag; 4],
                    flags: vec![flag; 4],
                },
            })
            .collect();
        let line = |object: u32, ids: Vec<u32>| Polyline {
            object,
            edges: ids,
            ..Polyline::default()
        };
        let mut polylines = vec![line(1, vec![5, 6]), line(0, vec![1]), line(2, vec![1])];
        assign_edge_kinds(&mut polylines, &edges);
        assert_eq!(polylines[0].edge_kinds, vec![kind::CREASE; 2]);
        assert_eq!(polylines[1].edge_kinds, vec![kind::SILHOUETTE]);
        // An object without important edges this frame keeps none.
        assert!(polylines[2].edge_kinds.is_empty());
    }
}
