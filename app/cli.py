"""The ``freerot`` command: the app by default, and subcommands.

``matrix`` and ``steps`` import only freerot and numpy, so they answer at
once; the window and the renderer are imported only when asked for. Every
error is one line on stderr and exit status 2.
"""

from __future__ import annotations

import argparse
import contextlib
import math
import os
import re
import sys
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING, Any, NoReturn, TextIO

import freerot as fr
from app.core import formatting, practice, report
from app.core.lesson import ANGLE_LIMIT, Lesson, LessonError, check_lesson, load_lesson
from app.core.mistakes import MISTAKE_NAMES, Turn, mistake, read_mistake, same_when_text
from app.core.safe_read import os_reason, printable
from app.core.start_collector import paused_until_start

if TYPE_CHECKING:
    import pyvista as pv

EXIT_USAGE = 2
#: The hidden subcommand of the mesh reader's child (app.io.mesh_reader).
READER_SUBCOMMAND = "_read-mesh"

CONVENTIONS = (
    "Conventions: right-handed frame, column vectors, active rotation; a positive angle turns "
    "counter-clockwise when seen from the tip of the direction looking back at the point "
    "(right-hand rule). The command line speaks degrees."
)

#: Options whose value may start with a minus sign, such as --point -1,0,2.
_VALUE_OPTIONS: tuple[str, ...] = ("--point", "--direction", "--angle", "--axis-from", "--axis-to")
_VALUE_OPTIONS += ("--from", "--to", "--second-point", "--second-direction", "--second-angle")
_VALUE_OPTIONS += ("--swap",)


class UsageError(Exception):
    """A bad argument, reported as one line and exit status 2."""


#: The longest message on stderr; each value in it is cut to 80 characters.
MESSAGE_LIMIT = 400


def shown(text: str) -> str:
    """A value as an error message echoes it: quoted, escaped, at most 80 characters."""
    return printable(repr(text))


def _shortened(message: str) -> str:
    """``message`` on one line, with each quoted value in it cut to 80 characters."""
    message = printable(message, 100 * MESSAGE_LIMIT)
    message = re.sub(r"'([^']{79,})'", lambda match: f"'{printable(match.group(1), 78)}'", message)
    message = re.sub(r"[^\s']{81,}", lambda match: printable(match.group(0)), message)
    return printable(message, MESSAGE_LIMIT)


def _listed(argument: str) -> str:
    """An argument as a list of them shows it: bare if plain, else quoted as :func:`shown`."""
    plain = argument and len(argument) <= 80 and argument.isprintable() and " " not in argument
    return argument if plain else shown(argument)


class _Parser(argparse.ArgumentParser):
    """An argparse parser whose errors are one line, not the usage block."""

    def error(self, message: str) -> NoReturn:
        raise UsageError(f"{self.prog}: error: {_shortened(message)}")

    def parse_args(self, args: Any = None, namespace: Any = None) -> Any:
        """As argparse's, but each unrecognised argument is echoed short and escaped."""
        parsed, extras = self.parse_known_args(args, namespace)
        if extras:
            listed = " ".join(_listed(extra) for extra in extras[:3])
            more = f" and {len(extras) - 3} more" if len(extras) > 3 else ""
            raise UsageError(f"{self.prog}: error: unrecognized arguments: {listed}{more}")
        return parsed


def vector_argument(text: str) -> tuple[float, float, float]:
    """Parse ``X,Y,Z`` into three finite floats."""
    parts = [part.strip() for part in text.split(",")]
    if len(parts) != 3:
        raise argparse.ArgumentTypeError(
            f"expected three numbers X,Y,Z, got {shown(text)} ({len(parts)} value"
            f"{'' if len(parts) == 1 else 's'})"
        )
    try:
        values = tuple(float(part) for part in parts)
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"expected three numbers X,Y,Z, got {shown(text)}"
        ) from None
    if not all(math.isfinite(v) for v in values):
        raise argparse.ArgumentTypeError(f"expected finite numbers, got {shown(text)}")
    return values[0], values[1], values[2]


def angle_argument(text: str) -> float:
    """Parse an angle in degrees."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"expected an angle in degrees, got {shown(text)}"
        ) from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"expected a finite angle in degrees, got {shown(text)}")
    return value


def precision_argument(text: str) -> int:
    """Parse a number of decimal places from 0 to 17."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"expected a whole number 0 to 17, got {shown(text)}"
        ) from None
    if not 0 <= value <= 17:
        raise argparse.ArgumentTypeError(f"expected a whole number 0 to 17, got {value}")
    return value


def size_argument(text: str) -> tuple[int, int]:
    """Parse ``WxH`` into a width and a height in pixels."""
    width, x, height = text.lower().partition("x")
    try:
        size = (int(width), int(height))
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"expected a size WIDTHxHEIGHT such as 1280x800, got {shown(text)}"
        ) from None
    if not x or not all(16 <= side <= 8192 for side in size):
        raise argparse.ArgumentTypeError(f"expected 16 to 8192 pixels a side, got {shown(text)}")
    return size


