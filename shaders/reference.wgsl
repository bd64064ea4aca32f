// Reference pass (DESIGN.md, lines step 2): the biased depth of every visible mesh (drawn
// here, or at reference scale 1 by the colour pass beside its own: render/renderer.rs); then
// every important edge as a line carrying its id into an R32Uint target where it is not
// behind that depth, so hidden parts of edges are not drawn. 0 stays background.

// Every object's values, indexed by the instance (one draw a run of objects sharing a mesh)
// or by a vertex's object index (all edges, all strokes of a brush in one draw).
@group(1) @binding(0) var<storage, read> objects: array<ObjectUniforms>;
// The biased depth (`reference_depth` in common.wgsl), 1 where no face is.
@group(2) @binding(0) var biased_depth: texture_2d<f32>;

@vertex
fn vs_depth(
    @location(0) position: vec3<f32>,
    @builtin(instance_index) object: u32,
) -> @builtin(position) vec4<f32> {
    return objects[object].reference_clip_from_object * vec4<f32>(position, 1.0);
}

@fragment
fn fs_depth(@builtin(position) fragment: vec4<f32>) -> @location(0) f32 {
    return reference_depth(fragment);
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

// The depth test, by hand: WebGPU has no depth bias for lines, so the faces' bias lives in a
// colour target. Where edges overlap, the last drawn wins, as with no depth writes.
@fragment
fn fs_edge(in: EdgeOut) -> @location(0) u32 {
    if in.clip.z > textureLoad(biased_depth, vec2<i32>(in.clip.xy), 0).r {
        discard;
    }
    return in.id;
}
