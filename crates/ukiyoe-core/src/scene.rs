//! A scene: objects (mesh, placement, styles) and point lights.

use std::sync::Arc;

use glam::{Mat4, Vec3};

use crate::camera::validate_transform;
use crate::error::{check_range, Error, Result};
use crate::mesh::Mesh;
use crate::style::{ColourStyle, LineStyle};

/// The most point lights a scene may hold (the colour pass's uniform array).
pub const MAX_LIGHTS: usize = 8;

/// One object: a shared mesh placed by a transform, with its own styles.
#[derive(Debug, Clone)]
pub struct Object {
    pub mesh: Arc<Mesh>,
    /// Object → world.
    pub transform: Mat4,
    pub colour: ColourStyle,
    pub lines: LineStyle,
    /// Hidden objects are neither drawn nor occlude.
    pub visible: bool,
}

impl Object {
    /// An object with default styles at the origin.
    pub fn new(mesh: Arc<Mesh>) -> Self {
        Self {
            mesh,
            transform: Mat4::IDENTITY,
            colour: ColourStyle::default(),
            lines: LineStyle::default(),
            visible: true,
        }
    }

    /// The object's bounding-sphere centre in world space.
    pub fn world_centre(&self) -> Vec3 {
        self.transform.transform_point3(self.mesh.centre())
    }

    /// The object's bounding-sphere radius in world space (largest axis scale).
    pub fn world_radius(&self) -> f32 {
        let scale = [Vec3::X, Vec3::Y, Vec3::Z]
            .map(|a| self.transform.transform_vector3(a).length())
            .into_iter()
            .fold(0.0f32, f32::max);
        self.mesh.radius() * scale
    }
}

/// A point light (Bokashi 1 and 2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Light {
    pub position: Vec3,
    /// s in eq. 8 and 10; falls off with the squared distance.
    pub strength: f32,
}

impl Light {
    /// A light at `position` at full strength at `centre`: its strength is the squared
    /// distance between them (eq. 8), however small.
    pub fn full_strength_at(position: Vec3, centre: Vec3) -> Self {
        Self {
            position,
            strength: position.distance_squared(centre).max(f32::MIN_POSITIVE),
        }
    }
}

/// Where the default light sits, in radii of the visible objects from their centre: above,
/// left of and in front of them, the classic print's sun.
pub const DEFAULT_LIGHT_OFFSET: Vec3 = Vec3::new(-2.0, 3.0, 2.5);

/// Everything that is drawn.
#[derive(Debug, Clone, Default)]
pub struct Scene {
    pub objects: Vec<Object>,
    pub lights: Vec<Light>,
}

impl Scene {
    /// Whether `other` draws exactly what this scene draws: the same meshes (by id), placements,
    /// styles and lights.
    pub fn same_as(&self, other: &Scene) -> bool {
        self.lights == other.lights
            && self.objects.len() == other.objects.len()
            && self.objects.iter().zip(&other.objects).all(|(a, b)| {
                a.mesh.id() == b.mesh.id()
                    && a.transform == b.transform
                    && a.colour == b.colour
                    && a.lines == b.lines
                    && a.visible == b.visible
            })
    }

    /// Checks every object and light, naming the first bad one.
    pub fn validate(&self) -> Result<()> {
        if self.lights.len() > MAX_LIGHTS {
            return Err(Error::param(
                "lights",
                self.lights.len(),
                format!("at most {MAX_LIGHTS} lights"),
            ));
        }
        for (i, light) in self.lights.iter().enumerate() {
            if !light.position.is_finite() {
                return Err(Error::param(
                    "light position",
                    format!("light {i}: {}", light.position),
                    "finite coordinates",
                ));
            }
            // Any strength an f32 holds: it is in squared scene units (eq. 8), so scale-free.
            check_range("light strength", light.strength, 0.0, f32::MAX)?;
        }
        let mut total_edges = 0u64;
        for object in &self.objects {
            validate_transform(&object.transform)?;
            object.colour.validate()?;
            object.lines.validate()?;
            total_edges += object.mesh.edges().len() as u64;
        }
        // Edge ids are id_offset + local + 1 in a u32 image, 0 being background.
        if total_edges >= u32::MAX as u64 {
            return Err(Error::param(
                "scene",
                format!("{total_edges} edges"),
                "fewer than 2^32 - 1 edges in all",
            ));
        }
        Ok(())
    }

    /// The light a scene gets when the user places none: at [`DEFAULT_LIGHT_OFFSET`] radii
    /// from the centre of the visible objects, at full strength there (the squared distance,
    /// eq. 8); `None` when nothing is visible.
    pub fn default_light(&self) -> Option<Light> {
        let (centre, radius) = self.bounding_sphere()?;
        Some(Light::full_strength_at(
            centre + DEFAULT_LIGHT_OFFSET * radius,
            centre,
        ))
    }

    /// A light at `position` at full strength at the centre of the visible objects (the
    /// origin when none is visible): what a light given no strength gets.
    pub fn light_at_full_strength(&self, position: Vec3) -> Light {
        let centre = self.bounding_sphere().map_or(Vec3::ZERO, |(c, _)| c);
        Light::full_strength_at(position, centre)
    }

    /// A sphere holding every visible object, for framing; `None` for an empty scene.
    pub fn bounding_sphere(&self) -> Option<(Vec3, f32)> {
        let visible: Vec<&Object> = self.objects.iter().filter(|o| o.visible).collect();
        let (lo, hi) = visible.iter().fold(
            (Vec3::splat(f32::MAX), Vec3::splat(f32::MIN)),
            |(lo, hi), o| {
                let (c, r) = (o.world_centre(), o.world_radius());
                (lo.min(c - r), hi.max(c + r))
            },
        );
        if visible.is_empty() {
            return None;
        }
        let centre = (lo + hi) * 0.5;
        let radius = visible
            .iter()
            .map(|o| o.world_centre().distance(centre) + o.world_radius())
            .fold(0.0f32, f32::max);
        Some((centre, radius.max(f32::MIN_POSITIVE)))
    }
}

#[cfg(test)]
mod tests {
    use std::sync::Arc;

    use super::*;
    use crate::mesh::Mesh;

    #[test]
    fn the_default_light_is_above_left_and_in_front_at_full_strength_at_the_centre() {
        let mut scene = Scene::default();
        assert!(scene.default_light().is_none());
        let p = [[0., 0., 0.], [2., 0., 0.], [0., 2., 0.]];
        scene
            .objects
            .push(Object::new(Arc::new(Mesh::new(&p, &[[0, 1, 2]]).unwrap())));
        let (centre, radius) = scene.bounding_sphere().unwrap();
        let light = scene.default_light().unwrap();
        let offset = light.position - centre;
        assert!((offset - DEFAULT_LIGHT_OFFSET * radius).length() < 1e-5);
        assert!(offset.x < 0.0 && offset.y > 0.0 && offset.z > 0.0);
        assert!((light.strength - offset.length_squared()).abs() < 1e-4);
        // A light given no strength gets full strength at the same centre.
        let given = scene.light_at_full_strength(light.position);
        assert_eq!(given.strength, light.position.distance_squared(centre));
    }
}
