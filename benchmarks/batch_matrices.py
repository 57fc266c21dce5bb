"""Many 3x3 matrices from (N, 3) directions and (N,) angles: freerot against its peers.

scipy is timed from the same input, so its time includes making the rotation
vectors θ·c/|c| that it needs; its ``as_matrix`` alone is shown too.
"""

from __future__ import annotations

import numpy as np
import pytransform3d.batch_rotations as pbr
from scipy.spatial.transform import Rotation

import freerot as fr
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
    chosen = {
        f"freerot ({fr.backend()})": lambda: fr.matrix_from_axis_angle(directions, angles),
        "freerot (numpy only)": lambda: _numpy(directions, angles),
        "scipy from_rotvec(θ·c/|c|).as_matrix()": lambda: _scipy(directions, angles),
        "scipy as_matrix() of ready rotation vectors": lambda: Rotation.from_rotvec(
            rotvecs
        ).as_matrix(),
        "floor: np.cos + np.sin": lambda: (np.cos(angles), np.sin(angles)),
    }
    chosen["pytransform3d matrices_from_compact_axis_angles"] = lambda: (
        pbr.matrices_from_compact_axis_angles(rotvecs)
    )
    return chosen


def main() -> None:
    """Print medians and ratios for 10³, 10⁵ and 10⁶ matrices."""
    for count, repeats in ((10**3, 15), (10**5, 11), (10**6, 7)):
        results = rounds(candidates(count), count=repeats, target_seconds=0.05)
        print(f"{count:.0e} matrices from (direction, angle), ms per batch")
        print(table(results, unit="ms", scale=1e3))
        fast = f"freerot ({fr.backend()})"
        for name in (fast, "freerot (numpy only)"):
            median, low, high = ratio_stats(results, "scipy from_rotvec(θ·c/|c|).as_matrix()", name)
            rate = count / np.median(results[name]) / 1e6
            print(
                f"  scipy / {name}: median {median:.2f}x (rounds {low:.2f}x to {high:.2f}x); "
                f"{rate:.1f} M matrices/s"
            )
        print()


if __name__ == "__main__":
    main()
