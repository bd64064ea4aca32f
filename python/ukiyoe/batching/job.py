"""What a batch renders: a :class:`Job` (inputs × views × styles × sizes) and its
:class:`Item` s, each with a stable key and an input hash.

A job comes from keywords (:class:`Job`) or a small TOML or YAML file (:func:`load_job`).
Every field is checked where it enters: ValueError or TypeError naming the field.
"""

from __future__ import annotations

import glob
import hashlib
import json
import math
import os
import re
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal, cast

from .._ukiyoe import __version__
from ..scene import MESH_SUFFIXES
from ..styles import LineStyle, Preset

__all__ = ["CAMERA_FILE_SUFFIX", "Item", "Job", "Style", "View", "load_job"]

CAMERA_FILE_SUFFIX = ".cameras.json"
"""A model's own cameras: ``teapot.cameras.json`` beside ``teapot.obj``."""

StrokesFormat = Literal["npz", "json"]

_NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9._+-]{0,63}")
_MAX_SIDE = 16384


def _name(field_name: str, value: Any) -> str:
    if not isinstance(value, str) or not _NAME.fullmatch(value):
        raise ValueError(
            f"{field_name} must be 1 to 64 letters, digits or ._+- (a file name part), "
            f"got {value!r}"
        )
    return value


def _finite(field_name: str, value: Any, low: float = -math.inf, high: float = math.inf) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise TypeError(f"{field_name} must be a number, got {type(value).__name__} {value!r}")
    if not (math.isfinite(value) and low <= value <= high):
        raise ValueError(
            f"{field_name} must be a finite number from {low:g} to {high:g}, got {value}"
        )
    return float(value)


def _vec3(field_name: str, value: Any) -> tuple[float, float, float]:
    if isinstance(value, (str, bytes)) or not isinstance(value, Sequence) or len(value) != 3:
        raise TypeError(f"{field_name} must be 3 numbers [x, y, z], got {value!r}")
    x, y, z = (_finite(f"{field_name}[{i}]", v) for i, v in enumerate(value))
    return (x, y, z)


