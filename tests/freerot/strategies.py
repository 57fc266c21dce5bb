"""Hypothesis strategies shared by the library's property tests."""

import numpy as np
from hypothesis import strategies as st

import freerot as fr

EPS = float(np.finfo(np.float64).eps)

unit_floats = st.floats(-1.0, 1.0, allow_nan=False)
magnitudes = st.sampled_from([1e-300, 1e-200, 1e-100, 1e-8, 1.0, 1e8, 1e100, 1e200, 1e300])
angles = st.floats(-2 * np.pi, 2 * np.pi, allow_nan=False)
coordinates = st.floats(-100.0, 100.0, allow_nan=False)


@st.composite
def directions(draw):
    """Nonzero directions of every magnitude, including near the world axes."""
    kind = draw(st.sampled_from(["random", "near_axis", "axis"]))
    if kind == "axis":
        vector = np.zeros(3)
        vector[draw(st.integers(0, 2))] = draw(st.sampled_from([-1.0, 1.0]))
    elif kind == "near_axis":
        vector = np.zeros(3)
        vector[draw(st.integers(0, 2))] = draw(st.sampled_from([-1.0, 1.0]))
        vector += np.array([draw(st.floats(-1e-12, 1e-12)) for _ in range(3)])
    else:
        vector = np.array([draw(unit_floats) for _ in range(3)])
        # Keep the largest component near 1, so that scaling to 1e-300 cannot
        # underflow the whole vector to zero.
        if np.abs(vector).max() < 0.1:
            vector[draw(st.integers(0, 2))] = draw(st.sampled_from([-1.0, 1.0]))
    return vector * draw(magnitudes)


@st.composite
def points(draw):
    return np.array([draw(coordinates) for _ in range(3)])


@st.composite
def axes(draw):
    return fr.Axis(draw(points()), draw(directions()))
