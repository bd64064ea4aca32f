"""Frames: saving through Pillow, PNG for notebooks, and SVG export (no GPU needed)."""

from __future__ import annotations

import dataclasses
import io
import pickle
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
import ukiyoe as ue
from conftest import SMALL, cube_camera, cube_scene
from PIL import Image

SVG = "{http://www.w3.org/2000/svg}"


def _stroke(points: list[list[float]], obj: int = 0, width: float = 3.0) -> ue.Stroke:
    array = np.array(points, dtype=np.float32)
    return ue.Stroke(
        obj, array, np.arange(len(points) - 1, dtype=np.uint32), width, (0.1, 0.2, 0.3)
    )


def _frame(strokes: tuple[ue.Stroke, ...] = ()) -> ue.Frame:
    image = np.zeros((20, 30, 4), dtype=np.uint8)
    image[..., 0] = np.arange(30, dtype=np.uint8)[None, :] * 8
    image[..., 3] = 255
    return ue.Frame(image, strokes, {stage: 1.0 for stage in ue.STAGES})


def _segments(path_data: str) -> list[tuple[tuple[float, float], tuple[float, float]]]:
    segments, pen = [], None
    for command in path_data.split():
        x, y = (float(v) for v in command[1:].split(","))
        if command[0] == "L":
            assert pen is not None
            segments.append((pen, (x, y)))
        pen = (x, y)
    return segments


def test_save_png_round_trips(tmp_path: Path) -> None:
    frame = _frame()
    path = frame.save(tmp_path / "f.png")
    np.testing.assert_array_equal(np.asarray(Image.open(path)), frame.image)
    assert (frame.width, frame.height) == (30, 20)


def test_save_jpeg_drops_alpha(tmp_path: Path) -> None:
    path = _frame().save(tmp_path / "f.jpg")
    with Image.open(path) as image:
        assert image.mode == "RGB" and image.size == (30, 20)


def test_save_to_an_unknown_format_is_a_value_error(tmp_path: Path) -> None:
    with pytest.raises(ValueError, match=".nope"):
        _frame().save(tmp_path / "f.nope")


def test_repr_png_is_a_png() -> None:
    data = _frame()._repr_png_()
    assert data.startswith(b"\x89PNG\r\n\x1a\n")
    np.testing.assert_array_equal(np.asarray(Image.open(io.BytesIO(data))), _frame().image)


def test_svg_has_one_path_per_stroke_with_width_and_ink(tmp_path: Path) -> None:
    strokes = (_stroke([[1, 1], [10, 1], [10, 8]]), _stroke([[2, 15], [25, 15]], 1, 1.5))
    text = _frame(strokes).to_svg(tmp_path / "f.svg")
    assert (tmp_path / "f.svg").read_text() == text
    root = ET.fromstring(text)
    assert root.get("width") == "30" and root.get("height") == "20"
    paths = root.findall(f".//{SVG}path")
    assert len(paths) == 2
    assert paths[0].get("stroke-width") == "3" and paths[1].get("stroke-width") == "1.5"
    assert paths[0].get("stroke") == "rgb(26,51,76)" and paths[0].get("fill") == "none"
    assert _segments(paths[0].get("d", "")) == [((1, 1), (10, 1)), ((10, 1), (10, 8))]
    assert root.find(f"{SVG}image") is None


def test_svg_draws_no_segment_twice() -> None:
    # The second stroke retraces the first one's last segment backwards, then goes on.
    strokes = (_stroke([[0, 0], [5, 0], [5, 5]]), _stroke([[5, 5], [5, 0], [9, 0], [9, 9]]))
    root = ET.fromstring(_frame(strokes).to_svg())
    seen = set()
    for path in root.findall(f".//{SVG}path"):
        for a, b in _segments(path.get("d", "")):
            key = (min(a, b), max(a, b))
            assert key not in seen
            seen.add(key)
    assert len(seen) == 4


def test_svg_skips_strokes_with_nothing_to_draw() -> None:
    root = ET.fromstring(_frame((_stroke([[3, 3], [3, 3]]),)).to_svg())
    assert root.findall(f".//{SVG}path") == []


