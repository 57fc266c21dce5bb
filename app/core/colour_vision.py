"""How colours look with a colour-vision deficiency, and how far apart two colours look.

The simulation is Machado, Oliveira and Fernandes's physiologically based model:
G. M. Machado, M. M. Oliveira and L. A. F. Fernandes, "A Physiologically-based Model
for Simulation of Color Vision Deficiency", IEEE Transactions on Visualization and
Computer Graphics 15(6), 1291-1298 (2009), with their published matrices at severity
1.0. The matrices act on linear RGB, so sRGB is linearised first and encoded again after.

The difference is CIEDE2000 (CIE 142-2001), written from the formula as set out in
G. Sharma, W. Wu and E. N. Dalal, "The CIEDE2000 Color-Difference Formula:
Implementation Notes, Supplementary Test Data, and Mathematical Observations",
Color Research and Application 30(1), 21-30 (2005), whose test pairs the tests check.
"""

from __future__ import annotations

import itertools
from collections.abc import Iterable

import numpy as np
from numpy.typing import ArrayLike, NDArray

FloatArray = NDArray[np.float64]

#: Machado et al. 2009, severity 1.0: linear RGB in, linear RGB out.
MACHADO: dict[str, FloatArray] = {
    "protanopia": np.array(
        [
            [0.152286, 1.052583, -0.204868],
            [0.114503, 0.786281, 0.099216],
            [-0.003882, -0.048116, 1.051998],
        ]
    ),
    "deuteranopia": np.array(
        [
            [0.367322, 0.860646, -0.227968],
            [0.280085, 0.672501, 0.047413],
            [-0.011820, 0.042940, 0.968881],
        ]
    ),
    "tritanopia": np.array(
        [
            [1.255528, -0.076749, -0.178779],
            [-0.078411, 0.930809, 0.147602],
            [0.004733, 0.691367, 0.303900],
        ]
    ),
}
DEFICIENCIES = tuple(MACHADO)

#: sRGB's linear RGB to CIE XYZ, D65 white (IEC 61966-2-1).
_RGB_TO_XYZ = np.array(
    [
        [0.4124564, 0.3575761, 0.1804375],
        [0.2126729, 0.7151522, 0.0721750],
        [0.0193339, 0.1191920, 0.9503041],
    ]
)
_WHITE = _RGB_TO_XYZ @ np.ones(3)


def _as_rgb(rgb: ArrayLike) -> FloatArray:
    values = np.asarray(rgb, dtype=np.float64)
    if values.ndim == 0 or values.shape[-1] != 3:
        raise ValueError(f"rgb: expected an array of shape (..., 3), got shape {values.shape}")
    if not np.all(np.isfinite(values)):
        raise ValueError("rgb: expected finite values, got a NaN or an infinity")
    return values


def linearise(rgb: ArrayLike) -> FloatArray:
    """Linear RGB from sRGB in [0, 1], shape (..., 3) to (..., 3)."""
    values = np.clip(_as_rgb(rgb), 0.0, 1.0)
    return np.where(values <= 0.04045, values / 12.92, ((values + 0.055) / 1.055) ** 2.4)


def encode(linear: ArrayLike) -> FloatArray:
    """Linear RGB to sRGB in [0, 1], clipped to the gamut; shape (..., 3) to (..., 3)."""
    values = np.clip(_as_rgb(linear), 0.0, 1.0)
    return np.where(values <= 0.0031308, 12.92 * values, 1.055 * values ** (1 / 2.4) - 0.055)


def simulate(rgb: ArrayLike, deficiency: str) -> FloatArray:
    """How sRGB colours look with ``deficiency``, as sRGB in [0, 1].

    Parameters
    ----------
    rgb : array-like, shape (..., 3)
        sRGB in [0, 1]: one colour or a whole image.
    deficiency : str
        One of :data:`DEFICIENCIES`.

    Returns
    -------
    ndarray, shape (..., 3)
    """
    if deficiency not in MACHADO:
        raise ValueError(
            f"deficiency: expected one of {', '.join(DEFICIENCIES)}, got {deficiency!r}"
        )
    return encode(linearise(rgb) @ MACHADO[deficiency].T)


def simulate_image(image: ArrayLike, deficiency: str) -> NDArray[np.uint8]:
    """An 8-bit RGB image, shape (height, width, 3), as seen with ``deficiency``."""
    pixels = np.asarray(image)
    if pixels.ndim != 3 or pixels.shape[2] != 3:
        raise ValueError(f"image: expected shape (height, width, 3), got {pixels.shape}")
    seen = simulate(pixels.astype(np.float64) / 255.0, deficiency)
    return np.asarray(np.round(seen * 255.0), dtype=np.uint8)


