"""The lesson: everything the app shows, as one frozen value, and its JSON file. No Qt.

A lesson is the document a teacher prepares and opens in class. The window,
the panels, the scene and the exports all draw from one Lesson; changing
anything means making a new one.
"""

from __future__ import annotations

import dataclasses
import functools
import json
import math
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import freerot as fr
from app.core.atomic import write_atomically
from app.core.mistakes import MISTAKE_NAMES
from app.core.safe_read import FileRefused, display_name, printable, read_capped

FORMAT = "freerot-lesson"
VERSION = 1
_MAX_DEPTH = 8
#: The largest |θ| in degrees that the app and the command line accept.
ANGLE_LIMIT = 360.0
#: The largest |coordinate| of the axis's point and direction and of the orbit point.
COORDINATE_LIMIT = 1e6
#: The largest |coordinate| of the camera, which may stand far from a large model.
CAMERA_LIMIT = 1e9
#: The largest |coordinate| of a model file's points: room for a survey in metres (a UTM
#: northing is about 5e6), and squares of distances that single precision still holds.
MODEL_COORDINATE_LIMIT = 1e9
TITLE_LENGTH_LIMIT = 100_000
MODEL_LENGTH_LIMIT = 4096
_MAX_BYTES = 1_000_000
#: Longer JSON integers are not even converted: no limit above has so many digits.
_MAX_NUMBER_CHARACTERS = 40

#: The named camera views a lesson can remember (see app.core.camera_views).
CAMERA_VIEWS = ("axis", "x", "y", "z", "iso")

Vector = tuple[float, float, float]
#: A camera as pyvista gives it: position, focal point and view-up.
Camera = tuple[Vector, Vector, Vector]


class LessonError(ValueError):
    """A lesson that cannot be read or written, with the reason."""


@dataclass(frozen=True)
class ViewOptions:
    """What the scene shows besides the model.

    Attributes
    ----------
    ghost : bool
        The start pose, translucent.
    orbit : bool
        The circle a chosen point travels around the axis, with its foot.
    frame : bool
        The triad a, b, c of the frame A at u.
    world_axes : bool
        The X, Y and Z axes through the origin.
    wrong_ghost : bool
        The model as formula (3) *as printed* would move it: the erratum made
        visible, off by default.
    parallel : bool
        Parallel projection instead of perspective: lengths along the screen
        keep their ratios, as in a drawing of the plane seen down the axis.
    coordinates : bool
        The point p's coordinates in the frame A, drawn from u along a, b and c
        (§4: p = A·x + u).
    """

    ghost: bool = True
    orbit: bool = True
    frame: bool = True
    world_axes: bool = True
    wrong_ghost: bool = False
    parallel: bool = False
    coordinates: bool = False


