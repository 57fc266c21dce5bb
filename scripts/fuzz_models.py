"""Load every fuzz case through the safe loader and count how each ended, per format.

python scripts/fuzz_models.py [FOLDER]
"""

import collections
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from app.io.mesh_files import ModelLoadError, read_mesh

# The cases live with the tests, which are not installed: find them from here.
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from tests.app.io.fuzz_cases import cases


def outcome(path: Path) -> tuple[str, str]:
    try:
        mesh = read_mesh(path)
    except ModelLoadError as error:
        kind = "crashed child" if "reader crashed" in str(error) else "clean error"
        return kind, str(error)
    return "mesh", f"{mesh.n_points} points, {mesh.n_cells} triangles"


def main() -> None:
    folder = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(tempfile.mkdtemp(prefix="fuzz-"))
    all_cases = list(cases(folder))
    with ThreadPoolExecutor(max_workers=2) as pool:
        results = list(pool.map(lambda case: outcome(case[2]), all_cases))
    counts: dict[str, collections.Counter[str]] = collections.defaultdict(collections.Counter)
    for (kind, name, _), (result, message) in zip(all_cases, results, strict=True):
        counts[kind][result] += 1
        print(f"{kind:<11} {name:<20} {result:<14} {message}")
    print()
    print(f"{'format':<11} {'cases':>5} {'mesh':>5} {'clean error':>12} {'crashed child':>14}")
    for kind, counter in counts.items():
        total = sum(counter.values())
        print(
            f"{kind:<11} {total:>5} {counter['mesh']:>5} {counter['clean error']:>12} "
            f"{counter['crashed child']:>14}"
        )


if __name__ == "__main__":
    main()
