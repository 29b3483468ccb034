"""The swing-out round a double-parked van at speed with ``dwa.dist_curvature_tol`` (off by default): the DWA's
free distance belongs to the arc's curvature (``dwa.curvature_free_distance``), so the slow arcs that end their
horizon short of the van no longer outscore the faster arcs of the same path that reach it."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
import pytest

from sumo_acodwa.config import Config
from sumo_acodwa.planning import dwa

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))


def _dist(v, w, t_free, tol=0.01, cap=50.0, horizon=3.0):
    v, w, t_free = (np.asarray(a, float) for a in (v, w, t_free))
    raw = np.where(np.isfinite(t_free), np.minimum(v * np.where(np.isfinite(t_free), t_free, 0.0), cap), cap)
    return dwa.curvature_free_distance(raw, v, w, t_free, horizon, tol, cap)


def test_a_slow_arc_takes_the_free_distance_of_its_curvature_not_the_cap():
    # 3.4 and 3.6 m/s at 0.1 rad/s (curvatures 0.029 and 0.028 1/m): the fast one is hit 9.3 m on
    d = _dist([3.4, 3.6], [0.1, 0.1], [np.inf, 9.3 / 3.6])
    assert d == pytest.approx([10.2, 9.3])          # the slow one: its own reach (3.4 x 3 s), not 50
    d = _dist([2.0, 3.6], [0.0, 0.0], [np.inf, 12.0 / 3.6])
    assert d == pytest.approx([12.0, 12.0])         # straight on: the hit beyond its reach
    # another curvature (0.1 against 0.028 1/m), a standing candidate, reversing: the cap as before
    d = _dist([1.0, 0.0, -1.0, 3.6], [0.1, 0.0, 0.0, 0.1], [np.inf, np.inf, np.inf, 2.0])
    assert d == pytest.approx([50.0, 50.0, 50.0, 7.2])
    # no hit arc at all: nothing changes
    assert _dist([3.4, 3.6], [0.1, 0.1], [np.inf, np.inf]) == pytest.approx([50.0, 50.0])
    assert Config().dwa.dist_curvature_tol == 0.0     # off by default (docs/results.md section 7)


@pytest.mark.sumo
def test_sumo_swings_out_round_two_vans_at_speed_and_reaches_the_goal(tmp_path):
    """Field 14 of benchmarks/traffic.py on seeds 93000 (one lane each way, curved, 700 veh/h): vans at
    40.8-46.8 m and 77.7-83.7 m along the ego's lane, a polite pass exists. With the curvature's free distance
    the car waits in its lane, goes about 28 s in, passes both vans at 5-10 m/s and is at its goal at 55 s
    (measured: 55.3 s; from beside the first van's rear to past the second van's front 7.9 s at 5.9 m/s mean;
    least gap to a moving car 1.18 m). With the default (tol 0) it goes about 34 s in and takes 9.9 s there at
    4.7 m/s mean (goal at 64.7 s)."""
    import sumolib
    import traffic as T
    from street_runs import drive_street

    from sumo_acodwa.metrics import interaction as ia
    from sumo_acodwa.scenario.street import generate_street

    cfg = generate_street(93014, tmp_path / "scn", 1, True, 700.0, 0.0, ("parked", "stopped", "van", "cones"))
    street = json.loads(next(cfg.parent.glob("*.street.json")).read_text())
    first, second = street["bottlenecks"]
    assert (first["kind"], first["from_m"], second["kind"], second["to_m"]) == ("van", 40.8, "van", 83.66)
    out = tmp_path / "run"
    res, steps = drive_street(cfg, out, 93014, 65.0, Config().with_overrides({"dwa.dist_curvature_tol": 0.01}))
    assert res.summary["end_reason"] == "goal" and not res.summary["collision"]
    net = sumolib.net.readNet(str(next(cfg.parent.glob("*.net.xml"))))
    ref = np.array([p[:2] for p in net.getLane(f"{street['ego_edge']}_0").getShape()])
    s = ia.along(ref, np.array([float(r["x_m"]) for r in steps]), np.array([float(r["y_m"]) for r in steps]))
    t = np.array([float(r["time_s"]) for r in steps])
    v = np.array([float(r["speed_mps"]) for r in steps])
    # it waited for a gap behind the first van, in its own lane
    assert any(r["wait"].startswith("gap:") and r["in_oncoming"] == "0" and float(r["speed_mps"]) < 0.1 for r in steps)
    # from beside the first van's rear to past the second van's front: at speed, not creeping
    beside = (s + 2.25 > first["from_m"]) & (s - 2.25 < second["to_m"])
    assert beside.any() and float(np.mean(v[beside])) > 5.3
    assert float(t[beside][-1] - t[beside][0]) < 9.0
    m = T.judge_run(cfg, out)
    assert m["standoffs"] == 0 and not m["contacts_moving"] and not m["contacts_static"]
    assert m["hard_brakers_by_ego"] == [] and m["min_gap_moving_m"] >= 0.8
