"""The command line, through a child process as a user runs it."""

from __future__ import annotations

import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
import ukiyoe as ue
from conftest import cube_arrays
from PIL import Image


def _run(*args: str, cwd: Path | None = None) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "ukiyoe", *args],
        capture_output=True,
        text=True,
        timeout=600,
        cwd=cwd,
    )


@pytest.fixture
def cube_obj(tmp_path: Path) -> Path:
    positions, faces = cube_arrays()
    lines = [f"v {x} {y} {z}" for x, y, z in positions]
    lines += [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in faces]
    path = tmp_path / "cube.obj"
    path.write_text("\n".join(lines) + "\n")
    return path


def test_demo_writes_a_print(gpu: ue.AdapterInfo, tmp_path: Path) -> None:
    out = tmp_path / "demo.png"
    result = _run("demo", "-o", str(out), "--size", "320x180")
    assert result.returncode == 0, result.stderr
    assert f"wrote {out}" in result.stdout
    image = np.asarray(Image.open(out))
    assert image.shape == (180, 320, 4)
    assert len(np.unique(image[..., :3].reshape(-1, 3), axis=0)) > 200
    assert image[..., :3].std() > 20


def test_demo_default_name(gpu: ue.AdapterInfo, tmp_path: Path) -> None:
    result = _run("demo", "--size", "160x90", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert (tmp_path / "ukiyoe-demo.png").is_file()


def test_render_with_svg(gpu: ue.AdapterInfo, tmp_path: Path, cube_obj: Path) -> None:
    png, svg = tmp_path / "cube.png", tmp_path / "cube.svg"
    result = _run(
        "render", str(cube_obj), "-o", str(png), "--svg", str(svg), "--size", "320x180",
        "--azimuth", "40", "--elevation", "25", "--style", "night",
    )  # fmt: skip
    assert result.returncode == 0, result.stderr
    with Image.open(png) as image:
        assert image.size == (320, 180)
    root = ET.parse(svg).getroot()
    paths = root.findall("{http://www.w3.org/2000/svg}path")
    assert paths and all(p.get("d", "").startswith("M") for p in paths)


def test_render_styles_differ(gpu: ue.AdapterInfo, tmp_path: Path, cube_obj: Path) -> None:
    images = []
    for style in ("edo", "ink-only"):
        out = tmp_path / f"{style}.png"
        result = _run("render", str(cube_obj), "-o", str(out), "--size", "160x90", "--style", style)
        assert result.returncode == 0, result.stderr
        images.append(np.asarray(Image.open(out)))
    assert not np.array_equal(images[0], images[1])


def test_turntable_gif_has_the_asked_frames(
    gpu: ue.AdapterInfo, tmp_path: Path, cube_obj: Path
) -> None:
    out = tmp_path / "spin.gif"
    result = _run("turntable", str(cube_obj), "-o", str(out), "--frames", "4", "--size", "96x64")
    assert result.returncode == 0, result.stderr
    with Image.open(out) as gif:
        assert gif.n_frames == 4 and gif.size == (96, 64)


def test_turntable_mp4_needs_a_video_backend(tmp_path: Path, cube_obj: Path) -> None:
    import importlib.util

    if any(importlib.util.find_spec(m) for m in ("imageio_ffmpeg", "av")):
        pytest.skip("a video backend is installed")
    result = _run("turntable", str(cube_obj), "-o", str(tmp_path / "spin.mp4"), "--frames", "2")
    assert result.returncode == 2 and "pip install imageio-ffmpeg" in result.stderr
    assert not (tmp_path / "spin.mp4").exists()


def test_bench_prints_a_table(gpu: ue.AdapterInfo, cube_obj: Path) -> None:
    result = _run("bench", str(cube_obj), "--frames", "1", "--size", "96x64")
    assert result.returncode == 0, result.stderr
    lines = result.stdout.splitlines()
    assert lines[0].split()[:3] == ["scene", "tris", "edges"] and "fps" in lines[0]
    row = lines[2].split()
    assert row[0] == "cube" and row[1] == "12"
    assert float(row[-3]) > 0  # fps


def test_info_names_the_adapter(gpu: ue.AdapterInfo) -> None:
    result = _run("info")
    assert result.returncode == 0, result.stderr
    assert f"ukiyoe {ue.__version__}" in result.stdout
    assert gpu.name in result.stdout and "largest image side" in result.stdout


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["render", "missing.obj", "-o", "x.png"], "no such mesh file"),
        (["render", "{cube}", "-o", "x.png", "--size", "0x10"], "size must be positive"),
        (["render", "{cube}", "-o", "x.png", "--size", "wide"], "WIDTHxHEIGHT"),
        (["render", "{cube}", "-o", "x.png", "--style", "baroque"], "invalid choice"),
        (["render", "{cube}", "-o", "x.png", "--reference-scale", "9"], "reference_scale"),
        (["turntable", "{cube}", "-o", "x.avi"], ".gif or .mp4"),
        (["turntable", "{cube}", "-o", "x.gif", "--frames", "0"], "--frames"),
        (["bench", "--frames", "0"], "--frames"),
    ],
)
def test_bad_arguments_exit_2_with_the_reason(
    tmp_path: Path, cube_obj: Path, args: list[str], message: str
) -> None:
    result = _run(*(a.replace("{cube}", str(cube_obj)) for a in args), cwd=tmp_path)
    assert result.returncode == 2
    assert message in result.stderr
    assert "Traceback" not in result.stderr


def test_version() -> None:
    result = _run("--version")
    assert result.returncode == 0 and result.stdout.strip() == f"ukiyoe {ue.__version__}"
