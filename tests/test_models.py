"""The shared test models load with the triangle counts of their README, and render."""

from __future__ import annotations

import numpy as np
import pytest
import ukiyoe as ue
from conftest import SMALL, get_model

# name: (triangles after triangulation, geometries trimesh splits the file into)
MODELS = {
    "teapot": (6320, 1),
    "magnolia": (1372, 5),
    "trumpet": (23696, 2),
    "fandisk": (12946, 1),
    "spot": (5856, 1),
    "suzanne": (968, 1),
    "cow": (5804, 1),
    "beetle": (2053, 1),
    "stanford-bunny": (69451, 1),
}


@pytest.mark.parametrize("name", sorted(MODELS))
def test_model_loads(name: str) -> None:
    triangles, parts = MODELS[name]
    loaded = ue.load_meshes(get_model(name))
    assert len(loaded) == parts
    kept = sum(m.triangle_count + m.dropped_degenerate + m.duplicate_faces for m, _, _ in loaded)
    assert kept == triangles
    for mesh, transform, _ in loaded:
        assert np.isfinite(mesh.positions).all() and mesh.radius > 0
        assert transform.shape == (4, 4)


@pytest.mark.parametrize("name", ["magnolia", "fandisk", "suzanne", "trumpet"])
def test_model_renders_with_strokes(renderer: ue.Renderer, name: str) -> None:
    scene = ue.Scene()
    scene.add_mesh(get_model(name))
    ue.Preset.EDO.apply(scene)
    scene.add_default_light()
    frame = renderer.render_frame(scene)
    assert frame.image.shape == (SMALL[1], SMALL[0], 4)
    assert len(frame.strokes) > 5
    objects = {s.object for s in frame.strokes}
    assert objects <= set(range(len(scene.objects)))


def test_fandisk_creases_follow_the_threshold() -> None:
    scene = ue.Scene()
    (obj,) = scene.add_mesh(get_model("fandisk"))
    camera = ue.Camera.fit(scene)
    counts = []
    for angle in (20.0, 40.0, 80.0):
        obj.lines = ue.LineStyle(crease_angle_deg=angle, silhouettes=False)
        (edges,) = scene.important_edges(camera)
        counts.append(int(((edges.kinds & ue.ObjectEdges.CREASE) != 0).sum()))
    assert counts[0] > counts[1] > counts[2] > 0
