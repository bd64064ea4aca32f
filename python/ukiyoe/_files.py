"""Output files for the command line: atomic writes and frame-by-frame animation writers.

:func:`atomic_outputs` gives a temporary file beside each destination and moves them all into
place only when everything has been written, so a failure (or Ctrl-C) leaves no partial file.
:func:`open_frame_writer` streams frames to a GIF or MP4 one at a time, so memory stays the
same whatever the frame count.
"""

from __future__ import annotations

import importlib.util
import io
import math
import os
import stat
import struct
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any, Protocol

import numpy as np

__all__ = [
    "ANIMATION_SUFFIXES",
    "GIF_FPS",
    "MP4_PACKAGE",
    "FrameWriter",
    "GifWriter",
    "MissingPackageError",
    "atomic_outputs",
    "open_frame_writer",
    "video_backend",
]

ANIMATION_SUFFIXES = (".gif", ".mp4")
"""The file types :func:`open_frame_writer` writes."""

GIF_FPS = (0.01, 100.0)
"""The frame rates a GIF can keep: its frame delays are whole hundredths of a second, at
most 65535 of them."""

MP4_PACKAGE = "imageio-ffmpeg"
"""The package that writes MP4 (PyAV, ``av``, also works when installed)."""


class MissingPackageError(RuntimeError):
    """An optional package needed for the asked output is not installed."""


@contextmanager
def atomic_outputs(*destinations: Path) -> Iterator[tuple[Path, ...]]:
    """Yields one temporary path per destination, in the destination's folder and with its
    suffix (so writers that go by the suffix still work).

    When the block finishes, every temporary is renamed onto its destination (``os.replace``:
    each rename is atomic, and they run one after another only once all are written). When
    the block raises anything, KeyboardInterrupt included, the temporaries are removed and
    the destinations are left as they were. The files are created here, before the block, so
    an unwritable folder fails before any work is done.
    """
    temporaries: list[Path] = []
    try:
        for destination in destinations:
            folder = destination.parent
            fd, name = tempfile.mkstemp(
                dir=folder,
                prefix=f".{destination.stem[:40]}-",
                suffix=f".partial{destination.suffix}",
            )
            os.close(fd)
            temporaries.append(Path(name))
        yield tuple(temporaries)
        for temporary, destination in zip(temporaries, destinations):
            os.chmod(temporary, _final_mode(destination))
        for temporary, destination in zip(temporaries, destinations):
            os.replace(temporary, destination)
    except BaseException:
        for temporary in temporaries:
            try:
                temporary.unlink()
            except OSError:
                pass  # already moved into place, or never created
        raise


def _final_mode(destination: Path) -> int:
    """The permissions the output gets: those of the file it replaces, else 0o666 less the
    umask (what ``open()`` would give; ``mkstemp`` makes its files private)."""
    try:
        return stat.S_IMODE(os.stat(destination).st_mode)
    except OSError:
        mask = os.umask(0o022)
        os.umask(mask)
        return 0o666 & ~mask


class FrameWriter(Protocol):
    """Takes the frames of an animation one at a time."""

    def write(self, image: np.ndarray) -> None:
        """Appends one ``(height, width, 3 or 4)`` uint8 frame (alpha is dropped)."""

    def close(self) -> None:
        """Finishes the file."""


def video_backend() -> str | None:
    """``"imageio-ffmpeg"`` or ``"av"``, whichever MP4 writer is installed first, else None."""
    if importlib.util.find_spec("imageio_ffmpeg") is not None:
        return "imageio-ffmpeg"
    if importlib.util.find_spec("av") is not None:
        return "av"
    return None


def open_frame_writer(path: Path, width: int, height: int, fps: float) -> FrameWriter:
    """A writer for ``path`` in the format its suffix names (``.gif`` or ``.mp4``).

    ValueError for another suffix; :class:`MissingPackageError` for MP4 without a video
    package, naming the one to install.
    """
    suffix = path.suffix.lower()
    if suffix == ".gif":
        return GifWriter(path, width, height, fps)
    if suffix == ".mp4":
        backend = video_backend()
        if backend == "imageio-ffmpeg":
            return _FfmpegWriter(path, width, height, fps)
        if backend == "av":
            return _PyAvWriter(path, width, height, fps)
        raise MissingPackageError(
            f"writing MP4 needs the {MP4_PACKAGE} package, which is not installed: "
            f"`pip install 'ukiyoe[mp4]'` (or write a .gif)"
        )
    raise ValueError(
        f"cannot write an animation as {suffix or 'no suffix'!r}; expected "
        f"{' or '.join(ANIMATION_SUFFIXES)}"
    )


def _rgb(image: np.ndarray, width: int, height: int) -> np.ndarray:
    array = np.asarray(image)
    if array.dtype != np.uint8 or array.ndim != 3 or array.shape[2] not in (3, 4):
        raise ValueError(
            f"a frame must be a (height, width, 3 or 4) uint8 array, got {array.dtype} "
            f"{array.shape}"
        )
    if array.shape[:2] != (height, width):
        raise ValueError(
            f"every frame must be {width}x{height}, got {array.shape[1]}x{array.shape[0]}"
        )
    return np.ascontiguousarray(array[..., :3])


