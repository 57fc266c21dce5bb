# ruff: noqa: E501 - each English text is one source string, as the translation holds it.
"""The interface's own words for what the core and the library say in English.

The freerot library and ``app.core`` speak English; the strings below are
their English text with the numbers taken out (see :func:`app.qt.i18n.template`),
marked for ``pyside6-lupdate`` so that the Chinese translation covers them.
"""

from __future__ import annotations

import re

import numpy as np
from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication

import freerot as fr
from app.core.formatting import number
from app.core.lesson import Lesson
from app.core.step_order import swap_ghost
from app.io import models
from app.qt.i18n import library_text, tr_args

#: The library's step names, explanations and errata, by their English text.
LIBRARY_STRINGS = (
    QT_TRANSLATE_NOOP(
        "freerot",
        "sin, cos and tan take radians, as in cos(pi/%1); write ° or deg for degrees, as in cos(%2°) or cos(%3deg). pi and π are both known.",
    ),
    QT_TRANSLATE_NOOP(
        "freerot", "No motion at all: the identity. Every point stays; any line is an axis."
    ),
    QT_TRANSLATE_NOOP(
        "freerot",
        "A pure translation by %1 along (%2, %3, %4): no point stays, and there is no axis of rotation.",
    ),
    QT_TRANSLATE_NOOP(
        "freerot",
        "A turn by θ = %1° about the line through u = (%2, %3, %4) (its point nearest the origin) along c = (%5, %6, %7), with no slide: a rotation, as in the paper.",
    ),
    QT_TRANSLATE_NOOP(
        "freerot",
        "A turn by θ = %1° about the line through u = (%2, %3, %4) (its point nearest the origin) along c = (%5, %6, %7), and a slide of %8 along c: a screw motion.",
    ),
    QT_TRANSLATE_NOOP("freerot", "Translate by −u"),
    QT_TRANSLATE_NOOP(
        "freerot",
        "Move the whole scene by −u = (%1, %2, %3), so that the axis point u = (%4, %5, %6) comes to the origin and the axis passes through O.",
    ),
    QT_TRANSLATE_NOOP("freerot", "Rotate about X by α"),
    QT_TRANSLATE_NOOP(
        "freerot",
        "Turn about the X axis by α = %1°, until the axis lies in the XZ plane: c becomes (%2, %3, %4).",
    ),
    QT_TRANSLATE_NOOP("freerot", "Rotate about Y by β"),
    QT_TRANSLATE_NOOP(
        "freerot",
        "Turn about the Y axis by β = %1°, until the axis lies along +Z: the rotation axis is now the Z axis.",
    ),
    QT_TRANSLATE_NOOP("freerot", "Rotate about Z by θ"),
    QT_TRANSLATE_NOOP(
        "freerot",
        "The rotation itself: turn by θ = %1° about Z, which is now the rotation axis (§%2's plane rotation in the XY plane).",
    ),
    QT_TRANSLATE_NOOP("freerot", "Undo the Y rotation: −β"),
    QT_TRANSLATE_NOOP("freerot", "Turn back about Y by −β = %1°; Ry(−β) = Ry(β)ᵀ."),
    QT_TRANSLATE_NOOP("freerot", "Undo the X rotation: −α"),
    QT_TRANSLATE_NOOP(
        "freerot", "Turn back about X by −α = %1°; the axis has its own direction c again."
    ),
    QT_TRANSLATE_NOOP("freerot", "Translate back by +u"),
    QT_TRANSLATE_NOOP(
        "freerot",
        "Move everything back by +u = (%1, %2, %3): the axis is where it started, and the object has turned by θ about it.",
    ),
    QT_TRANSLATE_NOOP(
        "freerot",
        "Move the scene by −u = (%1, %2, %3), so that the frame's origin u = (%4, %5, %6) comes to O: the p − u of equation (%7).",
    ),
    QT_TRANSLATE_NOOP("freerot", "Into the axis frame: Aᵀ"),
    QT_TRANSLATE_NOOP(
        "freerot",
        "Apply Aᵀ, equation (%1): the frame A (a = (%2, %3, %4), b = (%5, %6, %7), c = (%8, %9, %10)) is carried onto the world axes, a onto X, b onto Y and the rotation axis c onto Z.",
    ),
    QT_TRANSLATE_NOOP("freerot", "In the axis frame the axis is Z: turn by θ = %1° with Rz(θ)."),
    QT_TRANSLATE_NOOP("freerot", "Back to the world: A"),
    QT_TRANSLATE_NOOP(
        "freerot",
        "Apply A, equation (%1): the world axes go back onto a, b, c, and the rotation axis is along c again.",
    ),
    QT_TRANSLATE_NOOP(
        "freerot",
        "Add u = (%1, %2, %3) back, the + u of equation (%4): the point has turned by θ about the axis through u.",
    ),
    QT_TRANSLATE_NOOP("freerot", "θ = %1, so nothing turns: this step is the identity."),
    QT_TRANSLATE_NOOP(
        "freerot",
        "The rotation itself: a half turn (θ = %1°) about Z, which is now the rotation axis; every point goes to the opposite side of it.",
    ),
    QT_TRANSLATE_NOOP(
        "freerot", "In the axis frame the axis is Z: turn by θ = %1° with Rz(θ); a half turn."
    ),
    QT_TRANSLATE_NOOP("freerot", "The origin is already on the axis (u = %1), so nothing moves."),
    QT_TRANSLATE_NOOP(
        "freerot",
        "The axis lies along ±X, so a turn about X cannot move it: α is undefined and this step is the identity (α = %1).",
    ),
    QT_TRANSLATE_NOOP("freerot", "Step %1 was the identity, so is its inverse."),
    QT_TRANSLATE_NOOP("freerot", "u = %1, so nothing moves: the rotation is complete."),
    QT_TRANSLATE_NOOP(
        "freerot", "The axis already lies in the XZ plane (c2 = %1), so this step is the identity."
    ),
    QT_TRANSLATE_NOOP(
        "freerot", "The axis already lies along +Z (c1 = %1), so this step is the identity."
    ),
    QT_TRANSLATE_NOOP("freerot", "The axis is +Z, so A = I and this step is the identity."),
    QT_TRANSLATE_NOOP("freerot", "A = I, so this step is the identity too."),
    QT_TRANSLATE_NOOP(
        "freerot",
        "After step %1 the axis already lies along +Z (c1 = %2): this step is the identity.",
    ),
    QT_TRANSLATE_NOOP("freerot", "r23 and r32: a plus sign where a product belongs"),
    QT_TRANSLATE_NOOP(
        "freerot",
        "Every off-diagonal entry has the form ±sinθ·ck + (%1−cosθ)·ci·cj, as r21 and r31 in the paper's own working show; with + c3 the printed matrix is not orthogonal.",
    ),
    QT_TRANSLATE_NOOP("freerot", "§%1, formula (%2)"),
    QT_TRANSLATE_NOOP("freerot", "the product X Y Z Z⁻¹ Y⁻¹ X⁻¹ cancels to the identity"),
    QT_TRANSLATE_NOOP(
        "freerot",
        "In the printed order Z·Z⁻¹, then Y·Y⁻¹ and X·X⁻¹ cancel, so it rotates nothing; the alignments Rx, Ry act first, Rz(θ) turns, and their inverses act last.",
    ),
    QT_TRANSLATE_NOOP("freerot", "§%1, the composite of §%2"),
    QT_TRANSLATE_NOOP("freerot", "the Gram–Schmidt step and the projection are garbled"),
    QT_TRANSLATE_NOOP(
        "freerot",
        "Gram–Schmidt subtracts from v2 its component along v1, (v1·v2)·v1, and the projection onto the plane subtracts from v0 its component along the unit axis v3; the printed forms subtract a scaled copy of the vector itself and use v0′ before it is defined.",
    ),
    QT_TRANSLATE_NOOP("freerot", "§%1, step %2 and step %3"),
)

