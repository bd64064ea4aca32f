"""A rendered frame: the image, the strokes drawn on it and where the time went."""

from __future__ import annotations

import builtins
import io
import os
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from xml.sax.saxutils import quoteattr

import numpy as np

from . import _ukiyoe
from ._files import atomic_outputs
from ._kinds import _KIND_FLAGS, KINDS
from .styles import RGB
from .svg import PlotPath, outline, plot_paths

__all__ = ["Frame", "Stroke", "STAGES", "KINDS"]

STAGES: tuple[str, ...] = tuple(_ukiyoe.STAGES)
"""Names of :attr:`Frame.timings`, in pipeline order (the core's list)."""


def _no_arcs() -> np.ndarray:
    arcs = np.zeros(0, dtype=np.float32)
    arcs.flags.writeable = False
    return arcs


def _no_kinds() -> np.ndarray:
    kinds = np.zeros(0, dtype=np.uint8)
    kinds.flags.writeable = False
    return kinds


def stroke_kind(edge_kinds: np.ndarray) -> str | None:
    """The kind most of ``edge_kinds`` (kind flags) have, silhouette then boundary on a tie;
    the core's ``important::dominant_kind``, which sizes the stroke's ribbon (a test pins
    the two together)."""
    if len(edge_kinds) == 0:
        return None
    # Edges per flag combination, then per kind: two array calls however many edges.
    counts = np.bincount(np.asarray(edge_kinds, dtype=np.uint8) & 7, minlength=8) @ _COMBINATIONS
    return KINDS[int(np.argmax(counts))]


_COMBINATIONS = np.array(
    [[bool(c & _KIND_FLAGS[k]) for k in KINDS] for c in range(8)], dtype=np.int64
)
"""Row c: which kinds (in :data:`KINDS` order) the flag combination c holds."""


@dataclass(frozen=True, eq=False)
class Stroke:
    """One drawn polyline.

    ``points`` are ``(k, 2) float32`` output pixels (x right, y down, pixel centres at +0.5);
    ``edges`` are the ``(m,) uint32`` id-image ids of the mesh edges it covers, in order;
    ``object`` is the index of its object in the scene; ``width_px`` and ``ink`` come from
    that object's line style.

    ``id`` stays the same from frame to frame while the stroke's chain persists (a coherent
    :class:`Renderer` follows chains across frames; new chains get new ids). ``edge_arc_px``
    ``(m,) float32`` is the brush coordinate, in pixels of arc length, where each edge's part
    of the stroke begins, and ``arc_origin_px`` the coordinate at the first point: the brush
    texture is laid along this coordinate, which a coherent renderer carries over from the
    frame before so that the texture stays on the model (where the view lengthens or shortens
    the stroke's edges on screen it also stretches the coordinate, by at most a quarter, so
    it need not be exactly the arc length). Strokes straight from
    :func:`ukiyoe.stages.link` (reference pixels, before the chain memory) have ``id`` 0 and
    no ``edge_arc_px``.

    ``edge_kinds`` ``(m,) uint8`` are each edge's kind flags this frame (1 boundary, 2
    crease, 4 silhouette, or-ed, as :class:`ObjectEdges` has them); :attr:`kind` names the
    stroke's kind by most of its edges.

    ``visible`` is False for a hidden line: the occluded part of important edges, drawn
    dashed (``dash_px``: dash and gap lengths) at ``opacity``, for objects whose
    :class:`LineStyle` has ``hidden_lines`` on. Hidden strokes get new ids every frame.

    ``widths_px`` ``(k,) float32`` is the width at each point where the style varies it with
    depth (``LineStyle.depth_width_factors``), else None (``width_px`` everywhere).
    ``taper_px`` are the lengths over which the ink brush narrows it at its start and end,
    each None for the brush's own (five widths, at most 35 % of the stroke; None for both where
    it does not narrow: hidden lines, image brushes), along ``taper_curve``, never below
    ``min_width_px`` (see :class:`LineStyle`); :func:`ukiyoe.svg.outline` draws that shape.
    """

    object: int
    points: np.ndarray
    edges: np.ndarray
    width_px: float
    ink: RGB
    id: int = 0
    arc_origin_px: float = 0.0
    edge_arc_px: np.ndarray = field(default_factory=_no_arcs)
    edge_kinds: np.ndarray = field(default_factory=_no_kinds)
    visible: bool = True
    dash_px: tuple[float, float] | None = None
    opacity: float = 1.0
    widths_px: np.ndarray | None = None
    taper_px: tuple[float | None, float | None] | None = None
    taper_curve: float = 0.5
    min_width_px: float = 0.0

    @property
    def kind(self) -> str | None:
        """``"silhouette"``, ``"boundary"`` or ``"crease"``: the kind most of the stroke's
        edges have (silhouette, then boundary, on a tie); None without :attr:`edge_kinds`."""
        return stroke_kind(self.edge_kinds)

    def __eq__(self, other: builtins.object) -> bool:
        if not isinstance(other, Stroke):
            return NotImplemented
        return (
            self.object == other.object
            and self.id == other.id
            and self.width_px == other.width_px
            and self.ink == other.ink
            and self.arc_origin_px == other.arc_origin_px
            and self.visible == other.visible
            and self.dash_px == other.dash_px
            and self.opacity == other.opacity
            and self.taper_px == other.taper_px
            and self.taper_curve == other.taper_curve
            and self.min_width_px == other.min_width_px
            and (
                np.array_equal(self.widths_px, other.widths_px)
                if self.widths_px is not None and other.widths_px is not None
                else self.widths_px is other.widths_px
            )
            and np.array_equal(self.points, other.points)
            and np.array_equal(self.edges, other.edges)
            and np.array_equal(self.edge_arc_px, other.edge_arc_px)
            and np.array_equal(self.edge_kinds, other.edge_kinds)
        )

    def __hash__(self) -> int:
        return hash((self.object, self.id, self.points.tobytes(), self.edges.tobytes()))

    @property
    def length_px(self) -> float:
        """Length along the polyline, in output pixels."""
        return float(np.sum(np.linalg.norm(np.diff(self.points, axis=0), axis=1)))


