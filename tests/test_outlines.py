"""Outlines of dense, scanned meshes are drawn whole: pieces of a folding contour that meet on
screen are one stroke (``crates/ukiyoe-core/src/join.rs``)."""

from __future__ import annotations

import hidden_fidelity
import numpy as np
import pytest
import ukiyoe as ue
from conftest import get_model

SIZE = (640, 360)
AZIMUTHS = (0.0, 120.0, 240.0)


def _oracle():  # type: ignore[no-untyped-def]
    if not (hidden_fidelity.ORACLE / "oracle.py").is_file():
        pytest.skip(f"the oracle is not at {hidden_fidelity.ORACLE}")
    pytest.importorskip("scipy", reason="the oracle's scorer needs scipy")
    return hidden_fidelity.oracle_modules()


def _outline(frame: ue.Frame) -> list[ue.Stroke]:
    return [s for s in frame.strokes if s.kind == "silhouette"]


def test_the_bunnys_outline_is_long_strokes_with_few_gaps(gpu: ue.AdapterInfo) -> None:
    oracle, score = _oracle()
    path = str(get_model("stanford-bunny"))
    verts, _ = oracle.load_obj(path)
    scene = ue.Scene()
    scene.add_mesh(path, lines=ue.LineStyle(crease_angle_deg=hidden_fidelity.CREASE_DEG))
    renderer = ue.Renderer(*SIZE, coherent=False)
    gaps, recalls, lengths = 0, [], []
    for azimuth in AZIMUTHS:
        truth = oracle.ground_truth(
            path, *SIZE, crease_deg=hidden_fidelity.CREASE_DEG, azimuth=azimuth
        )
        camera = hidden_fidelity.oracle_camera(oracle.camera(verts, *SIZE, azimuth=azimuth))
        frame = renderer.render_frame(scene, camera)
        drawn = [s.points for s in frame.strokes]
        gaps += score.gaps(drawn, truth["masks"]["silhouette"])["gaps"]
        recalls.append(score.score(drawn, truth["mask"])["recall"])
        lengths += [s.length_px for s in _outline(frame)]
    # Before the image-space join: 20 gaps, recall 0.948-0.986, outline strokes of median 11 px.
    assert gaps <= 8, gaps
    assert min(recalls) >= 0.955, recalls
    assert np.median(lengths) >= 15.0, np.median(lengths)
