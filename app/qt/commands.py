"""What the window's menus and keys do to the lesson and the camera, beside the menus."""

from __future__ import annotations

from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, QObject
from PySide6.QtWidgets import QMessageBox, QWidget
from pyvistaqt import QtInteractor

from app.core.lesson import ANGLE_LIMIT
from app.qt.state import RotationState
from app.scene.scene import Scene

CONVENTIONS_HTML = QT_TRANSLATE_NOOP(
    "Conventions",
    """
<h3>Conventions</h3>
<ul>
<li><b>Right-handed frame.</b> X × Y = Z: with the right hand, X along the thumb, Y along
the index finger, Z along the middle finger.</li>
<li><b>Column vectors.</b> A point p moves to R·p; with the axis through u it moves to
R·(p − u) + u, which is M·(p, 1) with M = (R t; 0 1) and t = u − R·u.</li>
<li><b>Active rotation.</b> The object turns; the world frame stays.</li>
<li><b>Positive sense.</b> A positive θ turns counter-clockwise when seen from the tip of the
direction c looking back towards u: the right-hand rule, with the thumb along c and the
fingers curling the way the object turns.</li>
<li><b>Units.</b> The app speaks degrees; the freerot library takes radians unless
<code>degrees=True</code>.</li>
</ul>
""",
)

#: How far the arrow keys turn the angle, and with Shift.
ANGLE_STEP = 1.0
ANGLE_BIG_STEP = 10.0


class LessonCommands(QObject):
    """The lesson's and the camera's commands that more than one menu or key runs.

    Parameters
    ----------
    state : RotationState
    scene : Scene
    view : QtInteractor
        The scene's widget, drawn again after a change of the camera.
    window : QWidget
        Over which the dialogs open.
    """

    def __init__(
        self, state: RotationState, scene: Scene, view: QtInteractor, window: QWidget
    ) -> None:
        super().__init__(window)
        self.state = state
        self.scene = scene
        self.view = view
        self.window = window

    def nudge_angle(self, degrees: float) -> None:
        """Step the angle, staying within ±360°."""
        angle = self.state.lesson.angle + degrees
        self.state.set_angle(max(-ANGLE_LIMIT, min(ANGLE_LIMIT, angle)))

    def put_u_at_model(self) -> None:
        """Move the axis point u to the model's centre, keeping the direction c."""
        place = self.scene.placement
        if place is not None:
            self.state.set_axis(tuple(place.centre), self.state.lesson.direction)
            # The camera framed the orbit: now it frames the model, turning about itself.
            self.scene.fit_camera()

    def look(self, name: str) -> None:
        """Turn the camera to a named view; along the axis, also in parallel projection."""
        if name == "axis" and not self.state.lesson.view.parallel:
            self.state.set_view(parallel=True)
        self.scene.look(name)
        self.view.render()

    def blank(self, colour: str) -> None:
        """Blank the scene to ``colour``, or show it again if it is blanked."""
        self.scene.blank(None if self.scene.blanked else colour)

    def show_conventions(self) -> None:
        """Explain right-handedness, active rotation and the positive sense."""
        QMessageBox.information(
            self.window,
            QCoreApplication.translate("MainWindow", "freerot conventions"),
            QCoreApplication.translate("Conventions", str(CONVENTIONS_HTML)),
        )
