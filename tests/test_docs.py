"""The user guide refers only to what exists, and its examples run as written.

Every page is README.md, CHANGELOG.md or docs/*.md. Every relative link must
lead to a file or folder of the repository (and a ``#part`` to a heading of
that page); every line of a fenced ``sh`` block must be a command whose make
target, ``freerot`` subcommand and flags, script, module, package extra or
environment variable exists; every fenced ``python`` block runs.
"""

from __future__ import annotations

import argparse
import ast
import contextlib
import functools
import importlib.metadata
import importlib.util
import io
import pathlib
import re
import shlex
import subprocess
import sys

import pytest

from app import cli

ROOT = pathlib.Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"
PAGES = [ROOT / "README.md", ROOT / "CHANGELOG.md", *sorted(DOCS.glob("*.md"))]
README_MOST_LINES = 200

_FENCE = re.compile(r"^```(\w*)\n(.*?)^```", flags=re.M | re.S)
_LINK = re.compile(r"!?\[(?:[^\]]*)\]\(([^)\s]+)\)")
_INLINE_CODE = re.compile(r"`[^`\n]*`")
_HEADING = re.compile(r"^#{1,6} +(.+?) *$", flags=re.M)
_ENV_ASSIGNMENT = re.compile(r"^([A-Z_][A-Z0-9_]*)=")
_PYTHONS = {"python", "python3", "py", ".venv/bin/python"}


def fenced(page: pathlib.Path, language: str) -> list[str]:
    """The bodies of the page's fenced blocks in ``language``."""
    text = page.read_text(encoding="utf-8")
    return [body for lang, body in _FENCE.findall(text) if lang == language]


def prose(text: str) -> str:
    """``text`` without its fenced blocks and inline code, where a link is only text."""
    return _INLINE_CODE.sub("", _FENCE.sub("", text))


def slug(heading: str) -> str:
    """The anchor GitHub gives a heading: lower case, no punctuation, hyphens for spaces."""
    text = _INLINE_CODE.sub(lambda code: code[0].strip("`"), heading).lower()
    return re.sub(r"[^\w\- ]", "", text).replace(" ", "-")


def anchors(page: pathlib.Path) -> set[str]:
    """The anchors of a page's headings."""
    text = _FENCE.sub("", page.read_text(encoding="utf-8"))
    return {slug(heading) for heading in _HEADING.findall(text)}


def link_problems(page: pathlib.Path) -> list[str]:
    """What is wrong with each relative link of a page: a missing file or heading."""
    problems = []
    for target in _LINK.findall(prose(page.read_text(encoding="utf-8"))):
        if re.match(r"^[a-z]+:", target):  # https:, mailto:
            continue
        path_part, _, anchor = target.partition("#")
        destination = (page.parent / path_part).resolve() if path_part else page
        if not destination.exists():
            problems.append(f"{page.name}: {target}: no such file")
        elif anchor and destination.suffix == ".md" and anchor not in anchors(destination):
            problems.append(f"{page.name}: {target}: no heading #{anchor} in {destination.name}")
    return problems


def commands(page: pathlib.Path) -> list[list[str]]:
    """The command lines of a page's ``sh`` blocks, each split as the shell would."""
    lines = []
    for body in fenced(page, "sh"):
        for line in body.replace("\\\n", " ").splitlines():
            words = shlex.split(line, comments=True)
            if words:
                lines.append(words)
    return lines


@functools.cache
def make_targets() -> frozenset[str]:
    text = (ROOT / "Makefile").read_text(encoding="utf-8")
    return frozenset(re.findall(r"^([\w.-]+):", text, flags=re.M))


@functools.cache
def extras() -> frozenset[str]:
    return frozenset(importlib.metadata.metadata("freerot").get_all("Provides-Extra") or ())


@functools.cache
def system_packages() -> frozenset[str]:
    return frozenset((ROOT / "scripts" / "system-deps.sh").read_text(encoding="utf-8").split())


@functools.cache
def pytest_help() -> str:
    result = subprocess.run(
        [sys.executable, "-m", "pytest", "--help"],
        capture_output=True,
        text=True,
        cwd=ROOT,
        check=True,
    )
    return result.stdout


