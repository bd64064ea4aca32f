"""Styles: defaults, coercion, immutability, presets, and every range the core checks."""

from __future__ import annotations

import copy as copy_module
import dataclasses
import pickle

import numpy as np
import pytest
import ukiyoe as ue
from conftest import SMALL, cube_camera, cube_scene


def test_line_style_defaults_are_the_papers() -> None:
    lines = ue.LineStyle()
    assert (lines.search_width_px, lines.max_misses, lines.link_depth) == (2, 2, 3)
    assert lines.boundaries and lines.creases and lines.silhouettes and lines.enabled
    assert lines.brush is None


def test_styles_are_frozen_and_compare_by_value() -> None:
    lines = ue.LineStyle(link_depth=1)
    with pytest.raises(dataclasses.FrozenInstanceError):
        lines.link_depth = 3  # type: ignore[misc]
    assert lines == ue.LineStyle(link_depth=1)
    assert lines != ue.LineStyle()
    assert dataclasses.replace(lines, link_depth=3) == ue.LineStyle()
    assert ue.Bokashi1() == ue.Bokashi1()
    assert ue.Pattern("asanoha") == ue.Pattern(ue.BuiltinPattern.ASANOHA)


def test_colours_accept_tuples_arrays_and_hex() -> None:
    assert ue.rgb("#ff8000") == pytest.approx((1.0, 128 / 255, 0.0))
    assert ue.rgb(np.array([0.1, 0.2, 0.3])) == pytest.approx((0.1, 0.2, 0.3))
    assert ue.LineStyle(ink="#000000").ink == (0.0, 0.0, 0.0)
    for bad in ("#12345", "red", (0.1, 0.2), (0.0, 0.0, 1.5), (0.0, np.nan, 0.0)):
        with pytest.raises(ValueError, match="colour"):
            ue.rgb(bad)


def test_pattern_motifs() -> None:
    assert ue.Pattern("seigaiha").motif is ue.BuiltinPattern.SEIGAIHA
    assert ue.BuiltinPattern.from_name("ichimatsu") is ue.BuiltinPattern.ICHIMATSU
    motif = np.zeros((8, 8, 4), dtype=np.uint8)
    pattern = ue.Pattern(motif)
    assert isinstance(pattern.motif, ue.Texture)
    assert pattern.motif.rgba.shape == (8, 8, 4) and not pattern.motif.rgba.flags.writeable
    # The texture is a copy: changing the source changes nothing.
    motif[...] = 255
    assert int(pattern.motif.rgba.max()) == 0
    assert pattern == ue.Pattern(np.zeros((8, 8, 4), dtype=np.uint8))


def test_brush_textures() -> None:
    brush = np.full((4, 32, 4), 200, dtype=np.uint8)
    lines = ue.LineStyle(brush=brush)
    assert isinstance(lines.brush, ue.Texture)
    assert lines.brush == ue.Texture(brush)


@pytest.mark.parametrize(
    ("make", "message"),
    [
        (lambda: ue.LineStyle(crease_angle_deg=181), "crease_angle_deg"),
        (lambda: ue.LineStyle(crease_angle_deg=-1), "crease_angle_deg"),
        (lambda: ue.LineStyle(max_link_angle_deg=200), "max_link_angle_deg"),
        (lambda: ue.LineStyle(max_link_angle_deg=-0.5), "max_link_angle_deg"),
        (lambda: ue.LineStyle(stroke_width_px=-1), "stroke_width_px"),
        (lambda: ue.LineStyle(min_length_px=-2), "min_length_px"),
        (lambda: ue.LineStyle(scale_limit=0.5), "scale_limit"),
        (lambda: ue.LineStyle(search_width_px=-1), "search_width_px"),
        (lambda: ue.LineStyle(search_width_px=17), "search_width_px"),
        (lambda: ue.LineStyle(max_misses=1000), "max_misses"),
        (lambda: ue.LineStyle(link_depth=2.5), "link_depth"),
        (lambda: ue.LineStyle(link_depth=65), "link_depth"),
        (lambda: ue.LineStyle(stroke_width_px=float("nan")), "stroke_width_px"),
        (lambda: ue.LineStyle(creases="yes"), "creases"),
        (lambda: ue.LineStyle(ink=(2, 0, 0)), "ink"),
        (lambda: ue.LineStyle(brush=np.zeros((4, 4, 3), np.uint8)), r"\(h, w, 4\) uint8"),
        (lambda: ue.Noise(strength=1.5), "noise strength"),
        (lambda: ue.Noise(scale=0), "noise scale"),
        (lambda: ue.Pattern("kikko"), "unknown pattern 'kikko'"),
        (lambda: ue.Pattern(scale=-1), "pattern scale"),
        (lambda: ue.Pattern(np.zeros((0, 4, 4), np.uint8)), "empty"),
        (lambda: ue.Bokashi1(rate=0), "rate"),
        (lambda: ue.Bokashi1(shade=(0, 0, -0.1)), "shade"),
        (lambda: ue.Bokashi2(shading="phong"), "shading"),
        (lambda: ue.Preset.from_name("ukiyo"), "unknown preset 'ukiyo'"),
        (lambda: ue.BuiltinPattern.from_name("SEIGAIHA"), "expected one of seigaiha"),
    ],
)
def test_bad_styles_name_the_parameter(make: object, message: str) -> None:
    with pytest.raises(ValueError, match=message):
        make()  # type: ignore[operator]


