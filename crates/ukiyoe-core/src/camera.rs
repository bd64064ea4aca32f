//! Cameras and the one mapping from world to clip space to image pixels.
//!
//! wgpu clip space: y up, depth in [0, 1] (glam's `directx` convention).
//!
//! Pixel convention, shared by the GPU passes and the tracer: x right, y down, pixel `(i, j)`
//! covers `[i, i + 1) × [j, j + 1)` so its centre is at `(i + 0.5, j + 0.5)`. Clip space is
//! wgpu's: depth in `[0, w]`.

use glam::camera::rh::{proj::directx, view::look_at_mat4};
use glam::{Mat3, Mat4, Vec2, Vec3, Vec4, Vec4Swizzles};

use crate::error::{check_range, Error, Result};

/// How the camera projects.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Projection {
    /// Perspective with a vertical field of view.
    Perspective { fov_y_deg: f32 },
    /// Orthographic, showing `height` world units vertically.
    Orthographic { height: f32 },
    /// Oblique parallel projection, the view of most ukiyo-e and Yamato-e: orthographic, with
    /// the receding axis (the view direction) drawn at `angle_deg` anticlockwise from the
    /// image's x axis, `depth_scale` of its length (cavalier 1, cabinet 0.5), measured from
    /// the target's depth; `height` world units show vertically there.
    Oblique {
        height: f32,
        angle_deg: f32,
        depth_scale: f32,
    },
    /// Reverse perspective: the centre of projection lies beyond the scene, so farther things
    /// are drawn larger. `height` world units show vertically at the target's depth d; a point
    /// at depth z appears 1 / (1 − strength (z − d) / d) times as large, so the centre is at
    /// depth d (1 + 1 / strength), beyond `far`. Strength in [0, 1); 0 is the parallel camera.
    ReversePerspective { height: f32, strength: f32 },
}

impl Default for Projection {
    fn default() -> Self {
        Projection::Perspective { fov_y_deg: 35.0 }
    }
}

/// A pinhole or orthographic camera looking from `eye` at `target`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Camera {
    pub eye: Vec3,
    pub target: Vec3,
    pub up: Vec3,
    pub projection: Projection,
    pub near: f32,
    pub far: f32,
}

/// Where the important-edge test looks from, in an object's own space (Algorithm 1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Viewer {
    /// Perspective: the camera centre.
    Point(Vec3),
    /// Orthographic: the view direction.
    Direction(Vec3),
}

impl Camera {
    /// A camera at `eye` looking at `target`; fails when they coincide or `up` is parallel
    /// to the view direction.
    pub fn look_at(
        eye: Vec3,
        target: Vec3,
        up: Vec3,
        projection: Projection,
        near: f32,
        far: f32,
    ) -> Result<Self> {
        let camera = Self {
            eye,
            target,
            up,
            projection,
            near,
            far,
        };
        camera.validate()?;
        Ok(camera)
    }

    /// A camera on a sphere about `centre` that frames a bounding sphere of `radius`,
    /// at `azimuth_deg` around +Y (0 looks down −Z from +Z) and `elevation_deg` above the
    /// horizon, for images of width/height `aspect`.
    pub fn fit(
        centre: Vec3,
        radius: f32,
        azimuth_deg: f32,
        elevation_deg: f32,
        projection: Projection,
        aspect: f32,
    ) -> Result<Self> {
        check_range("radius", radius, f32::MIN_POSITIVE, f32::MAX)?;
        check_range("aspect", aspect, 1e-3, 1e3)?;
        check_range("azimuth_deg", azimuth_deg, -1e6, 1e6)?;
        check_range("elevation_deg", elevation_deg, -89.9, 89.9)?;
        let (az, el) = (azimuth_deg.to_radians(), elevation_deg.to_radians());
        let dir = Vec3::new(el.cos() * az.sin(), el.sin(), el.cos() * az.cos());
        let (distance, projection) = match projection {
            Projection::Perspective { fov_y_deg } => {
                check_range("fov_y_deg", fov_y_deg, 1.0, 170.0)?;
                let half_y = fov_y_deg.to_radians() * 0.5;
                let half_x = (half_y.tan() * aspect).atan();
                let half = half_y.min(half_x);
                (radius * 1.05 / half.sin(), projection)
            }
            Projection::Orthographic { .. } => {
                let height = 2.1 * radius * (1.0 / aspect).max(1.0);
                (radius * 3.0, Projection::Orthographic { height })
            }
            Projection::Oblique {
                angle_deg,
                depth_scale,
                ..
            } => {
                // The receding axis moves the nearest and farthest points by up to
                // `depth_scale` radii across the image.
                let height = 2.1 * radius * (1.0 + depth_scale) * (1.0 / aspect).max(1.0);
                let oblique = Projection::Oblique {
                    height,
                    angle_deg,
                    depth_scale,
                };
                (radius * 3.0, oblique)
            }
            Projection::ReversePerspective { strength, .. } => {
                // The farthest point, a radius beyond the target, is the largest.
                let grown = 1.0 / (1.0 - strength.clamp(0.0, 0.99) / 3.0);
                let height = 2.1 * radius * grown * (1.0 / aspect).max(1.0);
                (
                    radius * 3.0,
                    Projection::ReversePerspective { height, strength },
                )
            }
        };
        Self::look_at(
            centre + dir * distance,
            centre,
            Vec3::Y,
            projection,
            (distance - radius * 1.5).max(distance * 1e-3),
            distance + radius * 1.5,
        )
    }

