"""Every function in the app stays short enough to read at once (at most 80 lines).

The library has the same check in ``tests/freerot/test_function_lengths.py``.
"""

import ast
from collections.abc import Iterator
from pathlib import Path

import app

LIMIT = 80
APP = Path(app.__file__).parent

#: Functions still longer than LIMIT, as (module under app/, qualified name). Each is to be
#: split and then taken off this list; the list only shrinks, since a function that becomes
#: short while still listed fails the test below, as does any other long function.
KNOWN_LONG: set[tuple[str, str]] = set()


def _functions(path: Path) -> Iterator[tuple[str, int, int]]:
    """(qualified name, first line, lines) of each function in ``path``, nested ones too."""
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))

    def visit(node: ast.AST, prefix: str) -> Iterator[tuple[str, int, int]]:
        for child in ast.iter_child_nodes(node):
            if isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
                name = prefix + child.name
                if not isinstance(child, ast.ClassDef):
                    assert child.end_lineno is not None
                    yield name, child.lineno, child.end_lineno - child.lineno + 1
                yield from visit(child, name + ".")
            else:
                yield from visit(child, prefix)

    yield from visit(tree, "")


def _lengths() -> dict[tuple[str, str], tuple[int, int]]:
    """(module, qualified name) -> (first line, lines) for every function in app/."""
    modules = sorted(APP.rglob("*.py"))
    assert len(modules) > 30  # the app itself, not an empty folder
    return {
        (path.relative_to(APP).as_posix(), name): (line, length)
        for path in modules
        for name, line, length in _functions(path)
    }


def test_no_function_in_the_app_is_longer_than_80_lines_but_the_known_ones():
    too_long = [
        f"app/{module}:{line} {name} has {length} lines"
        for (module, name), (line, length) in sorted(_lengths().items())
        if length > LIMIT and (module, name) not in KNOWN_LONG
    ]
    assert not too_long, f"expected functions of at most {LIMIT} lines, got: {too_long}"


def test_each_known_long_function_is_still_long():
    lengths = _lengths()
    short = [
        f"app/{module} {name}: "
        + (f"{lengths[module, name][1]} lines" if (module, name) in lengths else "gone")
        for module, name in sorted(KNOWN_LONG)
        if lengths.get((module, name), (0, 0))[1] <= LIMIT
    ]
    assert not short, (
        f"expected each function of KNOWN_LONG over {LIMIT} lines, got {short}: "
        "take them off the list"
    )
