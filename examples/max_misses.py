"""2 against 30 allowed misses (paper §3): a segment ends only after that many successive
pixels without its id, so 30 misses bridge occluded stretches and draw hidden lines.

    python examples/max_misses.py [OUT] [--size 1280x720]
"""

from __future__ import annotations

import sys
from collections.abc import Sequence

import ukiyoe as ue
from _shared import model, parse, save, side_by_side


def main(argv: Sequence[str] | None = None) -> int:
    out, (width, height) = parse(__doc__.splitlines()[0], argv)
    renderer = ue.Renderer(width // 2, height)
    images = []
    for misses in (2, 30):
        scene = ue.Scene()
        scene.add_mesh(model("teapot"), fill=ue.Bokashi2(), lines=ue.LineStyle(max_misses=misses))
        scene.add_default_light()
        frame = renderer.render_frame(scene, ue.Camera.fit(scene, 30, 20, renderer.aspect))
        length = sum(s.length_px for s in frame.strokes)
        print(f"{misses} misses: {len(frame.strokes)} strokes, {length:.0f} px of line")
        frame.save(out / f"max-misses-{misses}.png")
        images.append(frame.image)
    save(side_by_side(images), out / "max-misses.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
