// Stroke pass (DESIGN.md, lines step 7): the strips as ribbons in output pixels, inked with a
// brush texture along their arc length, alpha-blended over the colour pass. The edge of the
// ribbon is softened over one pixel using `across`, which runs from -1 to +1 over its width.

// Every object's values, indexed by the instance (one draw a run of objects sharing a mesh)
// or by a vertex's object index (all edges, all strokes of a brush in one draw).
@group(1) @binding(0) var<storage, read> objects: array<ObjectUniforms>;

@group(2) @binding(0) var brush_texture: texture_2d<f32>;

// The procedural ink brush (tapers, dry-brush streaks) or a user image; one pipeline each.
override INK_BRUSH: bool = true;

// The built-in brush tile repeats every this many stroke widths along the stroke.
const BRUSH_TILE_WIDTHS: f32 = 24.0;
// Half-width left at the very tip of a tapered end.
const TIP_WIDTH: f32 = 0.2;
// Half-width where the brush presses lightest (the texture's red channel).
const LIGHT_PRESSURE_WIDTH: f32 = 0.7;
// A taper takes at most this many stroke widths, and at most this fraction of the stroke.
const TAPER_WIDTHS: f32 = 5.0;
const TAPER_FRACTION: f32 = 0.35;

// Kinds of line (important::kind bits), as the strips stage gives each stroke its own.
const KIND_BOUNDARY: u32 = 1u;
const KIND_CREASE: u32 = 2u;
const KIND_SILHOUETTE: u32 = 4u;
// Added to the kind of a hidden line (strips::HIDDEN_STROKE).
const HIDDEN_STROKE: u32 = 8u;

fn stroke_ink(object: u32, kind: u32) -> vec4<f32> {
    if (kind & HIDDEN_STROKE) != 0u {
        return objects[object].hidden_ink;
    }
    switch kind {
        case KIND_SILHOUETTE: { return objects[object].silhouette_ink; }
        case KIND_BOUNDARY: { return objects[object].boundary_ink; }
        case KIND_CREASE: { return objects[object].crease_ink; }
        default: { return objects[object].line_ink; }
    }
}

struct StrokeIn {
    @location(0) position: vec2<f32>,
    @location(1) along_px: f32,
    @location(2) across: f32,
    @location(3) length_px: f32,
    @location(4) width_px: f32,
    @location(5) arc_origin_px: f32,
    @location(6) object: u32,
    @location(7) kind: u32,
}

struct StrokeOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) along_px: f32,
    @location(1) across: f32,
    @location(2) length_px: f32,
    @location(3) width_px: f32,
    // The brush coordinate: arc length from the stroke's carried origin, so the texture
    // stays where it was on the model when the stroke grows or shrinks at its ends.
    @location(4) brush_px: f32,
    // The stroke's ink, looked up per vertex: a storage read in every fragment costs more.
    @location(5) @interpolate(flat) ink: vec4<f32>,
    // Dash and gap lengths (output pixels) of a hidden line; 0 for a visible one.
    @location(6) @interpolate(flat) dash_px: vec2<f32>,
    // The object's taper (ObjectUniforms.taper).
    @location(7) @interpolate(flat) taper: vec4<f32>,
}

@vertex
fn vs_stroke(in: StrokeIn) -> StrokeOut {
    var out: StrokeOut;
    out.clip = pixel_to_clip(in.position);
    out.along_px = in.along_px;
    out.across = in.across;
    out.length_px = in.length_px;
    out.width_px = in.width_px;
    out.brush_px = in.arc_origin_px + in.along_px;
    out.ink = stroke_ink(in.object, in.kind);
    out.taper = objects[in.object].taper;
    out.dash_px = vec2<f32>(0.0);
    if (in.kind & HIDDEN_STROKE) != 0u {
        out.dash_px = objects[in.object].hidden_dash_px.xy;
    }
    return out;
}

@fragment
fn fs_stroke(in: StrokeOut) -> @location(0) vec4<f32> {
    let length_px = max(in.length_px, 1e-3);
    let width_px = max(in.width_px, 1e-3);
    let along = clamp(in.along_px / length_px, 0.0, 1.0);
    let across_v = in.across * 0.5 + 0.5;
    let edge = max(fwidth(in.across), 1e-4);

    var coverage: f32;
    if INK_BRUSH {
        let ink_tile = textureSample(brush_texture, repeat_sampler, vec2<f32>(in.brush_px / (width_px * BRUSH_TILE_WIDTHS), across_v));
        // Tapered ends: the half-width grows from the tip over the taper, along the pressure
        // curve (a square root unless the style says otherwise), never below the minimum.
        let own_taper_px = max(min(width_px * TAPER_WIDTHS, length_px * TAPER_FRACTION), 1e-3);
        let start_px = select(own_taper_px, max(in.taper.x, 1e-3), in.taper.x >= 0.0);
        let end_px = select(own_taper_px, max(in.taper.y, 1e-3), in.taper.y >= 0.0);
        let from_tip = clamp(min(in.along_px / start_px, (in.length_px - in.along_px) / end_px), 0.0, 1.0);
        let curve = select(pow(from_tip, in.taper.z), sqrt(from_tip), in.taper.z == 0.5);
        let pressure = mix(LIGHT_PRESSURE_WIDTH, 1.0, ink_tile.r);
        let profile = max(mix(TIP_WIDTH, 1.0, curve) * pressure, in.taper.w / width_px);
        let body = clamp((profile - abs(in.across)) / edge + 0.5, 0.0, 1.0);
        // Dry brush: the ink runs out towards the end of the stroke, so streaks open up.
        let dryness = mix(0.08, 0.5, along * along);
        let ink = smoothstep(dryness - 0.12, dryness + 0.12, ink_tile.a);
        coverage = body * ink;
    } else {
        let image = textureSample(brush_texture, clamp_sampler, vec2<f32>(along, across_v));
        let body = clamp((1.0 - abs(in.across)) / edge + 0.5, 0.0, 1.0);
        coverage = body * image.a;
    }
    if in.dash_px.x > 0.0 {
        // A hidden line: even dashes along it, with no brush texture to break them up.
        let period = in.dash_px.x + in.dash_px.y;
        let at = in.along_px - floor(in.along_px / period) * period;
        let dash = clamp(min(at, in.dash_px.x - at) + 0.5, 0.0, 1.0);
        let body = clamp((1.0 - abs(in.across)) / edge + 0.5, 0.0, 1.0);
        coverage = body * dash;
    }
    return vec4<f32>(encode_output(in.ink.rgb), coverage * in.ink.a);
}
