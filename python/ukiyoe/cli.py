"""The ``ukiyoe`` command: parses arguments and calls the public API.

::

    ukiyoe demo [-o ukiyoe-demo.png] [--size 1280x720]
    ukiyoe render MODEL -o out.png [--size 1280x720] [--svg out.svg] [--azimuth 30]
                  [--elevation 20] [--style edo|night|ink-only] [--reference-scale 1]
    ukiyoe turntable MODEL -o out.gif|out.mp4 [--frames 120] [--size 640x360] [--fps 30]
    ukiyoe view MODEL [--size 1280x720] [--frames N] [--screenshot shot.png] [--no-vsync]
    ukiyoe bench [MODEL ...] [--size 1280x720] [--frames 30]
    ukiyoe bench --coherence [MODEL ...] [--frames 36] [--steps 0.25,2] [--motions orbit,turn,dolly]
    ukiyoe bench --tessellation
    ukiyoe info
"""

from __future__ import annotations

import argparse
import os
import sys
from collections.abc import Sequence
from pathlib import Path

from . import __version__
from .errors import DisplayError, NoAdapterError

__all__ = ["main", "parse_size"]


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
        return parse_size(text)
    except ValueError as error:
        raise argparse.ArgumentTypeError(str(error)) from None


def _parser() -> argparse.ArgumentParser:
    from .styles import Preset

    styles = [p.value for p in Preset]
    parser = argparse.ArgumentParser(
        prog="ukiyoe", description="Render 3D meshes as Japanese ukiyo-e woodblock prints."
    )
    parser.add_argument("--version", action="version", version=f"ukiyoe {__version__}")
    commands = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    demo = commands.add_parser("demo", help="render the procedural demo print")
    demo.add_argument("-o", "--output", type=Path, default=Path("ukiyoe-demo.png"))
    demo.add_argument("--size", type=_size, default=(1280, 720), help="WIDTHxHEIGHT")

    def view_options(command: argparse.ArgumentParser, size: tuple[int, int]) -> None:
        command.add_argument("model", type=Path, help="OBJ, PLY, STL, OFF, GLB or GLTF file")
        command.add_argument("-o", "--output", type=Path, required=True)
        command.add_argument("--size", type=_size, default=size, help="WIDTHxHEIGHT")
        command.add_argument("--elevation", type=float, default=20.0, help="degrees")
        command.add_argument("--style", choices=styles, default="edo")
        command.add_argument("--reference-scale", type=float, default=1.0)

    render = commands.add_parser("render", help="render one model to an image")
    view_options(render, (1280, 720))
    render.add_argument("--azimuth", type=float, default=30.0, help="degrees")
    render.add_argument("--svg", type=Path, help="also write the strokes as SVG")

    turntable = commands.add_parser("turntable", help="render a model turning, to GIF or MP4")
    view_options(turntable, (640, 360))
    turntable.add_argument("--frames", type=int, default=120)
    turntable.add_argument("--fps", type=float, default=30.0)

    view = commands.add_parser("view", help="open the interactive viewer on a model")
    view.add_argument("model", type=Path, help="OBJ, PLY, STL, OFF, GLB or GLTF file")
    view.add_argument("--size", type=_size, default=(1280, 720), help="WIDTHxHEIGHT")
    view.add_argument("--frames", type=int, help="run a scripted orbit of N frames, then exit")
    view.add_argument("--screenshot", type=Path, help="where S (and a scripted run) saves")
    view.add_argument("--no-vsync", action="store_true", help="present without waiting")
    view.add_argument("--style", choices=styles, default="edo")
    view.add_argument("--reference-scale", type=float, default=1.0)

    bench = commands.add_parser("bench", help="time each stage on the paper's scenes")
    bench.add_argument("models", nargs="*", type=Path, help="models (default: paper scenes)")
    bench.add_argument("--size", type=_size, default=(1280, 720), help="WIDTHxHEIGHT")
    bench.add_argument("--frames", type=int, help="timed frames per scene (30) or per motion (36)")
    bench.add_argument(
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
    bench.add_argument(
        "--tessellation",
        action="store_true",
        help="strokes and ink of an icosphere's outline from 20k to 1.3M triangles",
    )

    commands.add_parser("info", help="version, adapters, driver and limits")
    return parser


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
    """Runs the command line; returns the exit status."""
    args = _parser().parse_args(argv)
    _quiet_device_select_layer()
    try:
        return _COMMANDS[args.command](args)
    except (ValueError, FileNotFoundError) as error:
        print(f"ukiyoe {args.command}: {error}", file=sys.stderr)
        return 2
    except (NoAdapterError, DisplayError) as error:
        print(f"ukiyoe {args.command}: {error}", file=sys.stderr)
        return 3


def _demo(args: argparse.Namespace) -> int:
    from .demo import render_demo

    width, height = args.size
    frame = render_demo(args.output, width, height)
    print(f"wrote {args.output} ({len(frame.strokes)} strokes, {frame.timings['total']:.0f} ms)")
    return 0


def _model_scene(args: argparse.Namespace):  # type: ignore[no-untyped-def]
    from .scene import Scene
    from .styles import Preset

    preset = Preset.from_name(args.style)
    scene = Scene()
    scene.add_mesh(args.model)
    preset.apply(scene)
    scene.add_default_light()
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
    from .camera import Camera

    scene, preset = _model_scene(args)
    renderer = _renderer(args, preset)
    camera = Camera.fit(scene, args.azimuth, args.elevation, renderer.aspect)
    frame = renderer.render_frame(scene, camera)
    frame.save(args.output)
    if args.svg is not None:
        frame.to_svg(args.svg)
    print(f"wrote {args.output} ({len(frame.strokes)} strokes, {frame.timings['total']:.0f} ms)")
    return 0


def _turntable(args: argparse.Namespace) -> int:
    import imageio.v3 as iio
    import numpy as np
    from tqdm import tqdm

    from .camera import Camera

    if args.frames < 1:
        raise ValueError(f"--frames must be at least 1, got {args.frames}")
    if args.fps <= 0:
        raise ValueError(f"--fps must be positive, got {args.fps}")
    suffix = args.output.suffix.lower()
    if suffix not in (".gif", ".mp4"):
        raise ValueError(f"turntable output must be .gif or .mp4, got {args.output.name!r}")
    if suffix == ".mp4" and not _has_video_backend():
        raise ValueError(
            "writing MP4 needs a video backend: `pip install imageio-ffmpeg` (or `pip install "
            "av`), or write a .gif"
        )
    scene, preset = _model_scene(args)
    renderer = _renderer(args, preset)
    images = []
    for i in tqdm(range(args.frames), desc="turntable", unit="frame"):
        azimuth = 360.0 * i / args.frames
        camera = Camera.fit(scene, azimuth, args.elevation, renderer.aspect)
        images.append(renderer.render_frame(scene, camera).image[..., :3])
    frames = np.stack(images)
    if suffix == ".gif":
        iio.imwrite(args.output, frames, duration=1000.0 / args.fps, loop=0)
    else:
        iio.imwrite(args.output, frames, fps=args.fps)
    print(f"wrote {args.output} ({args.frames} frames)")
    return 0


def _view(args: argparse.Namespace) -> int:
    from .viewer import view_model

    report = view_model(
        args.model,
        size=args.size,
        frames=args.frames,
        screenshot=args.screenshot,
        vsync=not args.no_vsync,
        style=args.style,
        reference_scale=args.reference_scale,
    )
    print(report)
    return 0


def _has_video_backend() -> bool:
    import importlib.util

    return any(importlib.util.find_spec(m) is not None for m in ("imageio_ffmpeg", "av"))


def _floats(text: str) -> tuple[float, ...]:
    try:
        return tuple(float(v) for v in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected numbers like 0.25,2, got {text!r}") from None


def _words(text: str) -> tuple[str, ...]:
    return tuple(w for w in text.split(",") if w)


def _bench(args: argparse.Namespace) -> int:
    if args.tessellation:
        from .coherence import format_tessellation, run_tessellation

        print(format_tessellation(run_tessellation()))
        return 0
    frames = args.frames if args.frames is not None else (36 if args.coherence else 30)
    if frames < (2 if args.coherence else 1):
        raise ValueError(f"--frames must be at least {2 if args.coherence else 1}, got {frames}")
    if args.coherence:
        from .coherence import format_coherence, run_coherence

        results = run_coherence(
            args.models, size=args.size, frames=frames, steps=args.steps, motions=args.motions
        )
        print(format_coherence(results))
        return 0
    from .bench import format_table, run_bench

    results = run_bench(args.models, size=args.size, frames=frames)
    print(format_table(results))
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
    "info": _info,
}

if __name__ == "__main__":
    raise SystemExit(main())
