"""The arcs of θ, α and β: a new θ alone redraws θ's arc alone."""

import numpy as np

from app.core.angles import angle_marks
from app.core.lesson import Lesson

LESSON = Lesson(point=(0.2, 0.0, 0.0), direction=(1, 1, 1), angle=60.0)


def _points_time(scene, role):
    return scene.actors[role].GetMapper().GetInput().GetPoints().GetMTime()


def test_a_new_angle_leaves_alpha_as_drawn_and_moves_theta_as_a_fresh_draw_would(scene):
    scene.show(LESSON.replace(step=2, fraction=0.5))
    assert scene.actors["arc_alpha"].GetVisibility()
    alpha_time = _points_time(scene, "arc_alpha")
    alpha_text = scene.labels.actor("angle_1").GetInput()
    scene.show(LESSON.replace(step=2, fraction=0.5, angle=75.0))
    assert _points_time(scene, "arc_alpha") == alpha_time, "α does not depend on θ"
    assert scene.labels.actor("angle_1").GetInput() == alpha_text
    # The step's progress grows α: then it is drawn again.
    scene.show(LESSON.replace(step=2, fraction=0.8, angle=75.0))
    assert _points_time(scene, "arc_alpha") > alpha_time
    # θ drawn on its own at each new angle is the θ of a whole new drawing.
    for angle in (75.0, 120.0, -30.0):
        lesson = LESSON.replace(step=4, angle=angle)
        scene.show(lesson)
        fresh = angle_marks(lesson, scene.placement)["theta"]
        drawn = np.asarray(scene.actors["arc_theta"].GetMapper().GetInput().GetPoints().GetData())
        np.testing.assert_allclose(drawn, fresh.points, atol=1e-6)
        assert scene.labels.actor("angle_0").GetInput() == fresh.text
        np.testing.assert_allclose(scene.labels._labels["angle_0"].base, fresh.label_point)
