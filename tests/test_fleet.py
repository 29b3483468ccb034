"""Automated vehicles as traffic (issue 29): Fleet makes an agent for every automated vehicle as it
departs, against real SUMO; a fleet run's long outputs match docs/outputs.md."""

from __future__ import annotations

import csv
import math
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from sumo_acodwa import Fleet
from sumo_acodwa.config import Config
from sumo_acodwa.errors import InputError
from sumo_acodwa.geometry import Rect, ShapeSet
from sumo_acodwa.metrics.records import STEP_COLUMNS, SUMMARY_COLUMNS
from sumo_acodwa.sim import backend as be
from sumo_acodwa.sim.agent import VEHICLE_LEFT
from sumo_acodwa.sim.cosim import TRAFFIC_COLUMNS, RunOptions, run_scenario
from sumo_acodwa.sim.fleet import FLEET_STEP_COLUMNS, parse_automate, share_pick

ROOT = Path(__file__).resolve().parent.parent
DATA = ROOT / "tests" / "data" / "fleet"
FLEET = DATA / "fleet.sumocfg"
HEADON = DATA / "headon.sumocfg"


def _start(cfg_path: Path, seed: int = 42):
    import libsumo
    import sumolib
    libsumo.start([sumolib.checkBinary("sumo"), "-c", str(cfg_path), *be.SUMO_DEFAULTS, "--seed", str(seed)])
    return libsumo


def _documented(section: str) -> list[str]:
    """The column names of one table of docs/outputs.md (the table under ``## section``)."""
    text = (ROOT / "docs" / "outputs.md").read_text()
    body = text.split(f"## {section}\n", 1)[1].split("\n## ", 1)[0]
    return re.findall(r"^\| `([a-z_0-9]+)` \|", body, flags=re.M)


def test_share_pick_is_reproducible_and_nested():
    """The pick of (seed, id) is fixed, uniform-looking, and differs with the seed: a share automates
    a superset of every smaller share's vehicles."""
    ids = [f"car.{i}" for i in range(2000)]
    picks = np.array([share_pick(7, v) for v in ids])
    assert picks.tolist() == [share_pick(7, v) for v in ids]
    assert 0.0 <= picks.min() and picks.max() < 1.0
    assert abs(float((picks < 0.25).mean()) - 0.25) < 0.03
    assert picks.tolist() != [share_pick(8, v) for v in ids]
    assert set(np.flatnonzero(picks < 0.1)) <= set(np.flatnonzero(picks < 0.3))
    assert parse_automate(["car=0.25", "bus=40%", "truck"]) == {"car": 0.25, "bus": 0.4, "truck": 1.0}
    for bad in (["car=2"], ["=0.5"], ["car=x"], ["car", "car=0.5"]):
        with pytest.raises(InputError):
            parse_automate(bad)


