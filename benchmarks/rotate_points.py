"""Rotating N points about an off-origin axis, as a fraction of a plain copy of the same bytes.

Every candidate writes into an existing (N, 3) array where it can, since a
fresh output costs page faults that have nothing to do with the rotation.
The reference is a copy on two threads, each copying half the rows: one core
alone does not reach the memory's bandwidth, and the compiled path uses all
cores for large arrays.
"""

from __future__ import annotations

import sys
from concurrent.futures import ThreadPoolExecutor

import numpy as np
from scipy.spatial.transform import Rotation

import freerot as fr
from benchmarks import summary as speed
from benchmarks.harness import rounds, table
from freerot._fast import numpy_only

AXIS = fr.Axis((1.0, 2.0, 3.0), (0.0, 1.0, 1.0))
TWO_THREAD_COPY = "copy on two threads (reference)"
_POOL = ThreadPoolExecutor(max_workers=2)
ANGLE = 0.5


def candidates(count: int) -> tuple[dict[str, object], np.ndarray]:
    rng = np.random.default_rng(count)
    points = rng.normal(size=(count, 3))
    out = np.empty_like(points)
    matrix = fr.transform_about_axis(AXIS, ANGLE)
    rotation, offset = matrix[:3, :3], matrix[:3, 3]
    scipy_rotation = Rotation.from_matrix(rotation)
    u = AXIS.point

    def numpy_only_rotate() -> None:
        with numpy_only():
            fr.rotate_points(points, AXIS, ANGLE, out=out)

    def numpy_formula() -> None:
        np.matmul(points - u, rotation.T, out=out)
        np.add(out, u, out=out)

    def scipy_apply() -> None:
        np.subtract(points, u, out=out)
        out[...] = scipy_rotation.apply(out)
        np.add(out, u, out=out)

    half = count // 2

    def two_thread_copy() -> None:
        # np.copyto releases the GIL, so the two halves are copied at once.
        jobs = [
            _POOL.submit(np.copyto, out[:half], points[:half]),
            _POOL.submit(np.copyto, out[half:], points[half:]),
        ]
        for job in jobs:
            job.result()

    chosen = {
        TWO_THREAD_COPY: two_thread_copy,
        "numpy copy of the same bytes": lambda: np.copyto(out, points),
        f"freerot rotate_points(out=) ({fr.backend()})": lambda: fr.rotate_points(
            points, AXIS, ANGLE, out=out
        ),
        "freerot rotate_points(out=) (numpy only)": numpy_only_rotate,
        "numpy (P − u) @ R.T + u": numpy_formula,
        "scipy apply(P − u) + u": scipy_apply,
    }
    del offset
    return chosen, points


def main() -> None:
    """Print medians and copy-bandwidth fractions at 10⁴, 10⁶ and 10⁷ points.

    ``python -m benchmarks.rotate_points 10000000`` measures one size only.
    """
    sizes = ((10**4, 15), (10**6, 9), (10**7, 7))
    if len(sys.argv) > 1:
        sizes = tuple((int(float(arg)), 7) for arg in sys.argv[1:])
    for count, repeats in sizes:
        chosen, points = candidates(count)
        results = rounds(chosen, count=repeats, target_seconds=0.05)
        print(
            f"{count:.0e} points, ms per call ({2 * points.nbytes / 1e6:.0f} MB read and written)"
        )
        print(table(results, unit="ms", scale=1e3))
        copy = results[TWO_THREAD_COPY]
        for name in list(chosen)[1:]:
            fractions = [c / t for c, t in zip(copy, results[name], strict=True)]
            print(
                f"  {name}: {np.median(fractions):.2f} of the two-thread copy's bandwidth "
                f"(rounds {min(fractions):.2f} to {max(fractions):.2f})"
            )
            if count == max(size for size, _ in sizes):
                speed.record(
                    f"`rotate_points` {count:.0e} points, {name}, ÷ the two-thread copy",
                    "≥ 0.8",
                    speed.ratio(fractions),
                )
        for name in (TWO_THREAD_COPY, "numpy copy of the same bytes"):
            bandwidth = 2 * points.nbytes / np.median(results[name]) / 1e9
            print(f"  {name}: {bandwidth:.1f} GB/s")
        print()


if __name__ == "__main__":
    main()
