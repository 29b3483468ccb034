"""Dense-field scenario generation: ``python -m sumo_acodwa generate``.

``generate_scenario(network, density, seed, out_dir)`` writes a self-contained
scenario -- ``<name>.sumocfg``, ``<name>.rou.xml``, ``<name>.add.xml`` and a copy
of the network -- with the ego, its ``start`` and ``goal`` params, and a field
of parked vehicles (parkingArea spaces), stopped vehicles (standing on their
lane), cones (POIs) and barriers (polygons). The obstacle count follows from
the density (obstacles per 100 m of field), the placement from the seed.
Unless ``allow_blocked``, the field is redrawn until
:func:`~sumo_acodwa.planning.passage.classify_passage` finds it "comfortable": a
kinematic Hybrid A* path of the 4.5 x 1.8 m ego (turning radius 4.94 m, no
reversing) from the start pose that keeps 0.4 m on every side. The ego departs
where its ``start`` param puts it (departPos = the front bumper's lane position,
departPosLat = the start's offset from the lane centre), so SUMO's first step
and the co-simulation's placement agree. The same arguments give byte-identical
files (no timestamps, fixed number formatting, the network copied in).
"""

from __future__ import annotations

import logging
import math
import shutil
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from sumo_acodwa.config import Config
from sumo_acodwa.errors import InputError, NoPathError, ScenarioError
from sumo_acodwa.geometry import Disc, Polygon, Rect, ShapeSet

log = logging.getLogger(__name__)

DENSITIES = {"sparse": 6.0, "dense": 14.0, "very_dense": 25.0}   # obstacles per 100 m of field
CAR_L, CAR_W = 4.5, 1.8
KIND_P = {"parked": 0.25, "stopped": 0.30, "cone": 0.25, "barrier": 0.20}
MAX_TRIES = 200
COMFORTABLE_M = 0.4   # clearance [m] a generated field leaves the ego on every side, without reversing


@dataclass(frozen=True)
class Layout:
    """Where the field, the start and the goal lie on a network."""

    start: tuple[float, float, float]      # x, y, SUMO angle [deg]
    goal: tuple[float, float]
    field: tuple[float, float, float, float]   # xmin, ymin, xmax, ymax of obstacle centres
    length_m: float                        # field length the density refers to
    traffic_edge: str | None = None         # edge that carries moving traffic, if any
    obstacle_ymax: float | None = None      # with moving traffic: keep obstacles below this y


LAYOUTS = {
    # 4 eastbound lanes y in [-14, 0], 2 westbound y in [0, 7]
    "corridor": Layout((10.0, -7.0, 90.0), (230.0, -7.0), (30.0, -13.2, 210.0, 6.2), 180.0, "west", 0.0),
    # the paper's 10x10 raster with 5 m cells; start and target of its Table 3. The ego starts facing
    # east: facing the goal (51 deg) its rear corner stands 0.18 m from the plaza edge, under the
    # 0.4 m every generated field must leave the car on every side
    "plaza": Layout((12.5, 2.5, 90.0), (32.5, 47.5), (5.0, 10.0, 45.0, 40.0), 40.0),
}


def networks_dir() -> Path:
    here = Path(__file__).resolve().parents[2] / "networks"
    return here if here.is_dir() else Path.cwd() / "networks"


def resolve_network(network: str) -> tuple[Path, str]:
    """A network name in networks/ (corridor, plaza, grid) or a .net.xml path -> (path, name)."""
    p = Path(network)
    if p.suffix == ".xml" or p.exists():
        if not p.exists():
            raise ScenarioError(f"network file not found: {p}")
        return p, p.name.split(".")[0]
    cand = networks_dir() / network / f"{network}.net.xml"
    if not cand.exists():
        known = sorted(d.name for d in networks_dir().iterdir() if d.is_dir()) if networks_dir().is_dir() else []
        raise InputError(f"unknown network {network!r} (known: {', '.join(known)}; or give a .net.xml)")
    return cand, network


