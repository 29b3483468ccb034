"""Traffic rules for the ego (sim/rules.py) against real SUMO: speed limits, red lights, right of way.

The networks and scenarios are in tests/data/rules (README there). Closed-loop tests run the whole
co-simulation with the A* route (the ACO colony is slow); the others drive :class:`Rules` directly
with libsumo.
"""

from __future__ import annotations

import csv
import math
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from sumo_acodwa.config import Config
from sumo_acodwa.sim.cosim import RunOptions, run_scenario
from sumo_acodwa.sim.rules import Rules, travel_time_s
from sumo_acodwa.sim.scene import read_net

pytestmark = pytest.mark.sumo

DATA = Path(__file__).resolve().parent / "data" / "rules"
FAST = Config().with_overrides({"planner.global_planner": "astar"})
EGO_HALF_LENGTH_M = 2.25
W2C_STOP_X_M = -11.0        # end of the W2C lanes (tls)
GREEN_AT_S = 15.0           # tls.add.xml: 12 s north-south green + 3 s yellow
SLOW_START_X_M = 150.0      # speed: "slow" (8.33 m/s) begins here
SLOW_LIMIT_MPS = 8.33


def rows(path: Path) -> list[dict]:
    with open(path, newline="") as fh:
        return [{k: (float(v) if k in ("time_s", "x_m", "y_m", "yaw_rad", "speed_mps") else v) for k, v in r.items()}
                for r in csv.DictReader(fh)]


def front_x(r: dict) -> float:
    return r["x_m"] + EGO_HALF_LENGTH_M * math.cos(r["yaw_rad"])


def run(name: str, tmp_path: Path, cfg: Config = FAST, fcd: bool = False):
    out = tmp_path / name
    args = ["--fcd-output", str(tmp_path / f"{name}.fcd.xml")] if fcd else []
    res = run_scenario(RunOptions(DATA / f"{name}.sumocfg", out, plot=False, sumo_args=args), cfg)
    return res, rows(out / "steps.csv")


# -- closed loop ---------------------------------------------------------------------------------
def test_red_light_is_held_then_passed_at_green(tmp_path):
    res, steps = run("tls", tmp_path)
    s = res.summary
    assert s["end_reason"] == "goal" and not s["collision"]
    assert s["red_light_violations"] == 0
    red = [r for r in steps if r["time_s"] < GREEN_AT_S]
    assert max(front_x(r) for r in red) < W2C_STOP_X_M           # never past the line at red
    waiting = [r for r in red if r["time_s"] >= GREEN_AT_S - 2.0]  # the last 2 s of red
    assert all(front_x(r) > W2C_STOP_X_M - 3.0 for r in waiting)  # within 3 m of the line ...
    assert all(r["speed_mps"] < 0.5 for r in waiting)             # ... and standing
    crossed = next(r["time_s"] for r in steps if front_x(r) >= W2C_STOP_X_M)
    assert GREEN_AT_S <= crossed <= GREEN_AT_S + 3.0              # and it goes at green


def test_without_rules_the_ego_runs_the_red_light(tmp_path):
    res, steps = run("tls", tmp_path, FAST.with_overrides({"rules.enabled": False}))
    assert res.summary["end_reason"] == "goal"
    crossed = next(r["time_s"] for r in steps if front_x(r) >= W2C_STOP_X_M)
    assert crossed < GREEN_AT_S - 3.0                             # during red, not yellow
    assert res.summary["red_light_violations"] == 1               # and the measurement sees it


def _fcd_tracks(path: Path) -> dict[str, list[tuple[float, object]]]:
    from shapely import affinity
    from shapely.geometry import box
    tracks: dict[str, list] = {}
    for ts in ET.parse(path).getroot().iter("timestep"):
        t = float(ts.get("time"))
        for v in ts.iter("vehicle"):
            x, y = float(v.get("x")), float(v.get("y"))
            a = math.radians(90.0 - float(v.get("angle")))
            cx, cy = x - EGO_HALF_LENGTH_M * math.cos(a), y - EGO_HALF_LENGTH_M * math.sin(a)  # both cars 4.5 x 1.8
            rect = affinity.rotate(box(cx - 2.25, cy - 0.9, cx + 2.25, cy + 0.9), a, origin=(cx, cy), use_radians=True)
            tracks.setdefault(v.get("id"), []).append((t, rect))
    return tracks


