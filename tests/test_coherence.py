"""Coherent strokes: chain memory across frames, stable stroke ids, the carried brush
coordinate, outlines through sub-pixel edges, and the coherence measures."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import ukiyoe as ue
from conftest import SMALL, cube_arrays, cube_scene, get_model, torus_and_box_scene
from ukiyoe.coherence import against_fresh, icosphere, measure, motion_cameras


def _orbit(scene: ue.Scene, frames: int, step_deg: float, aspect: float) -> list[ue.Camera]:
    return list(motion_cameras(scene, "orbit", frames, step_deg, aspect))


def _teapot() -> ue.Scene:
    scene = ue.Scene()
    scene.add_mesh(get_model("teapot"))
    return scene


def _same(a: ue.Frame, b: ue.Frame) -> bool:
    return a.image.tobytes() == b.image.tobytes() and a.strokes == b.strokes


# Off 1, traced ends can overshoot their vertex by a fraction of a reference pixel, which an
# end held still must keep.
@pytest.mark.parametrize("reference_scale", [1.0, 0.75, 1.5])
def test_the_same_frame_twice_is_identical(gpu: ue.AdapterInfo, reference_scale: float) -> None:
    scene = _teapot()
    renderer = ue.Renderer(640, 360, reference_scale=reference_scale)
    camera = ue.Camera.fit(scene, 30, 20, renderer.aspect)
    first, second, third = (renderer.render_frame(scene, camera) for _ in range(3))
    assert _same(first, second) and _same(second, third)
    ids = [s.id for s in first.strokes]
    assert ids == sorted(set(ids)) and ids[0] >= 1


# An edge traced in two pieces, the outer one linked on at its vertex: the inner piece must not
# be stretched onto that vertex in the next frame (it once joined two strokes there).
def test_a_still_view_with_an_edge_in_two_pieces_is_identical(gpu: ue.AdapterInfo) -> None:
    scene = torus_and_box_scene()
    for o in scene.objects:
        o.lines = dataclasses.replace(o.lines, max_misses=1, search_width_px=3)
    renderer = ue.Renderer(480, 270, reference_scale=0.75)
    camera = ue.Camera.fit(scene, 30, 20, renderer.aspect)
    first, second, third = (renderer.render_frame(scene, camera) for _ in range(3))
    assert _same(first, second) and _same(second, third)


# After a turn, a still view settles (held ends catch up a step a frame) and then stays: the
# brushes a turn stretched are held as they are, not eased on frame after frame.
def test_a_still_view_after_a_turn_settles_and_stays(gpu: ue.AdapterInfo) -> None:
    scene = _teapot()
    renderer = ue.Renderer(640, 360)
    cameras = _orbit(scene, 6, 2.0, renderer.aspect)
    for camera in cameras:
        renderer.render_frame(scene, camera)
    frames = [renderer.render_frame(scene, cameras[-1]) for _ in range(2)]
    while not _same(frames[-2], frames[-1]) and len(frames) < 30:
        frames.append(renderer.render_frame(scene, cameras[-1]))
    assert _same(frames[-2], frames[-1]), "the still view never settled"
    assert _same(frames[-1], renderer.render_frame(scene, cameras[-1]))
    assert any(s.edge_arc_px.size and s.arc_origin_px != 0 for s in frames[-1].strokes)


def test_a_sequence_from_reset_is_the_same_sequence(gpu: ue.AdapterInfo) -> None:
    scene = _teapot()
    renderer = ue.Renderer(640, 360)
    cameras = _orbit(scene, 5, 2.0, renderer.aspect)
    runs = []
    for _ in range(2):
        renderer.reset()
        runs.append([renderer.render_frame(scene, c) for c in cameras])
    assert all(_same(a, b) for a, b in zip(*runs))
    # A fresh renderer depends on scene and camera alone.
    fresh = ue.Renderer(640, 360).render_frame(scene, cameras[0])
    assert _same(fresh, runs[0][0])


def _fully_visible(scene: ue.Scene, camera: ue.Camera, frame: ue.Frame) -> set[int]:
    """Edges traced as one segment connected at both ends."""
    assert frame.ids is not None
    return {
        t.id
        for t in ue.stages.trace(scene, camera, frame.ids)
        if t.touches.tolist() == [[True, True]]
    }


def test_a_chain_that_stays_visible_keeps_its_id_direction_and_brush_place(
    gpu: ue.AdapterInfo,
) -> None:
    scene = _teapot()
    renderer = ue.Renderer(1280, 720)
    cameras = _orbit(scene, 6, 0.25, renderer.aspect)
    frames = [renderer.render_frame(scene, c, keep_ids=True) for c in cameras]
    visible = [_fully_visible(scene, c, f) for c, f in zip(cameras, frames)]
    kept = changed = 0
    for k in range(1, len(frames)):
        by_id = {s.id: s for s in frames[k].strokes}
        for old in frames[k - 1].strokes:
            edges = [int(e) for e in old.edges]
            if len(edges) < 2 or not set(edges) <= visible[k - 1] & visible[k]:
                continue
            new = by_id.get(old.id)
            if new is None:
                changed += 1  # joined into a longer stroke that kept the other id
                continue
            position = {int(e): i for i, e in enumerate(new.edges)}
            at = [position.get(e) for e in edges]
            if None in at:
                changed += 1
                continue
            assert at == sorted(at), f"stroke {old.id} runs the other way"
            if at[0] == 0:
                assert int(new.edges[0]) == edges[0], f"stroke {old.id}: the head moved"
            # The brush place of each edge drawn whole in both frames: an end edge's drawn part
            # may grow or shrink (a held end, an end coming out along new edges).
            whole = [
                i for i, a in enumerate(at) if 0 < i < len(at) - 1 and 0 < a < len(new.edges) - 1
            ]
            slide = float(
                np.abs(new.edge_arc_px[[at[i] for i in whole]] - old.edge_arc_px[whole]).max(
                    initial=0.0
                )
            )
            assert slide <= 0.5, f"stroke {old.id}: the brush slid {slide:.2f} px"
            kept += 1
    # Strokes may still join where a link becomes allowed; nearly all keep their id.
    assert kept > 25 and changed <= 0.05 * (kept + changed), (kept, changed)


def test_stateless_frames_ignore_history(gpu: ue.AdapterInfo) -> None:
    scene = _teapot()
    stateless = ue.Renderer(640, 360, coherent=False)
    assert not stateless.coherent
    cameras = _orbit(scene, 3, 5.0, stateless.aspect)
    for camera in cameras:
        stateless.render_frame(scene, camera)
    after_history = stateless.render_frame(scene, cameras[0])
    fresh = ue.Renderer(640, 360, coherent=False).render_frame(scene, cameras[0])
    assert _same(after_history, fresh)
    # They are the stages' strokes, called one by one.
    kept = ue.Renderer(640, 360, coherent=False).render_frame(scene, cameras[0], keep_ids=True)
    assert kept.ids is not None
    strokes, _ = ue.stages.analyse(scene, cameras[0], kept.ids, 640, 360)
    assert strokes == fresh.strokes


def test_a_changed_mesh_or_line_style_starts_that_object_afresh(gpu: ue.AdapterInfo) -> None:
    renderer = ue.Renderer(*SMALL)
    camera = ue.Camera.fit(cube_scene(), 30, 20, renderer.aspect)
    twisted = ue.Scene()
    twisted.add_mesh(cube_arrays(), transform=np.diag([1.0, 1.3, 0.8, 1.0]))
    for _ in range(2):
        renderer.render_frame(twisted, camera)
    fresh_cube = ue.Renderer(*SMALL).render_frame(cube_scene(), camera)
    after = renderer.render_frame(cube_scene(), camera)
    assert after.image.tobytes() == fresh_cube.image.tobytes()
    old_ids = {s.id for s in renderer.render_frame(twisted, camera).strokes}
    restyled = ue.Scene()
    restyled.add_mesh(cube_arrays(), transform=np.diag([1.0, 1.3, 0.8, 1.0]))
    restyled.objects[0].lines = ue.LineStyle(link_depth=2)
    new_ids = {s.id for s in renderer.render_frame(restyled, camera).strokes}
    assert old_ids.isdisjoint(new_ids)


def test_stroke_ids_are_in_the_svg(renderer: ue.Renderer) -> None:
    frame = renderer.render_frame(cube_scene(), ue.Camera.fit(cube_scene(), 30, 20))
    svg = frame.to_svg()
    for stroke in frame.strokes:
        assert f'id="stroke-{stroke.id}"' in svg
    assert len({s.id for s in frame.strokes}) == len(frame.strokes)


def test_coherent_is_a_flag(gpu: ue.AdapterInfo) -> None:
    with pytest.raises(ValueError, match="coherent"):
        ue.Renderer(64, 64, coherent="yes")  # type: ignore[arg-type]
    renderer = ue.Renderer(64, 64)
    assert renderer.coherent
    renderer.coherent = False
    assert not renderer.coherent


def test_a_finely_tessellated_sphere_seen_small_is_one_stroke(gpu: ue.AdapterInfo) -> None:
    # 327,680 triangles at 320x180: the outline's edges are a fraction of a pixel long.
    scene = ue.Scene()
    scene.add_mesh(icosphere(7))
    coarse = ue.Scene()
    coarse.add_mesh(icosphere(5))
    for coherent in (False, True):
        renderer = ue.Renderer(*SMALL, coherent=coherent)
        camera = ue.Camera.fit(scene, 30, 20, renderer.aspect)
        fine = renderer.render_frame(scene, camera).strokes
        reference = ue.Renderer(*SMALL, coherent=coherent).render_frame(coarse, camera).strokes
        assert len(fine) == 1, [s.length_px for s in fine]
        ink = sum(s.length_px for s in fine) / sum(s.length_px for s in reference)
        assert abs(ink - 1.0) < 0.05


def test_the_measures_see_a_break_and_a_reversal() -> None:
    def stroke(edges: list[int], x0: float) -> ue.Stroke:
        points = np.array([[x0 + 10 * k, 5.0] for k in range(len(edges) + 1)], np.float32)
        arcs = np.arange(len(edges), dtype=np.float32) * 10
        return ue.Stroke(0, points, np.array(edges, np.uint32), 3.0, (0, 0, 0), 1, 0.0, arcs)

    steady = [stroke([1, 2, 3], 0.0), stroke([7, 8], 100.0)]
    same = measure([steady, steady])
    assert (same.links_kept, same.ends_moved, same.reversed) == (1.0, 0.0, 0)
    broken = [stroke([1], 0.0), stroke([2, 3], 10.0), stroke([8, 7], 100.0)]
    changed = measure([steady, broken])
    assert changed.links_kept == pytest.approx(2 / 3)
    assert changed.reversed == 1 and changed.ends_moved_per_frame == 2
    with pytest.raises(ValueError, match="edge_arc_px"):
        bad = ue.Stroke(0, steady[0].points, steady[0].edges, 3.0, (0, 0, 0), 1, 0.0)
        measure([[bad], [bad]])


def test_against_fresh_sees_withheld_ink_and_an_opened_break() -> None:
    silhouette = np.array([4], np.uint8)

    def outline(*runs: tuple[float, float]) -> list[ue.Stroke]:
        return [
            ue.Stroke(
                0,
                np.array([[x0, 20.0], [x1, 20.0]], np.float32),
                np.array([1], np.uint32),
                3.0,
                (0, 0, 0),
                edge_kinds=silhouette,
            )
            for x0, x1 in runs
        ]

    fresh = [outline((10.0, 110.0))]
    whole = against_fresh([outline((10.0, 110.0))], fresh, (160, 90))
    assert (whole.recall, whole.outline_gaps_per_1000px, whole.ink) == (1.0, 0.0, 1.0)
    # A 20 px break in the middle, and the last 10 px withheld.
    broken = against_fresh([outline((10.0, 50.0), (70.0, 100.0))], fresh, (160, 90))
    assert 0.70 < broken.recall < 0.80
    assert broken.outline_gaps_per_1000px == pytest.approx(20.0)
    assert broken.ink == pytest.approx(0.7)
