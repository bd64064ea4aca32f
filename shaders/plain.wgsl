// Plain pass: the baseline renderer, every object Lambert-shaded with a headlight.

// An object drawn alone has its values at a dynamic offset; a run of objects sharing a mesh
// reads the array, as in the colour pass. Each entry point uses one of the two.
@group(1) @binding(0) var<uniform> object_data: ObjectUniforms;
@group(1) @binding(0) var<storage, read> objects: array<ObjectUniforms>;

struct PlainOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) world: vec3<f32>,
}

struct InstancedPlainOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) world: vec3<f32>,
    @location(1) @interpolate(flat) object: u32,
}

fn plain_vertex(position: vec3<f32>, o: ObjectUniforms) -> PlainOut {
    var out: PlainOut;
    out.clip = o.clip_from_object * vec4<f32>(position, 1.0);
    out.world = (o.world_from_object * vec4<f32>(position, 1.0)).xyz;
    return out;
}

// Face normal from screen-space derivatives; two-sided, so winding does not matter.
fn plain_shade(world: vec3<f32>, colour: vec3<f32>) -> vec4<f32> {
    let n = normalize(cross(dpdx(world), dpdy(world)));
    let to_eye = normalize(frame_data.eye.xyz - world);
    let lambert = abs(dot(n, to_eye));
    return vec4<f32>(encode_output(colour * (0.2 + 0.8 * lambert)), 1.0);
}

@vertex
fn vs_plain(@location(0) position: vec3<f32>) -> PlainOut {
    return plain_vertex(position, object_data);
}

@fragment
fn fs_plain(in: PlainOut) -> @location(0) vec4<f32> {
    return plain_shade(in.world, object_data.colour.rgb);
}

// `object` is the instance's entry of the draw order (a per-instance attribute).
@vertex
fn vs_plain_instanced(
    @location(0) position: vec3<f32>,
    @location(1) object: u32,
) -> InstancedPlainOut {
    let out = plain_vertex(position, objects[object]);
    return InstancedPlainOut(out.clip, out.world, object);
}

@fragment
fn fs_plain_instanced(in: InstancedPlainOut) -> @location(0) vec4<f32> {
    return plain_shade(in.world, objects[in.object].colour.rgb);
}