@dataclass(frozen=True)
class View:
    """One camera per item. Either fitted to the model (:meth:`Camera.fit`: ``azimuth_deg``
    around +Y, ``elevation_deg`` above the horizon, the turntable's views) or, with ``eye``
    set, an explicit perspective camera from ``eye`` to ``target`` (``up``, vertical field of
    view ``fov_deg``). ``name`` is part of the item key and the output file names."""

    name: str
    azimuth_deg: float = 30.0
    elevation_deg: float = 20.0
    eye: tuple[float, float, float] | None = None
    target: tuple[float, float, float] = (0.0, 0.0, 0.0)
    up: tuple[float, float, float] = (0.0, 1.0, 0.0)
    fov_deg: float = 35.0

    def __post_init__(self) -> None:
        _name("view name", self.name)
        _set(self, "azimuth_deg", _finite("azimuth_deg", self.azimuth_deg, -1e6, 1e6))
        _set(self, "elevation_deg", _finite("elevation_deg", self.elevation_deg, -89.9, 89.9))
        _set(self, "fov_deg", _finite("fov_deg", self.fov_deg, 1.0, 170.0))
        if self.eye is not None:
            _set(self, "eye", _vec3("eye", self.eye))
        _set(self, "target", _vec3("target", self.target))
        _set(self, "up", _vec3("up", self.up))

    @classmethod
    def turntable(cls, count: int, elevation_deg: float = 20.0) -> tuple[View, ...]:
        """``count`` fitted views at even azimuths from 0°, named ``az0``, ``az45``, ..."""
        if isinstance(count, bool) or not isinstance(count, int) or not 1 <= count <= 3600:
            raise ValueError(
                f"views must be a whole number of azimuths from 1 to 3600, got {count!r}"
            )
        return tuple(
            cls(f"az{round(360.0 * i / count, 3):g}", 360.0 * i / count, elevation_deg)
            for i in range(count)
        )

    @classmethod
    def from_mapping(cls, data: Any, where: str, index: int) -> View:
        """A view from a job file's or camera file's table: ``name`` (default ``cam{index}``),
        ``eye``, ``target``, ``up``, ``fov`` (or ``azimuth``/``elevation`` for a fitted view)."""
        if not isinstance(data, Mapping):
            raise TypeError(
                f"{where}[{index}] must be a table of eye, target, up, fov, got {data!r}"
            )
        known = {"name", "eye", "target", "up", "fov", "azimuth", "elevation"}
        _known(f"{where}[{index}]", data, known)
        fitted = "eye" not in data
        if fitted and not {"azimuth", "elevation"} & set(data):
            raise ValueError(f"{where}[{index}] needs eye (and target) or azimuth/elevation")
        try:
            return cls(
                name=data.get("name", f"cam{index}"),
                azimuth_deg=data.get("azimuth", 30.0),
                elevation_deg=data.get("elevation", 20.0),
                eye=data.get("eye"),
                target=data.get("target", (0.0, 0.0, 0.0)),
                up=data.get("up", (0.0, 1.0, 0.0)),
                fov_deg=data.get("fov", 35.0),
            )
        except (TypeError, ValueError) as error:
            raise type(error)(f"{where}[{index}]: {error}") from None

    def settings(self) -> dict[str, Any]:
        """The view as plain data (for the manifest and the input hash)."""
        if self.eye is None:
            return {
                "name": self.name,
                "azimuth_deg": self.azimuth_deg,
                "elevation_deg": self.elevation_deg,
                "fov_deg": self.fov_deg,
            }
        return {
            "name": self.name,
            "eye": list(self.eye),
            "target": list(self.target),
            "up": list(self.up),
            "fov_deg": self.fov_deg,
        }


@dataclass(frozen=True)
class Style:
    """A preset (:class:`ukiyoe.Preset`) with some :class:`LineStyle` fields set on every
    object (as ``ukiyoe render --line NAME=VALUE``). ``name`` defaults to the preset's name,
    or to it and a short hash of ``lines`` when there are some."""

    preset: Preset = Preset.EDO
    lines: tuple[tuple[str, Any], ...] = ()
    name: str = ""

    def __post_init__(self) -> None:
        if isinstance(self.preset, str):
            _set(self, "preset", Preset.from_name(self.preset))
        if not isinstance(self.preset, Preset):
            raise TypeError(
                f"style preset must be a ukiyoe.Preset or its name, got {self.preset!r}"
            )
        lines = dict(self.lines.items() if isinstance(self.lines, Mapping) else self.lines)
        try:
            LineStyle(**{k: _tupled(v) for k, v in lines.items()})
        except (TypeError, ValueError) as error:
            raise type(error)(f"style lines: {error}") from None
        _set(self, "lines", tuple(sorted((k, _tupled(v)) for k, v in lines.items())))
        if not self.name:
            suffix = f"+{_digest(json.dumps(self.lines, default=str))[:6]}" if self.lines else ""
            _set(self, "name", self.preset.value + suffix)
        _name("style name", self.name)

    @classmethod
    def from_value(cls, data: Any, where: str) -> Style:
        """A style from a job file: a preset name, or a table of ``preset``, ``name`` and
        ``lines`` (a table of LineStyle fields)."""
        if isinstance(data, str):
            return cls(_preset(where, data))
        if not isinstance(data, Mapping):
            raise TypeError(f"{where} must be a preset name or a table, got {data!r}")
        _known(where, data, {"preset", "name", "lines"})
        lines = data.get("lines", {})
        if not isinstance(lines, Mapping):
            raise TypeError(f"{where}.lines must be a table of LineStyle fields, got {lines!r}")
        try:
            return cls(
                _preset(f"{where}.preset", data.get("preset", "edo")),
                tuple(lines.items()),
                data.get("name", ""),
            )
        except (TypeError, ValueError) as error:
            raise type(error)(f"{where}: {error}") from None

    def settings(self) -> dict[str, Any]:
        """The style as plain data (for the manifest and the input hash)."""
        return {
            "name": self.name,
            "preset": self.preset.value,
            "lines": {k: _plain(v) for k, v in self.lines},
        }


