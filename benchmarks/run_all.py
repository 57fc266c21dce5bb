"""Run every benchmark and print its table."""

from benchmarks import single_matrix


def main() -> None:
    single_matrix.main()


if __name__ == "__main__":
    main()
