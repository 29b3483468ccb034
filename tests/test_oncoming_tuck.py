"""Back from one pass with the next one held: the ego tucks in behind the next blockage, wholly in its own
lane, and goes when the gap comes (planning/oncoming.py ``GapKeeper``; real SUMO)."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.mark.sumo
def test_sumo_tucks_in_between_a_van_and_a_stopped_car_while_an_oncoming_car_passes(tmp_path):
    """The street of field 94004 of benchmarks/traffic.py (one lane each way) with 350 veh/h oncoming (at the
    field's 150 veh/h the traffic down the street's approach leaves the gap there): a van, a stopped car
    40 m on, a van 29 m after that. Coming out of the first van's pass the next pass is held for an oncoming
    car. Held at the usual wait line while still turned back, the car stood there with a rear corner 0.5 m
    over the centre line, the oncoming car stopped for it (SUMO's drivers brake for the ego's body,
    sim/footprint.py), and the keeper waited for that car until ``gap_wait_max_s`` (220 s); swerving back over
    the line on the way, it made an oncoming car brake at its limit. It reaches its goal (measured: at 97.8 s),
    waits before the stopped car with its whole body in its own lane (46.8 s), no standoff, no oncoming car
    braking at its limit, no contact."""
    sys.path.insert(0, str(ROOT / "benchmarks"))
    import traffic as T
    from street_runs import drive_street

    from sumo_acodwa.scenario.street import generate_street

    cfg = generate_street(94004, tmp_path / "scn", 1, False, 350.0, 0.0, ("parked", "stopped", "van", "cones"))
    street = json.loads(next(cfg.parent.glob("*.street.json")).read_text())
    kinds = [(b["kind"], b["from_m"], b["to_m"]) for b in street["bottlenecks"]]
    assert [k for k, _, _ in kinds] == ["van", "stopped", "van"]
    out = tmp_path / "run"
    res, steps = drive_street(cfg, out, 94004)
    assert res.summary["end_reason"] == "goal" and not res.summary["collision"]
    assert res.summary["standoffs"] == 0
    # the street's x is its lane's arc length; the waits after the first van, before the stopped car
    held = [r for r in steps if r["wait"].startswith("gap:") and kinds[0][2] < float(r["x_m"]) < kinds[1][1]
            and float(r["speed_mps"]) < 0.5]
    assert 0.1 * len(held) >= 2.0                              # it waited there, more than a moment
    assert all(r["in_oncoming"] == "0" for r in held)          # wholly in its own lane
    assert all(abs(float(r["yaw_rad"])) < 0.1 for r in held)   # straight, not turned back over the line
    m = T.judge_run(cfg, out)
    assert m["standoffs"] == 0 and not m["contacts_moving"] and not m["contacts_static"]
    assert m["hard_brakers_by_ego"] == []