@dataclass(frozen=True)
class Item:
    """One picture of a batch: a model seen from a view in a style at a size. ``key``
    (``model/view/style/WxH``) names it in the manifest and, with the folder, its files."""

    model: Path
    label: str
    view: View
    style: Style
    size: tuple[int, int]

    @property
    def key(self) -> str:
        """``model/view/style/WxH``: unique in its job, the same in every run of it."""
        return f"{self.label}/{self.view.name}/{self.style.name}/{self.size[0]}x{self.size[1]}"

    @property
    def stem(self) -> str:
        """The output path without suffix, relative to the output folder."""
        return f"{self.label}/{self.view.name}-{self.style.name}-{self.size[0]}x{self.size[1]}"


@dataclass(frozen=True)
class Job:
    """A batch: every model of ``inputs`` × its views × ``styles`` × ``sizes``.

    - ``inputs``: mesh files, glob patterns (``**`` recurses) and folders (every mesh file
      in them, recursively), in that order, each model once.
    - ``output``: the folder for the pictures (one sub-folder per model) and
      ``manifest.jsonl``.
    - ``views``: a number of turntable azimuths at ``elevation_deg`` (:meth:`View.turntable`)
      or explicit :class:`View` s. With ``camera_files`` a model with
      ``MODEL.cameras.json`` beside it (a list of views, see :meth:`View.from_mapping`) is
      seen from those instead.
    - ``styles``: :class:`Style` s or preset names; ``sizes``: ``(width, height)`` pairs.
    - ``svg``, ``strokes`` (``"npz"`` or ``"json"``), ``ids``: outputs besides the PNG;
      ``parquet``: also write ``manifest.parquet`` (needs pyarrow).
    """

    inputs: tuple[str, ...]
    output: Path
    views: int | tuple[View, ...] = 1
    elevation_deg: float = 20.0
    camera_files: bool = False
    styles: tuple[Style | str, ...] = ("edo",)
    sizes: tuple[tuple[int, int], ...] = ((640, 360),)
    reference_scale: float = 1.0
    svg: bool = False
    strokes: StrokesFormat | None = None
    ids: bool = False
    parquet: bool = False

    def __post_init__(self) -> None:
        inputs = (self.inputs,) if isinstance(self.inputs, (str, os.PathLike)) else self.inputs
        if not isinstance(inputs, Iterable) or not inputs:
            raise ValueError(
                f"inputs must name some mesh files, globs or folders, got {self.inputs!r}"
            )
        _set(self, "inputs", tuple(os.fspath(i) for i in inputs))
        if not isinstance(self.output, (str, os.PathLike)):
            raise TypeError(f"output must be a folder path, got {self.output!r}")
        _set(self, "output", Path(self.output))
        _set(self, "elevation_deg", _finite("elevation", self.elevation_deg, -89.9, 89.9))
        if isinstance(self.views, int) and not isinstance(self.views, bool):
            _set(self, "views", View.turntable(self.views, self.elevation_deg))
        elif isinstance(self.views, Iterable) and all(isinstance(v, View) for v in self.views):
            _set(self, "views", tuple(self.views))
            if not self.views:
                raise ValueError("views must hold at least one view")
        else:
            raise TypeError(
                f"views must be a number of azimuths or ukiyoe.batching.View s, got {self.views!r}"
            )
        _unique("views", [v.name for v in self.views])  # type: ignore[union-attr]
        styles = tuple(
            s if isinstance(s, Style) else Style(_preset("styles", s)) for s in self.styles
        )
        if not styles:
            raise ValueError("styles must hold at least one style")
        _unique("styles", [s.name for s in styles])
        _set(self, "styles", styles)
        _set(self, "sizes", tuple(_size("sizes", s) for s in self.sizes))
        if not self.sizes:
            raise ValueError("sizes must hold at least one size")
        _unique("sizes", self.sizes)
        _set(self, "reference_scale", _finite("reference_scale", self.reference_scale, 0.25, 2.0))
        for flag in ("camera_files", "svg", "ids", "parquet"):
            if not isinstance(getattr(self, flag), bool):
                raise TypeError(f"{flag} must be true or false, got {getattr(self, flag)!r}")
        if self.strokes not in (None, "npz", "json"):
            raise ValueError(f"strokes must be 'npz' or 'json', got {self.strokes!r}")

    @property
    def manifest(self) -> Path:
        """``output/manifest.jsonl``."""
        return self.output / "manifest.jsonl"

    def models(self) -> list[Path]:
        """The mesh files ``inputs`` name, each once, in order. ValueError for an input that
        names nothing."""
        found: dict[Path, None] = {}
        for text in self.inputs:
            path = Path(text)
            if glob.has_magic(text):
                matches = [Path(p) for p in sorted(glob.glob(text, recursive=True))]
                files = [p for p in matches if p.is_file() and p.suffix.lower() in MESH_SUFFIXES]
            elif path.is_dir():
                files = sorted(
                    p for p in path.rglob("*") if p.is_file() and p.suffix.lower() in MESH_SUFFIXES
                )
            elif path.is_file():
                if path.suffix.lower() not in MESH_SUFFIXES:
                    raise ValueError(
                        f"inputs: {text!r} is not a mesh file ({', '.join(MESH_SUFFIXES)})"
                    )
                files = [path]
            else:
                raise ValueError(f"inputs: no such file or folder: {text!r}")
            if not files:
                raise ValueError(
                    f"inputs: {text!r} matched no mesh files ({', '.join(MESH_SUFFIXES)})"
                )
            for file in files:
                found.setdefault(file.resolve(), None)
        return list(found)

    def items(self) -> list[Item]:
        """Every item, model by model (then view, style, size). ValueError for a bad input
        or camera file."""
        models = self.models()
        stems: dict[str, int] = {}
        for model in models:
            stems[model.stem] = stems.get(model.stem, 0) + 1
        items = []
        for model in models:
            label = (
                model.stem if stems[model.stem] == 1 else f"{model.stem}-{_digest(str(model))[:6]}"
            )
            label = re.sub(r"[^A-Za-z0-9._+-]", "_", label)
            views = self.views
            cameras = model.with_name(model.stem + CAMERA_FILE_SUFFIX)
            if self.camera_files and cameras.is_file():
                views = _camera_file(cameras)
            for view in views:  # type: ignore[union-attr]
                for style in cast(tuple[Style, ...], self.styles):
                    for size in self.sizes:
                        items.append(Item(model, label, view, style, size))
        return items

    def settings(self, item: Item) -> dict[str, Any]:
        """An item's canonical settings: everything but the model's bytes that its outputs
        depend on."""
        return {
            "view": item.view.settings(),
            "style": item.style.settings(),
            "size": list(item.size),
            "reference_scale": self.reference_scale,
            "outputs": self.outputs(),
            "version": __version__,
        }

    def outputs(self) -> dict[str, str]:
        """Each output asked for and its suffix."""
        outputs = {"png": ".png"}
        if self.svg:
            outputs["svg"] = ".svg"
        if self.strokes is not None:
            outputs["strokes"] = f".strokes.{self.strokes}"
        if self.ids:
            outputs["ids"] = ".ids.npz"
        return outputs


