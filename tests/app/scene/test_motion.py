"""The motion groups: one VTK matrix per group, shared by its actors, updated in place."""

import numpy as np
import pytest

import freerot as fr
from app.core.lesson import Lesson, ViewOptions
from app.core.placement import frame_matrix, model_matrix, printed_matrix

GROUPS = {
    "moving": ("model", "orbit_marker", "orbit_radius"),
    "carried": ("axis", "axis_point", "orbit", "orbit_foot", "fixed_points"),
    "triad": ("frame_a", "frame_b", "frame_c", "coordinate_a", "probe", "arc_theta"),
    "printed": ("wrong_ghost",),
}


def _expected(lesson):
    moving = model_matrix(lesson)
    return {
        "moving": moving,
        "carried": np.eye(4) if lesson.step == 0 else moving,
        "triad": frame_matrix(lesson),
        "printed": printed_matrix(lesson),
    }


def _drawn(actor):
    """The matrix VTK draws the actor with, read from VTK itself."""
    matrix = actor.GetMatrix()
    return np.array([[matrix.GetElement(i, j) for j in range(4)] for i in range(4)])


def _address(actor):
    return actor.GetUserMatrix().GetAddressAsString("vtkMatrix4x4")


@pytest.mark.parametrize("step", [0, 2, 4])
def test_every_actor_of_a_group_is_drawn_with_the_lessons_matrix(scene, step):
    lesson = Lesson(
        point=(0.2, -0.4, 0.3), angle=75.0, step=step, view=ViewOptions(wrong_ghost=True)
    )
    scene.show(lesson, render=False)
    expected = _expected(lesson)
    for group, roles in GROUPS.items():
        for role in roles:
            np.testing.assert_allclose(
                _drawn(scene.actors[role]), expected[group], atol=1e-12, err_msg=role
            )


def test_a_group_shares_one_matrix_which_frames_update_in_place(scene):
    lesson = Lesson(point=(0.2, -0.4, 0.3), angle=30.0, view=ViewOptions(wrong_ghost=True))
    scene.show(lesson, render=False)
    before = {group: _address(scene.actors[roles[0]]) for group, roles in GROUPS.items()}
    for angle in (40.0, 55.0):
        for step in range(fr.STEP_COUNTS[lesson.method] + 1):
            scene.set_motion(lesson.replace(angle=angle, step=step))
    for group, roles in GROUPS.items():
        assert {_address(scene.actors[role]) for role in roles} == {before[group]}, group


def test_the_triad_follows_a_new_axis_step_or_method_whatever_the_angle():
    from app.scene.motion import Motion

    motion = Motion()
    lesson = Lesson(point=(1.0, 2.0, 0.0), direction=(1.0, 1.0, 1.0), step=3, angle=20.0)
    changes = [
        {"angle": 70.0},
        {"step": 5},
        {"fraction": 0.5},
        {"method": "frame"},
        {"direction": (1.0, -1.0, 2.0)},
        {"point": (0.0, 0.0, 3.0)},
    ]
    for change in changes:
        lesson = lesson.replace(**change)
        motion.update(lesson)
        np.testing.assert_array_equal(motion.array("triad"), frame_matrix(lesson), str(change))