@pytest.mark.sumo
def test_marked_flow_and_automate_share_are_driven_and_arrive(tmp_path):
    """run on fleet.sumocfg with --automate car=0.25: the marked flow's 3 vehicles and the cars whose
    pick is below 0.25 (human.0 and human.2 at seed 42, not human.1) get agents as they depart; each
    drives to the end of its route (the goal) and leaves. One long steps.csv (ego_id first), one
    summary row per ego, traffic.csv with every vehicle, columns as docs/outputs.md lists them."""
    picked = {f"human.{i}" for i in range(3) if share_pick(42, f"human.{i}") < 0.25}
    assert picked == {"human.0", "human.2"}          # the share splits the flow
    res = run_scenario(RunOptions(FLEET, tmp_path / "o", plot=False, automate={"car": 0.25}), Config())
    assert res.exit_code == 0, res.error
    egos = {"auto.0", "auto.1", "auto.2"} | picked
    assert {s["ego"] for s in res.summaries} == egos
    assert all(s["end_reason"] == "goal" and not s["collision"] for s in res.summaries)
    summary = list(csv.DictReader((tmp_path / "o" / "summary.csv").open()))
    assert list(summary[0]) == SUMMARY_COLUMNS == _documented("summary.csv")
    assert {r["ego"] for r in summary} == egos
    steps = list(csv.DictReader((tmp_path / "o" / "steps.csv").open()))
    assert list(steps[0]) == FLEET_STEP_COLUMNS == ["ego_id", *STEP_COLUMNS]
    assert _documented("steps.csv") == STEP_COLUMNS
    assert "the column `ego_id` (the vehicle the row is about) first" in (ROOT / "docs" / "outputs.md").read_text()
    for s in res.summaries:   # every ego's rows, as many as its steps, and it ends at its route's end
        mine = [r for r in steps if r["ego_id"] == s["ego"]]
        assert len(mine) == s["steps"] > 20
        x_end = float(mine[-1]["x_m"])
        assert (x_end > 190.0) if s["ego"].startswith("auto") else (x_end < 10.0)
    traffic = list(csv.DictReader((tmp_path / "o" / "traffic.csv").open()))
    assert list(traffic[0]) == TRAFFIC_COLUMNS == _documented("traffic.csv")
    assert {r["id"]: r["automated"] for r in traffic} == {
        **{v: "1" for v in egos}, "human.1": "0"}
    assert all(r["finished"] == "1" and r["vclass"] == "passenger" for r in traffic)
    human = next(r for r in traffic if r["id"] == "human.1")
    assert 5.0 < float(human["duration_s"]) < 15.0 and float(human["route_length_m"]) == pytest.approx(90.0)
    # an agent's length is its driven path (SUMO's routeLength counts the lanes moveToXY mapped it to)
    driven = {r["ego"]: float(r["path_length_m"]) for r in summary}
    assert all(float(r["route_length_m"]) == pytest.approx(driven[r["id"]], abs=0.01) for r in traffic if r["id"] in driven)


@pytest.mark.sumo
def test_removed_vehicle_ends_its_agent_and_release_hands_back():
    """In the user's own loop: a driven vehicle that TraCI removes ends its agent with "vehicle left",
    end_detail "removed", and SUMO steps on; with run.at_goal = "release" a vehicle at its goal is
    SUMO's again: it stays in the network and then arrives at its route's end."""
    c = _start(FLEET)
    try:
        fleet = Fleet(c, _release_config())
        removed, released_seen = False, False
        while not fleet.done and c.simulation.getTime() < 40.0:
            fleet.step()
            a0 = fleet.agents[0] if fleet.agents else None
            if a0 is not None and a0.end_reason == "goal" and "auto.0" in c.vehicle.getIDList():
                released_seen = True     # at its goal, and still in the network: SUMO drives it
            a1 = fleet.active.get("auto.1")
            if not removed and a1 is not None and a1.stats.steps >= 10:
                c.vehicle.remove("auto.1")
                removed = True
                fleet.step()          # ends the agent before SUMO steps (its subscription goes)
                assert a1.done and a1.end_reason == VEHICLE_LEFT and a1.end_detail == "removed"
            c.simulationStep()
        fleet.close()
        ends = {a.ego_id: (a.end_reason, a.end_detail) for a in fleet.agents}
        assert ends == {"auto.0": ("goal", "released"), "auto.1": (VEHICLE_LEFT, "removed"),
                        "auto.2": ("goal", "released")}
        assert released_seen and fleet.done   # the released vehicles arrived: SUMO expects no more
    finally:
        c.close()


