"""Line weights and hidden lines on the trumpet (issue 12): the contour heavier and darker
than the folds, as a keyblock cuts it, beside the same print with its hidden lines drawn
dashed; the strokes of both go to an SVG with a layer per kind and one for the hidden lines.

    python examples/line_weights.py [OUT] [--size 1280x720]
"""

from __future__ import annotations

import sys
from collections.abc import Sequence

import ukiyoe as ue
from _shared import model, parse, save, side_by_side


def main(argv: Sequence[str] | None = None) -> int:
    out, (width, height) = parse(__doc__.splitlines()[0], argv)
    weighted = ue.LineStyle(
        silhouette_width_scale=1.6,
        crease_width_scale=0.7,
        crease_ink=(0.30, 0.27, 0.25),
    )
    images = []
    for name, lines in (
        ("line-weights", weighted),
        ("hidden-lines", ue.LineStyle(hidden_lines=True, hidden_ink=(0.10, 0.16, 0.40))),
    ):
        scene = ue.Scene.from_model(model("trumpet"), ue.Preset.EDO)
        for obj in scene.objects:
            obj.lines = lines
        renderer = ue.Renderer(width // 2, height)
        frame = renderer.render_frame(scene, ue.Camera.fit(scene, 30, 20, renderer.aspect))
        kinds = {k: sum(s.kind == k and s.visible for s in frame.strokes) for k in ue.KINDS}
        hidden = sum(not s.visible for s in frame.strokes)
        print(f"{name}: strokes by kind {kinds}, hidden {hidden}")
        frame.save(out / f"{name}.png")
        frame.to_svg(out / f"{name}.svg", merge=True, order=True)
        print(f"wrote {out / f'{name}.svg'}")
        images.append(frame.image)
    save(side_by_side(images), out / "line-weights-and-hidden.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
