"""ShapeSet.from_rects (geometry.py): the vehicles of a scene as a shape set without a loop per
rectangle, the same arrays, bit for bit, as the general construction of :meth:`ShapeSet.from_shapes`."""

import numpy as np
import pytest

from sumo_acodwa.geometry import Disc, Rect, ShapeSet

FIELDS = ("ids", "kinds", "vel", "verts", "part_owner", "part_area", "disc_c", "disc_r", "disc_owner", "centre",
          "radius", "_edge_ok")


def test_rects_match_the_general_construction():
    rng = np.random.default_rng(0)
    # negative and zero lengths and widths among them (a part reversed, a degenerate one), ids left empty
    rects = [Rect(*rng.uniform(-50, 50, 2), rng.uniform(-4, 4), rng.uniform(-1, 6), rng.uniform(-1, 3),
                  *rng.normal(0, 5, 2), id=f"v{k}" if k % 3 else "", kind="vehicle" if k % 2 else "virtual")
             for k in range(60)] + [Rect(1.0, 2.0, 0.3, 0.0, 1.8, id="flat")]
    fast = ShapeSet.from_shapes(rects)                                        # all rectangles: from_rects
    loop = ShapeSet.from_shapes(rects + [Disc(0.0, 0.0, 1.0)]).subset(np.arange(len(rects)))   # the loop's
    for f in FIELDS:
        a, b = getattr(fast, f), getattr(loop, f)
        if isinstance(a, tuple):
            assert a == b, f
        else:
            assert a.shape == b.shape and a.dtype == b.dtype and np.array_equal(a, b), f
    poses = np.array([[0.0, 0.0, 0.2], [10.0, -5.0, 1.0]])
    assert np.array_equal(fast.rect_distance(poses, 4.5, 1.8, t=np.array([0.0, 1.0])),
                          loop.rect_distance(poses, 4.5, 1.8, t=np.array([0.0, 1.0])))
    assert ShapeSet.from_shapes([]).n == 0 and ShapeSet.from_rects([]).verts.shape == (0, 4, 2)


def test_rect_dims_of_rectangles_and_the_rest():
    """rect_dims: (yaw, length, width) of each rectangle (a one-part obstacle of four distinct
    corners: a 4-gon too); a bounding square (twice the bounding radius) for a disc, a triangle, a
    pentagon, a degenerate rectangle, a wall and a polygon of two parts."""
    from sumo_acodwa.geometry import Polygon, rect_dims
    shapes = [Rect(1.0, 2.0, 0.4, 4.5, 1.8), Rect(-3.0, 0.0, -2.0, 2.0, 5.0), Rect(0.0, 0.0, 0.3, 0.0, 2.0),
              Disc(3.0, 3.0, 1.0), Polygon(((0, 0), (4, 0), (4, 2), (0, 2))), Polygon(((0, 0), (4, 0), (4, 2))),
              Polygon(((0, 0), (4, 0), (5, 1), (4, 2), (0, 2))), Polygon(((0, 0), (4, 0), (4, 2)), filled=False),
              Polygon(((0, 0), (4, 0), (4, 1), (1, 1), (1, 3), (0, 3)))]
    ss = ShapeSet.from_shapes(shapes)
    d = rect_dims(ss)
    assert d[0] == pytest.approx([0.4, 4.5, 1.8]) and d[1] == pytest.approx([-2.0, 2.0, 5.0])
    assert d[4] == pytest.approx([np.pi, 4.0, 2.0])                # the 4-gon, from its first corners
    for k in (2, 3, 5, 6, 7, 8):
        assert d[k, 1] == d[k, 2] == pytest.approx(2.0 * ss.radius[k]), k
    assert rect_dims(ShapeSet.empty()).shape == (0, 3)
