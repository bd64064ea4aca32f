"""How steady strokes are in motion (``ukiyoe bench --coherence``).

:func:`measure` compares every frame's strokes with the frame before by their edges and ends
alone, so a coherent renderer, a stateless one (``coherent=False``) and any other drawing with
edge ids are measured alike:

- ``links_kept``: of the consecutive edge pairs of a frame's strokes, the share still
  consecutive in the next frame, both counted over the edges drawn in both frames (an edge
  that appears between two others, or drops out, does not break their link);
- ``same_chain``: of the edges drawn in both frames, the share whose stroke holds the same
  shared edges in both;
- ``ends_moved``: stroke ends (two per stroke) with no end of the frame before within 3 px,
  per frame and as a share of all ends;
- ``reversed``: strokes that run the other way than the stroke they continue (the one they
  share the most edges with), of ``persisting`` strokes sharing at least two edges;
- ``slide``: how far the brush coordinate (:attr:`Stroke.edge_arc_px`) of a shared edge moved
  between the two frames, median and 95th percentile in pixels.

:func:`against_fresh` compares a coherent renderer's frames with fresh (stateless) frames of the
same views: how much of their ink it draws (within 2 px), how many breaks it opens in their
outline, and its stroke length against theirs.

:func:`run_coherence` renders motions of the shared models (camera orbit, object turning under
a fixed camera, camera dolly) with both renderer modes; :func:`run_tessellation` renders an
icosphere from 20k to 1.3M triangles and counts its outline's strokes and ink.
"""

from __future__ import annotations

import itertools
import os
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from . import _ukiyoe
from .bench import models_folder
from .camera import Camera
from .frame import Stroke
from .renderer import Renderer
from .scene import Mesh, Scene

__all__ = [
    "AgainstFresh",
    "Coherence",
    "CoherenceResult",
    "TessellationResult",
    "MOTIONS",
    "against_fresh",
    "measure",
    "motion_cameras",
    "run_coherence",
    "run_tessellation",
    "icosphere",
    "format_coherence",
    "format_tessellation",
]

MOTIONS = ("orbit", "turn", "dolly")
"""Camera orbit about the scene, the objects turning under a fixed camera, a camera dolly
towards the scene (``step`` is then the percentage of the distance per frame)."""

COHERENCE_MODELS = ("teapot", "trumpet", "spot", "fandisk")
"""Shared models measured by default."""


@dataclass(frozen=True)
class Coherence:
    """What :func:`measure` found over a sequence of frames (see the module docstring)."""

    pairs: int
    links_kept: float
    same_chain: float
    ends_moved_per_frame: float
    ends_moved: float
    persisting: int
    reversed: int
    slide_median_px: float
    slide_p95_px: float


def measure(frames: Sequence[Sequence[Stroke]], *, end_tolerance_px: float = 3.0) -> Coherence:
    """Compares each frame's strokes (output pixels) with the frame before's."""
    native = [
        [(s.points, s.edges, s.edge_arc_px) for s in strokes if len(s.points)] for strokes in frames
    ]
    return Coherence(*_ukiyoe.coherence(native, float(end_tolerance_px)))


@dataclass(frozen=True)
class AgainstFresh:
    """A coherent renderer's frames against fresh (stateless) frames of the same views, over a
    sequence (see :func:`against_fresh`)."""

    recall: float
    """Of points every pixel along the fresh frames' strokes, the share within
    ``tolerance_px`` of a stroke of the coherent frame."""
    outline_gaps_per_1000px: float
    """Runs of such points along the fresh frames' silhouette strokes farther than that, per
    1000 px of fresh silhouette: breaks in the outline that motion opened."""
    ink: float
    """The coherent frames' stroke length over the fresh frames'."""


