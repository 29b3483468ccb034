"""sim/watch.py and RunLog.meet: standoffs, hard brakers because of the ego and unconnected entries
measured during the run, against known cases and against the FCD judge (metrics/interaction.py) on
real SUMO runs."""

from __future__ import annotations

import csv
import math
import sys
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

from sumo_acodwa.config import Config
from sumo_acodwa.metrics import interaction as ia
from sumo_acodwa.metrics.run_log import RunLog
from sumo_acodwa.sim import watch as W
from sumo_acodwa.sim.scene import (
    VAR_ACCELERATION,
    VAR_ANGLE,
    VAR_LENGTH,
    VAR_POSITION,
    VAR_SPEED,
    VAR_WIDTH,
)

ROOT = Path(__file__).resolve().parents[1]
COLUMNS = ("standoff_s", "standoffs", "max_standoff_s", "hard_brakers", "unconnected_entries")

# a straight two-way street along x: eastbound a_0 (y = -1.6) to x = 100, then b_0 on to 200 (a_0 leads
# there), and c_0 beside b_0 that a_0 does not lead to; the westbound lane w_0 (y = 1.6) over the whole length
LANES = ia.LaneSet(
    ("a_0", "b_0", "c_0", "w_0"),
    (np.array([[0.0, -1.6], [100.0, -1.6]]), np.array([[100.0, -1.6], [200.0, -1.6]]),
     np.array([[100.0, -4.8], [200.0, -4.8]]), np.array([[200.0, 1.6], [0.0, 1.6]])),
    np.array([3.2, 3.2, 3.2, 3.2]),
    {"a_0": frozenset({"b_0"}), "b_0": frozenset(), "c_0": frozenset(), "w_0": frozenset()})


def veh(fx: float, fy: float, angle: float, speed: float, accel: float) -> dict:
    return {VAR_POSITION: (fx, fy), VAR_ANGLE: angle, VAR_SPEED: speed, VAR_ACCELERATION: accel,
            VAR_LENGTH: 4.5, VAR_WIDTH: 1.8}


def fake_watch(monkeypatch, res: dict, static: set[str] = frozenset(), decel: float = 4.5) -> W.Watch:
    """A Watch over a scene whose context subscription gives ``res`` (no SUMO)."""
    boxes = np.array([(s[:, 0].min() - 1.6, s[:, 1].min() - 1.6, s[:, 0].max() + 1.6, s[:, 1].max() + 1.6)
                      for s in LANES.shapes])
    monkeypatch.setattr(W, "network_lanes", lambda net: (LANES, boxes))
    vehicle = SimpleNamespace(getContextSubscriptionResults=lambda ego: res, getDecel=lambda vid: decel)
    scene = SimpleNamespace(c=SimpleNamespace(vehicle=vehicle), b=SimpleNamespace(error=RuntimeError), ego_id="ego",
                            static_vehicles={v: None for v in static}, off_road_stopped=set(), length=4.5, width=1.8,
                            context=lambda: res)
    return W.Watch(scene, None)  # type: ignore[arg-type]


def test_a_car_standing_in_front_while_the_ego_is_in_its_lane_is_a_standoff_step(monkeypatch):
    # the ego 1.9 m into the westbound lane at x = 14, an oncoming car standing with its front at x = 22
    res = {"ego": veh(16.25, 1.0, 90.0, 0.0, 0.0), "onc": veh(22.0, 1.6, 270.0, 0.0, 0.0)}
    w = fake_watch(monkeypatch, res)
    assert w.observe(14.0, 1.0, 0.0, "").standoff
    # the same car 16 m away (rectangle to rectangle): out of STANDOFF_RANGE_M
    res["onc"] = veh(32.26, 1.6, 270.0, 0.0, 0.0)
    assert not w.observe(14.0, 1.0, 0.0, "").standoff
    # standing 5.75 m in front, but the ego only 0.1 m over the centre line (less than IN_LANE_M): none
    res["onc"] = veh(22.0, 1.6, 270.0, 0.0, 0.0)
    assert not w.observe(14.0, -0.8, 0.0, "").standoff
    # still rolling (0.5 m/s), or a stopped (parked) vehicle the scene holds as static: none
    res["onc"] = veh(22.0, 1.6, 270.0, 0.5, 0.0)
    assert not w.observe(14.0, 1.0, 0.0, "").standoff
    res["onc"] = veh(22.0, 1.6, 270.0, 0.0, 0.0)
    assert not fake_watch(monkeypatch, res, static={"onc"}).observe(14.0, 1.0, 0.0, "").standoff


