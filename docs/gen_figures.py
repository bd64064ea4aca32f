"""Renders every figure of the documentation into ``docs/figures/`` (PNG), with the package itself.

    python docs/gen_figures.py [--force]

Everything is drawn from the built-in procedural demo scene (:mod:`ukiyoe.demo`) or from meshes
made here with numpy, never from the shared test models, so the site builds anywhere ukiyoe
renders (lavapipe is enough). The examples in ``examples/`` that need no shared model are run
too, into ``docs/figures/examples/``, and what they print is kept in ``manifest.json`` there for
the gallery page.

The mkdocs hook (``docs/hooks.py``) calls :func:`generate` before each build. A stamp file
records a hash of the inputs (the package, the native module, the examples and this script),
so an unchanged tree is not rendered again (``mkdocs serve`` rebuilds often); ``--force``, or
``UKIYOE_DOCS_FIGURES=always``, renders regardless.
"""

from __future__ import annotations

import hashlib
import json
import os
import subprocess
import sys
import time
from dataclasses import replace
from pathlib import Path

import numpy as np
import ukiyoe as ue
from PIL import Image, ImageDraw
from ukiyoe import stages
from ukiyoe.demo import demo_camera, demo_scene

# The examples' own shapes and layout, so the figures and the gallery draw alike.
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "examples"))
from _shared import side_by_side  # noqa: E402
from colour_styles import torus  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
FIGURES = ROOT / "docs" / "figures"
STAMP = FIGURES / ".stamp"

WIDTH, HEIGHT = 640, 360  # every full-width figure
TILE = (320, 240)  # colour-style tiles
PAPER = (255, 255, 255, 255)

# Examples that need no shared test model: run them. The others are shown with the image
# they made on the shared models (committed in docs/gallery/).
RUNNABLE_EXAMPLES = ("colour_styles", "reference_scale", "oblique_street")


# ---------------------------------------------------------------------------------------------
# Inputs and the stamp


def _inputs() -> list[Path]:
    package = Path(ue.__file__).resolve().parent
    files = sorted(package.glob("*.py")) + sorted(package.glob("_ukiyoe*.so"))
    files += sorted(package.glob("_ukiyoe*.pyd"))
    files += sorted((ROOT / "examples").glob("*.py"))
    files += sorted((ROOT / "docs" / "snippets").glob("*.py"))
    return [*files, Path(__file__).resolve()]


def _digest() -> str:
    h = hashlib.sha256()
    for path in _inputs():
        h.update(path.name.encode())
        h.update(path.read_bytes())
    return h.hexdigest()


def up_to_date() -> bool:
    """Whether the figures were made from exactly the present inputs."""
    return STAMP.is_file() and STAMP.read_text().strip() == _digest()


# ---------------------------------------------------------------------------------------------
# Drawing helpers


def _colours(ids: np.ndarray, seed: int = 7) -> np.ndarray:
    """A bright, stable colour per id (``(n, 3) uint8``), the same for an id in every figure."""
    x = (ids.astype(np.uint64) + np.uint64(seed)) * np.uint64(2654435761)
    x ^= x >> np.uint64(13)
    x *= np.uint64(0x9E3779B1)
    hue = (x % np.uint64(360)).astype(np.float64) / 360.0
    # hsv -> rgb at s = 0.8, v = 0.85
    i = np.floor(hue * 6).astype(int) % 6
    f = hue * 6 - np.floor(hue * 6)
    v, s = 0.85, 0.8
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    table = np.stack(
        [
            np.stack([np.full_like(f, v), t, np.full_like(f, p)], -1),
            np.stack([q, np.full_like(f, v), np.full_like(f, p)], -1),
            np.stack([np.full_like(f, p), np.full_like(f, v), t], -1),
            np.stack([np.full_like(f, p), q, np.full_like(f, v)], -1),
            np.stack([t, np.full_like(f, p), np.full_like(f, v)], -1),
            np.stack([np.full_like(f, v), np.full_like(f, p), q], -1),
        ]
    )
    rgb = table[i, np.arange(len(ids))]
    return (rgb * 255).astype(np.uint8)


def _colour(edge_id: int) -> tuple[int, int, int]:
    r, g, b = _colours(np.array([edge_id]))[0]
    return (int(r), int(g), int(b))


def _faded(image: np.ndarray, amount: float = 0.8) -> Image.Image:
    """An RGBA image washed towards white, as a quiet backdrop for diagrams."""
    rgb = image[..., :3].astype(np.float32)
    rgb = rgb + (255.0 - rgb) * amount
    return Image.fromarray(rgb.astype(np.uint8)).convert("RGBA")