def _covered(strokes: Sequence[Stroke], size: tuple[int, int], tolerance_px: float) -> np.ndarray:
    """An (height, width) mask of the pixels within ``tolerance_px`` of ``strokes``."""
    width, height = size
    mask = np.zeros((height + 1, width + 1), dtype=bool)
    for points in _along([s.points for s in strokes], 0.5):
        x = np.clip(points[:, 0].astype(np.int64), 0, width)
        y = np.clip(points[:, 1].astype(np.int64), 0, height)
        mask[y, x] = True
    reach = int(np.ceil(tolerance_px))
    grown = np.zeros_like(mask)
    for dy in range(-reach, reach + 1):
        for dx in range(-reach, reach + 1):
            if dx * dx + dy * dy <= tolerance_px * tolerance_px:
                grown |= np.roll(np.roll(mask, dy, axis=0), dx, axis=1)
    return grown


def _along(polylines: Iterable[np.ndarray], step_px: float) -> Iterable[np.ndarray]:
    """Points every ``step_px`` along each polyline, one array per polyline."""
    for p in polylines:
        p = np.asarray(p, dtype=np.float64)
        if len(p) < 2:
            continue
        d = np.hypot(*np.diff(p, axis=0).T)
        arc = np.concatenate([[0.0], np.cumsum(d)])
        t = np.arange(0.0, arc[-1] + step_px / 2, step_px)
        yield np.stack([np.interp(t, arc, p[:, 0]), np.interp(t, arc, p[:, 1])], axis=1)


def against_fresh(
    coherent: Sequence[Sequence[Stroke]],
    fresh: Sequence[Sequence[Stroke]],
    size: tuple[int, int],
    *,
    tolerance_px: float = 2.0,
) -> AgainstFresh:
    """Compares each coherent frame's strokes with a fresh frame's of the same view."""
    hits = points = gaps = 0
    outline = ink_coherent = ink_fresh = 0.0
    for moved, still in zip(coherent, fresh):
        covered = _covered(moved, size, tolerance_px)
        ink_coherent += sum(s.length_px for s in moved)
        ink_fresh += sum(s.length_px for s in still)
        for stroke in still:
            for samples in _along([stroke.points], 1.0):
                x = np.clip(samples[:, 0].astype(np.int64), 0, size[0])
                y = np.clip(samples[:, 1].astype(np.int64), 0, size[1])
                hit = covered[y, x]
                hits += int(hit.sum())
                points += len(hit)
                if stroke.kind == "silhouette":
                    outline += stroke.length_px
                    gaps += int(np.count_nonzero(np.diff(hit.astype(np.int8)) == -1))
                    gaps += int(not hit[0])
    return AgainstFresh(
        hits / max(points, 1),
        1000.0 * gaps / max(outline, 1e-9),
        ink_coherent / max(ink_fresh, 1e-9),
    )


@dataclass(frozen=True)
class CoherenceResult:
    """One model, motion, step and renderer mode."""

    name: str
    motion: str
    step: float
    coherent: bool
    strokes: float
    coherence: Coherence
    against_fresh: AgainstFresh | None = None
    """For a coherent renderer: its frames against the stateless ones of the same views."""


def _turned(scene: Scene, angle_deg: float, originals: list[np.ndarray]) -> None:
    """Turns every object about the scene centre's vertical axis by ``angle_deg``."""
    bounds = scene.bounds()
    assert bounds is not None
    centre = np.asarray(bounds[0], dtype=np.float64)
    a = np.radians(angle_deg)
    turn = np.eye(4)
    turn[0, 0], turn[0, 2], turn[2, 0], turn[2, 2] = np.cos(a), np.sin(a), -np.sin(a), np.cos(a)
    to_centre, back = np.eye(4), np.eye(4)
    to_centre[:3, 3], back[:3, 3] = -centre, centre
    for obj, original in zip(scene.objects, originals):
        obj.transform = back @ turn @ to_centre @ original


