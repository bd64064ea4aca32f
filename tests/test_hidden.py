"""Hidden lines: the occluded parts of important edges as dashed strokes of their own."""

from __future__ import annotations

import hidden_fidelity
import numpy as np
import pytest
import ukiyoe as ue
from conftest import SMALL, cube_arrays, cube_camera, cube_scene, get_model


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


def _scores(path: str | None, azimuth: float, mesh: object = None) -> hidden_fidelity.HiddenScore:
    if not (hidden_fidelity.ORACLE / "oracle.py").is_file():
        pytest.skip(f"the oracle is not at {hidden_fidelity.ORACLE}")
    pytest.importorskip("scipy", reason="the oracle's scorer needs scipy")
    return hidden_fidelity.hidden_score(path, azimuth, mesh)


@pytest.mark.parametrize("azimuth", [0.0, 120.0, 240.0])
def test_hidden_strokes_of_the_cube_are_its_occluded_edges(
    gpu: ue.AdapterInfo, azimuth: float
) -> None:
    s = _scores(None, azimuth, cube_arrays())
    assert s.precision >= 0.98 and s.recall >= 0.98


@pytest.mark.parametrize(("model", "azimuth"), [("teapot", 0.0), ("teapot", 120.0), ("spot", 0.0)])
def test_hidden_strokes_match_a_ray_cast(gpu: ue.AdapterInfo, model: str, azimuth: float) -> None:
    s = _scores(str(get_model(model)), azimuth)
    assert s.precision >= 0.98 and s.separable_recall >= 0.98
    # What recall misses runs under visible lines (within the tolerance of one), where the id
    # image holds the visible edge: spot at 0 degrees is the lowest of the benchmark (0.93).
    assert s.recall >= 0.92