def test_ego_yields_to_the_car_with_priority(tmp_path):
    from shapely.geometry import Polygon
    res, _ = run("priority", tmp_path, fcd=True)
    s = res.summary
    assert s["end_reason"] == "goal" and not s["collision"] and s["sumo_collisions"] == 0
    junction = Polygon(read_net(DATA / "priority.net.xml").getNode("C").getShape())
    tr = _fcd_tracks(tmp_path / "priority.fcd.xml")
    inside = {k: [t for t, r in tr[k] if r.intersects(junction)] for k in ("ego", "foe")}
    # the foe would have met the ego: it is in the junction about when the ego gets there without rules
    assert 4.0 < inside["foe"][0] < 7.0
    assert inside["ego"][0] > inside["foe"][-1]                  # the ego enters after the foe has left
    foe_at = dict(tr["foe"])
    gap = min(r.distance(foe_at[t]) for t, r in tr["ego"] if t in foe_at)
    assert gap > 3.0


def test_speed_limit_is_kept_and_the_ego_slows_before_the_slower_street(tmp_path):
    res, steps = run("speed", tmp_path)
    assert res.summary["end_reason"] == "goal"
    fast = [r["speed_mps"] for r in steps if front_x(r) < SLOW_START_X_M - 40.0]
    slow = [r["speed_mps"] for r in steps if front_x(r) >= SLOW_START_X_M]
    assert max(fast) > 13.0                                        # it did drive fast on the fast street
    assert max(slow) <= SLOW_LIMIT_MPS + 0.1                       # never above the limit on the slow one
    assert max(r["speed_mps"] for r in steps) <= 13.89 + 0.1
    assert res.summary["speed_excess_max_mps"] <= 0.1


# -- Rules against libsumo directly ------------------------------------------------------------
def _start(name: str, route: list[str]):
    import libsumo
    libsumo.start(["sumo", "-n", str(DATA / f"{name}.net.xml"), "--no-step-log", "true", "--step-length", "0.1"]
                  + (["-a", str(DATA / "tls.add.xml")] if name == "tls" else []))
    libsumo.route.add("r_ego", route)
    libsumo.vehicle.add("ego", "r_ego", departPos="20")
    libsumo.simulationStep()
    return libsumo, read_net(DATA / f"{name}.net.xml")


def _line_box(out) -> tuple[float, float, float, float]:
    v = out.virtual.verts.reshape(-1, 2)
    return float(v[:, 0].min()), float(v[:, 0].max()), float(v[:, 1].min()), float(v[:, 1].max())


