"""An aborted pass on a bend backs the car all the way into its own lane (field 38 of benchmarks/traffic.py on
seeds 67000: one lane each way, curved, 150 veh/h, a van and a stopped car).

With the keeper's margins cut to `gap_margin_s` 0.5 s and `exit_buffer_m` 2.5 m and `row_by_row` on, the car
swings out past the stopped car at 81 s and aborts the pass for oncoming.5 at 84.7 s. Its return backs it along
the bend at an angle to the centre line. The count of its body's points on the oncoming lane went 3, 4, 3, 3, 4
over the next second's poses, so the recovery's rule against backing deeper into an oncoming lane cut the return
at its first pose every step from 89.7 s: the car stood in the oncoming lane to the run's end (210 s, one
standoff, two oncoming cars braking at their limit). The rule now reads how far the body reaches beyond the
divide (planning/recovery.py ``lane_safe``, ``body_depth``)."""

from __future__ import annotations

import pytest


@pytest.mark.sumo
def test_sumo_an_abort_on_a_bend_backs_the_car_wholly_into_its_own_lane(tmp_path):
    from street_runs import drive_street

    from sumo_acodwa.config import Config
    from sumo_acodwa.scenario.street import generate_street

    cfg = generate_street(67038, tmp_path / "scn", 1, True, 150.0, 0.0, ("van", "stopped"))
    config = Config().with_overrides({"traffic.row_by_row": True, "traffic.gap_margin_s": 0.5,
                                      "traffic.exit_buffer_m": 2.5})
    res, steps = drive_street(cfg, tmp_path / "run", 67038, 100.0, config)
    assert not res.summary["collision"]
    aborts = [r for r in steps if r["wait"] == "gap_abort:oncoming.5"]
    assert aborts and 84.0 <= float(aborts[0]["time_s"]) <= 86.0      # the pass aborted for oncoming.5
    late = [r for r in steps if 95.5 <= float(r["time_s"]) <= 100.0]
    assert late and all(r["in_oncoming"] == "0" for r in late)          # measured: back in its lane by 95.2 s
    # it backed out from where it stopped (81.4 m) to behind its wait (73.5 m), not 3.7 m and no farther
    assert min(float(r["x_m"]) for r in late) < 75.0