def motion_cameras(
    scene: Scene, motion: str, frames: int, step: float, aspect: float
) -> Iterable[Camera]:
    """The cameras of ``motion`` (one of :data:`MOTIONS`) over ``frames`` frames, moving the
    scene's objects for ``"turn"`` (their transforms are restored at the end)."""
    if motion not in MOTIONS:
        raise ValueError(f"motion must be one of {', '.join(MOTIONS)}, got {motion!r}")
    start = Camera.fit(scene, 30.0, 20.0, aspect)
    originals = [np.asarray(o.transform, dtype=np.float64) for o in scene.objects]
    try:
        for i in range(frames):
            if motion == "orbit":
                yield Camera.fit(scene, 30.0 + i * step, 20.0, aspect)
            elif motion == "turn":
                _turned(scene, i * step, originals)
                yield start
            else:
                eye, target = np.asarray(start.eye), np.asarray(start.target)
                closer = target + (eye - target) * (1.0 - i * step / 100.0)
                yield Camera.look_at(closer, start.target, start.up, fov_y_deg=start.size)
    finally:
        for obj, original in zip(scene.objects, originals):
            obj.transform = original


def _model_scene(path: Path) -> Scene:
    scene = Scene()
    scene.add_mesh(path)
    return scene


def run_coherence(
    models: Sequence[str | os.PathLike[str]] = (),
    *,
    size: tuple[int, int] = (1280, 720),
    frames: int = 36,
    steps: Sequence[float] = (0.25, 2.0),
    motions: Sequence[str] = MOTIONS,
) -> list[CoherenceResult]:
    """Renders each model (default: :data:`COHERENCE_MODELS` from the shared models) through
    each motion and step, with a coherent renderer and a stateless one, and measures both."""
    paths = [Path(m) for m in models]
    if not paths:
        folder = models_folder()
        if folder is None:
            raise ValueError("no models given and no shared models folder found")
        paths = [folder / f"{n}.obj" for n in COHERENCE_MODELS if (folder / f"{n}.obj").is_file()]
    width, height = size
    results = []
    for path in paths:
        scene = _model_scene(path)
        for motion in motions:
            for step in steps:
                fresh: list[tuple[Stroke, ...]] = []
                for coherent in (False, True):
                    renderer = Renderer(width, height, coherent=coherent)
                    sequence = [
                        renderer.render_frame(scene, camera).strokes
                        for camera in motion_cameras(scene, motion, frames, step, renderer.aspect)
                    ]
                    results.append(
                        CoherenceResult(
                            path.stem,
                            motion,
                            step,
                            coherent,
                            float(np.mean([len(s) for s in sequence])),
                            measure(sequence),
                            against_fresh(sequence, fresh, size) if coherent else None,
                        )
                    )
                    fresh = sequence
    return results


def format_coherence(results: Sequence[CoherenceResult]) -> str:
    """A plain-text table, one row per result."""
    header = (
        f"{'model':<10} {'motion':<6} {'step':>5} {'mode':<9} {'strokes':>7} {'links':>7} "
        f"{'chain':>6} {'ends>3px':>8} {'share':>6} {'rev':>4} {'slide50':>7} {'slide95':>7} "
        f"{'recall':>6} {'gaps':>5} {'ink':>5}"
    )
    lines = [header, "-" * len(header)]
    for r in results:
        c = r.coherence
        lines.append(
            f"{r.name:<10} {r.motion:<6} {r.step:>5g} "
            f"{'coherent' if r.coherent else 'stateless':<9} {r.strokes:>7.1f} "
            f"{100 * c.links_kept:>6.2f}% {100 * c.same_chain:>5.1f}% "
            f"{c.ends_moved_per_frame:>8.2f} {100 * c.ends_moved:>5.2f}% {c.reversed:>4} "
            f"{c.slide_median_px:>7.2f} {c.slide_p95_px:>7.2f} "
            + (
                f"{r.against_fresh.recall:>6.3f} {r.against_fresh.outline_gaps_per_1000px:>5.2f} "
                f"{r.against_fresh.ink:>5.3f}"
                if r.against_fresh is not None
                else f"{'-':>6} {'-':>5} {'-':>5}"
            )
        )
    lines.append(
        "(links = links kept; chain = edges in the same chain; ends>3px = stroke ends per frame "
        "with no end of the frame before within 3 px, share = of all ends; rev = reversed "
        "strokes; slide = brush coordinate slide of shared edges, px; recall, gaps and ink "
        "against the stateless frames of the same views: the share of their stroke pixels "
        "within 2 px of a coherent stroke, breaks in their silhouette strokes per 1000 px, the "
        "stroke length; step in degrees, dolly in % of the distance)"
    )
    return "\n".join(lines)


