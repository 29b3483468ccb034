"""A car that an emergency stop left with its nose over the centre line backs out of the oncoming lane and waits
there for the gap before the recovery's leg into that lane (planning/recovery.py ``RecoveryBehaviour._back_out``,
``entry_blocker``)."""

from __future__ import annotations

import math
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))


@pytest.mark.sumo
def test_sumo_backs_out_of_the_oncoming_lane_and_waits_there_for_the_gap(tmp_path):
    """Field 77009 of benchmarks/traffic.py (two lanes each way, straight, 350 veh/h; five vans across both own
    lanes at 164-186 m), its swing-out driven as a pass from the stretch's entry only and without the wall beyond
    the pass's depth (``traffic.pass_from_pull_out`` and ``traffic.depth_wall`` off; tests/test_pull_out_pass.py has
    the defaults, with which the car does not stop there): the diagonal change to the inner oncoming lane round the
    first van ends in an emergency stop at 22.5 s, the car standing at (169.7, -0.83) turned 0.33 rad, its front-left corner 0.75 m over the
    centre line (y = 0). The recovery's way out at 28 s is a leg forward into the inner oncoming lane at 1 m/s.
    Driven at once (as it was), it met oncoming.1, 68 m off at 13.6 m/s, which braked at its limit. Now the car
    backs straight out (2.3 m) until its body is in its own lanes and waits there (``gap:``) for a gap the whole
    leg fits, then drives it; no oncoming car brakes at its limit for it."""
    import traffic as T
    from street_runs import drive_street

    from sumo_acodwa.config import Config
    from sumo_acodwa.scenario.street import generate_street

    cfg = generate_street(77009, tmp_path / "scn", 2, False, 350.0, 150.0, ("parked", "stopped", "van", "cones"))
    out = tmp_path / "run"
    # the swing-out driven as a pass from the pull-out (traffic.pass_from_pull_out) no longer ends in that
    # emergency stop; driven as a pass from the entry only, it does, and the recovery faces the scene above. (With
    # the depth wall on as well, the wall keeps the recovery's way out of the outer oncoming lane while cars come
    # there, and the car stands 40 s at the stop before it backs out)
    res, steps = drive_street(cfg, out, 77009, 90.0, Config().with_overrides({"traffic.pass_from_pull_out": False, "traffic.depth_wall": False}))
    assert not res.summary["collision"]

    def corner(r: dict) -> float:
        """The front-left corner's y: over the centre line where positive."""
        y, yaw = float(r["y_m"]), float(r["yaw_rad"])
        return y + 2.25 * math.sin(yaw) + 0.9 * math.cos(yaw)

    backs = [k for k, r in enumerate(steps) if r["recovery"] == "backup"]
    assert backs, "the recovery backs up"
    start = steps[backs[0] - 1]
    assert corner(start) > 0.5                       # it stood with its nose over the line (measured 0.75 m)
    waits = [r for r in steps[backs[0]:] if r["wait"].startswith("gap:")]
    # it waits (measured 46 s) with its body in its own lanes, standing
    assert len(waits) > 100
    assert all(corner(r) < 0.0 and float(r["speed_mps"]) == 0.0 for r in waits)
    m = T.judge_run(cfg, out)
    assert m["hard_brakers_oncoming"] == []
    assert m["standoffs"] == 0 and not m["contacts_moving"] and not m["contacts_static"]
