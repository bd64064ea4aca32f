"""Ukiyo-e projections: oblique parallel cameras."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import ukiyoe as ue
from conftest import SMALL, cube_arrays, get_model

W, H = SMALL


def _oblique(angle_deg: float = 30.0, depth_scale: float = 0.5) -> ue.Camera:
    return ue.Camera.oblique(
        (3.0, 2.5, 4.0), (0, 0, 0), height=3.0, angle_deg=angle_deg, depth_scale=depth_scale
    )


def _axes(camera: ue.Camera) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The camera's forward, right and up, as the core's view matrix has them."""
    forward = np.subtract(camera.target, camera.eye)
    forward /= np.linalg.norm(forward)
    right = np.cross(forward, camera.up)
    right /= np.linalg.norm(right)
    return forward, right, np.cross(right, forward)


def test_parallel_world_lines_stay_parallel_and_depth_recedes_at_the_angle() -> None:
    camera = _oblique(angle_deg=30.0, depth_scale=0.5)
    for direction in np.eye(3):
        starts = np.array([[0, 0, 0], [1, -0.5, 0.3], [-0.7, 0.4, -0.9]], float)
        ends = starts + direction
        a = camera.project(starts, W, H)[:, :2]
        b = camera.project(ends, W, H)[:, :2]
        screen = b - a
        assert np.allclose(screen, screen[0], atol=1e-3), direction
    # A point one unit deeper along the view moves half a unit at 30° (y up on screen).
    forward, _, _ = _axes(camera)
    px_per_unit = H / camera.size
    a, b = camera.project(np.array([[0, 0, 0], forward]), W, H)[:, :2]
    moved = (b - a) * np.array([1, -1]) / px_per_unit
    expected = 0.5 * np.array([np.cos(np.radians(30)), np.sin(np.radians(30))])
    assert np.allclose(moved, expected, atol=1e-3)


def test_an_oblique_camera_without_depth_is_the_orthographic_one(gpu: ue.AdapterInfo) -> None:
    flat = _oblique(depth_scale=0.0)
    orthographic = ue.Camera.orthographic(flat.eye, flat.target, height=flat.size)
    scene = ue.Scene()
    scene.add_mesh(cube_arrays())
    renderer = ue.Renderer(*SMALL)
    a = renderer.render_frame(scene, flat)
    b = ue.Renderer(*SMALL).render_frame(scene, orthographic)
    assert np.array_equal(a.image, b.image)


def _segments_points(segments: list[np.ndarray], step: float = 0.5) -> np.ndarray:
    out = []
    for seg in segments:
        for p, q in zip(seg[:-1], seg[1:]):
            n = max(int(np.linalg.norm(q - p) / step), 1)
            out.append(p + (q - p) * np.linspace(0, 1, n + 1)[:, None])
    return np.concatenate(out)


def test_the_cube_draws_the_edges_its_oblique_view_shows(gpu: ue.AdapterInfo) -> None:
    camera = _oblique(angle_deg=40.0, depth_scale=0.6)
    positions, faces = cube_arrays()
    scene = ue.Scene()
    scene.add_mesh((positions, faces))
    frame = ue.Renderer(*SMALL).render_frame(scene, camera)
    # The view direction of the oblique projection: forward, tilted against the receding axis.
    forward, right, up = _axes(camera)
    k = camera.depth_scale * np.array([np.cos(np.radians(40)), np.sin(np.radians(40))])
    view = forward - k[0] * right - k[1] * up
    # A convex solid under a parallel projection shows the edges of its faces that face the
    # view; the cube's faces are the quads of its triangle pairs.
    normals = np.cross(
        positions[faces[:, 1]] - positions[faces[:, 0]],
        positions[faces[:, 2]] - positions[faces[:, 0]],
    )
    edges = set()
    for face, n in zip(faces, normals):
        if n @ view < 0:
            for i in range(3):
                a, b = sorted((face[i], face[(i + 1) % 3]))
                # Diagonals of the square faces are not edges of the cube.
                if np.count_nonzero(positions[a] != positions[b]) == 1:
                    edges.add((a, b))
    truth = [camera.project(positions[list(e)], W, H)[:, :2] for e in edges]
    truth_points = _segments_points(truth)
    drawn = _segments_points([s.points for s in frame.strokes])
    gap = np.linalg.norm(truth_points[:, None] - drawn[None], axis=-1)
    assert (gap.min(axis=1) <= 2.0).mean() >= 0.98  # recall
    assert (gap.min(axis=0) <= 2.0).mean() >= 0.98  # precision


def test_a_fitted_oblique_camera_frames_the_scene() -> None:
    scene = ue.Scene()
    scene.add_mesh(cube_arrays())
    camera = ue.Camera.fit(scene, 30, 30, W / H, projection=ue.Projection.OBLIQUE)
    assert camera.projection is ue.Projection.OBLIQUE
    corners = camera.project(cube_arrays()[0], W, H)
    assert (corners[:, 0] > 0).all() and (corners[:, 0] < W).all()
    assert (corners[:, 1] > 0).all() and (corners[:, 1] < H).all()


@pytest.mark.parametrize(
    ("options", "name"),
    [({"angle_deg": 400.0}, "angle_deg"), ({"depth_scale": -1.0}, "depth_scale")],
)
def test_bad_oblique_parameters_are_refused_by_name(options: dict[str, float], name: str) -> None:
    with pytest.raises(ValueError, match=name):
        ue.Camera.oblique((3, 2, 4), height=3.0, **options)


