"""Numbers as the panels show them: :mod:`app.core.formatting` with a true minus sign.

The one number formatter is :func:`app.core.formatting.number`; these are its
spellings for the screen, and how an exact entry folds to fit a narrow dock.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from app.core import formatting
from app.core.formatting import EPS as EPS


def number(value: float, decimals: int = 4, *, significant: int | None = None) -> str:
    """A number as the panels show it: :func:`app.core.formatting.number` with a true minus."""
    return formatting.number(value, decimals, minus=formatting.TRUE_MINUS, significant=significant)


def vector(values: NDArray[np.float64] | tuple[float, ...], decimals: int = 4) -> str:
    """A vector as the panels show it, ``(x, y, z)``."""
    return formatting.vector(values, decimals, minus=formatting.TRUE_MINUS)


def in_eps(value: float) -> str:
    """A small error in units of machine epsilon, such as ``2.2e−16 (1.0 ε)``."""
    return formatting.in_eps(value, minus=formatting.TRUE_MINUS)


def is_decimal(text: str) -> bool:
    """Whether an entry is a decimal number (``−0.5000``) rather than an exact one (``−1/2``)."""
    return text.replace("−", "-").lstrip("-").replace(".", "", 1).isdigit()


def folded_entry(text: str, fold: int) -> str:
    """An exact entry spelt for a narrower matrix: ``fold`` 0 as given, 1 tight, 2 on two lines.

    Tight drops the spaces around a sum's signs, ``(1+√3)/3``; two lines put a
    fraction's denominator under its numerator, ``(1+√3)`` over ``/3``. Numbers
    and short entries keep their one line whatever the fold.
    """
    if fold <= 0 or is_decimal(text):
        return text
    tight = text.replace(" + ", "+").replace(" − ", "−")
    if fold == 1 or ")/" not in tight:
        return tight
    cut = tight.rindex(")/") + 1
    return f"{tight[:cut]}\n{tight[cut:]}"
