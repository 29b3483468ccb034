"""An oncoming car beyond the goal: the gap keeper measures it along the road that goes on past the route's
end (planning/oncoming.py ``beyond_end``; real SUMO)."""

from __future__ import annotations

import json

import pytest


@pytest.mark.sumo
def test_sumo_waits_for_a_car_coming_down_the_street_beyond_the_goal(tmp_path):
    """Field 89028 of benchmarks/traffic.py (one lane each way, 700 veh/h oncoming down the street's
    approach; three parked rows, the last ending 50 m before the goal, which lies 6.5 m before the street's
    end). Past the first rows the next pass is held for the cars coming down the street beyond the goal,
    and the ego waits for them before the next row with its whole body in its own lane (past the first row at
    40.8 s and the second at 54 s, it waits before the third from 56 s). Measured from the
    route's last point alone those cars lay off the street until they were 7 m from the goal: the ego went
    into the second row at 51.6 s in front of one, which stopped 0.46 m from it for 52 s (a standoff), and
    the run ended stuck."""
    import sys
    from pathlib import Path
    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))
    import traffic as T
    from street_runs import drive_street

    from sumo_acodwa.scenario.street import generate_street

    cfg = generate_street(89028, tmp_path / "scn", 1, False, 700.0, 0.0, ("parked",))
    street = json.loads(next(cfg.parent.glob("*.street.json")).read_text())
    rows = [(b["from_m"], b["to_m"]) for b in street["bottlenecks"]]
    assert len(rows) == 3
    out = tmp_path / "run"
    res, steps = drive_street(cfg, out, 89028, 70.0)
    assert not res.summary["collision"]
    # past the first row by 52 s, then held before a later row, between two rows, wholly in its own lane, to the
    # end (70 s)
    late = [r for r in steps if float(r["time_s"]) >= 60.0]
    assert late and all(r["wait"].startswith("gap:oncoming") for r in late)
    assert all(any(a[1] < float(r["x_m"]) < b[0] for a, b in zip(rows, rows[1:])) and r["in_oncoming"] == "0"
               for r in late)
    m = T.judge_run(cfg, out)
    assert m["standoffs"] == 0 and not m["contacts_moving"] and not m["contacts_static"]
    assert m["hard_brakers_by_ego"] == []
