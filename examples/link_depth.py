"""Link depth 1 against 3 on a distant teapot (paper §3): at low resolution edges go missing
from the reference image, and a deeper search steps over them, so depth 3 joins strokes that
depth 1 leaves broken.

    python examples/link_depth.py [OUT] [--size 1280x720]
"""

from __future__ import annotations

import sys
from collections.abc import Sequence

import numpy as np
import ukiyoe as ue
from _shared import model, parse, save, side_by_side


def main(argv: Sequence[str] | None = None) -> int:
    out, (width, height) = parse(__doc__.splitlines()[0], argv)
    renderer = ue.Renderer(width // 2, height)
    images = []
    for depth in (1, 3):
        scene = ue.Scene()
        scene.add_mesh(model("teapot"), fill=ue.Bokashi2(), lines=ue.LineStyle(link_depth=depth))
        scene.add_default_light()
        near = ue.Camera.fit(scene, 30, 20, renderer.aspect)
        eye, target = np.array(near.eye), np.array(near.target)
        camera = ue.Camera.look_at(target + (eye - target) * 4, target)
        frame = renderer.render_frame(scene, camera)
        mean = np.mean([len(s.edges) for s in frame.strokes])
        print(f"link depth {depth}: {len(frame.strokes)} strokes, {mean:.1f} edges each")
        frame.save(out / f"link-depth-{depth}.png")
        images.append(frame.image)
    save(side_by_side(images), out / "link-depth.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