def icosphere(subdivisions: int) -> Mesh:
    """A unit icosphere of ``20 * 4**subdivisions`` triangles."""
    t = (1.0 + 5.0**0.5) / 2.0
    points = np.array(
        [
            [-1, t, 0], [1, t, 0], [-1, -t, 0], [1, -t, 0],
            [0, -1, t], [0, 1, t], [0, -1, -t], [0, 1, -t],
            [t, 0, -1], [t, 0, 1], [-t, 0, -1], [-t, 0, 1],
        ],
        dtype=np.float64,
    )  # fmt: skip
    faces = np.array(
        [
            [0, 11, 5], [0, 5, 1], [0, 1, 7], [0, 7, 10], [0, 10, 11],
            [1, 5, 9], [5, 11, 4], [11, 10, 2], [10, 7, 6], [7, 1, 8],
            [3, 9, 4], [3, 4, 2], [3, 2, 6], [3, 6, 8], [3, 8, 9],
            [4, 9, 5], [2, 4, 11], [6, 2, 10], [8, 6, 7], [9, 8, 1],
        ],
        dtype=np.int64,
    )  # fmt: skip
    for _ in range(subdivisions):
        edges = np.sort(faces[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2), axis=1)
        unique, inverse = np.unique(edges, axis=0, return_inverse=True)
        middle = len(points) + inverse.reshape(-1, 3)
        points = np.vstack([points, (points[unique[:, 0]] + points[unique[:, 1]]) / 2.0])
        a, b, c = faces.T
        ab, bc, ca = middle.T
        faces = np.concatenate(
            [np.stack(f, axis=1) for f in ((a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca))]
        )
    points /= np.linalg.norm(points, axis=1, keepdims=True)
    return Mesh(points.astype(np.float32), faces.astype(np.uint32))


@dataclass(frozen=True)
class TessellationResult:
    """The outline of an icosphere of ``triangles`` at ``size``, by a renderer with
    ``coherent`` on or off."""

    triangles: int
    size: tuple[int, int]
    coherent: bool
    strokes: int
    length_px: float


def run_tessellation(
    subdivisions: Sequence[int] = (5, 6, 7, 8),
    sizes: Sequence[tuple[int, int]] = ((320, 180), (1280, 720), (1920, 1080)),
) -> list[TessellationResult]:
    """Strokes and total stroke length of an icosphere's outline, from coarse to fine, each
    image by a fresh renderer, stateless and coherent."""
    results = []
    for k in subdivisions:
        scene = Scene()
        scene.add_mesh(icosphere(k))
        for (width, height), coherent in itertools.product(sizes, (False, True)):
            renderer = Renderer(width, height, coherent=coherent)
            frame = renderer.render_frame(scene, Camera.fit(scene, 30.0, 20.0, renderer.aspect))
            results.append(
                TessellationResult(
                    20 * 4**k,
                    (width, height),
                    coherent,
                    len(frame.strokes),
                    float(sum(s.length_px for s in frame.strokes)),
                )
            )
    return results


def format_tessellation(results: Sequence[TessellationResult]) -> str:
    """A plain-text table: strokes and ink length per mesh and size, and the length relative
    to the coarsest mesh at the same size."""
    base: dict[tuple[tuple[int, int], bool], float] = {}
    for r in results:
        base.setdefault((r.size, r.coherent), r.length_px)
    header = (
        f"{'triangles':>9} {'size':>9} {'mode':<9} {'strokes':>7} {'length px':>10} {'vs first':>8}"
    )
    lines = [header, "-" * len(header)]
    for r in results:
        first = base[(r.size, r.coherent)]
        ratio = r.length_px / first if first > 0 else 0.0
        mode = "coherent" if r.coherent else "stateless"
        lines.append(
            f"{r.triangles:>9} {r.size[0]:>4}x{r.size[1]:<4} {mode:<9} {r.strokes:>7} "
            f"{r.length_px:>10.1f} {ratio:>8.3f}"
        )
    return "\n".join(lines)
