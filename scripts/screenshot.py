"""Screenshot the whole window with QWidget.grab().

    python scripts/screenshot.py OUT.png [--size 1600x1000] [--step K] [--method frame]
        [--tab steps|frame|errata|practice] [--bottom matrix|compare] [--wrong-ghost]
        [--point X,Y,Z] [--direction X,Y,Z] [--angle DEG] [--practice-demo] [--presentation]
        [--large steps|frame|plane|errata|practice|matrix|compare]
        [--model FILE] [--drag X,Y,Z] [--about] [--look axis|x|y|z|iso] [--orbit X,Y,Z]
        [--probe X,Y,Z] [--coordinates] [--two-turns X,Y,Z:DX,DY,DZ:DEG] [--scroll]
        [--theme system|light|dark] [--language en|zh_CN] [--first-launch] [--classic-colours]
        [--tabs N] [--exact] [--mistake NAME] [--swap K] [--backwards land|turn|step]

Run it on a screen (or under scripts/headless); it opens the lesson, waits
for the first frames, saves and quits. ``--first-launch`` sizes the window
to the screen as a first launch does, instead of ``--size``. ``--tabs N`` presses Tab N
times from the scene, to show where the focus ring stands. ``--about`` opens
Help > About and paints it over the middle of the window. ``--practice-demo`` types an answer
with one wrong entry and checks it, to show the verdicts. ``--backwards KIND`` poses one
exercise of the paper run backwards (about the axis through (1, −1, 0) along (1, 2, 2),
90°) in the Practice panel, in front.
"""

import argparse
import tempfile

from PySide6.QtCore import QSettings, QTimer
from PySide6.QtGui import QPainter
from PySide6.QtWidgets import QApplication, QMessageBox

from app.core.lesson import Lesson
from app.core.practice import Exercise
from app.qt.about import set_up_application
from app.qt.state import RotationState
from app.qt.window import MainWindow


