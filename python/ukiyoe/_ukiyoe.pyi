"""Native core of ukiyoe (private: use the ``ukiyoe`` package).

Styles cross as the Python package's own frozen dataclasses, read by attribute name; scenes,
cameras and renderer options as small dicts read by key (``Scene._native``,
``Camera._native``, ``renderer._options``); arrays as C-contiguous numpy arrays; user images,
line styles and scene objects as native ``Image``, ``LineStyle`` and ``SceneObject`` values
built once and read by every frame; a frame's polylines as a native ``Polylines``.
"""

from collections.abc import Sequence
from typing import Literal, TypedDict, final

import numpy as np
import numpy.typing as npt

__all__ = [
    "Image",
    "Polylines",
    "analyse",
    "important_edges",
    "link",
    "max_edge_id",
    "scan",
    "strips",
    "trace",
    "fit_camera",
    "project_points",
    "validate_camera",
    "coherence",
    "_raise_for_test",
    "list_adapters",
    "validate_render_options",
    "Renderer",
    "scene_bounds",
    "validate_colour_style",
    "LineStyle",
    "SceneObject",
    "validate_scene",
    "validate_transform",
    "Mesh",
    "show",
    "__version__",
    "DEFAULT_DEPTH_BIAS",
    "DEFAULT_LIGHT_OFFSET",
    "STAGES",
    "PAPER_COLOUR",
]

__version__: str
PAPER_COLOUR: list[float]
"""The washi paper's colour (``frame::PAPER_COLOUR``)."""
STAGES: list[str]
"""Stage names of the timings, in pipeline order (``Timings::NAMES``)."""
DEFAULT_LIGHT_OFFSET: list[float]
"""Where the default light sits, in radii of the visible objects from their centre."""
DEFAULT_DEPTH_BIAS: tuple[int, float]
"""The reference pass's default depth bias: (constant, slope-scaled)."""

_Vec3 = tuple[float, float, float]
_RGB = tuple[float, float, float]

class _Options(TypedDict):
    """Renderer options, by name (``ukiyoe.renderer._options``)."""

    width: int
    height: int
    reference_scale: float
    paper: bool
    background: _RGB
    depth_bias: int
    depth_bias_slope: float

class _CameraDesc(TypedDict):
    """A camera, by name (``ukiyoe.Camera._native``)."""

    eye: _Vec3
    target: _Vec3
    up: _Vec3
    projection: str
    size: float
    near: float
    far: float
    angle_deg: float
    depth_scale: float
    strength: float

_CameraOut = tuple[_Vec3, _Vec3, _Vec3, str, float, float, float, float, float, float]
"""(eye, target, up, projection, fov_y_deg or height, near, far, the oblique projection's
angle_deg and depth_scale, the reverse perspective's strength)."""

_Fill = object
"""A ``ukiyoe.Flat``, ``Pattern``, ``Bokashi1`` or ``Bokashi2``: chosen by its type, read by
its attributes."""

_Noise = object
"""A ``ukiyoe.Noise``, read by its attributes (``strength``, ``scale``)."""

_LineStyle = object
"""A ``ukiyoe.LineStyle``, read by its attributes."""

_SceneObject = object
"""A ``ukiyoe.SceneObject``, read by its attributes (``mesh``, ``colour``, ``fill``,
``noise``, ``lines``, ``visible``)."""

@final
class SceneObject:
    """A ``ukiyoe.SceneObject``'s mesh and styles converted once (``SceneObject._core``)."""

    def __new__(cls, obj: _SceneObject) -> SceneObject: ...

class _SceneDesc(TypedDict):
    """A scene, by name (``ukiyoe.Scene._native``): each object beside the 16 floats of its
    row-major object-to-world matrix for the frame, each light as (position, strength), the
    strength None for full strength at the centre of the visible objects."""

    objects: list[tuple[SceneObject, tuple[float, ...]]]
    lights: list[tuple[_Vec3, float | None]]

_PolylineOut = tuple[
    int,
    npt.NDArray[np.float32],
    npt.NDArray[np.uint32],
    int,
    float,
    npt.NDArray[np.float32],
    npt.NDArray[np.uint8],
    bool,
    npt.NDArray[np.float32],
    int,
]
"""(object index, (k, 2) float32 points, (m,) uint32 global edge ids, stroke id, brush
origin, (m,) float32 brush coordinate per edge, (m,) uint8 kind flags per edge, visible:
False for a hidden line, (k,) float32 width factor per point, empty when it does not vary,
the stroke's kind flag by most of its edges, 0 for none)."""

@final
class Polylines:
    """A rendered frame's polylines, kept native until they are asked for."""

    def __len__(self) -> int: ...
    def tuples(self) -> list[_PolylineOut]:
        """The polylines as the analysis functions give them."""

