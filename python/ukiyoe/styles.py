"""How objects look: colour blocks (fills, noise) and keyblocks (lines), and named presets.

Every style is a frozen dataclass, checked when it is made: types here, ranges by the core (so
Python and Rust accept exactly the same values). A bad value raises ``ValueError`` and a wrong
type :class:`ukiyoe.errors.InputTypeError` (a ``TypeError`` and a ``ValueError``), naming the
parameter, what was expected and what was given.
"""

from __future__ import annotations

import dataclasses
import enum
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Union, cast

import numpy as np

from . import _ukiyoe
from ._checks import _count, _flag, _number, _numbers
from .errors import InputTypeError, _g, _type_error

if TYPE_CHECKING:
    from .scene import Scene

__all__ = [
    "RGB",
    "ColourLike",
    "BuiltinPattern",
    "Shading",
    "Texture",
    "Noise",
    "Flat",
    "Pattern",
    "Bokashi1",
    "Bokashi2",
    "Fill",
    "LineStyle",
    "Preset",
    "rgb",
]

RGB = tuple[float, float, float]
"""An sRGB colour, each component in [0, 1]."""

ColourLike = Union[RGB, Sequence[float], np.ndarray, str]
"""Anything :func:`rgb` accepts: three numbers in [0, 1] or a ``"#rrggbb"`` string."""


def rgb(value: ColourLike, name: str = "colour") -> RGB:
    """Returns ``value`` as an ``(r, g, b)`` tuple of floats in [0, 1].

    Accepts a sequence of three numbers in [0, 1] or a hex string ``"#rrggbb"``.
    """
    expected = "(r, g, b) in [0, 1] or '#rrggbb'"
    if isinstance(value, str):
        text = value.strip()
        digits = text[1:] if text.startswith("#") else text
        if len(digits) != 6 or any(c not in "0123456789abcdefABCDEF" for c in digits):
            raise ValueError(f"{name} must be '#rrggbb' or (r, g, b) in [0, 1], got {value!r}")
        r, g, b = (int(digits[i : i + 2], 16) / 255.0 for i in (0, 2, 4))
        return (r, g, b)
    array = _numbers(name, value, expected, (3,))
    if not (np.all(np.isfinite(array)) and np.all(array >= 0.0) and np.all(array <= 1.0)):
        shown = ", ".join(_g(c) for c in array.tolist())
        raise ValueError(f"{name} components must be in [0, 1], got ({shown})")
    r, g, b = (float(c) for c in array)
    return (r, g, b)


def _set(obj: object, name: str, value: Any) -> None:
    """Assigns a coerced field of a frozen dataclass."""
    object.__setattr__(obj, name, value)


class BuiltinPattern(enum.Enum):
    """Procedural Japanese motifs for :class:`Pattern` fills."""

    SEIGAIHA = "seigaiha"
    """Overlapping wave arcs."""
    ASANOHA = "asanoha"
    """Hemp-leaf star lattice."""
    ICHIMATSU = "ichimatsu"
    """Chequerboard."""

    @classmethod
    def from_name(cls, name: str) -> BuiltinPattern:
        """The pattern called ``name`` (e.g. ``"seigaiha"``); ValueError for an unknown one."""
        for member in cls:
            if member.value == name:
                return member
        names = ", ".join(m.value for m in cls)
        raise ValueError(f"unknown pattern {name!r}; expected one of {names}")


class Shading(enum.Enum):
    """Interpolation of the coherent :class:`Bokashi2` shading."""

    GOURAUD = "gouraud"
    """Per vertex."""
    PHONG = "phong"
    """Per fragment."""


