"""Every function in the library stays short enough to read at once (at most 80 lines).

Across modules: every module of ``freerot``.
"""

import ast
from pathlib import Path

import freerot

LIMIT = 80
LIBRARY = Path(freerot.__file__).parent


def _functions(path):
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    for node in ast.walk(tree):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            assert node.end_lineno is not None
            yield node.name, node.lineno, node.end_lineno - node.lineno + 1


def test_no_function_in_the_library_is_longer_than_80_lines():
    modules = sorted(LIBRARY.glob("*.py"))
    assert len(modules) > 10  # the library itself, not an empty folder
    too_long = [
        f"{path.name}:{line} {name} has {length} lines"
        for path in modules
        for name, line, length in _functions(path)
        if length > LIMIT
    ]
    assert not too_long, f"expected functions of at most {LIMIT} lines, got: {too_long}"
