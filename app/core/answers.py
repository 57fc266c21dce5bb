"""What an exercise asks for and how a typed answer is read. No Qt.

A :class:`Blank` is one number an exercise asks for, with its tolerance and
the values common slips give; :func:`parse_number` reads what a student typed
(``0.5``, ``√3/2``, ``cos(60°)``) and nothing else. Practice
(:mod:`app.core.practice`) and the paper run backwards
(:mod:`app.core.backwards`) both build on them.
"""

from __future__ import annotations

import ast
import math
import operator
import re
import unicodedata
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from app.core.safe_read import printable

#: A common slip: the value it gives, and what to say of it.
Slip = tuple[float, str]


@dataclass(frozen=True)
class Blank:
    """One number an exercise asks for, and how close an answer must be.

    Attributes
    ----------
    name : str
        Such as ``"r23"`` or ``"α"``.
    value : float
        The answer.
    tolerance : float
        An answer within ±``tolerance`` of ``value`` is right.
    decimals : int
        The decimals an answer key shows: enough that the shown value is well within the tolerance.
    unit : str
        ``"°"`` for an angle, else empty.
    source : str
        The formula the value comes from, such as formula (3)'s term for an entry of R.
    slips : tuple of (float, str)
        The values common slips give, each with what to say of it.
    """

    name: str
    value: float
    tolerance: float
    decimals: int
    unit: str = ""
    source: str = ""
    slips: tuple[Slip, ...] = ()


_OPERATORS: dict[type, Callable[..., float]] = {
    ast.Add: operator.add,
    ast.Sub: operator.sub,
    ast.Mult: operator.mul,
    ast.Div: operator.truediv,
    ast.Pow: operator.pow,
    ast.USub: operator.neg,
    ast.UAdd: operator.pos,
}
_FUNCTIONS: dict[str, Callable[[float], float]] = {
    "sqrt": math.sqrt,
    "sin": math.sin,
    "cos": math.cos,
    "tan": math.tan,
}
#: The name ``°`` becomes: one degree in radians. Not a name a student would type.
_DEGREE = "__degree__"
_CONSTANTS = {"pi": math.pi, _DEGREE: math.pi / 180.0}
#: Typed symbols and what they mean in Python's arithmetic, after NFKC normalisation.
_SYMBOLS = {
    "−": "-",
    "–": "-",
    "×": "*",
    "·": "*",
    "⋅": "*",
    "÷": "/",
    "⁄": "/",
    "^": "**",
    "π": "pi",
}
#: Superscripts, replaced before NFKC would turn ``3²`` into ``32``.
_POWERS = {"²": "**2", "³": "**3"}
_VULGAR = re.compile("[\u00bc-\u00be\u2150-\u215e]")
_DECIMAL_COMMA = re.compile(r"(?<=\d),(?=\d)")

#: The longest answer read, in characters as typed: a formula for one entry is far shorter,
#: and the cap comes before any other work so that a pasted page is refused at once.
ANSWER_LIMIT = 100

#: What the fields say about what may be typed.
INPUT_HELP = (
    "sin, cos and tan take radians, as in cos(pi/6); write ° or deg for degrees, as in "
    "cos(30°) or cos(30deg). pi and π are both known."
)


def _number_end(text: str, start: int) -> int:
    """Where the number that starts at ``start`` ends (``start`` itself if none does).

    A number is digits with an optional point and more digits, or a point and digits.
    """
    end = start
    while end < len(text) and text[end].isdecimal():
        end += 1
    if end < len(text) and text[end] == "." and (end > start or _is_digit(text, end + 1)):
        end += 1
        while end < len(text) and text[end].isdecimal():
            end += 1
    return end


def _is_digit(text: str, index: int) -> bool:
    return index < len(text) and text[index].isdecimal()


def _after_spaces(text: str, index: int) -> int:
    while index < len(text) and text[index].isspace():
        index += 1
    return index


def _degree_sign_end(text: str, index: int) -> int:
    """Where a degree sign at ``index``, ``°`` or ``deg`` (not ``degree``), ends; else ``index``."""
    if text.startswith("°", index):
        return index + 1
    end = index + 3
    if text.startswith("deg", index) and not (end < len(text) and text[end].isalnum()):
        return end
    return index