def test_svg_with_image_embeds_the_png() -> None:
    root = ET.fromstring(_frame((_stroke([[1, 1], [5, 5]]),)).to_svg(with_image=True))
    image = root.find(f"{SVG}image")
    assert image is not None
    href = image.get("{http://www.w3.org/1999/xlink}href", "")
    assert href.startswith("data:image/png;base64,")
    # The image lies beneath the strokes.
    assert list(root)[0] is image


def test_stroke_equality_and_length() -> None:
    a, b = _stroke([[0, 0], [3, 4]]), _stroke([[0, 0], [3, 4]])
    assert a == b and hash(a) == hash(b)
    assert a != _stroke([[0, 0], [3, 5]])
    assert a.length_px == pytest.approx(5.0)


def _objects_stroke(object_index: int, points: list[list[float]], stroke_id: int) -> ue.Stroke:
    return ue.Stroke(
        object=object_index,
        points=np.asarray(points, dtype=np.float32),
        edges=np.arange(len(points) - 1, dtype=np.uint32),
        width_px=2.0,
        ink=(0.1, 0.1, 0.1),
        id=stroke_id,
    )


def test_svg_puts_each_object_on_its_own_inkscape_layer() -> None:
    strokes = (
        _objects_stroke(0, [[0, 0], [4, 0]], 1),
        _objects_stroke(1, [[9, 9], [9, 4]], 2),
        _objects_stroke(0, [[0, 5], [4, 5]], 3),
    )
    root = ET.fromstring(_frame(strokes).to_svg())
    layers = root.findall(f"{SVG}g")
    mode = "{http://www.inkscape.org/namespaces/inkscape}groupmode"
    assert [g.get("id") for g in layers] == ["object-0", "object-1"]
    assert all(g.get(mode) == "layer" for g in layers)
    assert [p.get("id") for p in layers[0].findall(f".//{SVG}path")] == ["stroke-1", "stroke-3"]
    # Strokes without kinds go to one "lines" sub-layer.
    assert [g.get("id") for g in layers[0].findall(f"{SVG}g")] == ["object-0-lines"]


def test_a_stroke_is_of_the_kind_most_of_its_edges_are() -> None:
    def kinded(flags: list[int]) -> ue.Stroke:
        points = [[float(i), 0.0] for i in range(len(flags) + 1)]
        stroke = _stroke(points)
        return ue.Stroke(
            stroke.object, stroke.points, stroke.edges, 3.0, stroke.ink,
            edge_kinds=np.array(flags, dtype=np.uint8),
        )  # fmt: skip

    assert kinded([2, 2, 4]).kind == "crease"
    assert kinded([2, 4]).kind == "silhouette"  # a tie goes to the silhouette
    assert kinded([1, 1 | 2, 2, 2]).kind == "crease"
    assert kinded([1, 1 | 2, 2]).kind == "boundary"  # then the boundary
    assert _stroke([[0, 0], [1, 0]]).kind is None


def test_merging_joins_strokes_that_touch_end_to_end_and_ordering_cuts_travel() -> None:
    from ukiyoe.svg import pen_travel, plot_paths

    # Three pieces of one line, emitted out of order and one of them backwards, and a far
    # stroke first.
    strokes = (
        _objects_stroke(0, [[90, 90], [95, 90]], 4),
        _objects_stroke(0, [[10, 0], [20, 0]], 1),
        _objects_stroke(0, [[30, 0], [20, 0]], 2),
        _objects_stroke(0, [[0, 0], [10, 0]], 3),
    )
    merged = plot_paths(strokes, merge=True)[(0, "lines")]
    assert sorted(len(p.stroke_ids) for p in merged) == [1, 3]
    line = next(p for p in merged if len(p.stroke_ids) == 3)
    assert {tuple(line.points[0]), tuple(line.points[-1])} == {(0.0, 0.0), (30.0, 0.0)}
    emitted = pen_travel(plot_paths(strokes))
    ordered = pen_travel(plot_paths(strokes, merge=True, order=True))
    assert ordered < 0.5 * emitted
    root = ET.fromstring(_frame(strokes).to_svg(merge=True, order=True))
    first = root.findall(f".//{SVG}path")[0]
    assert first.get("data-strokes") is not None and first.get("d", "").startswith("M0,0")