def _ranged_number(what: str, low: float, high: float) -> Callable[[str], float]:
    """A parser of a number from ``low`` to ``high``, its errors naming ``what``."""

    def parse(text: str) -> float:
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected {what}, got {shown(text)}") from None
        if not low <= value <= high:
            raise argparse.ArgumentTypeError(
                f"expected {low:g} to {high:g} {what}, got {shown(text)}"
            )
        return value

    return parse


def _whole_number(low: int, high: int) -> Callable[[str], int]:
    """A parser of a whole number from ``low`` to ``high``."""

    def parse(text: str) -> int:
        try:
            value = int(text.strip()) if len(text) <= 20 else None
        except ValueError:
            value = None
        if value is None or not low <= value <= high:
            raise argparse.ArgumentTypeError(
                f"expected a whole number {low} to {high}, got {shown(text)}"
            )
        return value

    return parse


count_argument = _whole_number(1, practice.SET_LIMIT)
seed_argument = _whole_number(0, practice.SEED_LIMIT)
fps_argument = _ranged_number("frames a second", 1.0, 60.0)
seconds_argument = _ranged_number("seconds", 0.1, 600.0)


def _axis_parent(angle_required: bool = True) -> _Parser:
    parent = _Parser(add_help=False)
    group = parent.add_argument_group("the axis and the angle")
    group.add_argument(
        "--point", type=vector_argument, metavar="X,Y,Z", help="u, a point on the axis"
    )
    group.add_argument(
        "--direction",
        type=vector_argument,
        metavar="X,Y,Z",
        help="c, the axis direction (any length)",
    )
    group.add_argument(
        "--axis-from",
        type=vector_argument,
        metavar="X,Y,Z",
        help="instead of --point/--direction: the axis from this point",
    )
    group.add_argument(
        "--axis-to", type=vector_argument, metavar="X,Y,Z", help="... towards this point"
    )
    group.add_argument(
        "--angle",
        type=angle_argument,
        required=angle_required,
        metavar="DEGREES",
        help="θ in degrees" + ("" if angle_required else " (default: the lesson's, or 30)"),
    )
    return parent


def _scene_parent() -> _Parser:
    parent = _Parser(add_help=False)
    group = parent.add_argument_group("the scene")
    group.add_argument(
        "--lesson", metavar="LESSON.json", help="start from a saved lesson; options override it"
    )
    group.add_argument("--model", metavar="NAME|FILE", help="a built-in model or a mesh file")
    group.add_argument("--method", choices=fr.DECOMPOSITIONS, help="the derivation for --step")
    group.add_argument("--presentation", action="store_true", help="thick lines and large labels")
    _add_mistake_option(group)
    group.add_argument("-o", "--output", required=True, metavar="OUT", help="the file to write")
    return parent


#: What --mistake takes besides a mistake's name: the lesson's mistake cleared.
NO_MISTAKE = "none"


def _add_mistake_option(group: argparse._ActionsContainer) -> None:
    group.add_argument(
        "--mistake",
        metavar="NAME",
        help="also draw a common mistake's wrong pose, as a second ghost: one of "
        f"{', '.join(MISTAKE_NAMES)} ({NO_MISTAKE} for none; turn-order needs a second turn: "
        "--second-direction and --second-angle (render, animate, export-html), or the window's Two "
        "turns panel)",
    )


def mistake_from_arguments(args: argparse.Namespace, lesson: Lesson) -> str | None:
    """The mistake to draw: --mistake's, checked, else the lesson's."""
    given = getattr(args, "mistake", None)
    if given is None:
        chosen = lesson.mistake
    elif given == NO_MISTAKE:
        return None
    elif given in MISTAKE_NAMES:
        chosen = given
    else:
        raise UsageError(
            f"--mistake: expected one of {', '.join(MISTAKE_NAMES)} or {NO_MISTAKE}, "
            f"got {shown(given)}"
        )
    if chosen is not None and mistake(chosen).second_turn:
        if not hasattr(args, "second_direction"):
            raise UsageError(
                f"--mistake {chosen}: expected a mistake of one turn; this one needs a second "
                "turn, which only render and export-html (--second-direction, --second-angle) "
                "and the window's Two turns panel have"
            )
        if args.second_direction is None:
            raise UsageError(
                f"--mistake {chosen}: expected a second turn, got none: give {SECOND_TURN_FLAGS}"
            )
    return chosen


#: The options of render's second turn, as a refusal names them.
SECOND_TURN_FLAGS = (
    "--second-direction X,Y,Z and --second-angle DEGREES (and --second-point X,Y,Z, default 0,0,0)"
)


