"""§6 of the paper: the closed form (3), which depends only on c and θ."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from freerot import _fast
from freerot._axis import Axis
from freerot._validation import (
    FloatArray,
    as_real_array,
    check_angle,
    check_angles,
    check_directions,
    cos_sin,
    cos_sin_array,
    describe,
    reduce_radians,
    unit_components,
)

_pi = math.pi
_cos = math.cos
_sin = math.sin
_array = np.array
_sqrt = math.sqrt

# Angles whose cosine and sine are taken exactly, as in cos_sin.
_EXACT_TURNS = {
    math.pi / 2: (0.0, 1.0),
    -math.pi / 2: (0.0, -1.0),
    math.pi: (-1.0, 0.0),
    -math.pi: (-1.0, 0.0),
}

# Within these bounds x² + y² + z² neither overflows nor loses digits to
# underflow, so the direction's length needs no scaling first.
_SMALLEST_SQUARES = 1e-290
_LARGEST_SQUARES = 1e290


def matrix_from_axis_angle(direction: Any, angle: Any, *, degrees: bool = False) -> FloatArray:
    r"""Rotation matrix about a direction through the origin: formula (3), corrected.

    With the unit direction c = (c1, c2, c3), C = cos θ and S = sin θ:

    .. math::

        R = \begin{pmatrix}
        (1-C)c_1^2 + C & (1-C)c_1c_2 - S c_3 & (1-C)c_1c_3 + S c_2 \\
        (1-C)c_1c_2 + S c_3 & (1-C)c_2^2 + C & (1-C)c_2c_3 - S c_1 \\
        (1-C)c_1c_3 - S c_2 & (1-C)c_2c_3 + S c_1 & (1-C)c_3^2 + C
        \end{pmatrix}

    which is R = (1 − C)ccᵀ + C·I + S·[c]ₓ. The floats nearest ±π/2 and ±π
    give exact quarter and half turns. The paper prints r23 and r32 with
    ``+ c3`` where ``· c3`` belongs; see :func:`paper_formula_as_printed`.

    Parameters
    ----------
    direction : array-like, shape (3,) or (N, 3)
        c, nonzero; scaled to unit length.
    angle : float or array-like, shape (N,)
        θ, positive by the right-hand rule about c; one per direction.
    degrees : bool, default False

    Returns
    -------
    R : ndarray, shape (3, 3) or (N, 3, 3)
    """
    kind = type(direction)
    x = y = z = None
    if kind is tuple or kind is list:
        if len(direction) == 3:
            x, y, z = direction
    elif kind is np.ndarray and direction.shape == (3,) and direction.dtype == np.float64:
        # Not other dtypes: an object array's tolist() could hand back floats.
        x, y, z = direction.tolist()
    if type(x) is float and type(y) is float and type(z) is float and type(angle) is float:
        # The fast path, for one direction of three floats: plain float
        # arithmetic, since each numpy call costs more than the whole formula.
        squares = x * x + y * y + z * z
        if _SMALLEST_SQUARES < squares < _LARGEST_SQUARES and angle - angle == 0.0 and not degrees:
            length = _sqrt(squares)
            c1 = x / length
            c2 = y / length
            c3 = z / length
            theta = angle if -_pi <= angle <= _pi else reduce_radians(angle)
            if theta in _EXACT_TURNS:
                c, s = _EXACT_TURNS[theta]
            else:
                c = _cos(theta)
                s = _sin(theta)
            matrix = _array(_entries(c1, c2, c3, c, s))
            matrix.shape = (3, 3)
            return matrix
    if _is_batch(direction):
        return _batch(direction, angle, degrees)
    # Any other single direction: check it, scale it safely, and come back
    # through the fast path with three unit floats and a reduced angle.
    unit = unit_components(direction)
    return matrix_from_axis_angle(unit, check_angle(angle, degrees=degrees))


def _is_batch(direction: Any) -> bool:
    kind = type(direction)
    if kind is np.ndarray:
        return bool(direction.ndim == 2)
    if kind is tuple or kind is list:
        return bool(direction) and isinstance(direction[0], (list, tuple, np.ndarray))
    return False


def _entries(
    c1: float, c2: float, c3: float, c: float, s: float
) -> tuple[float, float, float, float, float, float, float, float, float]:
    """The nine entries of formula (3), row by row, for a unit c and C = cos θ, S = sin θ."""
    k = 1.0 - c
    kc1 = k * c1
    kc2 = k * c2
    kc12 = kc1 * c2
    kc13 = kc1 * c3
    kc23 = kc2 * c3
    sc1 = s * c1
    sc2 = s * c2
    sc3 = s * c3
    return (
        kc1 * c1 + c, kc12 - sc3, kc13 + sc2,
        kc12 + sc3, kc2 * c2 + c, kc23 - sc1,
        kc13 - sc2, kc23 + sc1, k * c3 * c3 + c,
    )  # fmt: skip


#: Up to this many rows, without the compiled kernels, a loop over the rows in
#: floats is faster than numpy's fixed cost of some forty ufunc calls: about
#: 15 µs a call, where the loop takes about 0.6 µs a row.
_FEW = 24


def _float64(value: Any, name: str) -> FloatArray:
    """``value`` itself when it is a float64 array already, else :func:`as_real_array`."""
    if type(value) is np.ndarray and value.dtype == np.float64:
        return value
    return as_real_array(value, name)


def _batch(direction: Any, angle: Any, degrees: bool) -> FloatArray:
    directions = _float64(direction, "direction")
    if directions.ndim != 2 or directions.shape[1] != 3:
        check_directions(directions)  # raises, naming the shape
    count = directions.shape[0]
    if degrees:
        thetas = check_angles(angle, count, degrees=True)
    else:
        thetas = _float64(angle, "angle")
        if thetas.shape != (count,):
            check_angles(angle, count)  # raises, naming the shape
    kernels = _fast.kernels()
    if kernels is not None:
        # The kernel checks each row as it goes and stops at the first it does
        # not take (a bad direction, an angle not finite or beyond ±π); then
        # the careful checks raise or reduce the angles, and it runs again.
        directions = np.ascontiguousarray(directions)
        out = np.empty((count, 3, 3))
        first = (
            kernels.batch_matrices_parallel
            if count >= _fast.PARALLEL_THRESHOLD
            else kernels.batch_matrices
        )
        if first(directions, np.ascontiguousarray(thetas), out) >= 0:
            thetas = check_angles(thetas, count)
            if kernels.batch_matrices(directions, thetas, out) >= 0:
                check_directions(directions)  # raises, naming the row
        return out
    if count <= _FEW:
        few = _few_matrices(directions, thetas)
        if few is not None:
            return few
    # Finite and already reduced is the usual case: one reduction (NaN fails
    # the comparison), and no second conversion of a float64 array.
    if not _largest(np.abs(thetas)) <= _pi:
        thetas = check_angles(thetas, count)
    out = np.empty((count, 9))
    if count <= _BLOCK:
        _block_matrices(directions, thetas, out, 0)
    else:
        for start in range(0, count, _BLOCK):
            stop = min(start + _BLOCK, count)
            _block_matrices(directions[start:stop], thetas[start:stop], out[start:stop], start)
    return out.reshape(count, 3, 3)


def _few_matrices(directions: FloatArray, thetas: FloatArray) -> FloatArray | None:
    """Formula (3) row by row in floats, or None if a row needs the careful path.

    The entries are those of :func:`_entries`, written out here: a call per row
    would cost a tenth of the loop's time.
    """
    entries: list[float] = []
    extend = entries.extend
    for (x, y, z), theta in zip(directions.tolist(), thetas.tolist(), strict=True):
        squares = x * x + y * y + z * z
        # Comparisons fail for NaN, so this also sends NaN and inf to the checks.
        if not (_SMALLEST_SQUARES < squares < _LARGEST_SQUARES and -_pi <= theta <= _pi):
            return None
        length = _sqrt(squares)
        c1 = x / length
        c2 = y / length
        c3 = z / length
        if theta in _EXACT_TURNS:
            c, s = _EXACT_TURNS[theta]
        else:
            c = _cos(theta)
            s = _sin(theta)
        k = 1.0 - c
        kc1 = k * c1
        kc2 = k * c2
        kc12 = kc1 * c2
        kc13 = kc1 * c3
        kc23 = kc2 * c3
        sc1 = s * c1
        sc2 = s * c2
        sc3 = s * c3
        extend((
            kc1 * c1 + c, kc12 - sc3, kc13 + sc2,
            kc12 + sc3, kc2 * c2 + c, kc23 - sc1,
            kc13 - sc2, kc23 + sc1, k * c3 * c3 + c,
        ))  # fmt: skip
    matrices = _array(entries)
    matrices.shape = (len(thetas), 3, 3)
    return matrices


# Rows per block: a block's working arrays fit in a core's L2 cache, so each
# of the ufunc passes reads cache, not memory. Not a power of two: rows of
# the (3, n) columns that far apart would share L1 cache sets.
_BLOCK = 5000

_multiply = np.multiply
_add = np.add
_subtract = np.subtract
_divide = np.divide
_smallest = np.minimum.reduce
_largest = np.maximum.reduce
#: Components below this give x² + y² + z² below _LARGEST_SQUARES.
_LARGEST_COMPONENT = 5e144


def _block_matrices(directions: FloatArray, thetas: FloatArray, out: FloatArray, row: int) -> None:
    """Formula (3) for one block of rows, into ``out`` of shape (n, 9).

    Each entry is computed as in :func:`_entries`, with the same operations
    in the same order, one contiguous row of n values per ufunc call, and
    written straight into its strided column of ``out``: no (n, 3, 3)
    temporaries and no transposing copy at the end. The output arrays are
    passed by position, which numpy parses faster than ``out=``.
    """
    columns = np.ascontiguousarray(directions.T)
    c1, c2, c3 = columns
    work = np.empty((5, len(thetas)))
    a, b, k, p, q = work
    # Below 5e144 no square overflows (which numpy would warn about); a NaN
    # fails every comparison, so it goes to the careful path too.
    np.abs(columns, work[2:])
    fits = _largest(work[2:], None) < _LARGEST_COMPONENT
    if fits:
        _multiply(c1, c1, a)
        _multiply(c2, c2, b)
        _add(a, b, a)
        _multiply(c3, c3, b)
        _add(a, b, a)
        fits = _smallest(a) > _SMALLEST_SQUARES
    if fits:
        np.sqrt(a, a)
        _divide(c1, a, c1)
        _divide(c2, a, c2)
        _divide(c3, a, c3)
    else:  # tiny, huge, zero or not finite: the careful path, which names a bad row
        try:
            columns = np.ascontiguousarray(check_directions(directions).T)
        except ValueError as error:
            raise ValueError(_shift_row(str(error), row)) from None
        c1, c2, c3 = columns
    cos = np.cos(thetas)
    sin = np.sin(thetas)
    # Only the exact quarter and half turns (and 0) have |cos θ·sin θ| below
    # 1.3e-16: one product finds whether any row needs cos_sin_array's care.
    np.abs(_multiply(cos, sin, b), b)
    if _smallest(b) < 1.3e-16:
        cos, sin = cos_sin_array(thetas)
    _subtract(1.0, cos, k)
    e0, e1, e2, e3, e4, e5, e6, e7, e8 = out.T
    kc1 = _multiply(k, c1, a)
    kc2 = _multiply(k, c2, b)
    _add(_multiply(kc1, c1, e0), cos, e0)
    _add(_multiply(kc2, c2, e4), cos, e4)
    kc3 = _multiply(k, c3, k)
    _add(_multiply(kc3, c3, e8), cos, e8)
    for minus, plus, first, second, sine_of in (
        (e1, e3, kc1, c2, c3),
        (e6, e2, kc1, c3, c2),
        (e5, e7, kc2, c3, c1),
    ):
        _multiply(first, second, p)
        _multiply(sin, sine_of, q)
        _subtract(p, q, minus)
        _add(p, q, plus)


def _shift_row(message: str, offset: int) -> str:
    """A block's error message with its row counted from the start of the whole input."""
    head, marker, tail = message.rpartition(" in row ")
    if not marker or not tail.isdigit():
        return message
    return f"{head}{marker}{int(tail) + offset}"