def test_an_outline_is_the_stroke_as_wide_as_it_is_drawn_narrowing_over_its_taper() -> None:
    from ukiyoe.svg import TIP_WIDTH, outline

    points = np.array([[0.0, 0.0], [100.0, 0.0]], dtype=np.float32)
    stroke = ue.Stroke(0, points, np.array([1], np.uint32), 4.0, (0.0, 0.0, 0.0), 1)
    flat = outline(stroke)
    # No taper: a 100 x 4 rectangle.
    assert flat.shape == (4, 2) and np.allclose(np.abs(flat[:, 1]), 2.0)
    tapered = outline(dataclasses.replace(stroke, taper_px=(10.0, 20.0)))
    half = np.abs(tapered[: len(tapered) // 2, 1])
    assert half[0] == pytest.approx(2.0 * TIP_WIDTH) and half.max() == pytest.approx(2.0)
    x = tapered[: len(tapered) // 2, 0]
    assert np.all(half[(x >= 10) & (x <= 80)] == pytest.approx(2.0))
    assert np.all(half[x < 10] < 2.0) and np.all(half[x > 80.5] < 2.0)
    # A minimum width holds at the tips; widths per point are followed.
    wide_tip = outline(dataclasses.replace(stroke, taper_px=(10.0, 10.0), min_width_px=3.0))
    assert np.abs(wide_tip[:, 1]).min() == pytest.approx(1.5)
    varying = outline(dataclasses.replace(stroke, widths_px=np.array([8.0, 2.0], np.float32)))
    assert np.abs(varying[:2, 1]) == pytest.approx([4.0, 1.0])


def test_svg_outlines_fill_each_visible_stroke(gpu: ue.AdapterInfo) -> None:
    lines = ue.LineStyle(hidden_lines=True)
    frame = ue.Renderer(*SMALL).render_frame(cube_scene(lines=lines), cube_camera())
    root = ET.fromstring(frame.to_svg(outlines=True))
    paths = root.iter("{http://www.w3.org/2000/svg}path")
    filled = [p for p in paths if p.get("fill", "none") != "none"]
    assert len(filled) == sum(s.visible for s in frame.strokes)
    assert all(p.get("d", "").endswith("Z") and p.get("stroke") == "none" for p in filled)
    assert "stroke-dasharray" in frame.to_svg(outlines=True)


def test_a_rendered_frame_makes_its_strokes_when_read_with_the_styles_it_was_drawn_with(
    gpu: ue.AdapterInfo,
) -> None:
    scene = cube_scene(lines=ue.LineStyle(ink=(0.1, 0.2, 0.3), stroke_width_px=4.0))
    renderer = ue.Renderer(*SMALL, coherent=False)
    camera = cube_camera()
    frame = renderer.render_frame(scene, camera)
    expected = ue.stages.analyse(scene, camera, renderer.reference_image(scene, camera), *SMALL)[0]
    # Restyled after the frame was drawn, before its strokes are first read.
    scene.objects[0].lines = ue.LineStyle(ink=(0.9, 0.0, 0.0), stroke_width_px=1.0)
    assert len(frame.strokes) > 0
    assert frame.strokes == expected
    assert frame.strokes is frame.strokes
    assert {(s.ink, s.width_px) for s in frame.strokes} == {((0.1, 0.2, 0.3), 4.0)}
    # Made without the dataclass's __init__, each stroke still has every field it would give.
    names = [f.name for f in dataclasses.fields(ue.Stroke)]
    for stroke in frame.strokes:
        assert list(vars(stroke)) == names
        assert dataclasses.replace(stroke) == stroke


def test_a_frame_pickles_with_its_strokes(gpu: ue.AdapterInfo) -> None:
    frame = ue.Renderer(*SMALL).render_frame(cube_scene(), cube_camera())
    copy = pickle.loads(pickle.dumps(frame))
    assert len(copy.strokes) > 0 and copy.strokes == frame.strokes
    assert np.array_equal(copy.image, frame.image) and copy.timings == frame.timings
    replaced = _frame()
    replaced.strokes = frame.strokes
    assert replaced.strokes == frame.strokes
