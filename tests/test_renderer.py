"""The renderer on a GPU (lavapipe in CI): frames, the stand-alone passes, options, errors,
determinism and threads."""

from __future__ import annotations

import os
import subprocess
import sys
import threading
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
import ukiyoe as ue
from conftest import EXPECT_LAVAPIPE, REQUIRE_GPU, SMALL, cube_arrays, cube_camera, cube_scene


def _translation(x: float, y: float, z: float) -> np.ndarray:
    m = np.eye(4)
    m[:3, 3] = (x, y, z)
    return m


def test_that_we_are_on_lavapipe(gpu: ue.AdapterInfo) -> None:
    """In CI (both variables set) the suite must run on Mesa's software rasteriser."""
    if not (REQUIRE_GPU and EXPECT_LAVAPIPE):
        pytest.skip("set UKIYOE_REQUIRE_GPU=1 and UKIYOE_EXPECT_LAVAPIPE=1 to check the adapter")
    name = gpu.name.lower()
    assert "llvmpipe" in name or "lavapipe" in name, f"expected lavapipe, got {gpu}"
    assert gpu.is_software


def test_adapter_info(renderer: ue.Renderer, gpu: ue.AdapterInfo) -> None:
    info = renderer.adapter
    assert info == gpu
    assert info.name and info.backend and info.max_texture_side >= 2048
    assert info.max_buffer_bytes >= 1 << 28
    adapters = ue.list_adapters()
    assert any(info.name in a for a in adapters)


def test_frame_round_trip(renderer: ue.Renderer) -> None:
    scene = cube_scene()
    frame = renderer.render_frame(scene, cube_camera())
    width, height = SMALL
    assert frame.image.shape == (height, width, 4) and frame.image.dtype == np.uint8
    assert not frame.image.flags.writeable
    assert frame.ids is None
    assert set(frame.timings) == set(ue.STAGES)
    assert all(v >= 0.0 for v in frame.timings.values())
    assert frame.timings["total"] >= frame.timings["reference"]
    assert len(frame.strokes) > 0
    lines = scene.objects[0].lines
    for stroke in frame.strokes:
        assert stroke.object == 0 and stroke.width_px == lines.stroke_width_px
        assert stroke.ink == lines.ink
        assert stroke.points.dtype == np.float32 and stroke.points.shape[1] == 2
        assert stroke.edges.dtype == np.uint32 and len(stroke.edges) >= 1
        arrays = (stroke.points, stroke.edges, stroke.edge_arc_px, stroke.edge_kinds)
        assert not any(a.flags.writeable for a in arrays)
        with pytest.raises(ValueError, match="read-only"):
            stroke.edges[0] = 0
        assert (stroke.points >= 0).all()
        assert (stroke.points[:, 0] <= width).all() and (stroke.points[:, 1] <= height).all()
    # Each edge is in at most one stroke.
    edges = np.concatenate([s.edges for s in frame.strokes])
    assert len(np.unique(edges)) == len(edges)
    # The print is not blank: paper, colour and ink all show.
    assert len(np.unique(frame.image[..., :3].reshape(-1, 3), axis=0)) > 50
    assert frame.image[..., :3].min() < 60  # ink


def test_the_cube_is_drawn_in_its_colour(renderer: ue.Renderer) -> None:
    red = cube_scene(colour=(0.9, 0.1, 0.1), noise=ue.Noise(strength=0.0))
    frame = renderer.render_frame(red, cube_camera())
    centre = frame.image[
        SMALL[1] // 2 - 5 : SMALL[1] // 2 + 5, SMALL[0] // 2 - 5 : SMALL[0] // 2 + 5
    ]
    r, g, b = (float(c) for c in centre[..., :3].reshape(-1, 3).mean(axis=0))
    assert r > 150 and g < 100 and b < 100


def test_fit_camera_is_the_default(renderer: ue.Renderer) -> None:
    scene = cube_scene()
    a = renderer.render_frame(scene)
    b = renderer.render_frame(scene, ue.Camera.fit(scene, aspect=renderer.aspect))
    np.testing.assert_array_equal(a.image, b.image)