def _add_second_turn_options(command: argparse.ArgumentParser) -> None:
    """The Two turns panel's M₂, for the composite and the turn-order mistake."""
    group = command.add_argument_group(
        "a second turn (as the window's Two turns panel)",
        "After the lesson's turn M₁, a turn M₂: the picture shows the model as M = M₂·M₁ "
        "leaves it, in green (render and animate add M's screw axis, the web page M₂'s axis); "
        "with --mistake turn-order also M₁·M₂'s pose, the turns composed the wrong way round, "
        "as the mistake ghost.",
    )
    group.add_argument(
        "--second-point",
        type=vector_argument,
        metavar="X,Y,Z",
        help="a point on M₂'s axis (default 0,0,0)",
    )
    group.add_argument(
        "--second-direction", type=vector_argument, metavar="X,Y,Z", help="M₂'s axis direction"
    )
    group.add_argument(
        "--second-angle", type=angle_argument, metavar="DEGREES", help="M₂'s angle in degrees"
    )


def second_turn_from_arguments(args: argparse.Namespace) -> Turn | None:
    """Render's second turn, checked, or None when none is given."""
    given = (args.second_point, args.second_direction, args.second_angle)
    if all(value is None for value in given):
        return None
    if args.second_direction is None or args.second_angle is None:
        raise UsageError(f"a second turn: expected {SECOND_TURN_FLAGS}, got only part of it")
    if not -ANGLE_LIMIT <= args.second_angle <= ANGLE_LIMIT:
        raise UsageError(
            f"--second-angle: expected {-ANGLE_LIMIT:g} to {ANGLE_LIMIT:g} degrees, "
            f"got {args.second_angle:g}"
        )
    point = args.second_point if args.second_point is not None else (0.0, 0.0, 0.0)
    turn = Turn(point, args.second_direction, args.second_angle)
    try:
        turn.axis  # noqa: B018 - checked here, so that a zero direction is refused by name
    except ValueError as error:
        names = {"point": "--second-point", "direction": "--second-direction"}
        raise UsageError(_option_message(error, names)) from None
    return turn


def swap_argument(text: str) -> int:
    """Parse --swap's K, a whole step number; the method's range is checked later."""
    number = text.strip()
    refusal = argparse.ArgumentTypeError(
        f"expected a whole step number K, swapped with step K + 1, got {shown(text)}"
    )
    if len(number) > 20 or not number.lstrip("+-").isdigit():
        raise refusal
    try:
        return int(number)
    except ValueError:  # a digit int() cannot read, such as "²"
        raise refusal from None


def build_parser() -> _Parser:
    """The parser of the text subcommands."""
    parser = _Parser(
        prog="freerot",
        description=(
            "Rotation about any axis in 3D, derived step by step. With no subcommand, open the "
            "app; 'freerot LESSON.json' opens a saved lesson."
        ),
        epilog=CONVENTIONS,
    )
    parser.add_argument("--version", action="version", version=f"freerot {fr.__version__}")
    commands = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    # The order here is the order of the commands in --help.
    axis = _axis_parent()
    _add_matrix_command(commands, axis)
    _add_steps_command(commands, axis)
    scene = _scene_parent()
    loose_axis = _axis_parent(angle_required=False)
    _add_render_command(commands, [loose_axis, scene])
    _add_animate_command(commands, [loose_axis, scene])
    _add_export_html_command(commands, loose_axis)
    _add_quiz_command(commands)
    return parser


def _add_matrix_command(commands: argparse._SubParsersAction[_Parser], axis: _Parser) -> None:
    """``freerot matrix``: R, M and t in text, JSON, LaTeX or numpy."""
    matrix = commands.add_parser(
        "matrix",
        parents=[axis],
        help="print R, the 4x4 matrix and the translation",
        description="Print the rotation R (3x3), the homogeneous matrix M (4x4) and t = u − R·u.",
        epilog="Example: freerot matrix --point 1,2,3 --direction 0,1,1 --angle 30 --format json. "
        + CONVENTIONS,
    )
    matrix.add_argument(
        "--method",
        choices=fr.METHODS,
        default="closed_form",
        help="which derivation builds the matrix (all agree)",
    )
    matrix.add_argument("--format", choices=("text", "json", "latex", "numpy"), default="text")
    matrix.add_argument(
        "--precision",
        type=precision_argument,
        metavar="DIGITS",
        help="digits after the point (default: every digit; 6 for latex)",
    )
    matrix.add_argument(
        "--exact",
        action="store_true",
        help="exact entries such as \\frac{\\sqrt{3}}{2} where the direction is whole numbers "
        "and the angle a multiple of 15 degrees (text or latex; needs freerot[exact])",
    )
    matrix.set_defaults(run=_run_matrix)


