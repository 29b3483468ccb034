import math

import numpy as np
import pytest

from sumo_acodwa.drivable import DrivableArea
from sumo_acodwa.geometry import Disc, Polygon, Rect, ShapeSet, rect_corners, triangulate


def _boundary_samples(pts: np.ndarray, n: int = 400) -> np.ndarray:
    a = pts
    b = np.roll(pts, -1, axis=0)
    t = np.linspace(0, 1, n, endpoint=False)[:, None, None]
    return (a[None] + t * (b - a)[None]).reshape(-1, 2)


def test_rect_corners_counter_clockwise():
    c = rect_corners(1.0, 2.0, 0.0, 4.0, 2.0)
    assert np.allclose(c, [[3, 3], [-1, 3], [-1, 1], [3, 1]])
    x, y = c[:, 0], c[:, 1]
    assert 0.5 * np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y) == pytest.approx(8.0)


def test_known_distances_and_overlaps():
    s = ShapeSet.from_shapes([Rect(5, 0, 0, 4, 2, id="r"), Disc(0, 5, 1, id="d"),
                              Polygon(((20, 0), (20, 5)), filled=False, id="wall")])
    poses = np.array([[0, 0, 0], [3.5, 0, 0], [18.5, 2, 0], [0, 3.5, math.pi / 2]])
    d = s.rect_distance(poses, 4, 2)
    ov = s.rect_overlaps(poses, 4, 2)
    assert d[0] == pytest.approx([1.0, 3.0, 18.0])
    assert d[1, 0] == 0.0 and ov[1, 0]
    assert d[2, 2] == 0.0 and ov[2, 2]
    # rotated 90 deg: the rect spans y in [1.5, 5.5] and x in [-1, 1]; the disc centre is inside
    assert ov[3, 1] and d[3, 1] == 0.0
    assert not ov[0].any()


def test_touching_is_not_overlap():
    s = ShapeSet.from_shapes([Rect(4, 0, 0, 4, 2)])
    assert not s.rect_overlaps(np.array([[0, 0, 0]]), 4, 2)[0, 0]
    assert s.rect_distance(np.array([[0, 0, 0]]), 4, 2)[0, 0] == pytest.approx(0.0, abs=1e-12)


def test_distance_matches_dense_sampling_and_sat_matches_distance():
    rng = np.random.default_rng(3)
    shapes = []
    for k in range(12):
        x, y = rng.uniform(-8, 8, 2)
        kind = k % 3
        if kind == 0:
            shapes.append(Rect(x, y, rng.uniform(-3, 3), rng.uniform(1, 5), rng.uniform(0.5, 2)))
        elif kind == 1:
            shapes.append(Disc(x, y, rng.uniform(0.2, 1.0)))
        else:
            ang = np.sort(rng.uniform(0, 2 * np.pi, 6))
            r = rng.uniform(0.5, 2.0, 6)
            shapes.append(Polygon(tuple((x + rr * math.cos(a), y + rr * math.sin(a)) for a, rr in zip(ang, r))))
    s = ShapeSet.from_shapes(shapes)
    poses = np.column_stack([rng.uniform(-8, 8, 60), rng.uniform(-8, 8, 60), rng.uniform(-3, 3, 60)])
    d = s.rect_distance(poses, 4.5, 1.8)
    ov = s.rect_overlaps(poses, 4.5, 1.8)
    assert np.array_equal(d == 0.0, ov)
    for i in range(len(poses)):
        R = rect_corners(*poses[i], 4.5, 1.8)
        rs = _boundary_samples(R)
        for k, sh in enumerate(shapes):
            if ov[i, k]:
                continue
            if isinstance(sh, Disc):
                ref = np.min(np.hypot(rs[:, 0] - sh.cx, rs[:, 1] - sh.cy)) - sh.radius
            else:
                pts = rect_corners(sh.cx, sh.cy, sh.yaw, sh.length, sh.width) if isinstance(sh, Rect) else np.array(sh.points)
                os_ = _boundary_samples(pts)
                ref = np.min(np.hypot(rs[:, None, 0] - os_[None, :, 0], rs[:, None, 1] - os_[None, :, 1]))
            # sampled boundaries over-estimate the distance by at most the sample gap
            assert d[i, k] <= ref + 1e-9
            assert d[i, k] >= ref - 0.05