#: What app.core says in English: the comparison's titles and costs, the practice's
#: exercises and score, by their English text as well.
CORE_STRINGS = (
    QT_TRANSLATE_NOOP("freerot", "Composite, %1 steps (§%2)"),
    QT_TRANSLATE_NOOP("freerot", "Change of frame A·Rz·Aᵀ (§%1)"),
    QT_TRANSLATE_NOOP("freerot", "Closed form, formula (%1) (§%2)"),
    QT_TRANSLATE_NOOP("freerot", "Cylindrical, per point (§%1–§%2)"),
    QT_TRANSLATE_NOOP("freerot", "α, β: %1× %2+ %3√ %4÷; θ: %5 trig; six %6×%7 products: %8× %9+"),
    QT_TRANSLATE_NOOP("freerot", "%1 steps in turn: %2× %3+"),
    QT_TRANSLATE_NOOP(
        "freerot",
        "§%1: “a product of a lot of triangle rotations and translations … too many variables to calculate the intermediate … no efficiencies, the accuracy is also unknown.”",
    ),
    QT_TRANSLATE_NOOP("freerot", "A: %1× %2+ %3√ %4÷; A·Rz(θ)·Aᵀ: %5× %6+ and %7 trig"),
    QT_TRANSLATE_NOOP("freerot", "with M: %1× %2+"),
    QT_TRANSLATE_NOOP(
        "freerot",
        "§%1–§%2: the new frame needs dot and cross products, and the paper calls the geometric route “quite time-consuming”; A's first two columns are arbitrary (§%3).",
    ),
    QT_TRANSLATE_NOOP("freerot", "formula (%1): %2× %3+ and %4 trig; t = u − R·u: %5× %6+"),
    QT_TRANSLATE_NOOP(
        "freerot", "§%1–§%2: “its parameter is only a ‘c’ vector”; “simple and easy to use”."
    ),
    QT_TRANSLATE_NOOP("freerot", "no matrix: cos θ and sin θ once"),
    QT_TRANSLATE_NOOP(
        "freerot", "h = (p−u)·c, r = p−u−h·c, c×r, then u + h·c + cos θ·r + sin θ·c×r: %1× %2+"
    ),
    QT_TRANSLATE_NOOP(
        "freerot",
        "§%1–§%2: each point is located by its relative displacement in the new frame, “merely a geometric algebra approach”.",
    ),
    QT_TRANSLATE_NOOP(
        "freerot",
        "Y was chosen: of the world axes it is the most nearly perpendicular to c (|c2| = %1 is the smallest component)",
    ),
    QT_TRANSLATE_NOOP(
        "freerot",
        "X was chosen: of the world axes it is the most nearly perpendicular to c (|c1| = %1 is the smallest component)",
    ),
    QT_TRANSLATE_NOOP("freerot", "given"),
    QT_TRANSLATE_NOOP(
        "freerot",
        "Rotate by θ = %1° about the axis through the origin along (%2, %3, %4). Make c unit length, then give the nine entries of R to %5 decimals, or exactly: each is right within ±%6.",
    ),
    QT_TRANSLATE_NOOP(
        "freerot",
        "For the axis through the origin along (%1, %2, %3), find the composite's angles: α, the turn about X that brings the axis into the XZ plane, and β, the turn about Y that then brings it onto +Z. Give them in degrees: each is right within ±%4°.",
    ),
    QT_TRANSLATE_NOOP(
        "freerot",
        "Did you mean %1°? sin, cos and tan read %2 as radians; type %3° or %4deg.",
    ),
    QT_TRANSLATE_NOOP(
        "freerot",
        "not exact: the direction (%1, %2, %3) is not made of whole numbers from %4 to %5",
    ),
    QT_TRANSLATE_NOOP("freerot", "not exact: θ = %1° is not a multiple of %2°"),
    QT_TRANSLATE_NOOP(
        "freerot", "not exact: u has %1, not a number of at most %2 decimals within ±%3"
    ),
    QT_TRANSLATE_NOOP("freerot", "R and M are exact."),
    QT_TRANSLATE_NOOP(
        "freerot",
        "R and M: not exact: the direction (%1, %2, %3) is not made of whole numbers from %4 to %5.",
    ),
    QT_TRANSLATE_NOOP("freerot", "R and M: not exact: θ = %1° is not a multiple of %2°."),
    QT_TRANSLATE_NOOP(
        "freerot",
        "R is exact. M: not exact: u has %1, not a number of at most %2 decimals within ±%3.",
    ),
    QT_TRANSLATE_NOOP("freerot", "Score: no exercise answered yet."),
    QT_TRANSLATE_NOOP("freerot", "Score: %1 of %2 solved, %3 at the first check."),
    QT_TRANSLATE_NOOP(
        "freerot",
        "Z was chosen: of the world axes it is the most nearly perpendicular to c (|c3| = %1 is the smallest component)",
    ),
)

