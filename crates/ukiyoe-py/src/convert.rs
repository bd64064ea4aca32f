//! Argument conversion between the Python package's values (its frozen dataclasses read by
//! attribute name, small dicts read by key, numpy arrays) and the core's types. No rendering
//! logic lives here.

use glam::{Mat4, Vec2};
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use ukiyoe_core::camera::{Camera, Projection};
use ukiyoe_core::frame::Timings;
use ukiyoe_core::important::dominant_kind;
use ukiyoe_core::link::Polyline;
use ukiyoe_core::params::{EdgeKindSwitches, KindWidths, LineParams};
use ukiyoe_core::scene::{Light, Object, Scene};
use ukiyoe_core::style::{
    Brush, BuiltinPattern, ColourStyle, Fill, HiddenLines, Image, KindInks, LineStyle, Noise,
    PatternSource, Rgb, Shading, StrokeWeight,
};
use ukiyoe_core::{Error, Result};

use crate::arrays::{read_only, rows_array};
use crate::error::core_error;
use crate::image::PyImage;
use crate::mesh::PyMesh;
use crate::scene::{PyLineStyle, PySceneObject};

/// A camera, by name: `ukiyoe.Camera._native` gives a dict of `eye`, `target`, `up`,
/// `orthographic`, `size` (fov_y_deg or height), `near` and `far`.
#[derive(FromPyObject)]
pub struct CameraDesc {
    #[pyo3(item)]
    eye: [f32; 3],
    #[pyo3(item)]
    target: [f32; 3],
    #[pyo3(item)]
    up: [f32; 3],
    #[pyo3(item)]
    projection: String,
    #[pyo3(item)]
    size: f32,
    #[pyo3(item)]
    near: f32,
    #[pyo3(item)]
    far: f32,
    #[pyo3(item)]
    angle_deg: f32,
    #[pyo3(item)]
    depth_scale: f32,
    #[pyo3(item)]
    strength: f32,
}

impl CameraDesc {
    /// The validated core camera.
    pub fn to_core(&self) -> Result<Camera> {
        Camera::look_at(
            self.eye.into(),
            self.target.into(),
            self.up.into(),
            projection(
                &self.projection,
                self.size,
                [self.angle_deg, self.depth_scale, self.strength],
            )?,
            self.near,
            self.far,
        )
    }
}

/// The projection a camera description names (`ukiyoe.Projection`'s values): `size` is the
/// field of view (degrees) or the world height; `[angle_deg, depth_scale, strength]` are the
/// oblique projection's receding axis and the reverse perspective's strength.
pub fn projection(
    kind: &str,
    size: f32,
    [angle_deg, depth_scale, strength]: [f32; 3],
) -> Result<Projection> {
    match kind {
        "perspective" => Ok(Projection::Perspective { fov_y_deg: size }),
        "orthographic" => Ok(Projection::Orthographic { height: size }),
        "oblique" => Ok(Projection::Oblique {
            height: size,
            angle_deg,
            depth_scale,
        }),
        "reverse" => Ok(Projection::ReversePerspective {
            height: size,
            strength,
        }),
        other => Err(Error::param(
            "projection",
            other,
            "perspective, orthographic, oblique or reverse",
        )),
    }
}

/// The camera description of a core camera (the inverse of [`CameraDesc::to_core`]):
/// (eye, target, up, projection, size, near, far, angle_deg, depth_scale, strength).
pub type CameraOut = (
    [f32; 3],
    [f32; 3],
    [f32; 3],
    &'static str,
    f32,
    f32,
    f32,
    f32,
    f32,
    f32,
);

pub fn camera_out(camera: &Camera) -> CameraOut {
    // Python's defaults for what a projection does not use.
    let (mut angle_deg, mut depth_scale, mut strength) = (45.0, 0.5, 0.5);
    let (kind, size) = match camera.projection {
        Projection::Perspective { fov_y_deg } => ("perspective", fov_y_deg),
        Projection::Orthographic { height } => ("orthographic", height),
        Projection::Oblique {
            height,
            angle_deg: angle,
            depth_scale: scale,
        } => {
            (angle_deg, depth_scale) = (angle, scale);
            ("oblique", height)
        }
        Projection::ReversePerspective {
            height,
            strength: s,
        } => {
            strength = s;
            ("reverse", height)
        }
    };
    (
        camera.eye.to_array(),
        camera.target.to_array(),
        camera.up.to_array(),
        kind,
        size,
        camera.near,
        camera.far,
        angle_deg,
        depth_scale,
        strength,
    )
}