def test_red_and_yellow_stop_lines():
    c, net = _start("tls", ["W2C", "C2E"])
    try:
        rules = Rules(c, net, "ego", ["W2C", "C2E"], FAST)
        out = rules.update(0.0, -60.0, -5.25, 0.0, 10.0)
        assert out.holds == ("red:C",) and out.virtual.n == 1 and out.virtual.kinds == ("virtual",)
        x0, x1, y0, y1 = _line_box(out)
        # 0.5 m (stop_line_offset_m) before the line, 1 m deep, across both carriageways plus 0.5 m
        assert (x0, x1) == pytest.approx((-11.5, -10.5), abs=1e-6)
        assert (y0, y1) == pytest.approx((-7.5, 7.5), abs=1e-6)
        assert float(np.abs(out.virtual.vel).max()) == 0.0
        # yellow: stop when the line can be reached at <= 3 m/s^2 (10 m/s, 29.25 m: 1.7 m/s^2) ...
        c.trafficlight.setRedYellowGreenState("C", "y" * 16)
        assert rules.update(0.1, -40.0, -5.25, 0.0, 10.0).holds == ("yellow:C",)
        # ... else go (13.89 m/s, 6.25 m: 15 m/s^2), and keep going when it turns red
        assert rules.update(0.2, -20.0, -5.25, 0.0, 13.89).holds == ()
        c.trafficlight.setRedYellowGreenState("C", "r" * 16)
        assert rules.update(0.3, -16.0, -5.25, 0.0, 13.89).holds == ()
        c.trafficlight.setRedYellowGreenState("C", "G" * 16)
        assert rules.update(0.4, -15.0, -5.25, 0.0, 13.89).holds == ()
        # the ego's front passing the line at red is counted, once
        c.trafficlight.setRedYellowGreenState("C", "r" * 16)
        assert rules.update(0.5, -14.0, -5.25, 0.0, 5.0).red_crossings == 0
        assert rules.update(0.6, -12.0, -5.25, 0.0, 5.0).red_crossings == 1   # front -9.75
        assert rules.update(0.7, -11.0, -5.25, 0.0, 5.0).red_crossings == 0
        assert rules.red_crossings == 1
        # disabled: the same measurement, no stop line
        off = Rules(c, net, "ego", ["W2C", "C2E"], FAST.with_overrides({"rules.enabled": False}))
        o = off.update(0.0, -60.0, -5.25, 0.0, 10.0)
        assert o.virtual.n == 0 and math.isinf(o.speed_limit_mps) and o.lane_limit_mps == pytest.approx(13.89)
    finally:
        c.close()


def test_yellow_is_decided_once_and_a_held_signal_caps_the_approach():
    """A car held at yellow keeps stopping while it can stop at all (field 8 of the real-network
    benchmark drove on towards a yellow line, past the comfortable 3 m/s^2, then went and crossed at red)."""
    c, net = _start("tls", ["W2C", "C2E"])
    try:
        rules = Rules(c, net, "ego", ["W2C", "C2E"], FAST)
        c.trafficlight.setRedYellowGreenState("C", "y" * 16)
        out = rules.update(0.0, -40.0, -5.25, 0.0, 10.0)            # 1.7 m/s^2 to the line: stop
        d_line = W2C_STOP_X_M - (-40.0 + EGO_HALF_LENGTH_M) - 0.5
        assert out.holds == ("yellow:C",)
        assert out.speed_limit_mps == pytest.approx(math.sqrt(2 * 3.0 * d_line), abs=1e-6)
        # 10 m/s, 11.25 m to the line: 4.4 m/s^2 -- more than the comfortable 3, within the car's 4.5
        out = rules.update(0.1, -25.0, -5.25, 0.0, 10.0)
        assert out.holds == ("yellow:C",) and out.speed_limit_mps < 10.0
        c.trafficlight.setRedYellowGreenState("C", "r" * 16)
        assert rules.update(0.2, -24.0, -5.25, 0.0, 8.0).holds == ("red:C",)
        # a car that meets the yellow that close without having stopped for it goes
        fresh = Rules(c, net, "ego", ["W2C", "C2E"], FAST)
        c.trafficlight.setRedYellowGreenState("C", "y" * 16)
        assert fresh.update(0.0, -25.0, -5.25, 0.0, 10.0).holds == ()
    finally:
        c.close()