def lab(rgb: ArrayLike) -> FloatArray:
    """CIE L*a*b* (D65 white) from sRGB in [0, 1]; shape (..., 3) to (..., 3)."""
    xyz = linearise(rgb) @ _RGB_TO_XYZ.T / _WHITE
    delta = 6 / 29
    f = np.where(xyz > delta**3, np.cbrt(xyz), xyz / (3 * delta**2) + 4 / 29)
    return np.stack(
        (116 * f[..., 1] - 16, 500 * (f[..., 0] - f[..., 1]), 200 * (f[..., 1] - f[..., 2])),
        axis=-1,
    )


def delta_e_2000(first: ArrayLike, second: ArrayLike) -> FloatArray:
    """CIEDE2000 between L*a*b* colours, with kL = kC = kH = 1.

    Parameters
    ----------
    first, second : array-like, shape (..., 3)
        L*a*b* colours; they broadcast against each other.

    Returns
    -------
    ndarray, shape (...)
    """
    one, two = _as_rgb(first), _as_rgb(second)
    l1, a1, b1 = one[..., 0], one[..., 1], one[..., 2]
    l2, a2, b2 = two[..., 0], two[..., 1], two[..., 2]
    mean_chroma = (np.hypot(a1, b1) + np.hypot(a2, b2)) / 2
    g = 0.5 * (1 - np.sqrt(mean_chroma**7 / (mean_chroma**7 + 25.0**7)))
    a1p, a2p = (1 + g) * a1, (1 + g) * a2
    c1p, c2p = np.hypot(a1p, b1), np.hypot(a2p, b2)
    h1p = np.degrees(np.arctan2(b1, a1p)) % 360
    h2p = np.degrees(np.arctan2(b2, a2p)) % 360
    achromatic = c1p * c2p == 0

    delta_l = l2 - l1
    delta_c = c2p - c1p
    dh = h2p - h1p
    dh = np.where(dh > 180, dh - 360, np.where(dh < -180, dh + 360, dh))
    dh = np.where(achromatic, 0.0, dh)
    delta_h = 2 * np.sqrt(c1p * c2p) * np.sin(np.radians(dh / 2))

    mean_l = (l1 + l2) / 2
    mean_cp = (c1p + c2p) / 2
    hue_sum = h1p + h2p
    mean_h = np.where(
        np.abs(h1p - h2p) <= 180,
        hue_sum / 2,
        np.where(hue_sum < 360, (hue_sum + 360) / 2, (hue_sum - 360) / 2),
    )
    mean_h = np.where(achromatic, hue_sum, mean_h)
    t = (
        1
        - 0.17 * np.cos(np.radians(mean_h - 30))
        + 0.24 * np.cos(np.radians(2 * mean_h))
        + 0.32 * np.cos(np.radians(3 * mean_h + 6))
        - 0.20 * np.cos(np.radians(4 * mean_h - 63))
    )
    rotation_angle = 30 * np.exp(-(((mean_h - 275) / 25) ** 2))
    rc = 2 * np.sqrt(mean_cp**7 / (mean_cp**7 + 25.0**7))
    sl = 1 + 0.015 * (mean_l - 50) ** 2 / np.sqrt(20 + (mean_l - 50) ** 2)
    sc = 1 + 0.045 * mean_cp
    sh = 1 + 0.015 * mean_cp * t
    rt = -np.sin(np.radians(2 * rotation_angle)) * rc
    dl, dc, dhh = delta_l / sl, delta_c / sc, delta_h / sh
    result: FloatArray = np.sqrt(dl**2 + dc**2 + dhh**2 + rt * dc * dhh)
    return result


def difference(first: ArrayLike, second: ArrayLike, deficiency: str | None = None) -> float:
    """CIEDE2000 between two sRGB colours in [0, 1], as seen with ``deficiency`` (or none)."""
    one, two = _as_rgb(first), _as_rgb(second)
    if deficiency is not None:
        one, two = simulate(one, deficiency), simulate(two, deficiency)
    return float(delta_e_2000(lab(one), lab(two)))


def closest_pair(
    colours: Iterable[ArrayLike], deficiency: str | None = None
) -> tuple[float, int, int]:
    """The least CIEDE2000 between any two of ``colours`` and which two, by index.

    Parameters
    ----------
    colours : iterable of array-like, shape (3,)
        sRGB colours in [0, 1], at least two.
    deficiency : str, optional
        One of :data:`DEFICIENCIES`, or None for normal vision.

    Returns
    -------
    distance : float
    first, second : int
    """
    values = [_as_rgb(c) for c in colours]
    if len(values) < 2:
        raise ValueError(f"colours: expected at least 2, got {len(values)}")
    return min(
        (difference(values[i], values[j], deficiency), i, j)
        for i, j in itertools.combinations(range(len(values)), 2)
    )