def test_same_input_gives_the_same_bytes_and_strokes(renderer: ue.Renderer) -> None:
    scene, camera = cube_scene(fill=ue.Bokashi1()), cube_camera()
    a = renderer.render_frame(scene, camera, keep_ids=True)
    b = renderer.render_frame(scene, camera, keep_ids=True)
    assert a.image.tobytes() == b.image.tobytes()
    assert a.strokes == b.strokes
    assert a.ids is not None and b.ids is not None
    np.testing.assert_array_equal(a.ids, b.ids)
    other = ue.Renderer(*SMALL).render_frame(scene, camera)
    assert other.image.tobytes() == a.image.tobytes()


@pytest.mark.parametrize("reference_scale", [1.0, 0.5])
def test_frames_drawn_ahead_are_the_frames_drawn_one_by_one(
    gpu: ue.AdapterInfo, reference_scale: float
) -> None:
    scene = cube_scene(fill=ue.Bokashi1())
    obj = scene.objects[0]
    cameras = [ue.Camera.fit(scene, 30 + 4 * k, 20, SMALL[0] / SMALL[1]) for k in range(4)]
    one_by_one = ue.Renderer(*SMALL, reference_scale=reference_scale)
    ahead = ue.Renderer(*SMALL, reference_scale=reference_scale)
    expected = [one_by_one.render_frame(scene, c, keep_ids=True) for c in cameras]
    frames = list(ahead.render_frames(scene, iter(cameras), keep_ids=True))
    assert len(frames) == len(cameras)
    for want, got in zip(expected, frames):
        assert got.image.tobytes() == want.image.tobytes()
        assert got.strokes == want.strokes
        assert got.ids is not None and want.ids is not None
        np.testing.assert_array_equal(got.ids, want.ids)
    # The scene may change between frames: the frame sent ahead is drawn again.
    ahead.reset()
    turned = []
    for k, frame in enumerate(ahead.render_frames(scene, cameras)):
        turned.append(frame)
        obj.transform = _translation(0.02 * (k + 1), 0, 0)
    obj.transform = np.eye(4)
    fresh = ue.Renderer(*SMALL, reference_scale=reference_scale)
    for k, (camera, frame) in enumerate(zip(cameras, turned)):
        obj.transform = _translation(0.02 * k, 0, 0) if k else np.eye(4)
        assert frame.image.tobytes() == fresh.render_frame(scene, camera).image.tobytes()
    assert list(ahead.render_frames(scene, [])) == []
    # None is the default camera, as for render_frame.
    ahead.reset()
    default = ue.Renderer(*SMALL, reference_scale=reference_scale).render_frame(scene)
    assert [f.image.tobytes() for f in ahead.render_frames(scene, [None])] == [
        default.image.tobytes()
    ]
    with pytest.raises(TypeError, match="cameras must be an iterable"):
        ahead.render_frames(scene, cameras[0])  # type: ignore[arg-type]


def test_keep_ids_matches_the_reference_pass(renderer: ue.Renderer) -> None:
    scene, camera = cube_scene(), cube_camera()
    frame = renderer.render_frame(scene, camera, keep_ids=True)
    ids = renderer.reference_image(scene, camera)
    assert frame.ids is not None
    assert ids.dtype == np.uint32 and ids.shape == frame.ids.shape
    assert ids.shape == (renderer.reference_size[1], renderer.reference_size[0])
    np.testing.assert_array_equal(ids, frame.ids)
    (edges,) = scene.important_edges(camera)
    present = set(np.unique(ids).tolist()) - {0}
    assert present and present <= {int(e) + 1 for e in edges.ids}