def test_speed_cap_ahead_of_the_slower_street_and_off_lane_mapping():
    c, net = _start("speed", ["fast", "slow"])
    try:
        rules = Rules(c, net, "ego", ["fast", "slow"], FAST)
        assert rules.update(0.0, 50.0, -5.25, 0.0, 13.89).speed_limit_mps == pytest.approx(13.89)
        # front 30.1 m before the slow street (30 m to B, 0.1 m internal lane): sqrt(8.33^2 + 2 a (d - v dt - 0.5))
        out = rules.update(0.1, 117.75, -5.25, 0.0, 13.89)
        assert out.speed_limit_mps == pytest.approx(math.sqrt(8.33 ** 2 + 4.0 * (30.1 - 1.389 - 0.5)), abs=1e-6)
        assert out.lane_id == "fast_0" and out.lane_limit_mps == pytest.approx(13.89)
        # off the lanes, on the other carriageway: mapped onto the nearest lane of the route
        out = rules.update(0.2, 200.0, 4.0, 0.0, 8.0)
        assert out.lane_id == "slow_1" and out.speed_limit_mps == pytest.approx(8.33)
        # monotone: back on the fast street's geometry it stays on the slow street
        assert rules.update(0.3, 140.0, -1.75, 0.0, 8.0).lane_id.startswith(("slow", ":B"))
    finally:
        c.close()


def test_yield_only_to_a_foe_that_would_meet_the_ego():
    c, net = _start("priority", ["S2C", "C2N"])
    try:
        c.route.add("r_main", ["W2C", "C2E"])
        rules = Rules(c, net, "ego", ["S2C", "C2N"], FAST)
        # the foe's front 40 m before the junction at 13.89 m/s: at the conflict area in ~3.4 s,
        # while the ego (front 20 m before the line at 10 m/s) would be in it from ~2 s to ~3.5 s
        c.vehicle.add("foe", "r_main", departPos=str(139.0 - 40.0), departSpeed="13.89", departLane="0")
        c.vehicle.setSpeedMode("foe", 0)
        c.simulationStep()
        foe_pos = c.vehicle.getLanePosition("foe")
        out = rules.update(0.0, 5.25, -11.0 - 20.0 - 2.25, math.pi / 2, 10.0)
        assert out.holds == ("yield:C:foe",), (foe_pos, out)
        x0, x1, y0, y1 = _line_box(out)
        assert (y0, y1) == pytest.approx((-11.5, -10.5), abs=1e-6)
        # once the foe has passed the conflict area, nothing holds the ego
        for _ in range(60):
            c.simulationStep()
        assert c.vehicle.getRoadID("foe") == "C2E"
        assert rules.update(0.1, 5.25, -11.0 - 18.0 - 2.25, math.pi / 2, 2.0).holds == ()
    finally:
        c.close()


def test_no_yield_when_the_foe_comes_long_after_the_ego():
    c, net = _start("priority", ["S2C", "C2N"])
    try:
        c.route.add("r_main", ["W2C", "C2E"])
        c.vehicle.add("foe", "r_main", departPos="0", departSpeed="8.0", departLane="0")
        c.simulationStep()
        rules = Rules(c, net, "ego", ["S2C", "C2N"], FAST)
        # the foe needs ~17 s to the junction; the ego clears it in ~3 s
        assert rules.update(0.0, 5.25, -11.0 - 20.0 - 2.25, math.pi / 2, 10.0).holds == ()
    finally:
        c.close()


def test_travel_time_known_answers():
    assert travel_time_s(0.0, 5.0, 2.0, 10.0) == 0.0
    assert travel_time_s(9.0, 0.0, 2.0, 10.0) == pytest.approx(3.0)            # 9 = a t^2 / 2
    assert travel_time_s(25.0 + 50.0, 0.0, 2.0, 10.0) == pytest.approx(5.0 + 5.0)  # 25 m to reach 10 m/s, 50 m at it
    assert travel_time_s(30.0, 10.0, 2.0, 10.0) == pytest.approx(3.0)


NO_GREEN_FOR_W2C = """<additional>
    <tlLogic id="C" type="static" programID="nogreen" offset="0">
        <phase duration="50" state="rrrrrrrrGGGGrrrr"/>
        <phase duration="50" state="rrrrrrrrGGGGrrrr"/>
    </tlLogic>
</additional>
"""