/// A `ukiyoe.Noise`, by its attributes.
#[derive(FromPyObject)]
pub struct NoiseDesc {
    #[pyo3(attribute)]
    strength: f32,
    #[pyo3(attribute)]
    scale: f32,
}

impl NoiseDesc {
    pub fn into_core(self) -> Noise {
        Noise {
            strength: self.strength,
            scale: self.scale,
        }
    }
}

/// A `ukiyoe.Texture`, by the native image it holds.
#[derive(FromPyObject)]
pub struct TextureDesc<'py> {
    #[pyo3(attribute("_native"))]
    image: Bound<'py, PyImage>,
}

impl TextureDesc<'_> {
    fn into_core(self) -> Image {
        self.image.get().image()
    }
}

/// A pattern motif: a `ukiyoe.Texture`, or a `ukiyoe.BuiltinPattern` by its value.
#[derive(FromPyObject)]
enum MotifDesc<'py> {
    Texture(TextureDesc<'py>),
    Builtin {
        #[pyo3(attribute)]
        value: String,
    },
}

#[derive(FromPyObject)]
struct PatternDesc<'py> {
    #[pyo3(attribute)]
    motif: MotifDesc<'py>,
    #[pyo3(attribute)]
    ink: Rgb,
    #[pyo3(attribute)]
    scale: f32,
}

#[derive(FromPyObject)]
struct Bokashi1Desc {
    #[pyo3(attribute)]
    shade: Rgb,
    #[pyo3(attribute)]
    strength_mod: f32,
    #[pyo3(attribute)]
    offset: f32,
    #[pyo3(attribute)]
    rate: f32,
    #[pyo3(attribute)]
    view_mod: f32,
}

#[derive(FromPyObject)]
struct Bokashi2Desc {
    #[pyo3(attribute)]
    shade: Rgb,
    /// A `ukiyoe.Shading`, by its value.
    #[pyo3(attribute("shading"))]
    shading: ShadingDesc,
}

#[derive(FromPyObject)]
struct ShadingDesc {
    #[pyo3(attribute)]
    value: String,
}

/// A fill: a `ukiyoe.Flat`, `Pattern`, `Bokashi1` or `Bokashi2`, chosen by its type and read
/// by its attributes.
pub struct FillDesc(Fill);

impl FillDesc {
    pub fn into_core(self) -> Fill {
        self.0
    }
}

impl<'a, 'py> FromPyObject<'a, 'py> for FillDesc {
    type Error = PyErr;

    fn extract(obj: Borrowed<'a, 'py, PyAny>) -> PyResult<Self> {
        let kind: String = obj.get_type().name()?.extract()?;
        let fill = match kind.as_str() {
            "Flat" => Fill::Flat,
            "Pattern" => {
                let PatternDesc { motif, ink, scale } = obj.extract()?;
                let source = match motif {
                    MotifDesc::Texture(texture) => PatternSource::Image(texture.into_core()),
                    MotifDesc::Builtin { value } => PatternSource::Builtin(
                        BuiltinPattern::from_name(&value).map_err(core_error)?,
                    ),
                };
                Fill::Pattern { source, ink, scale }
            }
            "Bokashi1" => {
                let Bokashi1Desc {
                    shade,
                    strength_mod,
                    offset,
                    rate,
                    view_mod,
                } = obj.extract()?;
                Fill::Bokashi1 {
                    shade,
                    strength_mod,
                    offset,
                    rate,
                    view_mod,
                }
            }
            "Bokashi2" => {
                let Bokashi2Desc { shade, shading } = obj.extract()?;
                let shading = match shading.value.as_str() {
                    "gouraud" => Shading::Gouraud,
                    "phong" => Shading::Phong,
                    other => {
                        return Err(core_error(Error::param(
                            "shading",
                            other,
                            "gouraud or phong",
                        )))
                    }
                };
                Fill::Bokashi2 { shading, shade }
            }
            other => {
                return Err(core_error(Error::param(
                    "fill",
                    other,
                    "Flat, Pattern, Bokashi1 or Bokashi2",
                )))
            }
        };
        Ok(FillDesc(fill))
    }
}

