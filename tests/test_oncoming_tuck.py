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


@pytest.mark.sumo
def test_sumo_pulls_in_at_speed_between_a_van_and_a_stopped_car_22_m_on(tmp_path):
    """Field 36 of benchmarks/traffic.py on seeds 78000 (one lane each way, 150 veh/h): a van at 36.7-42.7 m, a
    stopped car at 65.0-69.5 m. Out of the van's pass the stopped car's pass is held for an oncoming car. The
    route between the two never comes back to its lane's centre, so the usual wait line stood where the car was:
    it crawled on at 1 m/s, turned 0.25 rad with a rear corner over the centre line, and the oncoming car braked
    at its limit (4.5 m/s^2). Now it pulls in at up to 5 m/s towards a line 4 m before the stopped car (as a car
    straightening back from a pass does) and waits there, straight, wholly in its own lane; nobody brakes at
    their limit (measured: in its lane by 14 s, standing at x = 55.8 m from 16 s)."""
    sys.path.insert(0, str(ROOT / "benchmarks"))
    import traffic as T
    from street_runs import drive_street

    from sumo_acodwa.scenario.street import generate_street

    cfg = generate_street(78036, tmp_path / "scn", 1, False, 150.0, 0.0, ("van", "stopped"))
    street = json.loads(next(cfg.parent.glob("*.street.json")).read_text())
    (k0, _, a1), (k1, b0, _) = [(b["kind"], b["from_m"], b["to_m"]) for b in street["bottlenecks"][:2]]
    assert (k0, k1) == ("van", "stopped") and b0 - a1 < 23.0
    out = tmp_path / "run"
    res, steps = drive_street(cfg, out, 78036, end_s=20.0)
    assert not res.summary["collision"]
    stood = [r for r in steps if r["wait"].startswith("gap:") and a1 < float(r["x_m"]) < b0
             and float(r["speed_mps"]) < 0.1]
    assert 0.1 * len(stood) >= 1.0                             # it waited between the two
    assert all(r["in_oncoming"] == "0" for r in stood)         # wholly in its own lane
    assert all(abs(float(r["yaw_rad"])) < 0.1 for r in stood)  # straight
    back = [r for r in steps if a1 < float(r["x_m"]) < b0 and r["in_oncoming"] == "1"]
    assert back and max(float(r["speed_mps"]) for r in back) > 3.0   # pulled in at speed, not crawling
    m = T.judge_run(cfg, out)
    assert m["standoffs"] == 0 and not m["contacts_moving"] and not m["contacts_static"]
    assert m["hard_brakers_by_ego"] == []
