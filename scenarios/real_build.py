"""Write the real-network scenarios (scenarios/real_*) from the cut networks in networks/real_*.

Run from the repository root: ``python scenarios/real_build.py``. Deterministic: the same
files come out each time. Each scenario has

- an ego (``id="ego"``, passenger 4.5 m x 1.8 m) on a multi-edge route through curves and
  signalised junctions, with a ``goal`` param 5 m before the end of its route;
- cars stopped ON a lane (lane stops without parking, and an ``onRoad="true"`` parkingArea):
  obstacles;
- cars parked OFF the road (``parking="true"`` stops and a roadside parkingArea): SUMO puts
  them beside the lane, the co-simulation ignores them and warns how many;
- cones (POIs of 0.6 m) on the route's lanes;
- background traffic: flows on other routes through the cut.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import sumolib

ROOT = Path(__file__).resolve().parents[1]
EGO_DEPART_S = 3.0   # parked and stopped cars settle first (their stops start at t = 0.1-2 s)


@dataclass
class Spec:
    name: str
    net: str                       # relative to ROOT
    route: list[str]               # ego route edges
    on_lane: list[tuple[str, int, float]]        # (edge, passenger lane k from the right, end pos [m]): lane stops
    on_road_pa: list[tuple[str, int, float]]     # the same for onRoad parkingAreas
    parked: list[tuple[str, float]]              # (edge, end pos): parking="true" stops (rightmost lane)
    roadside_pa: list[tuple[str, float]]         # (edge, end pos): roadside parkingArea spaces
    cones: list[tuple[str, int, float, float]]   # (edge, lane k, pos, lateral offset [m], + = left)
    flows: list[tuple[str, str]] = field(default_factory=list)  # (from edge, to edge) background routes
    ego_lane: int = 0
    ego_pos: float = 5.0
    end_s: float = 300.0
    depart_s: float = EGO_DEPART_S   # the ego's departure [s] (later: it meets the signal near its change)
    note: str = ""


def passenger_lanes(edge) -> list:
    return [ln for ln in edge.getLanes() if ln.allows("passenger")]


def heading(lane, pos: float) -> float:
    shape = lane.getShape()
    a = sumolib.geomhelper.positionAtShapeOffset(shape, max(pos - 0.5, 0.0))
    b = sumolib.geomhelper.positionAtShapeOffset(shape, min(pos + 0.5, lane.getLength()))
    return math.atan2(b[1] - a[1], b[0] - a[0])


def offset_xy(lane, pos: float, lateral: float) -> tuple[float, float]:
    x, y = sumolib.geomhelper.positionAtShapeOffset(lane.getShape(), pos)
    h = heading(lane, pos)
    return x - lateral * math.sin(h), y + lateral * math.cos(h)


def write(spec: Spec) -> Path:
    net = sumolib.net.readNet(str(ROOT / spec.net))
    out = ROOT / "scenarios" / spec.name
    out.mkdir(parents=True, exist_ok=True)
    rel_net = Path("../..") / spec.net
    route_edges = [net.getEdge(e) for e in spec.route]
    path, _ = net.getShortestPath(route_edges[0], route_edges[-1], vClass="passenger")
    if path is None or [e.getID() for e in path] != spec.route:
        raise SystemExit(f"{spec.name}: the ego route is not the connected shortest path: "
                         f"{[e.getID() for e in path] if path else None}")
    last = passenger_lanes(route_edges[-1])[0]
    gx, gy = offset_xy(last, max(last.getLength() - 5.0, 0.5 * last.getLength()), 0.0)
    veh, adds = [], []
    veh.append('    <vType id="ego_type" length="4.5" width="1.8" maxSpeed="13.89" accel="2.5" decel="4.5" '
               'vClass="passenger" color="0,200,0"/>')
    veh.append('    <vType id="stopped_car" length="4.5" width="1.8" vClass="passenger" color="255,200,0"/>')
    veh.append('    <vType id="parked_car" length="4.5" width="1.8" vClass="passenger" color="0,120,255"/>')
    veh.append('    <vType id="traffic_car" length="4.5" width="1.8" vClass="passenger" color="200,200,200"/>')
    veh.append(f'    <route id="r_ego" edges="{" ".join(spec.route)}"/>')
    ego_lane = passenger_lanes(route_edges[0])[spec.ego_lane].getIndex()
    ego = [f'    <vehicle id="ego" type="ego_type" route="r_ego" depart="{spec.depart_s:.2f}" departLane="{ego_lane}" '
           f'departPos="{spec.ego_pos:.2f}" departSpeed="0.00">',
           f'        <param key="goal" value="{gx:.2f},{gy:.2f}"/>',
           '    </vehicle>']
    k = 0
    for e, lk, pos in spec.on_lane:
        ln = passenger_lanes(net.getEdge(e))[lk]
        k += 1
        veh.append(f'    <vehicle id="stopped_{k}" type="stopped_car" depart="0.00" departLane="{ln.getIndex()}" '
                   f'departPos="{pos:.2f}" departSpeed="0.00">')
        veh.append(f'        <route edges="{e}"/>')
        veh.append(f'        <stop lane="{ln.getID()}" endPos="{pos:.2f}" duration="100000"/>')
        veh.append('    </vehicle>')
    for e, lk, pos in spec.on_road_pa:
        ln = passenger_lanes(net.getEdge(e))[lk]
        k += 1
        adds.append(f'    <parkingArea id="pa_onroad_{k}" lane="{ln.getID()}" startPos="{pos - 6.0:.2f}" '
                    f'endPos="{pos:.2f}" roadsideCapacity="1" onRoad="true"/>')
        veh.append(f'    <vehicle id="stopped_{k}" type="stopped_car" depart="0.00" departLane="{ln.getIndex()}" '
                   f'departPos="{pos - 1.0:.2f}" departSpeed="0.00">')
        veh.append(f'        <route edges="{e}"/>')
        veh.append(f'        <stop parkingArea="pa_onroad_{k}" duration="100000"/>')
        veh.append('    </vehicle>')
    p = 0
    for e, pos in spec.parked:
        ln = passenger_lanes(net.getEdge(e))[0]
        p += 1
        veh.append(f'    <vehicle id="parked_{p}" type="parked_car" depart="0.00" departLane="{ln.getIndex()}" '
                   f'departPos="{pos:.2f}" departSpeed="0.00">')
        veh.append(f'        <route edges="{e}"/>')
        veh.append(f'        <stop lane="{ln.getID()}" endPos="{pos:.2f}" parking="true" duration="100000"/>')
        veh.append('    </vehicle>')
    for e, pos in spec.roadside_pa:
        ln = passenger_lanes(net.getEdge(e))[0]
        p += 1
        adds.append(f'    <parkingArea id="pa_side_{p}" lane="{ln.getID()}" startPos="{pos - 6.0:.2f}" '
                    f'endPos="{pos:.2f}" roadsideCapacity="1"/>')
        veh.append(f'    <vehicle id="parked_{p}" type="parked_car" depart="0.00" departLane="{ln.getIndex()}" '
                   f'departPos="{pos - 1.0:.2f}" departSpeed="0.00">')
        veh.append(f'        <route edges="{e}"/>')
        veh.append(f'        <stop parkingArea="pa_side_{p}" duration="100000"/>')
        veh.append('    </vehicle>')
    for i, (e, lk, pos, lat) in enumerate(spec.cones, 1):
        ln = passenger_lanes(net.getEdge(e))[lk]
        x, y = offset_xy(ln, pos, lat)
        adds.append(f'    <poi id="cone_{i}" type="cone" x="{x:.2f}" y="{y:.2f}" color="orange" width="0.60" height="0.60"/>')
    for i, (a, b) in enumerate(spec.flows, 1):
        fp, _ = net.getShortestPath(net.getEdge(a), net.getEdge(b), vClass="passenger")
        if not fp:
            raise SystemExit(f"{spec.name}: no passenger route {a} -> {b}")
        veh.append(f'    <flow id="traffic_{i}" type="traffic_car" begin="0" end="{spec.end_s:.0f}" period="12" '
                   f'departLane="best" departSpeed="max">')
        veh.append(f'        <route edges="{" ".join(e.getID() for e in fp)}"/>')
        veh.append('    </flow>')
    veh += ego  # SUMO wants departures in order: the ego (t >= 3 s) after everything that starts at 0
    head = '<?xml version="1.0" encoding="UTF-8"?>\n'
    (out / f"{spec.name}.rou.xml").write_text(
        head + f"<!-- {spec.name}: written by scenarios/real_build.py. {spec.note} -->\n"
        '<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" '
        'xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">\n' + "\n".join(veh) + "\n</routes>\n")
    (out / f"{spec.name}.add.xml").write_text(
        head + f"<!-- {spec.name}: parking areas and cones, written by scenarios/real_build.py -->\n"
        '<additional xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" '
        'xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/additional_file.xsd">\n' + "\n".join(adds)
        + "\n</additional>\n")
    (out / f"{spec.name}.sumocfg").write_text(
        head + '<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" '
        'xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/sumoConfiguration.xsd">\n'
        "    <input>\n"
        f'        <net-file value="{rel_net.as_posix()}"/>\n'
        f'        <route-files value="{spec.name}.rou.xml"/>\n'
        f'        <additional-files value="{spec.name}.add.xml"/>\n'
        "    </input>\n    <time>\n        <begin value=\"0\"/>\n"
        f'        <end value="{spec.end_s:.0f}"/>\n        <step-length value="0.1"/>\n    </time>\n'
        '    <processing>\n        <time-to-teleport value="-1"/>\n    </processing>\n</configuration>\n')
    return out


SPECS: list[Spec] = [
    # Each route is short (180-250 m: a run takes well under a minute) and does not loop back near
    # its start: the global planner plans on the drivable area, not on SUMO's lanes, so a goal near
    # the start of a loop would be reached by a shortcut across the junction against SUMO's route
    # (the earlier Ingolstadt route did that and stood at the wrong signal). The ego starts at least
    # 10 m into its first edge: a car whose rear is within ~0.5 m of a road's dead end (a cut's
    # border) is not provably free for the Hybrid A* refinement.
    Spec("real_ingolstadt", "networks/real_ingolstadt/ingolstadt.net.xml.gz",
         ["737320747#4", "737320747#4.146", "28639688#1", "28639688#2", "28639688#3", "116687469#0",
          "248012815", "726514449"],
         on_lane=[("737320747#4", 1, 115.0)], on_road_pa=[("28639688#2", 0, 38.0)],
         parked=[("28639688#2", 20.0), ("726514449", 15.0)], roadside_pa=[("726514449", 32.0)],
         cones=[("116687469#0", 1, 20.0, 0.0), ("726514449", 1, 25.0, 0.0)],
         flows=[("29119849#1", "54169280#2"), ("737320747#3", "726514449"), ("137246371#1", "-32253508")],
         ego_pos=90.0, end_s=200.0,
         note="Ingolstadt (fkk_in game network, gzipped): 310 m through two signalised junctions and their bends."),
    Spec("real_braunschweig", "networks/real_braunschweig/braunschweig.net.xml",
         ["166445406", "166445405", "30425847#0", "-25363135#2"],
         on_lane=[("30425847#0", 0, 85.0)], on_road_pa=[("166445406", 1, 30.0)],
         parked=[("166445405", 20.0)], roadside_pa=[("30425847#0", 60.0)],
         cones=[("30425847#0", 1, 30.0, 0.0), ("-25363135#2", 0, 15.0, 1.0)],
         flows=[("4314834#3", "29136063#3"), ("61734682#3", "30425847#1")], ego_pos=10.0, end_s=200.0,
         depart_s=40.0,
         note="Braunschweig (bs3d game network, cut to the 410 m x 370 m around the route, signal plans "
              "rebuilt): 265 m, left at the signalised junction, left again into the side street."),
    Spec("real_berlin", "networks/real_berlin/berlin.net.xml.gz",
         ["143308590#0", "143308542#0", "143308542#3"],
         on_lane=[("143308542#0", 0, 60.0)], on_road_pa=[("143308542#3", 0, 30.0)],
         parked=[("143308542#0", 85.0), ("143308590#0", 70.0)], roadside_pa=[("143308542#3", 15.0)],
         cones=[("143308542#0", 1, 30.0, 0.0), ("143308542#3", 1, 10.0, -1.0)],
         flows=[("670062907#6", "143308542#11"), ("143308590#0", "143308542#11")], ego_pos=40.0, end_s=200.0,
         note="Berlin (DRT game network from OpenStreetMap, cut 450 m x 400 m): 205 m, the bend and the "
              "right turn at the signalised junction."),
]


def main() -> None:
    for s in SPECS:
        print("wrote", write(s))


if __name__ == "__main__":
    main()
