"""The angle control: a slider in 0.1° steps, a spin box, and play/pause."""

from __future__ import annotations

from PySide6.QtCore import QT_TRANSLATE_NOOP, QSignalBlocker, Qt
from PySide6.QtWidgets import (
    QCheckBox,
    QComboBox,
    QDoubleSpinBox,
    QGridLayout,
    QHBoxLayout,
    QLabel,
    QPushButton,
    QSlider,
    QWidget,
)

from app.core.lesson import ANGLE_LIMIT, Lesson
from app.qt.animation import MODES, SPIN, Animator
from app.qt.controls import accessible
from app.qt.controls.labels import heading
from app.qt.controls.updates import ShownUpdates
from app.qt.state import RotationState

TICKS_PER_DEGREE = 10
#: The names of the Play modes (the texts of :data:`app.qt.animation.MODES`), for the translation.
MODE_NAMES = (
    QT_TRANSLATE_NOOP("AngleControl", "Turn from 0 to θ"),
    QT_TRANSLATE_NOOP("AngleControl", "Spin"),
)


class AngleControl(QWidget):
    """Set θ with a slider or a spin box, and play it."""

    def __init__(
        self, state: RotationState, animator: Animator, parent: QWidget | None = None
    ) -> None:
        super().__init__(parent)
        self.state = state
        self.animator = animator
        layout = QGridLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        layout.addWidget(heading(self.tr("Angle θ")), 0, 0)
        self.spin = QDoubleSpinBox()
        self.spin.setRange(-ANGLE_LIMIT, ANGLE_LIMIT)
        self.spin.setDecimals(1)
        self.spin.setSingleStep(1.0)
        self.spin.setSuffix("°")
        self.spin.setKeyboardTracking(False)
        layout.addWidget(self.spin, 0, 1)
        self.slider = QSlider(Qt.Orientation.Horizontal)
        limit = int(ANGLE_LIMIT * TICKS_PER_DEGREE)
        self.slider.setRange(-limit, limit)
        self.slider.setPageStep(15 * TICKS_PER_DEGREE)
        self.slider.setTickInterval(90 * TICKS_PER_DEGREE)
        self.slider.setTickPosition(QSlider.TickPosition.TicksBelow)
        layout.addWidget(self.slider, 1, 0, 1, 2)
        play_row = QHBoxLayout()
        self.play = QPushButton(self.tr("▶ Play"))
        self.play.setToolTip(self.tr("Play or pause (Space)"))
        play_row.addWidget(self.play)
        self.mode = QComboBox()
        for mode, text in MODES.items():
            self.mode.addItem(self.tr(text), mode)
        self.mode.setToolTip(
            self.tr(
                "Turn from 0 to θ: show the turn and stop at θ, the lesson unchanged.\n"
                "Spin: turn on from the current angle."
            )
        )
        self.mode.setCurrentIndex(list(MODES).index(animator.mode))
        play_row.addWidget(self.mode)
        play_row.addWidget(QLabel(self.tr("Speed")))
        self.speed = QDoubleSpinBox()
        self.speed.setRange(1.0, 720.0)
        self.speed.setDecimals(0)
        self.speed.setSuffix(" °/s")
        self.speed.setValue(animator.speed)
        play_row.addWidget(self.speed)
        self.loop = QCheckBox(self.tr("Loop"))
        self.loop.setChecked(animator.loop)
        self.loop.setEnabled(animator.mode == SPIN)
        play_row.addWidget(self.loop)
        play_row.addStretch(1)
        layout.addLayout(play_row, 2, 0, 1, 2)
        accessible.name(
            self.spin, self.tr("Angle θ, in degrees"), self.tr("From −360 to 360; Enter applies")
        )
        accessible.name(
            self.slider,
            self.tr("Angle θ slider, in tenths of a degree"),
            self.tr("Left and Right turn by 1°, Up and Down by 0.1°"),
        )
        accessible.name(self.play, self.tr("Play"), self.tr("Play or pause (Space)"))
        accessible.name(self.mode, self.tr("Play mode"))
        accessible.name(self.speed, self.tr("Speed, in degrees per second"))
        accessible.name(self.loop, self.tr("Loop the spin"))

        self.slider.valueChanged.connect(self._on_slider_change)
        self.spin.valueChanged.connect(self._on_spin_change)
        self.play.clicked.connect(animator.toggle)
        self.speed.valueChanged.connect(self._on_speed_change)
        self.loop.toggled.connect(self._on_loop_change)
        self.mode.currentIndexChanged.connect(self._on_mode_change)
        animator.playing_changed.connect(self._on_playing_change)
        # At the panels' readable rate while a play runs: the slider and the box are
        # redrawn ten times a second, and the scene is not held back by their painting.
        self.updates = ShownUpdates(self, state, self._on_lesson_change)

    def _on_slider_change(self, ticks: int) -> None:
        self.state.set_angle(ticks / TICKS_PER_DEGREE)

    def _on_spin_change(self, degrees: float) -> None:
        self.state.set_angle(degrees)

    def _on_speed_change(self, speed: float) -> None:
        was_playing = self.animator.playing
        self.animator.stop()
        self.animator.speed = speed
        if was_playing:
            self.animator.start()

    def _on_loop_change(self, loop: bool) -> None:
        self.animator.loop = loop

    def _on_mode_change(self, _index: int) -> None:
        self.animator.stop()
        self.animator.mode = str(self.mode.currentData())
        self.loop.setEnabled(self.animator.mode == SPIN)

    def _on_playing_change(self, playing: bool) -> None:
        self.play.setText(self.tr("⏸ Pause") if playing else self.tr("▶ Play"))
        self.play.setAccessibleName(self.tr("Pause") if playing else self.tr("Play"))

    def _on_lesson_change(self, lesson: Lesson) -> None:
        ticks = round(lesson.angle * TICKS_PER_DEGREE)
        if self.slider.value() != ticks:
            with QSignalBlocker(self.slider):
                self.slider.setValue(ticks)
        if self.spin.value() != round(lesson.angle, 1):
            with QSignalBlocker(self.spin):
                self.spin.setValue(lesson.angle)