def density_per_100m(density: str | float) -> float:
    if isinstance(density, (int, float)) and not isinstance(density, bool):
        val = float(density)
    elif str(density) in DENSITIES:
        return DENSITIES[str(density)]
    else:
        try:
            val = float(density)
        except ValueError:
            raise InputError(f"density {density!r}: use sparse, dense, very_dense or obstacles per 100 m") from None
    if not (0.0 <= val <= 200.0) or math.isnan(val):
        raise InputError(f"density {density!r}: must be between 0 and 200 obstacles per 100 m")
    return val


def _generic_layout(net) -> Layout:
    """For other networks: the field along the longest edge, start and goal at its ends."""
    edges = [e for e in net.getEdges() if any(l.allows("passenger") for l in e.getLanes())]
    if not edges:
        raise ScenarioError("the network has no edge for passenger cars")
    e = max(edges, key=lambda e: e.getLength())
    lanes = [l for l in e.getLanes() if l.allows("passenger")]
    mid = lanes[len(lanes) // 2]
    shape = np.asarray(mid.getShape(), float)
    L = float(mid.getLength())
    if L < 40:
        raise ScenarioError(f"the longest edge {e.getID()} is only {L:.0f} m long")
    pts = np.concatenate([np.asarray(l.getShape(), float) for l in lanes])
    w = max(l.getWidth() for l in lanes)
    xmin, ymin = pts.min(axis=0) - 0.5 * w
    xmax, ymax = pts.max(axis=0) + 0.5 * w
    d = shape[1] - shape[0]
    ang = (90.0 - math.degrees(math.atan2(d[1], d[0]))) % 360.0
    u = d / np.hypot(*d)
    start = shape[0] + 8.0 * u
    goal = shape[-1] - 8.0 * (shape[-1] - shape[-2]) / np.hypot(*(shape[-1] - shape[-2]))
    lo = np.minimum(start, goal)
    hi = np.maximum(start, goal)
    field = (max(xmin, lo[0] + 12 * abs(u[0])), max(ymin, lo[1] + 12 * abs(u[1])),
             min(xmax, hi[0] - 12 * abs(u[0])), min(ymax, hi[1] - 12 * abs(u[1])))
    return Layout((float(start[0]), float(start[1]), ang), (float(goal[0]), float(goal[1])),
                  tuple(float(v) for v in field), max(L - 40.0, 10.0))  # type: ignore[arg-type]


@dataclass(frozen=True)
class Obstacle:
    kind: str
    x: float
    y: float
    yaw: float
    size: float   # barrier length / cone radius


def _on_lane(net, x: float, y: float) -> tuple[float, float, float] | None:
    """A stopped vehicle stands on the lane centre: the centre and heading nearest to (x, y)."""
    import sumolib
    lane, pos = _nearest_lane(net, x, y)
    if lane is None:
        return None
    shape = lane.getShape()
    L = lane.getLength()
    pos = min(max(pos, CAR_L / 2 + 0.1), L - CAR_L / 2)
    cx, cy = sumolib.geomhelper.positionAtShapeOffset(shape, pos)
    ang = sumolib.geomhelper.rotationAtShapeOffset(shape, pos)   # radians, ENU
    return float(cx), float(cy), float(ang)


def _draw(rng: np.random.Generator, n: int, lay: Layout, area, net, keep_traffic_lanes: bool) -> list[Obstacle]:
    kinds = list(KIND_P)
    p = np.array([KIND_P[k] for k in kinds])
    out: list[Obstacle] = []
    placed: list[tuple[float, float, float]] = []
    xmin, ymin, xmax, ymax = lay.field
    if keep_traffic_lanes and lay.obstacle_ymax is not None:
        ymax = min(ymax, lay.obstacle_ymax - 1.0)
    sx, sy, _ = lay.start
    gx, gy = lay.goal
    guard = 0
    while len(out) < n and guard < 50 * max(n, 1):
        guard += 1
        kind = kinds[int(rng.choice(len(kinds), p=p))]
        x, y = float(rng.uniform(xmin, xmax)), float(rng.uniform(ymin, ymax))
        if kind == "stopped":
            snapped = _on_lane(net, x, y)
            if snapped is None:
                continue
            x, y, yaw = snapped
            r, size = math.hypot(CAR_L, CAR_W) / 2, CAR_L
        elif kind == "parked":
            yaw = float(rng.choice([0.0, 0.0, math.pi / 4])) + (math.pi if rng.random() < 0.5 else 0.0)
            r, size = math.hypot(CAR_L, CAR_W) / 2, CAR_L
        elif kind == "cone":
            yaw, size = 0.0, 0.3
            r = size
        else:
            yaw, size = float(rng.uniform(0, math.pi)), float(rng.uniform(2.0, 4.0))
            r = size / 2
        if math.hypot(x - sx, y - sy) < 10 + r or math.hypot(x - gx, y - gy) < 8 + r:
            continue
        if any(math.hypot(x - px, y - py) < r + pr + 0.4 for px, py, pr in placed):
            continue
        if not bool(area.contains(np.array([[x, y]]))[0]):
            continue
        out.append(Obstacle(kind, round(x, 2), round(y, 2), round(yaw, 4), round(size, 2)))
        placed.append((x, y, r))
    return out


def _shapes(obs: list[Obstacle]) -> ShapeSet:
    shapes = []
    for k, o in enumerate(obs):
        if o.kind in ("parked", "stopped"):
            shapes.append(Rect(o.x, o.y, o.yaw, CAR_L, CAR_W, id=f"{o.kind}_{k}"))
        elif o.kind == "cone":
            shapes.append(Disc(o.x, o.y, o.size, id=f"cone_{k}"))
        else:
            shapes.append(Polygon(_barrier_points(o), id=f"barrier_{k}"))
    return ShapeSet.from_shapes(shapes)


def _barrier_points(o: Obstacle) -> tuple[tuple[float, float], ...]:
    c, s = math.cos(o.yaw), math.sin(o.yaw)
    hl, hw = 0.5 * o.size, 0.3
    return tuple((round(o.x + c * a - s * b, 2), round(o.y + s * a + c * b, 2))
                 for a, b in ((hl, hw), (-hl, hw), (-hl, -hw), (hl, -hw)))


def generate_scenario(network: str, density: str | float, seed: int, out_dir: Path | str,
                      allow_blocked: bool = False, moving_vph: float = 0.0, max_draws: int = MAX_TRIES) -> Path:
    """Write a dense-field scenario; return its .sumocfg. Raises NoPathError if no passable draw."""
    import sumolib

    from sumo_acodwa.planning.passage import classify_passage
    from sumo_acodwa.sim.scene import drivable_area

    net_path, net_name = resolve_network(network)
    per100 = density_per_100m(density)
    out = Path(out_dir)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise InputError(f"output directory {out} cannot be created: {exc.strerror}") from None
    net = sumolib.net.readNet(str(net_path))
    lay = LAYOUTS.get(net_name) or _generic_layout(net)
    if moving_vph > 0 and (lay.traffic_edge is None or not net.hasEdge(lay.traffic_edge)):
        raise InputError(f"network {net_name!r} has no edge for moving traffic next to the field")
    area = drivable_area(str(net_path))
    n = int(round(per100 * lay.length_m / 100.0))
    rng = np.random.default_rng(seed)
    cfg = Config()
    start_pose = (lay.start[0], lay.start[1], math.radians(90.0 - lay.start[2]))
    obs: list[Obstacle] = []
    for attempt in range(max_draws):
        obs = _draw(rng, n, lay, area, net, moving_vph > 0)
        if allow_blocked or classify_passage(
                area, _shapes(obs), start_pose, lay.goal, CAR_L, CAR_W, cfg.vehicle, COMFORTABLE_M, COMFORTABLE_M,
                reverse=False, field_cell_m=cfg.map.field_cell_m, cfg=cfg.hybrid,
                goal_tolerance_m=cfg.planner.goal_tolerance_m, area_margin_m=cfg.map.area_margin_m).kind == "comfortable":
            break
    else:
        raise NoPathError(lay.start[:2], lay.goal, f"no passable field of {n} obstacles in {max_draws} draws "
                          f"(seed {seed}); lower the density or use --allow-blocked")
    name = f"{net_name}_{str(density).replace('.', 'p')}_s{seed}"
    net_copy = out / f"{name}.net.xml"
    shutil.copyfile(net_path, net_copy)
    (out / f"{name}.rou.xml").write_text(_routes_xml(net, obs, lay, name, moving_vph), encoding="utf-8")
    (out / f"{name}.add.xml").write_text(_additional_xml(net, obs, name), encoding="utf-8")
    cfg_path = out / f"{name}.sumocfg"
    cfg_path.write_text(_cfg_xml(name), encoding="utf-8")
    log.info("generated %s: %d obstacles (%s) after %d draws", cfg_path, len(obs), density, attempt + 1)
    return cfg_path


# ----------------------------------------------------------------------------- XML


def _nearest_lane(net, x: float, y: float):
    """The passenger lane whose centreline is nearest to (x, y), and the lane position there.

    Searched within 10 m, then (for wide lanes such as the plaza's 50 m one, whose
    centreline may be far from a point on it) within 10 m beyond the widest lane's half width.
    """
    lanes: list = []
    for radius in (10.0, 10.0 + 0.5 * _widest_lane(net)):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")   # sumolib: "rtree not available, brute-force fallback"
            lanes = net.getNeighboringLanes(x, y, radius, includeJunctions=False)
        lanes = [(l, d) for l, d in lanes if l.allows("passenger")]
        if lanes:
            break
    if not lanes:
        return None, 0.0
    lane, _ = min(lanes, key=lambda ld: (ld[1], ld[0].getID()))
    pos, _ = lane.getClosestLanePosAndDist((x, y))
    return lane, float(pos)


def _stand(net, o: Obstacle):
    """The lane a parked or stopped vehicle belongs to and the lane position of its front
    bumper (its stop's end), or None off every lane."""
    lane, pos = _nearest_lane(net, o.x, o.y)
    if lane is None:
        return None
    return lane, min(max(pos + CAR_L / 2, CAR_L + 0.1), lane.getLength())


def _widest_lane(net) -> float:
    return max((l.getWidth() for e in net.getEdges() for l in e.getLanes()), default=0.0)


def _depart_at(lane, centre_pos: float, x: float, y: float) -> tuple[float, float]:
    """departPos (the front bumper's lane position) and departPosLat (left of the lane centre
    positive) that put the ego's centre at (x, y) on ``lane``, ``centre_pos`` being its lane position."""
    import sumolib
    L = lane.getLength()
    pos = min(max(centre_pos, 0.0), L)
    cx, cy = sumolib.geomhelper.positionAtShapeOffset(lane.getShape(), pos)
    ang = sumolib.geomhelper.rotationAtShapeOffset(lane.getShape(), pos)   # ENU radians
    lat = -math.sin(ang) * (x - cx) + math.cos(ang) * (y - cy)
    return min(max(pos + CAR_L / 2, CAR_L), L), lat


def _routes_xml(net, obs: list[Obstacle], lay: Layout, name: str, moving_vph: float) -> str:
    sx, sy, sa = lay.start
    ego_lane, ego_pos = _nearest_lane(net, sx, sy)
    if ego_lane is None:
        raise ScenarioError(f"no lane near the start ({sx}, {sy})")
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             f"<!-- {name}: generated by sumo_acodwa generate (obstacles from the seed) -->",
             "<routes>",
             '    <vType id="ego_type" length="4.5" width="1.8" maxSpeed="13.89" accel="2.5" decel="4.5" '
             'vClass="passenger" color="0,200,0"/>',
             '    <vType id="obstacle_car" length="4.5" width="1.8" vClass="passenger" color="0,120,255"/>',
             '    <vType id="traffic_car" length="4.5" width="1.8" vClass="passenger" color="200,200,200" '
             'lcStrategic="-1"/>']
    stands = {k: st for k, o in enumerate(obs) if o.kind in ("parked", "stopped") and (st := _stand(net, o))}
    edges = sorted({ego_lane.getEdge().getID()} | {l.getEdge().getID() for o in obs
                                                    for l in [_nearest_lane(net, o.x, o.y)[0]] if l is not None})
    for e in edges:
        lines.append(f'    <route id="r_{e}" edges="{e}"/>')
    ego_depart, ego_lat = _depart_at(ego_lane, ego_pos, sx, sy)
    lines.append(f'    <vehicle id="ego" type="ego_type" route="r_{ego_lane.getEdge().getID()}" depart="0.00" '
                 f'departLane="{ego_lane.getIndex()}" departPos="{ego_depart:.2f}" departPosLat="{ego_lat:.2f}" '
                 'departSpeed="2.78">\n'
                 f'        <param key="start" value="{sx:.2f},{sy:.2f},{sa:.2f}"/>\n'
                 f'        <param key="goal" value="{lay.goal[0]:.2f},{lay.goal[1]:.2f}"/>\n'
                 '    </vehicle>')
    for k, (lane, end) in stands.items():
        vid = f"{obs[k].kind}_{k}"
        if obs[k].kind == "stopped":
            # standing on its lane from the first step: its stop ends at its front bumper
            stop = f'<stop lane="{lane.getID()}" startPos="{end - CAR_L:.2f}" endPos="{end:.2f}" duration="100000"/>'
        else:
            stop = f'<stop parkingArea="pa_{vid}" duration="100000"/>'
        lines.append(f'    <vehicle id="{vid}" type="obstacle_car" route="r_{lane.getEdge().getID()}" '
                     f'depart="0.00" departLane="{lane.getIndex()}" departPos="{end:.2f}" departSpeed="0.00">\n'
                     f'        {stop}\n    </vehicle>')
    if moving_vph > 0 and lay.traffic_edge:
        lines.append(f'    <route id="r_traffic" edges="{lay.traffic_edge}"/>')
        lines.append(f'    <flow id="traffic" type="traffic_car" route="r_traffic" begin="0" end="100000" '
                     f'vehsPerHour="{moving_vph:.1f}" departLane="random" departSpeed="max"/>')
    lines.append("</routes>")
    return "\n".join(lines) + "\n"