def input_hash(model_digest: str, settings: Mapping[str, Any]) -> str:
    """sha256 of the model file's sha256 and the item's canonical settings."""
    text = json.dumps(settings, sort_keys=True, separators=(",", ":"))
    return _digest(model_digest + "\n" + text)


def file_digest(path: Path) -> str:
    """sha256 of a file's bytes."""
    digest = hashlib.sha256()
    with open(path, "rb") as file:
        for block in iter(lambda: file.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def load_job(path: str | os.PathLike[str], **overrides: Any) -> Job:
    """A :class:`Job` from a TOML (``.toml``) or YAML (``.yaml``, ``.yml``; needs PyYAML)
    file; relative paths in it are from the file's folder. ``overrides`` (Job fields) win
    over the file's. Keys: ``inputs``, ``output``, ``views`` (a number), ``elevation``,
    ``cameras`` (a list of tables: name, eye, target, up, fov), ``camera_files``, ``styles``
    (preset names or tables: preset, name, lines), ``sizes`` (``"640x360"``),
    ``reference_scale``, ``svg``, ``strokes``, ``ids``, ``parquet``."""
    file = Path(path)
    data = _read_job_file(file)
    known = {
        "inputs",
        "output",
        "views",
        "elevation",
        "cameras",
        "camera_files",
        "styles",
        "sizes",
        "reference_scale",
        "svg",
        "strokes",
        "ids",
        "parquet",
    }
    _known(str(file), data, known)
    try:
        fields = _job_fields(data, file.parent)
    except (TypeError, ValueError) as error:
        raise type(error)(f"{file}: {error}") from None
    fields.update({k: v for k, v in overrides.items() if v is not None})
    for required in ("inputs", "output"):
        if required not in fields:
            raise ValueError(f"{file}: {required} is missing")
    try:
        return Job(**fields)
    except (TypeError, ValueError) as error:
        raise type(error)(f"{file}: {error}") from None


def _job_fields(data: Mapping[str, Any], base: Path) -> dict[str, Any]:
    """Job fields from a job file's table; relative paths from ``base``."""
    fields: dict[str, Any] = {}
    if "inputs" in data:
        inputs = data["inputs"]
        inputs = [inputs] if isinstance(inputs, str) else inputs
        if not isinstance(inputs, list) or not all(isinstance(i, str) for i in inputs):
            raise TypeError(f"inputs must be a list of paths, globs or folders, got {inputs!r}")
        fields["inputs"] = tuple(i if os.path.isabs(i) else str(base / i) for i in inputs)
    if "output" in data:
        if not isinstance(data["output"], str):
            raise TypeError(f"output must be a folder path, got {data['output']!r}")
        fields["output"] = base / data["output"]
    if "views" in data and "cameras" in data:
        raise ValueError("give views (a number of azimuths) or cameras, not both")
    if "views" in data:
        fields["views"] = data["views"]
    if "cameras" in data:
        cameras = data["cameras"]
        if not isinstance(cameras, list) or not cameras:
            raise TypeError(f"cameras must be a list of tables, got {cameras!r}")
        fields["views"] = tuple(View.from_mapping(c, "cameras", i) for i, c in enumerate(cameras))
    if "elevation" in data:
        fields["elevation_deg"] = data["elevation"]
    if "styles" in data:
        styles = data["styles"]
        styles = [styles] if isinstance(styles, (str, Mapping)) else styles
        if not isinstance(styles, list):
            raise TypeError(f"styles must be a list, got {styles!r}")
        fields["styles"] = tuple(Style.from_value(s, f"styles[{i}]") for i, s in enumerate(styles))
    if "sizes" in data:
        sizes = [data["sizes"]] if isinstance(data["sizes"], str) else data["sizes"]
        if not isinstance(sizes, list):
            raise TypeError(f"sizes must be a list of WIDTHxHEIGHT, got {sizes!r}")
        fields["sizes"] = tuple(sizes)
    for name in ("camera_files", "reference_scale", "svg", "strokes", "ids", "parquet"):
        if name in data:
            fields[name] = data[name]
    return fields


def _read_job_file(file: Path) -> Mapping[str, Any]:
    suffix = file.suffix.lower()
    if not file.is_file():
        raise ValueError(f"no such job file: {str(file)!r}")
    text = file.read_text(encoding="utf-8")
    if suffix == ".toml":
        try:
            import tomllib  # type: ignore[import-not-found,unused-ignore]
        except ImportError:  # Python < 3.11
            import tomli as tomllib  # type: ignore[import-not-found,no-redef,unused-ignore]
        try:
            data = tomllib.loads(text)
        except tomllib.TOMLDecodeError as error:
            raise ValueError(f"{file}: not valid TOML: {error}") from None
    elif suffix in (".yaml", ".yml"):
        try:
            import yaml  # type: ignore[import-untyped,unused-ignore]
        except ImportError:
            raise ValueError(
                f"{file}: reading YAML job files needs PyYAML: pip install pyyaml (or write TOML)"
            ) from None
        try:
            data = yaml.safe_load(text)
        except yaml.YAMLError as error:
            raise ValueError(f"{file}: not valid YAML: {' '.join(str(error).split())}") from None
    else:
        raise ValueError(f"job file must end in .toml, .yaml or .yml, got {str(file)!r}")
    if not isinstance(data, Mapping):
        raise ValueError(f"{file}: expected a table of job fields at the top")
    return data


def _camera_file(path: Path) -> tuple[View, ...]:
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError) as error:
        raise ValueError(f"{path}: cannot read the cameras: {error}") from None
    if isinstance(data, Mapping):
        data = data.get("cameras")
    if not isinstance(data, list) or not data:
        raise ValueError(f"{path}: expected a list of cameras (tables of eye, target, up, fov)")
    views = tuple(View.from_mapping(c, str(path), i) for i, c in enumerate(data))
    _unique(f"{path} names", [v.name for v in views])
    return views