@dataclass(frozen=True)
class Lesson:
    """A rotation to show: the axis, the angle, the model and how to show them.

    Attributes
    ----------
    point : tuple of 3 float
        u, a point on the axis.
    direction : tuple of 3 float
        c as the user typed it; :attr:`axis` scales it to unit length.
    angle : float
        θ in degrees.
    model : str
        A built-in model's name or a file's path.
    method : str
        The derivation shown step by step: ``"composite"`` or ``"frame"``.
    step : int
        How many of its steps have been applied; 0 shows the rotation whole.
    fraction : float
        How far step ``step`` has run, in [0, 1]: below 1 while it is animated.
    swapped : int
        k when steps k and k + 1 of the derivation act in each other's place,
        to see that order matters; 0 for the paper's order.
    orbit_point : tuple of 3 float or None
        The point whose orbit is drawn; None for the model's point farthest
        from the axis.
    view : ViewOptions
    title : str
        The lesson's name, shown in the window title.
    camera : (position, focal point, view-up) or None
        Where the scene is seen from; None to fit the model and the axis.
    camera_view : str or None
        The named view the camera keeps, one of :data:`CAMERA_VIEWS`: along
        the axis it follows the axis when it moves. None when the camera was
        placed by hand.
    probe_point : tuple of 3 float or None
        The point p that §4 takes into the frame A and §1 turns in its plane;
        None for the orbit point.
    mistake : str or None
        The common mistake whose wrong pose is drawn as a second ghost, one
        of :data:`app.core.mistakes.MISTAKE_NAMES`; None for none.
    """

    point: Vector = (0.0, 0.0, 0.0)
    direction: Vector = (1.0, 1.0, 1.0)
    angle: float = 30.0
    model: str = "airplane"
    method: str = "composite"
    step: int = 0
    fraction: float = 1.0
    swapped: int = 0
    orbit_point: Vector | None = None
    view: ViewOptions = field(default_factory=ViewOptions)
    title: str = "Untitled lesson"
    camera: Camera | None = None
    camera_view: str | None = None
    probe_point: Vector | None = None
    mistake: str | None = None

    @functools.cached_property
    def axis(self) -> fr.Axis:
        """The axis as a freerot value (made once per lesson: it is asked for often a frame)."""
        return fr.Axis(self.point, self.direction)

    def replace(self, **changes: Any) -> Lesson:
        """A copy with some fields changed."""
        return dataclasses.replace(self, **changes)

    def to_dict(self) -> dict[str, Any]:
        """The lesson as JSON-ready data, with its format and version."""
        return {
            "format": FORMAT,
            "version": VERSION,
            "title": self.title,
            "axis": {"point": list(self.point), "direction": list(self.direction)},
            "angle_degrees": self.angle,
            "model": self.model,
            "derivation": {"method": self.method, "step": self.step, "fraction": self.fraction}
            # Only a lesson with swapped steps says so: others are written as before.
            | ({"swapped": self.swapped} if self.swapped else {}),
            "orbit_point": None if self.orbit_point is None else list(self.orbit_point),
            "view": dataclasses.asdict(self.view),
            "camera": None
            if self.camera is None
            else dict(zip(_CAMERA_KEYS, (list(v) for v in self.camera), strict=True)),
            "camera_view": self.camera_view,
            "probe_point": None if self.probe_point is None else list(self.probe_point),
            "mistake": self.mistake,
        }

    @classmethod
    def from_dict(cls, data: Any) -> Lesson:
        """Read a lesson from :meth:`to_dict`'s form, checking every field.

        Every number is range-checked with the limits the app enforces, every
        text must be one the file can hold, and unknown or repeated keys are
        refused, so that what opens can be shown and saved again.

        Raises
        ------
        LessonError
            Naming the field's path (such as ``camera.position[2]``), what was
            expected and at most 80 characters of what was got.
        """
        _check_depth(data)
        if not isinstance(data, dict):
            raise LessonError(f"lesson: expected a JSON object, got {_kind(data)}")
        _check_keys(data, "", _TOP_KEYS, required=("format", "version"))
        if data.get("format") != FORMAT:
            raise LessonError(f"format: expected {FORMAT!r}, got {_shown(data.get('format'))}")
        version = data.get("version")
        if type(version) is not int:
            raise LessonError(
                f"version: expected the whole number {VERSION}, got {_shown(version)}"
            )
        if version != VERSION:
            raise LessonError(f"version: expected {VERSION}, got {version}")
        axis = _object(data, "axis", _AXIS_KEYS)
        derivation = _object(data, "derivation", _DERIVATION_KEYS, required=("method", "step"))
        view = _object(data, "view", _VIEW_KEYS, required=())
        orbit = data.get("orbit_point")
        probe = data.get("probe_point")
        camera_view = data.get("camera_view")
        if camera_view is not None and camera_view not in CAMERA_VIEWS:
            raise LessonError(
                f"camera_view: expected one of {', '.join(CAMERA_VIEWS)} or null, "
                f"got {_shown(camera_view)}"
            )
        method = derivation.get("method")
        if not isinstance(method, str) or method not in fr.DECOMPOSITIONS:
            raise LessonError(
                f"derivation.method: expected one of {fr.DECOMPOSITIONS}, got {_shown(method)}"
            )
        step = derivation.get("step")
        if type(step) is not int:
            raise LessonError(f"derivation.step: expected a whole number, got {_shown(step)}")
        steps = fr.STEP_COUNTS[method]
        if not 0 <= step <= steps:
            raise LessonError(f"derivation.step: expected 0 to {steps}, got {_shown(step)}")
        fraction = _number(derivation.get("fraction", 1.0), "derivation.fraction", 0.0, 1.0)
        swapped = _swapped(derivation.get("swapped", 0), steps)
        direction = _vector(axis.get("direction"), "axis.direction", COORDINATE_LIMIT)
        if direction == (0.0, 0.0, 0.0):
            raise LessonError("axis.direction: expected a nonzero vector, got [0, 0, 0]")
        lesson = cls(
            point=_vector(axis.get("point"), "axis.point", COORDINATE_LIMIT),
            direction=direction,
            angle=_number(data.get("angle_degrees"), "angle_degrees", -ANGLE_LIMIT, ANGLE_LIMIT),
            model=_text(data.get("model"), "model", MODEL_LENGTH_LIMIT, one_line=True, path=True),
            method=method,
            step=step,
            fraction=fraction,
            swapped=swapped,
            orbit_point=None if orbit is None else _vector(orbit, "orbit_point", COORDINATE_LIMIT),
            view=ViewOptions(
                **{
                    name: _flag(view.get(name, default), f"view.{name}")
                    for name, default in _VIEW_DEFAULTS.items()
                }
            ),
            title=_text(data.get("title", "Untitled lesson"), "title", TITLE_LENGTH_LIMIT),
            camera=_camera(data.get("camera")),
            camera_view=camera_view,
            probe_point=None if probe is None else _vector(probe, "probe_point", COORDINATE_LIMIT),
            mistake=_mistake(data.get("mistake")),
        )
        try:
            lesson.axis  # noqa: B018 - the axis must be valid, and this checks it
        except ValueError as error:
            raise LessonError(f"axis.{printable(str(error), 200)}") from None
        return lesson


