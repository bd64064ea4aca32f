"""Batch rendering (``ue.batch``, ``ukiyoe batch``): items and manifest, outputs equal to
``render_frame``, resuming after a kill, bad models and dead workers as error rows, Ray, and
the checks on jobs and options."""

from __future__ import annotations

import hashlib
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import trimesh
import ukiyoe as ue
from PIL import Image
from ukiyoe.batching import Job, Style, View, Worker, load_job
from ukiyoe.batching.backends import LocalPool, import_ray
from ukiyoe.batching.manifest import import_parquet
from ukiyoe.batching.run import run_job
from ukiyoe.batching.worker import camera_for

SIZE = (160, 90)


def _write_models(folder: Path) -> list[Path]:
    """Two small procedural models as OBJ: a box and an icosphere."""
    folder.mkdir(parents=True, exist_ok=True)
    box = folder / "box.obj"
    trimesh.creation.box((1.0, 0.6, 0.8)).export(box)
    ball = folder / "ball.obj"
    trimesh.creation.icosphere(subdivisions=1).export(ball)
    return [box, ball]


def _job(models: list[Path], out: Path, **fields: object) -> Job:
    options: dict[str, object] = {
        "views": 2,
        "styles": ("edo", "ink-only"),
        "sizes": (SIZE,),
    }
    options.update(fields)
    return Job(tuple(str(m) for m in models), out, **options)  # type: ignore[arg-type]


def _manifest(out: Path) -> list[dict]:
    return [json.loads(line) for line in (out / "manifest.jsonl").read_text().splitlines()]


def _partials(folder: Path) -> list[Path]:
    return [p for p in folder.rglob("*") if ".partial" in p.name]


