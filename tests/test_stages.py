"""The CPU stages called alone agree with the full frame, and the paper's parameter effects
(link depth, allowed misses, reference scale) show."""

from __future__ import annotations

import numpy as np
import pytest
import ukiyoe as ue
from conftest import SMALL, cube_arrays, cube_camera, cube_scene, get_model


def _two_cubes() -> ue.Scene:
    scene = cube_scene()
    moved = np.eye(4)
    moved[:3, 3] = (1.4, 0.2, -1.0)
    scene.add_mesh(cube_arrays(0.8), transform=moved, lines=ue.LineStyle(stroke_width_px=1.5))
    return scene


@pytest.fixture(scope="module")
def rendered(gpu: ue.AdapterInfo) -> tuple[ue.Scene, ue.Camera, ue.Frame]:
    # The stages keep no memory of earlier frames: they give a stateless renderer's strokes.
    renderer = ue.Renderer(*SMALL, coherent=False)
    scene = _two_cubes()
    camera = ue.Camera.fit(scene, 35, 25, renderer.aspect)
    return scene, camera, renderer.render_frame(scene, camera, keep_ids=True)


def test_analyse_gives_the_frames_strokes(rendered: tuple[ue.Scene, ue.Camera, ue.Frame]) -> None:
    scene, camera, frame = rendered
    assert frame.ids is not None
    strokes, timings = ue.stages.analyse(scene, camera, frame.ids, *SMALL)
    assert len(strokes) > 0 and strokes == frame.strokes
    assert {"scan", "trace", "link", "strips"} <= set(timings)
    assert all(timings[k] >= 0 for k in ("scan", "trace", "link", "strips"))


def test_link_is_the_frames_strokes_in_reference_pixels(
    rendered: tuple[ue.Scene, ue.Camera, ue.Frame], gpu: ue.AdapterInfo
) -> None:
    scene, camera = rendered[0], rendered[1]
    half = ue.Renderer(*SMALL, reference_scale=0.5)
    frame = half.render_frame(scene, camera, keep_ids=True)
    assert frame.ids is not None and frame.ids.shape == (90, 160)
    linked = ue.stages.link(scene, camera, frame.ids)
    assert len(linked) >= len(frame.strokes) > 0
    # The frame keeps the polylines that survive the minimum length; the rest match 1:1.
    by_edges = {s.edges.tobytes(): s for s in linked}
    for stroke in frame.strokes:
        reference = by_edges[stroke.edges.tobytes()]
        np.testing.assert_allclose(reference.points * 2.0, stroke.points, atol=1e-3)


def test_scan_is_the_set_of_ids_in_the_image(
    rendered: tuple[ue.Scene, ue.Camera, ue.Frame],
) -> None:
    scene, _, frame = rendered
    assert frame.ids is not None
    top = ue.stages.max_edge_id(scene)
    assert top == sum(o.mesh.edge_count for o in scene.objects)
    visible = ue.stages.scan(frame.ids, top)
    expected = np.unique(frame.ids)
    np.testing.assert_array_equal(visible, expected[(expected > 0) & (expected <= top)])
    assert visible.dtype == np.uint32 and not visible.flags.writeable
    assert len(ue.stages.scan(frame.ids, 0)) == 0


def test_trace_walks_each_visible_important_edge_once(
    rendered: tuple[ue.Scene, ue.Camera, ue.Frame],
) -> None:
    scene, camera, frame = rendered
    assert frame.ids is not None
    traced = ue.stages.trace(scene, camera, frame.ids)
    visible = ue.stages.scan(frame.ids, ue.stages.max_edge_id(scene))
    assert [t.id for t in traced] == sorted(t.id for t in traced)
    assert {t.id for t in traced} <= set(visible.tolist())
    assert any(len(t.segments) for t in traced)
    h, w = frame.ids.shape
    for t in traced:
        assert t.segments.shape == (len(t.touches), 2, 2) and t.touches.shape[1:] == (2,)
        assert ((t.segments >= 0) & (t.segments <= max(w, h))).all()
    # Every stroke edge was traced.
    stroke_edges = {int(e) for s in frame.strokes for e in s.edges}
    assert stroke_edges <= {t.id for t in traced}


def test_strips_are_ribbons_of_the_strokes(rendered: tuple[ue.Scene, ue.Camera, ue.Frame]) -> None:
    scene, camera, frame = rendered
    assert frame.ids is not None
    ribbons = ue.stages.strips(scene, camera, frame.ids, *SMALL)
    n = len(ribbons.positions)
    assert n > 0 and ribbons.triangles.shape[1] == 3
    assert int(ribbons.triangles.max()) < n
    assert set(np.unique(ribbons.across).tolist()) <= {-1.0, 1.0}
    widths = {scene.objects[o].lines.stroke_width_px for o in np.unique(ribbons.object)}
    assert set(np.unique(ribbons.width_px).tolist()) == widths
    assert len(np.unique(ribbons.polyline)) == len(frame.strokes)
    assert (ribbons.along_px <= ribbons.length_px + 1e-3).all()


