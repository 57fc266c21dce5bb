"""Beyond the paper: two turns made one, and a matrix read back as an axis. No Qt.

Chasles: every rigid motion is a turn about one line and a slide along it.
Two turns about parallel axes make one turn (or, when their angles cancel,
a translation); about skew axes, a screw with a slide.
"""

from __future__ import annotations

import json
import math
import re
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

import freerot as fr
from app.core import formatting
from app.core.answers import parse_number
from app.core.safe_read import printable

FloatArray = NDArray[np.float64]

#: A slide below this, relative to the motion's size, is shown as none.
SLIDE_TOLERANCE = 1e-9


@dataclass(frozen=True)
class ScrewReading:
    """A rigid motion read as a screw, in the app's words.

    Attributes
    ----------
    matrix : ndarray, shape (4, 4)
    screw : freerot.Screw
    kind : str
        "identity", "translation", "rotation" or "screw".
    """

    matrix: FloatArray
    screw: fr.Screw

    @property
    def angle_degrees(self) -> float:
        """θ in degrees, in [0, 180]."""
        return math.degrees(self.screw.angle)

    @property
    def kind(self) -> str:
        """What the motion is: no motion, a translation, a turn, or a screw."""
        scale = max(1.0, float(np.max(np.abs(self.matrix[:3, 3]))))
        sliding = abs(self.screw.slide) > SLIDE_TOLERANCE * scale
        if self.screw.angle == 0.0:
            return "translation" if sliding else "identity"
        return "screw" if sliding else "rotation"

    def summary(self) -> str:
        """One or two sentences on what the motion is."""
        axis = self.screw.axis
        point, direction = _vector(axis.point), _vector(axis.direction)
        slide = _number(self.screw.slide)
        if self.kind == "identity":
            return "No motion at all: the identity. Every point stays; any line is an axis."
        if self.kind == "translation":
            return (
                f"A pure translation by {slide} along {direction}: no point stays, and "
                "there is no axis of rotation."
            )
        turn = (
            f"A turn by θ = {_number(self.angle_degrees)}° about the line through "
            f"u = {point} (its point nearest the origin) along c = {direction}"
        )
        if self.kind == "rotation":
            return turn + ", with no slide: a rotation, as in the paper."
        return turn + f", and a slide of {slide} along c: a screw motion."


def read_motion(matrix: FloatArray) -> ScrewReading:
    """Read a 4x4 rigid motion as a screw.

    Raises
    ------
    freerot.NotRigidMotionError
        When the matrix is not a rigid motion, naming why.
    """
    array = np.asarray(matrix, dtype=np.float64)
    return ScrewReading(array, fr.screw_from_matrix(array))


@dataclass(frozen=True)
class TwoTurns:
    """The first turn, then the second, and their product as one motion.

    Attributes
    ----------
    first, second : ndarray, shape (4, 4)
        The matrices of the two turns.
    product : ScrewReading
        M = second · first: the first turn is applied first.
    """

    first: FloatArray
    second: FloatArray
    product: ScrewReading


def two_turns(
    first_axis: fr.Axis, first_degrees: float, second_axis: fr.Axis, second_degrees: float
) -> TwoTurns:
    """The product of two turns, first about ``first_axis`` and then about ``second_axis``."""
    first = fr.transform_about_axis(first_axis, first_degrees, degrees=True)
    second = fr.transform_about_axis(second_axis, second_degrees, degrees=True)
    return TwoTurns(first, second, read_motion(second @ first))


def parse_motion(matrix_text: str, translation_text: str = "") -> FloatArray:
    """A 4x4 rigid motion from pasted or typed numbers.

    Parameters
    ----------
    matrix_text : str
        16 numbers (a 4x4 matrix, row by row) or 9 (a 3x3 R), separated by
        spaces, commas, semicolons, brackets or new lines, as numpy, MATLAB or
        a spreadsheet print them; or any of ``freerot matrix``'s outputs (text,
        NumPy, LaTeX, JSON), from which M is taken, or R and t.
    translation_text : str
        With a 3x3 R, the 3 numbers of t; empty for none.

    Returns
    -------
    M : ndarray, shape (4, 4)
        Not yet checked for being rigid: :func:`read_motion` does that.

    Raises
    ------
    ValueError
        For text that is not numbers, or the wrong count of them.
    """
    numbers, shift = _matrix_and_shift(matrix_text)
    if translation_text.strip():
        if shift:
            raise ValueError("t: expected it in the matrix's text or in its field, got both")
        shift = _numbers(translation_text, "t")
    matrix = np.eye(4)
    if len(numbers) == 16:
        if shift:
            raise ValueError(f"t: expected none with a 4x4 matrix, got {len(shift)} numbers")
        return np.array(numbers, dtype=np.float64).reshape(4, 4)
    if len(numbers) == 12 and not shift:
        # A 3x4 [R | t], as printed without the bottom row.
        matrix[:3, :] = np.array(numbers).reshape(3, 4)
        return matrix
    if len(numbers) != 9:
        raise ValueError(
            "matrix: expected 16 numbers (4x4), 12 (3x4, R beside t) or 9 (3x3 R), "
            f"got {len(numbers)}"
        )
    if shift and len(shift) != 3:
        raise ValueError(f"t: expected 3 numbers, got {len(shift)}")
    matrix[:3, :3] = np.array(numbers).reshape(3, 3)
    if shift:
        matrix[:3, 3] = shift
    return matrix