def _known(where: str, data: Mapping[str, Any], known: set[str]) -> None:
    unknown = sorted(set(data) - known)
    if unknown:
        raise ValueError(
            f"{where}: unknown field {unknown[0]!r}; expected some of {', '.join(sorted(known))}"
        )


def _unique(name: str, values: Sequence[Any]) -> None:
    seen = set()
    for value in values:
        if value in seen:
            raise ValueError(f"{name} must differ, {value!r} is given twice")
        seen.add(value)


def _preset(where: str, name: Any) -> Preset:
    if isinstance(name, Preset):
        return name
    if not isinstance(name, str):
        raise TypeError(f"{where} must be a preset name, got {name!r}")
    try:
        return Preset.from_name(name)
    except ValueError as error:
        raise ValueError(f"{where}: {error}") from None


def _size(where: str, given: Any) -> tuple[int, int]:
    value = given
    if isinstance(given, str):
        parts = given.lower().split("x")
        digits = len(parts) == 2 and all(p.strip().isdigit() for p in parts)
        value = tuple(int(p) for p in parts) if digits else None
    ok = isinstance(value, (tuple, list)) and len(value) == 2
    ok = ok and all(
        isinstance(v, int) and not isinstance(v, bool) and 1 <= v <= _MAX_SIDE for v in value
    )
    if not ok:
        raise ValueError(
            f"{where} must be WIDTHxHEIGHT with sides from 1 to {_MAX_SIDE} (e.g. '640x360'), "
            f"got {given!r}"
        )
    return (int(value[0]), int(value[1]))


def _tupled(value: Any) -> Any:
    return tuple(value) if isinstance(value, list) else value


def _plain(value: Any) -> Any:
    return list(value) if isinstance(value, tuple) else value


def _digest(text: str) -> str:
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def _set(obj: object, name: str, value: Any) -> None:
    object.__setattr__(obj, name, value)
