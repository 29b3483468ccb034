"""ShapeSet.from_rects (geometry.py): the vehicles of a scene as a shape set without a loop per
rectangle, the same arrays, bit for bit, as the general construction of :meth:`ShapeSet.from_shapes`."""

import numpy as np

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
