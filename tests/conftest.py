"""Shared fixtures: the GPU probe, seeded numpy, strict float errors and the test models.

GPU tests take the ``gpu`` fixture (or ``renderer``). Without an adapter they skip with the
reason; with ``UKIYOE_REQUIRE_GPU=1`` (CI) they fail instead, so CI cannot quietly skip.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest
import ukiyoe as ue

MODELS = Path(__file__).resolve().parents[1].parent / "shared" / "models"
"""The shared test models, ``../shared/models`` from the repository root."""

REQUIRE_GPU = os.environ.get("UKIYOE_REQUIRE_GPU") == "1"
EXPECT_LAVAPIPE = os.environ.get("UKIYOE_EXPECT_LAVAPIPE") == "1"

# Small images keep the suite fast on lavapipe; tests that need more say so.
SMALL = (320, 180)

_PROBE = """
import dataclasses, json, ukiyoe
print(json.dumps(dataclasses.asdict(ukiyoe.Renderer(16, 16).adapter)))
"""


def _probe_adapter() -> tuple[ue.AdapterInfo | None, str]:
    """Opens a renderer once, in a child process (a broken driver may crash it)."""
    try:
        result = subprocess.run(
            [sys.executable, "-c", _PROBE], capture_output=True, text=True, timeout=300
        )
    except subprocess.TimeoutExpired:
        return None, "opening a GPU adapter timed out after 300 s"
    if result.returncode != 0:
        lines = [line for line in result.stderr.strip().splitlines() if line.strip()]
        return None, lines[-1] if lines else f"the probe exited with {result.returncode}"
    return ue.AdapterInfo(**json.loads(result.stdout.strip().splitlines()[-1])), ""


@pytest.fixture(scope="session")
def adapter_probe() -> tuple[ue.AdapterInfo | None, str]:
    """``(adapter, "")`` when a renderer can be opened, else ``(None, reason)``."""
    return _probe_adapter()


@pytest.fixture(scope="session")
def gpu(adapter_probe: tuple[ue.AdapterInfo | None, str]) -> ue.AdapterInfo:
    """The adapter renderers open; skips (or fails under UKIYOE_REQUIRE_GPU=1) without one."""
    adapter, reason = adapter_probe
    if adapter is None:
        message = f"no GPU adapter: {reason}"
        if REQUIRE_GPU:
            pytest.fail(f"UKIYOE_REQUIRE_GPU=1 but {message}")
        pytest.skip(f"{message} (install mesa-vulkan-drivers for lavapipe)")
    return adapter


@pytest.fixture(scope="session")
def renderer(gpu: ue.AdapterInfo) -> ue.Renderer:
    """One small renderer shared by the session (tests that change options make their own)."""
    return ue.Renderer(*SMALL)


@pytest.fixture(autouse=True)
def _numpy_state() -> Iterator[None]:
    """Seeded RNG and floating-point errors raised, for every test."""
    old = np.seterr(all="raise")
    np.random.seed(20200611)  # noqa: NPY002 -- seeds code that draws from the global RNG
    try:
        yield
    finally:
        np.seterr(**old)


@pytest.fixture
def rng() -> np.random.Generator:
    """A seeded generator."""
    return np.random.default_rng(20200611)


def get_model(name: str) -> Path:
    """The path of shared test model ``name`` (e.g. ``"teapot"``); skips when absent."""
    path = MODELS / f"{name}.obj"
    if not path.is_file():
        pytest.skip(f"test model {path.name} not found in {MODELS} (the shared models folder)")
    return path


def cube_arrays(size: float = 1.0) -> tuple[np.ndarray, np.ndarray]:
    """A closed cube: 8 vertices, 12 triangles (18 edges, 12 of them creases)."""
    h = size / 2
    positions = np.array(
        [[x, y, z] for x in (-h, h) for y in (-h, h) for z in (-h, h)], dtype=np.float64
    )
    faces = np.array(
        [
            [0, 1, 3], [0, 3, 2], [4, 6, 7], [4, 7, 5],
            [0, 4, 5], [0, 5, 1], [2, 3, 7], [2, 7, 6],
            [0, 2, 6], [0, 6, 4], [1, 5, 7], [1, 7, 3],
        ]
    )  # fmt: skip
    return positions, faces


def cube_scene(**object_options: object) -> ue.Scene:
    """A cube at the origin with a light, styled by ``object_options`` (add_mesh keywords)."""
    scene = ue.Scene()
    scene.add_mesh(cube_arrays(), **object_options)  # type: ignore[arg-type]
    scene.add_light((-3.0, 5.0, 4.0))
    return scene


def torus_and_box_scene() -> ue.Scene:
    """A procedural scene: a torus (silhouettes) beside a box (creases and corners)."""
    major, minor, n, m = 1.0, 0.35, 40, 16
    u, v = np.meshgrid(np.arange(n) * 2 * np.pi / n, np.arange(m) * 2 * np.pi / m, indexing="ij")
    ring = major + minor * np.cos(v)
    positions = np.stack([ring * np.cos(u), minor * np.sin(v), ring * np.sin(u)], -1)
    i, j = np.meshgrid(np.arange(n), np.arange(m), indexing="ij")
    a, b = i * m + j, ((i + 1) % n) * m + j
    c, d = ((i + 1) % n) * m + (j + 1) % m, i * m + (j + 1) % m
    faces = np.concatenate([np.stack([a, b, c], -1), np.stack([a, c, d], -1)]).reshape(-1, 3)
    scene = ue.Scene()
    scene.add_mesh((positions.reshape(-1, 3), faces), colour="#2b4c7e")
    corners = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], float)
    quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    box_faces = [t for q in quads for t in ((q[0], q[1], q[2]), (q[0], q[2], q[3]))]
    place = np.eye(4)
    place[:3, 3] = (1.6, -0.4, -0.4)
    scene.add_mesh((corners * 0.8, np.array(box_faces)), colour="#b5452b", transform=place)
    scene.add_default_light()
    return scene


def cube_camera() -> ue.Camera:
    """A view of the unit cube showing three faces."""
    return ue.Camera.look_at((2.2, 1.8, 3.0), (0.0, 0.0, 0.0), fov_y_deg=40.0)


def pytest_addoption(parser: pytest.Parser) -> None:
    parser.addoption(
        "--regenerate-references",
        action="store_true",
        help="rewrite tests/reference/*.png from this run (do it on lavapipe)",
    )


@pytest.fixture
def regenerate_references(request: pytest.FixtureRequest) -> bool:
    """Whether ``--regenerate-references`` was given."""
    return bool(request.config.getoption("--regenerate-references"))