_Timings = list[tuple[str, float]]
"""(stage, milliseconds) in pipeline order."""

@final
class Image:
    """An RGBA image, ``(h, w, 4) uint8``, top row first (immutable)."""

    def __new__(cls, rgba: npt.NDArray[np.uint8]) -> Image: ...
    @property
    def width(self) -> int:
        """Width in pixels."""
    @property
    def height(self) -> int:
        """Height in pixels."""

@final
class Mesh:
    """A welded, validated triangle mesh with its edge graph (immutable).

    Built from ``positions`` ``(n, 3) float32`` and ``faces`` ``(m, 3) uint32``, both
    C-contiguous. Vertices at the same position are welded; degenerate and repeated triangles
    are dropped and windings made consistent, each counted.
    """

    def __new__(cls, positions: npt.NDArray[np.float32], faces: npt.NDArray[np.uint32]) -> Mesh: ...
    @property
    def id(self) -> int:
        """A process-unique id of this mesh."""
    @property
    def vertex_count(self) -> int:
        """Number of welded vertices."""
    @property
    def triangle_count(self) -> int:
        """Number of triangles kept (degenerate ones removed)."""
    @property
    def edge_count(self) -> int:
        """Number of edges in the welded edge graph."""
    @property
    def dropped_degenerate(self) -> int:
        """Number of input triangles dropped as degenerate."""
    @property
    def duplicate_faces(self) -> int:
        """Number of triangles dropped because an earlier one has the same vertices."""
    @property
    def flipped_faces(self) -> int:
        """Number of triangles turned round to wind like their neighbours."""
    @property
    def non_orientable_parts(self) -> int:
        """Number of connected parts that no winding makes consistent (Möbius strips)."""
    @property
    def centre(self) -> list[float]:
        """Centre of the bounding box, in object units."""
    @property
    def radius(self) -> float:
        """Radius of the sphere about ``centre`` that holds every vertex."""
    def positions(self) -> npt.NDArray[np.float32]:
        """Welded vertex positions, ``(n, 3) float32``."""
    def triangles(self) -> npt.NDArray[np.uint32]:
        """Triangles over welded vertices, ``(m, 3) uint32``."""
    def face_normals(self) -> npt.NDArray[np.float32]:
        """Unit normal of each triangle, ``(m, 3) float32``."""

@final
class Renderer:
    """A GPU renderer. Calls from several threads take turns; none holds the GIL while it
    renders."""

    def __new__(cls, options: _Options) -> Renderer: ...
    def set_options(self, options: _Options) -> None:
        """Changes the options, keeping the device and the uploaded meshes."""
    @property
    def adapter(self) -> tuple[str, str, str, str, str, int, int]:
        """(name, backend, driver, driver_info, device_type, max_texture_side,
        max_buffer_bytes)."""
    @property
    def coherent(self) -> bool:
        """Whether each frame continues the strokes of the one before."""
    @coherent.setter
    def coherent(self, coherent: bool) -> None: ...
    def reset(self) -> None:
        """Forgets the remembered chains."""
    @property
    def reference_size(self) -> tuple[int, int]:
        """(width, height) of the reference id image."""
    def render_frame(
        self, scene: _SceneDesc, camera: _CameraDesc, keep_ids: bool
    ) -> tuple[
        npt.NDArray[np.uint8],
        npt.NDArray[np.uint32] | None,
        Polylines,
        _Timings,
    ]:
        """Renders one frame of a scene description seen by a camera description."""
    def render_frame_ahead(
        self,
        scene: _SceneDesc,
        camera: _CameraDesc,
        next_camera: _CameraDesc | None,
        keep_ids: bool,
    ) -> tuple[
        npt.NDArray[np.uint8],
        npt.NDArray[np.uint32] | None,
        Polylines,
        _Timings,
    ]:
        """One frame of a sequence, the next one (the same scene seen by `next_camera`)
        submitted to the GPU before this one's analysis."""
    def reference_image(self, scene: _SceneDesc, camera: _CameraDesc) -> npt.NDArray[np.uint32]:
        """The reference pass alone: the (h, w) uint32 id image."""
    def render_plain(self, scene: _SceneDesc, camera: _CameraDesc) -> npt.NDArray[np.uint8]:
        """The plain Lambert render alone (the baseline): (h, w, 4) uint8."""

def list_adapters() -> list[str]:
    """Every adapter this machine offers, best first, as "name (backend, device type)"."""

def validate_render_options(options: _Options) -> None:
    """Checks renderer options (sizes, reference scale, colours) without opening a device."""