class Frame:
    """One rendered frame.

    - ``image``: ``(height, width, 4) uint8`` RGBA, top row first, read-only.
    - ``strokes``: the drawn :class:`Stroke` polylines (a renderer's frame makes them when
      they are first read, so a frame whose strokes are never read does not pay for them).
    - ``timings``: milliseconds per stage (see :data:`STAGES`).
    - ``ids``: the reference id image ``(h, w) uint32`` (0 = background, else the global
      edge id) when rendered with ``keep_ids=True``, else None.
    """

    __slots__ = ("image", "timings", "ids", "_strokes", "_make_strokes")

    def __init__(
        self,
        image: np.ndarray,
        strokes: tuple[Stroke, ...],
        timings: Mapping[str, float],
        ids: np.ndarray | None = None,
    ) -> None:
        self.image = image
        self._strokes: tuple[Stroke, ...] | None = strokes
        self._make_strokes: Callable[[], tuple[Stroke, ...]] | None = None
        self.timings = dict(timings)
        self.ids = ids

    @classmethod
    def _with_strokes_later(
        cls,
        image: np.ndarray,
        make_strokes: Callable[[], tuple[Stroke, ...]],
        timings: Mapping[str, float],
        ids: np.ndarray | None,
    ) -> Frame:
        """A frame whose strokes ``make_strokes`` makes when they are first read: turning
        thousands of polylines into :class:`Stroke` s costs milliseconds that a frame wanted
        only for its image need not pay."""
        frame = cls(image, (), timings, ids)
        frame._strokes, frame._make_strokes = None, make_strokes
        return frame

    @property
    def strokes(self) -> tuple[Stroke, ...]:
        """The drawn :class:`Stroke` polylines."""
        if self._strokes is None and self._make_strokes is not None:
            self._strokes, self._make_strokes = self._make_strokes(), None
        return () if self._strokes is None else self._strokes

    @strokes.setter
    def strokes(self, strokes: tuple[Stroke, ...]) -> None:
        self._strokes, self._make_strokes = strokes, None

    def __reduce__(self) -> tuple[type[Frame], tuple[object, ...]]:
        return (Frame, (self.image, self.strokes, self.timings, self.ids))

    @property
    def width(self) -> int:
        """Image width in pixels."""
        return int(self.image.shape[1])

    @property
    def height(self) -> int:
        """Image height in pixels."""
        return int(self.image.shape[0])

    def to_pil(self):  # type: ignore[no-untyped-def]
        """The image as a ``PIL.Image.Image`` (RGBA)."""
        from PIL import Image

        return Image.fromarray(np.ascontiguousarray(self.image))

    def save(self, path: str | os.PathLike[str]) -> Path:
        """Writes the image through Pillow, in the format the suffix names (PNG keeps
        alpha; JPEG and other formats without alpha get RGB). Returns the path."""
        out = Path(path)
        image = self.to_pil()
        if out.suffix.lower() in (".jpg", ".jpeg", ".bmp"):
            image = image.convert("RGB")
        try:
            image.save(out)
        except (KeyError, ValueError) as error:
            raise ValueError(
                f"cannot save an image as {out.suffix or 'no suffix'}: {error}"
            ) from None
        return out

    def png_bytes(self) -> bytes:
        """The image encoded as PNG."""
        buffer = io.BytesIO()
        self.to_pil().save(buffer, format="PNG")
        return buffer.getvalue()

    def _repr_png_(self) -> bytes:
        return self.png_bytes()

    def to_svg(
        self,
        path: str | os.PathLike[str] | None = None,
        *,
        with_image: bool = False,
        merge: bool = False,
        order: bool = False,
        outlines: bool = False,
    ) -> str:
        """The strokes as SVG: one ``<path>`` per polyline, with its stroke width and ink and
        ``id="stroke-N"`` from :attr:`Stroke.id`, so a stroke can be followed from frame to
        frame; each object's paths in their own Inkscape layer (``object-N``), with a sub-layer
        per kind of line (``object-N-silhouette``, ``-boundary``, ``-crease``) and one for its
        hidden lines (``object-N-hidden``, dashed).

        No segment is drawn twice (a repeated one starts a new subpath). For plotters,
        ``merge`` joins strokes that touch end to end into one path (its ``id`` is the first
        stroke's, ``data-strokes`` lists them all) and ``order`` orders each layer's paths to
        cut pen-up travel (see :mod:`ukiyoe.svg`). For cutters, ``outlines`` draws each visible
        stroke as a filled outline of its shape, width and taper included
        (:func:`ukiyoe.svg.outline`; not merged). With ``with_image`` the rendered image is
        embedded beneath the strokes. Writes the text to ``path`` when given, atomically, and
        returns it.
        """
        w, h = self.width, self.height
        lines = [
            '<?xml version="1.0" encoding="UTF-8"?>',
            f'<svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink" '
            f'xmlns:inkscape="{INKSCAPE_NS}" '
            f'width="{w}" height="{h}" viewBox="0 0 {w} {h}">',
        ]
        if with_image:
            import base64

            data = base64.b64encode(self.png_bytes()).decode("ascii")
            lines.append(
                f'<image x="0" y="0" width="{w}" height="{h}" '
                f'xlink:href="data:image/png;base64,{data}"/>'
            )
        drawn: set[tuple[tuple[float, float], tuple[float, float]]] = set()
        by_id = {s.id: s for s in self.strokes}
        layer = None
        groups = plot_paths(self.strokes, merge=merge and not outlines, order=order)
        for (index, name), paths in groups.items():
            if layer != index:
                if layer is not None:
                    lines.append("</g>")
                lines.append(
                    f'<g id="object-{index}" inkscape:groupmode="layer" '
                    f'inkscape:label="object {index}">'
                )
                layer = index
            lines.append(
                f'<g id="object-{index}-{name}" inkscape:groupmode="layer" inkscape:label="{name}">'
            )
            for p in paths:
                shape = by_id.get(p.stroke_ids[0])
                if outlines and shape is not None and shape.visible:
                    lines.append(_outline_element(p, outline(shape)))
                    continue
                d = _path_data(p.points, drawn)
                if not d:
                    continue
                r, g, b = (round(c * 255) for c in p.ink)
                merged = (
                    f' data-strokes="{" ".join(str(i) for i in p.stroke_ids)}"'
                    if len(p.stroke_ids) > 1
                    else ""
                )
                dashed = (
                    f' stroke-dasharray="{p.dash_px[0]:g} {p.dash_px[1]:g}"'
                    if p.dash_px is not None
                    else ""
                )
                faint = f' stroke-opacity="{p.opacity:g}"' if p.opacity < 1 else ""
                lines.append(
                    f'<path id="stroke-{p.stroke_ids[0]}"{merged} d={quoteattr(d)} fill="none" '
                    f'stroke="rgb({r},{g},{b})"{faint}{dashed} '
                    f'stroke-width="{p.width_px:g}" stroke-linecap="round" '
                    f'stroke-linejoin="round"/>'
                )
            lines.append("</g>")
        if layer is not None:
            lines.append("</g>")
        lines.append("</svg>")
        text = "\n".join(lines) + "\n"
        if path is not None:
            with atomic_outputs(Path(path)) as (partial,):
                partial.write_text(text, encoding="utf-8")
        return text

    def __repr__(self) -> str:
        return (
            f"Frame({self.width}x{self.height}, {len(self.strokes)} strokes, "
            f"{self.timings.get('total', 0.0):.1f} ms)"
        )


