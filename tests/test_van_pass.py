"""With ``hybrid.lane_clearance_floor`` the drivable route past a double-parked van on one 3.2 m lane each
way keeps the local planner's clearance at speed (planning/planners.py ``Refiner``: at the margin the
Hybrid A*'s clearance term costs at least the most the lane term charges a metre).

Plain-data street (no SUMO), the generator's van (6.0 x 2.1 m, its centre -0.2 to +0.4 m left of the
lane centre: docs/results.md section 7): with the clearance term at 1 per metre the route's swing round the
van's rear corner came 0.26 m (van 0.1 m left) and 0.30 m (0.4 m left) from it, under the 0.5 m the DWA
keeps at speed, and the car crept past (fields 79013, 93014). It is off by default (docs/results.md
section 7, "The route past a van").
"""

from __future__ import annotations

import numpy as np
import pytest

from sumo_acodwa.config import Config
from sumo_acodwa.geometry import Rect, ShapeSet
from sumo_acodwa.planning.episode import exact_clearance
from sumo_acodwa.planning.lanes import LaneMap, wrong_way_length_m
from tests.test_lanes import area_of, plan

LANE_W = 3.2
VAN_L, VAN_W = 6.0, 2.1
CAR_L, CAR_W = 4.5, 1.8
VAN_X = 60.0


def street(length: float = 120.0) -> list:
    """Eastbound lane (the ego's) centred at y = -1.6, westbound at +1.6: the centre line at y = 0."""
    return [([(0.0, -0.5 * LANE_W), (length, -0.5 * LANE_W)], LANE_W, True),
            ([(length, 0.5 * LANE_W), (0.0, 0.5 * LANE_W)], LANE_W, False)]


@pytest.mark.parametrize("van_left_m", [0.1, 0.4])
def test_the_route_past_a_van_keeps_the_clearance_the_local_planner_passes_at(van_left_m):
    lanes = street()
    area = area_of(lanes)
    lm = LaneMap.covering(lanes, area.bounds(), 0.25)
    van = ShapeSet.from_shapes([Rect(VAN_X, -0.5 * LANE_W + van_left_m, 0.0, VAN_L, VAN_W, id="van")])
    cfg = Config().with_overrides({"hybrid.lane_clearance_floor": True})
    _, route = plan(area, van, (10.0, -0.5 * LANE_W, 0.0), (110.0, -0.5 * LANE_W), lm, cfg)
    p = route.poses
    beside = p[np.abs(p[:, 0] - VAN_X) < 0.5 * (VAN_L + CAR_L)]     # the car's body alongside the van's
    least = min(exact_clearance(van, ShapeSet.empty(), tuple(q), CAR_L, CAR_W)[0] for q in beside)
    # measured 0.67 m and 0.66 m (0.26 m and 0.30 m without the floor: the clearance term at 1 a metre)
    assert least >= cfg.dwa.dist_threshold_m + 0.1
    # the pass stays a pass: measured 12.3 m and 16.0 m with the centre over the line, for a 6 m van
    # (12.1 m and 12.3 m without the floor); back in its own lane, body and all, 12 m past the van
    assert wrong_way_length_m(lm, p) <= VAN_L + 12.0
    after = p[p[:, 0] > VAN_X + 0.5 * VAN_L + 12.0]
    assert (after[:, 1] < -0.5 * CAR_W).all()