def _degrees_and_roots(text: str) -> str:
    """``30°`` and ``30deg`` as ``(30*°)``, ``(…)°`` as ``(…)*°`` and ``√3`` as ``sqrt(3)``.

    One scan from left to right, each character looked at a bounded number
    of times: regular expressions for the same work backtracked over a long
    run of digits, in time that grew with its square.
    """
    pieces = []
    index = 0
    while index < len(text):
        character = text[index]
        end = _number_end(text, index)
        if end > index:
            degree = _after_spaces(text, end)
            sign_end = _degree_sign_end(text, degree)
            if sign_end > degree:
                pieces.append(f"({text[index:end]}*{_DEGREE})")
                index = sign_end
            else:
                pieces.append(text[index:end])
                index = end
            continue
        # Only ")" and "√" look past the spaces after them (a number does above), so a
        # run of spaces is looked over once ahead and once in passing.
        after = _after_spaces(text, index + 1) if character in ")√" else index + 1
        if character == ")" and _degree_sign_end(text, after) > after:
            pieces.append(f")*{_DEGREE}")
            index = _degree_sign_end(text, after)
        elif character == "√":
            if (pieces and pieces[-1][-1:].isdecimal()) or pieces[-1:] == [")"]:
                pieces.append("*")  # 2√3, as a teacher writes it, is 2·√3
            root_end = _number_end(text, after)
            degree = _after_spaces(text, root_end)
            if root_end > after and _degree_sign_end(text, degree) == degree:
                # √3 is sqrt(3); √30° is left to the number, as sqrt(30°).
                pieces.append(f"sqrt({text[after:root_end]})")
                index = root_end
            else:
                pieces.append("sqrt")
                index += 1
        else:
            pieces.append(character)
            index += 1
    return "".join(pieces)


def reading_tables() -> dict[str, Any]:
    """The tables :func:`normalised` reads with, for a port of it such as the web page's.

    Returns
    -------
    tables : dict
        ``symbols`` and ``powers``, pairs of (typed, meant) in the order they are
        replaced; ``vulgar``, each vulgar fraction with the number it becomes, as
        its ``repr``; ``degree``, the name ``°`` becomes.
    """
    fractions = (chr(code) for code in [*range(0xBC, 0xBF), *range(0x2150, 0x215F)])
    return {
        "symbols": [list(pair) for pair in _SYMBOLS.items()],
        "powers": [list(pair) for pair in _POWERS.items()],
        "vulgar": {
            character: repr(unicodedata.numeric(character))
            for character in fractions
            if _VULGAR.fullmatch(character)
        },
        "degree": _DEGREE,
    }


def normalised(text: str, degrees: bool = False) -> str:
    """What a student typed, as the arithmetic the parser reads.

    Input from any keyboard is read: NFKC normalisation turns full-width
    digits and brackets (``１/２``, ``sqrt（3）``) into ASCII, ``½`` and ``⅓``
    become fractions, ``√3`` a square root, ``°`` a degree in radians, and one
    decimal comma between digits (``0,5``) a point.

    Parameters
    ----------
    text : str
        At most :data:`ANSWER_LIMIT` characters, which :func:`parse_number` checks first.
    degrees : bool
        Whether the answer itself is in degrees, so that a final ``°`` is its unit.
    """
    for superscript, power in _POWERS.items():
        text = text.replace(superscript, power)
    text = _VULGAR.sub(lambda match: f"({unicodedata.numeric(match.group())!r})", text)
    text = unicodedata.normalize("NFKC", text).strip()
    for symbol, meaning in _SYMBOLS.items():
        text = text.replace(symbol, meaning)
    if text.count(",") == 1:
        text = _DECIMAL_COMMA.sub(".", text)
    if degrees and text.endswith("°"):
        text = text[:-1].rstrip()
    elif degrees and text.endswith("deg"):
        text = text[:-3].rstrip()
    return _degrees_and_roots(text)


