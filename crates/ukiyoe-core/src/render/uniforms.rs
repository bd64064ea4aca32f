//! Per-frame uniforms from the scene: where each object lands on screen (through
//! `camera::Projector`, the one world → pixel mapping) and what its styles ask for.

use glam::{Mat4, Vec2, Vec3};

use crate::camera::{Camera, PixelGrid, Projector};
use crate::frame::RenderOptions;
use crate::important::kind;
use crate::scene::{Light, Object, Scene, MAX_LIGHTS};
use crate::style::{Fill, Rgb};

use super::gpu_data::{FrameUniforms, ObjectUniforms};

/// One noise tile spans this many object radii on screen (about one texel a pixel for an
/// object framed by `Camera::fit`), so the grain scales with the object's depth.
pub(crate) const NOISE_TILE_RADII: f32 = 0.75;
/// One pattern tile spans this many object radii on screen.
pub(crate) const PATTERN_TILE_RADII: f32 = 0.6;

fn rgba(c: Rgb) -> [f32; 4] {
    [c[0], c[1], c[2], 1.0]
}

/// The frame's uniforms.
pub(crate) fn frame_uniforms(camera: &Camera, options: &RenderOptions) -> FrameUniforms {
    let (rw, rh) = options.reference_size();
    FrameUniforms {
        output_size: [options.width as f32, options.height as f32],
        reference_size: [rw as f32, rh as f32],
        background: rgba(options.background),
        eye: camera.eye.extend(1.0).to_array(),
        paper: options.paper as u32,
        depth_bias: options.depth_bias as f32,
        depth_bias_slope: options.depth_bias_slope,
        _pad: 0,
    }
}

/// Eq. 10's light term without the normal: Σ d̂ s / |d|² over the first [`MAX_LIGHTS`] lights,
/// d from `centre` to the light. The sum is linear in the normal, so the shader needs one dot
/// product a fragment instead of a loop over the lights.
pub(crate) fn light_sum(lights: &[Light], centre: Vec3) -> Vec3 {
    lights
        .iter()
        .take(MAX_LIGHTS)
        .fold(Vec3::ZERO, |sum, light| {
            let d = light.position - centre;
            let d2 = d.length_squared().max(1e-12);
            sum + d / d2.sqrt() * (light.strength / d2)
        })
}

/// Visible objects nearest first (by their centre's distance along the view), so the depth
/// test rejects hidden fragments before they are shaded; ties keep scene order.
pub(crate) fn draw_order(scene: &Scene, camera: &Camera) -> Vec<usize> {
    let forward = camera.forward();
    let mut order: Vec<(f32, usize)> = scene
        .objects
        .iter()
        .enumerate()
        .filter(|(_, o)| o.visible)
        .map(|(i, o)| ((o.world_centre() - camera.eye).dot(forward), i))
        .collect();
    order.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    order.into_iter().map(|(_, i)| i).collect()
}

/// Where an object's bounding sphere lands in the output image.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct ScreenSphere {
    pub centre_px: Vec2,
    pub radius_px: f32,
}

/// Projects a world point through the identity-placed projector, stepping towards `from` when
/// the point itself is outside the depth range.
fn project_towards(world: &Projector, from: Vec3, to: Vec3) -> Option<(Vec2, f32)> {
    [1.0f32, 0.1, 0.01].into_iter().find_map(|t| {
        world
            .project_point(from + (to - from) * t)
            .map(|p| (p.truncate(), t))
    })
}

/// The projected centre and radius of an object, from its world bounding sphere.
pub(crate) fn screen_sphere(object: &Object, camera: &Camera, grid: PixelGrid) -> ScreenSphere {
    let world = Projector::new(camera, Mat4::IDENTITY, grid);
    let (centre, radius) = (object.world_centre(), object.world_radius());
    let right = camera.forward().cross(camera.up).normalize();
    let Some(c) = world.project_point(centre) else {
        // Behind the camera or past the far plane: nothing of the object's grain is seen.
        return ScreenSphere {
            centre_px: Vec2::ZERO,
            radius_px: grid.height as f32 * 0.25,
        };
    };
    let radius_px = project_towards(&world, centre, centre + right * radius)
        .map(|(p, t)| (p - c.truncate()).length() / t)
        .filter(|r| r.is_finite() && *r > 1e-3)
        .unwrap_or(1.0);
    ScreenSphere {
        centre_px: c.truncate(),
        radius_px,
    }
}

/// The Bokashi 1 gradation (eq. 8, 9) in output pixels: its point, the unit direction towards
/// the light, and its width.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Gradation {
    pub point_px: Vec2,
    pub towards_light_px: Vec2,
    pub width_px: f32,
}

/// The light acting most strongly at `centre` (s / |d|²); the first one on ties.
fn strongest_light(lights: &[Light], centre: Vec3) -> Option<&Light> {
    lights.iter().fold(None, |best: Option<&Light>, l| {
        let at = |l: &Light| l.strength / l.position.distance_squared(centre).max(1e-12);
        match best {
            Some(b) if at(b) >= at(l) => Some(b),
            _ => Some(l),
        }
    })
}

