"""A street of houses in oblique parallel projection, the view of most ukiyo-e (issue 13),
beside the same street in perspective: in the oblique view the roofs' ridges and the floor
boards stay parallel and nothing shrinks with distance, so the scene reads as a print rather
than as a photograph. The scene is built here, from boxes and gabled roofs.

    python examples/oblique_street.py [OUT] [--size 1280x720]
"""

from __future__ import annotations

import sys
from collections.abc import Sequence

import numpy as np
import ukiyoe as ue
from _shared import parse, save, side_by_side
from ukiyoe.demo import translation

# A box's triangles over its corners, numbered x-major (0: -x -y -z ... 7: +x +y +z).
_BOX_FACES = np.array(
    [
        [0, 1, 3], [0, 3, 2], [4, 6, 7], [4, 7, 5], [0, 4, 5], [0, 5, 1],
        [2, 3, 7], [2, 7, 6], [0, 2, 6], [0, 6, 4], [1, 5, 7], [1, 7, 3],
    ]
)  # fmt: skip


def box(size: tuple[float, float, float]) -> tuple[np.ndarray, np.ndarray]:
    """A box of ``size`` standing on y = 0, centred on the y axis."""
    sx, sy, sz = size
    corners = np.array(
        [[x, y, z] for x in (-sx / 2, sx / 2) for y in (0.0, sy) for z in (-sz / 2, sz / 2)]
    )
    return corners, _BOX_FACES


def gable(width: float, depth: float, rise: float) -> tuple[np.ndarray, np.ndarray]:
    """A gabled roof on y = 0: its ridge along z, ``rise`` above the eaves."""
    w, d = width / 2, depth / 2
    points = np.array(
        [[-w, 0, -d], [w, 0, -d], [0, rise, -d], [-w, 0, d], [w, 0, d], [0, rise, d]], float
    )
    faces = np.array(
        [[0, 2, 1], [3, 4, 5], [0, 3, 5], [0, 5, 2], [1, 2, 5], [1, 5, 4], [0, 1, 4], [0, 4, 3]]
    )
    return points, faces


def street() -> ue.Scene:
    scene = ue.Scene()
    ground = ue.Mesh(*box((14.0, 0.05, 6.0)))
    scene.add_mesh(ground, colour=(0.86, 0.78, 0.62), transform=translation(0, -0.05, 0))
    # Floor boards of the street, a strip each.
    board = ue.Mesh(*box((14.0, 0.02, 0.5)))
    for k in range(5):
        scene.add_mesh(
            board, colour=(0.72, 0.58, 0.40), transform=translation(0, 0, 1.0 + k * 0.55)
        )
    wall = ue.Mesh(*box((2.2, 1.6, 1.8)))
    roof = ue.Mesh(*gable(2.6, 2.2, 0.9))
    screen = ue.Mesh(*box((0.8, 1.1, 0.05)))
    for k, x in enumerate((-4.5, -1.5, 1.5, 4.5)):
        scene.add_mesh(wall, colour=(0.93, 0.89, 0.80), transform=translation(x, 0, -1.2))
        scene.add_mesh(roof, colour=(0.25, 0.30, 0.38), transform=translation(x, 1.6, -1.2))
        # A paper screen in each front wall, one house in two slid open.
        slide = 0.35 if k % 2 else 0.0
        scene.add_mesh(
            screen, colour=(0.97, 0.95, 0.88), transform=translation(x + slide, 0.2, -0.27)
        )
    scene.add_default_light()
    return scene


def main(argv: Sequence[str] | None = None) -> int:
    out, (width, height) = parse(__doc__.splitlines()[0], argv)
    scene = street()
    renderer = ue.Renderer(width // 2, height)
    perspective = ue.Camera.fit(scene, 20, 35, renderer.aspect)
    # Seen from the same place, the street framed as the perspective view frames it; the
    # receding axis rises at 30 degrees, at half depth (cabinet).
    oblique = ue.Camera.oblique(
        perspective.eye, perspective.target, height=18.0, angle_deg=30, depth_scale=0.5
    )
    images = []
    for name, camera in (("street-oblique", oblique), ("street-perspective", perspective)):
        frame = renderer.render_frame(scene, camera)
        print(f"{name}: {len(frame.strokes)} strokes")
        frame.save(out / f"{name}.png")
        images.append(frame.image)
    save(side_by_side(images), out / "oblique-street.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