_VIEW_DEFAULTS = {f.name: f.default for f in dataclasses.fields(ViewOptions)}
_TOP_KEYS = (
    "format",
    "version",
    "title",
    "axis",
    "angle_degrees",
    "model",
    "derivation",
    "orbit_point",
    "view",
    "camera",
    "camera_view",
    "probe_point",
    "mistake",
)
_AXIS_KEYS = ("point", "direction")
_DERIVATION_KEYS = ("method", "step", "fraction", "swapped")


def _swapped(value: Any, steps: int) -> int:
    """``derivation.swapped``: 0, or a step from 1 to ``steps`` − 1 that has a next to swap with."""
    if type(value) is not int or not 0 <= value < steps:
        raise LessonError(
            f"derivation.swapped: expected 0 or a step from 1 to {steps - 1}, got {_shown(value)}"
        )
    return value


_VIEW_KEYS = tuple(_VIEW_DEFAULTS)
_CAMERA_KEYS = ("position", "focal_point", "view_up")


class _Unreadable:
    """A JSON number that no float holds: hundreds of digits, or 1e400."""

    def __init__(self, text: str) -> None:
        self.text = text

    def __repr__(self) -> str:
        if len(self.text) > 40:
            return f"{self.text[:20]}… (a number of {len(self.text)} characters)"
        return self.text


_CONSTANTS = ("NaN", "Infinity", "-Infinity")


class _Object(dict[str, Any]):
    """A JSON object that remembers the keys it was given more than once."""

    duplicates: tuple[str, ...] = ()


def _pairs(pairs: list[tuple[str, Any]]) -> _Object:
    result = _Object(pairs)
    if len(result) != len(pairs):
        seen: set[str] = set()
        repeated = []
        for key, _ in pairs:
            if key in seen:
                repeated.append(key)
            seen.add(key)
        result.duplicates = tuple(repeated)
    return result


def _parse_int(text: str) -> int | _Unreadable:
    # More digits than any limit allows; int() of 4300+ digits would even raise.
    return _Unreadable(text) if len(text) > _MAX_NUMBER_CHARACTERS else int(text)


def _parse_float(text: str) -> float | _Unreadable:
    value = float(text)
    return value if math.isfinite(value) else _Unreadable(text)


def _kind(value: Any) -> str:
    if isinstance(value, _Unreadable):
        return "a number too large for a float"
    names = {dict: "an object", list: "a list", str: "a text", bool: "true or false"}
    for kind, name in names.items():
        if isinstance(value, kind):
            return name
    if value is None:
        return "null"
    return "a number" if isinstance(value, (int, float)) else type(value).__name__