/// A `ukiyoe.LineStyle`, by its attributes.
#[derive(FromPyObject)]
pub struct LineDesc<'py> {
    #[pyo3(attribute)]
    enabled: bool,
    #[pyo3(attribute)]
    ink: Rgb,
    #[pyo3(attribute)]
    silhouette_ink: Option<Rgb>,
    #[pyo3(attribute)]
    boundary_ink: Option<Rgb>,
    #[pyo3(attribute)]
    crease_ink: Option<Rgb>,
    #[pyo3(attribute)]
    hidden_lines: bool,
    #[pyo3(attribute)]
    hidden_ink: Option<Rgb>,
    #[pyo3(attribute)]
    hidden_opacity: f32,
    #[pyo3(attribute)]
    hidden_width_scale: f32,
    #[pyo3(attribute)]
    hidden_dash_px: f32,
    #[pyo3(attribute)]
    hidden_gap_px: f32,
    #[pyo3(attribute)]
    depth_width_factors: (f32, f32),
    #[pyo3(attribute)]
    taper_start_px: Option<f32>,
    #[pyo3(attribute)]
    taper_end_px: Option<f32>,
    #[pyo3(attribute)]
    taper_curve: f32,
    #[pyo3(attribute)]
    min_width_px: f32,
    #[pyo3(attribute)]
    brush: Option<TextureDesc<'py>>,
    #[pyo3(attribute)]
    boundaries: bool,
    #[pyo3(attribute)]
    creases: bool,
    #[pyo3(attribute)]
    silhouettes: bool,
    #[pyo3(attribute)]
    crease_angle_deg: f32,
    #[pyo3(attribute)]
    search_width_px: u32,
    #[pyo3(attribute)]
    max_misses: u32,
    #[pyo3(attribute)]
    link_depth: u32,
    #[pyo3(attribute)]
    max_link_angle_deg: f32,
    #[pyo3(attribute)]
    stroke_width_px: f32,
    #[pyo3(attribute)]
    silhouette_width_scale: f32,
    #[pyo3(attribute)]
    boundary_width_scale: f32,
    #[pyo3(attribute)]
    crease_width_scale: f32,
    #[pyo3(attribute)]
    min_length_px: f32,
    #[pyo3(attribute)]
    scale_limit: f32,
}

impl LineDesc<'_> {
    pub fn into_core(self) -> LineStyle {
        LineStyle {
            params: LineParams {
                kinds: EdgeKindSwitches {
                    boundaries: self.boundaries,
                    creases: self.creases,
                    silhouettes: self.silhouettes,
                },
                crease_angle_deg: self.crease_angle_deg,
                search_width_px: self.search_width_px,
                max_misses: self.max_misses,
                link_depth: self.link_depth,
                max_link_angle_deg: self.max_link_angle_deg,
                stroke_width_px: self.stroke_width_px,
                kind_widths: KindWidths {
                    silhouette: self.silhouette_width_scale,
                    boundary: self.boundary_width_scale,
                    crease: self.crease_width_scale,
                },
                min_length_px: self.min_length_px,
                scale_limit: self.scale_limit,
            },
            ink: self.ink,
            kind_inks: KindInks {
                silhouette: self.silhouette_ink,
                boundary: self.boundary_ink,
                crease: self.crease_ink,
            },
            brush: self
                .brush
                .map_or(Brush::Ink, |b| Brush::Image(b.into_core())),
            enabled: self.enabled,
            hidden: HiddenLines {
                enabled: self.hidden_lines,
                ink: self.hidden_ink,
                opacity: self.hidden_opacity,
                width_scale: self.hidden_width_scale,
                dash_px: self.hidden_dash_px,
                gap_px: self.hidden_gap_px,
            },
            weight: StrokeWeight {
                depth_factors: [self.depth_width_factors.0, self.depth_width_factors.1],
                taper_start_px: self.taper_start_px,
                taper_end_px: self.taper_end_px,
                taper_curve: self.taper_curve,
                min_width_px: self.min_width_px,
            },
        }
    }
}

/// A `ukiyoe.Mesh`, by the native mesh it holds.
#[derive(FromPyObject)]
struct MeshDesc<'py> {
    #[pyo3(attribute("_native"))]
    mesh: Bound<'py, PyMesh>,
}

/// A `ukiyoe.LineStyle`, by the native style it holds.
#[derive(FromPyObject)]
struct LineStyleDesc<'py> {
    #[pyo3(attribute("_native"))]
    style: Bound<'py, PyLineStyle>,
}

/// A `ukiyoe.SceneObject`, by its attributes (its transform comes beside it, composed for
/// the frame's origin).
#[derive(FromPyObject)]
pub struct ObjectDesc<'py> {
    #[pyo3(attribute)]
    mesh: MeshDesc<'py>,
    #[pyo3(attribute)]
    colour: Rgb,
    #[pyo3(attribute)]
    fill: FillDesc,
    #[pyo3(attribute)]
    noise: NoiseDesc,
    #[pyo3(attribute)]
    lines: LineStyleDesc<'py>,
    #[pyo3(attribute)]
    visible: bool,
}

