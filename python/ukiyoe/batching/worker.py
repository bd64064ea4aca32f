"""The worker side of a batch: one :class:`Worker` per process or Ray actor renders items
and writes their files.

A worker keeps what is costly to make: a :class:`Renderer` per size and look (its device and
uploaded meshes) and the meshes it has read, by path. Every item starts from
:meth:`Renderer.reset`, so its pictures depend on its inputs alone, never on which worker drew
it or what it drew before: they are the bytes a fresh renderer's ``render_frame`` saves.
"""

from __future__ import annotations

import dataclasses
import hashlib
import io
import json
import os
import time
import zipfile
from collections import OrderedDict
from pathlib import Path
from typing import Any

import numpy as np

from .._files import atomic_outputs
from ..camera import Camera
from ..frame import Frame
from ..renderer import Renderer
from ..scene import Scene, load_meshes
from .job import Item, Job, View

__all__ = ["Worker", "camera_for", "failure", "npz_bytes", "strokes_arrays", "strokes_json"]

_RENDERERS = 4
"""Renderers a worker keeps (by size and look), least recently used dropped first."""
_MODELS = 8
"""Models a worker keeps loaded, least recently used dropped first."""


class Worker:
    """Renders the items of ``job`` one at a time; ``name`` goes into each manifest row."""

    def __init__(self, job: Job, name: str) -> None:
        self.job = job
        self.name = f"{name}:{os.getpid()}"
        self._renderers: OrderedDict[tuple[Any, ...], Renderer] = OrderedDict()
        self._parts: OrderedDict[Path, list[Any]] = OrderedDict()
        self._scenes: OrderedDict[tuple[Path, str], Scene] = OrderedDict()

    def render(self, item: Item) -> dict[str, Any]:
        """Renders and writes ``item``; its manifest fields: ``status`` (``"ok"`` or
        ``"error"``), ``error`` (one line naming the model), ``outputs`` and ``sha256`` by
        kind, ``timings`` (ms: the frame's stages, ``load``, ``render`` and ``write``),
        ``worker`` and ``seconds``."""
        start = time.perf_counter()
        try:
            outputs, digests, timings = self._render(item)
        except Exception as error:
            message = " ".join(str(error).split()) or type(error).__name__
            if str(item.model) not in message:
                message = f"{item.model}: {message}"
            return failure(message, self.name, round(time.perf_counter() - start, 4))
        return {
            "status": "ok",
            "error": None,
            "outputs": outputs,
            "sha256": digests,
            "timings": timings,
            "worker": self.name,
            "seconds": round(time.perf_counter() - start, 4),
        }

    def _render(self, item: Item) -> tuple[dict[str, str], dict[str, str], dict[str, float]]:
        job = self.job
        start = time.perf_counter()
        scene = self._scene(item)
        loaded = time.perf_counter()
        renderer = self._renderer(item)
        renderer.reset()
        frame = renderer.render_frame(
            scene, camera_for(scene, item.view, renderer.aspect), keep_ids=job.ids
        )
        rendered = time.perf_counter()
        kinds = job.outputs()
        relative = {kind: item.stem + suffix for kind, suffix in kinds.items()}
        destinations = [job.output / path for path in relative.values()]
        destinations[0].parent.mkdir(parents=True, exist_ok=True)
        digests = {}
        with atomic_outputs(*destinations) as files:
            for kind, file in zip(kinds, files):
                _write(kind, frame, file, job.strokes)
                digests[kind] = _digest(file)
        timings = dict(frame.timings)
        timings["load"] = (loaded - start) * 1000.0
        timings["render"] = (rendered - loaded) * 1000.0
        timings["write"] = (time.perf_counter() - rendered) * 1000.0
        return relative, digests, {stage: round(ms, 3) for stage, ms in timings.items()}

    def _scene(self, item: Item) -> Scene:
        """The model in the item's style (built once per worker, from meshes read once)."""
        key = (item.model, item.style.name)
        scene = _cached(self._scenes, key, _MODELS * 2)
        if scene is not None:
            return scene
        parts = _cached(self._parts, item.model, _MODELS)
        if parts is None:
            parts = load_meshes(item.model)
            self._parts[item.model] = parts
        scene = Scene()
        for index, (mesh, transform, colour) in enumerate(parts):
            name = item.model.stem if len(parts) == 1 else f"{item.model.stem}[{index}]"
            scene.add_mesh(mesh, transform=transform, colour=colour, name=name)
        item.style.preset.apply(scene)
        scene.add_default_light()
        lines = dict(item.style.lines)
        if lines:
            for obj in scene.objects:
                obj.lines = dataclasses.replace(obj.lines, **lines)
        self._scenes[key] = scene
        return scene

    def _renderer(self, item: Item) -> Renderer:
        preset = item.style.preset
        key = (item.size, self.job.reference_scale, preset.paper, preset.background)
        renderer = _cached(self._renderers, key, _RENDERERS)
        if renderer is None:
            width, height = item.size
            renderer = Renderer(
                width,
                height,
                reference_scale=self.job.reference_scale,
                paper=preset.paper,
                background=preset.background,
            )
            self._renderers[key] = renderer
        return renderer


