"""The ghosts: the mistake's ghost carried by its wrong matrix, and none where it is right."""

import numpy as np
import pytest

from app.core import mistakes
from app.core.lesson import Lesson
from app.io import export
from tests.app.core.paper_factors import independent_wrong

POINT, DIRECTION, DEGREES = (0.4, -0.2, 0.3), (1.0, 2.0, 3.0), 50.0
LESSON = Lesson(point=POINT, direction=DIRECTION, angle=DEGREES)
ONE_TURN = [m.name for m in mistakes.MISTAKES if not m.second_turn]


@pytest.mark.parametrize("name", ONE_TURN)
def test_the_mistakes_ghost_stands_where_the_independent_wrong_matrix_puts_the_model(scene, name):
    scene.show(LESSON.replace(mistake=name), render=False)
    actor = scene.actors["mistake_ghost"]
    assert actor.GetVisibility()
    expected = independent_wrong(name, POINT, DIRECTION, DEGREES)
    np.testing.assert_allclose(actor.user_matrix, expected, atol=1e-12)
    # The placed points: the model's own points carried by W.
    points = np.asarray(scene.actors["model"].GetMapper().GetInput().GetPoints().GetData())
    homogeneous = np.c_[points, np.ones(len(points))]
    placed = (actor.user_matrix @ homogeneous.T).T[:, :3]
    np.testing.assert_allclose(placed, (expected @ homogeneous.T).T[:, :3], atol=1e-9)


def test_no_mistake_and_a_mistake_right_for_this_axis_draw_no_ghost(scene):
    scene.show(LESSON, render=False)
    assert not scene.actors["mistake_ghost"].GetVisibility()
    on_the_line = LESSON.replace(point=(2.0, 4.0, 6.0), mistake="origin")
    scene.show(on_the_line, render=False)
    assert not scene.actors["mistake_ghost"].GetVisibility()
    scene.show(on_the_line.replace(point=POINT), render=False)
    assert scene.actors["mistake_ghost"].GetVisibility()


def test_a_render_with_the_mistake_differs_from_the_plain_one():
    plain = export.render_image(LESSON, size=(320, 200))
    wrong = export.render_image(LESSON.replace(mistake="swapped-translations"), size=(320, 200))
    assert np.count_nonzero(np.any(plain != wrong, axis=2)) > 200
    same = export.render_image(
        LESSON.replace(point=(2.0, 4.0, 6.0), mistake="origin"), size=(320, 200)
    )
    plain_same = export.render_image(LESSON.replace(point=(2.0, 4.0, 6.0)), size=(320, 200))
    np.testing.assert_array_equal(same, plain_same)