/// The numbers of a [`Fill::Bokashi1`] that place its gradation (paper eq. 8, 9).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct GradationParams {
    pub strength_mod: f32,
    pub offset: f32,
    pub rate: f32,
    pub view_mod: f32,
}

pub(crate) fn gradation(
    object: &Object,
    lights: &[Light],
    camera: &Camera,
    grid: PixelGrid,
    sphere: ScreenSphere,
    params: GradationParams,
) -> Gradation {
    let GradationParams {
        strength_mod,
        offset,
        rate,
        view_mod,
    } = params;
    let width_px = (rate * sphere.radius_px).max(1e-3);
    let (centre, radius) = (object.world_centre(), object.world_radius());
    let Some(light) = strongest_light(lights, centre) else {
        // No light: the gradation point is far beyond the object, so all of it is lit.
        return Gradation {
            point_px: sphere.centre_px + Vec2::new(0.0, 1e6),
            towards_light_px: Vec2::new(0.0, -1.0),
            width_px,
        };
    };
    let world = Projector::new(camera, Mat4::IDENTITY, grid);
    // d: the light ray direction, from the light to the centre.
    let d = centre - light.position;
    let distance2 = d.length_squared().max(1e-12);
    let d_hat = d / distance2.sqrt();
    let towards_light_px = project_towards(&world, centre, centre - d_hat * radius)
        .map(|(p, _)| p - sphere.centre_px)
        .and_then(|v| v.try_normalize())
        .unwrap_or(Vec2::new(0.0, -1.0));
    // eq. 8, with the offset in object radii.
    let along = light.strength / distance2 * strength_mod + offset;
    let point = centre + d_hat * radius * along;
    let point_px = project_towards(&world, centre, point)
        .map(|(p, t)| sphere.centre_px + (p - sphere.centre_px) / t)
        .unwrap_or(sphere.centre_px);
    // eq. 9: m = (v̂ · l̂) m_base, moving the point along the light ray on screen.
    let v_hat = (centre - camera.eye).normalize_or_zero();
    let m = v_hat.dot(d_hat) * view_mod;
    Gradation {
        point_px: point_px - towards_light_px * m * sphere.radius_px,
        towards_light_px,
        width_px,
    }
}

/// One object's uniforms for this frame.
pub(crate) fn object_uniforms(
    object: &Object,
    lights: &[Light],
    camera: &Camera,
    output: PixelGrid,
    reference: PixelGrid,
) -> ObjectUniforms {
    let sphere = screen_sphere(object, camera, output);
    let style = &object.colour;
    let mut u = ObjectUniforms {
        clip_from_object: Projector::new(camera, object.transform, output)
            .clip_from_object()
            .to_cols_array_2d(),
        reference_clip_from_object: Projector::new(camera, object.transform, reference)
            .clip_from_object()
            .to_cols_array_2d(),
        world_from_object: object.transform.to_cols_array_2d(),
        colour: rgba(style.colour),
        shade: rgba(style.colour),
        pattern_ink: rgba(style.colour),
        line_ink: rgba(object.lines.ink),
        silhouette_ink: rgba(object.lines.ink_of(kind::SILHOUETTE)),
        boundary_ink: rgba(object.lines.ink_of(kind::BOUNDARY)),
        crease_ink: rgba(object.lines.ink_of(kind::CREASE)),
        hidden_ink: {
            let hidden = &object.lines.hidden;
            let [r, g, b] = hidden.ink.unwrap_or(object.lines.ink);
            [r, g, b, hidden.opacity]
        },
        taper: {
            let weight = &object.lines.weight;
            [
                weight.taper_start_px.unwrap_or(-1.0),
                weight.taper_end_px.unwrap_or(-1.0),
                weight.taper_curve,
                weight.min_width_px,
            ]
        },
        hidden_dash_px: {
            let hidden = &object.lines.hidden;
            [hidden.dash_px, hidden.gap_px, 0.0, 0.0]
        },
        centre: object
            .world_centre()
            .extend(object.world_radius())
            .to_array(),
        light_sum: light_sum(lights, object.world_centre())
            .extend(0.0)
            .to_array(),
        centre_px: sphere.centre_px.to_array(),
        noise_tile_px: (style.noise.scale * NOISE_TILE_RADII * sphere.radius_px).max(1.0),
        pattern_tile_px: (PATTERN_TILE_RADII * sphere.radius_px).max(1.0),
        gradation_point_px: [0.0; 2],
        light_dir_px: [0.0, -1.0],
        gradation_width_px: 1.0,
        noise_strength: style.noise.strength,
        _pad: [0; 2],
    };
    match &style.fill {
        Fill::Flat => {}
        Fill::Pattern { ink, scale, .. } => {
            u.pattern_ink = rgba(*ink);
            u.pattern_tile_px = (scale * PATTERN_TILE_RADII * sphere.radius_px).max(1.0);
        }
        &Fill::Bokashi1 {
            shade,
            strength_mod,
            offset,
            rate,
            view_mod,
        } => {
            let params = GradationParams {
                strength_mod,
                offset,
                rate,
                view_mod,
            };
            let g = gradation(object, lights, camera, output, sphere, params);
            u.shade = rgba(shade);
            u.gradation_point_px = g.point_px.to_array();
            u.light_dir_px = g.towards_light_px.to_array();
            u.gradation_width_px = g.width_px;
        }
        &Fill::Bokashi2 { shade, .. } => u.shade = rgba(shade),
    }
    u
}

