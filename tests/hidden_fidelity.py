"""Hidden strokes against ``../shared/oracle``'s exact ray cast of the occluded feature edges.

Besides precision and recall within the tolerance, it reports recall over the *separable*
hidden lines: those farther than the tolerance from every visible line. Nearer than that a
hidden line runs under a visible one (a silhouette partly hidden by the bulge of its own
surface, a crease passing just behind an outline), where no drawing at that tolerance can
tell the two apart and the solid stroke covers the dashed one.

Run as a benchmark (1280×720, crease 45.57°, azimuths 0°, 120°, 240°)::

    python tests/hidden_fidelity.py [MODEL ...]
"""

from __future__ import annotations

import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import ukiyoe as ue

ORACLE = Path(__file__).resolve().parents[1].parent / "shared" / "oracle"
MODELS = ORACLE.parent / "models"
SIZE = (1280, 720)
CREASE_DEG = 45.57
TOLERANCE_PX = 2.0


@dataclass(frozen=True)
class HiddenScore:
    precision: float
    recall: float
    separable_recall: float
    """Recall over the hidden truth farther than the tolerance from every visible line."""
    visible_precision: float
    visible_recall: float
    hidden_strokes: int


def oracle_modules():  # type: ignore[no-untyped-def]
    """The oracle's ``oracle`` and ``score`` modules, imported from ``../shared/oracle``."""
    if str(ORACLE) not in sys.path:
        sys.path.insert(0, str(ORACLE))
    import oracle
    import score

    return oracle, score


def oracle_camera(cam: dict) -> ue.Camera:  # type: ignore[type-arg]
    """The renderer's camera for one of the oracle's (``oracle.camera``)."""
    oracle, _ = oracle_modules()
    return ue.Camera.look_at(
        cam["eye"],
        cam["centre"],
        (0, 1, 0),
        fov_y_deg=oracle.FOV_Y_DEG,
        near=cam["near"],
        far=cam["far"],
    )


def hidden_score(path: str | None, azimuth: float, mesh: ue.Mesh | None = None) -> HiddenScore:
    """Scores one fresh frame of the model at ``path`` (or ``mesh``) from the oracle's camera."""
    from scipy import ndimage

    oracle, score = oracle_modules()
    width, height = SIZE
    truth = {
        hidden: oracle.ground_truth(
            path, width, height, crease_deg=CREASE_DEG, azimuth=azimuth, hidden=hidden, mesh=mesh
        )
        for hidden in (False, True)
    }
    scene = ue.Scene()
    scene.add_mesh(
        mesh if mesh is not None else path,
        lines=ue.LineStyle(crease_angle_deg=CREASE_DEG, hidden_lines=True),
    )
    camera = oracle_camera(truth[True]["camera"])
    frame = ue.Renderer(width, height).render_frame(scene, camera)
    hidden = [s.points for s in frame.strokes if not s.visible]
    visible = [s.points for s in frame.strokes if s.visible]
    scored = score.score(hidden, truth[True]["mask"], tol_px=TOLERANCE_PX)
    seen = score.score(visible, truth[False]["mask"], tol_px=TOLERANCE_PX)
    near_visible = ndimage.distance_transform_edt(truth[False]["mask"] == 0) <= TOLERANCE_PX
    separable = (truth[True]["mask"] > 0) & ~near_visible
    return HiddenScore(
        precision=scored["precision"],
        recall=scored["recall"],
        separable_recall=score.score(hidden, separable, tol_px=TOLERANCE_PX)["recall"],
        visible_precision=seen["precision"],
        visible_recall=seen["recall"],
        hidden_strokes=len(hidden),
    )


def main(argv: list[str]) -> int:
    names = argv or ["teapot", "spot", "fandisk", "suzanne", "trumpet", "cow"]
    rows = []
    for name in names:
        for azimuth in (0.0, 120.0, 240.0):
            s = hidden_score(str(MODELS / f"{name}.obj"), azimuth)
            rows.append(s)
            print(
                f"{name:8s} az {azimuth:3.0f}: hidden P {s.precision:.4f} R {s.recall:.4f} "
                f"separable R {s.separable_recall:.4f} ({s.hidden_strokes} strokes) | "
                f"visible P {s.visible_precision:.4f} R {s.visible_recall:.4f}",
                flush=True,
            )
    for field in ("precision", "recall", "separable_recall"):
        values = [getattr(s, field) for s in rows]
        print(f"hidden {field}: mean {np.mean(values):.4f} min {np.min(values):.4f}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
