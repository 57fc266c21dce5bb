"""Numbers as short text for the step explanations."""

from __future__ import annotations

import math
from collections.abc import Iterable


def number(value: float) -> str:
    """Format a number with four significant digits, without a negative zero."""
    text = f"{value + 0.0:.4g}"
    return "0" if text == "-0" else text


def vector(values: Iterable[float]) -> str:
    """Format a vector as ``(x, y, z)``, showing rounding residue as 0.

    A component below 1e-12 of the largest is what rounding left of a zero,
    such as the 1e-17 left in c2 after the X rotation.
    """
    components = [float(v) for v in values]
    scale = max((abs(v) for v in components), default=0.0)
    return "(" + ", ".join(number(0.0 if abs(v) < 1e-12 * scale else v) for v in components) + ")"


def degrees(radians: float) -> str:
    """Format an angle in radians as degrees, such as ``45°``."""
    return number(math.degrees(radians)) + "°"