    /// Checks that the camera describes a usable view.
    pub fn validate(&self) -> Result<()> {
        for (name, v) in [("eye", self.eye), ("target", self.target), ("up", self.up)] {
            if !v.is_finite() {
                return Err(Error::param(name, v, "finite coordinates"));
            }
        }
        let forward = self.target - self.eye;
        if forward.length_squared() <= f32::MIN_POSITIVE {
            return Err(Error::param(
                "eye",
                self.eye,
                "a point different from target",
            ));
        }
        if forward.normalize().cross(self.up).length_squared() < 1e-12 {
            return Err(Error::param(
                "up",
                self.up,
                "a direction not parallel to the view",
            ));
        }
        check_range("near", self.near, f32::MIN_POSITIVE, f32::MAX)?;
        if !(self.far.is_finite() && self.far > self.near) {
            return Err(Error::param(
                "far",
                self.far,
                format!("a number above near ({})", self.near),
            ));
        }
        match self.projection {
            Projection::Perspective { fov_y_deg } => {
                check_range("fov_y_deg", fov_y_deg, 1.0, 170.0)
            }
            Projection::Orthographic { height } => {
                check_range("height", height, f32::MIN_POSITIVE, f32::MAX)
            }
            Projection::Oblique {
                height,
                angle_deg,
                depth_scale,
            } => {
                check_range("height", height, f32::MIN_POSITIVE, f32::MAX)?;
                check_range("angle_deg", angle_deg, -360.0, 360.0)?;
                check_range("depth_scale", depth_scale, 0.0, 4.0)
            }
            Projection::ReversePerspective { height, strength } => {
                check_range("height", height, f32::MIN_POSITIVE, f32::MAX)?;
                check_range("strength", strength, 0.0, 0.999)?;
                match self.projection_centre_depth() {
                    Some(centre) if self.far >= centre => Err(Error::param(
                        "far",
                        self.far,
                        format!(
                            "a depth before the reverse perspective's centre of projection \
                             ({centre})"
                        ),
                    )),
                    _ => Ok(()),
                }
            }
        }
    }

    /// How far beyond the eye a reverse perspective's centre of projection lies; `None` for
    /// every other projection (and for strength 0, which is parallel).
    pub fn projection_centre_depth(&self) -> Option<f32> {
        match self.projection {
            Projection::ReversePerspective { strength, .. } if strength > 0.0 => {
                Some((self.target - self.eye).length() * (1.0 + 1.0 / strength))
            }
            _ => None,
        }
    }

    /// Unit vector from eye to target.
    pub fn forward(&self) -> Vec3 {
        (self.target - self.eye).normalize()
    }

    /// World → view (right-handed, looking down −Z).
    pub fn view(&self) -> Mat4 {
        look_at_mat4(self.eye, self.target, self.up)
    }

