"""What the agents of one connection share per step (issue 29, scale), against real SUMO: the shared
lane and edge reads (sim/scene.py ``StepReads``) equal SUMO's own answers, the rules' cached foe
feeders find the vehicles the search over the network finds, and the footprint hold that leaves out
the points no held vehicle can be behind holds the same vehicles at the same speeds.

The vehicles are SUMO's own (the shipped Berlin cut, its background flows and 30 cars on random
routes through its junctions); the rules and holds are those of agents standing where they are.
"""

from __future__ import annotations

import random
from pathlib import Path

import pytest

from sumo_acodwa.config import Config
from sumo_acodwa.sim import backend as be
from sumo_acodwa.sim.footprint import FootprintLeader
from sumo_acodwa.sim.rules import Rules
from sumo_acodwa.sim.scene import StepReads, front_to_centre, read_net

pytestmark = pytest.mark.sumo

ROOT = Path(__file__).resolve().parent.parent
SCENARIO = ROOT / "scenarios" / "real_berlin" / "real_berlin.sumocfg"
NET = ROOT / "networks" / "real_berlin" / "berlin.net.xml.gz"


@pytest.fixture(scope="module")
def net():
    return read_net(NET)


@pytest.fixture
def berlin(net):
    """SUMO on the Berlin cut with 30 more cars on random routes of 150-700 m, 20 s on; the network (sumolib)."""
    import libsumo
    import sumolib
    edges = [e for e in net.getEdges() if e.allows("passenger") and e.getLength() > 40.0 and e.getFunction() == ""]
    rng = random.Random(3)
    libsumo.start([sumolib.checkBinary("sumo"), "-c", str(SCENARIO), *be.SUMO_DEFAULTS, "--no-warnings", "true"])
    n = 0
    while n < 30:
        a, b = rng.choice(edges), rng.choice(edges)
        path, cost = net.getShortestPath(a, b, vClass="passenger")
        if a is b or not path or not 150.0 <= cost <= 700.0:
            continue
        libsumo.route.add(f"rr{n}", [e.getID() for e in path])
        libsumo.vehicle.add(f"car{n}", f"rr{n}", depart=f"{0.5 * n:.1f}", departLane="best", departPos="5")
        n += 1
    for _ in range(200):
        libsumo.simulationStep()
    yield libsumo, net
    libsumo.close()


def test_shared_reads_are_sumos_and_follow_the_steps(berlin):
    c, net = berlin
    reads = StepReads(c)
    lanes = [ln.getID() for e in net.getEdges() for ln in e.getLanes()]
    edges = [e.getID() for e in net.getEdges()]
    busy = 0
    for _ in range(60):
        c.simulationStep()
        reads.sync()
        for _ in range(2):                     # read twice in a step: the second from the cache
            for ln in lanes:
                assert reads.lane_ids(ln) == tuple(c.lane.getLastStepVehicleIDs(ln))
            for e in edges:
                assert reads.edge_ids(e) == tuple(c.edge.getLastStepVehicleIDs(e))
            reads.sync()                        # the same time: kept
        busy += sum(bool(reads.lane_ids(ln)) for ln in lanes)
    assert busy > 100                           # the lanes carried vehicles
    # a vehicle removed within the step: dropped from SUMO's lanes at once, and from the reads
    vid = next(v for v in c.vehicle.getIDList() if c.vehicle.getLaneID(v) in lanes)
    lane = c.vehicle.getLaneID(vid)
    assert vid in reads.lane_ids(lane)
    c.vehicle.remove(vid)
    reads.sync()                                # the same time, one vehicle less: read afresh
    assert vid not in reads.lane_ids(lane) and reads.lane_ids(lane) == tuple(c.lane.getLastStepVehicleIDs(lane))


def _bfs(c, net, fp, reach_m: float) -> set[str]:
    """The foe search as a plain walk over the network, every read SUMO's."""
    ids: set[str] = set()
    for ln in fp.chain:
        ids.update(c.lane.getLastStepVehicleIDs(ln))
    if fp.from_lane.startswith(":"):
        ids.update(c.lane.getLastStepVehicleIDs(fp.from_lane))
        return ids
    frontier, seen = [(net.getEdge(fp.from_edge), 0.0)], set()
    while frontier:
        e, dist = frontier.pop()
        if e.getID() in seen:
            continue
        seen.add(e.getID())
        ids.update(c.edge.getLastStepVehicleIDs(e.getID()))
        dist += e.getLength()
        if dist < reach_m:
            frontier.extend((pe, dist) for pe in e.getIncoming())
    return ids


def test_cached_foe_feeders_find_the_vehicles_the_network_walk_finds(berlin):
    c, net = berlin
    cfg = Config()
    reach = cfg.rules.foe_horizon_s * 20.0
    ids = [v for v in c.vehicle.getIDList() if v.startswith("car")][:8]
    rules = [Rules(c, net, v, list(c.vehicle.getRoute(v)), cfg) for v in ids]
    found = paths = 0
    for _ in range(40):
        c.simulationStep()
        for r in rules:
            r.reads.sync()
            for jn in r.junctions.values():
                for fp in r._foe_paths(jn):
                    got = r._foe_candidates(fp, reach)
                    assert got == _bfs(c, net, fp, reach)
                    found += len(got)
                    paths += 1
    assert paths > 100 and found > 50


def test_the_hold_without_the_empty_lanes_points_holds_the_same(berlin):
    """Cars SUMO drives, each taken as an ego standing where it is: the footprint hold that asks SUMO
    only about points near a lane a vehicle is on holds the same vehicles at the same speeds as the one
    that asks about every point, with fewer questions."""
    c, net = berlin
    leaders: dict[str, FootprintLeader] = {}
    same = nonempty = 0
    asked_all = asked_some = 0
    for _ in range(80):
        c.simulationStep()
        present = set(c.vehicle.getIDList())
        for vid in sorted(v for v in present if v.startswith("car"))[:12]:   # sorted: a set's order is the hash seed's
            lead = leaders.get(vid)
            if lead is None:
                lead = leaders[vid] = FootprintLeader(c, c.TraCIException, vid, net, c.vehicle.getLength(vid),
                                                      c.vehicle.getWidth(vid))
            fx, fy = c.vehicle.getPosition(vid)
            x, y, yaw = front_to_centre(fx, fy, c.vehicle.getAngle(vid), c.vehicle.getLength(vid))
            v = float(c.vehicle.getSpeed(vid))
            a0 = lead.asked
            full = lead.wanted(x, y, yaw, v, occupied_only=False)
            a1 = lead.asked
            some = lead.wanted(x, y, yaw, v, occupied_only=True)
            asked_all += a1 - a0
            asked_some += lead.asked - a1
            assert some == full
            same += 1
            nonempty += bool(full)
    assert same > 500 and nonempty > 5          # vehicles were held
    assert asked_all > 200                      # the cars crossed junctions (SUMO asked)
    assert asked_some < 0.6 * asked_all         # and many of those questions were left out (35 % asked)