impl ObjectDesc<'_> {
    /// The core object at the origin (the transform is the frame's to give).
    pub fn into_core(self) -> Object {
        Object {
            mesh: self.mesh.mesh.get().shared(),
            transform: Mat4::IDENTITY,
            colour: ColourStyle {
                colour: self.colour,
                fill: self.fill.into_core(),
                noise: self.noise.into_core(),
            },
            lines: self.lines.style.get().style(),
            visible: self.visible,
        }
    }
}

/// A scene, by name: `ukiyoe.Scene._native` gives a dict of `objects`, each a
/// (`SceneObject._core`, the native copy of its mesh and styles; 16 floats of its object →
/// world matrix in row-major order), and `lights`, each (position, strength), the strength
/// None for full strength at the centre of the visible objects.
#[derive(FromPyObject)]
pub struct SceneDesc<'py> {
    #[pyo3(item)]
    objects: Vec<(Bound<'py, PySceneObject>, [f32; 16])>,
    #[pyo3(item)]
    lights: Vec<([f32; 3], Option<f32>)>,
}

impl SceneDesc<'_> {
    /// The core scene, not yet validated (the core validates it where it is used).
    pub fn into_core(self) -> Scene {
        let objects = self
            .objects
            .into_iter()
            .map(|(object, rows)| Object {
                transform: mat4_from_rows(rows),
                ..object.get().object().clone()
            })
            .collect();
        let mut scene = Scene {
            objects,
            lights: Vec::with_capacity(self.lights.len()),
        };
        for (position, strength) in self.lights {
            let position = position.into();
            let light = match strength {
                Some(strength) => Light { position, strength },
                None => scene.light_at_full_strength(position),
            };
            scene.lights.push(light);
        }
        scene
    }
}

/// A row-major 4×4 matrix (numpy's order) as glam's column-major `Mat4`.
pub fn mat4_from_rows(rows: [f32; 16]) -> Mat4 {
    Mat4::from_cols_array(&rows).transpose()
}

/// One polyline, its arrays read-only: (object index, (k, 2) float32 points, (m,) uint32
/// global edge ids, stroke id, brush origin in pixels, (m,) float32 brush coordinate of each
/// edge's start, (m,) uint8 kind flags of each edge, whether it is visible (false for a hidden
/// line), (k,) float32 width factor of each point for its depth, empty when the width does not
/// vary, and the stroke's kind flag by most of its edges, 0 for none: Python inks and scales
/// strokes by it, a per-stroke count that costs more there than here).
pub type PolylineOut<'py> = (
    u32,
    Bound<'py, PyArray2<f32>>,
    Bound<'py, PyArray1<u32>>,
    u64,
    f32,
    Bound<'py, PyArray1<f32>>,
    Bound<'py, PyArray1<u8>>,
    bool,
    Bound<'py, PyArray1<f32>>,
    u8,
);

pub fn polylines_out<'py>(
    py: Python<'py>,
    polylines: &[Polyline],
) -> PyResult<Vec<PolylineOut<'py>>> {
    polylines
        .iter()
        .map(|p| {
            let points = rows_array::<f32, 2>(py, bytemuck::cast_slice::<Vec2, f32>(&p.points))?;
            Ok((
                p.object,
                read_only(points),
                read_only(PyArray1::from_slice(py, &p.edges)),
                p.id,
                p.arc_origin_px,
                read_only(PyArray1::from_slice(py, &p.edge_arc_px)),
                read_only(PyArray1::from_slice(py, &p.edge_kinds)),
                !p.hidden,
                read_only(PyArray1::from_slice(py, &p.width_factors)),
                dominant_kind(&p.edge_kinds),
            ))
        })
        .collect()
}

/// A frame's polylines, kept native until Python first asks for them: a frame wanted only
/// for its image never turns thousands of them into arrays.
#[pyclass(name = "Polylines", module = "ukiyoe._ukiyoe", frozen)]
pub struct PyPolylines {
    polylines: Vec<Polyline>,
}

impl PyPolylines {
    pub fn new(polylines: Vec<Polyline>) -> Self {
        Self { polylines }
    }
}

#[pymethods]
impl PyPolylines {
    fn __len__(&self) -> usize {
        self.polylines.len()
    }

    /// The polylines as the analysis functions give them (see [`polylines_out`]).
    fn tuples<'py>(&self, py: Python<'py>) -> PyResult<Vec<PolylineOut<'py>>> {
        polylines_out(py, &self.polylines)
    }
}

/// Stage timings as (stage, milliseconds), in pipeline order.
pub type TimingsOut = Vec<(&'static str, f64)>;

pub fn timings_out(timings: &Timings) -> TimingsOut {
    timings.stages().to_vec()
}