#: A practice verdict: which entry, where it comes from, and a hint.
VERDICT = re.compile(
    r"^(?P<name>\S+) is not right: it comes from (?P<formula>.+?)\.(?P<hint> .*)?$"
)
#: An answer refused for its length before it is read.
TOO_LONG = re.compile(
    r"^(?P<name>\S+): expected a number of at most (?P<limit>\d+) characters, "
    r"got (?P<length>\d+) characters$"
)
#: An answer that is not a number.
NOT_A_NUMBER = re.compile(
    r"^(?P<name>\S+): expected a number such as (?P<examples>.+), got (?P<got>.*)$"
)


def verdict_text(message: str) -> str:
    """A practice verdict in the interface's language; the formulas in it stay as they are."""
    found = VERDICT.match(message)
    if found is not None:
        text = tr_args(
            QCoreApplication.translate("Practice", "%1 is not right: it comes from %2."),
            found["name"],
            found["formula"],
        )
        hint = (found["hint"] or "").strip()
        return text + (" " + library_text(hint) if hint else "")
    found = TOO_LONG.match(message)
    if found is not None:
        return tr_args(
            QCoreApplication.translate(
                "Practice", "%1: expected a number of at most %2 characters, got %3 characters"
            ),
            found["name"],
            found["limit"],
            found["length"],
        )
    found = NOT_A_NUMBER.match(message)
    if found is not None:
        return tr_args(
            QCoreApplication.translate("Practice", "%1: expected a number such as %2, got %3"),
            found["name"],
            found["examples"],
            found["got"],
        )
    return library_text(message)


