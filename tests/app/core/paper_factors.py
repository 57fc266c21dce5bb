"""The paper's factors written out by hand, the reference the app's matrices are held to.

T, R_x, R_y, R_z as 4x4 matrices, §2's α and β, the seven steps, the right turn and each
one-turn gallery mistake's product, independent of freerot and app.core.
"""

from __future__ import annotations

import math

import numpy as np


def translation(v):
    matrix = np.eye(4)
    matrix[:3, 3] = v
    return matrix


def rx(angle):
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1.0]])


def ry(angle):
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, 0, s, 0], [0, 1, 0, 0], [-s, 0, c, 0], [0, 0, 0, 1.0]])


def ry_flipped(angle):
    """R_y as the classic slip writes it: −sin above the diagonal."""
    return ry(-angle)


def rz(angle):
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])


def alpha_beta(direction):
    """§2's α (about X into the XZ plane, the smaller turn) and β (about Y onto +Z)."""
    c1, c2, c3 = np.asarray(direction, dtype=float) / np.linalg.norm(direction)
    sign = -1.0 if c3 < 0 else 1.0
    d = math.hypot(c2, c3)
    alpha = math.atan2(sign * c2, abs(c3)) if d else 0.0
    return alpha, math.atan2(-c1, sign * d)


def paper_factors(u, c, degrees):
    """The seven steps of §2, from the first applied to the last."""
    alpha, beta = alpha_beta(c)
    theta = math.radians(degrees)
    u = np.asarray(u, dtype=float)
    return [
        translation(-u),
        rx(alpha),
        ry(beta),
        rz(theta),
        ry(-beta),
        rx(-alpha),
        translation(u),
    ]


def product(factors):
    """Step 1 applied first: F7·…·F2·F1."""
    result = np.eye(4)
    for factor in factors:
        result = factor @ result
    return result


def right(u, c, degrees):
    alpha, beta = alpha_beta(c)
    theta = math.radians(degrees)
    u = np.asarray(u, dtype=float)
    return (
        translation(u) @ rx(-alpha) @ ry(-beta) @ rz(theta) @ ry(beta) @ rx(alpha) @ translation(-u)
    )


def independent_wrong(name, u, c, degrees):
    """Each one-turn gallery mistake's product, written out from the paper's factors."""
    alpha, beta = alpha_beta(c)
    theta = math.radians(degrees)
    t, back = translation(-np.asarray(u, float)), translation(np.asarray(u, float))
    undo_align = rx(-alpha) @ ry(-beta)
    align = ry(beta) @ rx(alpha)
    if name == "origin":
        return undo_align @ rz(theta) @ align
    if name == "swapped-translations":
        return t @ undo_align @ rz(theta) @ align @ back
    if name == "inverse":
        return back @ undo_align @ rz(-theta) @ align @ t
    if name == "ry-sign":
        return back @ rx(-alpha) @ ry_flipped(-beta) @ rz(theta) @ ry_flipped(beta) @ rx(alpha) @ t
    if name == "degrees-as-radians":
        return back @ undo_align @ rz(degrees) @ align @ t
    if name == "not-unit":
        c1, c2, c3 = c
        k, cos, sin = 1 - math.cos(theta), math.cos(theta), math.sin(theta)
        r = np.eye(4)
        r[:3, :3] = [
            [k * c1 * c1 + cos, k * c1 * c2 - sin * c3, k * c1 * c3 + sin * c2],
            [k * c1 * c2 + sin * c3, k * c2 * c2 + cos, k * c2 * c3 - sin * c1],
            [k * c1 * c3 - sin * c2, k * c2 * c3 + sin * c1, k * c3 * c3 + cos],
        ]
        return back @ r @ t
    if name == "undo-order":
        return back @ ry(-beta) @ rx(-alpha) @ rz(theta) @ align @ t
    raise AssertionError(name)
