"""Before a junction, a lane connected to the route's next edge (issue 27): the lane map's
:data:`~sumo_acodwa.planning.lanes.ROUTE_END` state, its cost in every planner, and closed loops on real
SUMO.

The network (tests/data/junction_lanes, README there): the two-lane street ``AB`` narrows to the one
lane ``BC`` at ``B``; only ``AB_0`` (the right lane, y = -5.25) has a connection to ``BC``, whose lane
lies in line with ``AB_1`` (y = -1.75). ``AB`` is 196 m long at 13.89 m/s, so ``AB_1``'s last
10 s x 13.89 m/s = 138.9 m (from x = 57.1) are ROUTE_END. The ego starts at x = 20 in ``AB_1``
(``drop_left``) or ``AB_0`` (``drop_right``) and drives to (290, -1.75) on ``BC``.
"""

from __future__ import annotations

import csv
import math
from pathlib import Path

import numpy as np
import pytest

from sumo_acodwa.config import Config
from sumo_acodwa.drivable import DrivableArea
from sumo_acodwa.errors import InputError
from sumo_acodwa.geometry import ShapeSet
from sumo_acodwa.planning.hybrid_astar import lane_kernel_args
from sumo_acodwa.planning.hybrid_kernels import _lane_rate
from sumo_acodwa.planning.lanes import OFF_ROUTE, ON_ROUTE, ROUTE_END, LaneMap, lane_cost
from sumo_acodwa.planning.raster import GridSpec
from sumo_acodwa.planning.world import EgoState, Snapshot

DATA = Path(__file__).resolve().parent / "data" / "junction_lanes"
FAST = Config().with_overrides({"planner.global_planner": "astar"})
WRONG, OFF = FAST.planner.wrong_way_cost, FAST.planner.off_route_cost
AB_END_X_M = 196.0          # AB's lanes end here (the junction B begins)
END_FROM_X_M = AB_END_X_M - 10.0 * 13.89   # AB_1's ROUTE_END stretch begins here
LANE_BOUNDARY_Y_M = -3.5    # between AB_0 (y = -5.25) and AB_1 (y = -1.75)
NO_CONNECTION = "because there is no connection to the next edge"


def two_lanes(end_m: float = 40.0, margin_m: float = 0.0) -> LaneMap:
    """Two 3.5 m lanes eastwards over 0..100 m: the right one (y = -1.75) leads on, the left one
    (y = +1.75) does not over its last ``end_m``; and a lane of another edge north of them."""
    lanes = [([(0.0, -1.75), (100.0, -1.75)], 3.5, True),
             ([(0.0, 1.75), (50.0, 1.75), (100.0, 1.75)], 3.5, True, end_m),
             ([(0.0, 5.25), (100.0, 5.25)], 3.5, False)]
    return LaneMap.from_lanes(lanes, GridSpec.covering(-1.0, -4.0, 101.0, 8.0, 0.25), unconnected={"L_1": "N"},
                              end_margin_m=margin_m)


# -- the planning core ------------------------------------------------------------------------------
def test_route_end_marks_the_last_stretch_of_the_lane_that_does_not_lead_on():
    lm = two_lanes(40.0)
    xy = np.array([[10.0, 1.75], [59.5, 1.75], [60.5, 1.75], [99.0, 1.75], [99.0, -1.75], [50.0, 5.25],
                   [50.0, 20.0]])
    d, r = lm.cells_at(xy)
    assert r.tolist() == [ON_ROUTE, ON_ROUTE, ROUTE_END, ROUTE_END, ON_ROUTE, OFF_ROUTE, OFF_ROUTE]
    assert d[:5] == pytest.approx(0.0)
    assert lm.unconnected == {"L_1": "N"}
    # the stretch is the lane's last 40 m along its centreline, across its inner vertex at x = 50
    assert two_lanes(60.0).cells_at(np.array([[40.5, 1.75], [39.5, 1.75]]))[1].tolist() == [ROUTE_END, ON_ROUTE]
    # longer than the lane: all of it; the resampled map keeps the states and the ids
    assert (two_lanes(500.0).cells_at(np.array([[0.2, 1.75], [99.8, 1.75]]))[1] == ROUTE_END).all()
    coarse = lm.resample(GridSpec.covering(-1.0, -4.0, 101.0, 8.0, 0.5))
    assert coarse.cells_at(xy)[1].tolist() == r.tolist() and coarse.unconnected == lm.unconnected
    # with a margin the stretch reaches 1 m into the lane beside it (only there: not before it, nor into
    # the other edge's lane)
    wide = two_lanes(40.0, 1.0)
    beside = np.array([[80.0, -0.4], [80.0, -1.2], [30.0, -0.4], [80.0, 4.0], [80.0, 1.75]])
    assert wide.cells_at(beside)[1].tolist() == [ROUTE_END, ON_ROUTE, ON_ROUTE, OFF_ROUTE, ROUTE_END]
    assert lm.cells_at(beside)[1].tolist() == [ON_ROUTE, ON_ROUTE, ON_ROUTE, OFF_ROUTE, ROUTE_END]
    assert wide.cells_at(beside)[0] == pytest.approx(lm.cells_at(beside)[0])   # the directions unchanged
    with pytest.raises(InputError, match="end_m"):
        LaneMap.from_lanes([([(0.0, 0.0), (10.0, 0.0)], 3.5, True, -1.0)], GridSpec.covering(0, -2, 10, 2, 0.5))


