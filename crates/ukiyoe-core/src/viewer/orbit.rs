//! The viewer's camera: an orbit about a target point, driven by mouse drags and the wheel, and
//! the scripted orbit of `--frames N`. Plain maths, no window, so it is unit-tested.

use glam::{Quat, Vec3};

use crate::camera::{Camera, Projection};

/// Degrees of orbit per pixel of mouse drag.
pub const DEGREES_PER_PIXEL: f32 = 0.4;
/// Distance factor per wheel step towards the target (below 1 zooms in).
pub const ZOOM_PER_STEP: f32 = 0.85;
/// Highest elevation, so the view never becomes parallel to the up axis.
pub const MAX_ELEVATION_DEG: f32 = 89.0;
/// The field of view the projection cycle comes back to perspective with (the default's).
const CYCLE_FOV_Y_DEG: f32 = 35.0;

/// A bounding sphere of the scene, used to place the near and far planes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bounds {
    pub centre: Vec3,
    pub radius: f32,
}

/// A camera orbiting `target` at `distance`, at `azimuth_deg` about the up axis and
/// `elevation_deg` above the horizon. The angles are measured in the frame where the camera's
/// up is +Y, with the conventions of [`Camera::fit`] (azimuth 0 looks down −Z from +Z).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Orbit {
    pub target: Vec3,
    pub distance: f32,
    pub azimuth_deg: f32,
    pub elevation_deg: f32,
    pub projection: Projection,
    /// Rotation from the +Y-up frame to the world (identity when up is +Y).
    frame: Quat,
    bounds: Bounds,
}

impl Orbit {
    /// The orbit through `camera`'s eye about its target.
    pub fn from_camera(camera: &Camera, bounds: Bounds) -> Self {
        let frame = Quat::from_rotation_arc(Vec3::Y, camera.up.normalize());
        let offset = frame.inverse() * (camera.eye - camera.target);
        let distance = offset.length();
        let elevation = (offset.y / distance).clamp(-1.0, 1.0).asin().to_degrees();
        Self {
            target: camera.target,
            distance,
            azimuth_deg: offset.x.atan2(offset.z).to_degrees(),
            elevation_deg: elevation.clamp(-MAX_ELEVATION_DEG, MAX_ELEVATION_DEG),
            projection: camera.projection,
            frame,
            bounds,
        }
    }

    /// Unit vector from the target to the eye, in the world.
    fn eye_direction(&self) -> Vec3 {
        let (az, el) = (
            self.azimuth_deg.to_radians(),
            self.elevation_deg.to_radians(),
        );
        self.frame * Vec3::new(el.cos() * az.sin(), el.sin(), el.cos() * az.cos())
    }

    /// The camera at this orbit position, its near and far planes enclosing the scene bounds.
    pub fn camera(&self) -> Camera {
        let eye = self.target + self.eye_direction() * self.distance;
        let (near, far) = depth_range(eye, self.bounds);
        let mut camera = Camera {
            eye,
            target: self.target,
            up: self.frame * Vec3::Y,
            projection: self.projection,
            near,
            far,
        };
        // A reverse perspective sees nothing past its centre of projection.
        if let Some(centre) = camera.projection_centre_depth() {
            camera.far = camera.far.min(centre * 0.99).max(camera.near * 2.0);
        }
        camera
    }

    /// Orbits by a mouse drag of `(dx, dy)` pixels (y down): dragging right turns the scene
    /// right, dragging down tilts its top towards the viewer.
    pub fn rotate(&mut self, dx: f32, dy: f32) {
        if !(dx.is_finite() && dy.is_finite()) {
            return;
        }
        self.azimuth_deg = (self.azimuth_deg - dx * DEGREES_PER_PIXEL).rem_euclid(360.0);
        self.elevation_deg = (self.elevation_deg + dy * DEGREES_PER_PIXEL)
            .clamp(-MAX_ELEVATION_DEG, MAX_ELEVATION_DEG);
    }

