"""The swing-out timed from the run-up (planning/oncoming.py, ``pass_speeds``): a car waiting farther back than
the usual wait, as on the curved streets, is not timed at ``traffic.pass_narrow_mps`` all the way to the
blockage's first obstacle, so it takes gaps it can pass in."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))


@pytest.mark.sumo
def test_sumo_takes_a_gap_on_a_curved_street_from_a_wait_far_behind_the_van(tmp_path):
    """Field 10 of benchmarks/traffic.py on seeds 83000 (one lane each way, curved, 350 veh/h): a van
    (40.1-46.1 m along the ego's lane) and a stopped car 23 m on (69.7-74.2 m), passed as one. The ego waits
    about 11 m behind the van, and the keeper timed the 16 m swing-out from there at 2 m/s: it let every gap
    go until 196 s (main's code, `098cd6c`). Timed from the run-up it goes at about 60 s and is past both,
    back in its own lane, by 72 s, with no contact, no standoff, no oncoming car braking for it and at least
    0.8 m to every moving car (measured: rear past the stopped car at 64.8 s, back in its lane 16 m on at 69.8 s, least gap 1.0 m)."""
    import sumolib
    import traffic as T
    from street_runs import drive_street

    from sumo_acodwa.metrics import interaction as ia
    from sumo_acodwa.scenario.street import generate_street

    cfg = generate_street(83010, tmp_path / "scn", 1, True, 350.0, 0.0, ("parked", "stopped", "van", "cones"))
    street = json.loads(next(cfg.parent.glob("*.street.json")).read_text())
    van, stopped = street["bottlenecks"]
    assert street["curved"] and (van["kind"], van["from_m"]) == ("van", 40.1)
    assert (stopped["kind"], stopped["to_m"]) == ("stopped", 74.18)
    out = tmp_path / "run"
    res, steps = drive_street(cfg, out, 83010, 72.0)
    assert not res.summary["collision"]
    net = sumolib.net.readNet(str(next(cfg.parent.glob("*.net.xml"))))
    ref = np.array([p[:2] for p in net.getLane(f"{street['ego_edge']}_0").getShape()])
    rear = ia.along(ref, np.array([float(r["x_m"]) for r in steps]), np.array([float(r["y_m"]) for r in steps])) - 2.25
    # past the stopped car, back in its own lane, by the end; it waited behind the van first
    assert rear[-1] > stopped["to_m"] + 10.0 and steps[-1]["in_oncoming"] == "0"
    assert any(r["wait"].startswith("gap:") and float(r["speed_mps"]) < 0.1 for r in steps)
    m = T.judge_run(cfg, out)
    assert m["standoffs"] == 0 and not m["contacts_moving"] and not m["contacts_static"]
    assert m["hard_brakers_by_ego"] == [] and m["min_gap_moving_m"] >= 0.8
