"""Input checking shared by the public modules: numbers, flags, points and arrays as they
enter, with the errors the package promises (``ValueError`` for a bad value,
:class:`ukiyoe.errors.InputTypeError` for a wrong type, both naming the parameter). A leaf:
it imports nothing of the package but :mod:`ukiyoe.errors`, so every module can use it.
"""

from __future__ import annotations

import math
import numbers
from typing import Any

import numpy as np

from .errors import _g, _type_error

Vec3 = tuple[float, float, float]

_U32_MAX = 2**32 - 1

_F32_MAX = float(np.finfo(np.float32).max)
"""The largest magnitude the core's 32-bit floats hold; a number beyond it would be inf."""


def _numbers(name: str, value: Any, expected: str, shape: tuple[int, ...]) -> np.ndarray:
    """``value`` as a ``float64`` array of ``shape``: InputTypeError for text or anything
    that is not numbers, ValueError for another shape."""
    if isinstance(value, (str, bytes)):
        raise _type_error(name, expected, value)
    try:
        array = np.array(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise _type_error(name, expected, value) from None
    if array.ndim == 0:
        raise _type_error(name, expected, value)
    if array.shape != shape:
        raise ValueError(f"{name} must be {expected}, got shape {array.shape}")
    return array


def _f32_rows(name: str, rows: np.ndarray) -> None:
    """ValueError naming the first row of ``rows`` (a 2-d float array) with an entry that is
    not finite or beyond what a 32-bit float holds."""
    with np.errstate(all="ignore"):
        good = np.abs(rows) <= _F32_MAX  # False for NaN too
    if not np.all(good):
        row = int(np.argwhere(~good)[0][0])
        shown = ", ".join(_g(c) for c in rows[row].tolist())
        raise ValueError(
            f"{name} must be finite and at most {_g(_F32_MAX)} in magnitude, "
            f"but row {row} is ({shown})"
        )


def _number(name: str, value: Any) -> float:
    """A finite real number that a 32-bit float holds, as float; ranges are the core's to
    check. InputTypeError for a non-number (bools included), ValueError for NaN, inf or a
    magnitude beyond :data:`_F32_MAX`."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise _type_error(name, "a number", value)
    try:
        result = float(value)
    except OverflowError:  # an int too large for any float
        raise ValueError(
            f"{name} must be a finite number of magnitude at most {_g(_F32_MAX)}, "
            f"got an integer of about 10^{int(math.log10(abs(value)))}"
        ) from None
    if not math.isfinite(result):
        raise ValueError(f"{name} must be a finite number, got {result}")
    if abs(result) > _F32_MAX:
        raise ValueError(
            f"{name} must be a finite number of magnitude at most {_g(_F32_MAX)}, got {_g(result)}"
        )
    return result


def _count(name: str, value: Any) -> int:
    """A non-negative integer that fits in 32 bits."""
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise _type_error(name, "a non-negative integer", value)
    result = int(value)
    if result < 0:
        raise ValueError(f"{name} must be a non-negative integer, got {result}")
    if result > _U32_MAX:
        raise ValueError(f"{name} must be an integer of at most {_U32_MAX}, got {result}")
    return result


def _flag(name: str, value: Any) -> bool:
    if not isinstance(value, (bool, np.bool_)):
        raise _type_error(name, "True or False", value)
    return bool(value)


def _point(name: str, value: Any) -> Vec3:
    """Three finite numbers (a point or a direction) as floats. InputTypeError for anything
    that is not numbers, ValueError for another count or a non-finite coordinate."""
    array = _numbers(name, value, "3 numbers (x, y, z)", (3,))
    if not np.all(np.isfinite(array)) or np.any(np.abs(array) > _F32_MAX):
        shown = ", ".join(_g(c) for c in array.tolist())
        raise ValueError(
            f"{name} must be finite, at most {_g(_F32_MAX)} in magnitude, got ({shown})"
        )
    x, y, z = (float(c) for c in array)
    return (x, y, z)
