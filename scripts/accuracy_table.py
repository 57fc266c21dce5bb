"""The error of each method against a 50-digit reference, for angles up to 10⁹ rad.

python scripts/accuracy_table.py [CASES]

For each magnitude of θ, CASES seeded random axes (directions of every sign,
points in [-1, 1]³) and angles of that magnitude: the worst max |M − exact|
over the cases, in units of ε = 2.2e-16, for each way freerot computes.
"""

import math
import sys
from pathlib import Path

import numpy as np

import freerot as fr
from freerot import _fast

# The reference lives with the tests, which are not installed: find it from here.
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from tests.freerot import exact

try:  # a peer for comparison, in the dev extra
    from transforms3d.axangles import axangle2mat
except ImportError:
    axangle2mat = None

MAGNITUDES = (1.0, math.pi, 10.0, 1e3, 1e6, 1e9, 1e12, 1e300)


def cases(magnitude, count, rng):
    for _ in range(count):
        direction = rng.normal(size=3)
        point = rng.uniform(-1, 1, size=3)
        angle = float(magnitude * rng.uniform(0.5, 1.0) * rng.choice([-1, 1]))
        yield point, direction, angle


def errors(point, direction, angle):
    axis = fr.Axis(point, direction)
    want = exact.transform(point, direction, angle)
    row = {m: exact.error_in_eps(fr.derive(axis, angle, m), want) for m in fr.METHODS}
    points = np.random.default_rng(1).uniform(-1, 1, size=(4, 3))
    moved = exact.moved(points, point, direction, angle)
    row["rotate_points cylindrical"] = exact.error_in_eps(
        fr.rotate_points(points, axis, angle, "cylindrical"), moved
    )
    rotation = exact.rotation(direction, angle)
    units = np.tile(direction, (_fast.THRESHOLD, 1))
    angles = np.full(_fast.THRESHOLD, angle)
    row["batch, numba"] = exact.error_in_eps(fr.matrix_from_axis_angle(units, angles)[-1], rotation)
    with _fast.numpy_only():
        row["batch, numpy"] = exact.error_in_eps(
            fr.matrix_from_axis_angle(units[:3], angles[:3])[-1], rotation
        )
    if axangle2mat is not None:
        row["peer: transforms3d"] = exact.error_in_eps(axangle2mat(direction, angle), rotation)
    return row


def main() -> None:
    count = int(sys.argv[1]) if len(sys.argv) > 1 else 200
    rng = np.random.default_rng(14)
    worst: dict[float, dict[str, float]] = {}
    for magnitude in MAGNITUDES:
        for case in cases(magnitude, count, rng):
            for name, value in errors(*case).items():
                bucket = worst.setdefault(magnitude, {})
                bucket[name] = max(bucket.get(name, 0.0), value)
    names = list(next(iter(worst.values())))
    print(f"Worst max |M − exact| in ε over {count} cases per row (backend {fr.backend()})")
    print(f"| |θ| up to | {' | '.join(names)} |")
    print(f"|---:|{'---:|' * len(names)}")
    for magnitude, row in worst.items():
        cells = " | ".join(f"{row[name]:.2f}" for name in names)
        print(f"| {magnitude:.3g} | {cells} |")


if __name__ == "__main__":
    main()