def _add_steps_command(commands: argparse._SubParsersAction[_Parser], axis: _Parser) -> None:
    """``freerot steps``: each step of a derivation with its matrix."""
    steps = commands.add_parser(
        "steps",
        parents=[axis],
        help="print the step-by-step decomposition",
        description="Print the steps of a derivation, each with its matrix, and their product.",
        epilog="Example: freerot steps --point 1,2,3 --direction 0,1,1 --angle 30. " + CONVENTIONS,
    )
    steps.add_argument(
        "--method",
        choices=fr.DECOMPOSITIONS,
        default="composite",
        help="the paper's 7 steps (composite) or the 5 of the frame method",
    )
    steps.add_argument("--format", choices=("text", "json", "latex"), default="text")
    steps.add_argument(
        "--precision",
        type=precision_argument,
        metavar="DIGITS",
        help="digits after the point (default: 6; every digit for json)",
    )
    steps.set_defaults(run=_run_steps)


def _add_render_command(
    commands: argparse._SubParsersAction[_Parser], parents: list[_Parser]
) -> None:
    """``freerot render``: one picture of the scene, drawn off-screen."""
    render = commands.add_parser(
        "render",
        parents=parents,
        help="draw the scene off-screen to a PNG",
        description="Draw the scene off-screen, with no window and no display needed.",
        epilog="Example: freerot render --point 0,0,0 --direction 1,1,1 --angle 60 -o a.png; "
        "with --mistake ry-sign the pose that slip gives is drawn too, as a second ghost; "
        "with --second-direction 0,0,1 --second-angle 90 --mistake turn-order the two turns "
        "and their product composed the wrong way round; with --swap 2 where the model ends "
        "with steps 2 and 3 swapped.",
    )
    render.add_argument("--size", type=size_argument, default=(1280, 800), metavar="WxH")
    render.add_argument("--step", type=int, metavar="K", help="show the scene after step K")
    render.add_argument(
        "--swap",
        type=swap_argument,
        metavar="K",
        help="swap steps K and K + 1 of the derivation, as the Steps panel's Swap with next "
        "does: a ghost shows where the model ends then (0: the paper's order)",
    )
    _add_second_turn_options(render)
    render.set_defaults(run=_run_render)


def _add_animate_command(
    commands: argparse._SubParsersAction[_Parser], parents: list[_Parser]
) -> None:
    """``freerot animate``: the turn, or the steps played through, as a GIF or an MP4."""
    animate = commands.add_parser(
        "animate",
        parents=parents,
        help="write the rotation, or the step-by-step play-through, as a GIF or an MP4",
        description="Turn the model from --from to --to degrees, or with --steps run every "
        "step of the derivation, into OUT.gif or OUT.mp4.",
        epilog="Example: freerot animate --direction 1,1,1 --angle 60 --steps -o steps.gif",
    )
    animate.add_argument("--size", type=size_argument, default=(960, 600), metavar="WxH")
    animate.add_argument(
        "--from", dest="start", type=angle_argument, default=0.0, metavar="DEGREES"
    )
    animate.add_argument(
        "--to", dest="end", type=angle_argument, metavar="DEGREES", help="default: --angle"
    )
    animate.add_argument(
        "--steps", action="store_true", help="run the derivation's steps at --angle instead"
    )
    animate.add_argument("--fps", type=fps_argument, default=20.0)
    animate.add_argument(
        "--seconds", type=seconds_argument, default=3.0, help="how long the turn takes"
    )
    _add_second_turn_options(animate)
    animate.set_defaults(run=_run_animate)


def _add_export_html_command(
    commands: argparse._SubParsersAction[_Parser], loose_axis: _Parser
) -> None:
    """``freerot export-html``: the lesson as one self-contained web page."""
    web = commands.add_parser(
        "export-html",
        parents=[loose_axis],
        help="write the lesson as one web page that any browser opens, with no network",
        description="Write one self-contained HTML file: the scene, the angle slider and Play, "
        "the steps with Next and Previous, and formula (3), for a saved lesson or an axis.",
        epilog="Example: freerot export-html lesson.json -o lesson.html, or "
        "freerot export-html --direction 1,1,1 --angle 60 --model die -o die.html. " + CONVENTIONS,
    )
    web.add_argument("lesson", nargs="?", metavar="LESSON.json", help="a saved lesson")
    web.add_argument("--model", metavar="NAME|FILE", help="a built-in model or a mesh file")
    web.add_argument("--method", choices=fr.DECOMPOSITIONS, help="the derivation first shown")
    web.add_argument("--step", type=int, metavar="K", help="open the page after step K")
    web.add_argument(
        "--swap",
        type=swap_argument,
        metavar="K",
        help="swap steps K and K+1, as the Steps panel can: the page shows where the model "
        "ends up instead, and whether that is still the rotation (0: the paper's order)",
    )
    _add_mistake_option(web)
    _add_second_turn_options(web)
    web.add_argument(
        "--max-triangles",
        type=int,
        metavar="N",
        help="decimate models above N triangles (default: 50000)",
    )
    web.add_argument("-o", "--output", required=True, metavar="OUT.html", help="the file to write")
    web.set_defaults(run=_run_export_html)


#: The formats of ``freerot quiz``, as app.io.quiz writes them; named here so that --help
#: needs no import of the writers.
QUIZ_FORMATS = ("moodle", "html", "web")