def test_hard_brakers_are_those_with_the_ego_in_their_path(monkeypatch):
    ego = (50.0, -1.6, 0.0)
    res = {
        "fol": veh(44.0, -1.6, 90.0, 6.0, -4.5),     # behind the ego in its lane, braking at its limit
        "onc": veh(65.0, 0.4, 270.0, 6.0, -4.2),     # oncoming, its path over the ego's left side, -4.5 + 0.5
        "gone": veh(40.0, 1.6, 270.0, 6.0, -4.5),    # oncoming, already past the ego: braking for something else
        "side": veh(50.0, -4.8, 90.0, 6.0, -4.5),    # beside the ego in the next lane
        "soft": veh(44.0, -1.6, 90.0, 6.0, -3.9),    # behind, but braking less than its limit allows
    }
    seen = fake_watch(monkeypatch, res).observe(*ego, "")
    assert sorted(seen.hard_brakers) == ["fol", "onc"] and not seen.standoff
    # a vehicle of a vType braking at most 3 m/s^2 is at its limit at -2.5
    res = {"fol": veh(44.0, -1.6, 90.0, 6.0, -2.6)}
    assert fake_watch(monkeypatch, res, decel=3.0).observe(*ego, "").hard_brakers == ("fol",)
    # the strip ends HARD_BRAKE_RANGE_M ahead of the front bumper: a follower 31 m back is not held by the ego
    res = {"fol": veh(47.75 - 31.0, -1.6, 90.0, 6.0, -4.5)}
    assert fake_watch(monkeypatch, res).observe(*ego, "").hard_brakers == ()
    assert ia.ego_in_path(ia.corners(*ego, 4.5, 1.8), 47.75 - 30.0 - 2.25 + 0.01, -1.6, 0.0, 4.5, 1.8).all()


def test_an_entry_from_a_lane_that_does_not_lead_there(monkeypatch):
    w = fake_watch(monkeypatch, {})
    # a_0 -> b_0 is connected; SUMO's mapping onto the westbound lane (the ego passing through it) and
    # a lane unknown to the network (internal, a sidewalk) are no lanes of the ego
    assert [w.observe(x, -1.6, 0.0, lane).entry for x, lane in
            ((90.0, "a_0"), (95.0, "w_0"), (99.0, ":J_0_0"), (105.0, "b_0"))] == ["", "", "", ""]
    w = fake_watch(monkeypatch, {})
    assert [w.observe(x, y, 0.0, lane).entry for x, y, lane in
            ((90.0, -1.6, "a_0"), (105.0, -4.8, "c_0"), (110.0, -4.8, "c_0"))] == ["", "a_0->c", ""]
    # heading west on a_0 is no lane of the ego either
    w = fake_watch(monkeypatch, {})
    assert [w.observe(x, -1.6, math.pi, lane).entry for x, lane in ((90.0, "a_0"), (105.0, "c_0"))] == ["", ""]


