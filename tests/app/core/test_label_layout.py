"""Label boxes: apart, inside the view, and near their anchors when there is room."""

import itertools

import numpy as np
import pytest

from app.core.label_layout import (
    Box,
    Occupancy,
    distance_to,
    needs_leader,
    place_labels,
    surface_samples,
)


def _check(boxes, view):
    for box in boxes:
        assert box.inside(*view)
    for a, b in itertools.combinations(boxes, 2):
        assert not a.overlaps(b)


def test_labels_on_one_point_are_spread_apart():
    boxes = place_labels([(100, 100)] * 6, [(20, 16)] * 6, (400, 300))
    _check(boxes, (400, 300))
    # Four fit round the point; the others, shut out, take the nearest places with leaders.
    assert all(distance_to(b, (100, 100)) < 16 for b in boxes[:4])
    assert all(distance_to(b, (100, 100)) < 40 and needs_leader(b, (100, 100)) for b in boxes[4:])


def _crossed(box, anchor, boxes):
    """Whether the leader from ``anchor`` to ``box`` passes over any other of ``boxes``."""
    end = np.array([min(max(anchor[0], box.x0), box.x1), min(max(anchor[1], box.y0), box.y1)])
    points = np.array(anchor) + np.linspace(0.05, 0.95, 200)[:, None] * (end - anchor)
    return any(
        (
            (points[:, 0] > o.x0)
            & (points[:, 0] < o.x1)
            & (points[:, 1] > o.y0)
            & (points[:, 1] < o.y1)
        ).any()
        for o in boxes
        if o != box
    )


def test_a_label_at_the_edge_or_beyond_it_is_brought_inside():
    boxes = place_labels(
        [(399, 299), (-50, 10), (float("nan"), 0), (1e9, -1e9)], [(90, 20)] * 4, (400, 300)
    )
    _check(boxes, (400, 300))


def test_a_lone_label_sits_beside_its_anchor():
    (box,) = place_labels([(200, 150)], [(30, 20)], (400, 300))
    assert 0 < distance_to(box, (200, 150)) <= 0.3 * 20, "beside it, not on it"
    assert (box.x0 + box.x1) / 2 > 200 and (box.y0 + box.y1) / 2 >= 150, "right of it, or above"


def test_many_random_labels_never_overlap():
    rng = np.random.default_rng(5)
    anchors = [tuple(p) for p in rng.uniform(0, 300, size=(25, 2))]
    sizes = [tuple(s) for s in rng.uniform(10, 60, size=(25, 2)) * (1, 0.4)]
    boxes = place_labels(anchors, sizes, (640, 400))
    _check(boxes, (640, 400))


def test_mismatched_sizes_are_refused():
    with pytest.raises(ValueError, match="sizes: expected one per anchor"):
        place_labels([(0, 0)], [], (10, 10))


def test_box_overlap_and_inside():
    a = Box(0, 0, 10, 10)
    assert a.overlaps(Box(9, 9, 20, 20)) and not a.overlaps(Box(10, 0, 20, 10))
    assert a.inside(10, 10) and not a.inside(9, 10)


def _block(x0, y0, x1, y1, view):
    xs, ys = np.meshgrid(np.arange(x0, x1, 3.0), np.arange(y0, y1, 3.0))
    return Occupancy.from_points(np.column_stack((xs.ravel(), ys.ravel())), view)


def test_a_label_keeps_off_the_model_where_there_is_room_beside_its_point():
    view = (400, 300)
    model = _block(100, 100, 200, 200, view)
    # An anchor on the model's right edge: its usual place, up and right, is on the model's top.
    anchor, size = [(195, 150)], [(30, 16)]
    (plain,) = place_labels(anchor, size, view)
    (clear,) = place_labels(anchor, size, view, avoid=model)
    assert model.covers(plain), "without the footprint the label sits on the model"
    assert not model.covers(clear)
    assert abs(clear.x0 - 195) < 4 * 16 and abs(clear.y0 - 150) < 4 * 16, "and stays near"


def test_a_label_deep_inside_the_model_stays_by_its_point():
    view = (400, 300)
    model = _block(0, 0, 400, 300, view)
    anchors, sizes = [(200, 150), (200, 150)], [(30, 16), (30, 16)]
    assert place_labels(anchors, sizes, view, avoid=model) == place_labels(anchors, sizes, view)


def test_the_footprint_leaves_out_points_off_the_view_and_covers_what_it_is_given():
    view = (200, 100)
    points = np.array([[50.0, 50.0], [np.nan, 1.0], [-5.0, 10.0], [500.0, 50.0], [190.0, 5.0]])
    footprint = Occupancy.from_points(points, view)
    assert footprint.covers(Box(45, 45, 55, 55)) and footprint.covers(Box(185, 0, 199, 9))
    assert not footprint.covers(Box(100, 40, 120, 60))
    assert 0 < footprint.fraction(Box(0, 0, 200, 100)) < 0.5
    assert not Occupancy.from_points(np.zeros((0, 2)), view).covers(Box(0, 0, 200, 100))


