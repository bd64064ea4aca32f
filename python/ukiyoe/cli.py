"""The ``ukiyoe`` command: parses arguments and calls the public API.

::

    ukiyoe [--debug] COMMAND ...
    ukiyoe demo [-o ukiyoe-demo.png] [--size 1280x720]
    ukiyoe render MODEL -o out.png [--size 1280x720] [--svg out.svg] [--svg-merge] [--svg-order]
                  [--svg-outlines]
                  [--azimuth 30] [--elevation 20] [--style edo|night|ink-only] [--reference-scale 1]
                  [--projection perspective|orthographic|oblique] [--hidden-lines]
                  [--line NAME=VALUE ...]
    ukiyoe turntable MODEL -o out.gif|out.mp4 [--frames 120] [--size 640x360] [--fps 30]
    ukiyoe view MODEL [--size 1280x720] [--frames N] [--screenshot shot.png] [--no-vsync]
                [--projection ...] [--hidden-lines] [--line NAME=VALUE ...]
    ukiyoe bench [MODEL ...] [--size 1280x720] [--frames 30]
    ukiyoe bench --coherence [MODEL ...] [--frames 36] [--steps 0.25,2] [--motions orbit,turn,dolly]
    ukiyoe bench --tessellation
    ukiyoe bench --scaling [--frames 10] [--plots DIR]
    ukiyoe bench --overhead [--frames 8] [--size 1280x720]
    ukiyoe bench --soak [--frames 10000] [--size 320x180]
    ukiyoe bench --batch [--size 640x360]
    ukiyoe batch [INPUT ...] [--job job.toml] -o OUT [--views 8] [--style edo,night]
                 [--size 640x360 ...] [--svg] [--strokes npz|json] [--ids] [--parquet]
                 [--workers N] [--ray [ADDRESS]] [--camera-files] [--line NAME=VALUE ...]
    ukiyoe info

Every argument is checked before anything is rendered; a bad one is a usage error: one line
``ukiyoe: error: ...`` on stderr and exit status 2. A failure while rendering or writing is one
such line and status 1 (3 when no GPU adapter or display can be opened; 130 on Ctrl-C), with
the traceback only under ``--debug``. Outputs are written to temporary files beside them and
renamed into place once all of them are complete, so a failure leaves no partial file.
Animations are streamed to their file one frame at a time.
"""

from __future__ import annotations

import argparse
import dataclasses
import io
import math
import os
import sys
import traceback
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import NoReturn

from . import __version__
from .errors import DisplayError, NoAdapterError

__all__ = ["main", "parse_size"]

MAX_SIDE = 16384
"""The largest image side the core accepts, in pixels."""
MAX_FRAMES = 100_000
"""The most frames one command renders."""
REFERENCE_SCALES = (0.25, 2.0)
ELEVATIONS = (-89.9, 89.9)
AZIMUTHS = (-1e6, 1e6)
FPS = (0.01, 1000.0)
MAX_STEP = 360.0


class _UsageError(Exception):
    """A bad argument found after parsing: exit status 2."""


class _Parser(argparse.ArgumentParser):
    """Reports a usage error as one line, ``ukiyoe: error: ...``, and exits with status 2."""

    def error(self, message: str) -> NoReturn:
        self.exit(2, f"ukiyoe: error: {_one_line(message)}\n")


def parse_size(text: str) -> tuple[int, int]:
    """``"1280x720"`` as ``(1280, 720)``; ValueError for anything else."""
    parts = text.lower().split("x")
    if len(parts) != 2 or not all(p.strip().isdigit() for p in parts):
        raise ValueError(f"size must be WIDTHxHEIGHT (e.g. 1280x720), got {text!r}")
    width, height = (int(p) for p in parts)
    if width <= 0 or height <= 0:
        raise ValueError(f"size must be positive, got {text!r}")
    return width, height


def _size(text: str) -> tuple[int, int]:
    try:
        width, height = parse_size(text)
    except ValueError:
        width = height = 0
    if not (1 <= width <= MAX_SIDE and 1 <= height <= MAX_SIDE):
        raise argparse.ArgumentTypeError(
            f"expected WIDTHxHEIGHT with sides from 1 to {MAX_SIDE} pixels (e.g. 1280x720), "
            f"got {text!r}"
        )
    return width, height


