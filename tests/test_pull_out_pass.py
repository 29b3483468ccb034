"""The swing-out into a pass is driven as the pass (``traffic.pass_from_pull_out``), and in the pass the body keeps
out of an oncoming lane the gap decision left out (``traffic.depth_wall``, planning/oncoming.py
``GapKeeper._depth_wall``)."""

from __future__ import annotations

import math
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))


def body_depth(r: dict) -> float:
    """How far [m] over the centre line (y = 0) the body's leftmost corner lies (negative: short of it)."""
    y, yaw = float(r["y_m"]), float(r["yaw_rad"])
    return max(y + s * 2.25 * math.sin(yaw) + 0.9 * math.cos(yaw) for s in (-1.0, 1.0))


@pytest.mark.sumo
def test_sumo_swings_out_round_the_van_through_the_inner_oncoming_lane_only(tmp_path):
    """Field 77009 of benchmarks/traffic.py (two lanes each way, straight, 350 veh/h): parked cars in the right lane
    at 164-186 m and a van in the inner one at 175 m; the route swings out from the right lane across the inner
    one into the inner oncoming lane round the van, 1.1 m over the centre line at most (its body 1.9 m). The keeper
    lets the car go with `oncoming.0` and `oncoming_seed_1` coming in the outer oncoming lane, which the decision
    leaves out.

    Driven as a pass only from the stretch's entry, the swing-out's arcs over the centre line were barred by the
    escape from moving vehicles, and the car braked at its limit before the van (tests/test_back_out.py has that
    run). Driven as a pass from the pull-out without the depth wall, the window held its 0.45 rad swing past the
    route's turn back and took the body 4.9 m over the line into the outer lane, where `oncoming_seed_1` braked at
    its limit. Now the body stays within the inner oncoming lane (measured at most
    about 2 m over the line), no oncoming car brakes at its limit, and the car is at its goal in about 36 s."""
    import traffic as T
    from street_runs import drive_street

    from sumo_acodwa.scenario.street import generate_street

    cfg = generate_street(77009, tmp_path / "scn", 2, False, 350.0, 150.0, ("parked", "stopped", "van", "cones"))
    out = tmp_path / "run"
    res, steps = drive_street(cfg, out, 77009, 60.0)
    assert res.summary["end_reason"] == "goal"
    assert float(res.summary["sim_time_s"]) < 45.0
    deepest = max(body_depth(r) for r in steps)
    assert 1.0 < deepest < 3.2 - 0.5          # into the inner oncoming lane, short of the outer one by 0.5 m
    assert not [r for r in steps if r["recovery"] not in ("follow", "cruise", "")]   # no recovery manoeuvre
    m = T.judge_run(cfg, out)
    assert m["hard_brakers_oncoming"] == []
    assert m["standoffs"] == 0 and not m["contacts_moving"] and not m["contacts_static"]
