"""The renderer: one GPU device, reused across frames (meshes are uploaded once)."""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from itertools import islice
from typing import Any, cast

import numpy as np

from . import _ukiyoe
from ._checks import _count, _flag, _number
from ._kinds import _KIND_OF_FLAG
from .camera import Camera
from .errors import _type_error
from .frame import Frame, Stroke
from .scene import Scene, _native_view, _readonly
from .styles import PAPER_COLOUR, RGB, ColourLike, LineStyle, rgb

__all__ = ["Renderer", "AdapterInfo", "list_adapters", "PAPER_COLOUR"]

_DEPTH_BIAS, _DEPTH_BIAS_SLOPE = _ukiyoe.DEFAULT_DEPTH_BIAS
"""The core's reference-pass depth bias defaults (constant, slope-scaled)."""

"""The default background: unbleached washi."""


@dataclass(frozen=True)
class AdapterInfo:
    """The GPU adapter a renderer runs on.

    ``device_type`` is e.g. ``"Cpu"`` for lavapipe/llvmpipe; ``max_texture_side`` is the
    largest image side the device accepts, in pixels, and ``max_buffer_bytes`` its largest
    buffer: an image (4 bytes a pixel) is read back through one, so it bounds width × height.
    """

    name: str
    backend: str
    driver: str
    driver_info: str
    device_type: str
    max_texture_side: int
    max_buffer_bytes: int

    @property
    def is_software(self) -> bool:
        """True for CPU rasterisers (Mesa's llvmpipe / lavapipe)."""
        name = self.name.lower()
        return self.device_type.lower() == "cpu" or "llvmpipe" in name or "lavapipe" in name


def list_adapters() -> list[str]:
    """Every adapter this machine offers, best first, as ``"name (backend, device type)"``.

    ``UKIYOE_ADAPTER`` (a case-insensitive part of a name) picks one for new renderers.
    """
    return list(_ukiyoe.list_adapters())


