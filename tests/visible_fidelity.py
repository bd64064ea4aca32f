"""Visible strokes against ``../shared/oracle``'s exact ray cast of the feature edges, from a
fresh renderer and from a coherent one that reached the view through a short orbit (its chain
memory holds ends and new short strokes back for a few frames, which may cost recall).

Run as a benchmark (1280×720, crease 45.57°, azimuths 0°, 120°, 240°, the orbit 12 frames of
0.5° ending at each)::

    python tests/visible_fidelity.py [MODEL ...]
"""

from __future__ import annotations

import sys

import numpy as np
import ukiyoe as ue
from hidden_fidelity import CREASE_DEG, MODELS, SIZE, TOLERANCE_PX, oracle_camera, oracle_modules

ORBIT_FRAMES = 12
ORBIT_STEP_DEG = 0.5


def _view(verts: np.ndarray, azimuth: float) -> ue.Camera:
    oracle, _ = oracle_modules()
    return oracle_camera(oracle.camera(verts, *SIZE, azimuth=azimuth))


def main(argv: list[str]) -> int:
    oracle, score = oracle_modules()
    width, height = SIZE
    scores: dict[str, list[tuple[float, float]]] = {"stateless": [], "coherent": []}
    for name in argv or ["teapot", "spot", "fandisk", "suzanne", "trumpet", "cow"]:
        path = str(MODELS / f"{name}.obj")
        verts, _ = oracle.load_obj(path)
        scene = ue.Scene()
        scene.add_mesh(path, lines=ue.LineStyle(crease_angle_deg=CREASE_DEG))
        for azimuth in (0.0, 120.0, 240.0):
            truth = oracle.ground_truth(path, width, height, crease_deg=CREASE_DEG, azimuth=azimuth)
            stateless = ue.Renderer(width, height, coherent=False)
            fresh = stateless.render_frame(scene, _view(verts, azimuth))
            renderer = ue.Renderer(width, height)
            for k in range(ORBIT_FRAMES, 0, -1):
                renderer.render_frame(scene, _view(verts, azimuth - ORBIT_STEP_DEG * k))
            moved = renderer.render_frame(scene, _view(verts, azimuth))
            line = f"{name:8s} az {azimuth:3.0f}:"
            for mode, frame in (("stateless", fresh), ("coherent", moved)):
                drawn = [x.points for x in frame.strokes]
                s = score.score(drawn, truth["mask"], tol_px=TOLERANCE_PX)
                scores[mode].append((s["precision"], s["recall"]))
                line += f" {mode} P {s['precision']:.4f} R {s['recall']:.4f}"
            print(line, flush=True)
    for mode, values in scores.items():
        v = np.array(values)
        print(
            f"{mode}: precision mean {v[:, 0].mean():.4f} min {v[:, 0].min():.4f}, "
            f"recall mean {v[:, 1].mean():.4f} min {v[:, 1].min():.4f}"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