def _triple(text: str) -> tuple[float, float, float]:
    x, y, z = (float(v) for v in text.split(","))
    return (x, y, z)


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("out")
    parser.add_argument("--size", default="1600x1000")
    parser.add_argument("--point", type=_triple, default=(0.2, 0.0, 0.0))
    parser.add_argument("--direction", type=_triple, default=(1.0, 1.0, 1.0))
    parser.add_argument("--angle", type=float, default=60.0)
    parser.add_argument("--method", default="composite")
    parser.add_argument("--step", type=int, default=0)
    parser.add_argument("--tab", default="steps")
    parser.add_argument("--bottom", default="matrix")
    parser.add_argument("--wrong-ghost", action="store_true")
    parser.add_argument("--practice-demo", action="store_true")
    parser.add_argument("--presentation", action="store_true")
    parser.add_argument("--large", help="in presentation, the panel shown large")
    parser.add_argument("--model", help="a mesh file to load as the model")
    parser.add_argument("--drag", type=_triple, help="drag the tip handle to this point")
    parser.add_argument("--about", action="store_true", help="show Help > About over the window")
    parser.add_argument("--look", help="a camera view: axis, x, y, z or iso")
    parser.add_argument("--orbit", type=_triple, help="the orbit point")
    parser.add_argument("--probe", type=_triple, help="the point p of §1 and §4")
    parser.add_argument("--coordinates", action="store_true", help="draw p's coordinates")
    parser.add_argument("--two-turns", help="a second turn, POINT:DIRECTION:DEGREES")
    parser.add_argument("--mistake", help="a common mistake, drawn and shown in its panel")
    parser.add_argument("--scroll", action="store_true", help="scroll the tab to its end")
    parser.add_argument("--theme", default="system")
    parser.add_argument("--language", default="")
    parser.add_argument("--classic-colours", action="store_true")
    parser.add_argument("--first-launch", action="store_true")
    parser.add_argument("--tabs", type=int, default=0, help="press Tab this many times")
    parser.add_argument("--exact", action="store_true", help="tick Exact values in the panels")
    parser.add_argument("--swap", type=int, default=0, help="swap this step with the next")
    parser.add_argument("--backwards", help="pose a backwards exercise: land, turn or step")
    args = parser.parse_args()
    width, height = (int(v) for v in args.size.split("x"))
    application = QApplication([])
    set_up_application(application)
    font = application.font()
    font.setPointSizeF(11.0)
    application.setFont(font)
    settings = QSettings(tempfile.mktemp(suffix=".ini"), QSettings.Format.IniFormat)
    settings.setValue("view/theme", args.theme)
    settings.setValue("view/classic_colours", args.classic_colours)
    if args.language:
        settings.setValue("view/language", args.language)
    lesson = Lesson(
        point=args.point, direction=args.direction, angle=args.angle, method=args.method
    )
    state = RotationState(lesson)
    window = MainWindow(state, settings)
    if not args.first_launch:
        window.resize(width, height)
    window.show()
    state.set_step(args.step)
    if args.swap:
        state.set_swapped(args.swap)
    if args.wrong_ghost:
        state.set_view(wrong_ghost=True)
    window.docks[args.tab].raise_()
    window.docks[args.bottom].raise_()
    if args.exact:
        window.steps_panel.exact.setChecked(True)
        window.matrix_panel.exact.setChecked(True)
    if args.practice_demo:
        panel = window.practice_panel
        panel.pose(Exercise((1, 2, 2), 90.0))
        answer = panel.session.exercise.rotation
        for i, row in enumerate(panel.entries):
            for j, field in enumerate(row):
                field.setText(f"{answer[i, j] + 0.0:.3f}")
        panel.entries[1][2].setText(f"{answer[2, 1]:.3f}")
        panel.check()

    if args.backwards:
        from dataclasses import replace

        from app.core.backwards import BackwardsExercise

        window.docks["practice"].raise_()
        step, change = (3, "sine-sign") if args.backwards == "step" else (0, "")
        exercise = BackwardsExercise(args.backwards, (1, -1, 0), (1, 2, 2), 90.0)
        window.practice_panel.pose(replace(exercise, wrong_step=step, wrong_change=change))

    if args.model:
        from app.io.models import load_model

        window.library.adopt(args.model, load_model(args.model))
        state.set_model(args.model)
    if args.drag:
        window.handles._moved_tip(args.drag)
        window.apply_pending_axis()
    if args.orbit:
        state.set_orbit_point(args.orbit)
    if args.probe:
        state.set_probe_point(args.probe)
    if args.coordinates:
        state.set_view(coordinates=True)
    if args.look:
        window.look(args.look)
    if args.two_turns:
        point, direction, degrees = args.two_turns.split(":")
        dialog = window.two_turns
        for boxes, values in ((dialog.point, point), (dialog.direction, direction)):
            for box, value in zip(boxes, _triple(values), strict=True):
                box.setValue(value)
        dialog.angle.setValue(float(degrees))
        dialog.show()
    if args.mistake:
        window.menu_bar.mistakes.actions[args.mistake].trigger()
    if args.presentation:
        if args.large:
            window.presentation.show_large(args.large)
        # After the first frames, as a teacher presses F11: entered before the window has
        # drawn once, the scene stays blank behind the presentation's hold.
        QTimer.singleShot(1000, window.presentation.enter)

    about_dialog = []
    if args.about:
        QTimer.singleShot(1000, lambda: about_dialog.append(window.show_about()))

    def grab() -> None:
        if args.tabs:
            from PySide6.QtCore import Qt
            from PySide6.QtTest import QTest

            window.activateWindow()
            window.plotter.setFocus()
            for _ in range(args.tabs):
                QTest.keyClick(window.focusWidget() or window.plotter, Qt.Key.Key_Tab)
            QApplication.processEvents()
        if args.scroll:
            from PySide6.QtWidgets import QScrollArea

            bar = window.docks[args.tab].findChild(QScrollArea).verticalScrollBar()
            bar.setValue(bar.maximum())
            QApplication.processEvents()
        picture = window.grab()
        if about_dialog:
            dialog = about_dialog[0].grab()
            painter = QPainter(picture)
            painter.drawPixmap(
                (picture.width() - dialog.width()) // 2,
                (picture.height() - dialog.height()) // 2,
                dialog,
            )
            painter.end()
            about_dialog[0].close()
        picture.save(args.out)
        window.document.ask_to_save = lambda: QMessageBox.StandardButton.Discard
        window.close()
        application.quit()

    def grab_when_ready(waited: int = 0) -> None:
        # Presentation fits its type once the window is full screen.
        presentation = window.presentation
        fitted = presentation.type_sizes and not presentation.fitting
        if args.presentation and not (fitted and not presentation.hold.holding) and waited < 10000:
            QTimer.singleShot(200, lambda: grab_when_ready(waited + 200))
            return
        QTimer.singleShot(500, grab)

    QTimer.singleShot(1500, grab_when_ready)
    application.exec()


if __name__ == "__main__":
    main()