#[cfg(test)]
mod tests {
    use super::*;

    fn params(strength_mod: f32, offset: f32, rate: f32, view_mod: f32) -> GradationParams {
        GradationParams {
            strength_mod,
            offset,
            rate,
            view_mod,
        }
    }
    use crate::camera::Projection;
    use crate::mesh::Mesh;
    use std::sync::Arc;

    fn tetra_object() -> Object {
        let p = [[-1., -1., -1.], [1., -1., 1.], [-1., 1., 1.], [1., 1., -1.]];
        let t = [[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]];
        Object::new(Arc::new(Mesh::new(&p, &t).unwrap()))
    }

    fn camera() -> Camera {
        Camera::look_at(
            Vec3::new(0.0, 0.0, 10.0),
            Vec3::ZERO,
            Vec3::Y,
            Projection::Perspective { fov_y_deg: 40.0 },
            0.1,
            100.0,
        )
        .unwrap()
    }

    const GRID: PixelGrid = PixelGrid {
        width: 200,
        height: 100,
    };

    #[test]
    fn screen_sphere_follows_the_object_and_shrinks_with_depth() {
        let mut o = tetra_object();
        let near = screen_sphere(&o, &camera(), GRID);
        assert!((near.centre_px - Vec2::new(100.0, 50.0)).length() < 1e-3);
        o.transform = Mat4::from_translation(Vec3::new(1.0, 0.0, 0.0));
        let moved = screen_sphere(&o, &camera(), GRID);
        assert!(moved.centre_px.x > near.centre_px.x + 5.0);
        o.transform = Mat4::from_translation(Vec3::new(0.0, 0.0, -10.0));
        let far = screen_sphere(&o, &camera(), GRID);
        assert!((far.radius_px * 2.0 - near.radius_px).abs() < near.radius_px * 0.05);
    }

    #[test]
    fn light_sum_adds_each_light_towards_it_by_inverse_square() {
        let lights = [
            Light {
                position: Vec3::new(2.0, 0.0, 0.0),
                strength: 8.0,
            },
            Light {
                position: Vec3::new(0.0, 0.0, -4.0),
                strength: 32.0,
            },
        ];
        let sum = light_sum(&lights, Vec3::ZERO);
        assert!((sum - Vec3::new(2.0, 0.0, -2.0)).length() < 1e-5, "{sum}");
        assert_eq!(light_sum(&[], Vec3::ONE), Vec3::ZERO);
        let many = vec![lights[0]; MAX_LIGHTS + 3];
        let capped = light_sum(&many, Vec3::ZERO);
        assert!(
            (capped.x - 2.0 * MAX_LIGHTS as f32).abs() < 1e-4,
            "{capped}"
        );
    }

    #[test]
    fn gradation_points_to_the_light_on_screen() {
        let o = tetra_object();
        let sphere = screen_sphere(&o, &camera(), GRID);
        let lights = [Light {
            position: Vec3::new(10.0, 0.0, 0.0),
            strength: 100.0,
        }];
        let g = gradation(
            &o,
            &lights,
            &camera(),
            GRID,
            sphere,
            params(0.0, 0.0, 1.0, 0.0),
        );
        assert!((g.towards_light_px - Vec2::X).length() < 1e-3, "{:?}", g);
        assert!((g.point_px - sphere.centre_px).length() < 1e-3);
        // A positive offset moves the gradation point away from the light (more is lit).
        let lit = gradation(
            &o,
            &lights,
            &camera(),
            GRID,
            sphere,
            params(0.0, 0.5, 1.0, 0.0),
        );
        assert!(lit.point_px.x < sphere.centre_px.x - 1.0);
        // A viewer behind the object from the light (v̂·l̂ > 0) sees more of it lit too.
        let behind = [Light {
            position: Vec3::new(5.0, 0.0, 20.0),
            strength: 100.0,
        }];
        let plain = gradation(
            &o,
            &behind,
            &camera(),
            GRID,
            sphere,
            params(0.0, 0.0, 1.0, 0.0),
        );
        let viewed = gradation(
            &o,
            &behind,
            &camera(),
            GRID,
            sphere,
            params(0.0, 0.0, 1.0, 1.0),
        );
        assert!(
            viewed.point_px.x < plain.point_px.x - 1.0,
            "{viewed:?} vs {plain:?}"
        );
    }
}
