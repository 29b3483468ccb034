"""generate --network street: two-way streets with parked cars, vans, cones and oncoming traffic."""

from __future__ import annotations

import hashlib
import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from sumo_acodwa.scenario import street as st

ROOT = Path(__file__).resolve().parents[1]


def cli(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "sumo_acodwa", "generate", "--network", "street", *args],
                          capture_output=True, text=True, cwd=ROOT, timeout=120)


def digest(d: Path) -> dict[str, str]:
    return {p.name: hashlib.sha256(p.read_bytes()).hexdigest() for p in sorted(d.iterdir())}


def test_arc_shape_has_the_drawn_radius_and_length():
    pts = np.array(st.street_shape(250.0, 200.0, -1))
    assert np.hypot(pts[:, 0], pts[:, 1] + 200.0) == pytest.approx(200.0, abs=0.01)   # centre (0, -200)
    assert np.hypot(*np.diff(pts, axis=0).T).sum() == pytest.approx(250.0, abs=0.05)
    assert pts[-1, 1] < -100.0 and st.street_shape(260.0, 0.0, 1) == [(0.0, 0.0), (260.0, 0.0)]


def test_bottlenecks_block_the_own_lanes_where_they_say():
    rng = np.random.default_rng(4)
    for lanes in (1, 2):
        bns = st.draw_bottlenecks(rng, 270.0, lanes, st.KINDS, 4)
        assert bns and bns[0].from_m >= st.FIRST_M and bns[-1].to_m <= 270.0 - st.LAST_M
        assert all(b.from_m - a.to_m >= st.GAP_M[0] for a, b in zip(bns, bns[1:]))
        for b in bns:
            assert b.needs_oncoming == (lanes == 1 or b.kind == "van")
    row = st._parked_row(np.random.default_rng(0), 40.0, 5)
    assert [p.lat for p in row] == [-0.65] * 5          # body 0.05 m from the kerb of a 3.2 m lane
    gaps = np.diff([p.pos for p in row]) - st.g.CAR_L
    assert ((gaps >= 0.8) & (gaps <= 2.5)).all()
    van = st._bottleneck(np.random.default_rng(1), "van", 40.0, 2)
    assert van.pieces[-1].kind == "van" and van.pieces[-1].lane == 1 and van.pieces[-1].lat == pytest.approx(-0.5)
    cones = st._cones(np.random.default_rng(2), 40.0, 2)
    d = np.hypot(np.diff([c.pos for c in cones]), np.diff([c.lat for c in cones]))
    assert d.max() <= st.CONE_STEP_M + 0.01            # a 1.6 m gap at most: the ego cannot slip between two


@pytest.mark.sumo
def test_street_loads_in_sumo_as_drawn(tmp_path):
    """Every obstacle SUMO inserts stands where the generator put it, oncoming traffic runs on ``back``
    and following traffic on ``fwd``; the same arguments give the same files, another seed others."""
    from sumo_acodwa.scenario.files import read_scenario
    from sumo_acodwa.sim import backend as be
    from sumo_acodwa.sim.scene import front_to_centre
    res = cli("--lanes", "2", "--curved", "--moving", "700", "--following", "300", "--seed", "5",
              "--out", str(tmp_path / "a"))
    assert res.returncode == 0, res.stderr
    cfg = tmp_path / "a" / "street_2x2_curved_s5.sumocfg"
    assert res.stdout.strip() == f"wrote {cfg}"
    assert cli("--lanes", "2", "--curved", "--moving", "700", "--following", "300", "--seed", "5",
               "--out", str(tmp_path / "b")).returncode == 0
    assert digest(tmp_path / "a") == digest(tmp_path / "b") and len(digest(tmp_path / "a")) == 5
    info = json.loads((tmp_path / "a" / "street_2x2_curved_s5.street.json").read_text())
    assert 250.0 <= info["length_m"] <= 300.0 and 150.0 <= info["radius_m"] <= 300.0
    scn = read_scenario(cfg)
    import sumolib
    net = sumolib.net.readNet(str(scn.net))
    assert [ln.getWidth() for ln in net.getEdge("fwd").getLanes()] == [3.2, 3.2]
    slots = {ln.getIndex(): st.g._slot(ln) for ln in net.getEdge("fwd").getLanes()}
    rou = (tmp_path / "a" / "street_2x2_curved_s5.rou.xml").read_text()
    want = {}
    import xml.etree.ElementTree as ET
    for v in ET.fromstring(rou).iter("vehicle"):
        vid = v.get("id")
        if vid.startswith(("parked", "stopped", "van")):
            p = st.Piece(vid.split("_")[0], int(v.get("departLane")), float(v.get("departPos")),
                         float(v.get("departPosLat")))
            want[vid] = st._piece_pose(slots[p.lane], p)
    assert want
    b = be.start(["-c", str(scn.cfg), *be.SUMO_DEFAULTS])
    try:
        lanes_seen: dict[str, set] = {"oncoming": set(), "following": set()}
        for k in range(300):
            be.step(b)
            c = b.conn
            if k == 5:
                for vid, (x, y, yaw, L, W) in want.items():
                    cx, cy, cyaw = front_to_centre(*c.vehicle.getPosition(vid), c.vehicle.getAngle(vid), L)
                    assert c.vehicle.getStopState(vid) & 1
                    assert math.hypot(cx - x, cy - y) < 0.05 and abs(cyaw - yaw) < 0.01, vid
                    assert (c.vehicle.getLength(vid), c.vehicle.getWidth(vid)) == (L, W)
            for vid in c.vehicle.getIDList():
                if vid.startswith(("oncoming", "following")):
                    lanes_seen[vid.split("_")[0].split(".")[0]].add(c.vehicle.getRoadID(vid))
    finally:
        b.close()
    # the oncoming traffic comes down its approach (back_in, beyond the street's end) through B onto back
    assert lanes_seen == {"oncoming": {"back_in", ":B_0", "back"}, "following": {"fwd"}}