def _sha(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


@pytest.fixture(scope="module")
def local_runs(
    tmp_path_factory: pytest.TempPathFactory, gpu: ue.AdapterInfo
) -> tuple[list[Path], dict[int, tuple[Job, ue.BatchSummary]]]:
    """The small job with every output, run with 1 and with 2 local workers."""
    root = tmp_path_factory.mktemp("batch")
    models = _write_models(root / "models")
    runs = {}
    for workers in (1, 2):
        job = _job(models, root / f"out{workers}", svg=True, strokes="npz", ids=True)
        runs[workers] = (job, ue.batch(job, workers=workers, progress=False))
    return models, runs


@pytest.mark.parametrize("workers", [1, 2])
def test_local_job_writes_every_item_and_its_manifest_row(
    local_runs: tuple[list[Path], dict[int, tuple[Job, ue.BatchSummary]]], workers: int
) -> None:
    _, runs = local_runs
    job, summary = runs[workers]
    items = job.items()
    assert len(items) == 2 * 2 * 2
    assert (summary.total, summary.rendered, summary.skipped, summary.failed) == (8, 8, 0, 0)
    rows = _manifest(job.output)
    assert [r["key"] for r in rows] == [i.key for i in items]
    assert {r["status"] for r in rows} == {"ok"}
    assert len({r["worker"] for r in rows}) == workers
    for row in rows:
        assert set(row["outputs"]) == {"png", "svg", "strokes", "ids"}
        for kind, relative in row["outputs"].items():
            assert _sha(job.output / relative) == row["sha256"][kind]
        assert row["size"] == list(SIZE)
        assert len(row["input_hash"]) == 64
        assert row["timings"]["total"] > 0 and row["timings"]["write"] > 0
    with Image.open(job.output / rows[0]["outputs"]["png"]) as image:
        assert image.size == SIZE
    assert not _partials(job.output)


def test_outputs_do_not_depend_on_the_workers(
    local_runs: tuple[list[Path], dict[int, tuple[Job, ue.BatchSummary]]],
) -> None:
    _, runs = local_runs
    one, two = (_manifest(runs[w][0].output) for w in (1, 2))
    assert [r["sha256"] for r in one] == [r["sha256"] for r in two]
    assert [r["input_hash"] for r in one] == [r["input_hash"] for r in two]


def test_batch_outputs_equal_render_frame(
    local_runs: tuple[list[Path], dict[int, tuple[Job, ue.BatchSummary]]], tmp_path: Path
) -> None:
    _, runs = local_runs
    job, _ = runs[2]
    for item in job.items():
        scene = ue.Scene.from_model(item.model, item.style.preset)
        preset = item.style.preset
        renderer = ue.Renderer(*item.size, paper=preset.paper, background=preset.background)
        camera = ue.Camera.fit(scene, item.view.azimuth_deg, item.view.elevation_deg, 16 / 9)
        assert camera == camera_for(scene, item.view, renderer.aspect)
        frame = renderer.render_frame(scene, camera, keep_ids=True)
        expected = frame.save(tmp_path / "expected.png")
        stem = job.output / item.stem
        assert (stem.parent / (stem.name + ".png")).read_bytes() == expected.read_bytes()
        assert (stem.parent / (stem.name + ".svg")).read_text() == frame.to_svg()
        strokes = np.load(stem.parent / (stem.name + ".strokes.npz"))
        assert strokes["id"].tolist() == [s.id for s in frame.strokes]
        assert np.array_equal(strokes["edges"], np.concatenate([s.edges for s in frame.strokes]))
        assert strokes["point_start"][-1] == len(strokes["points"])
        ids = np.load(stem.parent / (stem.name + ".ids.npz"))["ids"]
        assert ids.dtype == np.uint32 and np.array_equal(ids, frame.ids)


def test_rerun_skips_finished_items_and_redoes_changed_ones(
    gpu: ue.AdapterInfo, tmp_path: Path
) -> None:
    models = _write_models(tmp_path / "models")
    job = _job(models, tmp_path / "out", styles=("edo",))
    first = ue.batch(job, workers=1, progress=False)
    assert first.rendered == 4
    rows = _manifest(job.output)
    # One picture damaged, one model changed: those items alone are drawn again.
    (job.output / rows[0]["outputs"]["png"]).write_bytes(b"not a png")
    trimesh.creation.icosphere(subdivisions=2).export(models[1])
    again = ue.batch(job, workers=1, progress=False)
    statuses = {r["key"]: r["status"] for r in _manifest(job.output)}
    assert statuses == {
        rows[0]["key"]: "ok",
        rows[1]["key"]: "skipped",
        rows[2]["key"]: "ok",
        rows[3]["key"]: "ok",
    }
    assert (again.rendered, again.skipped) == (3, 1)
    assert _sha(job.output / rows[0]["outputs"]["png"]) == rows[0]["sha256"]["png"]


def _cli_batch(models: Path, out: Path, *options: str) -> subprocess.Popen:
    command = [sys.executable, "-m", "ukiyoe", "batch", str(models), "-o", str(out)]
    return subprocess.Popen(
        [*command, "--views", "12", "--size", "160x90", "--workers", "1", "--quiet", *options],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,  # its own process group, so the signal reaches its workers
    )


def _wait_for_rows(out: Path, count: int, process: subprocess.Popen) -> list[dict]:
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline:
        manifest = out / "manifest.jsonl"
        lines = manifest.read_text().splitlines() if manifest.is_file() else []
        if len(lines) >= count:
            return [json.loads(line) for line in lines[:count]]
        assert process.poll() is None, process.communicate()
        time.sleep(0.05)
    raise AssertionError(f"no {count} rows in {out / 'manifest.jsonl'} after 120 s")


def test_resume_after_the_job_is_killed(gpu: ue.AdapterInfo, tmp_path: Path) -> None:
    models = tmp_path / "models"
    _write_models(models)
    out = tmp_path / "out"
    process = _cli_batch(models, out)
    before = _wait_for_rows(out, 3, process)
    os.killpg(process.pid, signal.SIGKILL)
    process.wait(30)
    killed_rows = _manifest(out)
    assert 3 <= len(killed_rows) < 24, "the job finished before it was killed"
    # The rerun: what the killed run finished is skipped, the rest is drawn.
    job = Job((str(models),), out, views=12, sizes=(SIZE,))
    summary = ue.batch(job, workers=1, progress=False)
    rows = _manifest(out)
    assert len(rows) == 24 and [r["key"] for r in rows] == [i.key for i in job.items()]
    done = {r["key"] for r in killed_rows if r["status"] == "ok"}
    assert {r["key"] for r in before} <= done
    assert {r["key"] for r in rows if r["status"] == "skipped"} == done
    assert {r["status"] for r in rows if r["key"] not in done} == {"ok"}
    assert (summary.skipped, summary.rendered) == (len(done), 24 - len(done))
    assert not _partials(out)
    for row in rows:
        png = out / row["outputs"]["png"]
        assert _sha(png) == row["sha256"]["png"]
        with Image.open(png) as image:
            image.load()  # the whole file decodes
            assert image.size == SIZE


def test_ctrl_c_stops_cleanly(gpu: ue.AdapterInfo, tmp_path: Path) -> None:
    models = tmp_path / "models"
    _write_models(models)
    out = tmp_path / "out"
    process = _cli_batch(models, out)
    _wait_for_rows(out, 2, process)
    os.killpg(process.pid, signal.SIGINT)  # as the terminal does: the whole group
    stdout, stderr = process.communicate(timeout=120)
    assert process.returncode == 130, stderr
    assert stderr.strip().splitlines()[-1] == (
        "ukiyoe: interrupted; run the same command again to resume"
    )
    assert "(interrupted)" in stdout
    rows = _manifest(out)
    assert 2 <= len(rows) < 24 and {r["status"] for r in rows} == {"ok"}
    assert len({r["key"] for r in rows}) == len(rows)
    assert not _partials(out)
    assert all(_sha(out / r["outputs"]["png"]) == r["sha256"]["png"] for r in rows)


def test_a_corrupt_model_is_one_error_row_per_item(gpu: ue.AdapterInfo, tmp_path: Path) -> None:
    models = _write_models(tmp_path / "models")
    garbage = tmp_path / "models" / "garbage.obj"
    garbage.write_bytes(bytes(range(256)) * 8)
    truncated = tmp_path / "models" / "truncated.ply"
    data = trimesh.exchange.ply.export_ply(trimesh.creation.icosphere(), encoding="binary")
    truncated.write_bytes(data[: len(data) // 3])
    job = _job([*models, garbage, truncated], tmp_path / "out", styles=("edo",))
    summary = ue.batch(job, workers=2, progress=False)
    rows = _manifest(job.output)
    errors = [r for r in rows if r["status"] == "error"]
    assert (
        sorted(Path(r["model"]).name for r in errors) == ["garbage.obj"] * 2 + ["truncated.ply"] * 2
    )
    for row in errors:
        assert row["model"] in row["error"] and "\n" not in row["error"]
        assert row["outputs"] == {}
    assert [r["status"] for r in rows if r not in errors] == ["ok"] * 4
    assert (summary.rendered, summary.failed) == (4, 4)
    assert not (job.output / "garbage").exists() or not list((job.output / "garbage").iterdir())


class CrashingWorker(Worker):
    """Dies (SIGKILL) on any model called crash.obj, as a segfaulting driver would."""

    def render(self, item):  # type: ignore[no-untyped-def]
        if item.model.name == "crash.obj":
            os.kill(os.getpid(), signal.SIGKILL)
        return super().render(item)


def test_a_dead_worker_is_an_error_row_and_the_job_goes_on(
    gpu: ue.AdapterInfo, tmp_path: Path
) -> None:
    models = _write_models(tmp_path / "models")
    crash = tmp_path / "models" / "crash.obj"
    crash.write_bytes(models[0].read_bytes())
    job = _job([models[0], crash, models[1]], tmp_path / "out", styles=("edo",), views=1)
    summary = run_job(job, LocalPool(job, 2, worker_class=CrashingWorker), retries=1)
    rows = _manifest(job.output)
    assert [r["status"] for r in rows] == ["ok", "error", "ok"]
    assert "was killed by SIGKILL" in rows[1]["error"] and "tried 2 times" in rows[1]["error"]
    assert str(crash) in rows[1]["error"]
    assert (summary.rendered, summary.failed) == (2, 1)


def test_ray_writes_the_same_outputs_as_the_local_pool(
    local_runs: tuple[list[Path], dict[int, tuple[Job, ue.BatchSummary]]], tmp_path: Path
) -> None:
    pytest.importorskip("ray", reason="Ray is not installed: pip install 'ukiyoe[ray]'")
    models, runs = local_runs
    local, _ = runs[2]
    job = _job(models, tmp_path / "ray", svg=True, strokes="npz", ids=True)
    summary = ue.batch(job, workers=2, ray=True, progress=False)
    assert (summary.backend, summary.rendered, summary.failed) == ("ray", 8, 0)
    rows, expected = _manifest(job.output), _manifest(local.output)
    assert [r["key"] for r in rows] == [r["key"] for r in expected]
    assert [r["sha256"] for r in rows] == [r["sha256"] for r in expected]
    assert [r["input_hash"] for r in rows] == [r["input_hash"] for r in expected]
    assert all(r["worker"].startswith("ray-") for r in rows)
    for row in rows:
        ours, theirs = job.output / row["outputs"]["png"], local.output / row["outputs"]["png"]
        assert ours.read_bytes() == theirs.read_bytes()


def test_parquet_manifest(gpu: ue.AdapterInfo, tmp_path: Path) -> None:
    pq = pytest.importorskip("pyarrow.parquet", reason="pyarrow is not installed")
    models = _write_models(tmp_path / "models")
    job = _job(models[:1], tmp_path / "out", styles=("edo",), parquet=True)
    ue.batch(job, workers=1, progress=False)
    table = pq.read_table(job.output / "manifest.parquet").to_pylist()
    rows = _manifest(job.output)
    assert [r["key"] for r in table] == [r["key"] for r in rows]
    assert [r["sha256.png"] for r in table] == [r["sha256"]["png"] for r in rows]
    assert all(r["timings.total"] > 0 for r in table)


def test_missing_extras_say_how_to_install_them(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "ray", None)
    with pytest.raises(
        RuntimeError, match=r"^ukiyoe batch --ray needs Ray: pip install 'ukiyoe\[ray\]'$"
    ):
        import_ray()
    monkeypatch.setitem(sys.modules, "pyarrow", None)
    with pytest.raises(RuntimeError, match=r"needs pyarrow: pip install 'ukiyoe\[parquet\]'"):
        import_parquet()


def test_items_from_a_job_file_with_cameras_and_camera_files(tmp_path: Path) -> None:
    _write_models(tmp_path / "models")
    (tmp_path / "models" / "ball.cameras.json").write_text(
        json.dumps([{"name": "top", "eye": [0, 5, 0.1]}, {"eye": [3, 0, 0], "fov": 50}])
    )
    file = tmp_path / "job.toml"
    file.write_text(
        """
inputs = ["models/*.obj"]
output = "out"
sizes = ["160x90", "320x180"]
camera_files = true
styles = ["night", {preset = "edo", name = "thick", lines = {stroke_width_px = 4.0}}]
[[cameras]]
name = "front"
eye = [0, 0.5, 4]
[[cameras]]
azimuth = 90
elevation = 10
"""
    )
    job = load_job(file)
    assert job.output == tmp_path / "out"
    keys = [item.key for item in job.items()]
    assert len(keys) == 2 * 2 * 2 * 2 and len(set(keys)) == len(keys)
    assert keys[0] == "ball/top/night/160x90"
    assert "ball/cam1/thick/320x180" in keys and "box/front/thick/160x90" in keys
    assert "box/cam1/night/320x180" in keys and not any("ball/front" in k for k in keys)
    thick = job.styles[1]
    assert thick.lines == (("stroke_width_px", 4.0),)
    # The settings an item's hash covers change with each of its inputs.
    item = job.items()[0]
    settings = job.settings(item)
    assert settings["view"]["eye"] == [0.0, 5.0, 0.1] and settings["outputs"] == {"png": ".png"}
    assert load_job(file, svg=True).settings(item)["outputs"] == {"png": ".png", "svg": ".svg"}


BAD_JOBS = [
    ('inputs = ["m"]\noutput = "o"\ncolour = 1', "unknown field 'colour'"),
    ('inputs = ["m"]\noutput = "o"\nviews = 0', "views must be a whole number"),
    ('inputs = ["m"]\noutput = "o"\nsizes = ["0x90"]', "sizes must be WIDTHxHEIGHT"),
    ('inputs = ["m"]\noutput = "o"\nstyles = ["kabuki"]', "styles[0]: unknown preset 'kabuki'"),
    ('inputs = ["m"]\noutput = "o"\nstrokes = "csv"', "strokes must be 'npz' or 'json'"),
    ('inputs = ["m"]\noutput = "o"\nsvg = "yes"', "svg must be true or false"),
    ('inputs = ["m"]\noutput = "o"\n[[cameras]]\nfov = 30', "cameras[0] needs eye"),
    (
        'inputs = ["m"]\noutput = "o"\n[[cameras]]\neye = [0, 1]',
        "cameras[0]: eye must be 3 numbers",
    ),
    (
        'inputs = ["m"]\noutput = "o"\nstyles = [{preset = "edo", lines = {link_depth = -1}}]',
        "styles[0]: style lines: link_depth",
    ),
    ('output = "o"', "inputs is missing"),
    ('inputs = ["m"]\noutput = "o"\nsizes = 5', "sizes must be a list"),
    ("inputs = [", "not valid TOML"),
]


@pytest.mark.parametrize(("text", "message"), BAD_JOBS)
def test_bad_job_files_name_the_field(tmp_path: Path, text: str, message: str) -> None:
    _write_models(tmp_path / "m")
    file = tmp_path / "job.toml"
    file.write_text(text + "\n")
    with pytest.raises((ValueError, TypeError)) as error:
        load_job(file).items()
    assert message in str(error.value)
    assert str(file) in str(error.value)


def test_bad_job_values_name_the_field(tmp_path: Path) -> None:
    with pytest.raises(ValueError, match="view name must be"):
        View("a/b")
    with pytest.raises(ValueError, match="views must differ, 'x' is given twice"):
        Job(("m.obj",), tmp_path, views=(View("x"), View("x", azimuth_deg=90)))
    with pytest.raises(ValueError, match="unknown preset"):
        Style("sumi")
    with pytest.raises(ValueError, match="inputs: no such file or folder: 'nothing.obj'"):
        Job(("nothing.obj",), tmp_path).items()
    with pytest.raises(ValueError, match=r"inputs: '.*/\*\.stl' matched no mesh files"):
        Job((str(tmp_path / "*.stl"),), tmp_path).items()
    with pytest.raises(ValueError, match="workers must be a whole number"):
        ue.batch(Job(("nothing.obj",), tmp_path), workers=0)
    yaml = tmp_path / "job.yaml"
    yaml.write_text("inputs: [m]\n")
    try:
        import yaml as _  # noqa: F401
    except ImportError:
        with pytest.raises(ValueError, match="needs PyYAML: pip install pyyaml"):
            load_job(yaml)
    else:
        with pytest.raises(ValueError, match="output is missing"):
            load_job(yaml)


@pytest.mark.parametrize(
    ("arguments", "message"),
    [
        (["-o", "out"], "argument INPUT: expected mesh files"),
        (["MODELS"], "argument -o/--output: expected the output folder"),
        (["MODELS", "-o", "out", "--style", "edo,kabuki"], "argument --style: expected some of"),
        (["MODELS", "-o", "out", "--size", "0x9"], "argument --size: expected WIDTHxHEIGHT"),
        (["MODELS", "-o", "out", "--views", "0"], "argument --views: expected a whole number"),
        (["MODELS", "-o", "out", "--line", "link_depth=-1"], "argument --line: "),
        (["MODELS/none.obj", "-o", "out"], "argument INPUT: inputs: no such file"),
        (["MODELS", "-o", "MODELS/box.obj"], "argument -o/--output: "),
        (["--job", "nowhere.toml", "-o", "out"], "argument --job: no such job file"),
    ],
)
def test_bad_batch_options_are_one_line_usage_errors(
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
    monkeypatch: pytest.MonkeyPatch,
    arguments: list[str],
    message: str,
) -> None:
    from ukiyoe.cli import main

    _write_models(tmp_path / "models")
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("NODEVICE_SELECT", os.environ.get("NODEVICE_SELECT", "1"))
    argv = [a.replace("MODELS", str(tmp_path / "models")) for a in arguments]
    assert main(["batch", *argv]) == 2
    err = capsys.readouterr().err
    assert len(err.splitlines()) == 1 and err.startswith(f"ukiyoe: error: {message}"), err
    assert not (tmp_path / "out").exists()


def test_cli_batch_reports_failures(
    gpu: ue.AdapterInfo, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    from ukiyoe.cli import main

    models = _write_models(tmp_path / "models")
    (tmp_path / "models" / "bad.obj").write_text("v 0 0\nf 1 2 3\n")
    out = tmp_path / "out"
    status = main(["batch", str(tmp_path / "models"), "-o", str(out), "--size", "160x90", "-q"])
    captured = capsys.readouterr()
    assert status == 1
    assert "2 rendered, 0 skipped, 1 failed of 3 items" in captured.out
    assert captured.err.strip() == (
        f'ukiyoe: error: 1 of 3 items failed (status "error" in {out / "manifest.jsonl"})'
    )
    assert len(models) == 2


@pytest.mark.parametrize(
    "name", ["job", "worker", "backends", "manifest", "run"], ids=lambda n: f"batching.{n}"
)
def test_every_public_name_of_batching_is_documented(name: str) -> None:
    import importlib
    import inspect

    module = importlib.import_module(f"ukiyoe.batching.{name}")
    assert module.__doc__
    for attr in module.__all__:
        value = getattr(module, attr)
        if inspect.isclass(value) or inspect.isfunction(value):
            assert inspect.getdoc(value), f"{attr} has no docstring"
        if inspect.isclass(value) and value.__module__ == module.__name__:
            for member, item in vars(value).items():
                if not member.startswith("_") and (
                    inspect.isfunction(item) or isinstance(item, (property, classmethod))
                ):
                    assert inspect.getdoc(item), f"{attr}.{member} has no docstring"


def test_batch_benchmark_table() -> None:
    from ukiyoe.bench import BatchBench, BatchBenchResult, format_batch

    def result(name: str, workers: int, seconds: float) -> BatchBenchResult:
        return BatchBenchResult(name, workers, 100, seconds, 0.0, 40.0, 20.0, 120.0, 0.9, 231e3)

    bench = BatchBench(
        [result("local", 1, 20.0), result("local", 2, 10.0), result("ray", 2, 12.5)],
        skip_ms=1.2,
        ray_start_s=4.5,
        ray_call_ms=1.7,
    )
    text = format_batch(bench)
    assert "local, 2 workers     100   10.00    10.00" in text
    assert "+2.50 s wall (+25 %, +25.0 ms per item)" in text
    assert "1.20 ms per item skipped" in text
