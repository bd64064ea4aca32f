"""Rendered images against references made on lavapipe (``tests/reference/*.png``).

Off lavapipe the images are rendered and checked for shape and ink, and the pixel compare is
skipped: other drivers rasterise and filter differently. Rewrite the references with
``pytest --regenerate-references`` on lavapipe after an intended change of the look. On a
mismatch the actual image and the difference go to ``tests/_diffs/`` (git-ignored).
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest
import ukiyoe as ue
from conftest import REQUIRE_GPU, SMALL, cube_camera, cube_scene
from PIL import Image
from ukiyoe import demo

REFERENCES = Path(__file__).resolve().parent / "reference"
DIFFS = Path(__file__).resolve().parent / "_diffs"

# Absolute difference in 8-bit levels over the RGB channels: (mean, 99th percentile).
# Lavapipe renders the same bytes run after run (test_renderer checks that); these bounds
# leave room for another LLVM or Mesa version rounding the rasteriser's edge coverage and
# the noise hash differently, which moves a few edge pixels by many levels but the mean by
# little.
TOLERANCES: dict[str, tuple[float, float]] = {
    "cube-bokashi1": (0.5, 24.0),
    "demo": (1.0, 40.0),
}


def _cube() -> tuple[ue.Scene, ue.Camera]:
    return cube_scene(fill=ue.Bokashi1(shade=(0.05, 0.1, 0.25))), cube_camera()


SCENES: dict[str, Callable[[], tuple[ue.Scene, ue.Camera]]] = {
    "cube-bokashi1": _cube,
    "demo": lambda: (demo.demo_scene(), demo.demo_camera()),
}


@pytest.mark.parametrize("coherent", [False, True], ids=["stateless", "coherent"])
@pytest.mark.parametrize("name", sorted(SCENES))
def test_image_matches_its_reference(
    gpu: ue.AdapterInfo, regenerate_references: bool, name: str, coherent: bool
) -> None:
    # A fresh renderer: the paper's stateless frame, and a coherent renderer's first frame
    # (which also joins strokes whose ends meet), against the same reference.
    scene, camera = SCENES[name]()
    renderer = ue.Renderer(*SMALL, coherent=coherent)
    if regenerate_references and coherent:
        pytest.skip("references are made by the stateless renderer")
    image = renderer.render_frame(scene, camera).image
    assert image.shape == (SMALL[1], SMALL[0], 4)
    assert image[..., :3].min() < 80 and image[..., :3].std() > 10  # lines and colour drawn
    if not gpu.is_software:
        pytest.skip(f"pixel compare only on lavapipe (this is {gpu.name})")
    reference = REFERENCES / f"{name}.png"
    if regenerate_references:
        REFERENCES.mkdir(exist_ok=True)
        Image.fromarray(image).save(reference)
        pytest.skip(f"wrote {reference}")
    if not reference.is_file():
        message = f"no reference {reference}; run pytest --regenerate-references on lavapipe"
        if REQUIRE_GPU:
            pytest.fail(message)
        pytest.skip(message)
    expected = np.asarray(Image.open(reference).convert("RGBA"))
    assert expected.shape == image.shape
    diff = np.abs(image[..., :3].astype(np.int16) - expected[..., :3].astype(np.int16))
    mean, p99 = float(diff.mean()), float(np.percentile(diff, 99))
    mean_max, p99_max = TOLERANCES[name]
    stem = f"{name}-{'coherent' if coherent else 'stateless'}"
    actual_path, diff_path = DIFFS / f"{stem}-actual.png", DIFFS / f"{stem}-difference.png"
    if mean <= mean_max and p99 <= p99_max:
        actual_path.unlink(missing_ok=True)
        diff_path.unlink(missing_ok=True)
        return
    DIFFS.mkdir(exist_ok=True)
    Image.fromarray(image).save(actual_path)
    Image.fromarray(np.clip(diff * 4, 0, 255).astype(np.uint8)).save(diff_path)
    pytest.fail(
        f"{name}: mean {mean:.2f} (max {mean_max}), p99 {p99:.1f} (max {p99_max}) levels; "
        f"see {actual_path} and {diff_path}"
    )
