"""Hidden lines: the occluded parts of important edges as dashed strokes of their own."""

from __future__ import annotations

import sys

import numpy as np
import pytest
import ukiyoe as ue
from conftest import MODELS, SMALL, cube_arrays, cube_camera, cube_scene, get_model

ORACLE = MODELS.parent / "oracle"


def test_hidden_lines_are_strokes_of_their_own_only_when_asked(gpu: ue.AdapterInfo) -> None:
    renderer = ue.Renderer(*SMALL)
    plain = renderer.render_frame(cube_scene(), cube_camera())
    assert plain.strokes and all(s.visible for s in plain.strokes)
    lines = ue.LineStyle(hidden_lines=True, hidden_ink=(0.8, 0.1, 0.1), hidden_width_scale=0.5)
    frame = ue.Renderer(*SMALL).render_frame(cube_scene(lines=lines), cube_camera())
    hidden = [s for s in frame.strokes if not s.visible]
    # Three of the cube's edges meet at its far corner, all hidden.
    assert sum(len(s.edges) for s in hidden) == 3
    assert [s for s in frame.strokes if s.visible] == list(plain.strokes)
    for s in hidden:
        assert s.ink == (0.8, 0.1, 0.1) and s.width_px == pytest.approx(1.5)
        assert s.dash_px == (6.0, 4.0) and s.opacity == pytest.approx(0.6)
    assert len({s.id for s in frame.strokes}) == len(frame.strokes)
    # They are drawn: the image differs from the one without them, along the hidden strokes.
    changed = np.abs(frame.image.astype(int) - plain.image.astype(int)).sum(axis=-1) > 30
    assert changed.any()
    points = np.concatenate([s.points for s in hidden])
    ys, xs = np.nonzero(changed)
    nearest = np.min(
        np.hypot(xs[:, None] - points[None, :, 0], ys[:, None] - points[None, :, 1]), 1
    )
    assert np.median(nearest) < 20
    assert frame.timings["hidden"] >= 0.0


def test_hidden_lines_go_to_their_own_dashed_svg_layer(gpu: ue.AdapterInfo) -> None:
    lines = ue.LineStyle(hidden_lines=True)
    frame = ue.Renderer(*SMALL).render_frame(cube_scene(lines=lines), cube_camera())
    svg = frame.to_svg()
    layer = svg.split('<g id="object-0-hidden"', 1)[1].split("</g>", 1)[0]
    hidden_ids = {s.id for s in frame.strokes if not s.visible}
    assert {f'id="stroke-{i}"' in layer for i in hidden_ids} == {True}
    assert 'stroke-dasharray="6 4"' in layer and 'stroke-opacity="0.6"' in layer
    assert "stroke-dasharray" not in svg.split('<g id="object-0-hidden"', 1)[0]


def _oracle():  # type: ignore[no-untyped-def]
    if not (ORACLE / "oracle.py").is_file():
        pytest.skip(f"the oracle is not at {ORACLE}")
    pytest.importorskip("scipy", reason="the oracle's scorer needs scipy")
    sys.path.insert(0, str(ORACLE))
    import oracle
    import score

    return oracle, score


def _hidden_scores(mesh, path, azimuth: float) -> tuple[float, float]:  # type: ignore[no-untyped-def]
    oracle, score = _oracle()
    width, height = 1280, 720
    truth = oracle.ground_truth(
        path, width, height, crease_deg=45.57, azimuth=azimuth, hidden=True, mesh=mesh
    )
    cam = truth["camera"]
    scene = ue.Scene()
    scene.add_mesh(
        mesh if mesh is not None else path,
        lines=ue.LineStyle(crease_angle_deg=45.57, hidden_lines=True),
    )
    camera = ue.Camera.look_at(
        cam["eye"],
        cam["centre"],
        (0, 1, 0),
        fov_y_deg=oracle.FOV_Y_DEG,
        near=cam["near"],
        far=cam["far"],
    )
    frame = ue.Renderer(width, height).render_frame(scene, camera)
    drawn = [s.points for s in frame.strokes if not s.visible]
    result = score.score(drawn, truth["mask"], tol_px=2.0)
    return result["precision"], result["recall"]


@pytest.mark.parametrize("azimuth", [0.0, 120.0, 240.0])
def test_hidden_strokes_of_the_cube_are_its_occluded_edges(
    gpu: ue.AdapterInfo, azimuth: float
) -> None:
    precision, recall = _hidden_scores(cube_arrays(), None, azimuth)
    assert precision >= 0.98 and recall >= 0.98


@pytest.mark.parametrize("azimuth", [0.0, 120.0, 240.0])
def test_hidden_strokes_of_the_teapot_match_a_ray_cast(gpu: ue.AdapterInfo, azimuth: float) -> None:
    precision, recall = _hidden_scores(None, str(get_model("teapot")), azimuth)
    # Recall is lower at the outline, where the reference pass's depth bias lets the first
    # pixels of an edge passing behind it show (BENCHMARKS.md).
    assert precision >= 0.98 and recall >= 0.94