def test_route_end_costs_the_wrong_way_rate_whatever_the_heading():
    h = np.array([0.0, math.pi / 2, math.pi])
    end = lane_cost(np.zeros(3), np.full(3, ROUTE_END, np.uint8), h, 2.0, 0.3)
    assert end.tolist() == pytest.approx([2.0, 2.0, 4.0])        # + the wrong way itself when against it
    on = lane_cost(np.zeros(3), np.full(3, ON_ROUTE, np.uint8), h, 2.0, 0.3)
    assert on.tolist() == pytest.approx([0.0, 0.0, 2.0])
    assert lane_cost(np.zeros(3), np.ones(3, bool), h, 2.0, 0.3).tolist() == on.tolist()   # a bool map: no state 2
    assert lane_cost(np.full(3, np.nan), np.full(3, ROUTE_END, np.uint8), h, 2.0, 0.3).tolist() == [0.0] * 3
    lm = two_lanes()
    # the wrong-way measure (steps.csv's wrong_way) is the heading's alone
    assert not lm.wrong_way(np.array([[80.0, 1.75]]), 0.0)[0]
    assert lm.wrong_way(np.array([[80.0, 1.75]]), math.pi)[0]


def test_hybrid_kernel_lane_rate_equals_the_lane_cost():
    lm = two_lanes()
    lb = lane_kernel_args(lm, WRONG, OFF)
    pts = np.array([[x, y] for x in (10.0, 55.0, 61.0, 95.0) for y in (-1.75, 0.1, 1.75, 5.25, 9.0)])
    for th in (0.0, 0.6, math.pi):
        ref = lm.cost_at(pts, th, WRONG, OFF)
        got = [_lane_rate(lb, float(x), float(y), th) for x, y in pts]
        assert got == pytest.approx(ref.tolist(), abs=1e-12)
    assert _lane_rate(lb, 80.0, 1.75, 0.0) == pytest.approx(WRONG)


def drop_road(end_m: float) -> tuple[DrivableArea, LaneMap]:
    """The drop net in plain data: lanes L_0 (y = -1.75) and L_1 (y = +1.75) eastwards over 0..100 m, a
    junction over 100..104 m, the next edge's one lane N_0 from 104 to 160 m in line with L_1. Only L_0
    leads on (L_1 is ROUTE_END over its last ``end_m``)."""
    lanes = [([(0.0, -1.75), (100.0, -1.75)], 3.5, True), ([(0.0, 1.75), (100.0, 1.75)], 3.5, True, end_m),
             ([(104.0, 1.75), (160.0, 1.75)], 3.5, True)]
    junction = [(100.0, -3.5), (104.0, 0.0), (104.0, 3.5), (100.0, 3.5)]
    area = DrivableArea.from_lanes([(p, w) for p, w, *_ in lanes], [junction])
    return area, LaneMap.covering(lanes, area.bounds(), 0.25)


def plan_poses(area: DrivableArea, lanes: LaneMap, cfg: Config) -> tuple[np.ndarray, np.ndarray]:
    """The controller's first plan from (5, 1.75) in L_1 to (155, 1.75) on N_0: (grid route waypoints, the
    drivable route's poses)."""
    from sumo_acodwa.planning.controller import Controller
    snap = Snapshot(0.0, EgoState(5.0, 1.75, 0.0), ShapeSet.empty(), ShapeSet.empty(), area, (155.0, 1.75),
                    lanes=lanes)
    ctrl = Controller(cfg, np.random.default_rng(0))
    ctrl.prepare(snap)
    assert ctrl.server.grid_route is not None and ctrl.route is not None and ctrl.route.poses is not None
    return ctrl.server.grid_route.waypoints, ctrl.route.poses


def test_planned_route_enters_the_junction_from_the_lane_that_leads_on():
    """The grid route (A*) and its Hybrid A* refinement both change into L_0 once L_1 stops leading on."""
    area, lanes = drop_road(60.0)
    grid, poses = plan_poses(area, lanes, FAST)
    xs = np.arange(5.0, 155.0, 0.5)
    for xy in (np.column_stack([xs, np.interp(xs, grid[:, 0], grid[:, 1])]), poses[:, :2]):
        stretch = (xy[:, 0] > 50.0) & (xy[:, 0] < 97.0)
        assert stretch.any() and xy[stretch, 1].max() < 0.0       # the centre in L_0 before the junction
        assert xy[xy[:, 0] < 25.0, 1].min() > 0.0                  # and in L_1 while that still leads on
        assert xy[xy[:, 0] > 110.0, 1].min() > 0.0                 # then on N_0
    assert poses[(poses[:, 0] > 50.0) & (poses[:, 0] < 97.0), 1].max() < -0.9   # the body too (half width 0.9)
    # without the state's cost (wrong_way_cost 0, nothing against a lane here): the straight line
    _, straight = plan_poses(area, lanes, FAST.with_overrides({"planner.wrong_way_cost": 0.0}))
    assert straight[:, 1].min() > 1.7


