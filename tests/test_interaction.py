"""metrics/interaction.py on small hand-made FCD tables: contacts, standoffs, hard brakers, lanes, polite pass."""

from __future__ import annotations

import gzip
import math
from pathlib import Path

import numpy as np
import pytest
import shapely

from sumo_acodwa.metrics import interaction as ia

ROOT = Path(__file__).resolve().parents[1]
CAR = ia.VType(4.5, 1.8, 4.5)

# a straight two-way street along x: the ego's lane y in [-3.2, 0] eastbound, the oncoming one y in [0, 3.2]
STREET = ia.LaneSet(("fwd_0", "back_0"), (np.array([[0.0, -1.6], [200.0, -1.6]]), np.array([[200.0, 1.6], [0.0, 1.6]])),
                    np.array([3.2, 3.2]))


def rect(cx, cy, yaw, L=4.5, W=1.8):
    return ia.corners(cx, cy, yaw, L, W)


def test_rect_gap_is_the_exact_distance_and_zero_on_overlap():
    a = rect(0.0, 0.0, 0.0)
    assert ia.rect_gap(a, rect(5.5, 0.0, 0.0))[0] == pytest.approx(1.0)            # 4.5 m cars, 1 m apart
    assert ia.rect_gap(a, rect(4.4, 0.0, 0.0))[0] == 0.0                            # 0.1 m overlap
    assert ia.rect_gap(a, rect(0.0, 3.8, 0.0))[0] == pytest.approx(2.0)             # side by side
    # a car turned 90 deg in front: its side (x = 6.35 - 0.9) faces the first one's front (x = 2.25)
    assert ia.rect_gap(a, rect(6.35, 0.0, math.pi / 2))[0] == pytest.approx(3.2)
    # corner to corner on the diagonal: (2.25, 0.9) to (3.25, 1.9)
    assert ia.rect_gap(a, rect(5.5, 2.8, 0.0))[0] == pytest.approx(math.sqrt(2.0))
    # a diamond whose tip pokes 0.05 m into the side: an overlap no axis of the first car's separates
    d = rect(0.0, 0.9 + 0.5 * math.sqrt(2) * 1.0 - 0.05, math.pi / 4, 1.0, 1.0)
    assert ia.rect_gap(a, d)[0] == 0.0


def test_lane_relation_on_a_two_way_street():
    px = np.array([50.0, 50.0, 50.0, 50.0, 50.0])
    py = np.array([-1.6, 1.6, 0.5, 1.6, -1.6])
    yaw = np.array([0.0, 0.0, 0.0, math.pi, math.pi])
    opp, depth = ia.lane_relation(STREET, px, py, yaw)
    assert opp.tolist() == [False, True, True, False, True]
    assert depth[:3] == pytest.approx([0.0, 1.6, 0.5])     # how far into the oncoming lane, from the own lane
    assert depth[4] == pytest.approx(1.6)                  # heading west, the eastbound lane is the oncoming one


def fcd(rows: list[tuple]) -> ia.Fcd:
    """rows: (step, id, front x, front y, angle, speed, accel, type)."""
    c = list(zip(*rows)) or [()] * 8
    n = len(rows)
    return ia.Fcd(np.array(c[0]), np.array(c[0]) * 0.1, np.array(c[1], dtype=object), np.array(c[2], float),
                  np.array(c[3], float), np.array(c[4], float), np.array(c[5], float), np.array(c[6], float),
                  np.array([""] * n, dtype=object), np.zeros(n), np.array(c[7], dtype=object))


def ego_track() -> ia.EgoTrack:
    """50 steps of 0.1 s: 5 in its own lane at 10 m/s (x = 0..4), then out into the oncoming lane
    (y = 1.0), on to x = 14 and standing there to the end."""
    i = np.arange(50)
    x = np.minimum(i, 14).astype(float)
    y = np.where(i < 5, -1.6, 1.0)
    return ia.EgoTrack(i, i * 0.1, x, y, np.zeros(50), np.where((i >= 5) & (i < 15), 10.0, 0.0))