def test_bad_street_options_exit_2_with_one_line(tmp_path):
    def one(res, pattern):
        import re
        assert res.returncode == 2, res.stderr
        lines = res.stderr.strip().splitlines()
        assert len(lines) == 1 and re.search(pattern, lines[0]), res.stderr
    out = ["--seed", "1", "--out", str(tmp_path / "o")]
    one(cli("--lanes", "3", *out), r"--lanes 3: a street has 1 or 2 lanes each way")
    one(cli("--mix", "parked,boats", *out), r"--mix parked,boats: give one or more of parked, stopped, van, cones")
    one(cli("--moving", "-5", *out), r"oncoming veh/h\) -5: must be between 0 and 2000")
    one(cli("--bottlenecks", "12", *out), r"--bottlenecks 12: must be between 0 and 8")
    assert not (tmp_path / "o").exists()
    # --density is optional only for the street
    one(subprocess.run([sys.executable, "-m", "sumo_acodwa", "generate", "--network", "corridor", *out],
                       capture_output=True, text=True, cwd=ROOT, timeout=120),
        r"^error: generate: --density is required \(sparse, dense, very_dense or obstacles per 1000 m\^2\)$")


def test_the_field_without_the_ego_runs_the_same_traffic(tmp_path):
    """The free-flow run that judges a polite pass (benchmarks/traffic.py ``free_flow_fcd``: the route file
    without the ego) has every other vehicle depart at the time and with the speed factor it has with the
    ego: the ego draws no speed factor from SUMO's stream (drawing one, it shifted every later vehicle's:
    on this field oncoming.2 drove 15.0 m/s with the ego, 12.9 without)."""
    import re

    from sumo_acodwa.sim import backend as be
    assert cli("--moving", "700", "--seed", "89014", "--out", str(tmp_path)).returncode == 0
    cfg = next(tmp_path.glob("*.sumocfg"))
    rou = next(tmp_path.glob("*.rou.xml"))
    (tmp_path / "no_ego.rou.xml").write_text(
        re.sub(r'\s*<vehicle id="ego".*?</vehicle>', "", rou.read_text(), count=1, flags=re.S))
    runs = []
    for r in (rou, tmp_path / "no_ego.rou.xml"):
        b = be.start(["-c", str(cfg), "-r", str(r), "--seed", "89014", *be.SUMO_DEFAULTS])
        try:
            seen: dict[str, tuple[float, float]] = {}
            for _ in range(600):
                be.step(b)
                for vid in b.conn.simulation.getDepartedIDList():
                    seen[vid] = (round(b.conn.simulation.getTime(), 1), round(b.conn.vehicle.getSpeedFactor(vid), 6))
        finally:
            b.close()
        runs.append({k: v for k, v in seen.items() if k.startswith("oncoming")})
    with_ego, without = runs
    assert len(with_ego) >= 10
    assert with_ego == without


def test_oncoming_traffic_comes_down_an_approach_in_sight(tmp_path):
    """The oncoming flow departs at the far end of a 300 m approach (``back_in``) beyond the street's end,
    and the approach holds its share of vehicles at the start: every oncoming vehicle that enters the
    street (``back``) has been on the network, within the gap keeper's sight of anywhere on the street,
    for the approach's length at its speed (departing on ``back`` itself, the flow's cars appeared 35-70 m
    in front of an ego coming off the last row and braked at their limit for it: field 89028)."""
    from sumo_acodwa.sim import backend as be
    assert cli("--moving", "700", "--seed", "89028", "--out", str(tmp_path)).returncode == 0
    cfg = next(tmp_path.glob("*.sumocfg"))
    b = be.start(["-c", str(cfg), "--seed", "89028", *be.SUMO_DEFAULTS])
    try:
        c = b.conn
        be.step(b)
        on_approach_at_start = [v for v in c.vehicle.getIDList() if c.vehicle.getRoadID(v) == "back_in"]
        seen: dict[str, float] = {}
        entered: dict[str, float] = {}
        for _ in range(900):
            be.step(b)
            t = c.simulation.getTime()
            for v in c.vehicle.getIDList():
                if v.startswith("oncoming"):
                    seen.setdefault(v, t)
                    if c.vehicle.getRoadID(v) == "back":
                        entered.setdefault(v, t)
    finally:
        b.close()
    flow = [v for v in entered if not v.startswith("oncoming_seed")]
    assert len(on_approach_at_start) >= 2 and len(flow) >= 8
    # 300 m at 13.89 m/s or a little faster (speed factors up to 1.2): at least 17 s on the approach
    assert min(entered[v] - seen[v] for v in flow) >= 17.0