#: What a matrix is named in freerot's outputs, numpy's and MATLAB's: the whole motion first.
_MOTION_NAMES = ("M", "matrix")
_ROTATION_NAMES = ("R", "rotation")
_SHIFT_NAMES = ("t", "translation")
#: A line that names what follows: "M =", "R (3x3):", "t = u − R·u:", "ans =".
_LABEL = re.compile(r"^[ \t]*([A-Za-z]\w{0,30})[ \t]*(?:\(\d+x\d+\))?[ \t]*[=:]")
#: Comment lines: freerot's header in the NumPy (#) and LaTeX (%) outputs.
_COMMENT = re.compile(r"^[ \t]*[#%].*$", re.MULTILINE)
#: Words around the numbers in numpy's, LaTeX's and MATLAB's text.
_WRAPPERS = re.compile(
    r"\\(?:begin|end)\{[a-zA-Z*]{1,20}\}|\\\\|&|\b(?:np\.|numpy\.)?(?:as)?array\b"
    r"|\b(?:np\.|numpy\.)?float(?:64|32)\b"
    r"|dtype[ \t]*=[ \t]*\w{1,20}|\.\.\.|\\(?:left|right)\b"
)
#: MATLAB's common factor, as in "1.0e+03 *" above the columns.
_FACTOR = re.compile(r"(\d(?:\.\d{1,20})?e[+-]?\d{1,3})[ \t]*\*")


def _matrix_and_shift(text: str) -> tuple[list[float], list[float]]:
    """The matrix's numbers and, where the text gives it apart, t's."""
    text = text.replace("−", "-")
    if text.lstrip().startswith("{"):
        return _from_json(text)
    sections = _sections(_COMMENT.sub("", text))
    named = {name: body for name, body in sections.items() if name}
    for name in _MOTION_NAMES:
        if name in named:
            return _numbers(named[name], "matrix"), []
    for name in _ROTATION_NAMES:
        if name in named:
            shift = next((named[n] for n in _SHIFT_NAMES if n in named), "")
            return _numbers(named[name], "matrix"), _numbers(shift, "t") if shift else []
    bodies = [body for body in sections.values() if body.strip()]
    if len(bodies) > 1:
        listed = ", ".join(name or "(unnamed)" for name in sections if sections[name].strip())
        raise ValueError(f"matrix: expected one matrix, got several: {listed}")
    return _numbers(bodies[0] if bodies else "", "matrix"), []


def _sections(text: str) -> dict[str, str]:
    """The text's parts by the name on the line that starts each ("" before any name)."""
    sections: dict[str, list[str]] = {"": []}
    current = ""
    for line in text.splitlines():
        label = _LABEL.match(line)
        if label is None:
            sections[current].append(line)
            continue
        current = label.group(1)
        rest = line[label.end() :]
        # "t = u − R·u:" names t and says what it is; the numbers follow on the next line.
        sections.setdefault(current, []).append("" if rest.rstrip().endswith(":") else rest)
    return {name: "\n".join(lines) for name, lines in sections.items()}


def _from_json(text: str) -> tuple[list[float], list[float]]:
    try:
        document = json.loads(text)
    except ValueError:
        raise ValueError(
            "matrix: expected JSON such as freerot matrix --format json writes, "
            "got text that is not JSON"
        ) from None
    if not isinstance(document, dict):
        raise ValueError("matrix: expected a JSON object, got another JSON value")
    for name in _MOTION_NAMES:
        if name in document:
            return _numbers(json.dumps(document[name]), "matrix"), []
    for name in _ROTATION_NAMES:
        if name in document:
            shift: object = next((document[n] for n in _SHIFT_NAMES if n in document), [])
            return _numbers(json.dumps(document[name]), "matrix"), _numbers(json.dumps(shift), "t")
    keys = printable(", ".join(sorted(str(key) for key in document)) or "none")
    raise ValueError(f'matrix: expected a key "matrix" or "rotation", got {keys}')


