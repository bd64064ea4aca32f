"""Strokes as SVG for editors and pen plotters (:meth:`ukiyoe.Frame.to_svg`).

The strokes of each object go to their own Inkscape layer (a ``<g>`` with
``inkscape:groupmode="layer"``), with a sub-layer per kind of line (silhouette, boundary,
crease: :attr:`ukiyoe.Stroke.kind`) and one for its hidden lines, so an editor shows them as
layers and a plotter can take one at a time. Within a layer, :func:`plot_paths` can merge
strokes that touch end to end (same width, ink and dashes) into one path, and order the paths
to cut the pen's travel between them:
nearest neighbour from the sheet's origin, each path entered from whichever end is nearer
(flipped when that is its last point). :func:`pen_travel` measures that travel, so the two
orders can be compared.
"""

from __future__ import annotations

import builtins
import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING

import numpy as np

from ._kinds import KINDS

if TYPE_CHECKING:
    from .frame import Stroke

__all__ = ["PlotPath", "plot_paths", "pen_travel", "outline"]

TOUCH_PX = 0.5
"""Stroke ends closer than this (pixels) touch, for merging."""

TIP_WIDTH = 0.2
"""The share of its half-width a tapered stroke keeps at its very tip (shaders/strokes.wgsl)."""

# The ink brush's own taper (shaders/strokes.wgsl): this many stroke widths, at most this
# share of the stroke.
_TAPER_WIDTHS = 5.0
_TAPER_FRACTION = 0.35


def outline(stroke: Stroke, step_px: float = 1.0) -> np.ndarray:
    """The stroke as the ink brush draws its shape, a closed polygon ``(n, 2)`` in pixels:
    its width at each point (:attr:`Stroke.widths_px`, else :attr:`Stroke.width_px`),
    narrowed over :attr:`Stroke.taper_px` at its ends along :attr:`Stroke.taper_curve`, never
    below :attr:`Stroke.min_width_px`; the brush's pressure and dry-brush texture are left
    out. The path is sampled every ``step_px`` pixels along the tapers. Left side forwards,
    right side back."""
    points = np.asarray(stroke.points, dtype=np.float64)
    widths = np.full(len(points), stroke.width_px, dtype=np.float64)
    if stroke.widths_px is not None:
        widths = np.asarray(stroke.widths_px, dtype=np.float64)
    steps = np.linalg.norm(np.diff(points, axis=0), axis=1)
    keep = np.concatenate([[True], steps > 1e-6])
    points, widths = points[keep], widths[keep]
    if len(points) < 2:
        return np.zeros((0, 2))
    arc = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))])
    length = arc[-1]
    own = min(stroke.width_px * _TAPER_WIDTHS, length * _TAPER_FRACTION)
    start, end = (
        (own if px is None else px for px in stroke.taper_px)
        if stroke.taper_px is not None
        else (0.0, 0.0)
    )
    samples = [arc]
    if stroke.taper_px is not None:
        # Every step along each taper, and where it ends (the stroke at full width).
        for reach, sign, origin in ((start, 1.0, 0.0), (end, -1.0, length)):
            reach = min(reach, length)
            samples += [origin + sign * np.append(np.arange(0.0, reach, step_px), reach)]
    at = np.unique(np.concatenate(samples))
    path = np.stack([np.interp(at, arc, points[:, 0]), np.interp(at, arc, points[:, 1])], 1)
    width = np.interp(at, arc, widths)
    half = 0.5 * width
    if stroke.taper_px is not None:
        with np.errstate(divide="ignore", invalid="ignore"):
            from_tip = np.minimum(
                np.where(start > 0, at / start, np.inf),
                np.where(end > 0, (length - at) / end, np.inf),
            )
        shape = TIP_WIDTH + (1.0 - TIP_WIDTH) * np.clip(from_tip, 0.0, 1.0) ** stroke.taper_curve
        half = np.maximum(half * shape, 0.5 * stroke.min_width_px)
    # Each point's normal, from the directions to its neighbours (the ends: their segment).
    ahead = np.diff(path, axis=0)
    tangent = np.concatenate([ahead[:1], ahead[:-1] + ahead[1:], ahead[-1:]])
    tangent /= np.maximum(np.linalg.norm(tangent, axis=1, keepdims=True), 1e-12)
    normal = np.stack([-tangent[:, 1], tangent[:, 0]], 1)
    left = path + normal * half[:, None]
    right = path - normal * half[:, None]
    return np.concatenate([left, right[::-1]])


