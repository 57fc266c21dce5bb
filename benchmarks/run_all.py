"""Run every benchmark and print its table."""

from benchmarks import render_start, single_matrix


def main() -> None:
    single_matrix.main()
    print()
    render_start.main()


if __name__ == "__main__":
    main()
