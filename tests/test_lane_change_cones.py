"""A lane change round cones in the ego's lane with traffic coming the other way (field 5 of
benchmarks/traffic.py on seeds 79000: two lanes each way, straight, 150 veh/h each way): the ego changes
to its other lane and passes the cones' taper without entering the oncoming lanes.

Held for the van pass farther on, the car aimed at that wait point 40 m ahead, cut the route's lane
change, met the taper at 9 m/s and swerved towards the centre line; braking along the window's arcs,
all turning left, it crossed both oncoming lanes and the oncoming car hit it at 6.0 s (`cd1e081`). It
now aims along its route (planning/oncoming.py, GapKeeper.step), and an emergency stop may steer back
(planning/safety.py)."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))


@pytest.mark.sumo
def test_sumo_changes_lane_for_cones_without_entering_the_oncoming_lanes(tmp_path):
    import traffic as T
    from street_runs import drive_street

    from sumo_acodwa.scenario.street import generate_street

    cfg = generate_street(79005, tmp_path / "scn", 2, False, 150.0, 150.0, ("parked", "stopped", "van", "cones"))
    street = json.loads(next(cfg.parent.glob("*.street.json")).read_text())
    cones = street["bottlenecks"][0]
    assert (cones["kind"], cones["from_m"], cones["to_m"]) == ("cones", 37.27, 51.85)
    out = tmp_path / "run"
    res, steps = drive_street(cfg, out, 79005, 12.0)
    assert not res.summary["collision"]
    # past the cones by 9 s (x is the distance along the straight street), in its own lanes all the way
    past = [r for r in steps if float(r["time_s"]) <= 9.0]
    assert float(past[-1]["x_m"]) - 2.25 > cones["to_m"]
    assert all(r["in_oncoming"] == "0" for r in past)
    assert {r["lane"] for r in past} <= {"fwd_0", "fwd_1"}
    m = T.judge_run(cfg, out)
    assert not m["contacts_moving"] and not m["contacts_static"] and m["hard_brakers_by_ego"] == []
    assert m["min_gap_moving_m"] >= 0.8          # measured 0.81 m


@pytest.mark.sumo
def test_sumo_held_row_by_row_changes_lane_for_cones_at_speed(tmp_path):
    """The same street with ``traffic.row_by_row``: the car is held for the vans' row from 2.3 s while it changes
    lanes round the cones at 7-8 m/s, aimed at its own lane. Aimed 6 m ahead of its front, the local planner braked
    for the near aim and the car stopped beside the cones' taper between its two lanes (x 38 m, y -3.3 m) and
    backed up; aimed as far as it drives in 1.5 s (planning/oncoming.py ``_held_target``) it drives on past them."""
    from street_runs import drive_street

    from sumo_acodwa.config import Config
    from sumo_acodwa.scenario.street import generate_street

    cfg = generate_street(79005, tmp_path / "scn", 2, False, 150.0, 150.0, ("parked", "stopped", "van", "cones"))
    res, steps = drive_street(cfg, tmp_path / "run", 79005, 9.0, Config().with_overrides({"traffic.row_by_row": True}))
    assert not res.summary["collision"]
    assert any(r["wait"] == "gap:oncoming_seed_0" for r in steps if float(r["time_s"]) < 4.0)   # held meanwhile
    past = [r for r in steps if float(r["x_m"]) - 2.25 <= 51.85]                  # until its front is past the cones
    assert float(steps[-1]["x_m"]) - 2.25 > 51.85 and float(past[-1]["time_s"]) <= 7.5   # measured 6.8 s
    assert all(r["in_oncoming"] == "0" and r["lane"] in ("fwd_0", "fwd_1") for r in past)
    assert min(float(r["speed_mps"]) for r in past[20:]) > 4.0                    # measured 6.4 m/s: no stop beside the taper
