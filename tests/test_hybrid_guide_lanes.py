"""The Hybrid A*'s guide (planning/hybrid_astar.py ``guide_lane_rates``) is priced as the arcs pay along
it: the lane term of the kernel's ``_lane_rate``, the car's body over an oncoming lane included."""

from __future__ import annotations

import math

import numpy as np
import pytest

import sumo_acodwa.planning.hybrid_astar as ha
from sumo_acodwa.planning.hybrid_astar import LANE_SAMPLE_M, guide_lane_rates, lane_kernel_args
from sumo_acodwa.planning.hybrid_kernels import _lane_rate
from tests.test_hybrid_successor import CFG, L, W, street

WRONG, OFF = CFG.planner.wrong_way_cost, CFG.planner.off_route_cost
BODY = 2.0
HW = 0.5 * W

# along the east lane, 0.375 m inside the centre line eastwards (a lane cell's centre), the same in the
# west lane, and back along the west lane's middle
GUIDE = np.array([[5.0, -1.6], [20.0, -1.6], [30.0, -0.375], [35.0, -0.375], [40.0, 0.375], [50.0, 0.375],
                  [60.0, 1.6], [30.0, 1.6]])


def test_the_guide_pays_the_arcs_lane_term_body_included():
    _, _, lm = street()
    got = guide_lane_rates(GUIDE, lm, WRONG, OFF, HW, BODY)
    lb = lane_kernel_args(lm, WRONG, OFF, HW, BODY)
    for i, (a, b) in enumerate(zip(GUIDE[:-1], GUIDE[1:])):
        n = int(math.ceil(np.hypot(*(b - a)) / LANE_SAMPLE_M))
        pts = a + (b - a) * ((np.arange(n) + 0.5) / n)[:, None]
        th = math.atan2(b[1] - a[1], b[0] - a[0])
        assert got[i] == pytest.approx(np.mean([_lane_rate(lb, float(x), float(y), th) for x, y in pts]), abs=1e-9)
    share = (HW - 0.375) / (2 * HW)     # the centre 0.375 m inside the centre line: 0.29 of the body over it
    assert got[0] == pytest.approx(0.0)
    assert got[2] == pytest.approx(BODY * share)                    # own lane, body over the line
    assert got[4] == pytest.approx(WRONG + OFF + BODY * share)      # against the west lane, body over the line
    assert got[6] == pytest.approx(OFF)                             # with the west lane, in its middle
    # without the body term: the lane term of the centre alone
    assert guide_lane_rates(GUIDE, lm, WRONG, OFF)[[2, 4]] == pytest.approx([0.0, WRONG + OFF])


def test_a_guided_pass_expands_fewer_poses_with_the_body_priced(monkeypatch):
    field, static, lm = street()
    guide = np.array([[8.0, -1.6], [33.0, -1.6], [37.0, 1.2], [44.0, 1.2], [48.0, -1.6], [75.0, -1.6]])

    def plan():
        return ha.hybrid_astar(field, (8.0, -1.6, 0.0), (75.0, -1.6), L, W, CFG.vehicle, CFG.hybrid, static,
                               lanes=lm, wrong_way_cost=WRONG, off_route_cost=OFF, lane_body_cost=BODY, guide=guide,
                               corridor=(guide, 4.0))

    priced = plan()
    real = ha.guide_lane_rates
    monkeypatch.setattr(ha, "guide_lane_rates", lambda g, lanes, w, o, hw=0.0, bc=0.0: real(g, lanes, w, o))
    unpriced = plan()
    for p in (priced, unpriced):
        assert p.min_clearance_m >= CFG.hybrid.margin_m - 0.05
        assert p.poses[:, 1].max() > 0.0 > p.poses[-1, 1]      # the pass through the west lane, and back
    # the search found the pass dearer than an unpriced guide said, and expanded the poses behind it
    assert priced.expansions < 0.8 * unpriced.expansions
