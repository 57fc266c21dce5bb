"""The one number formatter: no rounding noise, no negative zero, and nobody else's format specs."""

import ast
import re
from pathlib import Path

import pytest

from app.core import formatting
from app.core.formatting import TRUE_MINUS, in_eps, number, shortest

APP = Path(__file__).resolve().parents[3] / "app"


@pytest.mark.parametrize(
    ("value", "decimals", "significant", "shown"),
    [
        (-0.0, 4, None, "0.0000"),
        (-5.551115123125783e-17, 4, None, "0.0000"),
        (-0.00004, 4, None, "0.0000"),
        (-0.00005001, 4, None, "−0.0001"),
        (-0.0, None, None, "0.0"),
        (-0.0, None, 3, "0"),
        (-0.0004, None, 1, "−0.0004"),
        (-0.00001, 1, None, "0.0"),
        (12345.678, None, 4, "1.235e+04"),
    ],
)
def test_a_number_that_rounds_to_zero_is_shown_as_zero_never_minus_zero(
    value, decimals, significant, shown
):
    assert number(value, decimals, minus=TRUE_MINUS, significant=significant) == shown


def test_the_shortest_text_reads_back_as_the_same_float():
    assert [shortest(v) for v in (1e-9, 0.1, 2.0, -0.0, -0.30000000000000004)] == [
        "1e−9",
        "0.1",
        "2",
        "0",
        "−0.30000000000000004",
    ]
    for value in (1e-9, 2.0, -0.30000000000000004, 1.5e-300, 6.02e23):
        assert float(shortest(value, minus="-")) == value


def test_a_small_error_is_shown_in_units_of_machine_epsilon():
    assert in_eps(2.220446049250313e-16) == "2.2e−16 (1.0 ε)"
    assert in_eps(0.0) == "0 (0.0 ε)"


def _format_specs_with_precision(path: Path) -> list[str]:
    """The f-string fields of a file that format a float themselves, such as ``{x:.4f}``."""
    found = []
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.FormattedValue) and node.format_spec is not None:
            spec = ast.unparse(node.format_spec)
            if re.search(r"\.\d*[efgEFG%]|\.\{", spec):
                found.append(f"{path.relative_to(APP.parent)}:{node.lineno}: {spec}")
    return found


def test_every_number_the_app_shows_goes_through_the_one_formatter():
    found = [
        spec
        for path in sorted(APP.rglob("*.py"))
        if path != Path(formatting.__file__)
        for spec in _format_specs_with_precision(path)
    ]
    assert not found, "format numbers with app.core.formatting.number:\n" + "\n".join(found)
