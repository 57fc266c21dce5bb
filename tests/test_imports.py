"""The one-way dependencies: freerot never imports app, and the text commands
and the Qt-free modules never import Qt or pyvista."""

import json
import subprocess
import sys

import pytest

HEAVY = ("PySide6", "pyvista", "vtk", "vtkmodules", "pyvistaqt", "qtpy", "matplotlib")


def _modules_after(code: str) -> set[str]:
    script = f"{code}\nimport sys, json\nprint(json.dumps(sorted(sys.modules)))"
    result = subprocess.run(
        [sys.executable, "-c", script], capture_output=True, text=True, check=True
    )
    return set(json.loads(result.stdout.splitlines()[-1]))


def _heavy(modules: set[str]) -> set[str]:
    return {m for m in modules if m.split(".")[0] in HEAVY}


def test_freerot_imports_numpy_only():
    modules = _modules_after("import freerot")
    assert not _heavy(modules)
    assert not {m for m in modules if m == "app" or m.startswith("app.")}


@pytest.mark.parametrize("subcommand", ["matrix", "steps"])
def test_text_commands_import_neither_qt_nor_pyvista(subcommand):
    code = (
        "import contextlib, io\nfrom app.cli import main\n"
        "with contextlib.redirect_stdout(io.StringIO()):\n"
        f"    main(['{subcommand}', '--direction', '0,0,1', '--angle', '30'])"
    )
    assert not _heavy(_modules_after(code))


@pytest.mark.parametrize("module", ["app.cli", "app.core.formatting"])
def test_qt_free_modules_stay_qt_free(module):
    assert not _heavy(_modules_after(f"import {module}"))


def test_sympy_is_imported_only_for_exact_entries():
    code = (
        "import contextlib, io\nfrom app.cli import main\n"
        "with contextlib.redirect_stdout(io.StringIO()):\n"
        "    main(['matrix', '--direction', '0,0,1', '--angle', '30', '--format', 'latex'])"
    )
    assert "sympy" not in _modules_after(code)
    assert "sympy" in _modules_after(code.replace("'latex'", "'latex', '--exact'"))


def _circles(graph, modules):
    """The import circles among ``modules``: each a set of modules that reach one another."""
    reach = {m: graph.find_downstream_modules(m) & modules for m in modules}
    circles = {frozenset({m} | {o for o in reach[m] if m in reach[o]}) for m in modules}
    return {circle for circle in circles if len(circle) > 1}


def test_the_library_has_no_import_circle_and_imports_the_app_only_from_its_main():
    grimp = pytest.importorskip("grimp")
    graph = grimp.build_graph("freerot", "app")
    library = {m for m in graph.modules if m.split(".")[0] == "freerot"}
    assert _circles(graph, library) == set()
    upward = {
        (importer, imported)
        for importer in library
        for imported in graph.find_modules_directly_imported_by(importer)
        if imported.split(".")[0] == "app"
    }
    assert upward == {("freerot.__main__", "app.cli")}


def test_no_module_of_the_app_or_the_library_imports_itself_through_others():
    grimp = pytest.importorskip("grimp")
    graph = grimp.build_graph("freerot", "app")
    assert _circles(graph, set(graph.modules)) == set()
