"""How many stroke ends the exact visible lines themselves move, against the renderer's.

Over a slow orbit from the oracle's camera, ``../shared/oracle`` ray-casts each frame's
visible feature lines. Their pieces join where their ends meet (within ``JOIN_PX``, which a
2 px drawing cannot tell apart); pieces joined into a figure shorter than the shortest stroke
drawn are left out. A point of the figure where an odd number of pieces meet is an end of any
set of strokes that draws it (strokes pass through a point in pairs), so the ends of those
points that have no such point of the frame before within 3 px are ends the exact lines
themselves move. The renderer's strokes over the same frames are measured as ``ukiyoe bench
--coherence`` measures them, and each of their moved ends is put in one of three kinds: at a
moved end of the exact lines (the geometry's own motion); stopping short, where the exact line
goes on past the end undrawn by any stroke (ink the id image lost there); or other (mostly
breaks where the exact lines run on and strokes go on beyond: where chains split or meet).

Run as a benchmark (1280×720, crease 45.57°, 36 frames of 0.25° from azimuth 30°)::

    python tests/exact_ends.py [--elevation DEG] [MODEL ...]

The oracle's camera looks down from 45°; ``--elevation 20`` looks from 20°, as ``ukiyoe bench
--coherence`` does (at the oracle's distance, not ``Camera.fit``'s).
"""

from __future__ import annotations

import argparse
import math
import sys
from dataclasses import dataclass
from types import ModuleType

import numpy as np
import ukiyoe as ue
from hidden_fidelity import CREASE_DEG, MODELS, SIZE, oracle_camera, oracle_modules
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree

FRAMES = 36
STEP_DEG = 0.25
START_DEG = 30.0
JOIN_PX = 1.0
MOVED_PX = 3.0


def forced_ends(segments: np.ndarray, min_length_px: float) -> np.ndarray:
    """The points (pixels) where an odd number of the visible pieces ``segments`` meet."""
    length = np.hypot(segments[:, 2] - segments[:, 0], segments[:, 3] - segments[:, 1])
    segments, length = segments[length > 1e-6], length[length > 1e-6]
    points = segments.reshape(-1, 2)
    pairs = cKDTree(points).query_pairs(JOIN_PX, output_type="ndarray")
    piece = np.arange(len(segments))
    rows = np.concatenate([pairs[:, 0], 2 * piece])
    cols = np.concatenate([pairs[:, 1], 2 * piece + 1])
    n = len(points)
    graph = coo_matrix((np.ones(len(rows)), (rows, cols)), shape=(n, n))
    _, figure = connected_components(graph, directed=False)
    figure_length = np.bincount(figure[0::2], weights=length, minlength=figure.max() + 1)
    # Ends that meet within JOIN_PX make one point; the pieces themselves do not join them.
    meeting = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(n, n))
    _, node = connected_components(meeting, directed=False)
    degree = np.bincount(node)
    odd = (degree[node] % 2 == 1) & (figure_length[figure] >= min_length_px)
    _, first = np.unique(node[odd], return_index=True)
    return points[odd][first]


def near(points: np.ndarray, queries: np.ndarray, radius_px: float) -> np.ndarray:
    """Whether each of ``queries`` has one of ``points`` within ``radius_px``."""
    if len(points) == 0 or len(queries) == 0:
        return np.zeros(len(queries), dtype=bool)
    distance, _ = cKDTree(points).query(queries)
    return distance <= radius_px


def along(segments: np.ndarray, step_px: float = 0.5) -> np.ndarray:
    """Points every ``step_px`` along ``segments``."""
    points = []
    for x0, y0, x1, y1 in segments:
        t = np.linspace(0.0, 1.0, int(np.hypot(x1 - x0, y1 - y0) / step_px) + 2)
        points.append(np.stack([x0 + t * (x1 - x0), y0 + t * (y1 - y0)], axis=1))
    return np.concatenate(points) if points else np.zeros((0, 2))