class Renderer:
    """Renders scenes to ``width`` x ``height`` images.

    ``reference_scale`` ([0.25, 2]) sizes the reference (edge id) image relative to the
    output: larger finds lines more precisely, smaller reads back and scans fewer pixels. At
    1 the meshes are rasterised once a frame (at other scales twice), which on a CPU driver
    such as lavapipe makes 1 the fastest for meshes of many triangles. ``paper`` draws washi
    paper under everything; elsewhere the ``background`` colour shows. ``depth_bias`` (steps of
    the depth format) and ``depth_bias_slope`` (times a face's depth change per pixel) push
    meshes back in the depth the edges are tested against, so their own edges are not hidden
    by them; the colour blocks keep exact depth.

    ``coherent`` (on by default) makes each frame continue the strokes of the one before:
    chains are seeded where they were and prefer their previous neighbours, keep their
    :attr:`Stroke.id` and carry their brush coordinate, so tapers and brush texture hold
    still in an animation. Off, every frame depends on scene and camera alone, as in the
    paper. :meth:`reset` forgets the remembered strokes; a changed mesh or line style starts
    that object afresh, and so does a change of size or reference scale.

    Raises ValueError for bad sizes or numbers and :class:`ukiyoe.NoAdapterError` when no
    GPU adapter (not even lavapipe) can be opened.
    """

    def __init__(
        self,
        width: int = 1280,
        height: int = 720,
        *,
        reference_scale: float = 1.0,
        paper: bool = True,
        background: ColourLike = PAPER_COLOUR,
        depth_bias: int = _DEPTH_BIAS,
        depth_bias_slope: float = _DEPTH_BIAS_SLOPE,
        coherent: bool = True,
    ) -> None:
        options = _options(
            width, height, reference_scale, paper, background, depth_bias, depth_bias_slope
        )
        coherent = _flag("coherent", coherent)
        self._native = _ukiyoe.Renderer(options)
        self._native.coherent = coherent
        self._options = options

    @property
    def coherent(self) -> bool:
        """Whether each frame continues the strokes of the one before."""
        return bool(self._native.coherent)

    @coherent.setter
    def coherent(self, value: bool) -> None:
        self._native.coherent = _flag("coherent", value)

    def reset(self) -> None:
        """Forgets the strokes of earlier frames: the next frame is drawn as a fresh renderer
        would draw it."""
        self._native.reset()

    @property
    def width(self) -> int:
        """Output width in pixels."""
        return int(self._options["width"])

    @property
    def height(self) -> int:
        """Output height in pixels."""
        return int(self._options["height"])

    @property
    def reference_scale(self) -> float:
        """Reference image size relative to the output."""
        return float(self._options["reference_scale"])

    @property
    def reference_size(self) -> tuple[int, int]:
        """``(width, height)`` of the reference id image in pixels."""
        width, height = self._native.reference_size
        return (width, height)

    @property
    def aspect(self) -> float:
        """Width / height of the output."""
        return self.width / self.height

    @property
    def adapter(self) -> AdapterInfo:
        """The adapter this renderer runs on."""
        return AdapterInfo(*self._native.adapter)

    def configure(
        self,
        *,
        width: int | None = None,
        height: int | None = None,
        reference_scale: float | None = None,
        paper: bool | None = None,
        background: ColourLike | None = None,
        depth_bias: int | None = None,
        depth_bias_slope: float | None = None,
    ) -> None:
        """Changes some options, keeping the device and the uploaded meshes."""
        given = {
            "width": width,
            "height": height,
            "reference_scale": reference_scale,
            "paper": paper,
            "background": background,
            "depth_bias": depth_bias,
            "depth_bias_slope": depth_bias_slope,
        }
        merged = {k: self._options[k] if v is None else v for k, v in given.items()}
        options = _options(**merged)
        self._native.set_options(options)
        self._options = options

    def _camera(self, scene: Scene, camera: Camera | None) -> Camera:
        _check_scene(scene)
        if camera is None:
            return Camera.fit(scene, aspect=self.aspect)
        if not isinstance(camera, Camera):
            raise _type_error("camera", "a ukiyoe.Camera", camera)
        return camera

    def render_frame(
        self, scene: Scene, camera: Camera | None = None, *, keep_ids: bool = False
    ) -> Frame:
        """Renders one frame of ``scene`` seen by ``camera`` (default: :meth:`Camera.fit`
        for this renderer's aspect). With ``keep_ids`` the frame keeps the reference id
        image. Runs without holding the GIL."""
        view = self._camera(scene, camera)
        return _frame(scene, self._native.render_frame(*_scene(scene, view), bool(keep_ids)))

    def render_frames(
        self, scene: Scene, cameras: Iterable[Camera | None], *, keep_ids: bool = False
    ) -> Iterator[Frame]:
        """The frames of ``scene`` seen by each of ``cameras`` in turn (None: the default
        camera of :meth:`render_frame`): the same images and strokes as :meth:`render_frame`
        called for each, but with each next frame's colour
        blocks and reference pass drawn on the GPU while the CPU analyses the frame before
        (``cameras`` is read one camera ahead). The scene may change between frames: a frame
        whose scene changed after it was sent ahead is drawn again. Nothing else should be
        drawn with this renderer until the frames are taken (it would drop the frame sent
        ahead, which costs time, not correctness)."""
        if not isinstance(cameras, Iterable):
            raise _type_error("cameras", "an iterable of ukiyoe.Camera", cameras)
        _check_scene(scene)
        return self._frames_ahead(scene, iter(cameras), bool(keep_ids))

    def _frames_ahead(
        self, scene: Scene, cameras: Iterator[Camera | None], keep_ids: bool
    ) -> Iterator[Frame]:
        ahead = list(islice(cameras, 1))
        while ahead:
            camera = ahead.pop()
            ahead = list(islice(cameras, 1))
            scene_desc, camera_desc = _scene(scene, self._camera(scene, camera))
            # A next camera of the wrong type is refused in its own turn, after this frame.
            next_desc: Any = None
            if ahead and (ahead[0] is None or isinstance(ahead[0], Camera)):
                next_desc = self._camera(scene, ahead[0])._native(scene._origin())
            native = self._native.render_frame_ahead(scene_desc, camera_desc, next_desc, keep_ids)
            yield _frame(scene, native)

    def reference_image(self, scene: Scene, camera: Camera | None = None) -> np.ndarray:
        """The reference pass alone: the ``(h, w) uint32`` id image of :attr:`reference_size`
        (0 = background, else the global id of the visible important edge)."""
        view = self._camera(scene, camera)
        return _readonly(self._native.reference_image(*_scene(scene, view)))

    def render_plain(self, scene: Scene, camera: Camera | None = None) -> np.ndarray:
        """The colour pass alone, with no line analysis or strokes: ``(h, w, 4) uint8``.

        It is the cost of drawing the scene at all, the baseline the paper compares with.
        """
        view = self._camera(scene, camera)
        return _readonly(self._native.render_plain(*_scene(scene, view)))

    def __repr__(self) -> str:
        return f"Renderer({self.width}x{self.height}, {self.adapter.name})"


def _check_scene(scene: Any) -> None:
    if not isinstance(scene, Scene):
        raise _type_error("scene", "a ukiyoe.Scene", scene)


def _frame(scene: Scene, native: tuple[Any, Any, Any, Any]) -> Frame:
    """A :class:`Frame` of what the native module rendered of ``scene``, its strokes made
    when first read, with the line styles the objects have now (styles are frozen, so
    changing an object's afterwards does not reach this frame)."""
    image, ids, polylines, timings = native
    styles = [obj.lines for obj in scene.objects]
    return Frame._with_strokes_later(
        _readonly(image),
        lambda: _strokes(styles, polylines.tuples()),
        dict(timings),
        None if ids is None else _readonly(ids),
    )


def _scene(scene: Scene, camera: Camera) -> tuple[Any, Any]:
    """The native scene and camera, from the scene's origin."""
    _check_scene(scene)
    return _native_view(scene, camera)


