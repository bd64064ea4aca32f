// Debug view of the reference image: each edge id in its own colour over the background.

@group(2) @binding(0) var id_texture: texture_2d<u32>;

struct IdsOut {
    @builtin(position) clip: vec4<f32>,
}

@vertex
fn vs_ids(@builtin(vertex_index) vertex_index: u32) -> IdsOut {
    var out: IdsOut;
    out.clip = fullscreen_clip(vertex_index);
    return out;
}

// A well-mixed integer hash, so neighbouring ids get unrelated colours.
fn hash_id(x: u32) -> u32 {
    var h = x * 0x9e3779b9u;
    h = (h ^ (h >> 16u)) * 0x85ebca6bu;
    h = (h ^ (h >> 13u)) * 0xc2b2ae35u;
    return h ^ (h >> 16u);
}

@fragment
fn fs_ids(in: IdsOut) -> @location(0) vec4<f32> {
    let size = textureDimensions(id_texture);
    let p = vec2<u32>(floor(in.clip.xy * frame_data.reference_size / frame_data.output_size));
    let id = textureLoad(id_texture, min(p, size - vec2<u32>(1u)), 0).r;
    if id == 0u {
        return vec4<f32>(encode_output(frame_data.background.rgb), 1.0);
    }
    let h = hash_id(id);
    let rgb = vec3<f32>(f32(h & 255u), f32((h >> 8u) & 255u), f32((h >> 16u) & 255u)) / 255.0;
    return vec4<f32>(encode_output(0.15 + 0.7 * rgb), 1.0);
}