def _save(image: Image.Image | np.ndarray, name: str) -> Path:
    path = FIGURES / name
    path.parent.mkdir(parents=True, exist_ok=True)
    if isinstance(image, np.ndarray):
        image = Image.fromarray(np.ascontiguousarray(image))
    image.save(path, optimize=True)
    return path


# ---------------------------------------------------------------------------------------------
# The figures


def island_camera() -> ue.Camera:
    """A closer view of the demo print's island: pagoda, boxes, a boat and Fuji behind."""
    return ue.Camera.look_at((4.0, 5.0, 6.0), (8.0, 3.5, -9.0), fov_y_deg=35.0)


def pipeline_figures() -> None:
    """The pipeline page: each stage of the line analysis on one view of the demo scene."""
    scene = demo_scene()
    renderer = ue.Renderer(WIDTH, HEIGHT, coherent=False)

    camera = island_camera()
    frame = renderer.render_frame(scene, camera, keep_ids=True)
    _save(frame.image, "stage-final.png")
    plain = renderer.render_plain(scene, camera)
    _save(plain, "stage-plain.png")

    # 1. Important edges (Algorithm 1), by kind, as they survive in the reference image.
    ids = renderer.reference_image(scene, camera)
    assert frame.ids is not None and np.array_equal(ids, frame.ids)
    kinds = np.zeros(stages.max_edge_id(scene) + 1, dtype=np.uint8)
    for edges in stages.important_edges(scene, camera):
        kinds[edges.id_offset + edges.ids.astype(np.int64) + 1] = edges.kinds
    kind_colour = np.zeros((8, 3), dtype=np.uint8)
    kind_colour[ue.ObjectEdges.BOUNDARY] = (214, 39, 40)  # red
    kind_colour[ue.ObjectEdges.CREASE] = (31, 119, 180)  # blue
    kind_colour[ue.ObjectEdges.SILHOUETTE] = (20, 20, 20)  # ink
    # An edge of several kinds: silhouette wins, then boundary.
    for k in range(8):
        if k & ue.ObjectEdges.SILHOUETTE:
            kind_colour[k] = kind_colour[ue.ObjectEdges.SILHOUETTE]
        elif k & ue.ObjectEdges.BOUNDARY:
            kind_colour[k] = kind_colour[ue.ObjectEdges.BOUNDARY]
        elif k & ue.ObjectEdges.CREASE:
            kind_colour[k] = kind_colour[ue.ObjectEdges.CREASE]
    backdrop = np.asarray(_faded(plain, 0.75)).copy()
    hit = ids > 0
    backdrop[hit, :3] = kind_colour[kinds[ids[hit]]]
    _save(backdrop, "stage-edges.png")

    # 2. The reference id image: every visible important edge in its own colour.
    present = stages.scan(ids, stages.max_edge_id(scene))
    palette = np.zeros((stages.max_edge_id(scene) + 1, 3), dtype=np.uint8)
    palette[present] = _colours(present)
    reference = np.full((*ids.shape, 4), 255, dtype=np.uint8)
    reference[hit, :3] = palette[ids[hit]]
    _save(reference, "stage-ids.png")

    # 3. Traced segments (Bresenham through the id image), each edge in its id's colour;
    #    a dot marks a segment end that reaches its edge's own end point (linkable there).
    traced = stages.trace(scene, camera, ids)
    image = _faded(plain, 0.88)
    draw = ImageDraw.Draw(image)
    for edge in traced:
        colour = _colour(edge.id)
        for (a, b), (ta, tb) in zip(edge.segments.tolist(), edge.touches.tolist()):
            draw.line([tuple(a), tuple(b)], fill=colour, width=2)
            for point, touches in ((a, ta), (b, tb)):
                if touches:
                    x, y = point
                    draw.ellipse([x - 1.5, y - 1.5, x + 1.5, y + 1.5], fill=colour)
    _save(image, "stage-traced.png")

    # 4. Linked polylines: one colour per polyline, dots at both ends.
    linked = stages.link(scene, camera, ids)
    image = _faded(plain, 0.88)
    draw = ImageDraw.Draw(image)
    for index, stroke in enumerate(linked):
        colour = _colour(index * 7919 + 1)
        points = [tuple(p) for p in stroke.points.tolist()]
        draw.line(points, fill=colour, width=2, joint="curve")
        for x, y in (points[0], points[-1]):
            draw.ellipse([x - 2, y - 2, x + 2, y + 2], outline=(0, 0, 0), fill=colour)
    _save(image, "stage-linked.png")

    # 5. Strips: the ribbon triangles of the stroke pass, enlarged 4x around the boxes.
    ribbons = stages.strips(scene, camera, ids, WIDTH, HEIGHT)
    zoom, (x0, y0) = 4.0, (200.0, 220.0)  # the crop's top-left corner, output pixels
    crop = Image.fromarray(np.ascontiguousarray(plain)).crop(
        (int(x0), int(y0), int(x0 + WIDTH / zoom), int(y0 + HEIGHT / zoom))
    )
    base = np.asarray(crop.resize((WIDTH, HEIGHT), Image.Resampling.NEAREST))
    image = _faded(base, 0.8)
    draw = ImageDraw.Draw(image)
    corners = (ribbons.positions - (x0, y0)) * zoom
    for tri in ribbons.triangles:
        points = [tuple(corners[v]) for v in tri]
        colour = _colour(int(ribbons.polyline[tri[0]]) * 7919 + 1)
        draw.polygon(points, fill=(*colour, 255), outline=(40, 40, 40))
    _save(image, "stage-strips.png")

    counts: dict[str, object] = {
        "important": int(sum(len(e.ids) for e in stages.important_edges(scene, camera))),
        "visible": len(present),
        "segments": int(sum(len(e.segments) for e in traced)),
        "polylines": len(linked),
        "strokes": len(frame.strokes),
        "triangles": len(ribbons.triangles),
    }

    # 6. The paper's parameters, one comparison each: the strokes of each setting drawn one
    #    colour per stroke over the faded print, so broken and joined strokes show.
    parameter_figures(counts)
    (FIGURES / "stage-counts.json").write_text(json.dumps(counts, indent=1) + "\n")