    /// Moves the target with a drag of `(dx, dy)` pixels (y down) in a viewport `height_px`
    /// high, so the point under the cursor at the target's depth follows the cursor.
    pub fn pan(&mut self, dx: f32, dy: f32, height_px: u32) {
        if !(dx.is_finite() && dy.is_finite()) || height_px == 0 {
            return;
        }
        let world_per_px = self.view_height() / height_px as f32;
        // The first two rows of the view matrix are the screen's right and up in the world.
        let view = self.camera().view();
        let (right, up) = (view.row(0).truncate(), view.row(1).truncate());
        self.target += (right * -dx + up * dy) * world_per_px;
    }

    /// World height visible at the target's distance.
    fn view_height(&self) -> f32 {
        match self.projection {
            Projection::Perspective { fov_y_deg } => {
                2.0 * self.distance * (fov_y_deg.to_radians() * 0.5).tan()
            }
            Projection::Orthographic { height }
            | Projection::Oblique { height, .. }
            | Projection::ReversePerspective { height, .. } => height,
        }
    }

    /// The next projection of the cycle perspective → orthographic → oblique (cabinet, its
    /// receding axis at 45°) → reverse perspective (strength 0.5), showing what the view
    /// showed at the target's distance.
    pub fn cycle_projection(&mut self) {
        let height = self.view_height();
        self.projection = match self.projection {
            Projection::Perspective { .. } => Projection::Orthographic { height },
            Projection::Orthographic { .. } => Projection::Oblique {
                height,
                angle_deg: 45.0,
                depth_scale: 0.5,
            },
            Projection::Oblique { .. } => Projection::ReversePerspective {
                height,
                strength: 0.5,
            },
            Projection::ReversePerspective { .. } => Projection::Perspective {
                fov_y_deg: CYCLE_FOV_Y_DEG,
            },
        };
        if let Projection::Perspective { fov_y_deg } = self.projection {
            self.distance = 0.5 * height / (fov_y_deg.to_radians() * 0.5).tan();
        }
    }

    /// Zooms by `steps` wheel steps (positive is towards the target), keeping the distance
    /// within [0.02, 200] scene radii.
    pub fn zoom(&mut self, steps: f32) {
        if !steps.is_finite() {
            return;
        }
        let r = self.bounds.radius;
        let wanted = self.distance * ZOOM_PER_STEP.powf(steps);
        let distance = wanted.clamp(r * 0.02, r * 200.0);
        if let Projection::Orthographic { height }
        | Projection::Oblique { height, .. }
        | Projection::ReversePerspective { height, .. } = &mut self.projection
        {
            *height *= distance / self.distance;
        }
        self.distance = distance;
    }

    /// Keeps the viewing direction and frames the whole scene in an image of width/height
    /// `aspect`, as [`Camera::fit`] would.
    pub fn fit(&mut self, aspect: f32) {
        let fitted = Camera::fit(
            self.bounds.centre,
            self.bounds.radius,
            0.0,
            0.0,
            self.projection,
            aspect,
        );
        if let Ok(fitted) = fitted {
            self.target = self.bounds.centre;
            self.distance = fitted.eye.distance(fitted.target);
            self.projection = fitted.projection;
        }
    }
}

/// Near and far planes for an eye at `eye` that enclose `bounds` with margin.
fn depth_range(eye: Vec3, bounds: Bounds) -> (f32, f32) {
    let d = eye.distance(bounds.centre);
    let r = bounds.radius;
    let near = (d - r * 1.5).max(d * 1e-3).max(r * 1e-4);
    (near, (d + r * 1.5).max(near * 2.0))
}

