"""Scenes: adding meshes from every source, file loading, objects, lights, important edges."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import ukiyoe as ue
from conftest import cube_arrays, cube_camera, cube_scene, get_model

trimesh = pytest.importorskip("trimesh")


def _translation(x: float, y: float, z: float) -> np.ndarray:
    m = np.eye(4)
    m[:3, 3] = (x, y, z)
    return m


def test_add_mesh_from_arrays_mesh_and_trimesh() -> None:
    scene = ue.Scene()
    (a,) = scene.add_mesh(cube_arrays(), colour="#2b4c7e", name="a")
    (b,) = scene.add_mesh(a.mesh, transform=_translation(3, 0, 0))
    (c,) = scene.add_mesh(trimesh.creation.box(), fill=ue.Bokashi2())
    assert len(scene) == 3 and list(scene) == [a, b, c]
    assert b.mesh is a.mesh  # shared: uploaded once
    assert a.name == "a" and a.colour == pytest.approx((43 / 255, 76 / 255, 126 / 255))
    assert isinstance(a.fill, ue.Flat) and isinstance(c.fill, ue.Bokashi2)
    np.testing.assert_array_equal(b.transform, _translation(3, 0, 0))
    assert not b.transform.flags.writeable


@pytest.mark.parametrize("suffix", [".obj", ".ply", ".stl", ".off", ".glb"])
def test_every_supported_file_type_loads(tmp_path: Path, suffix: str) -> None:
    path = tmp_path / f"box{suffix}"
    trimesh.creation.box(extents=(1, 2, 3)).export(path)
    scene = ue.Scene()
    objects = scene.add_mesh(path)
    assert len(objects) == 1
    assert objects[0].mesh.triangle_count == 12 and objects[0].mesh.vertex_count == 8
    assert objects[0].name == "box"


def test_a_multi_geometry_file_becomes_objects_with_their_transforms(tmp_path: Path) -> None:
    source = trimesh.Scene()
    source.add_geometry(trimesh.creation.box(), node_name="left", transform=_translation(-2, 0, 0))
    source.add_geometry(
        trimesh.creation.icosphere(subdivisions=1),
        node_name="right",
        transform=_translation(2, 0, 0),
    )
    path = tmp_path / "two.glb"
    source.export(path)
    scene = ue.Scene()
    objects = scene.add_mesh(path, transform=_translation(0, 1, 0))
    assert len(objects) == 2
    counts = sorted(o.mesh.triangle_count for o in objects)
    assert counts == [12, 80]
    xs = sorted(float(o.transform[0, 3]) for o in objects)
    assert xs == pytest.approx([-2.0, 2.0])
    assert all(float(o.transform[1, 3]) == pytest.approx(1.0) for o in objects)
    centre, radius = scene.bounds()  # type: ignore[misc]
    assert centre[1] == pytest.approx(1.0, abs=1e-5) and radius > 2.0


def test_mesh_load_merges_parts(tmp_path: Path) -> None:
    source = trimesh.Scene()
    source.add_geometry(trimesh.creation.box(), node_name="a", transform=_translation(-2, 0, 0))
    source.add_geometry(trimesh.creation.box(), node_name="b", transform=_translation(2, 0, 0))
    path = tmp_path / "pair.glb"
    source.export(path)
    mesh = ue.Mesh.load(path)
    assert mesh.triangle_count == 24
    assert mesh.positions[:, 0].min() == pytest.approx(-2.5)


def test_file_errors(tmp_path: Path) -> None:
    with pytest.raises(FileNotFoundError, match="no such mesh file"):
        ue.Scene().add_mesh(tmp_path / "missing.obj")
    text = tmp_path / "model.txt"
    text.write_text("not a mesh")
    with pytest.raises(ValueError, match="unsupported mesh file type '.txt'"):
        ue.Scene().add_mesh(text)
    corrupt = tmp_path / "corrupt.glb"
    corrupt.write_bytes(b"glTF\x02\x00\x00\x00garbage")
    with pytest.raises(ValueError, match="corrupt.glb"):
        ue.Scene().add_mesh(corrupt)
    empty = tmp_path / "empty.obj"
    empty.write_text("# nothing here\n")
    with pytest.raises(ValueError, match="empty.obj"):
        ue.Scene().add_mesh(empty)


def test_bad_sources_and_attributes() -> None:
    with pytest.raises(ValueError, match="source must be"):
        ue.Scene().add_mesh(42)  # type: ignore[arg-type]
    (obj,) = cube_scene().objects
    with pytest.raises(ValueError, match="4x4"):
        obj.transform = np.eye(3)
    with pytest.raises(ValueError, match="finite"):
        obj.transform = np.full((4, 4), np.nan)
    with pytest.raises(ValueError, match="fill must be"):
        obj.fill = "flat"  # type: ignore[assignment]
    with pytest.raises(ValueError, match="lines must be"):
        obj.lines = None  # type: ignore[assignment]
    with pytest.raises(ValueError, match="colour"):
        obj.colour = (1, 2, 3)
    with pytest.raises(ValueError, match="mesh must be"):
        obj.mesh = cube_arrays()  # type: ignore[assignment]
    with pytest.raises(ValueError, match="transform"):
        ue.Scene().add_mesh(cube_arrays(), transform=np.zeros((2, 2)))
    # A singular transform is refused where it is set, not first by the core at render time.
    with pytest.raises(ValueError, match="invertible"):
        obj.transform = np.zeros((4, 4))
    np.testing.assert_array_equal(obj.transform, np.eye(4))


def test_lights(renderer: ue.Renderer) -> None:
    scene = cube_scene(fill=ue.Bokashi2())
    light = scene.lights[0]
    assert light.position == (-3.0, 5.0, 4.0) and light.strength is None
    # None: full strength at the scene centre, i.e. the squared distance to it (the core
    # works it out): the same picture as that strength given, another strength differs.
    given = cube_scene(fill=ue.Bokashi2())
    given.lights[0] = ue.Light((-3.0, 5.0, 4.0), 9 + 25 + 16)
    weaker = cube_scene(fill=ue.Bokashi2())
    weaker.lights[0] = ue.Light((-3.0, 5.0, 4.0), 10.0)
    default, same, other = (
        renderer.render_frame(s, cube_camera()).image for s in (scene, given, weaker)
    )
    assert np.array_equal(default, same) and not np.array_equal(default, other)
    assert scene.add_light((0, 1, 0), 2.5).strength == 2.5
    with pytest.raises(ValueError, match="light strength"):
        scene.add_light((0, 1, 0), -1)
    with pytest.raises(ValueError, match="light position"):
        scene.add_light((0, np.inf, 0))
    default = cube_scene().add_default_light()
    assert default.position[1] > 0
    with pytest.raises(ValueError, match="no visible objects"):
        ue.Scene().add_default_light()
    for _ in range(8):
        scene.add_light((1, 1, 1), 1.0)
    with pytest.raises(ValueError, match="lights"):
        ue._ukiyoe.validate_scene(scene._native())


def test_bounds_ignore_hidden_objects() -> None:
    scene = cube_scene()
    (far,) = scene.add_mesh(cube_arrays(), transform=_translation(10, 0, 0))
    _, radius = scene.bounds()  # type: ignore[misc]
    far.visible = False
    centre, small = scene.bounds()  # type: ignore[misc]
    assert small < radius
    np.testing.assert_allclose(centre, [0, 0, 0], atol=1e-6)
    scene.objects[0].visible = False
    assert scene.bounds() is None


def test_important_edges_of_a_cube() -> None:
    scene = cube_scene()
    (edges,) = scene.important_edges(cube_camera())
    assert edges.object == 0 and edges.id_offset == 0
    assert edges.ids.dtype == np.uint32 and edges.kinds.dtype == np.uint8
    assert list(edges.ids) == sorted(edges.ids)
    creases = (edges.kinds & ue.ObjectEdges.CREASE) != 0
    assert int(creases.sum()) == 12  # the 12 cube edges, not the 6 face diagonals
    assert not (edges.kinds & ue.ObjectEdges.BOUNDARY).any()
    silhouettes = (edges.kinds & ue.ObjectEdges.SILHOUETTE) != 0
    assert 3 <= int(silhouettes.sum()) <= 12
    assert not edges.ids.flags.writeable


def test_important_edge_switches_and_offsets() -> None:
    scene = cube_scene(lines=ue.LineStyle(creases=False, silhouettes=False))
    scene.add_mesh(cube_arrays(), transform=_translation(2, 0, 0))
    first, second = scene.important_edges(cube_camera())
    assert len(first.ids) == 0  # a closed cube has no boundaries
    assert second.id_offset == scene.objects[0].mesh.edge_count == 18
    scene.objects[1].visible = False
    _, hidden = scene.important_edges(cube_camera())
    assert hidden.id_offset == 18 and len(hidden.ids) == 0
    assert ue.stages.max_edge_id(scene) == 36


def test_open_meshes_have_boundaries() -> None:
    scene = ue.Scene()
    scene.add_mesh(([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], [[0, 1, 2], [0, 2, 3]]))
    (edges,) = scene.important_edges(ue.Camera.look_at((0.5, 0.5, 3), (0.5, 0.5, 0)))
    boundary = (edges.kinds & ue.ObjectEdges.BOUNDARY) != 0
    assert int(boundary.sum()) == 4 and len(edges.ids) == 4


def test_shared_teapot_loads_with_the_papers_triangle_count() -> None:
    scene = ue.Scene()
    (teapot,) = scene.add_mesh(get_model("teapot"))
    assert teapot.mesh.triangle_count + teapot.mesh.dropped_degenerate == 6320
    (edges,) = scene.important_edges(ue.Camera.fit(scene))
    assert (edges.kinds & ue.ObjectEdges.BOUNDARY).any()  # open at the lid and spout


def test_a_frame_draws_what_each_object_is_now_however_often_it_was_drawn(
    renderer: ue.Renderer,
) -> None:
    # The core reads a native copy of each object's mesh and styles, kept between frames:
    # setting any of them must reach the next frame, as if the object were new.
    scene = cube_scene()
    camera = cube_camera()
    obj = scene.objects[0]

    def drawn() -> tuple[np.ndarray, tuple[ue.Stroke, ...]]:
        renderer.reset()
        frame = renderer.render_frame(scene, camera)
        return frame.image, frame.strokes

    def fresh() -> tuple[np.ndarray, tuple[ue.Stroke, ...]]:
        copy = ue.Scene()
        copy.add_mesh(
            obj.mesh,
            colour=obj.colour,
            fill=obj.fill,
            noise=obj.noise,
            lines=obj.lines,
            transform=obj.transform,
            visible=obj.visible,
        )
        copy.lights = list(scene.lights)
        renderer.reset()
        frame = renderer.render_frame(copy, camera)
        return frame.image, frame.strokes

    first_image, first_strokes = drawn()
    changes = [
        ("lines", ue.LineStyle(stroke_width_px=6.0, ink=(0.6, 0.1, 0.1))),
        ("colour", (0.2, 0.6, 0.3)),
        ("fill", ue.Bokashi2()),
        ("noise", ue.Noise(strength=0.0)),
        ("mesh", ue.Mesh(*cube_arrays(1.5))),
        ("transform", np.diag([1.0, 2.0, 1.0, 1.0])),
        ("visible", False),
    ]
    for name, value in changes:
        setattr(obj, name, value)
        image, strokes = drawn()
        expected_image, expected_strokes = fresh()
        assert np.array_equal(image, expected_image), name
        assert strokes == expected_strokes, name
    assert not np.array_equal(image, first_image) and strokes != first_strokes
    assert strokes == ()