def _strokes_drawing(frame: ue.Frame, backdrop: np.ndarray) -> np.ndarray:
    image = _faded(backdrop, 0.85)
    draw = ImageDraw.Draw(image)
    for stroke in frame.strokes:
        colour = _colour(stroke.id * 7919 + int(stroke.edges[0]))
        points = [tuple(p) for p in stroke.points.tolist()]
        draw.line(points, fill=colour, width=2, joint="curve")
        for x, y in (points[0], points[-1]):
            draw.ellipse([x - 1.5, y - 1.5, x + 1.5, y + 1.5], fill=colour)
    return np.asarray(image)


def parameter_figures(counts: dict[str, object]) -> None:
    """Line parameters of the paper side by side (output 640x360 each)."""

    def compare(
        name: str,
        camera: ue.Camera,
        option: str,
        values: tuple[float, ...],
        reference_scale: float = 1.0,
    ) -> None:
        renderer = ue.Renderer(WIDTH, HEIGHT, reference_scale=reference_scale, coherent=False)
        images, found = [], {}
        for value in values:
            scene = demo_scene()
            for obj in scene.objects:
                if obj.lines.enabled:
                    obj.lines = replace(obj.lines, **{option: value})
            frame = renderer.render_frame(scene, camera)
            images.append(_strokes_drawing(frame, frame.image))
            edges = [len(s.edges) for s in frame.strokes]
            found[f"{value:g}"] = {
                "strokes": len(frame.strokes),
                "edges_per_stroke": round(float(np.mean(edges)), 1),
                "ink_px": round(sum(s.length_px for s in frame.strokes)),
            }
        _save(side_by_side(images, gap=6), f"param-{name}.png")
        counts[f"param-{name}"] = found

    island = island_camera()
    compare("link-depth", demo_camera(), "link_depth", (1, 3), reference_scale=0.25)
    compare("max-misses", island, "max_misses", (2, 30))
    compare("search-width", island, "search_width_px", (0, 2), reference_scale=0.5)
    compare("crease", island, "crease_angle_deg", (20, 70))

    scene = demo_scene()
    images, found = [], {}
    for scale in (0.25, 1.0, 2.0):
        renderer = ue.Renderer(WIDTH // 3, HEIGHT // 3, reference_scale=scale, coherent=False)
        frame = renderer.render_frame(scene, island)
        images.append(frame.image)
        found[f"{scale:g}"] = {
            "reference": "x".join(map(str, renderer.reference_size)),
            "strokes": len(frame.strokes),
        }
    _save(side_by_side(images, gap=6), "param-reference-scale.png")
    counts["param-reference-scale"] = found


def style_figures() -> None:
    """The colour blocks of the paper, each on one torus, and the presets on the demo."""
    blue, indigo = (0.17, 0.30, 0.49), (0.05, 0.09, 0.20)
    fills = {
        "flat": ue.Flat(),
        "pattern-seigaiha": ue.Pattern(ue.BuiltinPattern.SEIGAIHA, ink=(0.85, 0.88, 0.92)),
        "pattern-asanoha": ue.Pattern(ue.BuiltinPattern.ASANOHA, ink=(0.85, 0.88, 0.92)),
        "pattern-ichimatsu": ue.Pattern(ue.BuiltinPattern.ICHIMATSU, ink=(0.85, 0.88, 0.92)),
        "bokashi1": ue.Bokashi1(shade=indigo),
        "bokashi2-gouraud": ue.Bokashi2(shade=indigo, shading=ue.Shading.GOURAUD),
        "bokashi2-phong": ue.Bokashi2(shade=indigo, shading=ue.Shading.PHONG),
    }
    renderer = ue.Renderer(*TILE, coherent=False)
    mesh = ue.Mesh(*torus())

    def tile(fill: ue.Fill, noise: ue.Noise | None = None) -> np.ndarray:
        scene = ue.Scene()
        scene.add_mesh(mesh, colour=blue, fill=fill, noise=noise)
        scene.add_light((-3.0, 4.0, 3.0))
        camera = ue.Camera.fit(scene, 20, 35, renderer.aspect)
        return renderer.render_frame(scene, camera).image

    for name, fill in fills.items():
        _save(tile(fill), f"style-{name}.png")
    for strength in (0.0, 0.8):  # 0.35, the default, is style-flat
        _save(tile(ue.Flat(), ue.Noise(strength=strength)), f"style-noise-{strength:g}.png")

    small = ue.Renderer(WIDTH // 2, HEIGHT // 2, coherent=False)
    for preset in ue.Preset:
        scene = demo_scene()
        preset.apply(scene)
        small.configure(paper=preset.paper, background=preset.background)
        _save(small.render_frame(scene, demo_camera()).image, f"preset-{preset.value}.png")


def _run(args: list[str], cwd: Path) -> str:
    result = subprocess.run(args, capture_output=True, text=True, cwd=cwd, check=False)
    if result.returncode != 0:
        shown = " ".join(Path(a).name if "/" in a else a for a in args)
        raise RuntimeError(f"{shown} failed:\n{result.stdout}{result.stderr}")
    return result.stdout


def getting_started_figures() -> None:
    """The getting-started page: ``ukiyoe demo`` and the first-render snippet, as written."""
    printed = {
        "demo": _run(
            [sys.executable, "-m", "ukiyoe", "demo", "-o", "demo.png", "--size", "640x360"],
            FIGURES,
        ).strip(),
        "info": _run([sys.executable, "-m", "ukiyoe", "info"], FIGURES).strip(),
        "first_render": _run(
            [sys.executable, str(ROOT / "docs" / "snippets" / "first_render.py")], FIGURES
        ).strip(),
    }
    (FIGURES / "printed.json").write_text(json.dumps(printed, indent=1) + "\n")


def example_figures() -> None:
    """Runs the examples that need no shared model and records what they print."""
    out = FIGURES / "examples"
    out.mkdir(parents=True, exist_ok=True)
    manifest: dict[str, dict[str, object]] = {}
    for name in RUNNABLE_EXAMPLES:
        script = ROOT / "examples" / f"{name}.py"
        stdout = _run([sys.executable, str(script), str(out), "--size", f"{WIDTH}x{HEIGHT}"], ROOT)
        wrote = [
            Path(line.split(None, 1)[1]).name
            for line in stdout.splitlines()
            if line.startswith("wrote ") and line.endswith(".png")
        ]
        printed = [line for line in stdout.splitlines() if not line.startswith("wrote ")]
        manifest[name] = {"images": wrote, "printed": printed}
    (out / "manifest.json").write_text(json.dumps(manifest, indent=1) + "\n")


def generate(force: bool = False) -> bool:
    """Renders every figure unless they are up to date; returns whether it rendered."""
    force = force or os.environ.get("UKIYOE_DOCS_FIGURES") == "always"
    if not force and up_to_date():
        return False
    FIGURES.mkdir(parents=True, exist_ok=True)
    STAMP.unlink(missing_ok=True)
    getting_started_figures()
    pipeline_figures()
    style_figures()
    example_figures()
    STAMP.write_text(_digest() + "\n")
    return True


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    start = time.perf_counter()
    rendered = generate(force="--force" in args)
    took = time.perf_counter() - start
    print(f"{'rendered' if rendered else 'up to date:'} {FIGURES} ({took:.1f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