def closed_form_terms(direction: Any, angle: Any, *, degrees: bool = False) -> FloatArray:
    r"""The two parts of each entry of formula (3), for showing where a number comes from.

    .. math::

        R = \underbrace{(1-\cos\theta)\,c\,c^T}_{\text{part 0}}
          + \underbrace{\cos\theta\,I + \sin\theta\,[c]_\times}_{\text{part 1}}

    so r23 = (1 − cos θ)·c2·c3 + (−sin θ·c1), and r11 = (1 − cos θ)·c1² + cos θ.

    Parameters
    ----------
    direction : array-like, shape (3,)
    angle : float
    degrees : bool, default False

    Returns
    -------
    terms : ndarray, shape (3, 3, 2)
        ``terms.sum(axis=2)`` is :func:`matrix_from_axis_angle`.
    """
    c1, c2, c3 = unit_components(direction)
    cos, sin = cos_sin(check_angle(angle, degrees=degrees))
    unit = np.array((c1, c2, c3))
    terms = np.empty((3, 3, 2))
    terms[:, :, 0] = (1.0 - cos) * np.outer(unit, unit)
    terms[:, :, 1] = (
        (cos, -sin * c3, sin * c2),
        (sin * c3, cos, -sin * c1),
        (-sin * c2, sin * c1, cos),
    )
    return terms