def _add_quiz_command(commands: argparse._SubParsersAction[_Parser]) -> None:
    """``freerot quiz``: a set of exercises for a class, for Moodle or for paper."""
    quiz = commands.add_parser(
        "quiz",
        help="write a set of exercises from a seed: Moodle XML, or a sheet and its answer key",
        description="Write N exercises drawn from a seed, each with its figure: Moodle XML "
        "(one numerical question per answer, with its tolerance), or a printable HTML sheet "
        "and, beside it as OUT-answers.html, its answer key. The same seed gives the same "
        "exercises.",
        epilog="Example: freerot quiz --count 10 --seed 7 --kind matrix --format moodle "
        "-o week3.xml. " + CONVENTIONS,
    )
    quiz.add_argument(
        "--count",
        type=count_argument,
        default=10,
        metavar="N",
        help=f"how many exercises, 1 to {practice.SET_LIMIT} (default: 10)",
    )
    quiz.add_argument(
        "--seed",
        type=seed_argument,
        default=1,
        metavar="S",
        help=f"0 to {practice.SEED_LIMIT}; the same seed gives the same set (default: 1)",
    )
    quiz.add_argument(
        "--kind",
        choices=practice.KINDS,
        default="matrix",
        help="matrix: the nine entries of R; angles: the composite's α and β; land: where a "
        "marked point lands, about an axis off the origin as well as through it; step: which "
        "of the seven step matrices is wrong; turn (the turn from two poses) is set with the "
        "window's controls and cannot be written (default: matrix)",
    )
    quiz.add_argument(
        "--format",
        choices=QUIZ_FORMATS,
        help="moodle (.xml), html (.html, with OUT-answers.html) or web (one .html page that "
        "checks the answers in the browser, offline); default: by OUT's suffix",
    )
    quiz.add_argument(
        "-o", "--output", required=True, metavar="OUT", help="the file to write (.xml or .html)"
    )
    quiz.set_defaults(run=_run_quiz)


def _joined_values(argv: Sequence[str]) -> list[str]:
    """Join '--point -1,0,2' into '--point=-1,0,2', which argparse would read as two options."""
    joined: list[str] = []
    index = 0
    while index < len(argv):
        token = argv[index]
        if token in _VALUE_OPTIONS and index + 1 < len(argv) and argv[index + 1].startswith("-"):
            joined.append(f"{token}={argv[index + 1]}")
            index += 2
            continue
        joined.append(token)
        index += 1
    return joined


def axis_from_arguments(args: argparse.Namespace) -> fr.Axis:
    """Build the axis from --point/--direction or --axis-from/--axis-to."""
    by_points = args.axis_from is not None or args.axis_to is not None
    by_direction = args.point is not None or args.direction is not None
    if by_points and by_direction:
        raise UsageError(
            "give either --point and --direction, or --axis-from and --axis-to, not both"
        )
    if by_points:
        if args.axis_from is None or args.axis_to is None:
            raise UsageError("--axis-from and --axis-to go together: expected both, got one")
        try:
            return fr.Axis.through(args.axis_from, args.axis_to)
        except ValueError as error:
            raise UsageError(
                _option_message(error, {"p": "--axis-from", "q": "--axis-to"})
            ) from None
    if args.direction is None:
        raise UsageError(
            "expected --direction X,Y,Z (and --point X,Y,Z), or --axis-from and --axis-to"
        )
    point = args.point if args.point is not None else (0.0, 0.0, 0.0)
    try:
        return fr.Axis(point, args.direction)
    except ValueError as error:
        raise UsageError(
            _option_message(error, {"point": "--point", "direction": "--direction"})
        ) from None


def _option_message(error: ValueError, names: dict[str, str]) -> str:
    message = str(error)
    name, colon, rest = message.partition(":")
    return f"{names[name]}:{rest}" if colon and name in names else message


def _run_matrix(args: argparse.Namespace) -> str:
    axis = axis_from_arguments(args)
    if not args.exact:
        return report.matrix_report(axis, args.angle, args.method, args.format, args.precision)
    if args.format not in report.EXACT_FORMATS:
        raise UsageError(f"--exact: expected --format text or latex, got {args.format}")
    given = args.direction
    if given is None:
        # The axis through two points keeps to − from, which may be whole numbers.
        given = tuple(b - a for a, b in zip(args.axis_from, args.axis_to, strict=True))
    try:
        return report.matrix_report(
            axis, args.angle, args.method, args.format, args.precision, True, given
        )
    except ImportError as error:
        if (error.name or "").partition(".")[0] != "sympy":
            raise
        raise UsageError(
            "--exact needs sympy, which is not installed: pip install 'freerot[exact]'"
        ) from None


def _run_steps(args: argparse.Namespace) -> str:
    axis = axis_from_arguments(args)
    return report.steps_report(axis, args.angle, args.method, args.format, args.precision)


