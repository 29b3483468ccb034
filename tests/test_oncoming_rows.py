"""Row by row (``traffic.row_by_row``): a blockage of two rows with room to stand between them is two passes."""

from __future__ import annotations

import csv
import json

import pytest

from sumo_acodwa.config import Config, TrafficConfig
from sumo_acodwa.geometry import Rect, ShapeSet
from sumo_acodwa.planning.lanes import LaneMap
from sumo_acodwa.planning.oncoming import (
    HOLD_BACK_M,
    HOLD_DEPTH_M,
    ROW_LEAD_M,
    ROW_TAIL_M,
    WAIT_BACK_MAX_M,
    GapKeeper,
    Stretch,
    blockage_rows,
    in_own_lane,
    own_lane_point,
    split_rows,
    stretches,
)
from tests.test_oncoming import HW, L, car, street_lanes, swerve_route

ROWS = TrafficConfig(gap_acceptance=True, row_by_row=True)


def parked(x0: float, n: int, gap: float = 1.5, tag: str = "p") -> list[Rect]:
    """``n`` parked cars at the kerb of the eastbound lane (y = -1.6 - 0.7), the first one's rear at ``x0``."""
    return [Rect(x0 + 0.5 * L + k * (L + gap), -2.3, 0.0, L, 1.8, id=f"{tag}{k}", kind="vehicle") for k in range(n)]


def two_rows() -> tuple[ShapeSet, tuple[float, float], tuple[float, float]]:
    """Row A: 3 cars from x = 60 (to 76.5); row B: 3 cars from x = 108.5 (to 125), 32 m after A (room to tuck
    in: :func:`test_the_room_between_two_rows_holds_the_swing_in_the_stand_and_the_swing_out`)."""
    a, b = parked(60.0, 3, tag="a"), parked(108.5, 3, tag="b")
    return ShapeSet.from_shapes(a + b), (60.0, 76.5), (108.5, 125.0)


def out_route() -> tuple[LaneMap, object]:
    """A route that swings out before row A and comes back only after row B (it never returns between)."""
    return street_lanes(), swerve_route(60.0, 125.0, 1.0)


def test_a_parked_row_is_one_row_and_rows_with_room_between_are_two():
    lanes, route = out_route()
    static, (a0, a1), (b0, b1) = two_rows()
    st = stretches(route, lanes, HW - 0.3, 0.0, 200.0, 12.0)
    assert len(st) == 1                                   # the route alone makes it one long pass
    tuck = ROW_TAIL_M + L + ROW_LEAD_M + HOLD_BACK_M + 0.5 * HOLD_DEPTH_M + 1.0
    rows = blockage_rows(route, st[0], static, HW + 3.5, tuck)
    assert len(rows) == 2                                 # the cars 1.5 m apart are one row each
    assert abs(rows[0][0] - a0) < 1.0 and abs(rows[0][1] - a1) < 1.0
    # route arc lengths: on the ramp back into the lane the arc runs a little longer than x
    assert abs(rows[1][0] - b0) < 1.0 and abs(rows[1][1] - b1) < 2.0
    # 32 m between them is room to stand; with the threshold above it, one row
    assert len(blockage_rows(route, st[0], static, HW + 3.5, 33.0)) == 1
    parts = split_rows(st[0], rows)
    assert len(parts) == 2
    assert abs(parts[0].s_out - (a1 + ROW_TAIL_M)) < 1.0 and abs(parts[1].s_in - (b0 - ROW_LEAD_M)) < 1.0
    assert parts[0].s_in == st[0].s_in and parts[1].s_out == st[0].s_out
    assert split_rows(Stretch(10.0, 20.0), rows[:1]) == [Stretch(10.0, 20.0)]


