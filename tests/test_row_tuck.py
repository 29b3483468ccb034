"""Row by row (``traffic.row_by_row``): two rows are two passes only where the room between them, along the own
lane, holds the swing in, a stand wholly in the own lane and the swing out (planning/oncoming.py ``tuck_fits``)."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from sumo_acodwa.geometry import ShapeSet
from sumo_acodwa.planning.lanes import LaneMap
from sumo_acodwa.planning.oncoming import (
    OWN_LANE_SLACK_M,
    TUCK_KEEP_M,
    TUCK_OUT_M,
    WAIT_AIM_M,
    GapKeeper,
    in_own_lane,
    tuck_fits,
    tuck_swing_m,
)
from sumo_acodwa.planning.raster import GridSpec
from sumo_acodwa.planning.route import Route
from tests.test_oncoming import HW, LANE_W, L, car, street_lanes, swerve_route
from tests.test_oncoming_rows import ROWS, parked

#: the swing in from the route 1.0 m left of the divide to the own lane's point 1.5 m right of it (its sides
#: 0.6 m off the divide): l ln(d / tol), l = 6 + 4.5 / 2 = 8.25 m, d = 2.5 m, tol = 0.6 - 0.2 = 0.4 m
SWING = 8.25 * math.log(2.5 / 0.4)                      # 15.12 m
#: and the room the rows must leave: the car, the swing in, and the 7.5 m from which it swings out again
NEED = L + SWING + 7.5                                  # 27.12 m


def test_the_swing_in_is_the_pursuit_of_the_own_lane_bounded_by_the_turning_limit():
    assert (WAIT_AIM_M, OWN_LANE_SLACK_M, TUCK_KEEP_M, TUCK_OUT_M) == (6.0, 0.6, 0.2, 7.5)
    assert tuck_swing_m(2.5, L) == pytest.approx(SWING, abs=1e-9) == pytest.approx(15.12, abs=0.01)
    assert tuck_swing_m(3.2, L) == pytest.approx(8.25 * math.log(8.0), abs=1e-9)        # 17.16 m
    assert tuck_swing_m(0.3, L) == 0.0                    # already where it stands
    # a car that turns no tighter than 0.01 1/m on a lane of that curvature: the two arcs, not the pursuit
    assert tuck_swing_m(2.5, L, curvature=0.19) == pytest.approx(2.0 * math.sqrt(2.5 / 0.01 - 2.5 ** 2 / 4.0))


def test_room_enough_on_a_straight_is_two_passes_two_metres_less_is_one():
    """The route runs 1.0 m left of the divide between the rows (y = +1.0), the own lane's stand 1.5 m right
    of it: row A ends at x = 76.5; the next row begins 29 m on (room > 27.12 m) or 27 m on (< 27.12 m)."""
    lanes, route = street_lanes(), swerve_route(60.0, 125.0, 1.0)
    assert NEED == pytest.approx(27.12, abs=0.01)
    assert tuck_fits(route, lanes, 76.5, 76.5 + 29.0, L, HW)
    assert tuck_fits(route, lanes, 76.5, 76.5 + NEED + 0.6, L, HW)
    assert not tuck_fits(route, lanes, 76.5, 76.5 + 27.0, L, HW)
    assert not tuck_fits(route, lanes, 76.5, 76.5 + 20.0, L, HW)


def bend(r0: float, length: float = 200.0) -> tuple[LaneMap, Route]:
    """A street bending right round a centre ``r0`` [m] from its divide: the ego's lane (3.2 m) on the inside
    (radius r0 - 1.6), the oncoming one outside; the route swerves over the divide to 1.0 m left of it between
    arc lengths 60 and 125 of the divide, as :func:`swerve_route` on the straight street."""
    s = np.arange(0.0, length + 0.25, 0.5)
    phi = s / r0

    def at(y: np.ndarray | float) -> np.ndarray:
        r = r0 + np.broadcast_to(np.asarray(y, float), s.shape)
        return np.column_stack([r * np.sin(phi), -r0 + r * np.cos(phi)])

    own, other = at(-1.6), at(1.6)
    pts = np.concatenate([own, other])
    spec = GridSpec.covering(pts[:, 0].min() - 4.0, pts[:, 1].min() - 4.0, pts[:, 0].max() + 4.0,
                             pts[:, 1].max() + 4.0, 0.25)
    lanes = LaneMap.from_lanes([(own, LANE_W, True), (other[::-1], LANE_W, False)], spec)
    up = np.clip((s - 50.0) / 10.0, 0.0, 1.0)
    down = np.clip((135.0 - s) / 10.0, 0.0, 1.0)
    route_pts = at(-1.6 + 2.6 * np.minimum(up, down))
    return lanes, Route(route_pts, np.zeros((0, 2)), float(np.hypot(*np.diff(route_pts, axis=0).T).sum()), "test")


def test_the_same_room_on_the_inside_of_a_bend_is_one_pass():
    """On a bend of radius 30 m the own lane between the rows runs on the inside (its centre at radius 28.4 m)
    and the route 1.0 m outside the divide (31 m): 29 m of route between the rows are 29 x 28.4 / 31 = 26.6 m
    of own lane, short of the 27.1-27.4 m (the own lane's point on this grid lies 2.5-2.6 m from the route);
    on the straight the same 29 m fit (above). Gentle bends (the generated streets' 180 m) barely change the
    room: 29 m there are 28.6 m."""
    lanes, route = bend(30.0)
    s_a = route.project((31.0 * math.sin(76.5 / 30.0), -30.0 + 31.0 * math.cos(76.5 / 30.0)), 70.0)[0]
    assert not tuck_fits(route, lanes, s_a, s_a + 29.0, L, HW)
    assert tuck_fits(route, lanes, s_a, s_a + 29.0 * 31.0 / 28.5 + 1.0, L, HW)   # as much own lane as 30 m
    lanes, route = bend(180.0)
    s_a = route.project((181.0 * math.sin(76.5 / 180.0), -180.0 + 181.0 * math.cos(76.5 / 180.0)), 70.0)[0]
    assert tuck_fits(route, lanes, s_a, s_a + 29.0, L, HW)


def test_rows_too_close_to_tuck_in_between_are_one_pass_for_the_keeper():
    """Row A from x = 60 to 76.5, row B 25 m on (101.5): with ``row_by_row`` the keeper still times one pass over
    both (the car tucked in after A would stand turned, a corner over the centre line); 32 m on, two."""
    lanes, route = street_lanes(), swerve_route(60.0, 125.0, 1.0)
    onc = ShapeSet.from_shapes([car("onc", 195.0, 1.6, 5.0)])
    s0 = 60.0 - 17.0
    for b0, two in ((101.5, False), (108.5, True)):
        static = ShapeSet.from_shapes(parked(60.0, 3, tag="a") + parked(b0, 3, tag="b"))
        keeper = GapKeeper(ROWS)
        keeper.hold(route, lanes, onc, s0, 0.0, L, HW, 13.89, pose=(s0, -1.6, 0.0), static=static)
        assert keeper.current is not None
        assert (keeper.current.s_out < b0) == two, (b0, keeper.current)


@pytest.mark.sumo
def test_sumo_a_stopped_car_and_a_van_too_close_on_a_curve_are_one_pass_for_the_keeper(tmp_path):
    """Field 46 of benchmarks/traffic.py on seeds 86000 (one lane each way, curved, 700 veh/h): a stopped car at
    49.8-54.3 m and a van at 76.1-82.1 m, about 21 m of own lane between them where the 4.5 m car needs 28 m to
    tuck in (its route 2.9 m off its own lane's point beside the stopped car: 4.5 + 8.25 ln(2.9 / 0.4) + 7.5).
    Cut there (``row_by_row`` without the room check, 18 m enough), the car passed the stopped car, was held
    before the van, stood from 90 s turned 0.2 rad against its lane, a corner over the centre line, and
    oncoming.9 braked at its limit and stood nose to it for 207.7 s. With the check, on the lane map and route
    the agent builds in SUMO, the two are one pass of more than their 32 m, and the car waits for its gap
    before the stopped car, wholly in its own lane (over the whole 300 s on that field, docs/results.md
    section 7; here the first 12 s)."""
    import libsumo
    import sumolib

    from sumo_acodwa.config import Config
    from sumo_acodwa.scenario.street import generate_street
    from sumo_acodwa.sim import backend as be
    from sumo_acodwa.sim.agent import EgoAgent

    cfg = generate_street(86046, tmp_path / "scn", 1, True, 700.0, 0.0, ("van", "stopped"))
    street = json.loads(next(cfg.parent.glob("*.street.json")).read_text())
    (k0, a0, a1), (k1, b0, b1) = [(b["kind"], b["from_m"], b["to_m"]) for b in street["bottlenecks"][:2]]
    assert (k0, k1) == ("stopped", "van") and b0 - a1 < 22.0
    libsumo.start([sumolib.checkBinary("sumo"), "-c", str(cfg), *be.SUMO_DEFAULTS, "--seed", "86046"])
    try:
        agent = EgoAgent(libsumo, "ego", config=Config().with_overrides({"traffic.row_by_row": True}), seed=86046)
        spans, stood = [], []
        while not agent.done and libsumo.simulation.getTime() < 12.0:
            agent.step()
            libsumo.simulationStep()
            ctrl, snap = agent.ctrl, agent.snap
            if ctrl is None or snap is None or snap.lanes is None or ctrl.gaps.current is None:
                continue
            spans.append(ctrl.gaps.current.s_out - ctrl.gaps.current.s_in)
            e = snap.ego
            if abs(e.v) < 0.3:
                stood.append(in_own_lane(snap.lanes, (e.x, e.y, e.yaw), e.length, 0.5 * e.width))
    finally:
        libsumo.close()
    assert spans and min(spans) > b1 - a0                 # one pass over both, from the first stretch read
    assert stood and all(stood)                           # held, and wholly in its own lane