def test_render_plain(renderer: ue.Renderer) -> None:
    image = renderer.render_plain(cube_scene(colour=(0.2, 0.8, 0.2)), cube_camera())
    assert image.shape == (SMALL[1], SMALL[0], 4) and image.dtype == np.uint8
    centre = image[SMALL[1] // 2, SMALL[0] // 2, :3].astype(int)
    assert centre[1] > centre[0] and centre[1] > centre[2]
    assert not image.flags.writeable


def test_reference_scale_sizes_the_id_image(gpu: ue.AdapterInfo) -> None:
    scene, camera = cube_scene(), cube_camera()
    for scale, size in [(0.5, (160, 90)), (1.0, (320, 180)), (2.0, (640, 360))]:
        r = ue.Renderer(*SMALL, reference_scale=scale)
        assert r.reference_size == size
        frame = r.render_frame(scene, camera, keep_ids=True)
        assert frame.ids is not None and frame.ids.shape == (size[1], size[0])
        assert frame.image.shape[:2] == (SMALL[1], SMALL[0])
        assert frame.strokes


def test_configure_keeps_the_device(gpu: ue.AdapterInfo) -> None:
    r = ue.Renderer(*SMALL)
    scene, camera = cube_scene(), cube_camera()
    r.configure(width=160, height=90, paper=False, background=(0.0, 0.0, 1.0))
    assert (r.width, r.height) == (160, 90)
    frame = r.render_frame(scene, camera)
    assert frame.image.shape == (90, 160, 4)
    corner = frame.image[0, 0, :3]
    assert corner[2] > 200 and corner[0] < 50  # the blue background, no paper
    with pytest.raises(ValueError, match="reference_scale"):
        r.configure(reference_scale=5)
    assert r.reference_scale == 1.0


def test_objects_without_lines_and_hidden_objects(renderer: ue.Renderer) -> None:
    scene = cube_scene(lines=ue.LineStyle(enabled=False))
    (second,) = scene.add_mesh(cube_arrays(), transform=_translation(1.5, 0, -1))
    camera = ue.Camera.fit(scene, aspect=renderer.aspect)
    frame = renderer.render_frame(scene, camera)
    assert frame.strokes and {s.object for s in frame.strokes} == {1}
    second.visible = False
    only_first = renderer.render_frame(scene, camera)
    assert only_first.strokes == ()
    empty = renderer.render_frame(ue.Scene(), camera)
    assert empty.strokes == ()


def test_svg_of_a_real_frame(renderer: ue.Renderer, tmp_path: Path) -> None:
    frame = renderer.render_frame(cube_scene(), cube_camera())
    root = ET.fromstring(frame.to_svg(tmp_path / "cube.svg", with_image=True))
    paths = root.findall(".//{http://www.w3.org/2000/svg}path")
    assert 0 < len(paths) <= len(frame.strokes)


def test_threads_take_turns_and_agree(gpu: ue.AdapterInfo) -> None:
    r = ue.Renderer(160, 90)
    scene, camera = cube_scene(), cube_camera()
    expected = r.render_frame(scene, camera).image.tobytes()
    results: list[bytes] = []

    def work() -> None:
        for _ in range(2):
            results.append(r.render_frame(scene, camera).image.tobytes())

    threads = [threading.Thread(target=work) for _ in range(3)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert len(results) == 6 and all(image == expected for image in results)


@pytest.mark.parametrize(
    ("options", "message"),
    [
        ({"width": 0}, "width"),
        ({"height": -5}, "height"),
        ({"width": 1.5}, "width"),
        ({"width": 20000}, "width"),
        ({"reference_scale": 0.1}, "reference_scale"),
        ({"reference_scale": 3.0}, "reference_scale"),
        ({"reference_scale": float("nan")}, "reference_scale"),
        ({"background": (1.0, 2.0, 0.0)}, "background"),
        ({"paper": "yes"}, "paper"),
        ({"depth_bias": 0.5}, "depth_bias"),
        ({"depth_bias_slope": -1.0}, "depth_bias_slope"),
    ],
)
def test_bad_options_raise_value_error_before_opening_a_device(
    options: dict[str, object], message: str
) -> None:
    kwargs: dict[str, object] = {"width": 64, "height": 64, **options}
    with pytest.raises(ValueError, match=message):
        ue.Renderer(**kwargs)  # type: ignore[arg-type]


def test_bad_render_arguments(renderer: ue.Renderer) -> None:
    with pytest.raises(ValueError, match="scene must be a ukiyoe.Scene"):
        renderer.render_frame("cube.obj")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="camera must be a ukiyoe.Camera"):
        renderer.render_frame(cube_scene(), (0, 0, 5))  # type: ignore[arg-type]
    # Wrong types are TypeErrors (and ValueErrors, for code that catches all bad input).
    with pytest.raises(TypeError, match="camera must be a ukiyoe.Camera, got tuple"):
        renderer.render_frame(cube_scene(), (0, 0, 5))  # type: ignore[arg-type]
    with pytest.raises(TypeError, match="scene must be a ukiyoe.Scene, got str"):
        renderer.render_frame("cube.obj")  # type: ignore[arg-type]
    # A bad camera in a sequence is met when its turn comes (the one before is sent first).
    frames = renderer.render_frames(cube_scene(), [cube_camera(), "front"])  # type: ignore[list-item]
    assert next(frames).image.shape == (SMALL[1], SMALL[0], 4)
    with pytest.raises(TypeError, match="camera must be a ukiyoe.Camera, got str"):
        next(frames)
    with pytest.raises(ValueError, match="no visible objects"):
        renderer.render_frame(ue.Scene())


def test_an_ordinary_render_prints_nothing_on_stderr(gpu: ue.AdapterInfo) -> None:
    # As on a server or in cron: no XDG_RUNTIME_DIR (Mesa's device-select layer complained).
    env = {k: v for k, v in os.environ.items() if k not in ("XDG_RUNTIME_DIR", "NODEVICE_SELECT")}
    script = (
        "import ukiyoe as ue, numpy as np\n"
        "p = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], float)\n"
        "s = ue.Scene(); s.add_mesh((p, [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]))\n"
        "f = ue.Renderer(64, 48).render_frame(s)\n"
        "print(len(f.strokes))\n"
    )
    result = subprocess.run(
        [sys.executable, "-c", script], env=env, capture_output=True, text=True, timeout=120
    )
    assert result.returncode == 0, result.stderr
    assert int(result.stdout) > 0
    assert result.stderr == ""


@pytest.mark.parametrize("offset", [1e6, 1e9])
def test_a_mesh_far_from_the_origin_draws_the_same_picture(
    gpu: ue.AdapterInfo, offset: float
) -> None:
    from ukiyoe.coherence import icosphere

    sphere = icosphere(2)
    positions = np.asarray(sphere.positions, dtype=np.float64)
    faces = np.asarray(sphere.triangles)
    # Squashed, so its outline and creases depend on precise positions.
    positions = positions * (1.0, 0.6, 0.8)

    def frame(mesh: ue.Mesh, transform: np.ndarray | None = None) -> ue.Frame:
        scene = ue.Scene()
        scene.add_mesh(mesh, transform=transform)
        scene.add_default_light()
        renderer = ue.Renderer(*SMALL)
        return renderer.render_frame(scene, ue.Camera.fit(scene, 30, 20, renderer.aspect))

    centred = ue.Mesh(positions, faces)
    near = frame(centred)
    moved = ue.Mesh(positions + offset, faces)
    assert np.allclose(moved.centre, centred.centre + offset)
    placed = frame(centred, _translation(offset, -offset, offset))
    for far in (frame(moved), placed):
        assert len(far.strokes) == len(near.strokes)
        assert np.abs(far.image.astype(int) - near.image.astype(int)).mean() < 0.5
        for a, b in zip(far.strokes, near.strokes):
            assert np.abs(a.points - b.points).max() < 0.5


def test_strokes_carry_their_edges_kinds_and_the_svg_layers_them(gpu: ue.AdapterInfo) -> None:
    import xml.etree.ElementTree as ET

    scene = cube_scene()
    frame = ue.Renderer(*SMALL).render_frame(scene, cube_camera())
    (edges,) = scene.important_edges(cube_camera())
    flags = dict(zip((edges.ids + edges.id_offset + 1).tolist(), edges.kinds.tolist()))
    for stroke in frame.strokes:
        assert stroke.edge_kinds.tolist() == [flags[e] for e in stroke.edges.tolist()]
        assert stroke.kind in ue.KINDS
    kinds = {s.kind for s in frame.strokes}
    root = ET.fromstring(frame.to_svg())
    layers = [g.get("id") for g in root.iter("{http://www.w3.org/2000/svg}g")]
    assert layers == ["object-0"] + [f"object-0-{k}" for k in ue.KINDS if k in kinds]