class Texture:
    """A user RGBA image for a pattern motif or a stroke brush.

    ``rgba`` is an ``(h, w, 4) uint8`` array (or anything ``np.asarray`` turns into one), top row
    first; it is copied and kept read-only. Two textures are equal when their pixels are.
    """

    __slots__ = ("_rgba", "_native")

    def __init__(self, rgba: Any) -> None:
        self._rgba = _rgba("texture", rgba)
        # Converted once, so every frame hands the core the same image (one GPU upload).
        self._native = _ukiyoe.Image(self._rgba)

    @property
    def rgba(self) -> np.ndarray:
        """The pixels, ``(h, w, 4) uint8``, read-only."""
        return self._rgba

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Texture):
            return NotImplemented
        return self._rgba.shape == other._rgba.shape and bool(np.all(self._rgba == other._rgba))

    def __hash__(self) -> int:
        return hash((self._rgba.shape, self._rgba.tobytes()))

    def __repr__(self) -> str:
        h, w, _ = self._rgba.shape
        return f"Texture({w}x{h})"


def _rgba(name: str, value: Any) -> np.ndarray:
    """A read-only ``(h, w, 4) uint8`` copy of ``value``: InputTypeError for another dtype,
    ValueError for another shape or an empty image."""
    expected = "(h, w, 4) uint8 RGBA"
    try:
        array = np.asarray(value)
    except ValueError:  # ragged nested lists
        raise ValueError(
            f"{name} must be {expected}, got a ragged {type(value).__name__}"
        ) from None
    if array.dtype != np.uint8:
        if array.ndim == 0 or array.dtype.kind not in "iuf":
            raise _type_error(name, expected, value)
        raise InputTypeError(
            f"{name} must be {expected}, got {array.shape} {array.dtype} "
            "(convert with .astype(np.uint8))"
        )
    if array.ndim != 3 or array.shape[2] != 4:
        raise ValueError(f"{name} must be {expected}, got {array.shape} {array.dtype}")
    if array.shape[0] == 0 or array.shape[1] == 0:
        raise ValueError(f"{name} must not be empty, got shape {array.shape}")
    array = np.ascontiguousarray(array).copy()
    array.flags.writeable = False
    return array


def _texture(name: str, value: Any) -> Texture:
    if isinstance(value, Texture):
        return value
    texture = Texture.__new__(Texture)
    texture._rgba = _rgba(name, value)
    texture._native = _ukiyoe.Image(texture._rgba)
    return texture


def _check_fill(fill: Fill) -> None:
    """Lets the core check a fill's ranges, with a colour and noise that are always valid."""
    _ukiyoe.validate_colour_style((0.0, 0.0, 0.0), fill, Noise(0.0, 1.0))


@dataclass(frozen=True)
class Noise:
    """Print-like grain over a fill, looked up in screen space (paper eq. 6, 7).

    ``strength``: 0 = none, 1 = strong. ``scale``: grain size relative to the default, in
    [0.01, 100].
    """

    strength: float = 0.35
    scale: float = 1.0

    def __post_init__(self) -> None:
        _set(self, "strength", _number("noise strength", self.strength))
        _set(self, "scale", _number("noise scale", self.scale))
        _ukiyoe.validate_colour_style((0.0, 0.0, 0.0), Flat(), self)


@dataclass(frozen=True)
class Flat:
    """Pseudo-uniform colour: the object colour with screen-space noise (paper §4.1)."""


@dataclass(frozen=True)
class Pattern:
    """A motif in ``ink`` over the object colour, tiled in screen space like the noise.

    ``motif`` is a :class:`BuiltinPattern` (or its name) or a :class:`Texture` (or an
    ``(h, w, 4) uint8`` array); ``scale`` is the motif size relative to the default tile.
    """

    motif: BuiltinPattern | Texture | str | np.ndarray = BuiltinPattern.SEIGAIHA
    ink: ColourLike = (0.93, 0.91, 0.84)
    scale: float = 1.0

    def __post_init__(self) -> None:
        motif = self.motif
        if isinstance(motif, str):
            motif = BuiltinPattern.from_name(motif)
        elif not isinstance(motif, (BuiltinPattern, Texture, np.ndarray, Sequence)):
            expected = "a BuiltinPattern, its name, a Texture or (h, w, 4) uint8 RGBA"
            raise _type_error("motif", expected, motif)
        elif not isinstance(motif, BuiltinPattern):
            motif = _texture("motif", motif)
        _set(self, "motif", motif)
        ink = rgb(self.ink, "pattern ink")
        _set(self, "ink", ink)
        _set(self, "scale", _number("pattern scale", self.scale))
        _check_fill(self)