def validate_colour_style(colour: _RGB, fill: _Fill, noise: _Noise) -> None:
    """Checks a colour-block description, raising ValueError naming the first bad field."""

@final
class LineStyle:
    """A ``ukiyoe.LineStyle`` converted and checked once (``ukiyoe.LineStyle._native``): a
    frame reads it rather than the style's fields."""

    def __new__(cls, lines: _LineStyle) -> LineStyle:
        """Converts a keyblock description, raising ValueError naming the first bad field."""

def validate_transform(rows: Sequence[float]) -> None:
    """Checks an object transform (16 floats, row-major): ValueError unless finite and
    invertible."""

def validate_scene(scene: _SceneDesc) -> None:
    """Checks a whole scene description, raising ValueError naming the first bad part."""

def scene_bounds(scene: _SceneDesc) -> tuple[list[float], float] | None:
    """The bounding sphere (centre, radius) of the visible objects, or None when there are
    none."""

def validate_camera(camera: _CameraDesc) -> None:
    """Checks a camera description (eye ≠ target, up not along the view, near < far, ...)."""

def fit_camera(
    centre: _Vec3 | npt.NDArray[np.float32],
    radius: float,
    azimuth_deg: float,
    elevation_deg: float,
    projection_kind: str,
    fov_y_deg: float,
    angle_deg: float,
    depth_scale: float,
    strength: float,
    aspect: float,
) -> _CameraOut:
    """A camera on a sphere about ``centre`` that frames a bounding sphere of ``radius``."""

def project_points(
    camera: _CameraDesc,
    transform: tuple[float, ...],
    points: npt.NDArray[np.float32],
    width: int,
    height: int,
) -> npt.NDArray[np.float32]:
    """Projects (n, 3) float32 points of an object placed by ``transform`` to (n, 3) float32
    pixel x, y and depth; NaN rows for points outside the depth range."""

def important_edges(
    scene: _SceneDesc, camera: _CameraDesc
) -> list[tuple[int, int, npt.NDArray[np.uint32], npt.NDArray[np.uint8]]]:
    """Important edges of every object: (object, id_offset, local ids, kinds)."""

def max_edge_id(scene: _SceneDesc) -> int:
    """The largest edge id of a scene (ids run from 1 to it)."""

def scan(ids: npt.NDArray[np.uint32], max_id: int) -> npt.NDArray[np.uint32]:
    """The ids present in an id image, ascending (0 and ids above ``max_id`` ignored)."""

def trace(
    scene: _SceneDesc, camera: _CameraDesc, ids: npt.NDArray[np.uint32]
) -> list[tuple[int, npt.NDArray[np.float32], npt.NDArray[np.bool_]]]:
    """Every visible important edge traced: (id, (s, 2, 2) segment ends, (s, 2) touches)."""

def link(scene: _SceneDesc, camera: _CameraDesc, ids: npt.NDArray[np.uint32]) -> list[_PolylineOut]:
    """Traced segments linked into polylines, in reference pixels."""

def strips(
    scene: _SceneDesc, camera: _CameraDesc, ids: npt.NDArray[np.uint32], width: int, height: int
) -> tuple[npt.NDArray[np.uint32], npt.NDArray[np.uint32]]:
    """The stroke ribbons: ((n, 10) uint32 vertex rows, (t, 3) uint32 triangles)."""

def analyse(
    scene: _SceneDesc, camera: _CameraDesc, ids: npt.NDArray[np.uint32], width: int, height: int
) -> tuple[list[_PolylineOut], _Timings]:
    """The whole analysis of an id image: polylines in output pixels and stage timings."""

def show(
    scene: _SceneDesc,
    camera: _CameraDesc | None,
    options: _Options,
    vsync: bool,
    frames: int | None,
    screenshot: str | None,
    title: str,
) -> tuple[int, float, _Timings]:
    """Opens a window on a scene description and runs until it is closed (or, with
    ``frames``, for that many frames of a scripted orbit). ``camera`` None frames the whole
    scene. ``screenshot`` is where S saves and where the last scripted frame is written."""

def _raise_for_test(
    kind: Literal["bad_input", "no_adapter", "display", "device", "panic"],
) -> None:
    """Raises the exception a kind of core failure maps to (for the tests)."""

def coherence(
    frames: list[
        list[tuple[npt.NDArray[np.float32], npt.NDArray[np.uint32], npt.NDArray[np.float32]]]
    ],
    end_tolerance_px: float,
) -> tuple[int, float, float, float, float, int, int, float, float]:
    """How much each frame's strokes change from the frame before, summed over ``frames``:
    (frame pairs, links kept, same chain, ends moved per frame, ends moved share, persisting
    strokes, reversed strokes, arc-length slide median and p95 in pixels)."""
