"""The scaling study (``ukiyoe bench --scaling``): points, table and plots."""

from __future__ import annotations

import pytest
from ukiyoe import cli
from ukiyoe.scaling import ScalingPoint, _measure, format_scaling, plot_scaling, run_scaling


def test_a_point_measures_its_scene_and_memory() -> None:
    point = _measure("objects", 8, 1)
    assert (point.objects, point.triangles) == (8, 96)
    assert (point.width, point.height, point.reference_scale) == (1280, 720, 1.0)
    assert point.frame_ms > 0 and point.plain_ms > 0 and point.strokes > 0
    assert point.peak_resident_mb > 10
    assert "objects" in format_scaling([point]).splitlines()[2]


def test_the_reference_series_sets_the_reference_scale() -> None:
    point = _measure("reference", 0.25, 1)
    assert point.reference_scale == 0.25 and point.triangles == 20 * 4**6


def test_unknown_series_are_refused() -> None:
    with pytest.raises(ValueError, match="unknown series"):
        run_scaling(["polygons"])


def _points(series: str) -> list[ScalingPoint]:
    return [
        ScalingPoint(series, v, int(1000 * v), 1, 1280, 720, 1.0, 10.0 * v, 5.0 * v, 3, 100.0)
        for v in (1.0, 10.0, 100.0)
    ]


def test_each_series_is_plotted_to_its_own_png(tmp_path) -> None:
    written = plot_scaling(_points("triangles") + _points("objects"), tmp_path / "plots")
    assert [p.name for p in written] == ["scaling-triangles.png", "scaling-objects.png"]
    for path in written:
        assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_plots_need_the_scaling_study(capsys) -> None:
    assert cli.main(["bench", "--plots", "out"]) == 2
    assert "--plots: only with --scaling" in capsys.readouterr().err