/// Frame `index` of the scripted orbit of `frames` frames that starts from `start`: the eye
/// turns once about the target around `start.up`, and the last frame is `start` exactly, so
/// a screenshot of it can be compared with an off-screen render of `start`.
pub fn scripted_camera(start: &Camera, index: u32, frames: u32) -> Camera {
    let frames = frames.max(1);
    let step = (index % frames + 1) % frames;
    if step == 0 {
        return *start;
    }
    let angle = std::f32::consts::TAU * step as f32 / frames as f32;
    let turn = Quat::from_axis_angle(start.up.normalize(), angle);
    Camera {
        eye: start.target + turn * (start.eye - start.target),
        ..*start
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const BOUNDS: Bounds = Bounds {
        centre: Vec3::ZERO,
        radius: 1.0,
    };

    fn start() -> Camera {
        Camera::fit(
            Vec3::ZERO,
            1.0,
            30.0,
            20.0,
            Projection::default(),
            16.0 / 9.0,
        )
        .unwrap()
    }

    /// A camera at `eye` looking at the origin, with near 0.1 and far 10.
    fn looking_at_origin(eye: Vec3, up: Vec3, projection: Projection) -> Camera {
        Camera::look_at(eye, Vec3::ZERO, up, projection, 0.1, 10.0).unwrap()
    }

    fn close(a: Vec3, b: Vec3) -> bool {
        (a - b).length() < 1e-4
    }

    #[test]
    fn orbit_round_trips_a_camera() {
        let cam = start();
        let orbit = Orbit::from_camera(&cam, BOUNDS);
        assert!((orbit.azimuth_deg - 30.0).abs() < 1e-3, "{orbit:?}");
        assert!((orbit.elevation_deg - 20.0).abs() < 1e-3, "{orbit:?}");
        let back = orbit.camera();
        assert!(close(back.eye, cam.eye) && close(back.target, cam.target));
        back.validate().unwrap();
    }

    #[test]
    fn orbit_respects_a_tilted_up_axis() {
        let cam = looking_at_origin(Vec3::new(5.0, 0.0, 0.0), Vec3::Z, Projection::default());
        let mut orbit = Orbit::from_camera(&cam, BOUNDS);
        assert!(close(orbit.camera().eye, cam.eye));
        // A horizontal drag turns about the camera's up (+Z): the eye keeps its z.
        orbit.rotate(100.0, 0.0);
        let turned = orbit.camera();
        assert!(turned.eye.z.abs() < 1e-4, "{}", turned.eye);
        assert!((turned.eye.length() - 5.0).abs() < 1e-3);
        assert!(close(turned.up, Vec3::Z));
    }

    #[test]
    fn dragging_right_moves_the_eye_left_and_down_raises_it() {
        let mut orbit = Orbit::from_camera(&start(), BOUNDS);
        let before = orbit.camera();
        orbit.rotate(10.0, 0.0);
        let after = orbit.camera();
        let right = before.forward().cross(before.up);
        assert!((after.eye - before.eye).dot(right) < 0.0);
        assert!((orbit.azimuth_deg - (30.0 - 10.0 * DEGREES_PER_PIXEL)).abs() < 1e-3);
        orbit.rotate(0.0, 10.0);
        assert!(orbit.camera().eye.y > after.eye.y);
        orbit.rotate(0.0, 1e6);
        assert_eq!(orbit.elevation_deg, MAX_ELEVATION_DEG);
        orbit.camera().validate().unwrap();
    }

    #[test]
    fn pan_moves_the_target_by_the_dragged_world_distance() {
        let mut orbit = Orbit::from_camera(&start(), BOUNDS);
        let cam = orbit.camera();
        let height = orbit.view_height();
        orbit.pan(0.0, 360.0, 720);
        let moved = orbit.target - cam.target;
        // Half the viewport height of drag moves the target half the visible height, along up.
        assert!((moved.length() - height * 0.5).abs() < 1e-3, "{moved}");
        let screen_up = cam.forward().cross(cam.up).cross(cam.forward()).normalize();
        assert!(moved.normalize().dot(screen_up) > 0.999);
        // The view direction is unchanged.
        assert!(close(orbit.camera().forward(), cam.forward()));
    }

    #[test]
    fn zoom_is_exponential_and_bounded() {
        let mut orbit = Orbit::from_camera(&start(), BOUNDS);
        let d = orbit.distance;
        orbit.zoom(1.0);
        assert!((orbit.distance - d * ZOOM_PER_STEP).abs() < 1e-4);
        orbit.zoom(-1.0);
        assert!((orbit.distance - d).abs() < 1e-4);
        orbit.zoom(1000.0);
        assert!((orbit.distance - 0.02).abs() < 1e-6);
        orbit.camera().validate().unwrap();
        orbit.zoom(f32::NAN);
        assert!((orbit.distance - 0.02).abs() < 1e-6);
    }

    #[test]
    fn orthographic_zoom_scales_the_view_height() {
        let cam = looking_at_origin(
            Vec3::new(0.0, 0.0, 3.0),
            Vec3::Y,
            Projection::Orthographic { height: 2.0 },
        );
        let mut orbit = Orbit::from_camera(&cam, BOUNDS);
        orbit.zoom(2.0);
        let Projection::Orthographic { height } = orbit.projection else {
            panic!("{:?}", orbit.projection);
        };
        assert!((height - 2.0 * ZOOM_PER_STEP * ZOOM_PER_STEP).abs() < 1e-5);
    }

    #[test]
    fn fit_recentres_and_matches_camera_fit() {
        let bounds = Bounds {
            centre: Vec3::new(1.0, 2.0, 3.0),
            radius: 2.0,
        };
        let mut orbit = Orbit::from_camera(&start(), bounds);
        orbit.pan(50.0, 20.0, 720);
        orbit.zoom(5.0);
        orbit.fit(16.0 / 9.0);
        let reference = Camera::fit(
            bounds.centre,
            2.0,
            0.0,
            0.0,
            Projection::default(),
            16.0 / 9.0,
        )
        .unwrap();
        assert_eq!(orbit.target, bounds.centre);
        assert!((orbit.distance - reference.eye.distance(reference.target)).abs() < 1e-4);
        let cam = orbit.camera();
        assert!(cam.near < cam.eye.distance(bounds.centre) - 2.0);
        assert!(cam.far > cam.eye.distance(bounds.centre) + 2.0);
    }

    #[test]
    fn scripted_orbit_turns_once_and_ends_on_the_start() {
        let cam = start();
        let frames = 8;
        assert_eq!(scripted_camera(&cam, frames - 1, frames), cam);
        assert_eq!(scripted_camera(&cam, 0, 1), cam);
        let radius = cam.eye.distance(cam.target);
        let mut eyes = Vec::new();
        for i in 0..frames {
            let c = scripted_camera(&cam, i, frames);
            assert_eq!(c.target, cam.target);
            assert!((c.eye.distance(c.target) - radius).abs() < 1e-4);
            assert!((c.eye.y - cam.eye.y).abs() < 1e-4, "turns about +Y");
            eyes.push(c.eye);
        }
        // Frame 3 of 8 is half-way round: opposite the start about the up axis.
        let half = eyes[3] - cam.target;
        let first = cam.eye - cam.target;
        assert!((half.x + first.x).abs() < 1e-4 && (half.z + first.z).abs() < 1e-4);
        // Deterministic: the same frame twice is the same camera.
        assert_eq!(
            scripted_camera(&cam, 5, frames),
            scripted_camera(&cam, 5, frames)
        );
    }

    #[test]
    fn the_projection_cycles_and_keeps_what_the_view_shows() {
        let camera = looking_at_origin(Vec3::new(0.0, 0.0, 5.0), Vec3::Y, Projection::default());
        let bounds = Bounds {
            centre: Vec3::ZERO,
            radius: 1.0,
        };
        let mut orbit = Orbit::from_camera(&camera, bounds);
        let shown = orbit.view_height();
        orbit.cycle_projection();
        assert_eq!(orbit.projection, Projection::Orthographic { height: shown });
        orbit.cycle_projection();
        assert!(matches!(orbit.projection, Projection::Oblique { height, .. } if height == shown));
        orbit.camera().validate().unwrap();
        orbit.cycle_projection();
        assert!(matches!(
            orbit.projection,
            Projection::ReversePerspective { .. }
        ));
        orbit.camera().validate().unwrap();
        orbit.cycle_projection();
        assert!(matches!(orbit.projection, Projection::Perspective { .. }));
        assert!((orbit.view_height() - shown).abs() < 1e-4);
    }
}
