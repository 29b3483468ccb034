"""After an aborted pass the car waits in its own lane for the car it aborted for (planning/oncoming.py,
``decide``'s ``hold_for``).

Field 12 of benchmarks/traffic.py on seeds 77000 (one lane each way, straight, 700 veh/h): the ego pulls
out past a van at 60 s, aborts for oncoming.3 at 65 s and backs into its lane by 72 s. oncoming.3, braked
by the ego's body in its lane, drives on at 3-5 m/s 88 m off: timed at that speed the gap looked open, the
car pulled out again, was held a second later with its front corner 0.37 m over the centre line, and stood
so 110 s while the oncoming cars passed 0.33 m off it (`6cc91e2`). The pass is timed here as it was then
(``traffic.pass_speed_mps`` 6 m/s, ``pass_accel_mps2`` 2 m/s^2), so that the car takes that gap and aborts; timed
at the defaults it goes at 58 s, is past the van by 69 s and waits for oncoming.3 before the stopped car."""

from __future__ import annotations

import math
import sys
from dataclasses import replace
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))


@pytest.mark.sumo
def test_sumo_after_an_abort_waits_in_its_own_lane_until_that_car_has_gone_by(tmp_path):
    from street_runs import drive_street

    from sumo_acodwa.config import Config
    from sumo_acodwa.scenario.street import generate_street

    cfg = generate_street(77012, tmp_path / "scn", 1, False, 700.0, 0.0, ("parked", "stopped", "van", "cones"))
    base = Config()
    res, steps = drive_street(cfg, tmp_path / "run", 77012, 90.0,
                              replace(base, traffic=replace(base.traffic, pass_speed_mps=6.0, pass_accel_mps2=2.0)))
    assert not res.summary["collision"]
    abort = [k for k, r in enumerate(steps) if r["wait"] == "gap_abort:oncoming.3"]
    assert abort, "the pass is aborted for oncoming.3"
    after = steps[abort[-1] + 1:]
    # from the end of the return it waits for oncoming.3 without moving on, and stands with its body wholly
    # in its own lane (the left front corner short of the centre line, y = 0) until it has gone
    until = next(k for k, r in enumerate(after) if r["wait"] not in ("", "gap:oncoming.3"))
    held = after[:until]
    assert len(held) > 50 and sum(r["wait"] == "gap:oncoming.3" for r in held) >= len(held) - 5   # the return ends
    for r in held:
        y, yaw = float(r["y_m"]), float(r["yaw_rad"])
        corner = y + 2.25 * math.sin(yaw) + 0.9 * math.cos(yaw)
        assert corner < 0.0, (r["time_s"], corner)           # measured -0.07 m at most
        assert float(r["speed_mps"]) < 0.8