def test_important_edges_explain_the_reference_image(
    rendered: tuple[ue.Scene, ue.Camera, ue.Frame],
) -> None:
    scene, camera, frame = rendered
    assert frame.ids is not None
    global_ids = set()
    for edges in ue.stages.important_edges(scene, camera):
        global_ids |= {edges.id_offset + int(e) + 1 for e in edges.ids}
    present = set(np.unique(frame.ids).tolist()) - {0}
    assert present and present <= global_ids


def test_stage_inputs_are_checked(rendered: tuple[ue.Scene, ue.Camera, ue.Frame]) -> None:
    scene, camera, frame = rendered
    assert frame.ids is not None
    with pytest.raises(ValueError, match=r"\(h, w\) uint32"):
        ue.stages.scan(frame.ids.astype(np.int64), 10)
    with pytest.raises(ValueError, match=r"\(h, w\) uint32"):
        ue.stages.trace(scene, camera, frame.ids[0])
    with pytest.raises(ValueError, match="empty"):
        ue.stages.link(scene, camera, np.zeros((0, 4), np.uint32))
    with pytest.raises(ValueError, match="width"):
        ue.stages.analyse(scene, camera, frame.ids, 0, 10)
    with pytest.raises(ValueError, match="max_id"):
        ue.stages.scan(frame.ids, -1)
    # A non-contiguous view is copied, not refused.
    view = np.ascontiguousarray(np.repeat(frame.ids, 2, axis=1))[:, ::2]
    np.testing.assert_array_equal(ue.stages.scan(view, 100), ue.stages.scan(frame.ids, 100))


def _distant_teapot(renderer: ue.Renderer, lines: ue.LineStyle) -> ue.Frame:
    scene = ue.Scene()
    scene.add_mesh(get_model("teapot"), lines=lines)
    scene.add_default_light()
    near = ue.Camera.fit(scene, 30, 20, renderer.aspect)
    eye, target = np.array(near.eye), np.array(near.target)
    far = ue.Camera.look_at(target + (eye - target) * 5, target)
    return renderer.render_frame(scene, far)


def test_link_depth_3_joins_what_depth_1_breaks(gpu: ue.AdapterInfo) -> None:
    """Paper §3: on a distant teapot, link depth 3 joins strokes that depth 1 leaves broken."""
    renderer = ue.Renderer(640, 360)
    shallow = _distant_teapot(renderer, ue.LineStyle(link_depth=1))
    deep = _distant_teapot(renderer, ue.LineStyle(link_depth=3))
    assert 0 < len(deep.strokes) < len(shallow.strokes)
    mean_edges = [np.mean([len(s.edges) for s in f.strokes]) for f in (shallow, deep)]
    assert mean_edges[1] > mean_edges[0]


def test_thirty_allowed_misses_draw_hidden_lines(gpu: ue.AdapterInfo) -> None:
    """Paper §3: with 30 allowed misses segments bridge occluded stretches."""
    renderer = ue.Renderer(640, 360)

    def total_length(misses: int) -> float:
        scene = ue.Scene()
        scene.add_mesh(get_model("teapot"), lines=ue.LineStyle(max_misses=misses))
        frame = renderer.render_frame(scene, ue.Camera.fit(scene, 30, 20, renderer.aspect))
        return sum(s.length_px for s in frame.strokes)

    assert total_length(30) > total_length(2) > 0


def test_reference_scale_changes_the_analysis_not_the_output(gpu: ue.AdapterInfo) -> None:
    scene, camera = cube_scene(), cube_camera()
    for scale in (0.5, 1.0, 2.0):
        frame = ue.Renderer(*SMALL, reference_scale=scale).render_frame(scene, camera)
        assert frame.image.shape[:2] == (SMALL[1], SMALL[0])
        points = np.concatenate([s.points for s in frame.strokes])
        assert points[:, 0].max() <= SMALL[0] and points[:, 1].max() <= SMALL[1]