    /// View → clip for images of width/height `aspect`, depth in `[0, 1]`.
    pub fn projection_matrix(&self, aspect: f32) -> Mat4 {
        match self.projection {
            Projection::Perspective { fov_y_deg } => {
                directx::perspective(fov_y_deg.to_radians(), aspect, self.near, self.far)
            }
            Projection::Orthographic { height } => {
                let (hx, hy) = (height * aspect * 0.5, height * 0.5);
                directx::orthographic(-hx, hx, -hy, hy, self.near, self.far)
            }
            Projection::Oblique { height, .. } => {
                let (hx, hy) = (height * aspect * 0.5, height * 0.5);
                let orthographic = directx::orthographic(-hx, hx, -hy, hy, self.near, self.far);
                orthographic * self.oblique_shear()
            }
            Projection::ReversePerspective { height, strength } => {
                let (hx, hy) = (height * aspect * 0.5, height * 0.5);
                if strength <= 0.0 {
                    return directx::orthographic(-hx, hx, -hy, hy, self.near, self.far);
                }
                // w = 1 − s (z − d) / d at depth z (view z = −z): 1 at the target's depth,
                // smaller (larger on screen) beyond it. Depth z_clip = a·view_z + b with
                // z_clip / w running from 0 at near to 1 at far.
                let (s, d, n, f) = (
                    strength,
                    (self.target - self.eye).length(),
                    self.near,
                    self.far,
                );
                let a = (1.0 + s - s * f / d) / (n - f);
                Mat4::from_cols(
                    Vec4::new(1.0 / hx, 0.0, 0.0, 0.0),
                    Vec4::new(0.0, 1.0 / hy, 0.0, 0.0),
                    Vec4::new(0.0, 0.0, a, s / d),
                    Vec4::new(0.0, 0.0, a * n, 1.0 + s),
                )
            }
        }
    }

    /// The receding axis on screen per unit of depth (view space, y up): zero but for an
    /// oblique projection.
    fn receding_axis(&self) -> Vec2 {
        match self.projection {
            Projection::Oblique {
                angle_deg,
                depth_scale,
                ..
            } => Vec2::from_angle(angle_deg.to_radians()) * depth_scale,
            _ => Vec2::ZERO,
        }
    }

    /// View space sheared so that a point deeper than the target by one unit moves by the
    /// receding axis on screen (and the target's depth stays where it is).
    fn oblique_shear(&self) -> Mat4 {
        let k = self.receding_axis();
        let depth = (self.target - self.eye).length();
        // View space looks down −z: a point at depth d has z = −d.
        Mat4::from_cols(
            Vec4::X,
            Vec4::Y,
            Vec4::new(-k.x, -k.y, 1.0, 0.0),
            Vec4::new(-k.x * depth, -k.y * depth, 0.0, 1.0),
        )
    }

    /// World → clip.
    pub fn clip_from_world(&self, aspect: f32) -> Mat4 {
        self.projection_matrix(aspect) * self.view()
    }

    /// The viewer for the silhouette test, in the space of an object placed by `transform`.
    pub fn viewer_in_object(&self, transform: Mat4) -> Viewer {
        let object_from_world = transform.inverse();
        match self.projection {
            Projection::Perspective { .. } => {
                Viewer::Point(object_from_world.transform_point3(self.eye))
            }
            Projection::Orthographic { .. }
            | Projection::Oblique { .. }
            | Projection::ReversePerspective { .. } => match self.projection_centre_depth() {
                // Lines of sight run from the viewer to the centre beyond the scene.
                Some(depth) => Viewer::Point(
                    object_from_world.transform_point3(self.eye + self.forward() * depth),
                ),
                None => {
                    Viewer::Direction(object_from_world.transform_vector3(self.view_direction()))
                }
            },
        }
    }

    /// The direction along which a parallel projection maps points to the same pixel (world
    /// space, into the scene): `forward`, tilted against the receding axis for an oblique one.
    pub fn view_direction(&self) -> Vec3 {
        let view = self.view();
        let (right, up) = (view.row(0).truncate(), view.row(1).truncate());
        let k = self.receding_axis();
        self.forward() - right * k.x - up * k.y
    }
}

/// How flat an object transform may squash a unit cube, as its volume over the product of its
/// axes' lengths (1 for any rotation and scale, 0 for a projection onto a plane): scale-free,
/// so objects of any size are accepted and only those flattened to nothing are not.
pub const MIN_TRANSFORM_SHAPE: f32 = 1e-6;

