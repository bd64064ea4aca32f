"""ukiyoe: real-time Japanese ukiyo-e woodblock-print rendering of triangle meshes.

After Brown & Arandjelović, "Making Japanese Ukiyo-e Art 3D in Real-Time" (Sci 2020). Build a
:class:`Scene`, choose a :class:`Camera`, and render it with a :class:`Renderer`::

    import ukiyoe as ue

    scene = ue.Scene()
    scene.add_mesh("teapot.obj", colour="#2b4c7e", fill=ue.Bokashi2(shade="#10203a"))
    scene.add_light((4.0, 6.0, 3.0))
    frame = ue.Renderer(1280, 720).render_frame(scene, ue.Camera.fit(scene, azimuth_deg=30))
    frame.save("teapot.png")
"""

from __future__ import annotations

import os

# Quiet by default: Mesa's device-select Vulkan layer asks Wayland for the default GPU, and
# without XDG_RUNTIME_DIR (servers, CI, cron) libwayland prints an error twice per process.
# wgpu ranks the adapters itself, so the layer adds nothing there; it is turned off before
# the first device opens, unless the caller set NODEVICE_SELECT already.
if not os.environ.get("XDG_RUNTIME_DIR"):
    os.environ.setdefault("NODEVICE_SELECT", "1")

from . import stages
from ._ukiyoe import __version__
from .batching import BatchSummary, Job, batch
from .camera import Camera, Projection
from .errors import DisplayError, InputTypeError, NoAdapterError
from .frame import KINDS, STAGES, Frame, Stroke
from .renderer import PAPER_COLOUR, AdapterInfo, Renderer, list_adapters
from .scene import Light, Mesh, ObjectEdges, Scene, SceneObject, load_meshes
from .styles import (
    RGB,
    Bokashi1,
    Bokashi2,
    BuiltinPattern,
    ColourLike,
    Fill,
    Flat,
    LineStyle,
    Noise,
    Pattern,
    Preset,
    Shading,
    Texture,
    rgb,
)
from .viewer import ViewerReport, show, view_model

__all__ = [
    "__version__",
    "AdapterInfo",
    "BatchSummary",
    "Bokashi1",
    "Bokashi2",
    "BuiltinPattern",
    "Camera",
    "DisplayError",
    "ColourLike",
    "Fill",
    "Flat",
    "Frame",
    "Light",
    "LineStyle",
    "Mesh",
    "NoAdapterError",
    "InputTypeError",
    "Job",
    "Noise",
    "ObjectEdges",
    "PAPER_COLOUR",
    "Pattern",
    "Preset",
    "Projection",
    "RGB",
    "Renderer",
    "STAGES",
    "KINDS",
    "Scene",
    "SceneObject",
    "Shading",
    "Stroke",
    "Texture",
    "ViewerReport",
    "batch",
    "list_adapters",
    "load_meshes",
    "rgb",
    "show",
    "stages",
    "view_model",
]
