"""An aborted pass (planning/oncoming.py, GapKeeper.check_abort): a car that appears while the ego is
passing through the oncoming lane sends it back into its own lane behind the blockage, and its run in SUMO."""

from __future__ import annotations

import csv
import math
from pathlib import Path

import numpy as np
import pytest
from test_oncoming import street_lanes, swerve_route

from sumo_acodwa.config import Config, TrafficConfig
from sumo_acodwa.drivable import DrivableArea
from sumo_acodwa.geometry import Rect, ShapeSet
from sumo_acodwa.planning.clearance_field import ClearanceField
from sumo_acodwa.planning.oncoming import (
    ABORT_GAP_M,
    GapKeeper,
    blockage_start,
    in_own_lane,
    return_path,
    stretches,
)
from sumo_acodwa.planning.world import EgoState

DATA = Path(__file__).resolve().parent / "data" / "abort"
L, W, HW = 4.5, 1.8, 0.9
#: one pass per stretch of the route: these poses are placed against the stretch's start (cut row by row the
#: pass begins ROW_LEAD_M before its row instead; the abort is the same either way)
CFG = TrafficConfig(gap_acceptance=True, row_by_row=False)
#: the street: the ego's lane centred on y = -1.6, the oncoming one on y = +1.6; the route swings out
#: between x = 50 and 60 and back between 90 and 100, past cars parked at x 62.75-81.25
LANES = street_lanes()
ROUTE = swerve_route(60.0, 90.0)
PARKED = ShapeSet.from_shapes([Rect(x, -1.6, 0.0, L, W, id=f"p{i}", kind="vehicle") for i, x in enumerate((65.0, 72.0, 79.0))])
FIELD = ClearanceField.build(DrivableArea.from_lanes([([(0.0, 0.0), (200.0, 0.0)], 6.4)]), PARKED, 0.1, 3.2)


def oncoming(x: float, speed: float = 13.9) -> ShapeSet:
    return ShapeSet.from_shapes([Rect(x, 1.6, math.pi, L, W, -speed, 0.0, id="onc", kind="vehicle")])


def committed_keeper(s: float) -> GapKeeper:
    """A keeper that let the ego at arc length ``s`` into the pass (an empty street, too near to stop gently)."""
    keeper = GapKeeper(CFG)
    x, y = ROUTE.point_at(s)
    assert keeper.hold(ROUTE, LANES, ShapeSet.empty(), s, 3.0, L, HW, 13.89, pose=(x, y, 0.27), static=PARKED) is None
    assert keeper.decision is None      # committed: no check, no wait
    return keeper


def pose_on_route(s: float, yaw: float = 0.27) -> EgoState:
    x, y = ROUTE.point_at(s)
    return EgoState(x, y, yaw, 2.0)


def test_the_keeper_aborts_a_pass_a_car_appears_in_while_it_can_get_back():
    st = stretches(ROUTE, LANES, HW - 0.3, 0.0, 200.0, 12.0)[0]
    s_block = blockage_start(ROUTE, st, PARKED, HW + 1.5)
    # the first parked car's rear, x = 62.75: along the route, which climbs 2.8 m over x 50-60
    assert s_block == pytest.approx(50.0 + math.hypot(10.0, 2.8) + 12.75 - 10.0, abs=0.3)
    s0 = st.s_in - 3.0
    # pulling out (front over the centre line, x = 52), a car appears 40 m past the pass's end at 50 km/h:
    # the pass (to x ~ 98 at 6 m/s) cannot be completed before it comes (no margin); the ego goes back
    keeper = committed_keeper(s0)
    s1 = st.s_in - 2.0
    ego = pose_on_route(s1)
    assert not in_own_lane(LANES, (ego.x, ego.y, ego.yaw), L, HW)
    assert keeper.check_abort(ROUTE, LANES, oncoming(st.s_out + 40.0), s1, ego, 13.89, FIELD, PARKED)
    assert keeper.abort == "onc" and keeper.wait_reason() == "gap_abort:onc" and keeper.aborts == 1
    assert not keeper.passing(ego.x, L)
    # the same car 300 m past the end (beyond the route's end, seen along its last tangent) leaves time to
    # complete the pass, swung out at 2 m/s round the first parked car and then at 6 m/s: no abort (at 150-220 m
    # the keeper aborts)
    keeper = committed_keeper(s0)
    assert not keeper.check_abort(ROUTE, LANES, oncoming(st.s_out + 300.0), s1, ego, 13.89, FIELD, PARKED)
    assert keeper.wait_reason() == "" and keeper.aborts == 0
    # an unseen car (beyond sight, a worst case assumed) does not abort a pass under way
    assert not keeper.check_abort(ROUTE, LANES, ShapeSet.empty(), s1, ego, 13.89, FIELD, PARKED, sight_m=60.0)
    # its rear beside the first parked car, the ego is past the point of no return: it completes the pass
    keeper = committed_keeper(s0)
    s2 = s_block + 0.5 * L + 0.5
    deep = pose_on_route(s2, 0.0)
    assert not keeper.check_abort(ROUTE, LANES, oncoming(st.s_out + 40.0), s2, deep, 13.89, FIELD, PARKED)