@dataclass(frozen=True)
class PlotPath:
    """One SVG path: ``points`` ``(k, 2) float32`` in pixels, the ids of the strokes it draws
    (several when merged), their object, layer (their kind, or ``"hidden"`` for hidden
    lines, ``"lines"`` for neither), width, ink, dashes and opacity."""

    points: np.ndarray
    stroke_ids: tuple[int, ...]
    object: int
    layer: str
    width_px: float
    ink: tuple[float, float, float]
    dash_px: tuple[float, float] | None = None
    opacity: float = 1.0

    @property
    def style(self) -> tuple[builtins.object, ...]:
        """What paths must share to be merged: object, layer, width, ink, dashes, opacity."""
        return (self.object, self.layer, self.width_px, self.ink, self.dash_px, self.opacity)

    @property
    def ends(self) -> tuple[np.ndarray, np.ndarray]:
        return self.points[0], self.points[-1]

    def reversed(self) -> PlotPath:
        return replace(self, points=self.points[::-1])


def _layer(stroke: Stroke) -> str:
    if not stroke.visible:
        return "hidden"
    return stroke.kind or "lines"


def _width(stroke: Stroke) -> float:
    """An SVG path has one width: a stroke whose width varies with depth takes its median."""
    if stroke.widths_px is None:
        return stroke.width_px
    return round(float(np.median(stroke.widths_px)), 2)


def _paths(strokes: Iterable[Stroke]) -> list[PlotPath]:
    return [
        PlotPath(s.points, (s.id,), s.object, _layer(s), _width(s), s.ink, s.dash_px, s.opacity)
        for s in strokes
        if len(s.points)
    ]


def _merged(paths: list[PlotPath]) -> list[PlotPath]:
    """``paths`` with those that touch end to end (same object, width and ink) joined, each
    joined chain in the order of its first path."""
    out: list[PlotPath] = []
    open_paths = list(paths)
    while open_paths:
        chain = open_paths.pop(0)
        grown = True
        while grown:
            grown = False
            for i, other in enumerate(open_paths):
                if other.style != chain.style:
                    continue
                joined = _join(chain, other)
                if joined is not None:
                    chain = joined
                    del open_paths[i]
                    grown = True
                    break
        out.append(chain)
    return out


def _join(a: PlotPath, b: PlotPath) -> PlotPath | None:
    """``a`` and ``b`` as one path where an end of one touches an end of the other."""
    for first, second in ((a, b), (a, b.reversed()), (b, a), (b.reversed(), a)):
        if np.linalg.norm(first.points[-1] - second.points[0]) <= TOUCH_PX:
            points = np.concatenate([first.points, second.points[1:]])
            ids = first.stroke_ids + second.stroke_ids
            return replace(a, points=points, stroke_ids=ids)
    return None


def _ordered(paths: list[PlotPath]) -> list[PlotPath]:
    """Nearest neighbour from the origin, each path entered at its nearer end."""
    left = list(paths)
    pen = np.zeros(2, dtype=np.float64)
    out: list[PlotPath] = []
    while left:
        best, flip, best_d = 0, False, math.inf
        for i, p in enumerate(left):
            start, end = p.ends
            for candidate, flipped in ((start, False), (end, True)):
                d = float(np.hypot(*(candidate - pen)))
                if d < best_d:
                    best, flip, best_d = i, flipped, d
        path = left.pop(best)
        path = path.reversed() if flip else path
        out.append(path)
        pen = path.points[-1].astype(np.float64)
    return out


def plot_paths(
    strokes: Sequence[Stroke], *, merge: bool = False, order: bool = False
) -> dict[tuple[int, str], list[PlotPath]]:
    """The strokes as paths, grouped by object and layer (objects in order, then kinds as
    :data:`ukiyoe.frame.KINDS` lists them, then the hidden lines): merged where they touch
    end to end when ``merge``, ordered to cut pen-up travel when ``order``, else in emission
    order."""
    groups: dict[tuple[int, str], list[PlotPath]] = {}
    for path in _paths(strokes):
        groups.setdefault((path.object, path.layer), []).append(path)
    for key, paths in groups.items():
        if merge:
            paths = _merged(paths)
        if order:
            paths = _ordered(paths)
        groups[key] = paths
    return dict(sorted(groups.items(), key=lambda item: (item[0][0], _kind_rank(item[0][1]))))


_LAYERS = (*KINDS, "lines", "hidden")


def _kind_rank(layer: str) -> int:
    return _LAYERS.index(layer)


def pen_travel(groups: dict[tuple[int, str], list[PlotPath]]) -> float:
    """Pen-up travel in pixels to draw ``groups`` layer after layer, starting at the origin."""
    pen = np.zeros(2, dtype=np.float64)
    travel = 0.0
    for paths in groups.values():
        for path in paths:
            start, end = path.ends
            travel += float(np.hypot(*(start - pen)))
            pen = end.astype(np.float64)
    return travel
