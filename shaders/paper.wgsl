// Paper pass: the washi sheet (or the plain background) under everything.

struct PaperOut {
    @builtin(position) clip: vec4<f32>,
}

@vertex
fn vs_paper(@builtin(vertex_index) vertex_index: u32) -> PaperOut {
    var out: PaperOut;
    out.clip = fullscreen_clip(vertex_index);
    return out;
}

@fragment
fn fs_paper(in: PaperOut) -> @location(0) vec4<f32> {
    var colour = frame_data.background.rgb;
    if frame_data.paper != 0u {
        colour = paper_at(in.clip.xy);
    }
    return vec4<f32>(encode_output(colour), 1.0);
}