@dataclass
class Tally:
    """Per model, summed over the frame pairs."""

    exact_ends: int = 0
    exact_moved: int = 0
    drawn_ends: int = 0
    drawn_moved: int = 0
    at_exact_moved: int = 0
    short_of_line: int = 0

    def add(
        self,
        exact: tuple[np.ndarray, np.ndarray],
        drawn: tuple[np.ndarray, np.ndarray, np.ndarray],
        segments: np.ndarray,
    ) -> None:
        """Counts one frame pair: ``exact`` and ``drawn`` give the (earlier, later) end points,
        ``drawn`` also the later frame's stroke points; ``segments`` are its exact lines."""
        exact_moved = exact[1][~near(exact[0], exact[1], MOVED_PX)]
        self.exact_ends += len(exact[1])
        self.exact_moved += len(exact_moved)
        moved = drawn[1][~near(drawn[0], drawn[1], MOVED_PX)]
        self.drawn_ends += len(drawn[1])
        self.drawn_moved += len(moved)
        at_exact = near(exact_moved, moved, MOVED_PX)
        self.at_exact_moved += int(at_exact.sum())
        # The exact line goes on past the end, undrawn: points 3.5-6 px from it, on the exact
        # lines, with no stroke end (of this frame) within 3 px and no stroke within 2 px.
        line = along(segments)
        line_tree = cKDTree(line)
        others = cKDTree(drawn[1])
        for end in moved[~at_exact & ~near(exact[1], moved, MOVED_PX)]:
            if len(others.query_ball_point(end, MOVED_PX)) > 1:
                continue
            ring = line[line_tree.query_ball_point(end, 6.0)]
            ring = ring[np.hypot(*(ring - end).T) > 3.5]
            self.short_of_line += int(len(ring) > 0 and (~near(drawn[2], ring, 2.0)).mean() > 0.3)


def look_from(oracle: ModuleType, elevation_deg: float) -> None:
    """Makes ``oracle.camera`` (which the oracle's ray cast calls too) look from
    ``elevation_deg`` above the horizon instead of 45°, at the same distance."""
    own = oracle.camera

    def camera(verts, W, H, azimuth=0.0, dist_factor=1.0):  # type: ignore[no-untyped-def]  # noqa: N803
        cam = own(verts, W, H, azimuth=azimuth, dist_factor=dist_factor)
        a, e = math.radians(azimuth), math.radians(elevation_deg)
        back = np.array([math.sin(a) * math.cos(e), math.sin(e), math.cos(a) * math.cos(e)])
        forward = -back
        right = np.cross(forward, [0.0, 1.0, 0.0])
        right /= np.linalg.norm(right)
        cam.update(
            eye=cam["centre"] + cam["dist"] * back,
            fwd=forward,
            right=right,
            up=np.cross(right, forward),
        )
        return cam

    oracle.camera = camera


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--elevation", type=float, default=45.0, help="camera elevation, deg")
    parser.add_argument("models", nargs="*", default=["teapot", "trumpet", "spot", "fandisk"])
    args = parser.parse_args(argv)
    oracle, _ = oracle_modules()
    if args.elevation != 45.0:
        look_from(oracle, args.elevation)
    width, height = SIZE
    lines = ue.LineStyle(crease_angle_deg=CREASE_DEG)
    print(
        "per frame: exact ends, moved | strokes' ends, moved | of the strokes' moved ends:"
        " at a moved exact end, stopping short of the exact line, other\n"
        "model      exact  moved | strokes  moved  share | at exact  short  other"
    )
    for name in args.models:
        path = str(MODELS / f"{name}.obj")
        verts, _ = oracle.load_obj(path)
        scene = ue.Scene()
        scene.add_mesh(path, lines=lines)
        renderer = ue.Renderer(width, height)
        tally, before = Tally(), None
        for k in range(FRAMES):
            azimuth = START_DEG + STEP_DEG * k
            truth = oracle.ground_truth(path, width, height, crease_deg=CREASE_DEG, azimuth=azimuth)
            view = oracle_camera(oracle.camera(verts, width, height, azimuth=azimuth))
            strokes = renderer.render_frame(scene, view).strokes
            now = (
                forced_ends(truth["segments"], lines.min_length_px),
                np.array([p for s in strokes for p in (s.points[0], s.points[-1])]),
                np.concatenate([s.points for s in strokes]),
            )
            if before is not None:
                tally.add((before[0], now[0]), (before[1], now[1], now[2]), truth["segments"])
            before = now
        t, pairs = tally, FRAMES - 1
        other = t.drawn_moved - t.at_exact_moved - t.short_of_line
        print(
            f"{name:9s} {t.exact_ends / pairs:6.1f} {t.exact_moved / pairs:6.2f} |"
            f" {t.drawn_ends / pairs:7.1f} {t.drawn_moved / pairs:6.2f}"
            f" {100 * t.drawn_moved / max(t.drawn_ends, 1):5.2f}% |"
            f" {t.at_exact_moved / pairs:8.2f} {t.short_of_line / pairs:6.2f} {other / pairs:6.2f}",
            flush=True,
        )
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
