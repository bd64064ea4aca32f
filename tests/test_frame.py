"""Frames: saving through Pillow, PNG for notebooks, and SVG export (no GPU needed)."""

from __future__ import annotations

import io
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
import ukiyoe as ue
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
    paths = root.findall(f"{SVG}path")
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
    for path in root.findall(f"{SVG}path"):
        for a, b in _segments(path.get("d", "")):
            key = (min(a, b), max(a, b))
            assert key not in seen
            seen.add(key)
    assert len(seen) == 4


def test_svg_skips_strokes_with_nothing_to_draw() -> None:
    root = ET.fromstring(_frame((_stroke([[3, 3], [3, 3]]),)).to_svg())
    assert root.findall(f"{SVG}path") == []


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