def test_the_way_back_ends_wholly_in_the_own_lane_behind_the_blockage():
    st = stretches(ROUTE, LANES, HW - 0.3, 0.0, 200.0, 12.0)[0]
    s_block = blockage_start(ROUTE, st, PARKED, HW + 1.5)
    ego = EgoState(57.0, 0.2, 0.3, 0.0)                 # turned out, its centre 0.2 m over the centre line
    s_ego = ROUTE.project((57.0, 0.2))[0]
    poses = return_path(ROUTE, LANES, FIELD, PARKED, ShapeSet.empty(), ego, s_ego, s_block - ABORT_GAP_M, 2.0, 0.2)
    assert poses is not None and np.allclose(poses[0], [57.0, 0.2, 0.3])
    end = poses[-1]
    assert in_own_lane(LANES, (end[0], end[1], end[2]), L, HW, 0.1)
    assert ROUTE.project((end[0], end[1]))[0] + 0.5 * L <= s_block - ABORT_GAP_M
    step = np.hypot(*np.diff(poses[:, :2], axis=0).T)
    assert np.allclose(step, 0.1, atol=1e-6) and 3.0 < step.sum() < 12.0
    assert np.all(np.diff(poses[:, 0]) < 0.0)          # backing all the way
    assert np.abs(np.diff(poses[:, 2])).max() <= 0.2 * 0.1 + 1e-9   # turning at most k_max
    # a car standing right behind the ego blocks the way back: no return (it completes the pass instead)
    behind = ShapeSet.from_shapes([Rect(50.0, -1.6, 0.0, L, W, id="follower", kind="vehicle")])
    assert return_path(ROUTE, LANES, FIELD, PARKED, behind, ego, s_ego, s_block - ABORT_GAP_M, 2.0, 0.2) is None


