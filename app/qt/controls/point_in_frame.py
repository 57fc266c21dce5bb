"""§4 for one point: x = Aᵀ(p − u) and p = A·x + u with the numbers, and §3's names beside §5's."""

from __future__ import annotations

from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, Qt
from PySide6.QtWidgets import QCheckBox, QLabel, QVBoxLayout, QWidget

from app.core.lesson import Lesson
from app.core.sections import FrameCoordinates
from app.qt.controls import accessible
from app.qt.controls.formula import FormulaLabel
from app.qt.controls.labels import heading
from app.qt.controls.numbers import in_eps, number, vector
from app.qt.controls.probe_row import ProbePointRow
from app.qt.i18n import tr_args
from app.qt.state import RotationState

NAMING = QT_TRANSLATE_NOOP(
    "PointInFrame",
    "§3 calls v1 the new X axis, v2′ the new Y and v3 = v1 × v2′ the new Z. "
    "This app, like §5, puts the axis last: c = v1 is the new Z, and a = v2′/|v2′|, "
    "b = c × a = v3 span the plane of the turn. So (a, b, c) is §3's (Y, Z, X) "
    "renamed in turn, still right-handed, and (X, Y, Z) here are §3's (y, z, x).",
)


class PointInFrame(QWidget):
    """Equations (1) and (2) of §4 for the point p, live.

    Parameters
    ----------
    state : RotationState
        Where the row of p asks for a new p.

    Attributes
    ----------
    probe_row : ProbePointRow
        p, typed or picked.
    show_in_scene : QCheckBox
        Draws p's coordinates along a, b and c in the scene.
    """

    def __init__(self, state: RotationState, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        layout.addWidget(heading(self.tr("§4: a point p in the frame A, and back"), wrap=True))
        self.probe_row = ProbePointRow(state)
        layout.addWidget(self.probe_row)
        layout.addWidget(FormulaLabel(r"$(1)\quad x = A^{T}\,(p - u)$", scale=1.2))
        self.to_frame = QLabel()
        layout.addWidget(
            FormulaLabel(r"$(2)\quad p = A\,x + u = X\,a + Y\,b + Z\,c + u$", scale=1.2)
        )
        self.from_frame = QLabel()
        for label in (self.to_frame, self.from_frame):
            label.setTextFormat(Qt.TextFormat.RichText)
            label.setWordWrap(True)
            label.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        layout.insertWidget(layout.count() - 1, self.to_frame)
        layout.addWidget(self.from_frame)
        self.round_trip = QLabel()
        self.round_trip.setWordWrap(True)
        layout.addWidget(self.round_trip)
        # The short title fits a narrow side dock; a check box's text cannot wrap.
        self.show_in_scene = QCheckBox(self.tr("Draw p's coordinates in the scene"))
        self.show_in_scene.setToolTip(self.tr("Draw p's coordinates along a, b and c in the scene"))
        accessible.name(self.show_in_scene, self.tr("Draw p's coordinates in the scene"))
        layout.addWidget(self.show_in_scene)
        layout.addWidget(heading(self.tr("§3's names and §5's")))
        naming = QLabel(QCoreApplication.translate("PointInFrame", str(NAMING)))
        naming.setWordWrap(True)
        layout.addWidget(naming)
        self._shown: tuple[object, ...] | None = None

    def show_point(self, lesson: Lesson, coordinates: FrameCoordinates) -> None:
        """Show (1) and (2) for ``coordinates`` of the lesson's frame."""
        self._show_check(lesson.view.coordinates)
        key = (
            coordinates.p.tobytes(),
            coordinates.u.tobytes(),
            coordinates.frame.tobytes(),
            lesson.probe_point is None,
        )
        if key == self._shown:
            return  # θ does not enter (1) or (2): nothing to redo while it plays
        self._shown = key
        x = coordinates.x
        self.probe_row.show_point(lesson, coordinates.p)
        self.to_frame.setText(
            f"x = Aᵀ·{vector(coordinates.p - coordinates.u, 3)} = <b>{vector(x)}</b>"
        )
        self.from_frame.setText(
            f"p = {number(x[0], 3)}·a + ({number(x[1], 3)})·b + ({number(x[2], 3)})·c + u"
            f" = <b>{vector(coordinates.back)}</b>"
        )
        self.round_trip.setText(
            tr_args(
                self.tr(
                    "Back through (2): max |A·x + u − p| = %1. "
                    "A is orthonormal, so Aᵀ undoes A: (1) and (2) are inverse."
                ),
                in_eps(coordinates.round_trip_error),
            )
        )

    def _show_check(self, on: bool) -> None:
        if self.show_in_scene.isChecked() != on:
            self.show_in_scene.blockSignals(True)
            self.show_in_scene.setChecked(on)
            self.show_in_scene.blockSignals(False)
