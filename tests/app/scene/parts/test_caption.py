"""The caption: one text actor, whose words are set only when they change."""

from app.core.lesson import Lesson


def test_the_caption_is_one_text_actor_whose_words_follow_the_lesson(scene):
    scene.captions = True
    scene.show(Lesson(angle=30.0), render=False)
    actor = scene.actors["caption"]
    assert "30" in actor.GetInput()
    scene.show(Lesson(angle=45.0), render=False)
    assert scene.actors["caption"] is actor
    assert "45" in actor.GetInput() and "30" not in actor.GetInput()


def test_a_turn_that_leaves_the_captions_words_as_they_are_sets_nothing(scene):
    scene.captions = True
    # Step 3's caption names β, which the axis sets and the angle does not.
    lesson = Lesson(point=(0.2, -0.4, 0.3), angle=30.0, step=3)
    scene.show(lesson, render=False)
    actor = scene.actors["caption"]
    words, stamp = actor.GetInput(), actor.GetMTime()
    text_stamp = actor.GetTextProperty().GetMTime()
    for angle in (35.0, 50.0, 75.0):
        scene.show(lesson.replace(angle=angle), render=False)
    assert actor.GetInput() == words
    assert (actor.GetMTime(), actor.GetTextProperty().GetMTime()) == (stamp, text_stamp)


def test_captions_turned_off_leave_no_caption(scene):
    scene.captions = True
    scene.show(Lesson(angle=30.0), render=False)
    scene.captions = False
    scene.refresh_caption(Lesson(angle=30.0))
    assert "caption" not in scene.actors
    assert scene.labels.keep_clear() == []