def _additional_xml(net, obs: list[Obstacle], name: str) -> str:
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             f"<!-- {name}: parked vehicles stand in their parkingArea's explicit space (front bumper x,y; "
             "vehicle angle = 180 - space angle); cones are POIs (width = diameter); barriers are polygons -->",
             "<additional>"]
    for k, o in enumerate(obs):
        if o.kind == "parked":
            st = _stand(net, o)
            if st is None:
                continue
            lane, end = st
            fx = o.x + 0.5 * CAR_L * math.cos(o.yaw)
            fy = o.y + 0.5 * CAR_L * math.sin(o.yaw)
            nav = (90.0 - math.degrees(o.yaw)) % 360.0
            space_angle = (180.0 - nav) % 360.0
            lines.append(f'    <parkingArea id="pa_{o.kind}_{k}" lane="{lane.getID()}" startPos="{end - CAR_L:.2f}" '
                         f'endPos="{end:.2f}" roadsideCapacity="0">')
            lines.append(f'        <space x="{fx:.2f}" y="{fy:.2f}" angle="{space_angle:.2f}"/>')
            lines.append("    </parkingArea>")
        elif o.kind == "cone":
            lines.append(f'    <poi id="cone_{k}" type="cone" x="{o.x:.2f}" y="{o.y:.2f}" color="orange" '
                         f'width="{2 * o.size:.2f}" height="{2 * o.size:.2f}"/>')
        elif o.kind == "barrier":
            pts = _barrier_points(o)
            shape = " ".join(f"{x:.2f},{y:.2f}" for x, y in pts + pts[:1])
            lines.append(f'    <poly id="barrier_{k}" type="barrier" shape="{shape}" fill="1" color="red"/>')
    lines.append("</additional>")
    return "\n".join(lines) + "\n"


def _cfg_xml(name: str) -> str:
    return f"""<?xml version="1.0" encoding="UTF-8"?>
<configuration>
    <input>
        <net-file value="{name}.net.xml"/>
        <route-files value="{name}.rou.xml"/>
        <additional-files value="{name}.add.xml"/>
    </input>
    <time>
        <begin value="0"/>
        <end value="300"/>
        <step-length value="0.1"/>
    </time>
    <processing>
        <time-to-teleport value="-1"/>
    </processing>
</configuration>
"""


def generate_cli(args) -> int:
    path = generate_scenario(args.network, args.density, args.seed, Path(args.out), args.allow_blocked, args.moving)
    print(f"wrote {path}")
    return 0
