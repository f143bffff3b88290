"""Whether a window can be opened, asked in one place.

Without a display (no ``DISPLAY`` or ``WAYLAND_DISPLAY``) every figure is rendered offscreen, and
VTK goes straight to EGL instead of failing on X first; ``bsviz show`` and a live ``bsviz walk``
need a display.
"""

from __future__ import annotations

import os

__all__ = ["display_name", "has_display", "offscreen_without_display"]


def display_name() -> str | None:
    """The X or Wayland display that is set, or None."""
    return os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY") or None


def has_display() -> bool:
    """True when a window can be opened (an X or Wayland display is set)."""
    return display_name() is not None


def offscreen_without_display() -> None:
    """Without a display, make VTK open EGL windows (call before VTK is imported)."""
    if not has_display():
        os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")
