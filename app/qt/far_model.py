"""The question asked when an opened model lies far from the axis."""

from __future__ import annotations

from collections.abc import Callable

from PySide6.QtCore import QCoreApplication, QObject, Qt
from PySide6.QtWidgets import QMessageBox, QWidget

from app.core.safe_read import display_name
from app.qt.controls.numbers import number, vector
from app.qt.i18n import tr_args
from app.scene.scene import Scene


class FarModelQuestion(QObject):
    """Offers to put u at the centre of a model opened far from the axis.

    A part from a CAD file often sits far from the origin, and so from the axis: the
    camera frames its orbit, and the part itself is a dot. The window asks rather than
    moves u.

    Parameters
    ----------
    scene : Scene
        Which says where the model lies.
    put_u_at_model : callable
        Moves u, if the answer is yes.
    window : QWidget
        Over which the question opens.

    Attributes
    ----------
    question : QMessageBox or None
        The question while it waits for its answer.
    """

    def __init__(self, scene: Scene, put_u_at_model: Callable[[], None], window: QWidget) -> None:
        super().__init__(window)
        self.scene = scene
        self.put_u_at_model = put_u_at_model
        self.window = window
        self.question: QMessageBox | None = None

    def offer(self, path: object) -> None:
        """Ask, without waiting, whether u should move to the centre of the model at ``path``."""
        place = self.scene.placement
        if place is None or not place.far_from_axis:
            return
        translate = QCoreApplication.translate
        box = QMessageBox(
            QMessageBox.Icon.Question,
            translate("MainWindow", "The model is far from the axis"),
            tr_args(
                translate(
                    "MainWindow",
                    "%1 lies %2 from the axis and is %3 across: beside its orbit it is too "
                    "small to see. Put the axis point u at the model's centre, %4? "
                    "Model > Put u at the model's centre does it later too.",
                ),
                display_name(str(path)),
                number(place.distance, significant=4),
                number(2 * place.radius, significant=3),
                vector(place.centre, 3),
            ),
            parent=self.window,
        )
        # A file's name is text, never markup to render.
        box.setTextFormat(Qt.TextFormat.PlainText)
        move = box.addButton(
            translate("MainWindow", "Put u at its centre"), QMessageBox.ButtonRole.AcceptRole
        )
        box.addButton(translate("MainWindow", "Keep u"), QMessageBox.ButtonRole.RejectRole)
        box.setDefaultButton(move)
        box.setAttribute(Qt.WidgetAttribute.WA_DeleteOnClose)
        move.clicked.connect(self.put_u_at_model)
        box.finished.connect(self._answered)
        self.question = box
        # Not exec(): the window keeps answering while the question waits.
        box.open()

    def _answered(self, _result: int) -> None:
        self.question = None