def _reverse(strength: float) -> ue.Camera:
    return ue.Camera.reverse_perspective((3.0, 2.5, 4.0), (0, 0, 0), height=3.0, strength=strength)


def test_reverse_perspective_draws_farther_things_larger() -> None:
    camera = _reverse(0.5)
    forward, right, _ = _axes(camera)
    lengths = []
    for depth in (-1.0, 0.0, 1.0):
        centre = forward * depth
        a, b = camera.project(np.array([centre, centre + right]), W, H)[:, :2]
        lengths.append(np.linalg.norm(b - a))
    assert lengths[0] < lengths[1] < lengths[2]
    # At the target's depth it shows what the parallel camera shows; a unit deeper it is
    # 1 / (1 - s / d) times as large.
    d = np.linalg.norm(np.subtract(camera.eye, camera.target))
    assert lengths[1] == pytest.approx(H / camera.size, rel=1e-4)
    assert lengths[2] / lengths[1] == pytest.approx(1 / (1 - 0.5 / d), rel=1e-4)


def test_reverse_perspective_of_strength_0_is_the_parallel_camera(gpu: ue.AdapterInfo) -> None:
    flat = _reverse(0.0)
    orthographic = ue.Camera.orthographic(flat.eye, flat.target, height=flat.size)
    scene = ue.Scene()
    scene.add_mesh(cube_arrays())
    a = ue.Renderer(*SMALL).render_frame(scene, flat)
    b = ue.Renderer(*SMALL).render_frame(scene, dataclasses.replace(orthographic, far=flat.far))
    assert np.array_equal(a.image, b.image)


def test_the_cube_in_reverse_perspective_draws_the_faces_seen_from_its_far_centre(
    gpu: ue.AdapterInfo,
) -> None:
    camera = _reverse(0.6)
    positions, faces = cube_arrays()
    scene = ue.Scene()
    scene.add_mesh((positions, faces))
    frame = ue.Renderer(*SMALL).render_frame(scene, camera)
    forward, _, _ = _axes(camera)
    d = np.linalg.norm(np.subtract(camera.eye, camera.target))
    centre = np.asarray(camera.eye) + forward * d * (1 + 1 / 0.6)
    # Lines of sight run from the viewer to the far centre: a face is seen when it faces away
    # from the centre.
    normals = np.cross(
        positions[faces[:, 1]] - positions[faces[:, 0]],
        positions[faces[:, 2]] - positions[faces[:, 0]],
    )
    edges = set()
    for face, n in zip(faces, normals):
        if n @ (positions[face[0]] - centre) > 0:
            for i in range(3):
                a, b = sorted((face[i], face[(i + 1) % 3]))
                if np.count_nonzero(positions[a] != positions[b]) == 1:
                    edges.add((a, b))
    truth = _segments_points([camera.project(positions[list(e)], W, H)[:, :2] for e in edges])
    drawn = _segments_points([s.points for s in frame.strokes])
    gap = np.linalg.norm(truth[:, None] - drawn[None], axis=-1)
    assert (gap.min(axis=1) <= 2.0).mean() >= 0.98
    assert (gap.min(axis=0) <= 2.0).mean() >= 0.98


@pytest.mark.parametrize(
    ("options", "name"),
    [({"strength": 1.5}, "strength"), ({"strength": 0.5, "far": 100.0}, "far")],
)
def test_bad_reverse_perspectives_are_refused_by_name(options: dict[str, float], name: str) -> None:
    with pytest.raises(ValueError, match=name):
        ue.Camera.reverse_perspective((3, 2, 4), height=3.0, **options)


@pytest.mark.parametrize("kind", ["oblique", "reverse"])
def test_the_teapots_strokes_match_a_ray_cast_of_its_feature_edges(
    gpu: ue.AdapterInfo, kind: str
) -> None:
    scipy_ndimage = pytest.importorskip("scipy.ndimage", reason="scoring needs scipy")
    from raycast import visible_mask

    scene = ue.Scene()
    scene.add_mesh(get_model("teapot"), lines=ue.LineStyle(crease_angle_deg=45.57))
    width, height = 960, 540
    projection = ue.Projection.OBLIQUE if kind == "oblique" else ue.Projection.REVERSE
    camera = ue.Camera.fit(scene, 30, 25, width / height, projection=projection)
    frame = ue.Renderer(width, height).render_frame(scene, camera)
    truth = visible_mask(scene.objects[0].mesh, camera, width, height, crease_deg=45.57)
    drawn = np.zeros_like(truth)
    points = _segments_points([s.points for s in frame.strokes], step=0.25)
    x, y = np.floor(points).astype(int).T
    keep = (x >= 0) & (x < width) & (y >= 0) & (y < height)
    drawn[y[keep], x[keep]] = True
    to_truth = scipy_ndimage.distance_transform_edt(~truth)
    to_drawn = scipy_ndimage.distance_transform_edt(~drawn)
    precision = (to_truth[drawn] <= 2.0).mean()
    recall = (to_drawn[truth] <= 2.0).mean()
    assert precision >= 0.98 and recall >= 0.98, (precision, recall)