def test_judge_counts_wrong_way_standoff_brakers_and_contacts():
    ego = ego_track()
    rows = []
    for k in range(50):
        # an oncoming car comes to a stand facing the ego, its front bumper at x = 22 (body x in [22, 26.5])
        rows.append((k, "onc", 22.0, 1.6, 270.0, 5.0 if k < 2 else 0.0, -4.2 if k == 3 else 0.0, "car"))
        # a car braking as hard, 100 m away: not because of the ego
        rows.append((k, "far", 120.0, -1.6, 90.0, 8.0, -4.5, "car"))
        # a parked car that never moves, clear of the ego
        rows.append((k, "parked", 40.0, -2.2, 90.0, 0.0, 0.0, "car"))
        rows.append((k, "ego", float(ego.x[k]) + 2.25, float(ego.y[k]), 90.0, 0.0, 0.0, "ego_type"))
    # a following car whose front bumper is 0.1 m into the ego's rear at step 2 (ego centre x = 2, rear x = -0.25)
    rows.append((2, "fol", -0.15, -1.6, 90.0, 3.0, 0.0, "car"))
    cone = ("cone_1", shapely.Point(14.0, 2.1).buffer(0.3))        # touched by the standing ego (top y = 1.9)
    out = ia.judge(fcd(rows), ego, {"car": CAR}, STREET, [cone, ("cone_2", shapely.Point(60.0, 0.0).buffer(0.3))])
    assert out["wrong_way_m"] == pytest.approx(math.hypot(1.0, 2.6) + 9.0)   # centre in the oncoming lane: rows 5-49
    assert out["in_oncoming_s"] == pytest.approx(4.5)                        # 45 rows with 1.9 m of the body in it
    assert out["max_intrusion_m"] == pytest.approx(1.9)
    assert out["contacts_moving"] == ["fol"] and out["contacts_static"] == ["cone_1"]
    assert out["min_gap_moving_m"] == 0.0
    # the oncoming car stands 5.75 m (22 - 16.25) in front while the ego is in its lane, rows 5-49: 4.5 s
    assert out["standoffs"] == 1 and out["max_standoff_s"] == pytest.approx(4.5)
    assert out["standoff_s"] == pytest.approx(4.5) and out["min_standoff_gap_m"] == pytest.approx(5.75)
    assert out["hard_brakers"] == ["onc"] and out["hard_brakers_oncoming"] == ["onc"]


def test_wrong_way_beyond_the_blocked_stretches():
    ego = ego_track()      # centre in the oncoming lane from x = 5 on (rows 5-14 move it 2.786 + 9 m)
    line = np.array([[0.0, -1.6], [200.0, -1.6]])
    kw = dict(ref_line=line)
    assert ia.judge(fcd([]), ego, {}, STREET, **kw)["wrong_way_excess_m"] == pytest.approx(math.hypot(1.0, 2.6) + 9.0)
    # a blocked stretch 15-30 m: wrong way from 5 m on is within its 10 m allowance, the whole of it
    assert ia.judge(fcd([]), ego, {}, STREET, allowed=[(15.0, 30.0)], **kw)["wrong_way_excess_m"] == 0.0
    # 17-30 m: allowed from 7 m on; rows 5 and 6 (2.786 + 1 m) are beyond it
    out = ia.judge(fcd([]), ego, {}, STREET, allowed=[(17.0, 30.0)], **kw)
    assert out["wrong_way_excess_m"] == pytest.approx(math.hypot(1.0, 2.6) + 1.0)
    assert out["wrong_way_m"] == pytest.approx(math.hypot(1.0, 2.6) + 9.0)
    assert ia.along(np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 10.0]]), np.array([3.0, 12.0, 9.0]),
                    np.array([1.0, 4.0, 9.5])) == pytest.approx([3.0, 14.0, 19.5])


def test_judge_a_short_stand_is_no_standoff_and_own_lane_is_no_wrong_way():
    ego = ego_track()
    ego = ia.EgoTrack(ego.step, ego.t, ego.x, np.where(ego.step < 20, ego.y, -1.6), ego.yaw, ego.speed)
    rows = [(k, "onc", 22.0, 1.6, 270.0, 5.0 if k < 2 else 0.0, -3.9, "car") for k in range(50)]
    out = ia.judge(fcd(rows), ego, {"car": CAR}, STREET)
    assert out["max_standoff_s"] == pytest.approx(1.5) and out["standoffs"] == 0     # rows 5-19 only
    assert out["in_oncoming_s"] == pytest.approx(1.5) and out["hard_brakers"] == []   # -3.9 > -4.5 + 0.5
    assert out["wrong_way_m"] == pytest.approx(math.hypot(1.0, 2.6) + 9.0)
    assert out["contacts_moving"] == [] and out["contacts_static"] == []