def test_each_kind_of_stroke_is_drawn_in_its_own_ink(gpu: ue.AdapterInfo) -> None:
    red, blue = (0.85, 0.1, 0.05), (0.05, 0.1, 0.85)
    from ukiyoe.coherence import icosphere

    def render(lines: ue.LineStyle) -> tuple[ue.Frame, ue.Scene, ue.Camera]:
        scene = ue.Scene()
        pale = {"colour": (0.92, 0.9, 0.86), "noise": ue.Noise(strength=0.0), "lines": lines}
        scene.add_mesh(cube_arrays(), **pale)  # type: ignore[arg-type]
        place = np.eye(4)
        place[:3, 3] = (2.5, 0.0, 0.0)
        scene.add_mesh(icosphere(2), transform=place, **pale)  # type: ignore[arg-type]
        renderer = ue.Renderer(640, 360)
        camera = ue.Camera.fit(scene, 30, 20, renderer.aspect)
        return renderer.render_frame(scene, camera, keep_ids=True), scene, camera

    frame, scene, camera = render(ue.LineStyle(silhouette_ink=red, crease_ink=blue))
    assert {"silhouette", "crease"} <= {s.kind for s in frame.strokes}
    for s in frame.strokes:
        assert s.ink == {"silhouette": red, "crease": blue}.get(s.kind, ue.LineStyle().ink)

    def inked(frame: ue.Frame, ink: tuple[float, float, float]) -> np.ndarray:
        """Pixels nearer ``ink`` than the fill and the default ink."""
        rgb = frame.image[..., :3].astype(np.float64) / 255.0
        return np.linalg.norm(rgb - np.array(ink), axis=-1) < 0.35

    # Red ink lies along the silhouettes, blue along the creases, and neither without them.
    for kind, ink in (("silhouette", red), ("crease", blue)):
        mask = inked(frame, ink)
        # Every pixel along the kind's strokes, their segments sampled a pixel apart.
        points = np.concatenate(
            [
                a + (b - a) * t[:, None]
                for s in frame.strokes
                if s.kind == kind
                for a, b in zip(s.points[:-1], s.points[1:])
                for t in [np.linspace(0.0, 1.0, int(np.linalg.norm(b - a)) + 2)]
            ]
        )
        x, y = np.clip(points.astype(int), 0, [639, 359]).T
        near = np.zeros_like(mask)
        for dy in range(-3, 4):
            for dx in range(-3, 4):
                near[np.clip(y + dy, 0, 359), np.clip(x + dx, 0, 639)] = True
        assert mask.sum() > 100, kind
        assert (mask & near).sum() > 0.9 * mask.sum(), kind
    plain, _, _ = render(ue.LineStyle())
    assert not inked(plain, red).any() and not inked(plain, blue).any()
    # The ribbons carry each stroke's kind (a flag bit), which picks its ink in the stroke pass.
    assert frame.ids is not None
    strokes = ue.stages.link(scene, camera, frame.ids)
    ribbons = ue.stages.strips(scene, camera, frame.ids, 640, 360)
    bits = {"boundary": 1, "crease": 2, "silhouette": 4}
    for index in np.unique(ribbons.polyline):
        kinds = ribbons.kind[ribbons.polyline == index]
        assert (kinds == bits[str(strokes[int(index)].kind)]).all()


def test_each_kind_of_stroke_is_as_wide_as_its_style_asks(gpu: ue.AdapterInfo) -> None:
    # The sphere draws silhouettes, the cube creases: both kinds in one scene.
    scene = ue.Scene()
    lines = ue.LineStyle(silhouette_width_scale=2.5, crease_width_scale=0.5, boundary_width_scale=1)
    scene.add_mesh(cube_arrays(), lines=lines)
    from ukiyoe.coherence import icosphere

    sphere = icosphere(2)
    place = np.eye(4)
    place[:3, 3] = (2.5, 0.0, 0.0)
    scene.add_mesh(sphere, lines=lines, transform=place)
    renderer = ue.Renderer(*SMALL)
    camera = ue.Camera.fit(scene, 30, 20, renderer.aspect)
    frame = renderer.render_frame(scene, camera, keep_ids=True)
    kinds = {s.kind for s in frame.strokes}
    assert {"silhouette", "crease"} <= kinds
    for s in frame.strokes:
        scale = {"silhouette": 2.5, "crease": 0.5, "boundary": 1.0}[s.kind]
        assert s.width_px == pytest.approx(lines.stroke_width_px * scale)
    # The ribbons the core builds are as wide as the strokes say (the two kind rules agree).
    assert frame.ids is not None
    strokes = ue.stages.link(scene, camera, frame.ids)
    ribbons = ue.stages.strips(scene, camera, frame.ids, *SMALL)
    for index in np.unique(ribbons.polyline):
        widths = ribbons.width_px[ribbons.polyline == index]
        assert np.allclose(widths, strokes[int(index)].width_px)
