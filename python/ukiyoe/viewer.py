"""The interactive viewer: a native window presenting through the GPU.

The window is drawn by the Rust core (winit and a wgpu surface); no frame passes through
Python. It needs an X11 display (``DISPLAY``; under Xvfb too) and runs on lavapipe as well
as on a real GPU.

Mouse: left drag orbits, right or middle drag pans, the wheel zooms. Keys (also in the
window title, with fps and per-stage timings):

===================  ==========================================================
R / F                reset the camera / fit the scene
O                    projection: perspective, orthographic, oblique, reverse
1 / 2 / 3            toggle boundary / crease / silhouette lines (selected object)
V                    hidden lines of the selected object on / off (dashed)
Z                    width by depth of the selected object on / off (nearer thicker)
G                    widths by kind: contour heavier than folds / uniform
E                    inks by kind: folds in iron red / all in one ink
K, Shift+K           taper length + / - 5 px (below 0: the brush's own)
N, Shift+N           minimum stroke width + / - 0.5 px
Tab                  select the next object
C                    cycle its colour: flat, pattern, Bokashi 1, Bokashi 2 Gouraud,
                     Bokashi 2 Phong
P                    paper on / off
L, Shift+L (] / [)   link depth + / -
M, Shift+M           max misses + / -
W, Shift+W           search width + / -
A, Shift+A           crease angle + / - 5 degrees
I, Shift+I           reference (id image) scale + / - 0.25
B, Shift+B           stroke width + / - 0.5 px
D / T                show the reference id image / the traced polylines only
S                    save a screenshot PNG
H                    print the keys
Esc / Q              quit
===================  ==========================================================
"""

from __future__ import annotations

import os
import warnings
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Union

from . import _ukiyoe
from ._checks import _count
from .camera import Camera
from .errors import _type_error
from .renderer import _DEPTH_BIAS, _DEPTH_BIAS_SLOPE, PAPER_COLOUR, _options
from .scene import Scene
from .styles import ColourLike, Preset

__all__ = ["ViewerReport", "show", "view_model"]

PathLike = Union[str, "os.PathLike[str]"]


@dataclass(frozen=True)
class ViewerReport:
    """What a viewer run measured.

    ``fps`` counts the frames after the first (which builds pipelines) over the time
    between the first and the last presented frame (0 with fewer than two frames);
    ``median_ms`` is the median milliseconds of each renderer stage (:data:`ukiyoe.STAGES`),
    then of the window's own: ``acquire`` (waiting for the window's next texture) and
    ``present`` (handing it to the window system).
    """

    frames: int
    fps: float
    median_ms: Mapping[str, float]

    def __str__(self) -> str:
        stages = ", ".join(f"{name} {ms:.2f}" for name, ms in self.median_ms.items())
        return f"{self.frames} frames, {self.fps:.1f} fps; median ms: {stages}"


def show(
    scene: Scene,
    camera: Camera | None = None,
    *,
    width: int = 1280,
    height: int = 720,
    frames: int | None = None,
    screenshot: PathLike | None = None,
    vsync: bool = True,
    reference_scale: float = 1.0,
    paper: bool = True,
    background: ColourLike = PAPER_COLOUR,
    title: str = "ukiyoe",
) -> ViewerReport:
    """Opens a ``width`` x ``height`` window on ``scene`` and returns when it is closed.

    ``camera`` defaults to :meth:`Camera.fit` for the window's aspect. With ``frames`` the
    window shows that many frames of a scripted orbit (once around the camera's target
    about its up axis, ending exactly at ``camera``), writes the last one to ``screenshot``
    when given, and closes. Interactively S saves to ``screenshot`` (default:
    ``ukiyoe-screenshot-NNN.png`` in the working folder). ``vsync=False`` presents without
    waiting for the display, to measure the frame rate. The other options are those of
    :class:`ukiyoe.Renderer`.

    The window runs without holding the GIL. Keys change a copy of the scene; ``scene``
    itself is left as it was.

    Raises ValueError for bad arguments, :class:`ukiyoe.NoAdapterError` when no GPU can
    present to the window, and RuntimeError when no display can be opened (``DISPLAY``
    unset, or the X server refuses the connection).
    """
    if not isinstance(scene, Scene):
        raise _type_error("scene", "a ukiyoe.Scene", scene)
    if camera is not None and not isinstance(camera, Camera):
        raise _type_error("camera", "a ukiyoe.Camera", camera)
    options = _options(
        width, height, reference_scale, paper, background, _DEPTH_BIAS, _DEPTH_BIAS_SLOPE
    )
    if camera is None and scene.bounds() is not None:
        camera = Camera.fit(scene, aspect=options["width"] / options["height"])
    if frames is not None and _count("frames", frames) < 1:
        raise ValueError(f"frames must be at least 1, got {frames}")
    if not isinstance(vsync, bool):
        raise ValueError(f"vsync must be True or False, got {vsync!r}")
    if not isinstance(title, str):
        raise ValueError(f"title must be a string, got {type(title).__name__}")
    origin = scene._origin()
    count, fps, median = _ukiyoe.show(
        scene._native(origin),
        None if camera is None else camera._native(origin),
        options,
        vsync,
        None if frames is None else int(frames),
        None if screenshot is None else os.fspath(screenshot),
        title,
    )
    return ViewerReport(count, fps, dict(median))


def view_model(
    model: PathLike,
    *,
    size: tuple[int, int] = (1280, 720),
    frames: int | None = None,
    screenshot: PathLike | None = None,
    vsync: bool = True,
    preset: Preset = Preset.EDO,
    reference_scale: float = 1.0,
    style: str | None = None,
) -> ViewerReport:
    """Opens the viewer on a model file styled by ``preset``, with the default light (see
    :meth:`Scene.from_model`); what ``ukiyoe view MODEL`` runs. See :func:`show`.

    ``style`` (a preset's name) is deprecated: pass ``preset``."""
    if style is not None:
        warnings.warn(
            "view_model(style=...) is deprecated; pass preset=ukiyoe.Preset...",
            DeprecationWarning,
            stacklevel=2,
        )
        preset = Preset.from_name(style)
    scene = Scene.from_model(model, preset)
    width, height = size
    return show(
        scene,
        width=width,
        height=height,
        frames=frames,
        screenshot=screenshot,
        vsync=vsync,
        reference_scale=reference_scale,
        paper=preset.paper,
        background=preset.background,
        title=f"ukiyoe — {Path(model).name}",
    )