def test_a_row_behind_the_stretch_does_not_join_the_next_row():
    """Read from beside the end of row A (the stretch starting after it), the cars of A lie wholly behind the
    window and are no row: projected onto its start they made a row there that joined row B 17.6 m on, and
    the pass for B began behind the car, which was taken as already in it (field 94030, row by row)."""
    lanes, route = out_route()
    static, _, (b0, b1) = two_rows()
    tuck = ROW_TAIL_M + L + ROW_LEAD_M + HOLD_BACK_M + 0.5 * HOLD_DEPTH_M + 1.0
    # the window begins PULL_OUT_M (15 m) before the stretch: from x = 79, past row A's end (76.5)
    rows = blockage_rows(route, Stretch(94.0, 127.0), static, HW + 3.5, tuck)
    assert len(rows) == 1 and abs(rows[0][0] - b0) < 1.0 and abs(rows[0][1] - b1) < 2.0
    # a car of A still reaching into the window stays one of its rows
    rows = blockage_rows(route, Stretch(88.0, 127.0), static, HW + 3.5, tuck)
    assert len(rows) == 2 and rows[0][1] == pytest.approx(76.5, abs=1.0)


def test_the_gap_for_one_row_lets_the_ego_into_it_and_it_waits_between_the_rows():
    """An oncoming car leaves a gap long enough for row A but not for both: with ``row_by_row`` the ego
    goes for A, and in A it is told to wait before B, at a line between the rows where its whole body stands
    ROW_TAIL_M past A; without it the whole 65 m is one pass and the ego waits before A."""
    lanes, route = out_route()
    static, (a0, a1), (b0, _) = two_rows()
    onc = ShapeSet.from_shapes([car("onc", 195.0, 1.6, 5.0)])   # slow, at the end of the street
    s0 = a0 - WAIT_BACK_MAX_M - 8.0                       # standing before the first wait line
    keeper = GapKeeper(ROWS)
    line = keeper.hold(route, lanes, onc, s0, 0.0, L, HW, 13.89, pose=(s0, -1.6, 0.0), static=static)
    assert line is None and keeper.decision is not None and not keeper.decision.wait
    assert keeper.current is not None and keeper.current.s_out < b0          # the pass is row A only
    whole = GapKeeper(TrafficConfig(gap_acceptance=True, row_by_row=False))
    line = whole.hold(route, lanes, onc, s0, 0.0, L, HW, 13.89, pose=(s0, -1.6, 0.0), static=static)
    assert line is not None and whole.decision is not None and whole.decision.wait
    assert whole.current is not None and whole.current.s_out > b0             # one pass over both rows
    # in row A (committed), the next pass's gap is not there: the keeper says wait before B
    s1 = a0 + 5.0
    assert keeper.hold(route, lanes, onc, s1, 6.0, L, HW, 13.89, pose=(s1, 1.0, 0.0), static=static) is None
    nxt = keeper._next
    assert nxt is not None and nxt.wait and nxt.blocker == "onc"
    hold = keeper._next_hold
    assert hold < b0 - ROW_LEAD_M
    # stopped a metre and half the line's depth before it, the car's rear is ROW_TAIL_M past row A
    assert hold - 0.5 * HOLD_DEPTH_M - 1.0 - L >= a1 + ROW_TAIL_M - 0.5
    # the ego aims there at its own lane, though the route between the rows is in the oncoming one
    px, py = own_lane_point(route, lanes, hold, HW)
    assert in_own_lane(lanes, (px, py, 0.0), L, HW)
    assert abs(route.point_at(hold)[1] - 1.0) < 0.1 and py < -1.0
    # with no oncoming car the next pass is let go too
    assert keeper.hold(route, lanes, ShapeSet.empty(), s1 + 0.5, 6.0, L, HW, 13.89, pose=(s1 + 0.5, 1.0, 0.0),
                       static=static) is None
    assert keeper._next is not None and not keeper._next.wait


