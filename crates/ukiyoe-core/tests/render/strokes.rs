//! Strokes: ink drawn along the traced polylines, and none without lines.

use ukiyoe_core::frame::Frame;
use ukiyoe_core::style::Fill;

use crate::common::{boxes, fit, luma, pixel, renderer, H, W};

#[test]
fn strokes_are_drawn_in_ink_along_the_polylines() {
    let Some(mut r) = renderer() else { return };
    // Light colour blocks, so every dark pixel is ink.
    let mut scene = boxes();
    for o in &mut scene.objects {
        o.colour.fill = Fill::Flat;
    }
    let camera = fit(&scene, 35.0, 25.0);
    let frame = r.render_frame(&scene, &camera, true).unwrap();
    assert!(
        frame.polylines.len() >= 6,
        "{} polylines",
        frame.polylines.len()
    );
    let dark = |x: i32, y: i32| {
        (0..W as i32).contains(&x)
            && (0..H as i32).contains(&y)
            && luma(pixel(&frame, x as u32, y as u32)) < 0.3
    };
    let (mut near_ink, mut samples) = (0, 0);
    for line in &frame.polylines {
        for pair in line.points.windows(2) {
            for k in 0..8 {
                let p = pair[0].lerp(pair[1], (k as f32 + 0.5) / 8.0);
                assert!(
                    p.x >= 0.0 && p.y >= 0.0 && p.x <= W as f32 && p.y <= H as f32,
                    "{p}"
                );
                samples += 1;
                let (x, y) = (p.x as i32, p.y as i32);
                if (-1..=1).any(|dy| (-1..=1).any(|dx| dark(x + dx, y + dy))) {
                    near_ink += 1;
                }
            }
        }
    }
    assert!(
        near_ink as f32 >= 0.85 * samples as f32,
        "{near_ink} of {samples} samples near ink"
    );

    // Without lines the same view has no ink at all: the dark pixels were strokes.
    let mut unlined = scene.clone();
    for o in &mut unlined.objects {
        o.lines.enabled = false;
    }
    let bare = r.render_frame(&unlined, &camera, false).unwrap();
    assert!(bare.polylines.is_empty());
    let ink = |f: &Frame| {
        f.image
            .chunks(4)
            .filter(|p| luma([p[0], p[1], p[2], p[3]]) < 0.2)
            .count()
    };
    assert!(
        ink(&frame) > 300 && ink(&bare) == 0,
        "{} vs {}",
        ink(&frame),
        ink(&bare)
    );
}