NativePolyline = tuple[
    int, np.ndarray, np.ndarray, int, float, np.ndarray, np.ndarray, bool, np.ndarray, int
]
"""A polyline as the native module gives it (see ``_ukiyoe.pyi``)."""


def strokes_from(scene: Scene, polylines: list[NativePolyline]) -> tuple[Stroke, ...]:
    """Native polylines as :class:`Stroke` s carrying their object's stroke width and ink."""
    return _strokes([obj.lines for obj in scene.objects], polylines)


def _strokes(styles: list[LineStyle], polylines: list[NativePolyline]) -> tuple[Stroke, ...]:
    """:func:`strokes_from` with each object's line style, by object index. The native
    arrays come read-only."""
    strokes = []
    # A visible stroke's ink and width scale, by object and kind (looked up once each).
    looks: dict[tuple[int, int], tuple[RGB, float]] = {}
    for obj, points, edges, stroke_id, origin, arcs, kinds, visible, factors, kind in polylines:
        lines = styles[obj]
        look = looks.get((obj, kind))
        if look is None:
            look = looks[obj, kind] = (
                _ink_and_width_scale(lines, kind)
                if _kinds_apart(lines)
                else (cast(RGB, lines.ink), 1.0)
            )
        ink, scale = look
        dash, opacity = None, 1.0
        if not visible:
            ink = cast(RGB, lines.ink if lines.hidden_ink is None else lines.hidden_ink)
            scale *= lines.hidden_width_scale
            dash, opacity = (lines.hidden_dash_px, lines.hidden_gap_px), lines.hidden_opacity
        width = lines.stroke_width_px * scale
        widths = None
        if len(factors):
            widths = _readonly(factors * np.float32(width))
        taper = None
        if visible and lines.brush is None:
            taper = (lines.taper_start_px, lines.taper_end_px)
        strokes.append(
            _stroke_of(
                object=obj,
                points=points,
                edges=edges,
                width_px=width,
                ink=ink,
                id=stroke_id,
                arc_origin_px=origin,
                edge_arc_px=arcs,
                edge_kinds=kinds,
                visible=visible,
                dash_px=dash,
                opacity=opacity,
                widths_px=widths,
                taper_px=taper,
                taper_curve=lines.taper_curve,
                min_width_px=lines.min_width_px,
            )
        )
    return tuple(strokes)


def _stroke_of(**fields: Any) -> Stroke:
    """A :class:`Stroke` of all its fields, made without the frozen dataclass's ``__init__``,
    whose ``object.__setattr__`` per field is two thirds of what a stroke costs to make (a
    frame can make thousands; the fields come checked from the core)."""
    stroke = object.__new__(Stroke)
    stroke.__dict__.update(fields)
    return stroke


def _kinds_apart(lines: LineStyle) -> bool:
    """Whether ``lines`` inks or scales some kind of line apart from the others."""
    scales = (lines.silhouette_width_scale, lines.boundary_width_scale, lines.crease_width_scale)
    inks = (lines.silhouette_ink, lines.boundary_ink, lines.crease_ink)
    return any(s != 1.0 for s in scales) or any(i is not None for i in inks)


def _ink_and_width_scale(lines: LineStyle, kind_flag: int) -> tuple[RGB, float]:
    """The ink and width scale of a stroke of kind ``kind_flag`` (as the core counts
    :attr:`Stroke.kind`; 0 for none) in a style that sets some kind apart (see
    :func:`_kinds_apart`)."""
    # The style stored its inks as RGB when it was made.
    ink = cast(RGB, lines.ink)
    kind = _KIND_OF_FLAG.get(kind_flag)
    if kind is None:
        return ink, 1.0
    kind_ink = getattr(lines, f"{kind}_ink")
    scale = float(getattr(lines, f"{kind}_width_scale"))
    return (ink if kind_ink is None else cast(RGB, kind_ink)), scale


def _options(
    width: Any,
    height: Any,
    reference_scale: Any,
    paper: Any,
    background: Any,
    depth_bias: Any,
    depth_bias_slope: Any,
) -> dict[str, Any]:
    """Coerced renderer options by name, checked by the core (ranges and the device
    limit)."""
    for name, value in (("width", width), ("height", height)):
        if _count(name, value) == 0:
            raise ValueError(f"{name} must be a positive number of pixels, got {value!r}")
    if isinstance(depth_bias, bool) or not isinstance(depth_bias, (int, np.integer)):
        raise _type_error("depth_bias", "an integer", depth_bias)
    if not -(2**31) <= depth_bias < 2**31:
        raise ValueError(
            f"depth_bias must be an integer in [-2^31, 2^31), got {float(depth_bias):g}"
        )
    options = {
        "width": _count("width", width),
        "height": _count("height", height),
        "reference_scale": _number("reference_scale", reference_scale),
        "paper": _flag("paper", paper),
        "background": rgb(background, "background"),
        "depth_bias": int(depth_bias),
        "depth_bias_slope": _number("depth_bias_slope", depth_bias_slope),
    }
    _ukiyoe.validate_render_options(options)
    return options
