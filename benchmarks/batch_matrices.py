"""Many 3x3 matrices from (N, 3) directions and (N,) angles: freerot against its peers.

scipy is timed from the same input, so its time includes making the rotation
vectors θ·c/|c| that it needs; its ``as_matrix`` alone is shown too.

``FREEROT_BACKEND=numpy python -m benchmarks.batch_matrices`` measures what a
plain ``pip install freerot`` without numba runs: the numpy code, called as a
user calls it (the "numpy only" column otherwise switches numba off inside
each timed call).
"""

from __future__ import annotations

import os
import sys

import numpy as np
import pytransform3d.batch_rotations as pbr
import scipy
from scipy.spatial.transform import Rotation

import freerot as fr
from benchmarks import summary as speed
from benchmarks.harness import ratio_stats, rounds, table
from freerot._fast import numpy_only


def _numpy(directions: np.ndarray, angles: np.ndarray) -> np.ndarray:
    with numpy_only():
        return fr.matrix_from_axis_angle(directions, angles)


def _scipy(directions: np.ndarray, angles: np.ndarray) -> np.ndarray:
    lengths = np.linalg.norm(directions, axis=1)
    return Rotation.from_rotvec(directions * (angles / lengths)[:, None]).as_matrix()


def candidates(count: int) -> dict[str, object]:
    rng = np.random.default_rng(count)
    directions = rng.normal(size=(count, 3))
    angles = rng.uniform(-np.pi, np.pi, count)
    rotvecs = directions / np.linalg.norm(directions, axis=1)[:, None] * angles[:, None]
    # Without numba FAST and NUMPY are one name, and the plain call is timed.
    chosen = {
        NUMPY: lambda: _numpy(directions, angles),
        FAST: lambda: fr.matrix_from_axis_angle(directions, angles),
        SCIPY: lambda: _scipy(directions, angles),
    }
    if count <= 10**5:  # the peers that are not the goal, where they cost little time
        chosen["scipy as_matrix() of ready rotation vectors"] = lambda: Rotation.from_rotvec(
            rotvecs
        ).as_matrix()
        chosen["floor: np.cos + np.sin"] = lambda: (np.cos(angles), np.sin(angles))
        chosen["pytransform3d matrices_from_compact_axis_angles"] = lambda: (
            pbr.matrices_from_compact_axis_angles(rotvecs)
        )
    return chosen


FAST = f"freerot ({fr.backend()})"
NUMPY = "freerot (numpy)" if fr.backend() == "numpy" else "freerot (numpy only)"
SCIPY = "scipy from_rotvec(θ·c/|c|).as_matrix()"
SIZES = tuple(10**k for k in range(8))


def environment() -> str:
    """The versions, BLAS settings and machine load that these timings were taken with."""
    blas = [
        f"{key}={value}" for key, value in sorted(os.environ.items()) if key.startswith("OPENBLAS_")
    ]
    return (
        f"numpy {np.__version__}, scipy {scipy.__version__}, freerot backend {fr.backend()}; "
        f"{' '.join(blas) or 'no OPENBLAS_* set'}; load average {os.getloadavg()[0]:.1f}"
    )


def main() -> None:
    """Print medians and freerot ÷ scipy for batches of 1, 10, … 10⁷ matrices.

    ``python -m benchmarks.batch_matrices 1 100`` measures the sizes given only.
    """
    sizes = tuple(int(float(arg)) for arg in sys.argv[1:]) or SIZES
    print(environment())
    summary = []
    for count in sizes:
        # Small batches take microseconds, so more rounds cost little and steady the medians.
        repeats = 21 if count <= 10**5 else 7 if count <= 10**6 else 5
        results = rounds(candidates(count), count=repeats, target_seconds=0.05)
        print(f"{count:.0e} matrices from (direction, angle), ms per batch")
        print(table(results, unit="ms", scale=1e3))
        for name in dict.fromkeys((FAST, NUMPY)):
            median, low, high = ratio_stats(results, SCIPY, name)
            rate = count / np.median(results[name]) / 1e6
            print(
                f"  freerot ÷ scipy, {name}: median {median:.2f}x "
                f"(rounds {low:.2f}x to {high:.2f}x); {rate:.2f} M matrices/s"
            )
            summary.append((count, name, median, low, high))
        print()
    print(f"At the end: {environment()}")
    print(
        "Speed of freerot ÷ speed of scipy (scipy's time / freerot's), median [min–max] of rounds"
    )
    names = tuple(dict.fromkeys((FAST, NUMPY)))
    print("| batch | " + " | ".join(names) + " |")
    print("|---:|" + "---:|" * len(names))
    for count in sizes:
        cells = [f"{m:.2f} [{lo:.2f}–{hi:.2f}]" for c, _, m, lo, hi in summary if c == count]
        print(f"| {count:.0e} | " + " | ".join(cells) + " |")
    for count, name, median, low, high in summary:
        speed.record(
            f"freerot ÷ scipy, {count:.0e} matrices, {name}",
            "≥ 1.0",
            f"{median:.2f} [{low:.2f}–{high:.2f}]",
        )


if __name__ == "__main__":
    main()