def lesson_from_arguments(args: argparse.Namespace) -> Lesson:
    """The lesson that ``render`` and ``animate`` draw: a saved one, changed by the options."""
    try:
        lesson = load_lesson(args.lesson) if args.lesson else Lesson()
    except LessonError as error:
        raise UsageError(f"--lesson: {error}") from None
    changes: dict[str, Any] = {}
    given_axis = any(
        value is not None for value in (args.point, args.direction, args.axis_from, args.axis_to)
    )
    if given_axis:
        if args.axis_from is None and args.axis_to is None:
            # The lesson's axis is the base: --point or --direction alone changes only its part.
            args = argparse.Namespace(
                **vars(args)
                | {
                    "point": lesson.point if args.point is None else args.point,
                    "direction": lesson.direction if args.direction is None else args.direction,
                }
            )
        axis = axis_from_arguments(args)
        direction = (
            tuple(float(v) for v in axis.direction)
            if args.direction is None
            else tuple(float(v) for v in args.direction)
        )
        changes |= {"point": tuple(float(v) for v in axis.point), "direction": direction}
    if args.angle is not None:
        if not -ANGLE_LIMIT <= args.angle <= ANGLE_LIMIT:
            raise UsageError(
                f"--angle: expected {-ANGLE_LIMIT:g} to {ANGLE_LIMIT:g} degrees, got {args.angle:g}"
            )
        changes["angle"] = args.angle
    if args.model is not None:
        changes["model"] = args.model
    if args.method is not None:
        changes |= {"method": args.method, "step": 0}
    step = getattr(args, "step", None)
    if step is not None:
        count = fr.STEP_COUNTS[changes.get("method", lesson.method)]
        if not 0 <= step <= count:
            raise UsageError(f"--step: expected 0 to {count}, got {step}")
        changes["step"] = step
    swap = getattr(args, "swap", None)
    if swap is not None:
        count = fr.STEP_COUNTS[changes.get("method", lesson.method)]
        if not 0 <= swap < count:
            raise UsageError(
                f"--swap: expected 0 (the paper's order) or a step from 1 to {count - 1}, "
                f"swapped with the next, got {swap}"
            )
        changes["swapped"] = swap
    elif "method" in changes:
        changes["swapped"] = 0  # the saved swap belongs to the saved method's steps
    changes["mistake"] = mistake_from_arguments(args, lesson)
    return _within_lesson_limits(lesson.replace(**changes, fraction=1.0), args)


def _within_lesson_limits(lesson: Lesson, args: argparse.Namespace) -> Lesson:
    """``lesson`` if a lesson file could hold its axis, else the refusal naming the option.

    freerot takes coordinates up to 1e300, a lesson up to 1e6: what the commands
    draw is a lesson, so that the window could open what they show. The angle,
    the method and the step are checked before; the model is left to its reader,
    whose refusal says more (the name too long, no such file).
    """
    try:
        return check_lesson(lesson)
    except LessonError as error:
        message = str(error)
    field = message.partition(":")[0].partition("[")[0]
    by_points = args.axis_from is not None or args.axis_to is not None
    options = {
        "axis.point": "--axis-from/--axis-to" if by_points else "--point",
        "axis.direction": "--axis-from/--axis-to" if by_points else "--direction",
    }
    if field not in options:
        return lesson
    raise UsageError(f"{options[field]}: {message}")


def _read_model(lesson: Lesson) -> pv.PolyData:
    """The lesson's mesh, read once and handed to the renderer, which reads nothing."""
    from app.io import models

    try:
        return models.model_mesh(lesson.model)
    except models.ModelLoadError as error:
        raise UsageError(f"--model: {error}") from None


def _run_render(args: argparse.Namespace) -> None:
    from app.io import export

    lesson = lesson_from_arguments(args)
    second = second_turn_from_arguments(args)
    mesh = _read_model(lesson)
    _say_if_mistake_is_right(lesson, second)
    _say_if_swap_is_right(lesson)
    try:
        export.render_image(
            lesson,
            args.output,
            args.size,
            presentation=args.presentation,
            mesh=mesh,
            second_turn=second,
        )
    except export.ExportError as error:
        raise UsageError(f"-o: {error}") from None


def _say_if_mistake_is_right(lesson: Lesson, second: Turn | None = None) -> None:
    """One line on stderr where the mistake asked for draws no ghost: it is right here."""
    if lesson.mistake is None:
        return
    turn = Turn(lesson.point, lesson.direction, lesson.angle)
    if read_mistake(lesson.mistake, turn, second).same_as_right:
        reason = same_when_text(lesson.mistake, turn, second)
        print(
            f"freerot: --mistake {lesson.mistake}: no ghost drawn, for this axis this mistake "
            f"gives the right matrix: {reason}",
            file=sys.stderr,
        )


