"""With ``traffic.gone_by`` the gap behind an oncoming car is taken from its start: the car has gone by the ego's
front before the body nears its lane, and a wall along the divide keeps the body off it until it has
(planning/oncoming.py, ``decide(gone_by=True)``, ``GapKeeper._gone_wall``; off by default)."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import pytest

from sumo_acodwa.config import Config

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))


@pytest.mark.sumo
def test_sumo_takes_the_gap_behind_a_car_that_goes_by_before_the_pass_with_gone_by(tmp_path):
    """Field 88012 of benchmarks/traffic.py (one lane each way, 700 veh/h): past the parked row the ego waits
    behind a stopped car (97.2-101.7 m along the street) from about 24 s. A 14 s gap follows oncoming.5 at
    about 67 s; the ego passes the stopped car in about 10 s from its wait. Held until the car before the gap
    had passed its rear (the default), it starts too late for the gap and waits to 177 s; with
    ``traffic.gone_by`` it goes at 66.7 s while oncoming.5 is still ahead, rolls on in its lane beside it (the
    wall), swings out once it has passed and is past the stopped car by 90 s, with no contact, standoff or
    oncoming car braking for it, and every moving car at least 0.9 m from it (the bar of issue 27's check: without
    the wall the ego turned out beside the car going by, 0.46 m from it on field 84028)."""
    import traffic as T
    from street_runs import drive_street

    from sumo_acodwa.scenario.street import generate_street

    cfg = generate_street(88012, tmp_path / "scn", 1, False, 700.0, 0.0, ("parked", "stopped", "van", "cones"))
    street = json.loads(next(cfg.parent.glob("*.street.json")).read_text())
    stopped = street["bottlenecks"][1]
    assert stopped["kind"] == "stopped" and (stopped["from_m"], stopped["to_m"]) == (97.2, 101.7)
    out = tmp_path / "run"
    res, steps = drive_street(cfg, out, 88012, 90.0, Config().with_overrides({"traffic.gone_by": True}))
    assert not res.summary["collision"]
    # the street is straight along x from 0: the ego's rear past the stopped car, back in its lane, by the end
    last = steps[-1]
    assert float(last["x_m"]) - 2.25 > stopped["to_m"] and last["in_oncoming"] == "0"
    m = T.judge_run(cfg, out)
    assert m["standoffs"] == 0 and not m["contacts_moving"] and not m["contacts_static"]
    assert m["hard_brakers_by_ego"] == []
    assert m["min_gap_moving_m"] >= 0.9
