"""The four colour blocks of the paper side by side on one shape: pseudo-uniform colour,
a pattern texture, Bokashi 1 (print-like gradation) and Bokashi 2 (coherent shading).

    python examples/colour_styles.py [OUT] [--size 1280x720]
"""

from __future__ import annotations

import sys
from collections.abc import Sequence

import numpy as np
import ukiyoe as ue
from _shared import parse, save, side_by_side

BLUE, INDIGO = (0.17, 0.30, 0.49), (0.05, 0.09, 0.20)
FILLS = {
    "flat": ue.Flat(),
    "pattern": ue.Pattern(ue.BuiltinPattern.SEIGAIHA, ink=(0.85, 0.88, 0.92), scale=0.5),
    "bokashi1": ue.Bokashi1(shade=INDIGO),
    "bokashi2": ue.Bokashi2(shade=INDIGO, shading=ue.Shading.PHONG),
}


def torus(major: float = 1.0, minor: float = 0.4, n: int = 64, m: int = 24) -> tuple:
    """A torus about +Y: (positions, faces)."""
    u = np.linspace(0, 2 * np.pi, n, endpoint=False)[:, None]
    v = np.linspace(0, 2 * np.pi, m, endpoint=False)[None, :]
    r = major + minor * np.cos(v)
    points = np.stack(np.broadcast_arrays(r * np.cos(u), minor * np.sin(v), r * np.sin(u)), -1)
    i, j = np.meshgrid(np.arange(n), np.arange(m), indexing="ij")
    a, b = i * m + j, ((i + 1) % n) * m + j
    c, d = ((i + 1) % n) * m + (j + 1) % m, i * m + (j + 1) % m
    faces = np.concatenate([np.stack([a, d, c], -1), np.stack([a, c, b], -1)]).reshape(-1, 3)
    return points.reshape(-1, 3), faces


def main(argv: Sequence[str] | None = None) -> int:
    out, (width, height) = parse(__doc__.splitlines()[0], argv)
    tile = (width // 2, height)
    renderer = ue.Renderer(*tile)
    images = []
    for name, fill in FILLS.items():
        scene = ue.Scene()
        scene.add_mesh(torus(), colour=BLUE, fill=fill)
        scene.add_light((-3.0, 4.0, 3.0))
        frame = renderer.render_frame(scene, ue.Camera.fit(scene, 20, 35, renderer.aspect))
        frame.save(out / f"colour-{name}.png")
        images.append(frame.image)
    top, bottom = side_by_side(images[:2]), side_by_side(images[2:])
    gap = np.full((8, top.shape[1], 4), 255, dtype=np.uint8)
    save(np.concatenate([top, gap, bottom]), out / "colour-styles.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