def parse_number(
    text: str, name: str, examples: str = "0.5, 1/2 or sqrt(3)/2", degrees: bool = False
) -> float:
    """Read a typed answer: a number or a small expression.

    ``0.5``, ``0,5``, ``−1/2``, ``½``, ``sqrt(3)/2``, ``√3/2``, ``1/√2``,
    ``cos(pi/3)`` (radians), ``cos(60°)`` and ``2/3 - 1/9`` are all accepted,
    as are their full-width forms; nothing else is evaluated.

    Parameters
    ----------
    text : str
    name : str
        The entry, for the message.
    examples : str
        What the message suggests.
    degrees : bool
        Whether the answer is an angle in degrees, which may end in ``°``.

    Raises
    ------
    ValueError
        Naming the entry and quoting at most 80 characters of what was typed.
    """
    typed = text.strip()
    if len(typed) > ANSWER_LIMIT:
        raise ValueError(
            f"{name}: expected a number of at most {ANSWER_LIMIT} characters, "
            f"got {len(typed)} characters"
        )
    cleaned = normalised(typed, degrees)
    if not cleaned:
        raise ValueError(f"{name}: expected a number, got nothing")
    expected = f"{name}: expected a number such as {examples}, got {printable(repr(typed))}"
    try:
        tree = ast.parse(cleaned, mode="eval")
        value = _evaluate(tree.body)
    except (SyntaxError, ValueError, TypeError, ZeroDivisionError, OverflowError):
        raise ValueError(expected) from None
    if not math.isfinite(value):
        raise ValueError(expected)
    return value


def _evaluate(node: ast.expr) -> float:
    if isinstance(node, ast.Constant) and isinstance(node.value, (int, float)):
        if isinstance(node.value, bool):
            raise ValueError("not a number")
        return float(node.value)
    if isinstance(node, ast.Name) and node.id in _CONSTANTS:
        return _CONSTANTS[node.id]
    if isinstance(node, ast.UnaryOp) and type(node.op) in _OPERATORS:
        return _OPERATORS[type(node.op)](_evaluate(node.operand))
    if isinstance(node, ast.BinOp) and type(node.op) in _OPERATORS:
        left, right = _evaluate(node.left), _evaluate(node.right)
        if isinstance(node.op, ast.Pow) and abs(right) > 8:
            raise ValueError("power too large")
        return float(_OPERATORS[type(node.op)](left, right))
    if (
        isinstance(node, ast.Call)
        and isinstance(node.func, ast.Name)
        and node.func.id in _FUNCTIONS
        and len(node.args) == 1
        and not node.keywords
    ):
        return _FUNCTIONS[node.func.id](_evaluate(node.args[0]))
    raise ValueError("not a number")


def degrees_meant(text: str) -> tuple[float, str] | None:
    """What ``text`` is worth if each sine, cosine or tangent of a bare number meant degrees.

    ``cos(30)`` is the cosine of 30 radians; a student who typed it most often
    meant 30°.

    Returns
    -------
    value, first : (float, str) or None
        The value so read and the first such number as typed, such as ``"30"``;
        None when the text has no trigonometric function of a bare number, or
        is not an answer at all.
    """
    typed = text.strip()
    if len(typed) > ANSWER_LIMIT:
        return None
    try:
        tree = ast.parse(normalised(typed), mode="eval")
    except SyntaxError:
        return None
    bare = []
    for node in ast.walk(tree):
        if (
            isinstance(node, ast.Call)
            and isinstance(node.func, ast.Name)
            and node.func.id in ("sin", "cos", "tan")
            and len(node.args) == 1
            and _is_bare_number(node.args[0])
        ):
            bare.append(ast.unparse(node.args[0]))
            node.args = [ast.BinOp(node.args[0], ast.Mult(), ast.Name(_DEGREE, ast.Load()))]
    if not bare:
        return None
    try:
        value = _evaluate(tree.body)
    except (ValueError, TypeError, ZeroDivisionError, OverflowError):
        return None
    return (value, bare[0]) if math.isfinite(value) else None


def _is_bare_number(node: ast.expr) -> bool:
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
        node = node.operand
    return (
        isinstance(node, ast.Constant)
        and isinstance(node.value, (int, float))
        and not isinstance(node.value, bool)
    )
