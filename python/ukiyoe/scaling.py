"""How the frame's cost grows (``ukiyoe bench --scaling``), as the paper's Figures 14–15.

Four series, each point measured in a process of its own (so its peak resident memory is its
own; on lavapipe GPU memory is host memory and is counted there too):

- ``triangles``: a bumpy icosphere (so it has inner silhouettes as well as its outline) from
  1,280 to 1.3M triangles at 720p;
- ``resolution``: the same sphere at 81,920 triangles from 576p to 4K;
- ``reference``: that sphere at 720p with reference scales from 0.25 to 1;
- ``objects``: 1 to 5,000 boxes sharing one mesh, on a grid, at 720p.

Each point reports, as ``ukiyoe bench`` does, the median frame (``Frame.timings["total"]``)
and the median plain render of the same scene and camera (``Camera.fit``), the strokes drawn
and the peak resident memory.
"""

from __future__ import annotations

import multiprocessing
import resource
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

__all__ = ["ScalingPoint", "SERIES", "run_scaling", "format_scaling", "plot_scaling"]

SERIES: dict[str, tuple[float, ...]] = {
    "triangles": (3, 4, 5, 6, 7, 8),
    "resolution": (576, 720, 1080, 1440, 2160),
    "reference": (0.25, 0.5, 0.75, 1.0),
    "objects": (1, 10, 100, 1000, 5000),
}
"""Each series and its values: icosphere subdivisions (20·4ⁿ triangles), output heights
(16:9), reference scales, numbers of objects."""

_SPHERE_SUBDIVISIONS = 6
_HEIGHT = 720


@dataclass(frozen=True)
class ScalingPoint:
    """One measured point of a series."""

    series: str
    value: float
    triangles: int
    objects: int
    width: int
    height: int
    reference_scale: float
    frame_ms: float
    plain_ms: float
    strokes: int
    peak_resident_mb: float

    @property
    def fps(self) -> float:
        return 1000.0 / self.frame_ms if self.frame_ms > 0 else float("inf")


def _bumpy_sphere(subdivisions: int):
    from .coherence import icosphere
    from .scene import Mesh

    sphere = icosphere(subdivisions)
    p = sphere.positions.astype(np.float64)
    bumps = 1.0 + 0.06 * np.sin(7 * p[:, 0]) * np.sin(6 * p[:, 1]) * np.sin(5 * p[:, 2])
    return Mesh(p * bumps[:, None], sphere.triangles)


def _scene(series: str, value: float):
    from .bench import box_grid
    from .scene import Scene
    from .styles import Preset

    if series == "objects":
        return box_grid(int(value))
    scene = Scene()
    subdivisions = int(value) if series == "triangles" else _SPHERE_SUBDIVISIONS
    scene.add_mesh(_bumpy_sphere(subdivisions))
    Preset.EDO.apply(scene)
    scene.add_default_light()
    return scene


def _measure(series: str, value: float, frames: int) -> ScalingPoint:
    from .bench import _time_scene
    from .renderer import Renderer

    height = int(value) if series == "resolution" else _HEIGHT
    width = height * 16 // 9
    reference_scale = float(value) if series == "reference" else 1.0
    scene = _scene(series, value)
    renderer = Renderer(width, height, reference_scale=reference_scale)
    timed = _time_scene(renderer, series, scene, frames, warmup=2)
    return ScalingPoint(
        series=series,
        value=float(value),
        triangles=timed.triangles,
        objects=len(scene.objects),
        width=width,
        height=height,
        reference_scale=reference_scale,
        frame_ms=timed.stages["total"],
        plain_ms=timed.plain_ms,
        strokes=timed.strokes,
        # Kilobytes on Linux.
        peak_resident_mb=resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0,
    )


def run_scaling(series: Sequence[str] = tuple(SERIES), *, frames: int = 10) -> list[ScalingPoint]:
    """Measures every point of ``series`` (names of :data:`SERIES`), each in a fresh
    process, ``frames`` timed frames after two untimed ones."""
    unknown = [s for s in series if s not in SERIES]
    if unknown:
        raise ValueError(f"unknown series {unknown}: expected some of {list(SERIES)}")
    context = multiprocessing.get_context("spawn")
    points = []
    for name in series:
        for value in SERIES[name]:
            with context.Pool(1) as pool:
                points.append(pool.apply(_measure, (name, value, frames)))
    return points


def format_scaling(points: Sequence[ScalingPoint]) -> str:
    """A plain-text table, one row per point."""
    header = "series       value   triangles objects      size  ref  frame ms  plain ms  ratio"
    header += "    fps  strokes  peak MB"
    rows = [header, "-" * len(header)]
    for p in points:
        rows.append(
            f"{p.series:<10} {p.value:>7g} {p.triangles:>11} {p.objects:>7} "
            f"{p.width:>5}x{p.height:<5} {p.reference_scale:>4g} {p.frame_ms:>9.2f} "
            f"{p.plain_ms:>9.2f} {p.frame_ms / p.plain_ms:>5.2f}x {p.fps:>6.1f} "
            f"{p.strokes:>8} {p.peak_resident_mb:>8.0f}"
        )
    return "\n".join(rows)


_AXES = {
    "triangles": ("triangles", lambda p: p.triangles, True),
    "resolution": ("output pixels (millions)", lambda p: p.width * p.height / 1e6, True),
    "reference": ("reference scale", lambda p: p.reference_scale, False),
    "objects": ("objects (boxes sharing one mesh)", lambda p: p.objects, True),
}


def plot_scaling(points: Sequence[ScalingPoint], folder: str | Path) -> list[Path]:
    """One PNG per series in ``folder`` (``scaling-<series>.png``): frame and plain render
    milliseconds (left axis, log where the series spans decades) and peak resident memory
    (right axis). Needs matplotlib."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        from matplotlib.ticker import ScalarFormatter
    except ImportError as error:
        raise RuntimeError(
            "plotting needs matplotlib: pip install 'ukiyoe[plots]' (or matplotlib)"
        ) from error
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    written = []
    for name, (label, x_of, log) in _AXES.items():
        series = [p for p in points if p.series == name]
        if not series:
            continue
        x = [x_of(p) for p in series]
        figure, axis = plt.subplots(figsize=(6.4, 4.0), dpi=100)
        axis.plot(x, [p.frame_ms for p in series], "o-", color="#1f3b5c", label="ukiyoe frame")
        axis.plot(x, [p.plain_ms for p in series], "s--", color="#b5482f", label="plain render")
        axis.set_xlabel(label)
        axis.set_ylabel("median ms per frame")
        if log:
            axis.set_xscale("log")
            axis.set_yscale("log")
            axis.yaxis.set_major_formatter(ScalarFormatter())
        axis.grid(True, which="both", alpha=0.3)
        memory = axis.twinx()
        memory.plot(x, [p.peak_resident_mb for p in series], "^:", color="#5b8c5a")
        memory.set_ylabel("peak resident MB (▲)", color="#5b8c5a")
        memory.set_ylim(bottom=0)
        axis.legend(loc="upper left")
        axis.set_title(f"ukiyoe on lavapipe: cost against {label}")
        figure.tight_layout()
        path = folder / f"scaling-{name}.png"
        figure.savefig(path)
        plt.close(figure)
        written.append(path)
    return written
