"""Start to answer of ``freerot matrix``, and the cost of the teaching data for one axis."""

from __future__ import annotations

import statistics
import subprocess
import sys
import time

import freerot as fr
from benchmarks.harness import rounds, table

AXIS = fr.Axis((1.0, 2.0, 3.0), (0.0, 1.0, 1.0))


def main() -> None:
    """Print the median start-to-answer time and the decomposition timings."""
    command = [sys.executable, "-m", "app", "matrix", "--point", "1,2,3", "--direction", "0,1,1"]
    command += ["--angle", "30", "--format", "json"]
    times = []
    for _ in range(9):
        start = time.perf_counter()
        subprocess.run(command, check=True, capture_output=True)
        times.append(time.perf_counter() - start)
    bare = []
    for _ in range(9):
        start = time.perf_counter()
        subprocess.run([sys.executable, "-c", "import numpy"], check=True, capture_output=True)
        bare.append(time.perf_counter() - start)
    print("freerot matrix, start to answer (new process), medians of 9:")
    print(f"  freerot matrix ... --format json   {statistics.median(times) * 1e3:7.1f} ms")
    print(f"  floor: python -c 'import numpy'    {statistics.median(bare) * 1e3:7.1f} ms")
    print()
    decomposition = fr.decompose(AXIS, 0.5)
    step = decomposition.steps[1]
    results = rounds(
        {
            "decompose(axis, θ, 'composite'), 7 steps": lambda: fr.decompose(AXIS, 0.5),
            "decompose(axis, θ, 'frame'), 5 steps": lambda: fr.decompose(AXIS, 0.5, "frame"),
            "Step.at(0.5), a rotation part-way": lambda: step.at(0.5),
            "Decomposition.product(4, 0.5)": lambda: decomposition.product(4, 0.5),
        }
    )
    print("The teaching data for one axis, µs per call")
    print(table(results))


if __name__ == "__main__":
    main()
