"""The paper's Magnolia scene with its strokes: the print, the strokes alone as SVG, and the
reference id image that they were traced from.

    python examples/magnolia_strokes.py [OUT] [--size 1280x720]
"""

from __future__ import annotations

import sys
from collections.abc import Sequence

import numpy as np
import ukiyoe as ue
from _shared import model, parse, save

PETALS = ((0.93, 0.80, 0.82), (0.62, 0.35, 0.45))
LEAVES = ((0.47, 0.57, 0.42), (0.20, 0.27, 0.19))


def main(argv: Sequence[str] | None = None) -> int:
    out, (width, height) = parse(__doc__.splitlines()[0], argv)
    scene = ue.Scene()
    parts = scene.add_mesh(model("magnolia"))
    largest = max(o.mesh.triangle_count for o in parts)
    for obj in parts:
        # The largest part is the ring of leaves; the others are petals and stamens.
        colour, shade = LEAVES if obj.mesh.triangle_count == largest else PETALS
        obj.colour, obj.fill = colour, ue.Bokashi2(shade=shade)
        obj.lines = ue.LineStyle(stroke_width_px=2.5, crease_angle_deg=50)
    scene.add_default_light()
    renderer = ue.Renderer(width, height)
    camera = ue.Camera.fit(scene, azimuth_deg=20, elevation_deg=35, aspect=renderer.aspect)
    frame = renderer.render_frame(scene, camera, keep_ids=True)
    frame.save(out / "magnolia.png")
    frame.to_svg(out / "magnolia-strokes.svg")
    print(f"wrote {out / 'magnolia-strokes.svg'} ({len(frame.strokes)} strokes)")
    assert frame.ids is not None
    # Each visible edge id as a grey level, so the traced lines show.
    ids = frame.ids
    grey = np.where(ids > 0, 40 + (ids.astype(np.int64) * 97) % 200, 255).astype(np.uint8)
    rgba = np.dstack([grey, grey, grey, np.full_like(grey, 255)])
    save(rgba, out / "magnolia-reference.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
