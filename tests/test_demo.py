"""The procedural demo print and its builders."""

from __future__ import annotations

import numpy as np
import ukiyoe as ue
from ukiyoe import demo


def test_builders_make_valid_closed_or_open_meshes() -> None:
    walls, roofs = demo.pagoda()
    tower = ue.Mesh(*walls).triangle_count + ue.Mesh(*roofs).triangle_count
    assert 2000 <= tower <= 6000  # the paper's tower has 3676
    boxes = [ue.Mesh(*arrays) for arrays, _ in demo.boxes()]
    assert sum(b.triangle_count for b in boxes) == 36  # the paper's "Boxes"
    assert all(b.edge_count == 18 for b in boxes)
    mountain, snow = demo.mount_fuji()
    assert ue.Mesh(*snow).positions[:, 1].min() > 0.5 * ue.Mesh(*mountain).positions[:, 1].max()
    body, crest = demo.great_wave()
    assert ue.Mesh(*body).triangle_count > ue.Mesh(*crest).triangle_count > 0
    assert ue.Mesh(*demo.boat()).dropped_degenerate < 10


def test_demo_scene_is_valid() -> None:
    scene = demo.demo_scene()
    names = [o.name for o in scene.objects]
    for expected in ("sea", "fuji", "snow", "wave", "pagoda roofs", "box0", "box2"):
        assert expected in names
    assert sum(o.mesh.triangle_count for o in scene.objects) > 20000
    ue._ukiyoe.validate_scene(scene._native())
    fills = {type(o.fill) for o in scene.objects}
    assert {ue.Flat, ue.Pattern, ue.Bokashi1, ue.Bokashi2} <= fills


def test_demo_renders_deterministically(renderer: ue.Renderer) -> None:
    # The same history (none) gives the same image and strokes, stroke ids included.
    renderer.reset()
    a = renderer.render_frame(demo.demo_scene(), demo.demo_camera())
    renderer.reset()
    b = renderer.render_frame(demo.demo_scene(), demo.demo_camera())
    assert a.image.tobytes() == b.image.tobytes() and a.strokes == b.strokes
    drawn = {a.strokes[i].object for i in range(len(a.strokes))}
    assert len(drawn) >= 8
    assert len(np.unique(a.image[..., :3].reshape(-1, 3), axis=0)) > 500