def _number(low: float, high: float) -> Callable[[str], float]:
    """An argparse type: a finite number in ``[low, high]``."""

    def number(text: str) -> float:
        try:
            value = float(text)
        except ValueError:
            value = math.nan
        if not (math.isfinite(value) and low <= value <= high):
            raise argparse.ArgumentTypeError(
                f"expected a number from {low:g} to {high:g}, got {text!r}"
            )
        return value

    return number


def _whole(low: int, high: int) -> Callable[[str], int]:
    """An argparse type: a whole number in ``[low, high]``."""

    def whole(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            value = low - 1
        if not low <= value <= high:
            raise argparse.ArgumentTypeError(
                f"expected a whole number from {low} to {high}, got {text!r}"
            )
        return value

    return whole


def _floats(text: str) -> tuple[float, ...]:
    try:
        values = tuple(float(v) for v in text.split(","))
    except ValueError:
        values = (math.nan,)
    if not all(math.isfinite(v) and abs(v) <= MAX_STEP for v in values):
        raise argparse.ArgumentTypeError(
            f"expected numbers from -{MAX_STEP:g} to {MAX_STEP:g} separated by commas "
            f"(e.g. 0.25,2), got {text!r}"
        )
    return values


def _words(text: str) -> tuple[str, ...]:
    return tuple(w.strip() for w in text.split(",") if w.strip())


def _line_setting(text: str) -> tuple[str, object]:
    """``NAME=VALUE`` for a field of :class:`LineStyle`: ``none``, ``true``/``false``, a
    number, numbers separated by commas, or a colour (``#rrggbb``)."""
    import dataclasses

    from .styles import LineStyle

    names = [f.name for f in dataclasses.fields(LineStyle) if f.name != "brush"]
    name, equals, raw = text.partition("=")
    name = name.strip().replace("-", "_")
    if not equals or name not in names:
        raise argparse.ArgumentTypeError(
            f"expected NAME=VALUE with NAME one of {', '.join(names)}, got {text!r}"
        )
    raw = raw.strip()
    value: object
    if raw.lower() in ("none", "true", "false"):
        value = {"none": None, "true": True, "false": False}[raw.lower()]
    else:
        try:
            numbers = [float(v) if "." in v or "e" in v.lower() else int(v) for v in raw.split(",")]
            value = numbers[0] if len(numbers) == 1 else tuple(numbers)
        except ValueError:
            value = raw
    return name, value


def _parser() -> argparse.ArgumentParser:
    from .camera import Projection
    from .styles import Preset

    styles = [p.value for p in Preset]
    parser = _Parser(
        prog="ukiyoe", description="Render 3D meshes as Japanese ukiyo-e woodblock prints."
    )
    parser.add_argument("--version", action="version", version=f"ukiyoe {__version__}")
    debug_help = "on failure, print the traceback"
    parser.add_argument("--debug", action="store_true", help=debug_help)
    commands = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    def command(name: str, help: str) -> argparse.ArgumentParser:
        sub = commands.add_parser(name, help=help)
        # Also after the command; SUPPRESS keeps `ukiyoe --debug CMD` from being reset.
        sub.add_argument("--debug", action="store_true", default=argparse.SUPPRESS, help=debug_help)
        return sub

    size_help = "WIDTHxHEIGHT"
    demo = command("demo", "render the procedural demo print")
    demo.add_argument("-o", "--output", type=Path, default=Path("ukiyoe-demo.png"))
    demo.add_argument("--size", type=_size, default=(1280, 720), help=size_help)

    def look_options(command: argparse.ArgumentParser) -> None:
        """The projection and the line style options of render, turntable and view."""
        command.add_argument(
            "--projection",
            choices=[p.value for p in Projection],
            default="perspective",
            help="oblique: the parallel view of most ukiyo-e (receding axis at 45°, half depth)",
        )
        command.add_argument(
            "--hidden-lines", action="store_true", help="also draw the hidden lines, dashed"
        )
        command.add_argument(
            "--line",
            type=_line_setting,
            action="append",
            default=[],
            metavar="NAME=VALUE",
            help="set a LineStyle field of every object, e.g. silhouette_width_scale=1.5, "
            "crease_ink=#4a4a4a, depth_width_factors=1.5,0.5 (repeatable)",
        )

    def view_options(command: argparse.ArgumentParser, size: tuple[int, int]) -> None:
        command.add_argument("model", type=Path, help="OBJ, PLY, STL, OFF, GLB or GLTF file")
        command.add_argument("-o", "--output", type=Path, required=True)
        command.add_argument("--size", type=_size, default=size, help=size_help)
        command.add_argument("--elevation", type=_number(*ELEVATIONS), default=20.0, help="degrees")
        command.add_argument("--style", choices=styles, default="edo")
        command.add_argument("--reference-scale", type=_number(*REFERENCE_SCALES), default=1.0)
        look_options(command)

    render = command("render", "render one model to an image")
    view_options(render, (1280, 720))
    render.add_argument("--azimuth", type=_number(*AZIMUTHS), default=30.0, help="degrees")
    render.add_argument("--svg", type=Path, help="also write the strokes as SVG")
    render.add_argument(
        "--svg-merge", action="store_true", help="join strokes that touch end to end"
    )
    render.add_argument(
        "--svg-order", action="store_true", help="order the paths to cut pen-up travel"
    )
    render.add_argument(
        "--svg-outlines",
        action="store_true",
        help="strokes as filled outlines with their taper (for cutters)",
    )

    turntable = command("turntable", "render a model turning, to GIF or MP4")
    view_options(turntable, (640, 360))
    turntable.add_argument("--frames", type=_whole(1, MAX_FRAMES), default=120)
    turntable.add_argument("--fps", type=_number(*FPS), default=30.0)

    view = command("view", "open the interactive viewer on a model")
    view.add_argument("model", type=Path, help="OBJ, PLY, STL, OFF, GLB or GLTF file")
    view.add_argument("--size", type=_size, default=(1280, 720), help=size_help)
    view.add_argument(
        "--frames", type=_whole(1, MAX_FRAMES), help="run a scripted orbit of N frames, then exit"
    )
    view.add_argument("--screenshot", type=Path, help="where S (and a scripted run) saves")
    view.add_argument("--no-vsync", action="store_true", help="present without waiting")
    view.add_argument("--style", choices=styles, default="edo")
    view.add_argument("--reference-scale", type=_number(*REFERENCE_SCALES), default=1.0)
    look_options(view)

    bench = command("bench", "time each stage on the paper's scenes")
    bench.add_argument("models", nargs="*", type=Path, help="models (default: paper scenes)")
    bench.add_argument("--size", type=_size, default=(1280, 720), help=size_help)
    bench.add_argument(
        "--frames",
        type=_whole(1, MAX_FRAMES),
        help="timed frames per scene (30) or per motion (36)",
    )
    kind = bench.add_mutually_exclusive_group()
    kind.add_argument(
        "--coherence",
        action="store_true",
        help="measure how strokes hold still in motion, stateless and coherent",
    )
    bench.add_argument(
        "--steps", type=_floats, default=(0.25, 2.0), help="motion steps per frame (degrees)"
    )
    bench.add_argument(
        "--motions", type=_words, default=("orbit", "turn", "dolly"), help="orbit,turn,dolly"
    )
    kind.add_argument(
        "--tessellation",
        action="store_true",
        help="strokes and ink of an icosphere's outline from 20k to 1.3M triangles",
    )
    kind.add_argument(
        "--scaling",
        action="store_true",
        help="frame cost against triangles, resolution, reference scale and objects",
    )
    bench.add_argument(
        "--plots", type=Path, help="with --scaling: write a PNG per series here (matplotlib)"
    )
    kind.add_argument(
        "--overhead",
        action="store_true",
        help="what a frame of 1, 1,000 and 5,000 boxes costs in Python and the binding",
    )
    kind.add_argument(
        "--soak",
        action="store_true",
        help="render --frames (10000) frames at --size, printing resident memory every 1000",
    )

    kind.add_argument(
        "--batch",
        action="store_true",
        help="items per second of `ukiyoe batch`: 1 and 2 local workers and Ray (if installed)",
    )

    batch = command("batch", "render models x views x styles x sizes, locally or on Ray")
    batch.add_argument(
        "inputs", nargs="*", metavar="INPUT", help="mesh files, globs (quoted) or folders"
    )
    batch.add_argument("--job", type=Path, help="a job file (TOML, or YAML with PyYAML)")
    batch.add_argument("-o", "--output", type=Path, help="the output folder")
    batch.add_argument(
        "--views", type=_whole(1, 3600), help="turntable azimuths per model (default 1)"
    )
    batch.add_argument("--elevation", type=_number(*ELEVATIONS), help="degrees (default 20)")
    batch.add_argument(
        "--camera-files",
        action="store_true",
        default=None,
        help="see each model from MODEL.cameras.json beside it, where there is one",
    )
    batch.add_argument(
        "--style", type=_words, help=f"presets separated by commas: {','.join(styles)}"
    )
    batch.add_argument(
        "--size",
        type=_size,
        action="append",
        help="WIDTHxHEIGHT (repeatable; default 640x360)",
    )
    batch.add_argument("--reference-scale", type=_number(*REFERENCE_SCALES))
    batch.add_argument("--svg", action="store_true", default=None, help="also write SVG")
    batch.add_argument(
        "--strokes", choices=("npz", "json"), help="also write the strokes with their ids"
    )
    batch.add_argument(
        "--ids", action="store_true", default=None, help="also write the id image (NPZ)"
    )
    batch.add_argument(
        "--parquet", action="store_true", default=None, help="also write manifest.parquet"
    )
    batch.add_argument(
        "--line",
        type=_line_setting,
        action="append",
        default=[],
        metavar="NAME=VALUE",
        help="set a LineStyle field of every object in every style (repeatable)",
    )
    batch.add_argument("--workers", type=_whole(1, 1024), help="local processes or Ray actors")
    batch.add_argument(
        "--ray",
        nargs="?",
        const=True,
        metavar="ADDRESS",
        help="run on Ray: a local instance, or the cluster at ADDRESS (e.g. auto; give it as "
        "--ray=ADDRESS or after the inputs, which it would take for an address)",
    )
    batch.add_argument(
        "--retries", type=_whole(0, 100), default=1, help="tries again after a worker dies"
    )
    batch.add_argument("-q", "--quiet", action="store_true", help="no progress bar")

    command("info", "version, adapters, driver and limits")
    return parser


# ---------------------------------------------------------------------------------------------
# Checks after parsing, before anything is loaded or rendered


def _validate(args: argparse.Namespace) -> None:
    """Raises _UsageError for the first bad argument of ``args``."""
    command = args.command
    outputs: list[tuple[str, Path]] = []
    if command in ("render", "turntable", "view"):
        _check_model(args.model, "MODEL")
    if command in ("render", "turntable", "view"):
        _check_line_settings(args)
    if command == "bench":
        for model in args.models:
            _check_model(model, "MODEL")
        _check_bench(args)
    if command == "batch":
        args.batch_job = _batch_job(args)
    if command in ("demo", "render"):
        _check_image_output(args.output, "-o/--output")
        outputs.append(("-o/--output", args.output))
    if command == "render" and args.svg is not None:
        _check_output(args.svg, "--svg", (".svg",), "an SVG file")
        outputs.append(("--svg", args.svg))
    if command == "turntable":
        _check_turntable(args)
        outputs.append(("-o/--output", args.output))
    if command == "view" and args.screenshot is not None:
        _check_output(args.screenshot, "--screenshot", (".png",), "a PNG file")
        outputs.append(("--screenshot", args.screenshot))
    _check_distinct(outputs, getattr(args, "model", None))


def _check_line_settings(args: argparse.Namespace) -> None:
    """The --line settings (with --hidden-lines) make a valid LineStyle."""
    from .styles import LineStyle

    try:
        LineStyle(**_line_fields(args))
    except (TypeError, ValueError) as error:
        raise _UsageError(f"argument --line: {error}") from None


def _line_fields(args: argparse.Namespace) -> dict[str, object]:
    fields = dict(args.line)
    if args.hidden_lines:
        fields["hidden_lines"] = True
    return fields


def _check_model(path: Path, option: str) -> None:
    from .scene import MESH_SUFFIXES

    if path.is_dir():
        raise _UsageError(f"argument {option}: expected a mesh file, got the folder {str(path)!r}")
    if not path.is_file():
        raise _UsageError(f"argument {option}: no such mesh file: {str(path)!r}")
    if path.suffix.lower() not in MESH_SUFFIXES:
        raise _UsageError(
            f"argument {option}: expected a mesh file ending in {', '.join(MESH_SUFFIXES)}, "
            f"got {str(path)!r}"
        )


def _check_output(path: Path, option: str, suffixes: Sequence[str], kind: str) -> None:
    """The suffix is one of ``suffixes`` and the file can be created in its folder."""
    if path.suffix.lower() not in suffixes:
        raise _UsageError(
            f"argument {option}: expected {kind} ending in {' or '.join(suffixes)}, "
            f"got {str(path)!r}"
        )
    _check_destination(path, option)


def _check_destination(path: Path, option: str) -> None:
    """``path`` names a file (new or not) in an existing, writable folder."""
    if path.is_dir():
        raise _UsageError(f"argument {option}: expected a file name, got the folder {str(path)!r}")
    folder = path.parent
    if not folder.is_dir():
        # Name the part of the path that is wrong: the nearest existing ancestor.
        existing = folder
        while not existing.exists() and existing != existing.parent:
            existing = existing.parent
        if existing.exists() and not existing.is_dir():
            raise _UsageError(
                f"argument {option}: cannot write {str(path)!r}: {str(existing)!r} is a file, "
                "not a folder"
            )
        raise _UsageError(
            f"argument {option}: cannot write {str(path)!r}: the folder {str(folder)!r} "
            "does not exist"
        )
    if not os.access(folder, os.W_OK | os.X_OK):
        raise _UsageError(
            f"argument {option}: cannot write {str(path)!r}: the folder {str(folder)!r} "
            "is not writable"
        )


def _check_image_output(path: Path, option: str) -> None:
    """The suffix names an image format Pillow can write a frame in (tried on a pixel)."""
    from PIL import Image

    suffix = path.suffix.lower()
    fmt = Image.registered_extensions().get(suffix)
    ok = fmt is not None
    if ok:
        pixel = Image.new("RGBA", (1, 1))
        if suffix in (".jpg", ".jpeg", ".bmp"):  # as Frame.save does
            pixel = pixel.convert("RGB")
        try:
            pixel.save(io.BytesIO(), format=fmt)
        except Exception:
            ok = False
    if not ok:
        raise _UsageError(
            f"argument {option}: expected an image file Pillow can write (e.g. .png, .jpg, "
            f".webp, .tif), got {str(path)!r}"
        )
    _check_destination(path, option)


def _check_turntable(args: argparse.Namespace) -> None:
    from ._files import ANIMATION_SUFFIXES, GIF_FPS, MP4_PACKAGE, video_backend

    _check_output(args.output, "-o/--output", ANIMATION_SUFFIXES, "a GIF or MP4 file")
    if args.output.suffix.lower() == ".gif":
        low, high = GIF_FPS
        if not low <= args.fps <= high:
            raise _UsageError(
                f"argument --fps: a GIF's frame delays are hundredths of a second; expected a "
                f"number from {low:g} to {high:g}, got {args.fps:g}"
            )
        return
    backend = video_backend()
    if backend is None:
        raise _UsageError(
            f"argument -o/--output: writing MP4 needs the {MP4_PACKAGE} package, which is not "
            f"installed: run `pip install 'ukiyoe[mp4]'` (or write a .gif)"
        )
    if backend == "imageio-ffmpeg":
        import imageio_ffmpeg  # type: ignore[import-not-found,unused-ignore]

        try:
            imageio_ffmpeg.get_ffmpeg_exe()
        except Exception as error:
            raise _UsageError(
                f"argument -o/--output: writing MP4 needs an ffmpeg program: {_one_line(error)}"
            ) from None
    width, height = args.size
    if width % 2 or height % 2:
        raise _UsageError(
            f"argument --size: MP4 (H.264) needs an even width and height, got {width}x{height}"
        )


def _check_bench(args: argparse.Namespace) -> None:
    from .coherence import MOTIONS

    if args.plots is not None and not args.scaling:
        raise _UsageError("argument --plots: only with --scaling")
    if args.tessellation or args.scaling:
        return
    least = 2 if args.coherence else 1
    if args.frames is not None and args.frames < least:
        raise _UsageError(
            f"argument --frames: expected at least {least} with --coherence, got {args.frames}"
        )
    if not args.coherence:
        return
    unknown = [m for m in args.motions if m not in MOTIONS]
    if not args.motions or unknown:
        raise _UsageError(
            f"argument --motions: expected some of {','.join(MOTIONS)} separated by commas, "
            f"got {','.join(args.motions) or 'nothing'}"
        )
    frames = args.frames if args.frames is not None else 36
    if "dolly" in args.motions:
        step = max(args.steps)
        if step * (frames - 1) >= 100:
            raise _UsageError(
                f"argument --steps: a dolly moves by step percent of the distance per frame; "
                f"expected step x (frames - 1) below 100, got {step:g} x {frames - 1}"
            )


def _batch_job(args: argparse.Namespace):  # type: ignore[no-untyped-def]
    """The job the batch arguments describe, its inputs found and its output folder
    writable; _UsageError naming the argument or the job file's field otherwise."""
    from .batching import Job, load_job
    from .batching.backends import import_ray
    from .batching.job import Style
    from .batching.manifest import import_parquet
    from .styles import Preset

    styles = None
    if args.style is not None or args.line:
        names = args.style or ("edo",)
        known = [p.value for p in Preset]
        unknown = [n for n in names if n not in known]
        if not names or unknown:
            raise _UsageError(
                f"argument --style: expected some of {','.join(known)} separated by commas, "
                f"got {','.join(args.style or ()) or 'nothing'}"
            )
        try:
            styles = tuple(Style(Preset.from_name(n), tuple(args.line)) for n in names)
        except (TypeError, ValueError) as error:
            raise _UsageError(f"argument --line: {error}") from None
    fields = {
        "inputs": tuple(args.inputs) or None,
        "output": args.output,
        "views": args.views,
        "elevation_deg": args.elevation,
        "camera_files": args.camera_files,
        "styles": styles,
        "sizes": tuple(args.size) if args.size else None,
        "reference_scale": args.reference_scale,
        "svg": args.svg,
        "strokes": args.strokes,
        "ids": args.ids,
        "parquet": args.parquet,
    }
    try:
        if args.job is not None:
            job = load_job(args.job, **fields)
        else:
            if fields["inputs"] is None:
                raise _UsageError(
                    "argument INPUT: expected mesh files, globs or folders (or --job)"
                )
            if args.output is None:
                raise _UsageError("argument -o/--output: expected the output folder (or --job)")
            job = Job(**{k: v for k, v in fields.items() if v is not None})
        job.items()
    except (TypeError, ValueError) as error:
        where = "--job" if args.job is not None else "INPUT"
        raise _UsageError(f"argument {where}: {_one_line(error)}") from None
    existing = job.output
    while not existing.exists() and existing != existing.parent:
        existing = existing.parent
    if job.output.exists() and not job.output.is_dir():
        raise _UsageError(f"argument -o/--output: {str(job.output)!r} is a file, not a folder")
    if not existing.is_dir() or not os.access(existing, os.W_OK | os.X_OK):
        raise _UsageError(f"argument -o/--output: cannot write into {str(existing)!r}")
    try:
        if args.ray is not None:
            import_ray()
        if job.parquet:
            import_parquet()
    except RuntimeError as error:
        option = "--ray" if args.ray is not None and "Ray" in str(error) else "--parquet"
        raise _UsageError(f"argument {option}: {error}") from None
    return job


def _check_distinct(outputs: list[tuple[str, Path]], model: Path | None) -> None:
    seen: dict[str, str] = {}
    if model is not None:
        seen[os.path.realpath(model)] = "MODEL"
    for option, path in outputs:
        key = os.path.realpath(path)
        if key in seen:
            raise _UsageError(
                f"argument {option}: expected a file other than {seen[key]}'s, got {str(path)!r}"
            )
        seen[key] = option


# ---------------------------------------------------------------------------------------------
# Running


def _one_line(error: BaseException | str) -> str:
    text = " ".join(str(error).split())
    return text or type(error).__name__


def _quiet_device_select_layer() -> None:
    """Keeps Mesa's Vulkan device-select layer from printing "XDG_RUNTIME_DIR is invalid".

    The layer asks the Wayland compositor for its GPU while listing devices; without
    XDG_RUNTIME_DIR (headless servers, CI) there is none to ask. ukiyoe ranks adapters itself,
    so the layer's ordering is not needed. Only the command line, which owns its process, sets
    this; the library never changes the environment.
    """
    steered = ("XDG_RUNTIME_DIR", "NODEVICE_SELECT", "MESA_VK_DEVICE_SELECT", "DRI_PRIME")
    if not any(os.environ.get(name) for name in steered):
        os.environ["NODEVICE_SELECT"] = "1"


def main(argv: Sequence[str] | None = None) -> int:
    """Runs the command line; returns the exit status (2 for a bad argument, 1 for a failure,
    3 without a GPU adapter or display, 130 when interrupted)."""
    try:
        args = _parser().parse_args(argv)
    except SystemExit as stop:  # --help, --version and usage errors
        return stop.code if isinstance(stop.code, int) else (0 if stop.code is None else 2)
    try:
        _validate(args)
    except _UsageError as error:
        print(f"ukiyoe: error: {_one_line(error)}", file=sys.stderr)
        return 2
    _quiet_device_select_layer()
    try:
        return _COMMANDS[args.command](args)
    except KeyboardInterrupt:
        if args.debug:
            traceback.print_exc()
        print("ukiyoe: interrupted", file=sys.stderr)
        return 130
    except Exception as error:
        if args.debug:
            traceback.print_exc()
        print(f"ukiyoe: error: {_one_line(error)}", file=sys.stderr)
        return 3 if isinstance(error, (NoAdapterError, DisplayError)) else 1


def _demo(args: argparse.Namespace) -> int:
    from ._files import atomic_outputs
    from .demo import render_demo

    width, height = args.size
    with atomic_outputs(args.output) as (image,):
        frame = render_demo(None, width, height)
        frame.save(image)
    print(f"wrote {args.output} ({len(frame.strokes)} strokes, {frame.timings['total']:.0f} ms)")
    return 0


def _model_scene(args: argparse.Namespace):  # type: ignore[no-untyped-def]
    from .scene import Scene
    from .styles import Preset

    preset = Preset.from_name(args.style)
    scene = Scene.from_model(args.model, preset)
    fields = _line_fields(args)
    if fields:
        for obj in scene.objects:
            obj.lines = dataclasses.replace(obj.lines, **fields)  # type: ignore[arg-type]
    return scene, preset


def _renderer(args: argparse.Namespace, preset):  # type: ignore[no-untyped-def]
    from .renderer import Renderer

    width, height = args.size
    return Renderer(
        width,
        height,
        reference_scale=args.reference_scale,
        paper=preset.paper,
        background=preset.background,
    )


def _render(args: argparse.Namespace) -> int:
    from ._files import atomic_outputs
    from .camera import Camera, Projection

    outputs = [args.output] if args.svg is None else [args.output, args.svg]
    with atomic_outputs(*outputs) as files:
        scene, preset = _model_scene(args)
        renderer = _renderer(args, preset)
        camera = Camera.fit(
            scene,
            args.azimuth,
            args.elevation,
            renderer.aspect,
            projection=Projection(args.projection),
        )
        frame = renderer.render_frame(scene, camera)
        frame.save(files[0])
        if args.svg is not None:
            frame.to_svg(
                files[1], merge=args.svg_merge, order=args.svg_order, outlines=args.svg_outlines
            )
    print(f"wrote {args.output} ({len(frame.strokes)} strokes, {frame.timings['total']:.0f} ms)")
    if args.svg is not None and (args.svg_merge or args.svg_order):
        from .svg import pen_travel, plot_paths

        before = pen_travel(plot_paths(frame.strokes))
        after = pen_travel(plot_paths(frame.strokes, merge=args.svg_merge, order=args.svg_order))
        print(f"wrote {args.svg}: pen-up travel {before:.0f} px in stroke order, {after:.0f} px")
    return 0


def _turntable(args: argparse.Namespace) -> int:
    from tqdm import tqdm

    from ._files import atomic_outputs, open_frame_writer
    from .camera import Camera, Projection

    width, height = args.size
    with atomic_outputs(args.output) as (animation,):
        scene, preset = _model_scene(args)
        renderer = _renderer(args, preset)
        writer = open_frame_writer(animation, width, height, args.fps)
        cameras = (
            Camera.fit(
                scene,
                360.0 * i / args.frames,
                args.elevation,
                renderer.aspect,
                projection=Projection(args.projection),
            )
            for i in range(args.frames)
        )
        try:
            # Each next frame's GPU passes are drawn while the one before is analysed.
            frames = renderer.render_frames(scene, cameras)
            for frame in tqdm(frames, total=args.frames, desc="turntable", unit="frame"):
                writer.write(frame.image)
        except BaseException:
            try:
                writer.close()
            except Exception:
                pass  # the first failure is the one to report; the file is removed
            raise
        writer.close()
    print(f"wrote {args.output} ({args.frames} frames)")
    return 0


def _view(args: argparse.Namespace) -> int:
    from ._files import atomic_outputs
    from .camera import Camera, Projection
    from .viewer import show

    scene, preset = _model_scene(args)
    width, height = args.size
    projection = Projection(args.projection)
    # The viewer frames the scene itself in perspective; other projections start fitted.
    camera = None
    if projection is not Projection.PERSPECTIVE:
        camera = Camera.fit(scene, 30.0, 20.0, width / height, projection=projection)

    def run(screenshot: Path | None):  # type: ignore[no-untyped-def]
        return show(
            scene,
            camera,
            width=width,
            height=height,
            frames=args.frames,
            screenshot=screenshot,
            vsync=not args.no_vsync,
            reference_scale=args.reference_scale,
            paper=preset.paper,
            background=preset.background,
            title=f"ukiyoe — {args.model.name}",
        )

    if args.frames is None or args.screenshot is None:
        # Interactively S may save many times, straight to the file.
        report = run(args.screenshot)
    else:
        with atomic_outputs(args.screenshot) as (shot,):
            report = run(shot)
            if shot.stat().st_size == 0:
                raise RuntimeError(
                    f"the viewer closed before its last frame; {args.screenshot} not written"
                )
    print(report)
    return 0


def _bench(args: argparse.Namespace) -> int:
    if args.tessellation:
        from .coherence import format_tessellation, run_tessellation

        print(format_tessellation(run_tessellation()))
        return 0
    if args.scaling:
        from .scaling import format_scaling, plot_scaling, run_scaling

        points = run_scaling(frames=args.frames if args.frames is not None else 10)
        print(format_scaling(points))
        if args.plots is not None:
            for path in plot_scaling(points, args.plots):
                print(f"wrote {path}")
        return 0
    if args.batch:
        from .bench import format_batch, run_batch_bench

        print(
            format_batch(
                run_batch_bench(size=args.size if args.size != (1280, 720) else (640, 360))
            )
        )
        return 0
    if args.overhead:
        from .bench import format_overhead, run_overhead

        frames = args.frames if args.frames is not None else 8
        print(format_overhead(run_overhead(size=args.size, frames=frames)))
        return 0
    if args.soak:
        from .bench import format_soak, run_soak

        frames = args.frames if args.frames is not None else 10_000
        print(format_soak(run_soak(frames, size=args.size)))
        return 0
    frames = args.frames if args.frames is not None else (36 if args.coherence else 30)
    if args.coherence:
        from .coherence import format_coherence, run_coherence

        measured = run_coherence(
            args.models, size=args.size, frames=frames, steps=args.steps, motions=args.motions
        )
        print(format_coherence(measured))
        return 0
    from .bench import format_table, run_bench

    results = run_bench(args.models, size=args.size, frames=frames)
    print(format_table(results))
    return 0


def _batch(args: argparse.Namespace) -> int:
    from .batching import BatchInterrupted, batch

    try:
        summary = batch(
            args.batch_job,
            workers=args.workers,
            ray=args.ray,
            retries=args.retries,
            progress=False if args.quiet else None,
        )
    except BatchInterrupted as stop:
        print(stop.summary)
        print("ukiyoe: interrupted; run the same command again to resume", file=sys.stderr)
        return 130
    print(summary)
    if summary.failed:
        print(
            f"ukiyoe: error: {summary.failed} of {summary.total} items failed "
            f'(status "error" in {summary.manifest})',
            file=sys.stderr,
        )
        return 1
    return 0


def _info(args: argparse.Namespace) -> int:
    from .renderer import Renderer, list_adapters

    print(f"ukiyoe {__version__} (Python {sys.version.split()[0]})")
    adapters = list_adapters()
    print("adapters:" if adapters else "adapters: none")
    for name in adapters:
        print(f"  {name}")
    adapter = Renderer(64, 64).adapter
    print(f"using: {adapter.name} ({adapter.backend}, {adapter.device_type})")
    print(f"driver: {adapter.driver} {adapter.driver_info}".rstrip())
    print(f"largest image side: {adapter.max_texture_side} px")
    return 0


_COMMANDS = {
    "demo": _demo,
    "render": _render,
    "turntable": _turntable,
    "view": _view,
    "bench": _bench,
    "batch": _batch,
    "info": _info,
}

if __name__ == "__main__":
    raise SystemExit(main())
