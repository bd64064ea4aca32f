"""Exceptions raised by ukiyoe.

Bad input raises the built-in ``ValueError`` (or ``FileNotFoundError`` for a missing file), so
only the GPU case needs its own class. The native module imports these classes; it defines none.
"""

from __future__ import annotations

__all__ = ["DisplayError", "NoAdapterError"]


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