INKSCAPE_NS = "http://www.inkscape.org/namespaces/inkscape"
"""The namespace of Inkscape's layer attributes."""


def _outline_element(path: PlotPath, polygon: np.ndarray) -> str:
    """A filled, closed ``<path>`` for a stroke's outline."""
    r, g, b = (round(c * 255) for c in path.ink)
    d = "M" + " L".join(f"{x:.2f},{y:.2f}" for x, y in polygon) + " Z" if len(polygon) else ""
    return (
        f'<path id="stroke-{path.stroke_ids[0]}" d={quoteattr(d)} fill="rgb({r},{g},{b})" '
        f'stroke="none"/>'
    )


def _path_data(
    points: np.ndarray, drawn: set[tuple[tuple[float, float], tuple[float, float]]]
) -> str:
    """SVG path data for a polyline, skipping segments already in ``drawn`` (and adding its
    own): each skipped segment ends the current subpath."""
    rounded = [(round(float(x), 2), round(float(y), 2)) for x, y in points]
    parts: list[str] = []
    pen: tuple[float, float] | None = None
    for a, b in zip(rounded, rounded[1:]):
        if a == b:
            continue
        key = (a, b) if a <= b else (b, a)
        if key in drawn:
            pen = None
            continue
        drawn.add(key)
        if pen != a:
            parts.append(f"M{a[0]:g},{a[1]:g}")
        parts.append(f"L{b[0]:g},{b[1]:g}")
        pen = b
    return " ".join(parts)