def test_concave_polygon_is_split_and_exact():
    u = ((0, 0), (6, 0), (6, 6), (4, 6), (4, 2), (2, 2), (2, 6), (0, 6))  # a U
    parts = triangulate(u)
    assert len(parts) >= 2
    assert sum(abs(0.5 * np.sum(p[:, 0] * np.roll(p[:, 1], -1) - np.roll(p[:, 0], -1) * p[:, 1])) for p in parts) == pytest.approx(28.0)
    s = ShapeSet.from_shapes([Polygon(u)])
    # a 1.0 x 1.0 box in the notch does not touch the U
    assert not s.rect_overlaps(np.array([[3, 4.5, 0]]), 1.0, 1.0)[0, 0]
    assert s.rect_distance(np.array([[3, 4.5, 0]]), 1.0, 1.0)[0, 0] == pytest.approx(0.5)
    assert s.distance_to_points(np.array([[3, 4]]))[0, 0] == pytest.approx(1.0)
    assert s.distance_to_points(np.array([[1, 1]]))[0, 0] == 0.0


def test_moving_obstacles_are_predicted():
    s = ShapeSet.from_shapes([Rect(20, 0, 0, 4, 2, vx=-5.0)])
    d = s.rect_distance(np.array([[0, 0, 0], [0, 0, 0]]), 4, 2, t=np.array([0.0, 2.0]))
    assert d[:, 0] == pytest.approx([16.0, 6.0])


def test_closest_points_and_subset():
    s = ShapeSet.from_shapes([Rect(5, 0, 0, 2, 2, id="a"), Disc(0, 5, 1, id="b")])
    p, d = s.closest_points((0.0, 0.0))
    assert p[0] == pytest.approx([4, 0]) and d[0] == pytest.approx(4.0)
    assert p[1] == pytest.approx([0, 4]) and d[1] == pytest.approx(4.0)
    sub = s.subset(np.array([False, True]))
    assert sub.ids == ("b",) and sub.n == 1 and len(sub.verts) == 0


def test_closest_points_are_at_the_exact_distance_and_only_within_reach():
    """The compiled closest points against the exact point-to-obstacle distance, on random points
    round rectangles, a polygon and discs (some points inside them); with a reach, the obstacles
    beyond it are left at inf."""
    from sumo_acodwa.geometry import Polygon
    s = ShapeSet.from_shapes([Rect(5, 0, 0.4, 4.5, 1.8), Rect(12, 6, -1.0, 2, 2), Disc(0, 5, 1),
                              Polygon(((20, 0), (24, 0), (24, 3), (22, 5), (20, 3))), Disc(-8, -8, 0.3)])
    rng = np.random.default_rng(7)
    inside = 0
    for p in rng.uniform(-10, 25, (300, 2)):
        q, d = s.closest_points(p)
        assert d == pytest.approx(s.distance_to_points(p[None])[0], abs=1e-9)
        assert np.hypot(*(q - p).T) == pytest.approx(d, abs=1e-9)      # the point is at that distance
        inside += int((d == 0).sum())
        reach = 6.0
        q2, d2 = s.closest_points(p, reach)
        near = s.near(p, reach)
        assert np.array_equal(d2[near], d[near]) and np.array_equal(q2[near], q[near])
        assert np.isinf(d2[~near]).all()
    assert inside >= 5


def test_drivable_area_from_lanes():
    a = DrivableArea.from_lanes([(((0, 0), (10, 0)), 3.0)])
    inside = a.contains(np.array([[5, 1.4], [5, 1.6], [-0.1, 0], [10.1, 0], [0.1, 0]]))
    assert inside.tolist() == [True, False, False, False, True]  # flat ends, as SUMO draws lanes
    assert a.bounds() == pytest.approx((0.0, -1.5, 10.0, 1.5))
    bent = DrivableArea.from_lanes([(((0, 0), (10, 0), (10, 10)), 2.0)])
    # the outer corner of the bend is covered by the joint disc, the far corner is not
    assert bent.contains(np.array([[10.6, -0.6], [10.9, -0.9]])).tolist() == [True, False]