def environment_problem(name: str) -> str | None:
    """Whether freerot reads an environment variable of that name."""
    quoted = re.compile(rf"[\"'`]{name}[\"'`=]")
    for source in (*ROOT.glob("app/**/*.py"), *ROOT.glob("freerot/**/*.py")):
        if quoted.search(source.read_text(encoding="utf-8")):
            return None
    return f"{name}: no such environment variable in app/ or freerot/"


def parse_problem(parser: argparse.ArgumentParser, words: list[str]) -> str | None:
    """Whether a parser refuses the words, and what it said."""
    errors = io.StringIO()
    try:
        with contextlib.redirect_stderr(errors), contextlib.redirect_stdout(io.StringIO()):
            parser.parse_args(words)
    except cli.UsageError as error:
        return str(error)
    except SystemExit as stop:
        if stop.code:
            return errors.getvalue().strip().splitlines()[-1]
    return None


def freerot_problem(words: list[str]) -> str | None:
    """Whether ``freerot WORDS`` is a subcommand with its flags, or the app with a lesson."""
    if not words or words == ["--version"]:
        return None
    if words[0] in {"matrix", "steps", "render", "animate", "export-html", "quiz", "-h", "--help"}:
        return parse_problem(cli.build_parser(), cli._joined_values(words))
    if len(words) == 1 and words[0].endswith(".json"):
        return None
    return f"freerot {' '.join(words)}: neither a subcommand nor a lesson"


def pip_problem(words: list[str]) -> str | None:
    """Whether ``pip install`` names freerot with extras it has."""
    if words[:1] != ["install"]:
        return f"pip {' '.join(words)}: only 'pip install' is expected"
    for requirement in words[1:]:
        match = re.fullmatch(r"freerot(?:\[([\w,]+)\])?", requirement)
        if match is None:
            return f"pip install {requirement}: not freerot"
        unknown = set((match[1] or "").split(",")) - {""} - extras()
        if unknown:
            return f"pip install {requirement}: no such extra {sorted(unknown)}"
    return None


def python_problem(words: list[str]) -> str | None:
    """Whether ``python WORDS`` runs a module, a script or code that exists."""
    if words[:1] == ["-c"]:
        ast.parse(words[1])
        return None
    if words[:1] == ["-m"]:
        module, arguments = words[1], words[2:]
        if module in {"freerot", "app"}:
            return freerot_problem(arguments)
        if module == "pip":
            return pip_problem(arguments)
        if module == "benchmarks.run_all":
            # Imported only here: the benchmarks import scipy and their peers.
            from benchmarks import run_all

            return parse_problem(run_all.build_parser(), arguments)
        if importlib.util.find_spec(module) is None:
            return f"python -m {module}: no such module"
        if module == "pytest":
            return pytest_problem(arguments)
        return None
    return path_problem(words[0])


def pytest_problem(words: list[str]) -> str | None:
    """Whether each path and flag given to pytest exists."""
    for word in words:
        if word.startswith("-"):
            if not re.search(rf"(^|[ ,]){re.escape(word.split('=')[0])}\b", pytest_help(), re.M):
                return f"pytest {word}: no such option"
        elif problem := path_problem(word.split("::")[0]):
            return problem
    return None


def make_problem(words: list[str]) -> str | None:
    """Whether each target is the Makefile's and each ``NAME=value`` a variable it reads."""
    if missing := [word for word in words if "=" not in word and word not in make_targets()]:
        return f"make {' '.join(missing)}: no such target in the Makefile"
    text = (ROOT / "Makefile").read_text(encoding="utf-8")
    names = [word.partition("=")[0] for word in words if "=" in word]
    if unread := [name for name in names if f"$({name})" not in text]:
        return f"make {' '.join(unread)}: the Makefile reads no such variable"
    return None


def path_problem(path: str) -> str | None:
    return None if (ROOT / path).exists() else f"{path}: no such file"


