"""The scene's labels as VTK drew them, for the tests that check they keep apart."""

import itertools


def drawn_boxes(scene):
    """Each shown label's box as drawn at the last render, (x0, y0, x1, y1) in pixels, by key."""
    renderer = scene.plotter.renderer
    boxes = {}
    for key in scene.labels.boxes():
        actor = scene.labels.actor(key)
        if not actor.GetVisibility() or actor.GetTextProperty().GetOpacity() == 0:
            continue
        x, y, _ = actor.GetPositionCoordinate().GetValue()
        extent = [0.0] * 4
        # Relative to the actor's position, from the texture made at the last render.
        actor.GetBoundingBox(renderer, extent)
        boxes[key] = (x + extent[0], y + extent[2], x + extent[1], y + extent[3])
    return boxes


def assert_apart_and_inside(boxes, view, where):
    """No two of ``boxes`` nearer than a fifth of a line, and every one inside ``view``."""
    assert len(boxes) >= 6, (where, boxes)
    width, height = view
    for key, (x0, y0, x1, y1) in boxes.items():
        assert x0 >= 0 and y0 >= 0 and x1 <= width and y1 <= height, (where, key, boxes[key])
    for (k1, a), (k2, b) in itertools.combinations(boxes.items(), 2):
        # Letters a few pixels apart read as one word ("cZ").
        gap = 0.2 * min(a[3] - a[1], b[3] - b[1])
        apart = a[2] + gap <= b[0] or b[2] + gap <= a[0] or a[3] + gap <= b[1] or b[3] + gap <= a[1]
        assert apart, (where, k1, a, k2, b)
    return boxes