def test_a_link_never_green_is_taken_as_unsignalised(tmp_path, caplog):
    # a program that never shows the ego's links (W2C->C2E: 13, 14) green, as a network cut or a game's
    # one-phase programs leave: the red would hold the ego forever; it is taken as unsignalised,
    # so the links' own right of way ("o": yield) decides, and passing it is no red-light violation
    import logging

    import libsumo
    add = tmp_path / "nogreen.add.xml"
    add.write_text(NO_GREEN_FOR_W2C)
    libsumo.start(["sumo", "-n", str(DATA / "tls.net.xml"), "-a", str(add), "--no-step-log", "true",
                   "--no-warnings", "true", "--step-length", "0.1"])
    c, net = libsumo, read_net(DATA / "tls.net.xml")
    try:
        c.route.add("r_ego", ["W2C", "C2E"])
        c.vehicle.add("ego", "r_ego", departPos="20")
        c.simulationStep()
        assert c.trafficlight.getProgram("C") == "nogreen"
        with caplog.at_level(logging.WARNING, logger="sumo_acodwa.sim.rules"):
            rules = Rules(c, net, "ego", ["W2C", "C2E"], FAST)
            assert rules.update(0.0, -60.0, -5.25, 0.0, 10.0).holds == ()
            assert rules.update(0.1, -59.0, -5.25, 0.0, 10.0).holds == ()
        warned = [r.getMessage() for r in caplog.records if r.levelno == logging.WARNING]
        assert len(warned) == 1 and "never shows green for link(s) 13, 14 of the ego" in warned[0]
        # the foe from the south has green and crosses the ego's path when the ego would: yield
        c.route.add("r_foe", ["S2C", "C2N"])
        c.vehicle.add("foe", "r_foe", departPos=str(150.0 - 11.0 - 40.0), departSpeed="13.89", departLane="0")
        c.vehicle.setSpeedMode("foe", 0)
        c.simulationStep()
        assert rules.update(0.2, -11.0 - 20.0 - 2.25, -5.25, 0.0, 10.0).holds == ("yield:C:foe",)
        for _ in range(60):   # the foe has passed
            c.simulationStep()
        assert c.vehicle.getRoadID("foe") == "C2N"
        assert rules.update(0.3, -11.0 - 3.0 - 2.25, -5.25, 0.0, 5.0).holds == ()
        # the front crossing the line is not counted as a red-light violation
        assert rules.update(0.4, -12.0, -5.25, 0.0, 5.0).red_crossings == 0
        assert rules.red_crossings == 0
    finally:
        c.close()


def test_a_standing_foe_blocks_only_inside_the_conflict_area():
    # a foe with right of way standing just short of the ego's path (waiting for a gap of its own)
    # is not entering: it must not hold the ego forever; one standing in the conflict area holds it
    c, net = _start("priority", ["S2C", "C2N"])
    try:
        rules = Rules(c, net, "ego", ["S2C", "C2N"], FAST)
        jn = next(iter(rules.junctions.values()))
        fp = next(f for f in rules._foe_paths(jn) if f.from_lane == "W2C_0")
        assert fp.chain == [":C_13_0"] and fp.f_in == pytest.approx(14.5, abs=0.05)   # x = 3.5 on the foe's lane
        c.route.add("r_main", ["W2C", "C2E"])
        c.vehicle.add("foe", "r_main", departPos="120", departLane="0", departSpeed="0")
        c.simulationStep()
        ego = (5.25, -11.0 - 5.0 - 2.25, math.pi / 2, 0.0)    # standing, front 5 m before the line
        for front, held in ((fp.f_in - 0.5, ()), (fp.f_in + 1.0, ("yield:C:foe",))):
            c.vehicle.moveTo("foe", fp.chain[0], front)       # the lane position of a vehicle is its front
            c.vehicle.setSpeed("foe", 0.0)
            c.simulationStep()
            assert c.vehicle.getSpeed("foe") == 0.0 and c.vehicle.getLanePosition("foe") == pytest.approx(front)
            assert rules.update(0.0, *ego).holds == held
    finally:
        c.close()