@dataclass(frozen=True)
class Bokashi1:
    """Print-like bokashi: a linear screen-space gradation towards the light (eq. 8, 9).

    From the object colour on the lit side to ``shade`` on the far side. ``strength_mod``
    (s_mod) scales how far the light strength moves the gradation point, ``offset`` (o, in
    object radii) shifts it along the light direction, ``rate`` is the gradation width in
    object radii (smaller is sharper), ``view_mod`` (m_base) is how much the view direction
    moves it.
    """

    shade: ColourLike = (0.10, 0.16, 0.30)
    strength_mod: float = 0.02
    offset: float = 0.0
    rate: float = 1.0
    view_mod: float = 0.3

    def __post_init__(self) -> None:
        shade = rgb(self.shade, "bokashi shade")
        _set(self, "shade", shade)
        for name in ("strength_mod", "offset", "rate", "view_mod"):
            _set(self, name, _number(name, getattr(self, name)))
        _check_fill(self)


@dataclass(frozen=True)
class Bokashi2:
    """Coherent bokashi: shading with sphere normals about the object centre (eq. 10).

    From ``shade`` where unlit to the object colour where lit; several lights add up.
    """

    shade: ColourLike = (0.10, 0.16, 0.30)
    shading: Shading = Shading.GOURAUD

    def __post_init__(self) -> None:
        shade = rgb(self.shade, "bokashi shade")
        _set(self, "shade", shade)
        if not isinstance(self.shading, Shading):
            raise _type_error("shading", "a ukiyoe.Shading (e.g. Shading.PHONG)", self.shading)


Fill = Union[Flat, Pattern, Bokashi1, Bokashi2]
"""An object's colour block."""

_FILLS = (Flat, Pattern, Bokashi1, Bokashi2)


def check_fill(value: Any) -> Fill:
    """Returns ``value`` if it is a fill, else raises InputTypeError."""
    if not isinstance(value, _FILLS):
        raise _type_error("fill", "Flat, Pattern, Bokashi1 or Bokashi2", value)
    return value


