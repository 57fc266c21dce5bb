"""``python -m freerot`` is the ``freerot`` command, whose numeric subcommands need only numpy."""

from __future__ import annotations

import sys


def main() -> int:
    """Hand over to the command line, or say in one line why it cannot run."""
    # The one import of the app by the library, named in the import contracts: the command
    # line is the app's, and the library's own modules never import it.
    try:
        from app.cli import main as command
    except ImportError as error:
        print(
            f"python -m freerot: the command line is missing ({error.name}); "
            "reinstall it with: pip install 'freerot[app]'",
            file=sys.stderr,
        )
        return 2
    status: int = command()
    return status


if __name__ == "__main__":
    sys.exit(main())