def test_range_errors_give_expected_and_actual() -> None:
    with pytest.raises(ValueError) as error:
        ue.LineStyle(crease_angle_deg=200)
    text = str(error.value)
    assert "200" in text and "[0, 180]" in text


def test_boundary_values_are_accepted() -> None:
    lines = ue.LineStyle(
        crease_angle_deg=180,
        max_link_angle_deg=0,
        stroke_width_px=0,
        search_width_px=16,
        max_misses=256,
        link_depth=64,
    )
    assert lines.crease_angle_deg == 180.0 and isinstance(lines.crease_angle_deg, float)
    assert ue.LineStyle(crease_angle_deg=0).crease_angle_deg == 0.0


def test_presets_restyle_every_object() -> None:
    scene = cube_scene()
    scene.add_mesh(scene.objects[0].mesh)
    for preset in ue.Preset:
        preset.apply(scene)
        for index, obj in enumerate(scene.objects):
            colour, fill, noise, lines = preset.style(index)
            assert (obj.colour, obj.fill, obj.noise, obj.lines) == (colour, fill, noise, lines)
    assert ue.Preset.from_name("ink-only") is ue.Preset.INK_ONLY
    assert not ue.Preset.NIGHT.paper and ue.Preset.EDO.paper
    assert isinstance(ue.Preset.INK_ONLY.style(0)[1], ue.Flat)


def test_kind_inks_are_colours_or_none() -> None:
    lines = ue.LineStyle(crease_ink="#0000ff", boundary_ink=[0.5, 0.5, 0.5])
    assert (lines.crease_ink, lines.boundary_ink, lines.silhouette_ink) == (
        (0.0, 0.0, 1.0),
        (0.5, 0.5, 0.5),
        None,
    )


@pytest.mark.parametrize("preset", list(ue.Preset))
def test_presets_draw_the_contour_heavier_than_the_folds(preset: ue.Preset) -> None:
    lines = preset.style(0)[3]
    assert lines.silhouette_width_scale > lines.boundary_width_scale > lines.crease_width_scale


def test_a_line_style_copied_pickled_or_replaced_draws_as_its_fields_say(
    gpu: ue.AdapterInfo,
) -> None:
    # The core reads the native style a LineStyle keeps, not its fields: each way of making
    # a style must make that anew.
    style = ue.LineStyle(stroke_width_px=5.0, ink=(0.2, 0.1, 0.4), crease_angle_deg=30.0)
    renderer = ue.Renderer(*SMALL, coherent=False)

    def strokes(lines: ue.LineStyle) -> tuple[ue.Stroke, ...]:
        return renderer.render_frame(cube_scene(lines=lines), cube_camera()).strokes

    drawn = strokes(style)
    assert drawn and {s.width_px for s in drawn} == {5.0}
    for copy in (pickle.loads(pickle.dumps(style)), copy_module.deepcopy(style)):
        assert copy == style
        assert strokes(copy) == drawn
    narrow = strokes(dataclasses.replace(style, stroke_width_px=2.0))
    assert [s.points.tolist() for s in narrow] == [s.points.tolist() for s in drawn]
    assert {s.width_px for s in narrow} == {2.0}
    assert strokes(dataclasses.replace(style, silhouettes=False)) != drawn