def test_run_log_counts_spells_brakers_and_entries():
    log = RunLog()
    pattern = [1] * 31 + [0] * 5 + [1] * 30 + [0] + [1] * 10      # 3.1 s, 3.0 s (not more than 3 s), 1.0 s
    for k, s in enumerate(pattern):
        log.meet(bool(s), ("onc.1",) if k in (3, 40) else ("fol",) if k == 50 else (), "a_0->c" if k == 60 else "",
                 0.1 * k, 0.1)
    got = log.interaction()
    assert got["standoff_s"] == pytest.approx(7.1) and got["standoffs"] == 1
    assert got["max_standoff_s"] == pytest.approx(3.1) and got["hard_brakers"] == 2
    assert got["unconnected_entries"] == 1 and log.unconnected == ["a_0->c@6.0"]
    assert RunLog().interaction() == dict(standoff_s=0.0, standoffs=0, max_standoff_s=0.0, hard_brakers=0,
                                          unconnected_entries=0)


def run_and_judge(cfg: Path, out: Path, cfg_run: Config | None = None) -> tuple[dict, dict]:
    """A run of ``cfg`` (with ``cfg_run``, default the defaults) with SUMO's FCD output, its summary row and the
    FCD judge's verdict on it."""
    cfg_run = Config() if cfg_run is None else cfg_run
    from sumo_acodwa.sim.cosim import RunOptions, run_scenario
    sys.path.insert(0, str(ROOT / "benchmarks"))
    import traffic as T

    res = run_scenario(RunOptions(cfg, out, plot=False, sumo_args=["--fcd-output", "fcd.xml.gz",
                                                                   "--fcd-output.acceleration", "true"]), cfg_run)
    with open(out / "summary.csv", newline="") as fh:
        row = next(csv.DictReader(fh))
    assert all(float(row[k]) == pytest.approx(float(res.summary[k])) for k in COLUMNS)   # written as returned
    return res.summary, T.judge_run(cfg, out)


@pytest.mark.sumo
def test_a_standoff_on_a_one_lane_street_agrees_with_the_fcd_judge(tmp_path):
    """One lane each way, 700 veh/h oncoming, vans and a row of parked cars (generate --network street
    --lanes 1 --moving 700 --mix parked,van --seed 11): the ego stands in the oncoming lane while an
    oncoming car stands in front of it (measured 7.2 s online, 7.1 s by the judge: in the first step the
    oncoming car's speed is below 0.1 m/s to SUMO and 0.10 m/s in the FCD's two decimals). Without the gap
    keeper and the lane body cost (``examples/free_lanes.toml``): with them the ego waits in its own lane."""
    free = Config().with_overrides({"traffic.gap_acceptance": False, "planner.lane_body_cost": 0.0})
    s, j = run_and_judge(ROOT / "tests" / "data" / "standoff" / "street_1x1_straight_s11.sumocfg", tmp_path / "run",
                         free)
    assert s["standoffs"] >= 1 and s["standoffs"] == j["standoffs"]
    assert s["standoff_s"] > ia.STANDOFF_S
    assert s["standoff_s"] == pytest.approx(j["standoff_s"], abs=0.5)
    assert s["max_standoff_s"] == pytest.approx(j["max_standoff_s"], abs=0.5)
    assert s["hard_brakers"] == len(j["hard_brakers_by_ego"]) and s["hard_brakers"] >= 1
    assert s["unconnected_entries"] == len(j["unconnected_entries"]) == 0


@pytest.mark.sumo
def test_a_quiet_street_has_no_interaction(tmp_path):
    """No traffic: nothing to stand off against, nobody to brake, no junction."""
    s, j = run_and_judge(ROOT / "scenarios" / "street_one_lane_quiet" / "street_one_lane_quiet.sumocfg",
                         tmp_path / "run")
    assert s["end_reason"] == "goal"
    assert {k: s[k] for k in COLUMNS} == dict(standoff_s=0.0, standoffs=0, max_standoff_s=0.0, hard_brakers=0,
                                              unconnected_entries=0)
    assert j["standoff_s"] == 0.0 and j["hard_brakers_by_ego"] == [] and j["unconnected_entries"] == []
