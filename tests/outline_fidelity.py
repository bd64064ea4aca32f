"""Outlines in motion against a fresh frame of the same view, scored by ``../shared/oracle``.

For each model and view (the oracle's camera, crease 45.57°): a fresh renderer's frame, and a
coherent renderer's frame at the same view reached by ``--steps`` orbit steps of ``--step``°.
Per frame it gives precision and recall within 2 px of the exact visible lines, silhouette gaps
per 1000 px of exact silhouette (``score.gaps``), and the silhouette strokes; the ink (stroke
length) in motion is given as a share of the fresh frame's.

Run as a benchmark (``--loop N`` Loop-subdivides each model N times first: a denser, smoother
surface whose contour zig-zags at a finer scale)::

    python tests/outline_fidelity.py [MODEL ...] [--size 640x360] [--step 1] [--steps 10] [--loop N]
"""

from __future__ import annotations

import argparse
import sys

import numpy as np
import ukiyoe as ue
from hidden_fidelity import CREASE_DEG, MODELS, TOLERANCE_PX, oracle_camera, oracle_modules


def ink_px(frame: ue.Frame) -> float:
    """The length of every stroke of ``frame``, in output pixels."""
    return sum(s.length_px for s in frame.strokes)


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("models", nargs="*", default=["stanford-bunny", "spot", "cow", "teapot"])
    parser.add_argument("--size", default="640x360")
    parser.add_argument("--step", type=float, default=1.0)
    parser.add_argument("--steps", type=int, default=10)
    parser.add_argument("--azimuths", default="0,120,240")
    parser.add_argument(
        "--loop", type=int, default=0, help="Loop-subdivide each model this many times first"
    )
    args = parser.parse_args(argv)
    width, height = map(int, args.size.split("x"))
    oracle, score = oracle_modules()
    print("model            az  P fresh/motion  R fresh->motion  ink  gaps fresh->motion  strokes")
    for name in args.models:
        path = str(MODELS / f"{name}.obj")
        verts, faces = oracle.load_obj(path)
        mesh = None
        if args.loop:
            import trimesh

            dense = trimesh.Trimesh(verts, faces, process=True)
            for _ in range(args.loop):
                dense = dense.subdivide_loop()
            mesh = (np.asarray(dense.vertices), np.asarray(dense.faces))
            verts = mesh[0]
        label = f"{name} x{args.loop}" if args.loop else name
        scene = ue.Scene()
        scene.add_mesh(
            mesh if mesh is not None else path,
            lines=ue.LineStyle(crease_angle_deg=CREASE_DEG),
        )

        def view(azimuth: float, verts: np.ndarray = verts) -> ue.Camera:
            return oracle_camera(oracle.camera(verts, width, height, azimuth=azimuth))

        for azimuth in map(float, args.azimuths.split(",")):
            truth = oracle.ground_truth(
                path, width, height, crease_deg=CREASE_DEG, azimuth=azimuth, mesh=mesh
            )
            fresh = ue.Renderer(width, height, coherent=False).render_frame(scene, view(azimuth))
            renderer = ue.Renderer(width, height)
            for k in range(args.steps, 0, -1):
                renderer.render_frame(scene, view(azimuth - args.step * k))
            moved = renderer.render_frame(scene, view(azimuth))
            rows = []
            for frame in (fresh, moved):
                drawn = [s.points for s in frame.strokes]
                s = score.score(drawn, truth["mask"], tol_px=TOLERANCE_PX)
                g = score.gaps(drawn, truth["masks"]["silhouette"], tol_px=TOLERANCE_PX)
                outline = sum(1 for x in frame.strokes if x.kind == "silhouette")
                rows.append((s["precision"], s["recall"], g["per_1000px"], outline))
            (p0, r0, g0, n0), (p1, r1, g1, n1) = rows
            print(
                f"{label:15s} {azimuth:4.0f}  {p0:.3f}/{p1:.3f}     {r0:.3f}->{r1:.3f}     "
                f"{ink_px(moved) / ink_px(fresh):.3f}  {g0:4.1f}->{g1:4.1f}           {n0}->{n1}",
                flush=True,
            )
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