def paper_formula_as_printed(direction: Any, angle: Any, *, degrees: bool = False) -> FloatArray:
    r"""Formula (3) exactly as the paper prints it, misprints included.

    The printed r23 and r32 read :math:`-\sin\theta\,c_1 + (1-\cos\theta)c_2 + c_3`
    and :math:`\sin\theta\,c_1 + (1-\cos\theta)c_2 + c_3`; the other seven
    entries are correct. The result is not orthogonal for a general axis.
    It is here to show the erratum, never to rotate anything.

    Parameters
    ----------
    direction : array-like, shape (3,)
    angle : float
    degrees : bool, default False

    Returns
    -------
    R_printed : ndarray, shape (3, 3)
    """
    c1, c2, c3 = unit_components(direction)
    theta = check_angle(angle, degrees=degrees)
    printed = matrix_from_axis_angle((c1, c2, c3), theta)
    cos, s = cos_sin(theta)
    k = 1.0 - cos
    printed[1, 2] = -s * c1 + k * c2 + c3
    printed[2, 1] = s * c1 + k * c2 + c3
    return printed


def transform_about_axis(axis: Axis, angle: Any, *, degrees: bool = False) -> FloatArray:
    r"""Homogeneous matrix of the rotation about an axis through u.

    A point p moves to R(p − u) + u = Rp + t, with t = u − Ru:

    .. math::

        M = \begin{pmatrix} R & u - Ru \\ 0 & 1 \end{pmatrix}

    Parameters
    ----------
    axis : Axis
    angle : float
        θ, positive by the right-hand rule about the axis direction.
    degrees : bool, default False

    Returns
    -------
    M : ndarray, shape (4, 4)
    """
    check_axis(axis)
    rotation = matrix_from_axis_angle(axis.direction, angle, degrees=degrees)
    matrix = np.eye(4)
    matrix[:3, :3] = rotation
    u = axis.point
    matrix[:3, 3] = u - rotation @ u
    return matrix


def check_axis(axis: Any, name: str = "axis") -> Axis:
    """Check that ``axis`` is an :class:`Axis`.

    Parameters
    ----------
    axis : Axis
    name : str

    Returns
    -------
    axis : Axis
    """
    if not isinstance(axis, Axis):
        raise ValueError(
            f"{name}: expected a freerot.Axis, such as Axis(point, direction), got {describe(axis)}"
        )
    return axis
