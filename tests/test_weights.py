"""Stroke weight: width by depth, the taper's lengths and curve, a minimum width."""

from __future__ import annotations

import numpy as np
import pytest
import ukiyoe as ue
from conftest import SMALL, cube_camera, cube_scene


def _receding_strip() -> ue.Scene:
    """A long thin strip running away from the camera along -z: its two long boundary edges
    go from near to far."""
    positions = np.array([[-0.1, 0, 0], [0.1, 0, 0], [-0.1, 0, -8], [0.1, 0, -8]], float)
    scene = ue.Scene()
    lines = ue.LineStyle(depth_width_factors=(2.0, 0.5))
    scene.add_mesh((positions, np.array([[0, 1, 3], [0, 3, 2]])), lines=lines)
    return scene


def test_nearer_points_of_a_stroke_are_wider(gpu: ue.AdapterInfo) -> None:
    scene = _receding_strip()
    camera = ue.Camera.look_at((0, 1.0, 2.0), (0, 0, -4))
    frame = ue.Renderer(*SMALL).render_frame(scene, camera)
    long = max(frame.strokes, key=lambda s: np.ptp(s.points[:, 1]))
    assert long.widths_px is not None and len(long.widths_px) == len(long.points)
    # Image y grows downwards, towards the camera: the lowest point is the nearest.
    near, far = np.argmax(long.points[:, 1]), np.argmin(long.points[:, 1])
    base = ue.LineStyle().stroke_width_px
    assert long.widths_px[near] > long.widths_px[far]
    assert base * 0.5 - 1e-4 <= long.widths_px.min() and long.widths_px.max() <= base * 2.0 + 1e-4
    # Off by default: one width per stroke.
    plain = ue.Scene()
    plain.add_mesh(scene.objects[0].mesh)
    assert all(s.widths_px is None for s in ue.Renderer(*SMALL).render_frame(plain, camera).strokes)


def _ink(lines: ue.LineStyle) -> int:
    frame = ue.Renderer(*SMALL).render_frame(cube_scene(lines=lines), cube_camera())
    return int((frame.image[..., :3].astype(int).sum(axis=-1) < 200).sum())


def test_the_taper_and_minimum_width_change_the_ink_at_the_ends(gpu: ue.AdapterInfo) -> None:
    default = _ink(ue.LineStyle())
    # No taper at all (a minimum as wide as the stroke): more ink; long tapers: less.
    assert _ink(ue.LineStyle(min_width_px=3.0)) > default
    assert _ink(ue.LineStyle(taper_start_px=60, taper_end_px=60)) < default
    # A straight wedge leaves less ink near the tips than the default square-root curve.
    assert _ink(ue.LineStyle(taper_start_px=30, taper_end_px=30, taper_curve=2.0)) < _ink(
        ue.LineStyle(taper_start_px=30, taper_end_px=30)
    )


@pytest.mark.parametrize(
    ("options", "name"),
    [
        ({"depth_width_factors": (1.0, 20.0)}, "depth_width_factors"),
        ({"depth_width_factors": (1.0,)}, "depth_width_factors"),
        ({"taper_curve": 0.0}, "taper_curve"),
        ({"taper_start_px": -1.0}, "taper_start_px"),
        ({"min_width_px": 2000.0}, "min_width_px"),
    ],
)
def test_bad_weights_are_refused_by_name(options: dict[str, object], name: str) -> None:
    with pytest.raises(ValueError, match=name):
        ue.LineStyle(**options)  # type: ignore[arg-type]