def failure(message: str, worker: str | None = None, seconds: float = 0.0) -> dict[str, Any]:
    """The manifest fields of an item that failed with ``message`` (see :meth:`Worker.render`)."""
    return {
        "status": "error",
        "error": message,
        "outputs": {},
        "sha256": {},
        "timings": {},
        "worker": worker,
        "seconds": seconds,
    }


def camera_for(scene: Scene, view: View, aspect: float) -> Camera:
    """The view's camera: fitted to ``scene`` (azimuth and elevation) or explicit (eye)."""
    if view.eye is None:
        return Camera.fit(
            scene, view.azimuth_deg, view.elevation_deg, aspect, fov_y_deg=view.fov_deg
        )
    return Camera.look_at(view.eye, view.target, view.up, fov_y_deg=view.fov_deg)


def _cached(cache: OrderedDict[Any, Any], key: Any, limit: int) -> Any:
    """``cache[key]`` marked most recently used (None when absent), dropping the least
    recently used entries beyond ``limit - 1`` so that one more fits."""
    value = cache.pop(key, None)
    if value is not None:
        cache[key] = value
        return value
    while len(cache) >= limit:
        cache.popitem(last=False)
    return None


def _write(kind: str, frame: Frame, file: Path, strokes_format: str | None) -> None:
    if kind == "png":
        frame.save(file)  # what Frame.save writes, byte for byte
    elif kind == "svg":
        file.write_text(frame.to_svg(), encoding="utf-8")
    elif kind == "strokes" and strokes_format == "json":
        file.write_text(strokes_json(frame), encoding="utf-8")
    elif kind == "strokes":
        file.write_bytes(npz_bytes(strokes_arrays(frame)))
    elif kind == "ids":
        assert frame.ids is not None
        file.write_bytes(npz_bytes({"ids": np.asarray(frame.ids, dtype=np.uint32)}))
    else:
        raise ValueError(f"unknown output {kind!r}")


def strokes_arrays(frame: Frame) -> dict[str, np.ndarray]:
    """A frame's strokes as flat arrays (the NPZ output). Stroke ``i`` has ``id[i]``,
    ``object[i]``, ``kind[i]`` (0 none, 1 silhouette, 2 boundary, 3 crease), ``visible[i]``
    and ``width_px[i]``; its points are ``points[point_start[i]:point_start[i + 1]]``
    (``(k, 2) float32`` output pixels) and its edges ``edges[edge_start[i]:edge_start[i + 1]]``
    (``uint32`` edge ids, with ``edge_kinds`` flags)."""
    strokes = frame.strokes
    kinds = {None: 0, "silhouette": 1, "boundary": 2, "crease": 3}

    def starts(lengths: list[int]) -> np.ndarray:
        return np.concatenate([[0], np.cumsum(lengths, dtype=np.int64)]).astype(np.int64)

    def joined(parts: list[np.ndarray], dtype: Any, shape: tuple[int, ...]) -> np.ndarray:
        return np.concatenate(parts).astype(dtype) if parts else np.zeros(shape, dtype=dtype)

    return {
        "id": np.array([s.id for s in strokes], dtype=np.uint32),
        "object": np.array([s.object for s in strokes], dtype=np.uint32),
        "kind": np.array([kinds[s.kind] for s in strokes], dtype=np.uint8),
        "visible": np.array([s.visible for s in strokes], dtype=bool),
        "width_px": np.array([s.width_px for s in strokes], dtype=np.float32),
        "point_start": starts([len(s.points) for s in strokes]),
        "points": joined([s.points for s in strokes], np.float32, (0, 2)),
        "edge_start": starts([len(s.edges) for s in strokes]),
        "edges": joined([s.edges for s in strokes], np.uint32, (0,)),
        "edge_kinds": joined([s.edge_kinds for s in strokes], np.uint8, (0,)),
    }


def strokes_json(frame: Frame) -> str:
    """A frame's strokes as JSON: ``width``, ``height`` and ``strokes``, each with ``id``,
    ``object``, ``kind``, ``visible``, ``width_px``, ``points`` (``[x, y]`` output pixels,
    to 1/1000) and ``edges`` (edge ids)."""
    strokes = [
        {
            "id": s.id,
            "object": s.object,
            "kind": s.kind,
            "visible": s.visible,
            "width_px": round(float(s.width_px), 4),
            "points": np.round(s.points.astype(np.float64), 3).tolist(),
            "edges": s.edges.astype(np.int64).tolist(),
        }
        for s in frame.strokes
    ]
    data = {"width": frame.width, "height": frame.height, "strokes": strokes}
    return json.dumps(data, separators=(",", ":")) + "\n"


def npz_bytes(arrays: dict[str, np.ndarray]) -> bytes:
    """``arrays`` as a compressed ``.npz`` (``numpy.load`` reads it) whose bytes depend on
    the arrays alone: numpy's own writer stamps each member with the time."""
    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w", zipfile.ZIP_DEFLATED) as archive:
        for name, array in arrays.items():
            member = io.BytesIO()
            np.lib.format.write_array(member, np.ascontiguousarray(array), allow_pickle=False)
            info = zipfile.ZipInfo(f"{name}.npy", date_time=(1980, 1, 1, 0, 0, 0))
            info.compress_type = zipfile.ZIP_DEFLATED
            archive.writestr(info, member.getvalue())
    return buffer.getvalue()


def _digest(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()
