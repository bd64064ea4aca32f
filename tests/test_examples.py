"""Every example runs, writes the PNGs it promises, and has a docstring and a main()."""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import ukiyoe as ue
from conftest import MODELS
from PIL import Image

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"

# example: (shared models it needs, PNGs it writes)
EXPECTED = {
    "magnolia_strokes": (["magnolia"], ["magnolia.png", "magnolia-reference.png"]),
    "colour_styles": ([], ["colour-styles.png", "colour-bokashi2.png"]),
    "link_depth": (["teapot"], ["link-depth-1.png", "link-depth-3.png", "link-depth.png"]),
    "max_misses": (["teapot"], ["max-misses-2.png", "max-misses-30.png", "max-misses.png"]),
    "reference_scale": ([], ["reference-scale-0.5.png", "reference-scale-2.png"]),
    "oblique_street": (
        [],
        ["street-oblique.png", "street-perspective.png", "oblique-street.png"],
    ),
    "line_weights": (
        ["trumpet"],
        ["line-weights.png", "hidden-lines.png", "line-weights-and-hidden.png"],
    ),
}


def test_every_example_is_listed_and_documented() -> None:
    found = {p.stem for p in EXAMPLES.glob("*.py") if not p.stem.startswith("_")}
    assert found == set(EXPECTED)
    for name in found:
        tree = ast.parse((EXAMPLES / f"{name}.py").read_text())
        assert ast.get_docstring(tree), f"{name} has no docstring"
        assert any(isinstance(n, ast.FunctionDef) and n.name == "main" for n in tree.body)


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_example_runs(gpu: ue.AdapterInfo, tmp_path: Path, name: str) -> None:
    models, outputs = EXPECTED[name]
    for model in models:
        if not (MODELS / f"{model}.obj").is_file():
            pytest.skip(f"{model}.obj not found in {MODELS}")
    result = subprocess.run(
        [sys.executable, str(EXAMPLES / f"{name}.py"), str(tmp_path), "--size", "320x180"],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert result.returncode == 0, result.stderr
    for output in outputs:
        image = np.asarray(Image.open(tmp_path / output))
        assert image.ndim == 3 and image[..., :3].std() > 5, output