@dataclass(frozen=True)
class LineStyle:
    """An object's keyblock: which edges become strokes and how they are drawn.

    Defaults are the paper's (search width 2, max misses 2, link depth 3).

    - ``ink``: stroke colour.
    - ``stroke_width_px``: stroke width in output pixels, [0, 1024].
    - ``crease_angle_deg``: an edge whose face normals differ by at least this is a crease,
      [0, 180].
    - ``search_width_px``: pixels searched on each side of a traced line, at most 16.
    - ``max_misses``: successive misses that end a segment, at most 256.
    - ``link_depth``: breadth-first depth of the link search, at most 64.
    - ``max_link_angle_deg``: largest direction change between linked edges, [0, 180].
    - ``min_length_px``: shorter polylines are dropped (output pixels).
    - ``scale_limit``: cap on the mitre scale of corner ribs, [1, 1000].
    - ``boundaries``, ``creases``, ``silhouettes``: which kinds of important edge to draw.
    - ``brush``: None for the procedural ink brush, or a :class:`Texture` (u along the
      stroke, v across, alpha as coverage).
    - ``enabled``: False draws no lines for the object.
    - ``silhouette_width_scale``, ``boundary_width_scale``, ``crease_width_scale``: factors
      on ``stroke_width_px`` for strokes of each kind (:attr:`Stroke.kind`), [0, 16]; e.g.
      1.3 for silhouettes makes the contour heavier than the folds, as in prints.
    - ``silhouette_ink``, ``boundary_ink``, ``crease_ink``: the ink of strokes of each kind,
      None for ``ink``; e.g. a grey ``crease_ink`` keeps the folds quieter than the contour.
    - ``hidden_lines``: also draw the occluded parts of the important edges inside the frame,
      as strokes of their own (``Stroke.visible`` False, their own SVG layer): dashed
      (``hidden_dash_px`` on, ``hidden_gap_px`` off, along the stroke, each [0, 1024]), in
      ``hidden_ink`` (None for ``ink``) at ``hidden_opacity`` [0, 1], ``hidden_width_scale``
      [0, 16] times as wide as a visible stroke of their kind.
    - ``depth_width_factors``: factors on the width at the object's nearest and farthest
      depth from the camera, each [0, 16], linearly between and point by point along each
      stroke (``Stroke.widths_px``); e.g. ``(1.4, 0.6)`` draws nearer lines thicker.
      ``(1, 1)`` is off.
    - ``taper_start_px``, ``taper_end_px``: taper lengths at each end of a stroke, [0, 4096]
      output pixels; None for the brush's own (five stroke widths, at most 35 % of the
      stroke). ``taper_curve``: how the half-width grows from the tip, as (distance / taper
      length) to this power, [0.05, 8] (0.5, a square root; 1 a straight wedge).
      ``min_width_px``: the narrowest a stroke gets, tips included, [0, 1024].
    """

    ink: ColourLike = (0.08, 0.07, 0.07)
    stroke_width_px: float = 3.0
    crease_angle_deg: float = 40.0
    search_width_px: int = 2
    max_misses: int = 2
    link_depth: int = 3
    max_link_angle_deg: float = 60.0
    min_length_px: float = 4.0
    scale_limit: float = 3.0
    boundaries: bool = True
    creases: bool = True
    silhouettes: bool = True
    brush: Texture | np.ndarray | None = None
    enabled: bool = True
    silhouette_width_scale: float = 1.0
    boundary_width_scale: float = 1.0
    crease_width_scale: float = 1.0
    silhouette_ink: ColourLike | None = None
    boundary_ink: ColourLike | None = None
    crease_ink: ColourLike | None = None
    hidden_lines: bool = False
    hidden_ink: ColourLike | None = None
    hidden_opacity: float = 0.6
    hidden_width_scale: float = 0.6
    hidden_dash_px: float = 6.0
    hidden_gap_px: float = 4.0
    depth_width_factors: tuple[float, float] = (1.0, 1.0)
    taper_start_px: float | None = None
    taper_end_px: float | None = None
    taper_curve: float = 0.5
    min_width_px: float = 0.0

    def __post_init__(self) -> None:
        ink = rgb(self.ink, "ink")
        _set(self, "ink", ink)
        for name in ("silhouette_ink", "boundary_ink", "crease_ink", "hidden_ink"):
            if getattr(self, name) is not None:
                _set(self, name, rgb(getattr(self, name), name))
        for name in (
            "stroke_width_px",
            "silhouette_width_scale",
            "boundary_width_scale",
            "crease_width_scale",
            "hidden_opacity",
            "hidden_width_scale",
            "hidden_dash_px",
            "hidden_gap_px",
            "taper_curve",
            "min_width_px",
            "crease_angle_deg",
            "max_link_angle_deg",
            "min_length_px",
            "scale_limit",
        ):
            _set(self, name, _number(name, getattr(self, name)))
        for name in ("taper_start_px", "taper_end_px"):
            if getattr(self, name) is not None:
                _set(self, name, _number(name, getattr(self, name)))
        near, far = _numbers(
            "depth_width_factors", self.depth_width_factors, "2 numbers (near, far)", (2,)
        ).tolist()
        _set(self, "depth_width_factors", (float(near), float(far)))
        for name in ("search_width_px", "max_misses", "link_depth"):
            _set(self, name, _count(name, getattr(self, name)))
        for name in ("boundaries", "creases", "silhouettes", "enabled", "hidden_lines"):
            _set(self, name, _flag(name, getattr(self, name)))
        if self.brush is not None:
            _set(self, "brush", _texture("brush", self.brush))
        # Checked by the core, which keeps the converted style for every frame to read.
        _set(self, "_native", _ukiyoe.LineStyle(self))

    def __getstate__(self) -> dict[str, Any]:
        # The native style is made again from the fields, not pickled.
        return {f.name: getattr(self, f.name) for f in dataclasses.fields(self)}

    def __setstate__(self, state: dict[str, Any]) -> None:
        for name, value in state.items():
            _set(self, name, value)
        _set(self, "_native", _ukiyoe.LineStyle(self))