def test_the_first_wait_line_stands_near_the_blockage_however_early_the_route_leaves_its_lane():
    """A route leaning over the centre line 25 m before the row (a gentle lane change) held the car 40 m back;
    with ``row_by_row`` the line stands WAIT_BACK_MAX_M before the row's first car, and without it
    ``traffic.wait_back_max_m`` (the same 9 m) before it; with that 0 it stands at the route's pull-out."""
    lanes = street_lanes()
    route = swerve_route(45.0, 80.0, 1.0)               # over the line from x = 40, the row begins at 60
    static = ShapeSet.from_shapes(parked(60.0, 3))
    onc = ShapeSet.from_shapes([car("onc", 120.0, 1.6, 13.9)])
    s0 = 10.0
    keeper = GapKeeper(ROWS)
    line = keeper.hold(route, lanes, onc, s0, 5.0, L, HW, 13.89, pose=(s0, -1.6, 0.0), static=static)
    assert line is not None and abs(keeper.hold_s() - (60.0 - WAIT_BACK_MAX_M)) < 0.5
    one = GapKeeper(TrafficConfig(gap_acceptance=True, row_by_row=False))
    assert one.hold(route, lanes, onc, s0, 5.0, L, HW, 13.89, pose=(s0, -1.6, 0.0), static=static) is not None
    assert abs(one.hold_s() - (60.0 - WAIT_BACK_MAX_M)) < 0.5
    old = GapKeeper(TrafficConfig(gap_acceptance=True, row_by_row=False, wait_back_max_m=0.0))
    assert old.hold(route, lanes, onc, s0, 5.0, L, HW, 13.89, pose=(s0, -1.6, 0.0), static=static) is not None
    assert old.hold_s() < 60.0 - WAIT_BACK_MAX_M - 5.0


@pytest.mark.sumo
def test_sumo_passes_row_by_row_waiting_between_the_rows_wholly_in_its_own_lane(tmp_path):
    """A generated one-lane street (seed 98008, 350 veh/h oncoming): a stopped car, a van 38 m on, a parked row
    27 m after that. With ``row_by_row`` the ego passes the first, pulls in behind it and waits for a gap with
    its whole body in its own lane before the van, passes the van, waits again before the row, and reaches its
    goal: no contact, no standoff (measured: held for a gap 8.1 s and 13.6 s between the bottlenecks, 0.1 s and
    7.7 s of them below 1 m/s: back from a pass it rolls on up to a line before the next blockage; goal at 88.2 s).
    Here the route itself comes back into the lane between the bottlenecks, so the keeper without
    ``row_by_row`` waits there too (goal at 89.3 s); the cut of one stretch into rows is the unit tests' above."""
    from sumo_acodwa.scenario.street import generate_street
    from sumo_acodwa.sim.cosim import RunOptions, run_scenario

    cfg = generate_street(98008, tmp_path / "scn", 1, False, 350.0, 0.0, ("parked", "stopped", "van", "cones"))
    street = json.loads(next(cfg.parent.glob("*.street.json")).read_text())
    kinds = [(b["kind"], b["from_m"], b["to_m"]) for b in street["bottlenecks"]]
    assert [k for k, _, _ in kinds] == ["stopped", "van", "parked"]
    out = tmp_path / "run"
    res = run_scenario(RunOptions(cfg, out, plot=False, seed=98008),
                       Config().with_overrides({"traffic.gap_acceptance": True, "planner.lane_body_cost": 2.0,
                                                "traffic.row_by_row": True}))
    assert res.summary["end_reason"] == "goal" and not res.summary["collision"]
    assert res.summary["standoffs"] == 0
    with open(out / "steps.csv", newline="") as fh:
        steps = list(csv.DictReader(fh))
    # the street's x is its lane's arc length (it starts at x = 0); the ego's front 10 m in at the start
    # held below walking pace (it rolls up to its line slowly: back from a pass it may drive on to the blockage)
    held = [r for r in steps if r["wait"].startswith("gap:")]
    stood = [r for r in held if float(r["speed_mps"]) < 1.0]
    for k in (0, 1):
        # it was held there for a gap, more than a moment (before the van rolling up to its line at 1 m/s)
        assert 0.1 * sum(kinds[k][2] < float(r["x_m"]) < kinds[k + 1][1] for r in held) >= 3.0
        rows = [r for r in stood if kinds[k][2] < float(r["x_m"]) < kinds[k + 1][1]]
        assert all(r["in_oncoming"] == "0" for r in rows)
        assert all(float(r["y_m"]) < -1.0 for r in rows)   # about its lane's centre (y = -1.6), not the line
    assert 0.1 * sum(kinds[1][2] < float(r["x_m"]) < kinds[2][1] for r in stood) >= 3.0   # it stood before the row
