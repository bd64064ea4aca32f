"""Exceptions raised by ukiyoe.

A bad value raises the built-in ``ValueError`` (or ``FileNotFoundError`` for a missing file);
an argument of the wrong type raises :class:`InputTypeError`, a ``TypeError`` that is also a
``ValueError``. Each message names the parameter as the caller called it, what was expected
and what was given. The GPU and the display have classes of their own. The native module
imports these classes; it defines none.
"""

from __future__ import annotations

from typing import Any

__all__ = ["DisplayError", "InputTypeError", "NoAdapterError"]

_MAX_SHOWN = 60
"""Longest repr of a given value that a message quotes in full."""


class InputTypeError(TypeError, ValueError):
    """An argument of the wrong type, e.g. a string where a point or a number belongs.

    It is a ``TypeError``, and also a ``ValueError`` so that code catching ``ValueError`` for
    all bad input keeps working. The message names the parameter, the expected type and the
    type and value given.
    """


class NoAdapterError(RuntimeError):
    """No GPU adapter could be opened.

    The message names the adapters tried and the fix: install Mesa's software Vulkan driver
    (``apt-get install mesa-vulkan-drivers libvulkan1``) or set ``UKIYOE_ADAPTER`` to the name
    of an available adapter.
    """


class DisplayError(RuntimeError):
    """No window could be opened for the viewer (no ``DISPLAY``, or the X server refused).

    The message says what was tried and how to get a display (e.g. run under ``xvfb-run``).
    """


def _shown(value: Any) -> str:
    """``value`` for a message: its type and a short repr (numpy arrays by shape and dtype)."""
    shape = getattr(value, "shape", None)
    dtype = getattr(value, "dtype", None)
    if shape is not None and dtype is not None and getattr(value, "ndim", 0) > 0:
        return f"{type(value).__name__} of shape {tuple(shape)} and dtype {dtype}"
    # numpy scalars as the plain Python value, not "np.float64(1.5)"
    text = " ".join(repr(value.item() if getattr(value, "ndim", None) == 0 else value).split())
    if len(text) > _MAX_SHOWN:
        text = text[: _MAX_SHOWN - 4] + " ..."
    return f"{type(value).__name__} {text}"


def _type_error(name: str, expected: str, value: Any) -> InputTypeError:
    """``InputTypeError("{name} must be {expected}, got {type} {value}")``, to raise."""
    return InputTypeError(f"{name} must be {expected}, got {_shown(value)}")


def _g(value: float) -> str:
    """A number for a message: an integer as it is, else short (``:g``), never a 40-digit
    expansion."""
    return str(value) if isinstance(value, int) else f"{float(value):g}"
