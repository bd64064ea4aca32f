"""Meshes: welding, counts, derived arrays, and every kind of bad input."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import ukiyoe as ue
from conftest import cube_arrays


def test_cube_counts_and_bounds() -> None:
    mesh = ue.Mesh(*cube_arrays(2.0))
    assert (mesh.vertex_count, mesh.triangle_count, mesh.edge_count) == (8, 12, 18)
    assert mesh.dropped_degenerate == 0
    np.testing.assert_allclose(mesh.centre, [0.0, 0.0, 0.0], atol=1e-6)
    assert mesh.radius == pytest.approx(np.sqrt(3.0), rel=1e-6)


def test_split_vertices_are_welded() -> None:
    positions, faces = cube_arrays()
    # One vertex per corner of every triangle, as files with per-face normals store them.
    split = positions[faces.ravel()]
    mesh = ue.Mesh(split, np.arange(len(split)).reshape(-1, 3))
    assert (mesh.vertex_count, mesh.edge_count) == (8, 18)


def test_degenerate_triangles_are_dropped_and_counted() -> None:
    positions, faces = cube_arrays()
    faces = np.concatenate([faces, [[0, 0, 1], [0, 1, 1]]])
    mesh = ue.Mesh(positions, faces)
    assert mesh.triangle_count == 12
    assert mesh.dropped_degenerate == 2


@pytest.mark.parametrize(
    ("positions_dtype", "faces_dtype"),
    [(np.float32, np.uint32), (np.float64, np.int64), (np.float64, np.int32), (np.int64, np.int64)],
)
def test_accepted_dtypes(positions_dtype: type, faces_dtype: type) -> None:
    positions, faces = cube_arrays(2.0)
    mesh = ue.Mesh(positions.astype(positions_dtype), faces.astype(faces_dtype))
    assert mesh.triangle_count == 12


def test_derived_arrays_are_read_only_with_documented_shapes() -> None:
    mesh = ue.Mesh(*cube_arrays())
    assert mesh.positions.shape == (8, 3) and mesh.positions.dtype == np.float32
    assert mesh.triangles.shape == (12, 3) and mesh.triangles.dtype == np.uint32
    assert mesh.face_normals.shape == (12, 3) and mesh.face_normals.dtype == np.float32
    np.testing.assert_allclose(np.linalg.norm(mesh.face_normals, axis=1), 1.0, rtol=1e-6)
    for array in (mesh.positions, mesh.triangles, mesh.face_normals, mesh.centre):
        assert not array.flags.writeable
        with pytest.raises(ValueError):
            array[0] = 0
    # Cached: the same object each time.
    assert mesh.positions is mesh.positions


def test_round_trip_through_positions_and_triangles() -> None:
    mesh = ue.Mesh(*cube_arrays())
    again = ue.Mesh(mesh.positions, mesh.triangles)
    assert (again.vertex_count, again.triangle_count, again.edge_count) == (8, 12, 18)
    np.testing.assert_array_equal(again.positions, mesh.positions)
    assert again.id != mesh.id


def test_from_trimesh() -> None:
    trimesh = pytest.importorskip("trimesh")
    box = trimesh.creation.box(extents=(1.0, 2.0, 3.0))
    mesh = ue.Mesh.from_trimesh(box)
    assert (mesh.vertex_count, mesh.triangle_count) == (8, 12)
    assert mesh.radius == pytest.approx(np.sqrt(1 + 4 + 9) / 2, rel=1e-5)


@pytest.mark.parametrize(
    ("positions", "faces", "message"),
    [
        ([[0, 0, np.nan], [1, 0, 0], [0, 1, 0]], [[0, 1, 2]], "finite"),
        ([[0, 0, np.inf], [1, 0, 0], [0, 1, 0]], [[0, 1, 2]], "finite"),
        ([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 1, 3]], "index 3"),
        ([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 1, -1]], "index -1"),
        (np.zeros((0, 3)), np.zeros((0, 3), dtype=int), "no vertices"),
        ([[0, 0, 0], [1, 0, 0], [0, 1, 0]], np.zeros((0, 3), dtype=int), "no triangles"),
        ([[0, 0], [1, 0], [0, 1]], [[0, 1, 2]], r"\(n, 3\) float, got \(3, 2\)"),
        ([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 1]], r"\(m, 3\) int, got \(1, 2\)"),
        ([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0.0, 1.0, 2.0]], r"\(m, 3\) int, got \(1, 3\) float"),
        ([["a", "b", "c"]], [[0, 0, 0]], "float"),
        ([[0, 0, 0], [1, 0, 0], [2, 0, 0]], [[0, 1, 2]], "degenerate"),
    ],
)
def test_bad_meshes_raise_value_error(positions: object, faces: object, message: str) -> None:
    with pytest.raises(ValueError, match=message):
        ue.Mesh(positions, faces)


def test_native_mesh_checks_shape_and_contiguity() -> None:
    native = ue._ukiyoe.Mesh
    positions = np.zeros((4, 3), dtype=np.float32)
    with pytest.raises(ValueError, match=r"faces must be \(m, 3\) uint32"):
        native(positions, np.zeros((1, 2), dtype=np.uint32))
    with pytest.raises(ValueError, match="contiguous"):
        native(np.zeros((3, 6), dtype=np.float32)[:, ::2], np.array([[0, 1, 2]], np.uint32))
    with pytest.raises(TypeError):
        native(positions.astype(np.float64), np.array([[0, 1, 2]], np.uint32))


def _strokes_and_edges(mesh: ue.Mesh, size: tuple[int, int] = (160, 120)) -> tuple[int, int]:
    scene = ue.Scene()
    scene.add_mesh(mesh)
    renderer = ue.Renderer(*size)
    camera = ue.Camera.fit(scene, 30, 20, renderer.aspect)
    frame = renderer.render_frame(scene, camera)
    (edges,) = scene.important_edges(camera)
    return len(frame.strokes), len(edges.ids)


def test_duplicate_and_flipped_faces_are_repaired_on_load(gpu: ue.AdapterInfo) -> None:
    positions, faces = cube_arrays()
    clean = ue.Mesh(positions, faces)
    # A third of the faces again, one in another vertex order and one wound the other way.
    doubled = np.concatenate([faces, faces[::3], np.roll(faces[:1], 1, axis=1), faces[1:2, ::-1]])
    duplicated = ue.Mesh(positions, doubled)
    assert duplicated.duplicate_faces == len(doubled) - len(faces)
    assert duplicated.triangle_count == clean.triangle_count
    flipped = faces.copy()
    flipped[::2] = flipped[::2, ::-1]
    mixed = ue.Mesh(positions, flipped)
    assert mixed.flipped_faces == len(faces) // 2
    assert np.allclose(mixed.face_normals, clean.face_normals)
    inside_out = ue.Mesh(positions, faces[:, ::-1])
    assert inside_out.flipped_faces == len(faces)
    assert np.allclose(inside_out.face_normals, clean.face_normals)
    assert "duplicate_faces=" in repr(duplicated) and "flipped_faces=" in repr(mixed)
    drawn = _strokes_and_edges(clean)
    for repaired in (duplicated, mixed, inside_out):
        assert repaired.non_orientable_parts == 0
        assert _strokes_and_edges(repaired) == drawn


def test_a_moebius_strip_draws_its_outline_only() -> None:
    # A strip of 12 quads round a circle with a half twist: one boundary loop, no creases at
    # the seam where the winding cannot agree.
    n = 12
    points = []
    for k in range(n):
        a = 2 * np.pi * k / n
        twist = a / 2
        for side in (-0.3, 0.3):
            r = 1 + side * np.cos(twist)
            points.append([r * np.cos(a), r * np.sin(a), side * np.sin(twist)])
    faces = []
    for k in range(n):
        a, b = 2 * k, 2 * k + 1
        c, d = (2 * (k + 1), 2 * (k + 1) + 1) if k + 1 < n else (1, 0)
        faces += [[a, b, c], [b, d, c]]
    strip = ue.Mesh(np.array(points), np.array(faces))
    assert strip.non_orientable_parts == 1
    scene = ue.Scene()
    (obj,) = scene.add_mesh(strip)
    obj.lines = dataclasses.replace(obj.lines, silhouettes=False)
    (edges,) = scene.important_edges(ue.Camera.fit(scene, 30, 20, 4 / 3))
    kinds = edges.kinds.tolist()
    # The boundary (2n edges) and nothing across the seam or the smooth twist.
    assert len(kinds) == 2 * n