def _shown(value: Any) -> str:
    """At most 80 characters of ``value``, on one line."""
    if isinstance(value, _Unreadable):
        return printable(repr(value))
    if isinstance(value, (dict, list)):
        return f"{_kind(value)} ({printable(repr(value), 60)})"
    return printable(repr(value))


def _check_keys(
    data: dict[str, Any], path: str, allowed: tuple[str, ...], required: tuple[str, ...] = ()
) -> None:
    prefix = f"{path}." if path else ""
    duplicates = getattr(data, "duplicates", ())
    if duplicates:
        raise LessonError(
            f"{prefix}{printable(duplicates[0])}: expected each key once, got it more than once"
        )
    unknown = [key for key in data if key not in allowed]
    if unknown:
        raise LessonError(
            f"{prefix}{printable(str(unknown[0]))}: expected only the keys "
            f"{', '.join(allowed)}, got an unknown key"
        )
    for key in required:
        if key not in data:
            raise LessonError(f"{prefix}{key}: expected a value, got none (the key is missing)")


def _camera(value: Any) -> Camera | None:
    if value is None:
        return None
    if not isinstance(value, dict):
        raise LessonError(f"camera: expected an object or null, got {_kind(value)}")
    _check_keys(value, "camera", _CAMERA_KEYS, required=_CAMERA_KEYS)
    position, focal, up = (
        _vector(value.get(key), f"camera.{key}", CAMERA_LIMIT) for key in _CAMERA_KEYS
    )
    if position == focal:
        raise LessonError("camera: expected a position apart from the focal point, got the same")
    if up == (0.0, 0.0, 0.0):
        raise LessonError("camera.view_up: expected a nonzero vector, got (0, 0, 0)")
    return (position, focal, up)


def _check_depth(data: Any, depth: int = 0) -> None:
    if depth > _MAX_DEPTH:
        raise LessonError(f"lesson: expected at most {_MAX_DEPTH} levels of nesting, got more")
    if isinstance(data, dict):
        for value in data.values():
            _check_depth(value, depth + 1)
    elif isinstance(data, list):
        for value in data:
            _check_depth(value, depth + 1)


def _object(
    data: dict[str, Any],
    name: str,
    allowed: tuple[str, ...],
    required: tuple[str, ...] | None = None,
) -> dict[str, Any]:
    value = data.get(name)
    if not isinstance(value, dict):
        raise LessonError(f"{name}: expected an object, got {_kind(value)}")
    _check_keys(value, name, allowed, allowed if required is None else required)
    return value


def _number(value: Any, name: str, low: float, high: float) -> float:
    if isinstance(value, _Unreadable):
        wanted = (
            "a finite number" if value.text in _CONSTANTS else f"a number from {low:g} to {high:g}"
        )
        raise LessonError(f"{name}: expected {wanted}, got {_shown(value)}")
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise LessonError(f"{name}: expected a number, got {_shown(value)}")
    if not math.isfinite(value):
        raise LessonError(f"{name}: expected a finite number, got {_shown(value)}")
    if not low <= value <= high:
        raise LessonError(
            f"{name}: expected a number from {low:g} to {high:g}, got {_shown(value)}"
        )
    return float(value)


def _vector(value: Any, name: str, limit: float) -> Vector:
    if not isinstance(value, list) or len(value) != 3:
        raise LessonError(f"{name}: expected a list of 3 numbers, got {_shown(value)}")
    x, y, z = (_number(v, f"{name}[{index}]", -limit, limit) for index, v in enumerate(value))
    return (x, y, z)


def _text(value: Any, name: str, limit: int, one_line: bool = False, path: bool = False) -> str:
    if not isinstance(value, str) or not value:
        raise LessonError(f"{name}: expected a non-empty text, got {_shown(value)}")
    if len(value) > limit:
        raise LessonError(
            f"{name}: expected at most {limit} characters, got {len(value)}: {_shown(value)}"
        )
    try:
        # A file name's bytes that are not UTF-8 are lone surrogates (os.fsdecode), which
        # the file keeps as \u escapes; in any other text they are refused.
        value.encode("utf-8", "surrogateescape" if path else "strict")
    except UnicodeEncodeError as error:
        raise LessonError(
            f"{name}: expected text that can be saved, got a lone surrogate "
            f"{value[error.start]!r} at character {error.start}"
        ) from None
    bad = next((c for c in value if ord(c) < 32 or ord(c) == 127), None) if one_line else None
    if bad is not None:
        raise LessonError(
            f"{name}: expected one line without control characters, got {_shown(value)}"
        )
    return value


