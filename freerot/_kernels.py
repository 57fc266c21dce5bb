"""The numba kernels behind :mod:`freerot._fast`; importing this module needs numba.

Each kernel returns -1 when all went well, or the index of the first row it
refused (the parallel ones: 0 when any row was refused).

Every kernel and the row function they share are globals of this module,
not locals of a function: numba caches a kernel on disk only if what it
calls is a global, so that a second process start loads them instead of
compiling them again (``NUMBA_DEBUG_CACHE=1`` shows the cache hits).
"""

from __future__ import annotations

import math
from typing import Any

import numba

version: str = numba.__version__

_HALF_PI = math.pi / 2

# error_model="numpy": a division by zero gives inf or NaN as in numpy, with no
# check and no exception inside the loop.
_jit = numba.njit(cache=True, nogil=True, error_model="numpy")
_jit_parallel = numba.njit(cache=True, nogil=True, error_model="numpy", parallel=True)


@_jit
def rotate_rows(points: Any, rotation: Any, offset: Any, limit: float, out: Any) -> int:
    """Write points · rotationᵀ + offset into out row by row, stopping at a point beyond ±limit."""
    r00, r01, r02 = rotation[0, 0], rotation[0, 1], rotation[0, 2]
    r10, r11, r12 = rotation[1, 0], rotation[1, 1], rotation[1, 2]
    r20, r21, r22 = rotation[2, 0], rotation[2, 1], rotation[2, 2]
    t0, t1, t2 = offset[0], offset[1], offset[2]
    for i in range(points.shape[0]):
        x, y, z = points[i, 0], points[i, 1], points[i, 2]
        # A NaN fails every comparison, so this refuses NaN, inf and huge values at once.
        if not (abs(x) <= limit and abs(y) <= limit and abs(z) <= limit):
            return i
        out[i, 0] = r00 * x + r01 * y + r02 * z + t0
        out[i, 1] = r10 * x + r11 * y + r12 * z + t1
        out[i, 2] = r20 * x + r21 * y + r22 * z + t2
    return -1


@_jit_parallel
def rotate_rows_parallel(points: Any, rotation: Any, offset: Any, limit: float, out: Any) -> int:
    """:func:`rotate_rows` on all cores; it writes every row, and returns 0 if any was refused."""
    r00, r01, r02 = rotation[0, 0], rotation[0, 1], rotation[0, 2]
    r10, r11, r12 = rotation[1, 0], rotation[1, 1], rotation[1, 2]
    r20, r21, r22 = rotation[2, 0], rotation[2, 1], rotation[2, 2]
    t0, t1, t2 = offset[0], offset[1], offset[2]
    bad = 0
    for i in numba.prange(points.shape[0]):
        x, y, z = points[i, 0], points[i, 1], points[i, 2]
        # Counted without a branch, so that the loop stays a straight run of
        # loads and stores that keeps up with the memory.
        bad += not ((abs(x) <= limit) & (abs(y) <= limit) & (abs(z) <= limit))
        out[i, 0] = r00 * x + r01 * y + r02 * z + t0
        out[i, 1] = r10 * x + r11 * y + r12 * z + t1
        out[i, 2] = r20 * x + r21 * y + r22 * z + t2
    return 0 if bad else -1


@_jit
def first_bad_row(points: Any, limit: float) -> int:
    """The first row with a value beyond ±limit (or NaN), or -1."""
    for i in range(points.shape[0]):
        if not (
            abs(points[i, 0]) <= limit and abs(points[i, 1]) <= limit and abs(points[i, 2]) <= limit
        ):
            return i
    return -1


@_jit
def _matrix_row(directions: Any, thetas: Any, out: Any, i: int) -> bool:
    """Formula (3) for row i into out[i]; False, writing nothing, for a row it refuses."""
    x, y, z = directions[i, 0], directions[i, 1], directions[i, 2]
    # max() drops a NaN that is not its first argument, so each
    # component is compared itself: a NaN fails every comparison.
    if not (abs(x) < math.inf and abs(y) < math.inf and abs(z) < math.inf):
        return False
    squares = x * x + y * y + z * z
    if not 1e-290 < squares < 1e290:
        # Tiny or huge: scale by the largest component first, so that
        # the squares neither underflow nor overflow.
        largest = max(abs(x), abs(y), abs(z))
        if largest == 0.0:
            return False
        x, y, z = x / largest, y / largest, z / largest
        squares = x * x + y * y + z * z
    length = math.sqrt(squares)
    c1, c2, c3 = x / length, y / length, z / length
    theta = thetas[i]
    magnitude = abs(theta)
    if not magnitude <= math.pi:  # not finite, or not reduced yet
        return False
    if magnitude == _HALF_PI:
        c, s = 0.0, math.copysign(1.0, theta)
    elif magnitude == math.pi:
        c, s = -1.0, 0.0
    else:
        c, s = math.cos(theta), math.sin(theta)
    k = 1.0 - c
    kc1, kc2 = k * c1, k * c2
    kc12, kc13, kc23 = kc1 * c2, kc1 * c3, kc2 * c3
    sc1, sc2, sc3 = s * c1, s * c2, s * c3
    out[i, 0, 0] = kc1 * c1 + c
    out[i, 0, 1] = kc12 - sc3
    out[i, 0, 2] = kc13 + sc2
    out[i, 1, 0] = kc12 + sc3
    out[i, 1, 1] = kc2 * c2 + c
    out[i, 1, 2] = kc23 - sc1
    out[i, 2, 0] = kc13 - sc2
    out[i, 2, 1] = kc23 + sc1
    out[i, 2, 2] = k * c3 * c3 + c
    return True


@_jit
def batch_matrices(directions: Any, thetas: Any, out: Any) -> int:
    """Formula (3) for each row into out, shape (n, 3, 3), stopping at a row it refuses."""
    for i in range(directions.shape[0]):
        if not _matrix_row(directions, thetas, out, i):
            return i
    return -1


@_jit_parallel
def batch_matrices_parallel(directions: Any, thetas: Any, out: Any) -> int:
    """:func:`batch_matrices` on all cores; returns 0 if any row was refused."""
    bad = 0
    for i in numba.prange(directions.shape[0]):
        bad += not _matrix_row(directions, thetas, out, i)
    return 0 if bad else -1