#: The built-in models' names.
MODEL_TITLES = {
    "airplane": QT_TRANSLATE_NOOP("Models", "Airplane"),
    "ant": QT_TRANSLATE_NOOP("Models", "Ant"),
    "die": QT_TRANSLATE_NOOP("Models", "Die"),
    "letter F": QT_TRANSLATE_NOOP("Models", "Letter F"),
    "chair": QT_TRANSLATE_NOOP("Models", "Chair"),
}


def model_title(name: str) -> str:
    """A built-in model's name in the interface's language."""
    title = MODEL_TITLES.get(name, models.BUILTIN_TITLES.get(name, name))
    return QCoreApplication.translate("Models", str(title))


def caption_text(lesson: Lesson) -> str:
    """What the scene's caption says, in the interface's language.

    The same words as :func:`app.core.placement.caption`, which exports use.
    """
    return _step_caption(lesson) + _swapped_caption(lesson)


def _swapped_caption(lesson: Lesson) -> str:
    if not lesson.swapped:
        return ""
    if swap_ghost(lesson) is None:  # steps that commute here: the rotation, and no ghost
        words = QCoreApplication.translate(
            "Caption", " · steps %1 and %2 swapped, still the rotation"
        )
        return tr_args(words, lesson.swapped, lesson.swapped + 1)
    return tr_args(
        QCoreApplication.translate("Caption", " · steps %1 and %2 swapped, see the ghost"),
        lesson.swapped,
        lesson.swapped + 1,
    )


def _step_caption(lesson: Lesson) -> str:
    if lesson.step == 0:
        return tr_args(
            QCoreApplication.translate("Caption", "Rotation by θ = %1° about the axis"),
            number(lesson.angle, significant=6),
        )
    decomposition = fr.decompose(lesson.axis, lesson.angle, lesson.method, degrees=True)
    count = len(decomposition.steps)
    step = decomposition.steps[lesson.step - 1]
    text = tr_args(
        QCoreApplication.translate("Caption", "Step %1 of %2: %3"),
        lesson.step,
        count,
        library_text(step.name),
    )
    if step.angle is not None:
        text += f" ({number(float(np.degrees(step.angle)), 1)}°)"
    return text.replace("-", "−")


def step_name(step: fr.Step) -> str:
    """A step's short name in the interface's language."""
    return library_text(step.name)


def step_explanation(step: fr.Step) -> str:
    """A step's explanation in the interface's language."""
    return library_text(step.explanation)
