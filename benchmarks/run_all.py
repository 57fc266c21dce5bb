"""Run every benchmark and print its table: ``make bench``."""

import freerot as fr
from benchmarks import batch_matrices, render_start, rotate_points, single_matrix, startup


def main() -> None:
    print(f"freerot {fr.__version__}, large batches on {fr.backend()}\n")
    for module in (single_matrix, batch_matrices, rotate_points, startup, render_start):
        module.main()
        print()


if __name__ == "__main__":
    main()
