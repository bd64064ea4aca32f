// Plain pass: the baseline renderer, one Lambert-shaded draw per object with a headlight.

// One object a draw, its values at a dynamic offset, as the colour pass draws an object alone.
@group(1) @binding(0) var<uniform> object_data: ObjectUniforms;

struct PlainOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) world: vec3<f32>,
}

@vertex
fn vs_plain(@location(0) position: vec3<f32>) -> PlainOut {
    var out: PlainOut;
    out.clip = object_data.clip_from_object * vec4<f32>(position, 1.0);
    out.world = (object_data.world_from_object * vec4<f32>(position, 1.0)).xyz;
    return out;
}

@fragment
fn fs_plain(in: PlainOut) -> @location(0) vec4<f32> {
    // Face normal from screen-space derivatives; two-sided, so winding does not matter.
    let n = normalize(cross(dpdx(in.world), dpdy(in.world)));
    let to_eye = normalize(frame_data.eye.xyz - in.world);
    let lambert = abs(dot(n, to_eye));
    return vec4<f32>(encode_output(object_data.colour.rgb * (0.2 + 0.8 * lambert)), 1.0);
}