@pytest.mark.sumo
def test_sumo_returns_to_its_own_lane_when_a_car_appears_mid_pass(tmp_path):
    """tests/data/abort: the ego pulls out to pass three parked cars with no traffic in sight; 0.8 s later a
    car appears 90 m ahead in the oncoming lane at 50 km/h. The ego stops, backs until its body is wholly
    in its own lane before the car reaches it, waits there (no contact, no head-on standoff, the car does
    not brake at its limit), then passes and reaches the goal."""
    import sumolib

    from sumo_acodwa.metrics import interaction as ia
    from sumo_acodwa.sim.cosim import RunOptions, run_scenario

    out = tmp_path / "abort"
    res = run_scenario(RunOptions(DATA / "street.sumocfg", out, plot=False,
                                  sumo_args=["--fcd-output", str(out / "fcd.xml.gz"), "--fcd-output.acceleration", "true"]),
                       Config().with_overrides({"traffic.gap_acceptance": True, "planner.lane_body_cost": 2.0}))
    assert res.summary["end_reason"] == "goal" and not res.summary["collision"]
    with open(out / "steps.csv", newline="") as fh:
        steps = list(csv.DictReader(fh))
    t = np.array([float(r["time_s"]) for r in steps])
    aborting = np.array([r["wait"] == "gap_abort:onc" for r in steps])
    assert aborting.any() and {r["recovery"] for r in np.array(steps)[aborting]} >= {"backup"}
    fcd = ia.read_fcd(out / "fcd.xml.gz")
    ego = ia.read_ego(out / "steps.csv")
    net = sumolib.net.readNet(str(DATA / "street.net.xml"))
    j = ia.judge(fcd, ego, ia.read_vtypes([DATA / "street.rou.xml"]), ia.lanes_from_net(net))
    print({k: j[k] for k in ("contacts_moving", "contacts_static", "min_gap_moving_m", "standoff_s", "max_standoff_s",
                             "hard_brakers", "in_oncoming_s", "max_intrusion_m")})
    assert j["contacts_moving"] == [] and j["contacts_static"] == []
    assert j["max_standoff_s"] <= 3.0 and j["standoffs"] == 0 and j["hard_brakers"] == []
    # the oncoming car's front reaches the ego's front: from then until it has gone by, the ego's body is
    # wholly in its own lane (its corners south of the centre line, y = 0)
    onc = fcd.vid == "onc"
    ot, ox = fcd.t[onc], fcd.x[onc]                 # the front bumper: the car drives west
    ex_front = np.interp(ot, t, ego.x + 0.5 * L * np.cos(ego.yaw))
    meet = float(ot[np.argmax(ox <= ex_front + 0.5)])
    gone = float(ot[np.argmax(ox <= np.interp(ot, t, ego.x) - 0.5 * L - 4.5)])
    corners_y = ego.y[:, None] + np.array([1, 1, -1, -1]) * 0.5 * L * np.sin(ego.yaw)[:, None] \
        + np.array([1, -1, 1, -1]) * HW * np.cos(ego.yaw)[:, None]
    back = corners_y.max(axis=1) <= 0.0
    first_back = float(t[np.flatnonzero(back & (t > t[aborting][0]))[0]])
    print("abort at", t[aborting][0], "back at", first_back, "meet", meet, "gone", gone)
    assert first_back < meet and back[(t >= first_back) & (t < gone)].all()
    # then it passes through the oncoming lane behind the car
    over = t[corners_y.max(axis=1) > 0.5]
    assert (over > gone).any()


def test_the_keeper_step_stops_the_car_then_hands_the_way_back_and_drops_an_abort_without_one():
    """Through GapKeeper.step: the abort puts a line across the road beyond the car's stopping point; once
    the car stands the way back is handed out; standing without one (a car closed up behind) for
    ABORT_GIVE_UP_S, the car completes the pass."""
    from dataclasses import replace

    from sumo_acodwa.planning.oncoming import ABORT_GIVE_UP_S
    from sumo_acodwa.planning.world import Snapshot

    st = stretches(ROUTE, LANES, HW - 0.3, 0.0, 200.0, 12.0)[0]
    s1 = st.s_in - 2.0
    area = DrivableArea.from_lanes([([(0.0, 0.0), (200.0, 0.0)], 6.4)])

    def snap(t: float, v: float, moving: ShapeSet) -> Snapshot:
        ego = replace(pose_on_route(s1), v=v)
        return Snapshot(t, ego, PARKED, moving, area, (190.0, -1.6), lanes=LANES)

    for behind, gives_up in ((ShapeSet.empty(), False), (None, True)):
        keeper = committed_keeper(st.s_in - 3.0)
        onc = oncoming(st.s_out + 40.0)
        out, _ = keeper.step(snap(0.0, 2.0, onc), ROUTE, s1, (100.0, 1.2), FIELD, 1.3)
        assert keeper.wait_reason() == "gap_abort:onc" and keeper.take_return() is None   # still moving
        line = [r for r in out.virtual.ids if r.startswith("gap:")]
        assert line == ["gap:onc"]
        x_line = float(out.virtual.centre[out.virtual.ids.index("gap:onc"), 0])
        front = pose_on_route(s1).x + 0.5 * L
        assert front + 1.5 < x_line < front + 1.5 + 2.0 ** 2 / (2.0 * CFG.wait_decel_mps2) + 0.5
        if behind is None:   # a car closes up behind the standing ego
            x, y = ROUTE.point_at(s1 - 5.0)
            onc = onc.concat(ShapeSet.from_shapes([Rect(x, y, 0.0, L, W, id="follower", kind="vehicle")]))
        t, handed = 0.1, None
        while t < ABORT_GIVE_UP_S + 0.5 and keeper.abort:
            keeper.step(snap(t, 0.0, onc), ROUTE, s1, (100.0, 1.2), FIELD, 1.3)
            handed = keeper.take_return()
            if handed is not None:
                break
            t += 0.1
        if gives_up:
            assert handed is None and keeper.abort == "" and keeper.wait_reason() == ""
            assert t == pytest.approx(ABORT_GIVE_UP_S + 0.1, abs=0.15)
        else:
            assert handed is not None and t == pytest.approx(0.1) and keeper.abort == "onc"
            assert np.allclose(handed[0, :2], ROUTE.point_at(s1))