def test_read_fcd_gz_and_front_bumper_to_centre(tmp_path):
    xml = ('<fcd-export>\n<timestep time="0.00">\n'
           '<vehicle id="a" x="10.00" y="5.00" angle="180.00" type="car" speed="1.50" pos="3.00" lane="e_0" '
           'acceleration="-0.50"/>\n</timestep>\n<timestep time="0.10">\n'
           '<vehicle id="a" x="10.00" y="4.85" angle="180.00" type="car" speed="1.50" pos="3.15" lane="e_0"/>\n'
           '</timestep>\n</fcd-export>\n')
    p = tmp_path / "fcd.xml.gz"
    with gzip.open(p, "wt") as fh:
        fh.write(xml)
    f = ia.read_fcd(p)
    assert f.step.tolist() == [0, 1] and f.vid.tolist() == ["a", "a"] and f.lane.tolist() == ["e_0", "e_0"]
    assert f.accel[0] == -0.5 and math.isnan(f.accel[1]) and f.pos.tolist() == [3.0, 3.15]
    cx, cy, yaw = ia.front_to_centre(f.x, f.y, f.angle, 4.5)
    assert cx[0] == pytest.approx(10.0) and cy[0] == pytest.approx(7.25) and yaw[0] == pytest.approx(-math.pi / 2)


def test_lanes_and_vtypes_of_a_shipped_street():
    import sumolib
    d = ROOT / "scenarios" / "street_two_lane_curved"
    lanes = ia.lanes_from_net(sumolib.net.readNet(str(d / "street_two_lane_curved.net.xml")))
    assert sorted(lanes.ids) == ["back_0", "back_1", "fwd_0", "fwd_1"] and lanes.widths.tolist() == [3.2] * 4
    vt = ia.read_vtypes([d / "street_two_lane_curved.rou.xml"])
    assert (vt["obstacle_van"].length, vt["obstacle_van"].width) == (6.0, 2.1) and vt["oncoming_car"].decel == 4.5


def test_pass_time_from_a_stand():
    assert ia.pass_time(5.0, 2.5, 5.0) == pytest.approx(2.0)          # the ramp to 5 m/s is 5 m long
    assert ia.pass_time(1.25, 2.5, 5.0) == pytest.approx(1.0)         # still accelerating
    assert ia.pass_time(35.5, 2.5, 5.0) == pytest.approx(8.1)         # 2 s of ramp, 30.5 m at 5 m/s


def test_polite_pass_is_a_kinematic_pass_from_a_stand():
    # bottleneck 50-70 m: the ego waits with its front at 44 m, from a stand at 2.5 m/s^2 up to 5 m/s until
    # its front is at 79.5 m (rear 5 m past 70): 8.1 s; it can be there at 3.4 s (34 m at 10 m/s from 10 m).
    # An oncoming car at 10 m/s (decel 4.5, minGap 2.5) must have its rear past 44 m when the ego leaves or,
    # when the pass ends, its front 100 / 9 + 2.5 = 13.61 m beyond 79.5 m
    a = ia.Oncoming(0.0, 100.0, 10.0)      # its rear past 44 m at 6.05 s
    b = ia.Oncoming(10.0, 250.0, 10.0)     # at 93.11 m at 25.69 s: the ego leaves by 17.59 s, or after 31.05 s
    ok, info = ia.polite_pass([a, b], [(50.0, 70.0)], 10.0, 300.0)
    assert ok and info[0]["need_s"] == pytest.approx(8.1) and info[0]["pass_at_s"] == pytest.approx(6.05)
    assert info[0]["longest_window_s"] == pytest.approx(300.0 - 8.1 - 31.05)
    c = ia.Oncoming(5.0, 200.0, 10.0)      # the ego leaves by 7.59 s, or after 21.05 s: 1.54 s of window left
    ok, info = ia.polite_pass([a, b, c], [(50.0, 70.0)], 10.0, 40.0)
    assert ok and info[0]["pass_at_s"] == pytest.approx(6.05) and info[0]["longest_window_s"] == pytest.approx(1.54)
    ok, info = ia.polite_pass([a, b, c], [(50.0, 70.0)], 10.0, 14.0)   # the pass must be over by 14 s
    assert not ok and info[0]["pass_at_s"] is None
    # a harder-braking oncoming car needs less room: decel 9 leaves 100 / 18 + 2.5 = 8.06 m, so c lets the ego
    # leave until 8.14 s
    c9 = ia.Oncoming(5.0, 200.0, 10.0, decel=9.0)
    ok, info = ia.polite_pass([a, b, c9], [(50.0, 70.0)], 10.0, 40.0)
    assert info[0]["longest_window_s"] == pytest.approx(5.0 + (200.0 - 79.5 - 100.0 / 18.0 - 2.5) / 10.0 - 8.1 - 6.05,
                                                        abs=0.01)
    # beside a stopped car leaving 0.9 m either side of the ego the pass is driven at 2 m/s: 0.8 s of ramp,
    # 34.7 m at 2 m/s
    ok, info = ia.polite_pass([], [ia.Bottleneck(50.0, 70.0, free_m=3.6)], 10.0, 300.0)
    assert ok and info[0]["narrow"] and info[0]["need_s"] == pytest.approx(18.15)
    # two bottlenecks in order: the second (front 114 -> 139.5 m, 6.1 s) from when the first is over (3.4 +
    # 8.1 s) plus 34.5 m at 10 m/s
    ok, info = ia.polite_pass([], [(50.0, 70.0), (120.0, 130.0)], 10.0, 300.0)
    assert ok and [i["pass_at_s"] for i in info] == pytest.approx([3.4, 14.95])
    assert info[1]["need_s"] == pytest.approx(6.1)


