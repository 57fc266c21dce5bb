"""The scene's package stays in parts small enough to change: files and classes alike.

No module in ``app/scene/`` is over 400 lines and no class there has more than
20 methods (properties count: each is code a reader must hold in mind).
"""

import ast
from pathlib import Path

import app.scene

FILE_LIMIT = 400
METHOD_LIMIT = 20
SCENE = Path(app.scene.__file__).parent


def _modules() -> list[Path]:
    modules = sorted(SCENE.rglob("*.py"))
    assert len(modules) > 10  # the scene and its parts, not an empty folder
    return modules


def _method_counts(path: Path) -> dict[str, int]:
    """Each class in ``path`` by name, with the number of functions in its own body."""
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    return {
        node.name: sum(
            isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef)) for child in node.body
        )
        for node in ast.walk(tree)
        if isinstance(node, ast.ClassDef)
    }


def test_no_module_of_the_scene_is_over_400_lines():
    long = [
        f"{path.relative_to(SCENE)} has {count} lines"
        for path in _modules()
        if (count := len(path.read_text(encoding="utf-8").splitlines())) > FILE_LIMIT
    ]
    assert not long, "split these modules:\n" + "\n".join(long)


def test_no_class_of_the_scene_has_more_than_20_methods():
    large = [
        f"{path.relative_to(SCENE)}: {name} has {count} methods"
        for path in _modules()
        for name, count in _method_counts(path).items()
        if count > METHOD_LIMIT
    ]
    assert not large, "split these classes:\n" + "\n".join(large)


def test_the_scene_is_made_of_parts():
    parts = {path.stem for path in (SCENE / "parts").glob("*.py")}
    assert {"model", "axis", "orbit", "triad", "arcs", "guides", "world_axes", "caption"} <= parts
    counts = _method_counts(SCENE / "scene.py")
    assert 0 < counts["Scene"] <= METHOD_LIMIT
