// Plain pass: the baseline renderer, one Lambert-shaded draw per object with a headlight.

struct PlainOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) world: vec3<f32>,
    @location(1) @interpolate(flat) object: u32,
}

@vertex
fn vs_plain(@location(0) position: vec3<f32>, @builtin(instance_index) object: u32) -> PlainOut {
    var out: PlainOut;
    out.clip = objects[object].clip_from_object * vec4<f32>(position, 1.0);
    out.world = (objects[object].world_from_object * vec4<f32>(position, 1.0)).xyz;
    out.object = object;
    return out;
}

@fragment
fn fs_plain(in: PlainOut) -> @location(0) vec4<f32> {
    // Face normal from screen-space derivatives; two-sided, so winding does not matter.
    let n = normalize(cross(dpdx(in.world), dpdy(in.world)));
    let to_eye = normalize(frame_data.eye.xyz - in.world);
    let lambert = abs(dot(n, to_eye));
    return vec4<f32>(encode_output(objects[in.object].colour.rgb * (0.2 + 0.8 * lambert)), 1.0);
}