def _mistake(value: Any) -> str | None:
    if value is not None and (not isinstance(value, str) or value not in MISTAKE_NAMES):
        raise LessonError(
            f"mistake: expected one of {', '.join(MISTAKE_NAMES)} or null, got {_shown(value)}"
        )
    return value


def _flag(value: Any, name: str) -> bool:
    if not isinstance(value, bool):
        raise LessonError(f"{name}: expected true or false, got {_shown(value)}")
    return value


def _reject_constant(name: str) -> _Unreadable:
    # Kept to be refused by the field's own check, which names the field.
    return _Unreadable(name)


def check_lesson(lesson: Lesson) -> Lesson:
    """Refuse a lesson that :func:`load_lesson` would refuse: one set of limits for both.

    The state checks every lesson it makes with this, and :func:`save_lesson`
    checks again before writing, so that whatever is saved opens again.

    Returns
    -------
    lesson : Lesson
        The same lesson, as a file would give it back.

    Raises
    ------
    LessonError
        Naming the field and its limit, as opening such a file would.
    """
    return Lesson.from_dict(lesson.to_dict())


def load_lesson(path: str | os.PathLike[str]) -> Lesson:
    """Read a lesson file.

    Only a regular file is read, from a descriptor that does not block on a
    FIFO, and never more than 1 MB of it, so a device, a pipe or a folder
    named as a lesson is refused at once.

    Raises
    ------
    LessonError
        If the file is missing, not a regular file, too large, not JSON, or
        not a valid lesson; the message names the file and the field.
    """
    name = display_name(path)
    try:
        data = read_capped(path, _MAX_BYTES)
    except FileRefused as error:
        raise LessonError(f"{name}: {error}") from None
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError:
        raise LessonError(f"{name}: expected UTF-8 JSON text, got binary data") from None
    try:
        parsed = json.loads(
            text,
            object_pairs_hook=_pairs,
            parse_int=_parse_int,
            parse_float=_parse_float,
            parse_constant=_reject_constant,
        )
    except json.JSONDecodeError as error:
        raise LessonError(
            f"{name}: not JSON ({error.msg} at line {error.lineno} column {error.colno})"
        ) from None
    except RecursionError:
        raise LessonError(f"{name}: expected at most {_MAX_DEPTH} levels of nesting") from None
    return Lesson.from_dict(parsed)


def _write_text(path: Path, text: str) -> None:
    path.write_text(text, encoding="utf-8")


def _json_text(lesson: Lesson) -> str:
    """The file's text: readable UTF-8, or all escapes where a model's name is not UTF-8."""
    data = lesson.to_dict()
    text = json.dumps(data, indent=2, ensure_ascii=False, allow_nan=False) + "\n"
    try:
        text.encode("utf-8")
    except UnicodeEncodeError:
        text = json.dumps(data, indent=2, ensure_ascii=True, allow_nan=False) + "\n"
    return text


def save_lesson(lesson: Lesson, path: str | os.PathLike[str]) -> None:
    """Write a lesson file atomically: the old file stays whole until the new one is complete.

    The text goes to a temporary file in the same folder, is flushed to disk,
    and then replaces the target in one step (see
    :func:`app.core.atomic.write_atomically` for links and special files).

    Raises
    ------
    LessonError
        For a lesson that :func:`load_lesson` would refuse (checked with
        :func:`check_lesson`), or a target that cannot be written.
    """
    file = Path(path)
    try:
        check_lesson(lesson)
    except LessonError as error:
        raise LessonError(f"{display_name(file)}: cannot be saved ({error})") from None
    try:
        text = _json_text(lesson)
    except ValueError as error:
        raise LessonError(
            f"{display_name(file)}: cannot be saved ({printable(str(error))})"
        ) from None
    try:
        write_atomically(file, lambda temporary: _write_text(temporary, text))
    except OSError as error:
        reason = printable(error.strerror or type(error).__name__)
        raise LessonError(f"{display_name(file)}: cannot be written ({reason})") from None