class GifWriter:
    """An animated GIF written one frame at a time, looping forever.

    Pillow quantises each frame on its own; its palette becomes the frame's local colour
    table and its LZW data is appended to the file at once, so only one frame is ever held.
    (Pillow's and imageio's own GIF writers keep every frame until the file is closed.)
    Frame delays are hundredths of a second, spread so that their sum keeps to ``fps``.
    """

    def __init__(self, path: Path, width: int, height: int, fps: float) -> None:
        low, high = GIF_FPS
        if not (math.isfinite(fps) and low <= fps <= high):
            raise ValueError(f"GIF fps must be from {low:g} to {high:g}, got {fps}")
        self._size = (width, height)
        self._fps = fps
        self._count = 0
        self._file: io.BufferedWriter | None = open(path, "wb")
        # Header, logical screen (no global colour table), then the loop-forever extension.
        self._file.write(b"GIF89a" + struct.pack("<HHBBB", width, height, 0, 0, 0))
        self._file.write(b"\x21\xff\x0bNETSCAPE2.0\x03\x01\x00\x00\x00")

    @property
    def frames(self) -> int:
        """How many frames have been written."""
        return self._count

    def write(self, image: np.ndarray) -> None:
        """Appends one frame (alpha is dropped)."""
        from PIL import Image

        if self._file is None:
            raise ValueError("the GIF is closed")
        rgb = _rgb(image, *self._size)
        encoded = io.BytesIO()
        Image.fromarray(rgb).save(encoded, format="GIF")
        table, table_bits, interlace, lzw = _first_image(encoded.getvalue())
        n = self._count
        delay = round(100 * (n + 1) / self._fps) - round(100 * n / self._fps)
        delay = min(max(delay, 1), 65535)
        width, height = self._size
        # Graphic control: disposal 1 (keep), the delay, no transparency.
        self._file.write(b"\x21\xf9\x04" + struct.pack("<BHBB", 0x04, delay, 0, 0))
        packed = 0x80 | interlace | table_bits  # a local colour table follows
        self._file.write(b"\x2c" + struct.pack("<HHHHB", 0, 0, width, height, packed))
        self._file.write(table)
        self._file.write(lzw)
        self._file.flush()  # the frame is on disk; nothing of it stays here
        self._count += 1

    def close(self) -> None:
        """Writes the trailer and closes the file (again: nothing)."""
        if self._file is not None:
            file, self._file = self._file, None
            with file:
                file.write(b"\x3b")


def _first_image(data: bytes) -> tuple[bytes, int, int, bytes]:
    """The colour table, its size bits, the interlace flag and the LZW data (minimum code
    size and sub-blocks, terminator included) of the first image of a GIF file."""
    if data[:6] not in (b"GIF87a", b"GIF89a") or len(data) < 13:
        raise ValueError("Pillow wrote no GIF")
    screen = data[10]
    pos = 13
    table, bits = b"", 0
    if screen & 0x80:
        bits = screen & 0x07
        size = 3 << (bits + 1)
        table, pos = data[pos : pos + size], pos + size
    while pos < len(data):
        block = data[pos]
        if block == 0x21:  # an extension: label, then sub-blocks
            pos = _skip_sub_blocks(data, pos + 2)
        elif block == 0x2C:
            image = data[pos + 9]
            pos += 10
            if image & 0x80:
                bits = image & 0x07
                size = 3 << (bits + 1)
                table, pos = data[pos : pos + size], pos + size
            if not table:
                raise ValueError("Pillow wrote a GIF frame without a colour table")
            start = pos
            pos = _skip_sub_blocks(data, pos + 1)
            return table, bits, image & 0x40, data[start:pos]
        else:
            break
    raise ValueError("Pillow wrote a GIF without an image")


def _skip_sub_blocks(data: bytes, pos: int) -> int:
    """The position after the sub-blocks starting at ``pos`` (and their terminator)."""
    while pos < len(data):
        size = data[pos]
        pos += 1 + size
        if size == 0:
            return pos
    raise ValueError("Pillow wrote a truncated GIF")


class _FfmpegWriter:
    """MP4 (H.264) through imageio-ffmpeg's frame generator: one frame at a time."""

    def __init__(self, path: Path, width: int, height: int, fps: float) -> None:
        import imageio_ffmpeg  # type: ignore[import-not-found,unused-ignore]

        self._size = (width, height)
        self._writer: Any = imageio_ffmpeg.write_frames(
            os.fspath(path),
            (width, height),
            pix_fmt_in="rgb24",
            fps=fps,
            macro_block_size=1,
            ffmpeg_log_level="error",
        )
        self._writer.send(None)

    def write(self, image: np.ndarray) -> None:
        self._writer.send(_rgb(image, *self._size))

    def close(self) -> None:
        self._writer.close()


class _PyAvWriter:
    """MP4 (H.264) through imageio's PyAV plugin: one frame at a time."""

    def __init__(self, path: Path, width: int, height: int, fps: float) -> None:
        import imageio.v3 as iio

        self._size = (width, height)
        self._file: Any = iio.imopen(path, "w", plugin="pyav")
        try:
            self._file.init_video_stream("libx264", fps=fps)
        except BaseException:
            self._file.close()
            raise

    def write(self, image: np.ndarray) -> None:
        self._file.write_frame(_rgb(image, *self._size))

    def close(self) -> None:
        self._file.close()
