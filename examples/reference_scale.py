"""Reference image at 0.5, 1 and 2 times the output size (paper §2.1.2): smaller is faster,
larger traces lines more precisely. Prints the reference and analysis milliseconds.

    python examples/reference_scale.py [OUT] [--size 1280x720]
"""

from __future__ import annotations

import sys
from collections.abc import Sequence

import ukiyoe as ue
from _shared import parse, save, side_by_side
from ukiyoe.demo import demo_camera, demo_scene


def main(argv: Sequence[str] | None = None) -> int:
    out, (width, height) = parse(__doc__.splitlines()[0], argv)
    scene, camera = demo_scene(), demo_camera()
    images = []
    for scale in (0.5, 1.0, 2.0):
        renderer = ue.Renderer(width // 2, height // 2, reference_scale=scale)
        frame = renderer.render_frame(scene, camera)
        t = frame.timings
        analysis = t["scan"] + t["trace"] + t["link"] + t["strips"]
        print(
            f"reference scale {scale}: {renderer.reference_size[0]}x{renderer.reference_size[1]}, "
            f"reference {t['reference']:.1f} ms, analysis {analysis:.1f} ms, "
            f"{len(frame.strokes)} strokes"
        )
        frame.save(out / f"reference-scale-{scale:g}.png")
        images.append(frame.image)
    save(side_by_side(images), out / "reference-scale.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
