"""The command line: through a child process as a user runs it, or through main() in this
process where a test watches what happens inside (what is rendered, what is written)."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import weakref
import xml.etree.ElementTree as ET
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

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


CliRun = Callable[..., "tuple[int, str]"]


@pytest.fixture
def cli(capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch) -> CliRun:
    """Runs ``main(argv)`` in this process: ``(status, stderr)``. A Renderer made before
    main returns fails the test when main was meant to stop at the arguments (status 2)."""
    from ukiyoe.cli import main

    # main quiets Mesa's device-select layer through the environment; undo it afterwards.
    monkeypatch.setenv("NODEVICE_SELECT", os.environ.get("NODEVICE_SELECT", "1"))
    made: list[int] = []
    init = ue.Renderer.__init__

    def counted(self: ue.Renderer, *args: Any, **kwargs: Any) -> None:
        made.append(1)
        init(self, *args, **kwargs)

    monkeypatch.setattr(ue.Renderer, "__init__", counted)

    def run(*argv: str) -> tuple[int, str]:
        made.clear()
        capsys.readouterr()
        status = main(list(argv))
        err = capsys.readouterr().err
        assert status != 2 or not made, "a renderer was made before the arguments were checked"
        return status, err

    return run


def _one_error_line(stderr: str) -> bool:
    lines = stderr.splitlines()
    return len(lines) == 1 and lines[0].startswith("ukiyoe: error: ")


def _files_in(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir())


def _umask() -> int:
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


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
    paths = root.findall(".//{http://www.w3.org/2000/svg}path")
    assert paths and all(p.get("d", "").startswith("M") for p in paths)


def test_render_svg_for_plotters_reports_the_pen_travel(
    gpu: ue.AdapterInfo, tmp_path: Path, cube_obj: Path
) -> None:
    png, svg = tmp_path / "cube.png", tmp_path / "cube.svg"
    result = _run(
        "render", str(cube_obj), "-o", str(png), "--svg", str(svg), "--size", "160x120",
        "--svg-merge", "--svg-order",
    )  # fmt: skip
    assert result.returncode == 0, result.stderr
    travel = re.search(r"pen-up travel (\d+) px in stroke order, (\d+) px", result.stdout)
    assert travel is not None, result.stdout
    assert int(travel.group(2)) <= int(travel.group(1))
    layers = ET.parse(svg).getroot().findall("{http://www.w3.org/2000/svg}g")
    assert [g.get("id") for g in layers] == ["object-0"]


def test_render_line_settings_and_hidden_lines(
    gpu: ue.AdapterInfo, tmp_path: Path, cube_obj: Path
) -> None:
    out, svg = tmp_path / "lines.png", tmp_path / "lines.svg"
    result = _run(
        "render", str(cube_obj), "-o", str(out), "--size", "320x180", "--svg", str(svg),
        "--hidden-lines", "--line", "silhouette_width_scale=2", "--line", "crease_ink=#0000ff",
        "--line", "depth_width_factors=1.5,0.5",
    )  # fmt: skip
    assert result.returncode == 0, result.stderr
    text = svg.read_text()
    assert 'id="object-0-hidden"' in text and "stroke-dasharray" in text
    assert 'stroke="rgb(0,0,255)"' in text
    plain = tmp_path / "plain.png"
    assert _run("render", str(cube_obj), "-o", str(plain), "--size", "320x180").returncode == 0
    assert not np.array_equal(np.asarray(Image.open(out)), np.asarray(Image.open(plain)))


def test_render_in_oblique_projection(gpu: ue.AdapterInfo, tmp_path: Path, cube_obj: Path) -> None:
    images = []
    for projection in ("perspective", "oblique"):
        out = tmp_path / f"{projection}.png"
        result = _run(
            "render", str(cube_obj), "-o", str(out), "--size", "160x90", "--projection", projection
        )
        assert result.returncode == 0, result.stderr
        images.append(np.asarray(Image.open(out)))
    assert not np.array_equal(images[0], images[1])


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
    import imageio.v3 as iio

    out = tmp_path / "spin.gif"
    result = _run(
        "turntable", str(cube_obj), "-o", str(out), "--frames", "4", "--size", "96x64",
        "--fps", "20",
    )  # fmt: skip
    assert result.returncode == 0, result.stderr
    assert f"wrote {out} (4 frames)" in result.stdout
    with Image.open(out) as gif:
        assert gif.n_frames == 4 and gif.size == (96, 64) and gif.info["loop"] == 0
        assert gif.info["duration"] == 50
    frames = iio.imread(out, index=None)
    assert frames.shape[:3] == (4, 64, 96)
    assert not np.array_equal(frames[0], frames[1])  # it turns
    assert _files_in(tmp_path) == ["cube.obj", "spin.gif"]
    assert out.stat().st_mode & 0o777 == 0o666 & ~_umask()


def test_turntable_mp4_without_a_video_package_names_it_before_rendering(
    cli: CliRun, cube_obj: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    import ukiyoe._files as files

    monkeypatch.setattr(files, "video_backend", lambda: None)
    out = cube_obj.parent / "spin.mp4"
    status, err = cli("turntable", str(cube_obj), "-o", str(out), "--frames", "2")
    assert status == 2 and _one_error_line(err)
    assert "imageio-ffmpeg" in err and "pip install 'ukiyoe[mp4]'" in err
    assert not out.exists()


def test_turntable_mp4_when_a_video_package_is_installed(
    gpu: ue.AdapterInfo, tmp_path: Path, cube_obj: Path
) -> None:
    import ukiyoe._files as files

    if files.video_backend() is None:
        pytest.skip("neither imageio-ffmpeg nor av is installed")
    out = tmp_path / "spin.mp4"
    result = _run("turntable", str(cube_obj), "-o", str(out), "--frames", "3", "--size", "64x48")
    assert result.returncode == 0, result.stderr
    assert out.stat().st_size > 0 and _files_in(tmp_path) == ["cube.obj", "spin.mp4"]
    odd = _run("turntable", str(cube_obj), "-o", str(out), "--size", "63x48")
    assert odd.returncode == 2 and "even width and height" in odd.stderr


@pytest.mark.parametrize("look", [[], ["--projection", "oblique", "--hidden-lines"]])
def test_view_scripted_screenshot_lands_whole(
    gpu: ue.AdapterInfo, tmp_path: Path, cube_obj: Path, look: list[str]
) -> None:
    if shutil.which("xvfb-run") is None:
        pytest.skip("xvfb-run is not installed (apt-get install xvfb)")
    shot = tmp_path / "shot.png"
    result = subprocess.run(
        ["xvfb-run", "-a", sys.executable, "-m", "ukiyoe", "view", str(cube_obj),
         "--frames", "2", "--size", "64x48", "--screenshot", str(shot), *look],
        capture_output=True, text=True, timeout=300,
    )  # fmt: skip
    assert result.returncode == 0, result.stderr
    with Image.open(shot) as image:
        assert image.size == (64, 48)
    assert _files_in(tmp_path) == ["cube.obj", "shot.png"]


def test_bench_prints_a_table(gpu: ue.AdapterInfo, cube_obj: Path) -> None:
    result = _run("bench", str(cube_obj), "--frames", "1", "--size", "96x64")
    assert result.returncode == 0, result.stderr
    lines = result.stdout.splitlines()
    assert lines[0].split()[:3] == ["scene", "tris", "edges"] and "fps" in lines[0]
    row = lines[2].split()
    assert row[0] == "cube" and row[1] == "12"
    assert lines[0].rstrip().endswith("orbit fps  ahead fps")
    # fps, orbit fps, ahead fps
    assert float(row[-5]) > 0 and float(row[-2]) > 0 and float(row[-1]) > 0


def test_bench_soak_samples_memory_and_frame_time(gpu: ue.AdapterInfo) -> None:
    from ukiyoe.bench import run_soak

    samples = run_soak(6, size=(48, 32), every=2)
    assert [s.frame for s in samples] == [2, 4, 6]
    assert all(s.resident_mb > 0 and s.median_ms > 0 for s in samples)
    result = _run("bench", "--soak", "--frames", "3", "--size", "48x32")
    assert result.returncode == 0, result.stderr
    assert "resident MB" in result.stdout.splitlines()[0]


def test_info_names_the_adapter(gpu: ue.AdapterInfo) -> None:
    result = _run("info")
    assert result.returncode == 0, result.stderr
    assert f"ukiyoe {ue.__version__}" in result.stdout
    assert gpu.name in result.stdout and "largest image side" in result.stdout


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["render", "missing.obj", "-o", "x.png"], "no such mesh file"),
        (["render", "{cube}", "-o", "x.png", "--size", "0x10"], "argument --size: expected"),
        (["render", "{cube}", "-o", "x.png", "--size", "wide"], "WIDTHxHEIGHT"),
        (["render", "{cube}", "-o", "x.png", "--size", "20000x10"], "1 to 16384"),
        (["render", "{cube}", "-o", "x.png", "--style", "baroque"], "invalid choice"),
        (["render", "{cube}", "-o", "x.png", "--reference-scale", "9"], "--reference-scale"),
        (["render", "{cube}", "-o", "x.png", "--azimuth", "inf"], "--azimuth"),
        (["render", "{cube}", "-o", "x.png", "--elevation", "90"], "--elevation"),
        (["render", "{cube}", "-o", "x.png", "--elevation", "nan"], "--elevation"),
        (["render", "{cube}", "-o", "x.pdq"], "image file"),
        (["render", "{cube}", "-o", "x.png", "--svg", "x.txt"], "--svg"),
        (["render", "{cube}", "-o", "x.png", "--projection", "fisheye"], "invalid choice"),
        (["render", "{cube}", "-o", "x.png", "--line", "colour=1"], "NAME=VALUE"),
        (["render", "{cube}", "-o", "x.png", "--line", "crease_ink"], "NAME=VALUE"),
        (["render", "{cube}", "-o", "x.png", "--line", "taper_curve=0"], "taper_curve"),
        (["turntable", "{cube}", "-o", "x.gif", "--line", "ink=#zz"], "ink"),
        (["render", "{cube}"], "-o/--output"),
        (["turntable", "{cube}", "-o", "x.avi"], ".gif or .mp4"),
        (["turntable", "{cube}", "-o", "x.gif", "--frames", "0"], "--frames"),
        (["turntable", "{cube}", "-o", "x.gif", "--frames", "2.5"], "--frames"),
        (["turntable", "{cube}", "-o", "x.gif", "--fps", "1e9"], "--fps"),
        (["turntable", "{cube}", "-o", "x.gif", "--fps", "150"], "hundredths"),
        (["view", "{cube}", "--frames", "-3"], "--frames"),
        (["view", "{cube}", "--screenshot", "x.jpg"], "--screenshot"),
        (["bench", "--frames", "0"], "--frames"),
        (["bench", "--coherence", "--frames", "1"], "--frames"),
        (["bench", "--coherence", "--steps", "nan"], "--steps"),
        (["bench", "--coherence", "--motions", "spin"], "--motions"),
        (["bench", "--coherence", "--tessellation"], "not allowed"),
        (["bench", "{cube}", "{cube}.txt"], "MODEL"),
        (["nonsense"], "invalid choice"),
    ],
)
def test_bad_arguments_exit_2_before_rendering(
    cli: CliRun, cube_obj: Path, args: list[str], message: str
) -> None:
    status, err = cli(*(a.replace("{cube}", str(cube_obj)) for a in args))
    assert status == 2, err
    assert _one_error_line(err) and message in err
    assert _files_in(cube_obj.parent) == ["cube.obj"]


def test_bad_argument_from_a_shell_is_one_line_and_status_2(tmp_path: Path, cube_obj: Path) -> None:
    out = tmp_path / "spin.gif"
    result = _run("turntable", str(cube_obj), "-o", str(out), "--fps", "nan")
    assert result.returncode == 2
    assert result.stderr == (
        "ukiyoe: error: argument --fps: expected a number from 0.01 to 1000, got 'nan'\n"
    )
    assert not out.exists()


@pytest.mark.parametrize("fps", ["nan", "0", "-1", "inf", "-inf", "1e-9", "thirty"])
def test_bad_fps_exits_2_before_rendering_and_leaves_no_file(
    cli: CliRun, cube_obj: Path, fps: str
) -> None:
    out = cube_obj.parent / "spin.gif"
    status, err = cli("turntable", str(cube_obj), "-o", str(out), f"--fps={fps}", "--frames", "2")
    assert status == 2
    assert _one_error_line(err) and "argument --fps" in err and repr(fps) in err
    assert _files_in(cube_obj.parent) == ["cube.obj"]


@pytest.mark.parametrize("command", ["render", "turntable"])
def test_a_missing_output_folder_exits_2_before_rendering(
    cli: CliRun, cube_obj: Path, command: str
) -> None:
    out = cube_obj.parent / "no-such-folder" / ("out.png" if command == "render" else "out.gif")
    status, err = cli(command, str(cube_obj), "-o", str(out), "--size", "64x48")
    assert status == 2
    assert _one_error_line(err) and "-o/--output" in err and "does not exist" in err
    assert _files_in(cube_obj.parent) == ["cube.obj"]


def test_an_unwritable_destination_is_one_line_without_a_traceback(
    tmp_path: Path, cube_obj: Path
) -> None:
    # Tests run as root, which ignores permissions: a path under a regular file cannot be
    # written by anyone.
    out = cube_obj / "spin.gif"
    result = _run("turntable", str(cube_obj), "-o", str(out), "--frames", "2", "--size", "64x48")
    assert result.returncode in (1, 2)
    assert _one_error_line(result.stderr) and "is a file, not a folder" in result.stderr
    assert _files_in(tmp_path) == ["cube.obj"]


def test_a_failure_is_one_line_status_1_and_debug_shows_the_traceback(
    gpu: ue.AdapterInfo, tmp_path: Path
) -> None:
    bad = tmp_path / "bad.obj"
    bad.write_text("this is not a mesh\n")
    out = tmp_path / "bad.png"
    result = _run("render", str(bad), "-o", str(out), "--size", "64x48")
    assert result.returncode == 1
    assert _one_error_line(result.stderr) and "Traceback" not in result.stderr
    for debug in (["--debug", "render", str(bad)], ["render", str(bad), "--debug"]):
        traced = _run(*debug, "-o", str(out), "--size", "64x48")
        assert traced.returncode == 1
        assert "Traceback (most recent call last)" in traced.stderr
        assert traced.stderr.splitlines()[-1] == result.stderr.strip()
    assert _files_in(tmp_path) == ["bad.obj"]


def test_a_failing_svg_leaves_no_png(cli: CliRun, cube_obj: Path) -> None:
    png = cube_obj.parent / "cube.png"
    svg = cube_obj.parent / "missing" / "cube.svg"
    status, err = cli("render", str(cube_obj), "-o", str(png), "--svg", str(svg))
    assert status == 2 and _one_error_line(err) and "--svg" in err
    assert _files_in(cube_obj.parent) == ["cube.obj"]


def test_a_failure_while_writing_leaves_neither_output(
    gpu: ue.AdapterInfo, cli: CliRun, cube_obj: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    png, svg = cube_obj.parent / "cube.png", cube_obj.parent / "cube.svg"
    png.write_bytes(b"the old print")

    def full_disk(self: ue.Frame, path: object = None, **options: object) -> str:
        Path(str(path)).write_text("<svg")  # half written
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(ue.Frame, "to_svg", full_disk)
    status, err = cli("render", str(cube_obj), "-o", str(png), "--svg", str(svg), "--size", "64x48")
    assert status == 1, err
    assert _one_error_line(err) and "No space left on device" in err
    assert png.read_bytes() == b"the old print"
    assert _files_in(cube_obj.parent) == ["cube.obj", "cube.png"]


@pytest.mark.parametrize(
    ("error", "status", "message"),
    [
        (RuntimeError("device lost"), 1, "ukiyoe: error: device lost"),
        (KeyboardInterrupt(), 130, "ukiyoe: interrupted"),
    ],
)
def test_a_turntable_stopped_midway_leaves_no_partial_file(
    gpu: ue.AdapterInfo,
    cli: CliRun,
    cube_obj: Path,
    monkeypatch: pytest.MonkeyPatch,
    error: BaseException,
    status: int,
    message: str,
) -> None:
    out = cube_obj.parent / "spin.gif"
    out.write_bytes(b"the old spin")
    render = ue.Renderer.render_frames
    calls = []

    def fail_on_the_third(self: ue.Renderer, *args: object, **kwargs: object) -> Iterator[ue.Frame]:
        for frame in render(self, *args, **kwargs):  # type: ignore[arg-type]
            calls.append(1)
            if len(calls) == 3:
                raise error
            yield frame

    monkeypatch.setattr(ue.Renderer, "render_frames", fail_on_the_third)
    got, err = cli("turntable", str(cube_obj), "-o", str(out), "--frames", "4", "--size", "64x48")
    assert got == status and len(calls) == 3
    assert err.strip().splitlines()[-1] == message and "Traceback" not in err
    assert out.read_bytes() == b"the old spin"
    assert _files_in(cube_obj.parent) == ["cube.obj", "spin.gif"]


def test_turntable_streams_each_frame_to_the_writer(
    gpu: ue.AdapterInfo, cli: CliRun, cube_obj: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    import ukiyoe._files as files

    events: list[str] = []
    alive: list[int] = []
    written: list[weakref.ref[np.ndarray]] = []
    render, open_writer = ue.Renderer.render_frames, files.open_frame_writer

    def counted_render(self: ue.Renderer, *args: object, **kwargs: object) -> Iterator[ue.Frame]:
        for frame in render(self, *args, **kwargs):  # type: ignore[arg-type]
            events.append("render")
            yield frame

    class Recorder:
        def __init__(self, inner: files.FrameWriter) -> None:
            self.inner = inner

        def write(self, image: np.ndarray) -> None:
            events.append("write")
            alive.append(sum(ref() is not None for ref in written))  # earlier frames still held
            written.append(weakref.ref(image))
            self.inner.write(image)

        def close(self) -> None:
            events.append("close")
            self.inner.close()

    monkeypatch.setattr(ue.Renderer, "render_frames", counted_render)
    monkeypatch.setattr(files, "open_frame_writer", lambda *a: Recorder(open_writer(*a)))
    out = cube_obj.parent / "spin.gif"
    status, err = cli(
        "turntable", str(cube_obj), "-o", str(out), "--frames", "4", "--size", "64x48"
    )
    assert status == 0, err
    # Each frame goes to the file as soon as it is drawn, and is let go once written.
    assert events == ["render", "write"] * 4 + ["close"]
    assert alive == [0, 0, 0, 0]
    with Image.open(out) as gif:
        assert gif.n_frames == 4


def test_gif_writer_appends_each_frame_to_the_file(tmp_path: Path) -> None:
    from ukiyoe._files import GifWriter

    out = tmp_path / "ramp.gif"
    y, x = np.mgrid[0:48, 0:64]
    frames = [
        np.stack([x * 4, y * 5, np.full_like(x, 60 * i)], axis=-1).astype(np.uint8)
        for i in range(5)
    ]
    writer = GifWriter(out, 64, 48, fps=30.0)
    sizes = []
    for frame in frames:
        writer.write(frame)
        sizes.append(out.stat().st_size)
    writer.close()
    assert all(b > a for a, b in zip(sizes, sizes[1:])), sizes  # on disk as it goes
    with Image.open(out) as gif:
        assert gif.n_frames == 5 and gif.size == (64, 48) and gif.info["loop"] == 0
        durations = []
        for i, frame in enumerate(frames):
            gif.seek(i)
            durations.append(gif.info["duration"])
            back = np.asarray(gif.convert("RGB"), dtype=np.int16)
            assert np.abs(back - frame).mean() < 4, i
    assert durations == [30, 40, 30, 30, 40]  # hundredths, keeping to 30 fps
    with pytest.raises(ValueError, match="64x48"):
        GifWriter(tmp_path / "other.gif", 64, 48, fps=30.0).write(frames[0][:10])


def test_atomic_outputs_land_together_or_not_at_all(tmp_path: Path) -> None:
    from ukiyoe._files import atomic_outputs

    old, new = tmp_path / "old.txt", tmp_path / "new.txt"
    old.write_text("old")
    for error in (RuntimeError("boom"), KeyboardInterrupt()):
        with pytest.raises(type(error)), atomic_outputs(old, new) as (a, b):
            assert a.parent == tmp_path and a.suffix == ".txt"
            a.write_text("replaced")
            b.write_text("written")
            raise error
        assert old.read_text() == "old" and _files_in(tmp_path) == ["old.txt"]
    with atomic_outputs(old, new) as (a, b):
        a.write_text("replaced")
        b.write_text("written")
    assert old.read_text() == "replaced" and new.read_text() == "written"
    assert _files_in(tmp_path) == ["new.txt", "old.txt"]
    assert new.stat().st_mode & 0o777 == 0o666 & ~_umask()


def test_version() -> None:
    result = _run("--version")
    assert result.returncode == 0 and result.stdout.strip() == f"ukiyoe {ue.__version__}"


def test_bench_overhead_splits_a_frame_between_python_the_binding_and_the_core(
    gpu: ue.AdapterInfo,
) -> None:
    from ukiyoe.bench import format_overhead, run_overhead

    results = run_overhead((1, 20), size=(64, 36), frames=2, warmup=1)
    assert [r.objects for r in results] == [1, 20]
    assert all(r.describe_ms > 0 and r.frame_ms > 0 and r.render_frame_ms > 0 for r in results)
    assert results[1].strokes > results[0].strokes > 0
    table = format_overhead(results).splitlines()
    assert table[0].split()[:3] == ["objects", "strokes", "describe"]
    assert table[3].split()[:2] == ["20", str(results[1].strokes)]