/// Checks that an object transform is finite and invertible.
pub fn validate_transform(transform: &Mat4) -> Result<()> {
    if !transform.is_finite() {
        return Err(Error::param(
            "transform",
            "a matrix with a non-finite entry",
            "a finite, invertible 4×4 matrix",
        ));
    }
    let axes = Mat3::from_mat4(*transform);
    let lengths = axes.x_axis.length() * axes.y_axis.length() * axes.z_axis.length();
    let shape = axes.determinant().abs() / lengths;
    if shape.is_nan() || shape < MIN_TRANSFORM_SHAPE || transform.determinant() == 0.0 {
        return Err(Error::param(
            "transform",
            "a singular matrix (it flattens the object; to hide an object, make it invisible)",
            "a finite, invertible 4×4 matrix",
        ));
    }
    Ok(())
}

/// An image's pixel grid.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PixelGrid {
    pub width: u32,
    pub height: u32,
}

impl PixelGrid {
    /// The grid of an output image: both sides at least 1 pixel, else an error naming the
    /// output width or height.
    pub fn output(width: u32, height: u32) -> Result<Self> {
        for (name, side) in [("output width", width), ("output height", height)] {
            if side == 0 {
                return Err(Error::param(name, side, "at least 1 pixel"));
            }
        }
        Ok(Self { width, height })
    }

    /// Width / height.
    pub fn aspect(&self) -> f32 {
        self.width as f32 / self.height as f32
    }

    /// Normalised device coordinates → continuous pixel coordinates (y down).
    pub fn ndc_to_pixel(&self, ndc: Vec2) -> Vec2 {
        Vec2::new(
            (ndc.x * 0.5 + 0.5) * self.width as f32,
            (0.5 - ndc.y * 0.5) * self.height as f32,
        )
    }

    /// The pixel that holds a continuous coordinate, if inside the image.
    pub fn pixel_of(&self, p: Vec2) -> Option<(u32, u32)> {
        let (x, y) = (p.x.floor(), p.y.floor());
        (x >= 0.0 && y >= 0.0 && x < self.width as f32 && y < self.height as f32)
            .then_some((x as u32, y as u32))
    }
}

/// An edge projected to pixels, clipped to the near/far planes and the image rectangle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ProjectedEdge {
    /// End points in pixels, in the edge's own order.
    pub p: [Vec2; 2],
    /// Whether each end point is the true projection of the mesh vertex (not a clip point).
    pub exact: [bool; 2],
}

/// Projects one object's points into one image.
#[derive(Debug, Clone, Copy)]
pub struct Projector {
    clip_from_object: Mat4,
    grid: PixelGrid,
}

impl Projector {
    /// A projector for an object placed by `transform`, seen by `camera` in `grid`.
    pub fn new(camera: &Camera, transform: Mat4, grid: PixelGrid) -> Self {
        Self {
            clip_from_object: camera.clip_from_world(grid.aspect()) * transform,
            grid,
        }
    }

    /// The combined matrix, as the GPU passes upload it.
    pub fn clip_from_object(&self) -> Mat4 {
        self.clip_from_object
    }

    /// Pixel coordinates and depth in `[0, 1]` of a point, or `None` outside the depth range.
    pub fn project_point(&self, p: Vec3) -> Option<Vec3> {
        let c = self.clip_from_object * p.extend(1.0);
        if !(c.w > 0.0 && c.z >= 0.0 && c.z <= c.w) {
            return None;
        }
        let ndc = c.xyz() / c.w;
        Some(self.grid.ndc_to_pixel(ndc.truncate()).extend(ndc.z))
    }

    /// Projects the edge `a`–`b`, clipping it in 3D against the near and far planes and in 2D
    /// against the image rectangle. `None` when nothing of it is in view.
    pub fn project_edge(&self, a: Vec3, b: Vec3) -> Option<ProjectedEdge> {
        let ca = self.clip_from_object * a.extend(1.0);
        let cb = self.clip_from_object * b.extend(1.0);
        // Near plane z >= 0 and far plane z <= w, as distances that are linear along the edge.
        let (mut t0, mut t1) = (0.0f32, 1.0f32);
        for (da, db) in [(ca.z, cb.z), (ca.w - ca.z, cb.w - cb.z)] {
            clip_interval(da, db, &mut t0, &mut t1)?;
        }
        let at = |t: f32| -> Vec4 { ca + (cb - ca) * t };
        let to_px = |c: Vec4| self.grid.ndc_to_pixel(c.xy() / c.w);
        let (pa, pb) = (to_px(at(t0)), to_px(at(t1)));
        let mut exact = [t0 == 0.0, t1 == 1.0];

        // Image rectangle, Liang–Barsky on the projected segment.
        let d = pb - pa;
        let (w, h) = (self.grid.width as f32, self.grid.height as f32);
        let (mut s0, mut s1) = (0.0f32, 1.0f32);
        for (dist_a, dist_b) in [
            (pa.x, pb.x),
            (w - pa.x, w - pb.x),
            (pa.y, pb.y),
            (h - pa.y, h - pb.y),
        ] {
            clip_interval(dist_a, dist_b, &mut s0, &mut s1)?;
        }
        if !(pa.is_finite() && pb.is_finite()) {
            return None;
        }
        exact[0] &= s0 == 0.0;
        exact[1] &= s1 == 1.0;
        // A point exactly on the right or bottom border belongs to no pixel: pull it inside.
        let inside = |p: Vec2| p.clamp(Vec2::ZERO, Vec2::new(w, h) - Vec2::splat(1e-3));
        Some(ProjectedEdge {
            p: [inside(pa + d * s0), inside(pa + d * s1)],
            exact,
        })
    }
}