# Pigments of Edo-period prints: Prussian blue, vermilion, ochre, sage, safflower pink, sumi grey.
_EDO_PALETTE: tuple[tuple[RGB, RGB], ...] = (
    ((0.17, 0.30, 0.49), (0.07, 0.12, 0.24)),
    ((0.80, 0.33, 0.22), (0.42, 0.13, 0.10)),
    ((0.84, 0.66, 0.36), (0.47, 0.33, 0.16)),
    ((0.47, 0.57, 0.42), (0.20, 0.27, 0.19)),
    ((0.86, 0.55, 0.55), (0.50, 0.25, 0.30)),
    ((0.55, 0.53, 0.50), (0.24, 0.23, 0.23)),
)
_NIGHT_PALETTE: tuple[tuple[RGB, RGB], ...] = (
    ((0.55, 0.62, 0.75), (0.08, 0.10, 0.20)),
    ((0.75, 0.60, 0.40), (0.15, 0.12, 0.15)),
    ((0.45, 0.55, 0.60), (0.06, 0.09, 0.15)),
)
# How a keyblock weights its lines, in every preset: the contour heavier than the folds.
_KEYBLOCK_WEIGHTS = {"silhouette_width_scale": 1.25, "crease_width_scale": 0.85}

# The core's f32 constant, to the digits an f32 holds (0.96, not 0.9599999785...).
PAPER_COLOUR: RGB = cast(RGB, tuple(round(c, 6) for c in _ukiyoe.PAPER_COLOUR))
"""The washi paper's colour (the core's), also the background where there is no paper."""


class Preset(enum.Enum):
    """Named looks for whole scenes (the CLI's ``--style``)."""

    EDO = "edo"
    """Edo-period pigments with coherent bokashi on washi paper."""
    NIGHT = "night"
    """Moonlit blues on a dark ground, print-like bokashi."""
    INK_ONLY = "ink-only"
    """Only the keyblock: paper-coloured fills and ink lines."""

    @classmethod
    def from_name(cls, name: str) -> Preset:
        """The preset called ``name`` (``"edo"``, ``"night"``, ``"ink-only"``)."""
        for member in cls:
            if member.value == name:
                return member
        names = ", ".join(m.value for m in cls)
        raise ValueError(f"unknown preset {name!r}; expected one of {names}")

    @property
    def paper(self) -> bool:
        """Whether the renderer should draw washi paper under the scene."""
        return self is not Preset.NIGHT

    @property
    def background(self) -> RGB:
        """The renderer's background colour for this preset."""
        return (0.09, 0.11, 0.20) if self is Preset.NIGHT else PAPER_COLOUR

    def style(self, index: int) -> tuple[RGB, Fill, Noise, LineStyle]:
        """``(colour, fill, noise, lines)`` for the ``index``-th object of a scene. Every
        preset weights the lines as a keyblock does: silhouettes 1.25 and creases 0.85 times
        the stroke width."""
        lines = LineStyle(**_KEYBLOCK_WEIGHTS)
        if self is Preset.INK_ONLY:
            return (PAPER_COLOUR, Flat(), Noise(strength=0.0), lines)
        if self is Preset.NIGHT:
            colour, shade = _NIGHT_PALETTE[index % len(_NIGHT_PALETTE)]
            fill: Fill = Bokashi1(shade=shade, rate=1.2)
            night = dataclasses.replace(lines, ink=(0.02, 0.02, 0.05))
            return (colour, fill, Noise(strength=0.3), night)
        colour, shade = _EDO_PALETTE[index % len(_EDO_PALETTE)]
        return (colour, Bokashi2(shade=shade), Noise(), lines)

    def apply(self, scene: Scene) -> None:
        """Restyles every object of ``scene`` with this preset, by object order."""
        for index, obj in enumerate(scene.objects):
            obj.colour, obj.fill, obj.noise, obj.lines = self.style(index)