def test_the_abort_line_stays_where_the_abort_put_it_and_the_speed_cap_brakes_for_it():
    """A car that does not brake after the abort (the local planner keeps its speed) meets the line the
    abort put down, not one that recedes with it (field 99022: a line at the stopping distance ahead of
    the car moved on with it, and the car drove at 7-9 m/s into the parked row); the speed cap leaves it
    the speed from which it stops before the line at wait_decel_mps2."""
    from dataclasses import replace

    from sumo_acodwa.planning.world import Snapshot

    st = stretches(ROUTE, LANES, HW - 0.3, 0.0, 200.0, 12.0)[0]
    area = DrivableArea.from_lanes([([(0.0, 0.0), (200.0, 0.0)], 6.4)])
    keeper = committed_keeper(st.s_in - 3.0)
    onc = oncoming(st.s_out + 40.0)
    v = 5.0
    xs, caps = [], []
    for k in range(4):
        s = st.s_in - 2.0 + 0.5 * k               # the car drives on at 5 m/s, 0.5 m a step
        ego = replace(pose_on_route(s), v=v)
        out, _ = keeper.step(Snapshot(0.1 * k, ego, PARKED, onc, area, (190.0, -1.6), lanes=LANES), ROUTE, s,
                             (100.0, 1.2), FIELD, 1.3)
        assert keeper.wait_reason() == "gap_abort:onc"
        xs.append(float(out.virtual.centre[out.virtual.ids.index("gap:onc"), 0]))
        caps.append(out.speed_limit_mps)
    # where the abort put it: 1.5 m beyond the stop from 5 m/s at 3 m/s^2 (4.17 m) ahead of the front
    s_line = st.s_in - 2.0 + 0.5 * L + 1.5 + v * v / (2.0 * CFG.wait_decel_mps2)
    assert xs[0] == pytest.approx(ROUTE.point_at(s_line)[0], abs=0.05)
    assert max(xs) - xs[0] < 1e-6                  # it does not move on with the car (2 m driven)
    # the cap: the speed from which the car stops 1 m before the line's near face at wait_decel_mps2
    front = st.s_in - 2.0 + 1.5 + 0.5 * L
    room = s_line - 0.5 - 1.0 - front
    assert caps[-1] == pytest.approx(math.sqrt(2.0 * CFG.wait_decel_mps2 * room), rel=0.05)
    assert caps[0] == pytest.approx(v, rel=0.02) and caps[-1] < 0.85 * v


def test_an_oncoming_car_counts_until_its_rear_has_gone_by_the_waiting_ego():
    """The ego stands at a wait point 5 m before the stretch; an oncoming car already a car's length behind
    the stretch's entry but still beside the ego keeps it waiting (pulling out swings its front corner over
    the centre line beside the car); once the car's rear has gone by the ego's rear the pass may begin."""
    from sumo_acodwa.planning.oncoming import decide

    st = stretches(ROUTE, LANES, HW - 0.3, 0.0, 200.0, 12.0)[0]
    s_w = st.s_in - 5.0
    beside = decide(st, ROUTE, oncoming(st.s_in - L - 1.0), s_w, 0.0, L, 13.89, CFG, lanes=LANES, half_width=HW)
    assert beside.wait and beside.blocker == "onc"
    gone = decide(st, ROUTE, oncoming(s_w - L - 0.5), s_w, 0.0, L, 13.89, CFG, lanes=LANES, half_width=HW)
    assert not gone.wait