def _say_if_swap_is_right(lesson: Lesson) -> None:
    """One line on stderr where the swapped steps draw no ghost: they commute for this axis."""
    from app.core.step_order import swap_ghost

    if lesson.swapped and swap_ghost(lesson) is None:
        first = lesson.swapped
        print(
            f"freerot: --swap {first}: no ghost drawn, steps {first} and {first + 1} commute for "
            "this axis: the swapped order is still the rotation",
            file=sys.stderr,
        )


def _run_animate(args: argparse.Namespace) -> None:
    from app.io import export

    for option, degrees in (("--from", args.start), ("--to", args.end)):
        if degrees is not None and not -ANGLE_LIMIT <= degrees <= ANGLE_LIMIT:
            raise UsageError(
                f"{option}: expected {-ANGLE_LIMIT:g} to {ANGLE_LIMIT:g} degrees, got {degrees:g}"
            )
    lesson = lesson_from_arguments(args)
    second = second_turn_from_arguments(args)
    mesh = _read_model(lesson)
    if args.steps:
        frames = list(export.step_frames(lesson, args.fps))
    else:
        end = lesson.angle if args.end is None else args.end
        count = max(2, round(args.seconds * args.fps) + 1)
        frames = list(export.angle_frames(lesson, args.start, end, count))
    bar = ProgressBar(sys.stderr, f"{args.output}")
    try:
        export.export_animation(
            frames,
            args.output,
            frames=len(frames),
            fps=args.fps,
            size=args.size,
            presentation=args.presentation,
            progress=bar.update,
            mesh=mesh,
            second_turn=second,
        )
    except export.ExportError as error:
        raise UsageError(f"-o: {error}") from None
    finally:
        bar.close()


def _run_export_html(args: argparse.Namespace) -> str:
    from app.io import models, web_export

    lesson = lesson_from_arguments(args)
    second = second_turn_from_arguments(args)
    try:
        mesh = models.model_mesh(lesson.model)
    except models.ModelLoadError as error:
        raise UsageError(f"--model: {error}") from None
    limit = web_export.WEB_TRIANGLE_LIMIT if args.max_triangles is None else args.max_triangles
    if limit < web_export.MIN_TRIANGLE_LIMIT:
        raise UsageError(
            f"--max-triangles: expected at least {web_export.MIN_TRIANGLE_LIMIT}, got {limit}"
        )
    try:
        page = web_export.export_html(
            lesson, args.output, mesh=mesh, limit=limit, second_turn=second
        )
    except web_export.WebExportError as error:
        raise UsageError(f"-o: {error}") from None
    shown = f"{page.triangles:,} triangles"
    if page.decimated:
        shown += f", decimated from {page.model_triangles:,}"
    return f"{page.path}: {formatting.number(page.size / 1e6, 2)} MB, {shown}"


#: The longest file name a summary line shows whole.
PATH_LIMIT = 4096


def _quiz_format(args: argparse.Namespace) -> str:
    """The format asked for, or the one the output's suffix names."""
    if args.format is not None:
        return str(args.format)
    suffix = os.path.splitext(args.output)[1].lower()
    by_suffix = {".xml": "moodle", ".html": "html", ".htm": "html"}
    if suffix not in by_suffix:
        raise UsageError(
            f"--format: expected moodle or html, or -o ending in .xml or .html, got "
            f"{shown(suffix or 'no suffix')}"
        )
    return by_suffix[suffix]


def _run_quiz(args: argparse.Namespace) -> str:
    from app.io import quiz

    format_name = _quiz_format(args)
    try:
        quiz.check_kind(args.kind)
    except quiz.QuizError as error:
        raise UsageError(f"--{error}") from None
    if format_name == "web":
        return _run_quiz_web(args)
    # The names as a terminal can show them: a control character in a name stays escaped.
    bar = ProgressBar(sys.stderr, printable(args.output, PATH_LIMIT), unit="figures")
    try:
        written = quiz.write_quiz(
            args.kind, args.count, args.seed, format_name, args.output, progress=bar.update
        )
    except quiz.QuizError as error:
        raise UsageError(f"-o: {error}") from None
    finally:
        bar.close()
    names = " and ".join(printable(str(path), PATH_LIMIT) for path in written.paths)
    exercises = "1 exercise" if written.exercises == 1 else f"{written.exercises} exercises"
    return (
        f"{names}: {exercises}, {written.questions} answers, "
        f"{formatting.number(written.size / 1e6, 2)} MB"
    )


def _run_quiz_web(args: argparse.Namespace) -> str:
    from app.io import web_export

    try:
        page = web_export.export_practice(args.kind, args.count, args.seed, args.output)
    except web_export.WebExportError as error:
        raise UsageError(f"-o: {error}") from None
    exercises = "1 exercise" if args.count == 1 else f"{args.count} exercises"
    return (
        f"{printable(str(page.path), PATH_LIMIT)}: {exercises}, checked in the browser, "
        f"{formatting.number(page.size / 1e6, 2)} MB"
    )


