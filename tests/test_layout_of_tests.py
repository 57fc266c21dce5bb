"""The tests mirror ``app/`` and ``freerot/`` folder by folder, so a module's tests are found.

The tests of ``app/qt/widgets/steps_panel.py`` are in
``tests/app/qt/widgets/test_steps_panel.py``. A test file in a folder that mirrors a
package names a module or package there (``freerot``'s private ``_name.py`` and
``__main__.py`` included), or tests behaviour across modules and is listed below with
why. A misplaced test, or one left behind when its module is renamed, fails here.
"""

from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
TESTS = ROOT / "tests"
MIRRORED = ("app", "freerot")

#: Test files that test behaviour across modules, each with what it covers.
CROSS_MODULE = {
    "app/test_cli_hostile.py": "hostile arguments through the command line, down to the library",
    "app/test_desktop_files.py": "the desktop entry and metainfo under share/ against the app",
    "app/test_install.py": "the wheel installed alone in a fresh venv",
    "app/test_model_reads.py": "the command line's renders and the model loader's reader child",
    "app/core/test_hostile_lessons.py": "hostile lesson files through lesson and safe_read",
    "app/io/test_hostile_models.py": "hostile model files through models and the mesh readers",
    "app/io/test_platforms.py": "the mesh reader's child on Windows and macOS, stood in for",
    "app/io/test_xml_references.py": "VTK XML files naming other files, through the mesh readers",
    "app/qt/test_accessibility.py": "a screen reader's names, Tab order, announcements",
    "app/qt/test_handles_and_picking.py": "the scene's handles and picking, driven in the window",
    "app/qt/test_hostile_open.py": "File > Open with hostile lessons: documents and dialogs",
    "app/qt/test_keys_and_views.py": "the window's keys, camera views, undo keys and blanking",
    "app/qt/test_model_road.py": "a model's one road from the loader to every view of the window",
    "app/qt/test_scene_labels.py": "the scene's labels as drawn in the window",
    "app/scene/test_angles_and_labels.py": "angles drawn by the scene and labels laid out after it",
    "app/scene/test_colour_blind_safe.py": "the scene's colours as rendered, through colour_vision",
    "app/scene/test_scene_size.py": "every module and class of app/scene/ within its size",
    "app/scene/test_images.py": "image regression of whole rendered scenes",
    "freerot/test_function_lengths.py": "every function of the library stays short",
    "freerot/test_numbers.py": "exact numbers (NaN, 2π, quarter turns) on every path",
    "freerot/test_properties.py": "properties of every rotation, over the public functions",
    "freerot/test_scipy_reference.py": "the public functions against scipy's Rotation",
}


def names_a_module(package: Path, name: str) -> bool:
    """Whether ``test_<name>.py`` in the mirror of ``package`` names something in it."""
    candidates = (f"{name}.py", f"_{name}.py", name, f"__{name}__.py")
    return any((package / candidate).exists() for candidate in candidates)


def misplaced_tests(tests: Path, root: Path, cross_module: dict[str, str]) -> list[str]:
    """The test files under ``tests`` that name nothing in the package their folder mirrors."""
    misplaced = []
    for path in sorted(tests.rglob("test_*.py")):
        relative = path.relative_to(tests)
        if relative.parts[0] not in MIRRORED or relative.as_posix() in cross_module:
            continue
        package = root / relative.parent
        if not (package / "__init__.py").exists():
            misplaced.append(f"{relative}: expected a package {relative.parent}/, got none")
        elif not names_a_module(package, path.stem.removeprefix("test_")):
            misplaced.append(
                f"{relative}: expected a module {relative.parent}/{path.stem[5:]}.py, got none"
            )
    return misplaced


def test_each_test_file_names_a_module_of_the_package_its_folder_mirrors():
    misplaced = misplaced_tests(TESTS, ROOT, CROSS_MODULE)
    assert not misplaced, (
        "move each to the folder of its module, or list it in CROSS_MODULE with why:\n"
        + "\n".join(misplaced)
    )


def test_each_cross_module_test_file_exists_and_names_no_single_module():
    stale = []
    for name in CROSS_MODULE:
        path = TESTS / name
        if not path.exists():
            stale.append(f"{name}: listed, but there is no such test file")
        elif names_a_module(ROOT / path.parent.relative_to(TESTS), path.stem[5:]):
            stale.append(f"{name}: names a module of its folder; no need to list it")
    assert not stale, "\n".join(stale)


def test_a_misplaced_test_file_is_found(tmp_path):
    package = tmp_path / "app" / "qt" / "widgets"
    package.mkdir(parents=True)
    (package / "__init__.py").write_text("")
    (package / "steps_panel.py").write_text("")
    mirror = tmp_path / "tests" / "app" / "qt"
    (mirror / "widgets").mkdir(parents=True)
    (mirror / "widgets" / "test_steps_panel.py").write_text("")
    (mirror / "test_steps_panel.py").write_text("")
    (tmp_path / "tests" / "app" / "gone").mkdir()
    (tmp_path / "tests" / "app" / "gone" / "test_old.py").write_text("")
    (tmp_path / "app" / "__init__.py").write_text("")
    (tmp_path / "app" / "qt" / "__init__.py").write_text("")
    found = misplaced_tests(tmp_path / "tests", tmp_path, {})
    assert found == [
        "app/gone/test_old.py: expected a package app/gone/, got none",
        "app/qt/test_steps_panel.py: expected a module app/qt/steps_panel.py, got none",
    ]