def test_surface_samples_cover_a_large_face_with_no_vertex_inside():
    square = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0]])
    samples = surface_samples(square, np.array([[0, 1, 2], [0, 2, 3]]), 400)
    assert samples.shape == (400, 3) and np.all(samples[:, 2] == 0)
    assert samples[:, :2].min() >= 0 and samples[:, :2].max() <= 1
    counts, _, _ = np.histogram2d(samples[:, 0], samples[:, 1], bins=4, range=[[0, 1], [0, 1]])
    assert counts.min() > 0, "every part of the face has samples"
    np.testing.assert_array_equal(samples, surface_samples(square, [[0, 1, 2], [0, 2, 3]], 400))
    dense = np.random.default_rng(1).random((5000, 3))
    assert len(surface_samples(dense, np.zeros((0, 3), dtype=int), 1000)) == 1000


def test_a_label_keeps_off_a_thin_line_through_its_first_place():
    view = (400.0, 300.0)
    # A horizontal line just above the anchor, where the first place beside it would be.
    line = np.column_stack((np.linspace(0, 400, 800), np.full(800, 160.0)))
    cells = Occupancy.from_points(line, view, 4.0, 4.0)
    (without,) = place_labels([(200.0, 150.0)], [(60.0, 20.0)], view)
    assert cells.covers(without), "the first place beside the anchor is on the line"
    (box,) = place_labels([(200.0, 150.0)], [(60.0, 20.0)], view, lines=cells)
    assert not cells.covers(box)
    assert abs((box.x0 + box.x1) / 2 - 200.0) < 80 and abs((box.y0 + box.y1) / 2 - 150) < 80
    # Off the model first: with the model all round the line's free side, the label
    # stays off the model and crosses the line.
    model = Occupancy.from_points(
        np.array([(x, y) for x in range(0, 400, 3) for y in range(0, 150, 3)], dtype=float), view
    )
    (box,) = place_labels([(200.0, 150.0)], [(60.0, 20.0)], view, avoid=model, lines=cells)
    assert not model.covers(box)


def test_a_label_takes_the_nearest_free_place_on_any_side():
    view = (400.0, 300.0)
    anchor = (200.0, 150.0)
    # Everything right of the anchor and above it is taken: the label goes below or left.
    taken = [Box(196, 0, 400, 300), Box(0, 154, 400, 300)]
    (box,) = place_labels([anchor], [(30.0, 20.0)], view, keep_clear=taken)
    assert not any(box.overlaps(other) for other in taken)
    assert distance_to(box, anchor) <= 0.3 * 20 + 2, "as near as the free side allows"
    assert not needs_leader(box, anchor)


def test_a_label_pushed_away_is_given_a_leader_that_crosses_no_other_label():
    view = (400.0, 300.0)
    anchor = (200.0, 150.0)
    # Lines all round the anchor out to 50 pixels: no label may sit there, though a leader may
    # cross them; another label stands over the lines below the anchor, where the nearest
    # place beyond them lies.
    xs, ys = np.meshgrid(np.arange(150.0, 251.0, 2.0), np.arange(100.0, 201.0, 2.0))
    disc = np.hypot(xs - 200, ys - 150) <= 50
    lines = Occupancy.from_points(np.column_stack((xs[disc], ys[disc])), view, 4.0, 4.0)
    other = Box(204, 105, 250, 130)
    (box,) = place_labels([anchor], [(30.0, 20.0)], view, keep_clear=[other], lines=lines)
    assert lines.counts(np.array([[box.x0, box.y0, box.x1, box.y1]]))[0] == 0
    assert needs_leader(box, anchor) and distance_to(box, anchor) < 70
    assert not _crossed(box, anchor, [other]), "the leader would join the wrong words"
    (alone,) = place_labels([anchor], [(30.0, 20.0)], view, lines=lines)
    assert _crossed(alone, anchor, [other]), "without it the nearest place is behind it"


def test_counts_are_the_cells_covers_sees():
    view = (200.0, 100.0)
    footprint = Occupancy.from_points(np.array([[50.0, 50.0], [150.0, 20.0]]), view, 6.0, 6.0)
    rng = np.random.default_rng(3)
    corners = rng.uniform(-20, 220, size=(300, 2))
    boxes = np.column_stack((corners, corners + rng.uniform(1, 60, size=(300, 2))))
    counts = footprint.counts(boxes)
    assert (counts > 0).any() and (counts == 0).any()
    np.testing.assert_array_equal(counts > 0, [footprint.covers(Box(*b)) for b in boxes])


def test_a_label_whose_point_is_under_a_grip_is_placed_near_it_with_a_leader(monkeypatch):
    import app.core.label_layout as label_layout

    # The grip about the label's own point is wider than the label is tall: every place
    # near it needs a leader, which must leave the grip. That is no crossing: the search
    # near the point finds a place, and never goes over the whole view.
    def whole_view(*_):
        raise AssertionError("the label's place was searched for over the whole view")

    monkeypatch.setattr(label_layout, "_everywhere", whole_view)
    grip = Box(70, 70, 130, 130)
    others = [Box(40, 20, 160, 68), Box(132, 60, 200, 140), Box(0, 60, 68, 140)]
    (box,) = place_labels([(100.0, 100.0)], [(40.0, 20.0)], (400, 300), keep_clear=[grip, *others])
    assert needs_leader(box, (100.0, 100.0))
    assert not any(box.overlaps(taken) for taken in (grip, *others))
    assert distance_to(box, (100.0, 100.0)) <= 4 * 20