def command_problem(words: list[str]) -> str | None:
    """What is wrong with one documented command, or None when all it names exists."""
    while words and (assignment := _ENV_ASSIGNMENT.match(words[0])):
        if problem := environment_problem(assignment[1]):
            return problem
        words = words[1:]
    program, arguments = words[0], words[1:]
    if program == "make":
        return make_problem(arguments)
    if program == "freerot":
        return freerot_problem(arguments)
    if program in {"pip", "pip3"}:
        return pip_problem(arguments)
    if program in _PYTHONS:
        return (path_problem(program) if "/" in program else None) or python_problem(arguments)
    if program == "scripts/headless":
        return path_problem(program) or command_problem(arguments)
    if program == "bash":
        return path_problem(arguments[0])
    if program == "sudo" and arguments[:2] == ["apt-get", "install"]:
        if unlisted := set(arguments[2:]) - system_packages():
            return f"apt-get install {sorted(unlisted)}: not in scripts/system-deps.sh"
        return None
    if program.startswith("scripts/"):
        return path_problem(program)
    return f"{program}: not a command the guide knows how to check"


def test_readme_is_short():
    lines = (ROOT / "README.md").read_text(encoding="utf-8").splitlines()
    assert len(lines) <= README_MOST_LINES, f"expected at most 200 lines, got {len(lines)}"


@pytest.mark.parametrize("page", PAGES, ids=lambda page: page.name)
def test_every_relative_link_leads_somewhere(page):
    assert link_problems(page) == []


@pytest.mark.parametrize("page", PAGES, ids=lambda page: page.name)
def test_every_command_names_what_exists(page):
    problems = [problem for words in commands(page) if (problem := command_problem(words))]
    assert problems == []


@pytest.mark.parametrize("page", PAGES, ids=lambda page: page.name)
def test_every_python_example_runs(page):
    for block in fenced(page, "python"):
        with contextlib.redirect_stdout(io.StringIO()):
            exec(block, {})


@pytest.mark.parametrize("page", PAGES, ids=lambda page: page.name)
def test_every_shown_freerot_output_is_what_it_prints(page):
    for block in fenced(page, "text"):
        first, *shown = block.splitlines()
        if not first.startswith("$ freerot "):
            continue
        printed = io.StringIO()
        with contextlib.redirect_stdout(printed), contextlib.redirect_stderr(printed):
            cli.main(shlex.split(first)[2:])
        assert printed.getvalue().splitlines() == shown


def test_every_picture_in_docs_is_shown():
    linked = {
        (page.parent / target.partition("#")[0]).resolve()
        for page in PAGES
        for target in _LINK.findall(prose(page.read_text(encoding="utf-8")))
    }
    pictures = [path for path in DOCS.iterdir() if path.suffix != ".md"]
    assert [path.name for path in pictures if path.resolve() not in linked] == []


def test_a_wrong_command_or_link_is_caught(tmp_path):
    wrong = [
        ["make", "no-such-target"],
        ["make", "bench", "QUIK=1"],
        ["freerot", "matrix", "--angle", "30", "--no-such-flag"],
        ["freerot", "steps", "--angle", "30", "--method", "closed_form"],
        ["freerot", "no-such-subcommand", "--angle", "30"],
        ["pip", "install", "freerot[no-such-extra]"],
        ["scripts/no-such-script.sh"],
        ["python", "scripts/no-such-script.py"],
        ["python", "-m", "benchmarks.run_all", "--no-such-flag"],
        ["scripts/headless", ".venv/bin/python", "-m", "pytest", "tests/no_such_test.py"],
        ["NO_SUCH_FREEROT_VARIABLE=1", "freerot"],
        ["sudo", "apt-get", "install", "no-such-package"],
        ["curl", "https://example.org"],
    ]
    assert [words for words in wrong if command_problem(words) is None] == []
    page = tmp_path / "page.md"
    page.write_text("[a](missing.md) [b](#no-such-heading)\n\n# A heading\n", encoding="utf-8")
    assert len(link_problems(page)) == 2


def test_architecture_names_every_module():
    # A new module with no row in "Where each thing lives" is one the guide never mentions.
    page = DOCS / "architecture.md"
    linked = {
        (page.parent / target.partition("#")[0]).resolve()
        for target in _LINK.findall(prose(page.read_text(encoding="utf-8")))
    }
    modules = [
        path
        for folder in ("app", "freerot")
        for path in sorted((ROOT / folder).rglob("*.py"))
        if path.name != "__init__.py"
    ]
    assert [str(path.relative_to(ROOT)) for path in modules if path not in linked] == []