def test_oncoming_along_its_track():
    # FCD rows: 100 m at 0 s, 90 m at 1 s, 85 m at 2 s (it slowed down), then the track ends
    o = ia.Oncoming(0.0, 100.0, 10.0, track=(np.array([0.0, 1.0, 2.0]), np.array([100.0, 90.0, 85.0]),
                                             np.array([10.0, 5.0, 5.0])))
    assert o.time_at(95.0) == pytest.approx(0.5) and o.time_at(85.0) == pytest.approx(2.0)
    assert o.time_at(87.5) == pytest.approx(1.5) and o.time_at(80.0) == math.inf
    assert o.time_at(120.0) == pytest.approx(-2.0)      # before its first row: back along v
    assert o.speed_at(87.0) == 5.0 and o.speed_at(99.0) == 5.0 and o.speed_at(101.0) == 10.0


def test_unconnected_junction_entries():
    # eastbound e1 (kerb lane 0 at y = -4.8 turns off elsewhere; lane 1 at y = -1.6 leads on), a 10 m
    # junction, then e2 (one lane at y = -1.6)
    lanes = ia.LaneSet(("e1_0", "e1_1", "e2_0"),
                       (np.array([[0.0, -4.8], [50.0, -4.8]]), np.array([[0.0, -1.6], [50.0, -1.6]]),
                        np.array([[60.0, -1.6], [100.0, -1.6]])), np.array([3.2, 3.2, 3.2]),
                       {"e1_0": frozenset({"e3_0"}), "e1_1": frozenset({"s_0"}), "s_0": frozenset({"e2_0"}),
                        "e2_0": frozenset()})     # e1_1 reaches e2 over a short edge s the ego never samples
    x = np.arange(0.0, 80.0, 1.0)
    straight_on = np.where(x < 50, -4.8, np.where(x < 60, -4.8 + 3.2 * (x - 50) / 10, -1.6))
    seq = ia.lane_of(lanes, x, straight_on, np.zeros(x.size))
    assert seq[10] == "e1_0" and seq[55] == "" and seq[59] == "" and seq[60] == "e2_0"   # flat lane ends
    assert ia.unconnected_entries(seq, lanes.links) == [(60, "e1_0", "e2")]
    assert ia.unconnected_entries(seq, {**lanes.links, "e1_0": frozenset({"s_0"})}) == []
    changed_first = np.where(x < 30, -4.8, -1.6)          # into lane 1 on e1, then straight on
    assert ia.unconnected_entries(ia.lane_of(lanes, x, changed_first, np.zeros(x.size)), lanes.links) == []
    ego = ia.EgoTrack(np.arange(x.size), np.arange(x.size) * 0.1, x, straight_on, np.zeros(x.size), np.full(x.size, 10.0))
    assert ia.judge(fcd([]), ego, {}, lanes)["unconnected_entries"] == ["e1_0->e2@6.0"]
