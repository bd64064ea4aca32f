"""What every example shares: its command line, finding the shared models, saving images.

Each example takes the folder to write into (default ``examples/out``) and ``--size``.
"""

from __future__ import annotations

import argparse
from collections.abc import Sequence
from pathlib import Path

import numpy as np
from PIL import Image
from ukiyoe.bench import models_folder
from ukiyoe.cli import parse_size

DEFAULT_OUT = Path(__file__).resolve().parent / "out"


def parse(description: str, argv: Sequence[str] | None) -> tuple[Path, tuple[int, int]]:
    """``(output folder, (width, height))`` from the command line; the folder is created."""
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("out", nargs="?", type=Path, default=DEFAULT_OUT, help="output folder")
    parser.add_argument("--size", type=parse_size, default=(1280, 720), help="WIDTHxHEIGHT")
    args = parser.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    return args.out, args.size


def model(name: str) -> Path:
    """A shared test model; exits with a message when the models folder is absent."""
    folder = models_folder()
    path = folder / f"{name}.obj" if folder is not None else None
    if path is None or not path.is_file():
        raise SystemExit(f"{name}.obj not found: put the shared models in ../shared/models")
    return path


def side_by_side(images: Sequence[np.ndarray], gap: int = 8) -> np.ndarray:
    """Images of one height in a row, separated by white gaps."""
    height = images[0].shape[0]
    spacer = np.full((height, gap, 4), 255, dtype=np.uint8)
    row: list[np.ndarray] = []
    for image in images:
        row += [image, spacer]
    return np.concatenate(row[:-1], axis=1)


def save(image: np.ndarray, path: Path) -> None:
    """Writes an RGBA array as PNG and says so."""
    Image.fromarray(np.ascontiguousarray(image)).save(path)
    print(f"wrote {path}")
