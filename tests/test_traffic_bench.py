"""benchmarks/traffic.py: the field grid, the polite pass on SUMO's run without the ego, the table."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "benchmarks"))
import traffic as T  # noqa: E402


def test_the_first_16_fields_cover_the_grid_once():
    specs = [T.field_spec(k, 100) for k in range(16)]
    assert len({(s["lanes"], s["curved"], s["flow_vph"]) for s in specs}) == 16
    assert {s["mix"] for s in specs} == {T.MIXES[0]} and T.field_spec(16, 100)["mix"] == T.MIXES[1]
    assert [s["seed"] for s in specs] == list(range(100, 116))
    assert {s["following_vph"] for s in specs if s["lanes"] == 1} == {0.0}


@pytest.mark.sumo
def test_polite_pass_on_the_free_flow_of_a_shipped_street(tmp_path):
    d = ROOT / "scenarios" / "street_one_lane_parked"
    street = json.loads((d / "street_one_lane_parked.street.json").read_text())
    assert T.field_polite_pass(d / "street_one_lane_parked.sumocfg", 42, street, tmp_path)
    info = json.loads((tmp_path / "polite_pass.json").read_text())["bottlenecks"]
    # the parked row 37.16-72.45 m at the kerb (0.65 m right of the lane's centre): 1.35 m of the ego's lane and
    # the oncoming lane free beside it, 4.55 m; from a stand with the front at 31.16 m until it is at 81.95 m,
    # 2 s to 5 m/s at the ego's 2.5 m/s^2 and 45.79 m at 5 m/s
    assert [(b["from_m"], b["to_m"], b["free_m"], b["narrow"], b["need_s"]) for b in info] == \
        [(37.16, 72.45, 4.55, False, 11.16)]
    assert info[0]["longest_window_s"] == pytest.approx(27.92) and info[0]["pass_at_s"] == pytest.approx(5.29)
    from sumo_acodwa.metrics.interaction import read_fcd
    f = read_fcd(tmp_path / "fcd.xml.gz")
    vids = {str(v) for v in f.vid}
    assert "ego" not in vids and len({v for v in vids if v.startswith("oncoming")}) == 23   # 300 veh/h, 300 s
    assert f.t.max() == pytest.approx(299.9)


def test_table_counts_reached_where_a_polite_pass_exists():
    base = {"lanes": 1, "flow_vph": 350.0, "planner": "aco-dwa", "code": "head", "status": "ran", "seed": 7, "mix": "parked"}
    rows = [{**base, "field": 0, "polite_pass": 1, "end_reason": "goal", "contacts_moving": "", "standoffs": 0,
             "wrong_way_m": 20.0, "wrong_way_excess_m": 3.0, "in_oncoming_s": 4.0},
            {**base, "field": 1, "polite_pass": 1, "end_reason": "stuck", "contacts_moving": "", "standoffs": 2,
             "max_standoff_s": 11.5, "wrong_way_m": 5.0, "in_oncoming_s": 40.0, "hard_brakers": "a;b",
             "hard_brakers_oncoming": "a"},
            {**base, "field": 2, "polite_pass": 0, "end_reason": "stuck", "contacts_moving": "x", "wrong_way_m": 1.0,
             "in_oncoming_s": 2.0}]
    line = T.table(rows).splitlines()[2]
    assert line == ("| 1 | 350.0 | aco-dwa | head | 3 | 1/3 | 1/2 | 0 / 1 / 0 | 1 / 0 | 2 (1) | 11.5 | 2 (1) | "
                    "5 / 20 | 3 / 3 | 4 / 40 | 0 | goal 1, stuck 2 |")
    assert len(T.failures(rows).splitlines()) == 2


@pytest.mark.sumo
def test_free_widths_beside_parked_stopped_and_cones(tmp_path):
    """The free width beside each bottleneck of a generated one-lane street (seed 88012): from the obstacle's
    edge nearest the centre line to the far edge of the 3.2 m oncoming lane. The parked row at the kerb (0.65 m
    right of its lane's centre, 1.8 m wide) leaves 3.2 + 1.6 + 0.65 - 0.9 = 4.55 m; the stopped car 0.16 m left
    of its lane's centre 3.2 + 1.6 - 0.16 - 0.9 = 3.74 m; the cones (0.3 m radius) reaching y = -0.78
    (0.82 m left of the lane's centre) 3.2 + 0.78 - 0.3 = 3.68 m. A car centred there keeps (3.68 - 1.8) / 2 =
    0.94 m either side: the polite pass is driven at 2 m/s beside it (the second closure, to y = -1.47, leaves 4.37 m)."""
    import sumolib

    from sumo_acodwa.scenario.street import generate_street
    cfg = generate_street(88012, tmp_path, 1, False, 700.0, 0.0, ("parked", "stopped", "van", "cones"))
    street = json.loads(next(cfg.parent.glob("*.street.json")).read_text())
    assert [b["kind"] for b in street["bottlenecks"]] == ["parked", "stopped", "cones", "cones"]
    w = T.free_widths(cfg.parent, street, sumolib.net.readNet(str(next(cfg.parent.glob("*.net.xml")))))
    assert [round(w[k], 2) for k in range(4)] == [4.55, 3.74, 3.68, 4.37]