@pytest.mark.sumo
def test_an_internal_error_in_one_agents_planner_ends_that_agent_only(monkeypatch):
    """A planner bug in one agent (a RuntimeError from its controller: measured, a Hybrid A* path under its
    margin at 100 egos) ends that agent with end_reason "error" and the message, its vehicle standing where it
    is (held there); the other agents drive on."""
    from sumo_acodwa.planning.controller import Controller

    real = Controller.step
    calls = {"n": 0}

    def failing(self: Controller, snap):   # the second agent's controller fails at its 5th step
        if len(fleet.agents) > 1 and self is fleet.agents[1].ctrl:
            calls["n"] += 1
            if calls["n"] == 5:
                raise RuntimeError("hybrid A* path keeps only 0.109 m < margin 0.200 m")
        return real(self, snap)

    monkeypatch.setattr(Controller, "step", failing)
    c = _start(FLEET)
    try:
        fleet = Fleet(c, _release_config())
        while not fleet.done and c.simulation.getTime() < 40.0:
            fleet.step()
            c.simulationStep()
        fleet.close()
        ends = {a.ego_id: a.end_reason for a in fleet.agents}
        # auto.1 stands held where it failed, near the start: auto.2, behind it, may not depart at all
        assert ends["auto.1"] == "error" and ends["auto.0"] == "goal" and ends.get("auto.2") not in ("collision", "error"), ends
        assert "internal error: RuntimeError: hybrid A* path keeps only" in fleet.agents[1].error
        failed = fleet.agents[1]
        assert failed.standing is not None and c.vehicle.getSpeed("auto.1") == 0.0
    finally:
        c.close()


def _release_config() -> Config:
    from dataclasses import replace
    cfg = Config()
    return replace(cfg, run=replace(cfg.run, at_goal="release"))


@pytest.mark.sumo
def test_two_automated_vehicles_head_on_do_not_touch(tmp_path):
    """headon.sumocfg: east must pass the parked car over west's lane while west comes towards it;
    both reach their goals, and after every step the two rectangles (exact geometry) keep apart,
    though they come within about a car's width of each other (east, the gap keeper on, waits for west)."""
    c = _start(HEADON)
    try:
        fleet = Fleet(c, steps_csv=tmp_path / "steps.csv")
        min_pair = math.inf
        while not fleet.done and c.simulation.getTime() < 60.0:
            fleet.step()
            live = [a for a in fleet.active.values() if a.snap is not None and a.last_row is not None]
            if len(live) == 2:
                e0, e1 = (a.snap.ego for a in live)
                other = ShapeSet.from_shapes([Rect(e1.x, e1.y, e1.yaw, e1.length, e1.width, id="other")])
                d = other.rect_distance(np.array([[e0.x, e0.y, e0.yaw]]), e0.length, e0.width)[0, 0]
                min_pair = min(min_pair, float(d))
            c.simulationStep()
        fleet.close()
    finally:
        c.close()
    assert {a.ego_id: a.end_reason for a in fleet.agents} == {"east": "goal", "west": "goal"}
    assert 0.0 < min_pair < 2.0     # measured 1.70 m (0.82 m with traffic.gap_acceptance off)


@pytest.mark.sumo
def flow_agents(c, fleet) -> list:
    """Step fleet.sumocfg until its marked flow's 3 vehicles have planned (at most 12 s); their agents."""
    while c.simulation.getTime() < 12.0 and sum(a.ctrl is not None for a in fleet.agents) < 3:
        fleet.step()
        c.simulationStep()
    return [a for a in fleet.agents if a.ego_id.startswith("auto.")]


def test_a_flows_egos_share_lane_map_and_road_edge_field():
    """fleet.sumocfg: the marked flow's 3 vehicles on one route build one lane map and one road-edge
    field between them (SharedWorld), and each ego's static layer equals, bit for bit, one built
    without sharing on the fleet's lattice of tiles."""
    from sumo_acodwa.planning.clearance_field import ClearanceField, EdgeTiles
    c = _start(FLEET)
    try:
        fleet = Fleet(c)
        ags = flow_agents(c, fleet)
        assert len(ags) == 3 and all(a.ctrl is not None and a.scene is not None for a in ags)
        first = ags[0]
        for a in ags[1:]:
            assert a.scene.lanes is first.scene.lanes and a.scene.lanes is not None
            assert a.ctrl.costmap._cache["edge"] is first.ctrl.costmap._cache["edge"]
            cm, snap = a.ctrl.costmap, a.snap
            # built alone on the fleet's lattice (a pool of its own): the same grid and values, bit for bit
            # (one route: one road edge, the pool's tiles are this ego's own)
            pool = a.edge_tiles
            assert pool is not None and cm.pool is pool
            alone = EdgeTiles(pool.x0, pool.y0, pool.cell, 4096)
            own = ClearanceField.build(snap.area, snap.static, cm.map.field_cell_m,
                                       cm.field_cap(a.ctrl.vehicle(snap)), cm.box, {}, alone)
            assert own.spec == a.ctrl.field.spec
            for which in ("dist", "edge", "obstacle"):
                assert np.array_equal(own.dense(which), a.ctrl.field.dense(which))
        fleet.close()
    finally:
        c.close()