_SEPARATORS = re.compile(r"[\s,;\[\]\(\)\{\}|]+")


def _numbers(text: str, name: str) -> list[float]:
    text = text.replace("−", "-")
    if any(sign in text for sign in ("\\frac", "\\sqrt", "√", "/")):
        return _exact_numbers(text, name)
    cleaned = _WRAPPERS.sub(" ", text)
    factor = 1.0
    found = _FACTOR.search(cleaned)
    if found is not None:
        factor = float(found.group(1))
        cleaned = cleaned[: found.start()] + " " + cleaned[found.end() :]
    values = []
    for token in _SEPARATORS.split(cleaned):
        if not token:
            continue
        try:
            value = float(token)
        except ValueError:
            raise ValueError(f"{name}: expected numbers, got {printable(repr(token))}") from None
        if not math.isfinite(value):
            raise ValueError(f"{name}: expected finite numbers, got {token!r}")
        values.append(value * factor)
    return values


#: Where one exact entry ends: LaTeX's & and \\, a comma or a semicolon, a bracket of a
#: row, a new line, or the two spaces or more between freerot's text columns.
_EXACT_CELLS = re.compile(r"\\\\|&|[,;\n\[\]\t]| {2,}")
_ENVIRONMENTS = re.compile(r"\\(?:begin|end)\{[a-zA-Z*]{1,20}\}|\b(?:np\.|numpy\.)?array\b")


def _exact_numbers(text: str, name: str) -> list[float]:
    r"""Entries such as √3/2 and \frac{2 - \sqrt{2}}{4}, as freerot matrix --exact writes them."""
    arithmetic = _latex_arithmetic(_ENVIRONMENTS.sub("\n", text))
    values = []
    for cell in _EXACT_CELLS.split(arithmetic):
        entry = _balanced(cell.strip())
        if not entry:
            continue
        try:
            values.append(_exact_number(entry, name))
        except ValueError:
            # "1/2 1 0": entries one space apart, as typed by hand.
            values.extend(_exact_number(_balanced(part), name) for part in entry.split())
    return values


def _exact_number(entry: str, name: str) -> float:
    try:
        return parse_number(entry, name, "0.5, 1/2, √3/2 or (2 + √2)/4")
    except ValueError as error:
        raise ValueError(str(error).replace("expected a number", "expected numbers")) from None


def _balanced(cell: str) -> str:
    """A cell without the bracket of a vector that the split left on it: "(0" is 0."""
    surplus = cell.count("(") - cell.count(")")
    if surplus > 0:
        stripped = cell.lstrip("(")
        cell = "(" * max(len(cell) - len(stripped) - surplus, 0) + stripped
    elif surplus < 0:
        stripped = cell.rstrip(")")
        cell = stripped + ")" * max(len(cell) - len(stripped) + surplus, 0)
    return cell.strip()


def _latex_arithmetic(text: str) -> str:
    r"""\frac{a}{b} as ((a)/(b)) and \sqrt{n} as √(n), in one pass with a stack of braces."""
    pieces = []
    opened: list[str] = []
    index = 0
    while index < len(text):
        for command in ("\\frac{", "\\sqrt{"):
            if text.startswith(command, index):
                pieces.append("((" if command == "\\frac{" else "√(")
                opened.append(command)
                index += len(command)
                break
        else:
            character = text[index]
            index += 1
            if character == "{":
                opened.append("{")
            elif character == "}" and opened:
                kind = opened.pop()
                if kind == "\\frac{" and text.startswith("{", index):
                    # The numerator ends and the denominator begins.
                    pieces.append(")/(")
                    opened.append("denominator")
                    index += 1
                elif kind == "denominator":
                    pieces.append("))")
                elif kind != "{":
                    pieces.append(")")
            else:
                pieces.append(character)
    return "".join(pieces)


def _number(value: float, decimals: int = 4) -> str:
    return formatting.number(value, decimals, minus=formatting.TRUE_MINUS)


def _vector(values: FloatArray) -> str:
    return formatting.vector(values, 4, minus=formatting.TRUE_MINUS)
