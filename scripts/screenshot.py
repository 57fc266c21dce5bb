"""Screenshot the whole window with QWidget.grab(): python scripts/screenshot.py OUT.png [WxH].

Run it on a screen (or under scripts/headless); it opens the default lesson
with the axis through the model, waits for the first frames, saves and quits.
"""

import sys
import tempfile

from PySide6.QtCore import QSettings, QTimer
from PySide6.QtWidgets import QApplication

from app.lesson import Lesson
from app.state import RotationState
from app.window import MainWindow


def main() -> None:
    out = sys.argv[1]
    width, height = (int(v) for v in (sys.argv[2] if len(sys.argv) > 2 else "1600x1000").split("x"))
    application = QApplication(sys.argv[:1])
    font = application.font()
    font.setPointSizeF(11.0)
    application.setFont(font)
    settings = QSettings(tempfile.mktemp(suffix=".ini"), QSettings.Format.IniFormat)
    lesson = Lesson(point=(0.2, 0.0, 0.0), direction=(1.0, 1.0, 1.0), angle=60.0)
    window = MainWindow(RotationState(lesson), settings)
    window.resize(width, height)
    window.show()

    def grab() -> None:
        window.grab().save(out)
        window.close()
        application.quit()

    QTimer.singleShot(1200, grab)
    application.exec()


if __name__ == "__main__":
    main()
