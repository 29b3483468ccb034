"""The gap keeper's time for a pass past a parked row at the kerb (planning/oncoming.py, ``decide``,
``pass_speeds``, ``_parts``), against the pass the local planner drives from the same wait, in SUMO."""

from __future__ import annotations

import json
import re
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))

RELEASE_S = 20.0


@pytest.mark.sumo
def test_sumo_pass_timed_from_the_wait_as_driven_past_a_parked_row_on_a_curve(tmp_path, monkeypatch):
    """Field 30 of benchmarks/traffic.py on seeds 75000 (one lane each way, curved, five parked cars at the kerb,
    46.1-75.5 m along the ego's lane), its oncoming traffic taken out and the keeper's answer made "wait" until
    20 s: the ego stands at the keeper's wait line, then drives the pass the keeper timed. The keeper's time
    from the wait (``t_clear``) must be no shorter than the pass driven (the front from the wait to the rear 5
    m past the row: 7.4 s measured) and no longer than 11 s (the judge's kinematic pass from a stand,
    metrics/interaction.py ``polite_pass``, takes 10.0 s from 6 m nearer). Main's code (`212abcc`) timed 13.1 s: 6
    m/s beside the row, 2 m/s^2, and 2 m/s at one 0.5 m sample where the free width read 3.1 m against 4.4-4.5 m
    either side, so at 700 veh/h (judge's windows 0.9-2.8 s wide) it let every gap go."""
    import sumolib
    from street_runs import drive_street

    from sumo_acodwa.metrics import interaction as ia
    from sumo_acodwa.planning import oncoming as oc
    from sumo_acodwa.scenario.street import generate_street

    cfg = generate_street(75030, tmp_path / "scn", 1, True, 700.0, 0.0, ("parked",))
    street = json.loads(next(cfg.parent.glob("*.street.json")).read_text())
    row = street["bottlenecks"][0]
    assert street["curved"] and (row["kind"], row["from_m"], row["to_m"]) == ("parked", 46.09, 75.51)
    rou = next(cfg.parent.glob("*.rou.xml"))
    text = re.sub(r'\s*<vehicle id="oncoming_seed_\d+"[^>]*/>', "", rou.read_text(encoding="utf-8"))
    rou.write_text(re.sub(r'\s*<flow id="oncoming"[^>]*/>', "", text), encoding="utf-8")

    clock = {"t": 0.0}
    waits: list[tuple[float, float]] = []     # (time, t_clear) of the held decisions
    step, decide = oc.GapKeeper.step, oc.decide

    def timed_step(self, snap, *a, **k):
        clock["t"] = snap.time_s
        return step(self, snap, *a, **k)

    def held_decide(st, *a, **k):
        d = decide(st, *a, **k)
        if clock["t"] < RELEASE_S:
            waits.append((clock["t"], d.t_clear))
            return oc.GapDecision(st, True, d.t_clear, "test", 0.0)
        return d

    monkeypatch.setattr(oc.GapKeeper, "step", timed_step)
    monkeypatch.setattr(oc, "decide", held_decide)
    out = tmp_path / "run"
    res, steps = drive_street(cfg, out, 75030, RELEASE_S + 12.0)
    assert not res.summary["collision"]
    net = sumolib.net.readNet(str(next(cfg.parent.glob("*.net.xml"))))
    ref = np.array([p[:2] for p in net.getLane(f"{street['ego_edge']}_0").getShape()])
    t = np.array([float(r["time_s"]) for r in steps])
    s = ia.along(ref, np.array([float(r["x_m"]) for r in steps]), np.array([float(r["y_m"]) for r in steps]))
    v = np.array([float(r["speed_mps"]) for r in steps])
    # it stood at the wait, wholly in its own lane, 6-13 m behind the row, when it was let go
    at = int(np.searchsorted(t, RELEASE_S))
    assert v[at - 1] < 0.1 and steps[at - 1]["in_oncoming"] == "0"
    assert 6.0 <= row["from_m"] - (s[at - 1] + 2.25) <= 13.0
    t_clear = [c for tt, c in waits if tt >= RELEASE_S - 1.0]
    assert t_clear
    done = np.flatnonzero(s - 2.25 >= row["to_m"] + 5.0)
    assert len(done), "not past the row 12 s after it was let go"
    driven = float(t[done[0]] - t[at - 1])
    assert driven <= min(t_clear) and max(t_clear) <= 11.0, (driven, min(t_clear), max(t_clear))
