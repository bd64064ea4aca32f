// Reference pass (DESIGN.md, lines step 2): every visible mesh for depth only, pushed away by the
// pipeline's depth bias; then every important edge as a line carrying its id into an R32Uint
// target, depth-tested so hidden parts of edges are not drawn. 0 stays background.

// Every object's values, indexed by the instance (one draw a run of objects sharing a mesh)
// or by a vertex's object index (all edges, all strokes of a brush in one draw).
@group(1) @binding(0) var<storage, read> objects: array<ObjectUniforms>;

@vertex
fn vs_depth(
    @location(0) position: vec3<f32>,
    @builtin(instance_index) object: u32,
) -> @builtin(position) @invariant vec4<f32> {
    return objects[object].reference_clip_from_object * vec4<f32>(position, 1.0);
}

struct EdgeOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) @interpolate(flat) id: u32,
}

// Two vertices per important edge (a line list), both with the edge's id and its object's
// index, so all objects' edges are one draw.
@vertex
fn vs_edge(
    @location(0) position: vec3<f32>,
    @location(1) id: u32,
    @location(2) object: u32,
) -> EdgeOut {
    var out: EdgeOut;
    out.clip = objects[object].reference_clip_from_object * vec4<f32>(position, 1.0);
    out.id = id;
    return out;
}

@fragment
fn fs_edge(in: EdgeOut) -> @location(0) u32 {
    return in.id;
}
