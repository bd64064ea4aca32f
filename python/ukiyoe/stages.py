"""The CPU stages of the line analysis, each callable on its own (paper §2.1).

They work on a reference id image, from :meth:`Renderer.reference_image` or from a frame
rendered with ``keep_ids=True``, and run the same core code as the renderer, so
``analyse(scene, camera, frame.ids, w, h)`` gives exactly the ``frame.strokes`` of a renderer
with ``coherent=False``: the stages keep no memory of earlier frames (a coherent renderer also
joins chains whose ends meet, so its strokes can be longer). Each stage recomputes the stages
before it from the same inputs.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from . import _ukiyoe
from .camera import Camera
from .frame import Stroke
from .renderer import strokes_from
from .scene import ObjectEdges, Scene, _native_view, _readonly

__all__ = [
    "TracedEdge",
    "RibbonMesh",
    "important_edges",
    "max_edge_id",
    "scan",
    "trace",
    "link",
    "strips",
    "analyse",
]


@dataclass(frozen=True, eq=False)
class TracedEdge:
    """The visible segments of one edge in the reference image.

    ``id`` is its global edge id; ``segments`` is ``(s, 2, 2) float32``, the two ends of each
    segment in reference pixels, ordered from the edge's end 0 to end 1; ``touches`` is
    ``(s, 2) bool``, whether each end reaches the edge's own end (so may be linked there).
    """

    id: int
    segments: np.ndarray
    touches: np.ndarray


@dataclass(frozen=True, eq=False)
class RibbonMesh:
    """The stroke ribbons, as the stroke pass draws them (output pixels).

    ``positions`` ``(n, 2) float32``; ``along_px`` arc length from the polyline start;
    ``across`` -1 on the left of travel, +1 on the right; ``length_px`` the polyline's length;
    ``width_px`` the stroke width; ``arc_origin_px`` the brush coordinate less ``along_px``
    (the polyline's coordinate where ``along_px`` is 0, as the stages draw no stretched
    brush); ``polyline`` and ``object`` ``(n,) uint32`` owners; ``kind`` ``(n,) uint32`` the
    polyline's kind of line as one flag bit (boundary 1, crease 2, silhouette 4; 0 for none),
    which picks its ink and width; ``triangles`` ``(t, 3) uint32`` indices into the vertices.
    """

    positions: np.ndarray
    along_px: np.ndarray
    across: np.ndarray
    length_px: np.ndarray
    width_px: np.ndarray
    arc_origin_px: np.ndarray
    polyline: np.ndarray
    object: np.ndarray
    kind: np.ndarray
    triangles: np.ndarray


def _ids(ids: Any) -> np.ndarray:
    array = np.asarray(ids)
    if array.ndim != 2 or array.dtype != np.uint32:
        raise ValueError(f"ids must be an (h, w) uint32 id image, got {array.shape} {array.dtype}")
    if array.shape[0] == 0 or array.shape[1] == 0:
        raise ValueError(f"ids must not be empty, got shape {array.shape}")
    return np.ascontiguousarray(array)


def _size(width: Any, height: Any) -> tuple[int, int]:
    for name, value in (("width", width), ("height", height)):
        if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value <= 0:
            raise ValueError(f"{name} must be a positive number of pixels, got {value!r}")
    return int(width), int(height)


def important_edges(scene: Scene, camera: Camera) -> list[ObjectEdges]:
    """Boundary, crease and silhouette edges of every object for ``camera`` (Algorithm 1);
    hidden objects and objects with lines disabled get none."""
    return scene.important_edges(camera)


def max_edge_id(scene: Scene) -> int:
    """The largest edge id of ``scene`` (ids run from 1 to it; 0 is background)."""
    return _ukiyoe.max_edge_id(scene._native())


def scan(ids: Any, max_id: int) -> np.ndarray:
    """The edge ids present in an id image, ``(k,) uint32`` ascending (0 and ids above
    ``max_id`` ignored)."""
    if isinstance(max_id, bool) or not isinstance(max_id, (int, np.integer)) or max_id < 0:
        raise ValueError(f"max_id must be a non-negative integer, got {max_id!r}")
    return _readonly(_ukiyoe.scan(_ids(ids), int(max_id)))


def trace(scene: Scene, camera: Camera, ids: Any) -> list[TracedEdge]:
    """Every visible important edge walked through the id image (Bresenham, with each
    object's search width and allowed misses), in ascending id order."""
    traced = _ukiyoe.trace(*_native_view(scene, camera), _ids(ids))
    return [TracedEdge(i, _readonly(s), _readonly(t)) for i, s, t in traced]


def link(scene: Scene, camera: Camera, ids: Any) -> tuple[Stroke, ...]:
    """The traced segments linked into polylines, in reference pixels."""
    polylines = _ukiyoe.link(*_native_view(scene, camera), _ids(ids))
    return strokes_from(scene, polylines)


def strips(scene: Scene, camera: Camera, ids: Any, width: int, height: int) -> RibbonMesh:
    """The stroke ribbons of the linked polylines for a ``width`` x ``height`` output."""
    w, h = _size(width, height)
    vertices, triangles = _ukiyoe.strips(*_native_view(scene, camera), _ids(ids), w, h)
    floats = np.ascontiguousarray(vertices[:, :7]).view(np.float32)
    return RibbonMesh(
        positions=_readonly(floats[:, :2].copy()),
        along_px=_readonly(floats[:, 2].copy()),
        across=_readonly(floats[:, 3].copy()),
        length_px=_readonly(floats[:, 4].copy()),
        width_px=_readonly(floats[:, 5].copy()),
        arc_origin_px=_readonly(floats[:, 6].copy()),
        polyline=_readonly(vertices[:, 7].copy()),
        object=_readonly(vertices[:, 8].copy()),
        kind=_readonly(vertices[:, 9].copy()),
        triangles=_readonly(triangles),
    )


def analyse(
    scene: Scene, camera: Camera, ids: Any, width: int, height: int
) -> tuple[tuple[Stroke, ...], dict[str, float]]:
    """The whole analysis (scan, trace, link, strips) for a ``width`` x ``height`` output:
    the strokes in output pixels, as in :attr:`Frame.strokes`, and the stage timings (ms)."""
    w, h = _size(width, height)
    polylines, timings = _ukiyoe.analyse(*_native_view(scene, camera), _ids(ids), w, h)
    return strokes_from(scene, polylines), dict(timings)