class ProgressBar:
    """A one-line progress bar on a terminal; on anything else, one line at the end."""

    def __init__(self, stream: TextIO, label: str, width: int = 30, unit: str = "frames") -> None:
        self.stream = stream
        self.unit = unit
        self.label = label
        self.width = width
        self.live = stream.isatty()
        self.done = 0
        self.total = 0

    def update(self, done: int, total: int) -> bool:
        """Show ``done`` of ``total``; always carry on."""
        self.done, self.total = done, total
        if self.live:
            filled = round(self.width * done / total)
            bar = "#" * filled + "-" * (self.width - filled)
            self.stream.write(f"\r{self.label} [{bar}] {done}/{total} {self.unit}")
            self.stream.flush()
        return True

    def close(self) -> None:
        """End the line."""
        if self.total:
            if self.live:
                self.stream.write("\n")
            else:
                self.stream.write(f"{self.label}: {self.done}/{self.total} {self.unit}\n")
            self.stream.flush()


def _open_app(argv: Sequence[str]) -> int:
    parser = _Parser(prog="freerot", description="Open the freerot app, optionally with a lesson.")
    parser.add_argument("lesson", nargs="?", help="a lesson saved from the app (.json)")
    args = parser.parse_args(argv)
    _check_lesson(args.lesson)
    with paused_until_start():
        return _run_window(args.lesson)


def _run_window(lesson: str | None) -> int:
    try:
        from app.qt.window import run_app
    except ImportError as error:
        raise UsageError(
            f"the app needs its extra packages ({error.name} is missing): "
            "pip install 'freerot[app]'"
        ) from None

    try:
        status: int = run_app(lesson)
    except LessonError as error:
        raise UsageError(str(error)) from None
    return status


def _check_lesson(path: str | None) -> None:
    """Refuse a lesson that cannot open before the window's packages are imported."""
    if path:
        try:
            load_lesson(path)
        except LessonError as error:
            raise UsageError(str(error)) from None


def _command(arguments: Sequence[str]) -> str:
    return printable(arguments[0], 20) if arguments else ""


#: What the app's extra brings; a subcommand missing one says what to install.
APP_PACKAGES = frozenset(
    {"pyvista", "vtk", "vtkmodules", "PySide6", "pyvistaqt", "imageio", "matplotlib", "psutil"}
)


def _missing_app_package(error: ImportError) -> str | None:
    """The name of the app extra's package that ``error`` is about, if it is one."""
    name = (error.name or "").partition(".")[0]
    return name if name in APP_PACKAGES else None


def main(argv: Sequence[str] | None = None) -> int:
    """Run the ``freerot`` command and return its exit status."""
    arguments = list(sys.argv[1:] if argv is None else argv)
    if arguments[:1] == [READER_SUBCOMMAND]:
        # The mesh reader's child, in a frozen bundle (see app.io.mesh_files).
        from app.io import mesh_reader

        return mesh_reader.main(arguments[1:])
    command = f"freerot {_command(arguments)}" if arguments else "freerot"
    parser = build_parser()
    subcommands = {"matrix", "steps", "render", "animate", "export-html", "quiz"}
    try:
        if not arguments or (
            arguments[0] not in subcommands and arguments[0] not in ("-h", "--help", "--version")
        ):
            return _open_app(arguments)
        args = parser.parse_args(_joined_values(arguments))
        text = args.run(args)
        if text is not None:
            print(text)
    except UsageError as error:
        message = str(error)
        if not message.startswith("freerot"):
            message = f"{command}: error: {message}"
        print(_shortened(message), file=sys.stderr)
        return EXIT_USAGE
    except ValueError as error:  # a check in freerot that the parser could not make
        print(_shortened(f"{command}: error: {error}"), file=sys.stderr)
        return EXIT_USAGE
    except BrokenPipeError:  # a reader such as `head` that has all it wants
        _silence_stdout()
        return 0
    except OSError as error:  # a name the system refuses: too long, a loop, not a folder
        name = "" if error.filename is None else f"{shown(str(error.filename))}: "
        print(_shortened(f"{command}: error: {name}{os_reason(error)}"), file=sys.stderr)
        return EXIT_USAGE
    except ImportError as error:
        missing = _missing_app_package(error)
        if missing is None:
            raise
        print(
            f"{command}: error: this needs the app's extra packages ({missing} is missing): "
            "pip install 'freerot[app]'",
            file=sys.stderr,
        )
        return EXIT_USAGE
    except KeyboardInterrupt:  # Ctrl-C: one line, the reader child and its folder gone by now
        print(f"{command}: interrupted", file=sys.stderr)
        return 128 + 2  # as a shell reports a command ended by SIGINT
    return 0


def _silence_stdout() -> None:
    """Point stdout at the null device, so that Python's flush at exit finds no broken pipe."""
    with contextlib.suppress(OSError, ValueError):
        null = os.open(os.devnull, os.O_WRONLY)
        os.dup2(null, sys.stdout.fileno())
        os.close(null)


if __name__ == "__main__":
    sys.exit(main())