@pytest.mark.parametrize("args, pattern", [
    (["--automate", "bus"], r"^error: --automate bus: no vType 'bus' in the scenario's route and additional files"),
    (["--automate", "car=1.5"], r"^error: --automate 'car=1.5': the share must be a number in \[0, 1\]"),
    (["--automate", "car", "--ego", "auto.0"], r"^error: --ego and --automate: "),
])
def test_bad_automate_is_one_line_exit_2(tmp_path, args, pattern):
    """A bad --automate is refused in one line with exit code 2, before SUMO starts: no run folder."""
    r = subprocess.run([sys.executable, "-m", "sumo_acodwa", "run", str(FLEET), "--out", str(tmp_path / "o"),
                        *args], capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 2, r.stderr
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and re.match(pattern, lines[0]), r.stderr
    assert not (tmp_path / "o").exists()


@pytest.mark.sumo
def test_a_fleet_run_ends_at_sumos_end_option(tmp_path):
    """SUMO's --end given after the scenario ends a fleet run there, agents still driving end "end_time"."""
    res = run_scenario(RunOptions(FLEET, tmp_path / "o", plot=False, automate={"car": 0.25},
                                  sumo_args=["--end", "4"]), Config())
    assert res.summaries and all(s["end_reason"] == "end_time" for s in res.summaries)
    assert max(float(s["sim_time_s"]) for s in res.summaries) <= 4.0 + 1e-6
    traffic = list(csv.DictReader((tmp_path / "o" / "traffic.csv").open()))
    assert traffic and not any(r["finished"] == "1" for r in traffic if r["automated"] == "1")


@pytest.mark.sumo
def test_an_agent_that_ends_standing_is_held_at_its_pose():
    """headon.sumocfg: east, turned out to pass the parked car, ends stuck with ``run.on_stuck = "hold"``;
    its vehicle stands where it stopped, at its heading, for every later step (SUMO on its own turns a
    car it no longer moves to its lane's direction about the front bumper, swinging the rear into
    whoever stands beside it)."""
    c = _start(HEADON)
    try:
        fleet = Fleet(c, Config().with_overrides({"run.on_stuck": "hold"}))
        east = None
        while c.simulation.getTime() < 30.0:
            fleet.step()
            a = fleet.active.get("east")
            if a is not None and a.snap is not None and abs(math.remainder(a.snap.ego.yaw, 2 * math.pi)) > 0.12:
                east = a
                break
            c.simulationStep()
        assert east is not None, "east never turned out"
        east._finish("stuck")
        assert east.done and east.standing is not None
        fx, fy = c.vehicle.getPosition("east")
        c.simulationStep()
        angle = c.vehicle.getAngle("east")
        assert abs(math.remainder(math.radians(90.0 - angle) - east.standing[2], 2 * math.pi)) < 1e-3
        for _ in range(30):
            fleet.step()
            c.simulationStep()
            assert c.vehicle.getAngle("east") == pytest.approx(angle, abs=0.01)
            assert c.vehicle.getPosition("east") == pytest.approx((fx, fy), abs=0.01)
            assert c.vehicle.getSpeed("east") == 0.0
        fleet.close()
    finally:
        c.close()
