"""Cameras: construction, framing, projection (by the core) and bad views."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import ukiyoe as ue
from conftest import cube_arrays, cube_scene


def test_look_at_round_trip() -> None:
    camera = ue.Camera.look_at((0, 0, 5), (0, 0, 0), fov_y_deg=50)
    assert camera.eye == (0.0, 0.0, 5.0) and camera.size == 50.0
    assert camera.projection is ue.Projection.PERSPECTIVE
    assert camera.near == pytest.approx(5e-3) and camera.far == pytest.approx(5e3)
    assert dataclasses.replace(camera, size=20.0).size == 20.0
    with pytest.raises(dataclasses.FrozenInstanceError):
        camera.size = 10.0  # type: ignore[misc]


def test_target_projects_to_the_image_centre_with_y_down() -> None:
    camera = ue.Camera.look_at((0, 0, 5), (0, 0, 0), fov_y_deg=90)
    points = camera.project([[0, 0, 0], [0, 1, 0], [1, 0, 0]], 100, 50)
    assert points.shape == (3, 3) and points.dtype == np.float32
    np.testing.assert_allclose(points[0, :2], [50.0, 25.0], atol=1e-4)
    assert points[1, 1] < 25.0  # world up is image up: smaller y
    assert points[2, 0] > 50.0
    assert 0.0 < points[0, 2] < 1.0


def test_points_outside_the_depth_range_are_nan() -> None:
    camera = ue.Camera.look_at((0, 0, 5), (0, 0, 0), near=1, far=10)
    points = camera.project([[0, 0, 6], [0, 0, -20], [0, 0, 0]], 64, 64)
    assert np.isnan(points[:2]).all()
    assert np.isfinite(points[2]).all()


def test_projection_follows_the_object_transform() -> None:
    camera = ue.Camera.look_at((0, 0, 5), (0, 0, 0))
    moved = np.eye(4)
    moved[:3, 3] = (1.0, 0.0, 0.0)
    a = camera.project([[1, 0, 0]], 64, 64)
    b = camera.project([[0, 0, 0]], 64, 64, transform=moved)
    np.testing.assert_allclose(a, b, atol=1e-5)


def test_fit_frames_the_whole_scene() -> None:
    scene = cube_scene()
    for azimuth, elevation in [(0, 0), (30, 20), (200, -40), (90, 80)]:
        camera = ue.Camera.fit(scene, azimuth, elevation, aspect=16 / 9)
        corners = cube_arrays()[0]
        pixels = camera.project(corners, 160, 90)
        assert np.isfinite(pixels).all()
        assert (pixels[:, 0] > 0).all() and (pixels[:, 0] < 160).all()
        assert (pixels[:, 1] > 0).all() and (pixels[:, 1] < 90).all()
    ortho = ue.Camera.fit(scene, projection=ue.Projection.ORTHOGRAPHIC)
    assert ortho.projection is ue.Projection.ORTHOGRAPHIC and ortho.size > 1.0


def test_orthographic_camera() -> None:
    camera = ue.Camera.orthographic((0, 0, 10), height=4.0)
    points = camera.project([[0, 1, 0], [0, 1, -5]], 100, 100)
    # Parallel projection: depth does not move a point in the image.
    np.testing.assert_allclose(points[0, :2], points[1, :2], atol=1e-4)
    np.testing.assert_allclose(points[0, 1], 25.0, atol=1e-3)


@pytest.mark.parametrize(
    ("make", "message"),
    [
        (lambda: ue.Camera.look_at((1, 2, 3), (1, 2, 3)), "eye must differ from target"),
        (lambda: ue.Camera((1, 2, 3), (1, 2, 3)), "eye"),
        (lambda: ue.Camera.look_at((0, 5, 0), (0, 0, 0), up=(0, 1, 0)), "up"),
        (lambda: ue.Camera.look_at((0, 0, 5), fov_y_deg=0), "fov_y_deg"),
        (lambda: ue.Camera.look_at((0, 0, 5), fov_y_deg=179), "fov_y_deg"),
        (lambda: ue.Camera.look_at((0, 0, 5), near=2, far=1), "far"),
        (lambda: ue.Camera.look_at((0, 0, 5), near=-1), "near"),
        (lambda: ue.Camera.look_at((0, 0, np.nan)), "finite"),
        (lambda: ue.Camera.look_at((0, 0)), "3 numbers"),
        (lambda: ue.Camera.orthographic((0, 0, 5), height=0), "height"),
        (lambda: ue.Camera.fit(ue.Scene()), "no visible objects"),
        (lambda: ue.Camera.fit(cube_scene(), elevation_deg=90), "elevation_deg"),
        (lambda: ue.Camera.fit(cube_scene(), aspect=0), "aspect"),
        (lambda: ue.Camera.look_at((0, 0, 5)).project([[0, 0, 0]], 0, 10), "width"),
        (lambda: ue.Camera.look_at((0, 0, 5)).project([[0, 0]], 10, 10), r"\(n, 3\)"),
    ],
)
def test_bad_cameras_raise_value_error(make: object, message: str) -> None:
    with pytest.raises(ValueError, match=message):
        make()  # type: ignore[operator]