/// Narrows `[t0, t1]` to where a distance, linear from `da` at 0 to `db` at 1, is non-negative.
fn clip_interval(da: f32, db: f32, t0: &mut f32, t1: &mut f32) -> Option<()> {
    if da < 0.0 && db < 0.0 {
        return None;
    }
    if da < 0.0 {
        *t0 = t0.max(da / (da - db));
    } else if db < 0.0 {
        *t1 = t1.min(da / (da - db));
    }
    (t0 <= t1).then_some(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn front_camera() -> Camera {
        Camera::look_at(
            Vec3::new(0.0, 0.0, 5.0),
            Vec3::ZERO,
            Vec3::Y,
            Projection::Perspective { fov_y_deg: 90.0 },
            0.1,
            100.0,
        )
        .unwrap()
    }

    #[test]
    fn pixel_centres_are_at_half_and_y_points_down() {
        let grid = PixelGrid {
            width: 8,
            height: 4,
        };
        assert_eq!(grid.ndc_to_pixel(Vec2::new(-1.0, 1.0)), Vec2::ZERO);
        assert_eq!(grid.ndc_to_pixel(Vec2::new(1.0, -1.0)), Vec2::new(8.0, 4.0));
        assert_eq!(grid.ndc_to_pixel(Vec2::ZERO), Vec2::new(4.0, 2.0));
        // The centre of pixel (0, 0) is half a pixel in from the top-left corner.
        let centre = grid.ndc_to_pixel(Vec2::new(-1.0 + 1.0 / 8.0, 1.0 - 1.0 / 4.0));
        assert_eq!(centre, Vec2::new(0.5, 0.5));
        assert_eq!(grid.pixel_of(Vec2::new(7.99, 0.0)), Some((7, 0)));
        assert_eq!(grid.pixel_of(Vec2::new(8.0, 0.0)), None);
    }

    #[test]
    fn target_projects_to_image_centre() {
        let p = Projector::new(
            &front_camera(),
            Mat4::IDENTITY,
            PixelGrid {
                width: 100,
                height: 50,
            },
        );
        let c = p.project_point(Vec3::ZERO).unwrap();
        assert!((c.truncate() - Vec2::new(50.0, 25.0)).length() < 1e-4);
        // +Y in the world is up, so up in the image means smaller y.
        assert!(p.project_point(Vec3::Y).unwrap().y < 25.0);
        assert!(p.project_point(Vec3::new(0.0, 0.0, 6.0)).is_none());
    }

    #[test]
    fn edges_through_the_near_plane_are_clipped_in_3d() {
        let p = Projector::new(
            &front_camera(),
            Mat4::IDENTITY,
            PixelGrid {
                width: 100,
                height: 100,
            },
        );
        // From in front of the camera to behind it.
        let e = p
            .project_edge(Vec3::new(0.0, -1.0, 0.0), Vec3::new(0.0, -1.0, 10.0))
            .unwrap();
        assert_eq!(e.exact, [true, false]);
        assert!(e
            .p
            .iter()
            .all(|q| q.is_finite() && q.y <= 100.0 && q.y >= 0.0));
        assert!(p
            .project_edge(Vec3::new(0.0, 0.0, 6.0), Vec3::new(1.0, 0.0, 7.0))
            .is_none());
    }

    #[test]
    fn edges_off_screen_are_clipped_to_the_image() {
        let p = Projector::new(
            &front_camera(),
            Mat4::IDENTITY,
            PixelGrid {
                width: 100,
                height: 100,
            },
        );
        let e = p
            .project_edge(Vec3::ZERO, Vec3::new(100.0, 0.0, 0.0))
            .unwrap();
        assert_eq!(e.exact, [true, false]);
        assert!((e.p[1].x - 100.0).abs() < 1e-2);
        assert!(p
            .project_edge(Vec3::new(50.0, 0.0, 0.0), Vec3::new(60.0, 0.0, 0.0))
            .is_none());
    }

    #[test]
    fn fit_frames_the_sphere_and_bad_cameras_fail() {
        let cam = Camera::fit(
            Vec3::ONE,
            2.0,
            30.0,
            20.0,
            Projection::default(),
            16.0 / 9.0,
        )
        .unwrap();
        let p = Projector::new(
            &cam,
            Mat4::IDENTITY,
            PixelGrid {
                width: 160,
                height: 90,
            },
        );
        for dir in [Vec3::X, Vec3::Y, Vec3::Z, -Vec3::X, -Vec3::Y, -Vec3::Z] {
            let q = p.project_point(Vec3::ONE + dir * 2.0).unwrap();
            assert!(
                q.x > 0.0 && q.x < 160.0 && q.y > 0.0 && q.y < 90.0,
                "{dir}: {q}"
            );
        }
        let same = Camera::look_at(
            Vec3::ONE,
            Vec3::ONE,
            Vec3::Y,
            Projection::default(),
            0.1,
            10.0,
        );
        assert!(matches!(same, Err(Error::InvalidParam { name: "eye", .. })));
        let parallel = Camera::look_at(
            Vec3::Y,
            Vec3::ZERO,
            Vec3::Y,
            Projection::default(),
            0.1,
            10.0,
        );
        assert!(matches!(
            parallel,
            Err(Error::InvalidParam { name: "up", .. })
        ));
        assert!(validate_transform(&Mat4::ZERO).is_err());
    }

    #[test]
    fn orthographic_viewer_is_a_direction_in_object_space() {
        let cam = Camera::look_at(
            Vec3::new(0.0, 0.0, 5.0),
            Vec3::ZERO,
            Vec3::Y,
            Projection::Orthographic { height: 2.0 },
            0.1,
            10.0,
        )
        .unwrap();
        let turned = Mat4::from_rotation_y(std::f32::consts::FRAC_PI_2);
        match cam.viewer_in_object(turned) {
            Viewer::Direction(d) => assert!((d - Vec3::X).length() < 1e-5, "{d}"),
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn an_oblique_view_maps_its_view_direction_to_one_pixel_and_recedes_at_its_angle() {
        let oblique = |depth_scale| {
            Camera::look_at(
                Vec3::new(3.0, 2.0, 4.0),
                Vec3::ZERO,
                Vec3::Y,
                Projection::Oblique {
                    height: 3.0,
                    angle_deg: 30.0,
                    depth_scale,
                },
                0.1,
                20.0,
            )
            .unwrap()
        };
        let camera = oblique(0.5);
        let grid = PixelGrid {
            width: 200,
            height: 100,
        };
        let projector = Projector::new(&camera, Mat4::IDENTITY, grid);
        let pixel = |p: Vec3| projector.project_point(p).unwrap().truncate();
        let p = Vec3::new(0.3, -0.2, 0.1);
        let along = pixel(p + camera.view_direction()) - pixel(p);
        assert!(along.length() < 1e-3, "{along}");
        // One unit deeper moves half a unit at 30° (pixels: y down, 100 px for 3 units).
        let deeper = pixel(p + camera.forward()) - pixel(p);
        let expected = Vec2::new(30f32.to_radians().cos(), -30f32.to_radians().sin()) * 0.5;
        assert!(
            (deeper / (100.0 / 3.0) - expected).length() < 1e-3,
            "{deeper}"
        );
        // Without depth it is the orthographic camera.
        let flat = Camera {
            projection: Projection::Orthographic { height: 3.0 },
            ..oblique(0.0)
        };
        assert_eq!(oblique(0.0).clip_from_world(2.0), flat.clip_from_world(2.0));
        assert!(matches!(
            oblique(0.0).viewer_in_object(Mat4::IDENTITY),
            Viewer::Direction(d) if (d - flat.forward()).length() < 1e-6
        ));
    }
}