# -- the lane map of a SUMO network ------------------------------------------------------------------
def test_sumo_lane_map_marks_the_lane_without_a_connection():
    from sumo_acodwa.sim.scene import lane_map, read_net, route_lane_ends
    net = read_net(DATA / "drop.net.xml")
    assert route_lane_ends(net, ["AB", "BC"]) == {"AB_1": "BC"}
    assert route_lane_ends(net, ["AB"]) == {} and route_lane_ends(net, ["BC"]) == {}
    lm = lane_map(net, ["AB", "BC"], (0.0, -8.0, 300.0, 2.0))
    assert lm.unconnected == {"AB_1": "BC"}
    xy = np.array([[END_FROM_X_M - 1.0, -1.75], [END_FROM_X_M + 1.0, -1.75], [195.0, -1.75], [195.0, -5.25],
                   [195.0, LANE_BOUNDARY_Y_M - 0.9], [250.0, -1.75]])
    assert lm.cells_at(xy)[1].tolist() == [ON_ROUTE, ROUTE_END, ROUTE_END, ON_ROUTE, ROUTE_END, ON_ROUTE]
    assert (lane_map(net, ["AB", "BC"], (0.0, -8.0, 300.0, 2.0), look_ahead_s=1.0)
            .cells_at(np.array([[180.0, -1.75], [185.0, -1.75]]))[1].tolist() == [ON_ROUTE, ROUTE_END])


# -- closed loops on SUMO ------------------------------------------------------------------------------
def run(name: str, tmp_path: Path, cfg: Config = FAST) -> tuple[dict, list[dict], str]:
    from sumo_acodwa.sim.cosim import RunOptions, run_scenario
    out = tmp_path / name
    log = tmp_path / f"{name}.sumo.log"
    res = run_scenario(RunOptions(DATA / f"{name}.sumocfg", out, plot=False, sumo_args=["--log", str(log)]), cfg)
    with open(out / "steps.csv", newline="") as fh:
        steps = list(csv.DictReader(fh))
    return res.summary, steps, log.read_text() if log.exists() else ""


def lane_before_junction(steps: list[dict]) -> str:
    """The last lane of AB SUMO had the ego on before it left AB."""
    lanes = [r["lane"] for r in steps if r["lane"]]
    first_out = next(i for i, ln in enumerate(lanes) if not ln.startswith("AB_"))
    return lanes[first_out - 1]


@pytest.mark.sumo
def test_sumo_ego_in_the_ending_lane_changes_before_the_junction(tmp_path):
    s, steps, log = run("drop_left", tmp_path)
    assert s["end_reason"] == "goal" and not s["collision"]
    assert lane_before_junction(steps) == "AB_0"
    assert s["unconnected_entries"] == 0 and NO_CONNECTION not in log
    x = np.array([float(r["x_m"]) for r in steps])
    y = np.array([float(r["y_m"]) for r in steps])
    assert y[x < 40.0].min() > LANE_BOUNDARY_Y_M          # no change needed before the stretch: none yet
    near = (x > END_FROM_X_M + 20.0) & (x < AB_END_X_M)
    assert near.any() and y[near].max() < LANE_BOUNDARY_Y_M   # the centre in AB_0 well before B


@pytest.mark.sumo
def test_sumo_without_the_state_cost_the_ego_enters_from_the_ending_lane(tmp_path):
    """With ``planner.wrong_way_cost = 0`` the ROUTE_END cells cost nothing (the route's behaviour
    without the state): the ego keeps AB_1, SUMO reports the missing connection, and the count says so."""
    s, steps, log = run("drop_left", tmp_path, FAST.with_overrides({"planner.wrong_way_cost": 0.0}))
    assert s["end_reason"] == "goal"
    assert lane_before_junction(steps) == "AB_1"
    assert s["unconnected_entries"] == 1 and NO_CONNECTION in log


@pytest.mark.sumo
def test_sumo_ego_in_the_connected_lane_stays_there(tmp_path):
    s, steps, log = run("drop_right", tmp_path)
    assert s["end_reason"] == "goal" and not s["collision"]
    assert {r["lane"] for r in steps if r["lane"].startswith("AB_")} == {"AB_0"}   # no needless change
    assert s["unconnected_entries"] == 0 and NO_CONNECTION not in log
    y = np.array([float(r["y_m"]) for r in steps if float(r["x_m"]) < AB_END_X_M - 5.0])
    assert y.max() < LANE_BOUNDARY_Y_M
