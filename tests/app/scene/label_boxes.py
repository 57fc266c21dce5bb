"""The scene's labels as VTK drew them, for the tests that check they keep apart."""

import itertools

import numpy as np

from app.core.label_layout import LEADER_AT

#: How far a label without a leader may be from its point, in pixels at 1024x768 (a 26-pixel
#: line of 22-pixel type); as far in lines at other sizes.
NEAR = 60.0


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


def _arc_points(scene):
    shown = []
    for name in ("theta", "alpha", "beta"):
        actor = scene.actors[f"arc_{name}"]
        if actor.GetVisibility():
            matrix = np.asarray(actor.user_matrix)
            points = np.asarray(actor.mapper.dataset.points)
            shown.append(points @ matrix[:3, :3].T + matrix[:3, 3])
    return scene.labels.project(np.vstack(shown)) if shown else np.zeros((0, 2))


def assert_by_their_points(scene, where):
    """Labels as drawn apart, off the arcs and the caption, and each by its point or led to it.

    A label without a leader is within :data:`app.core.label_layout.LEADER_AT` of its
    height of its point, and never more than :data:`NEAR` pixels at 1024x768's type;
    a leader runs from the label's point to its box. Returns each label's distance.
    """
    width, height = scene.plotter.renderer.GetSize()
    boxes = assert_apart_and_inside(drawn_boxes(scene), (width, height), where)
    arcs = _arc_points(scene)
    caption = scene.labels.keep_clear()
    leaders = scene.labels.leaders()
    distances = scene.labels.distances()
    anchors = dict(
        zip(
            distances,
            scene.labels.project(np.array([scene.labels.anchor(key) for key in distances])),
            strict=True,
        )
    )
    line = max(y1 - y0 for _, y0, _, y1 in boxes.values())
    for key, (x0, y0, x1, y1) in boxes.items():
        text = scene.labels.actor(key).GetInput()
        on_arc = (arcs[:, 0] > x0) & (arcs[:, 0] < x1) & (arcs[:, 1] > y0) & (arcs[:, 1] < y1)
        assert not on_arc.any(), (where, key, text, "on an arc")
        for clear in caption:
            assert x1 <= clear.x0 or clear.x1 <= x0 or y1 <= clear.y0 or clear.y1 <= y0, (
                where,
                key,
                text,
                "on the caption",
            )
        if key in leaders:
            start, end = (np.array(p) for p in leaders[key])
            point = np.clip(anchors[key], 0, (width, height))
            assert np.linalg.norm(start - point) <= 4, (where, key, "the leader leaves its point")
            nearest = np.clip(end, (x0, y0), (x1, y1))
            assert np.linalg.norm(end - nearest) <= 3, (where, key, "the leader meets its box")
        else:
            assert distances[key] <= LEADER_AT * (y1 - y0) + 1, (where, key, text, distances[key])
            assert distances[key] <= NEAR * line / 26, (where, key, text)
    return distances
