"""Two-way streets: ``python -m sumo_acodwa generate --network street``.

``generate_street(seed, out_dir, lanes=1, curved=False, oncoming_vph=0, following_vph=0, ...)``
writes a self-contained scenario of the commonest city street: a two-way road of ``lanes``
3.2 m lanes each way (1 or 2), straight or one gentle arc (radius drawn in
:data:`RADIUS_M`, turning left or right), :data:`LENGTH_M` long, built with netconvert
(``--opposites.guess``: SUMO's own drivers know the opposite lanes and overtake through them).
Its files are those of :mod:`~sumo_acodwa.scenario.generate` -- ``<name>.sumocfg``,
``<name>.rou.xml``, ``<name>.add.xml``, ``<name>.net.xml`` -- plus ``<name>.street.json``, the
street and its bottlenecks as data (what a benchmark needs to say whether a polite pass exists).

Edges: ``fwd`` (the ego's direction, from node ``A`` to ``B``) and ``back``; lane 0 is the kerb
lane. The ego departs on ``fwd_0`` near ``A`` and its goal lies near the end of ``fwd_0`` (the
route fields' layout, :func:`~sumo_acodwa.scenario.generate.route_layout`).

**Bottlenecks** (:data:`KINDS`), all in the ego's own lanes, 20-45 m apart, the first at least
:data:`FIRST_M` from the start and the last :data:`LAST_M` before the end; each a group of
lane-stopped vehicles (so SUMO's drivers queue behind them and collision-check them) with a
``departPosLat`` that puts them where such cars stand:

- ``parked``: a row of 3-6 cars at the kerb (lane 0, body 0.05 m from the road edge), 0.8-2.5 m apart;
- ``stopped``: a broken-down car in a lane (its centre within 0.3 m of the lane centre);
- ``van``: a double-parked 6.0 x 2.1 m van: on one lane each way standing in the lane, off its
  centre by -0.2 to +0.4 m (left positive); on two lanes each way in lane 1 beside a row of 2-4
  parked cars in lane 0, its right side 0.05 m from the lane's (1.4 m between the bodies), so
  both own lanes are blocked. SUMO inserts no vehicle whose body would reach beyond its lane;
- ``cones``: a roadworks closure of the kerb side of lane 0: cones (POIs, 0.6 m) 2.2 m apart (a
  1.6 m gap between two, narrower than the ego) tapering out from the kerb, along the closure
  and back; on one lane each way up to 0-0.9 m left of the lane centre, on two lanes the whole lane 0.

On one lane each way every bottleneck needs the oncoming lane (``needs_oncoming`` in the JSON);
on two lanes only the ``van``.

**Traffic**: ``oncoming_vph`` vehicles per hour down ``back`` (a flow whose departures are a
Poisson process, ``period="exp(rate)"``, drawn by SUMO's ``--seed``; lane random). The flow departs
at the far end of ``back_in``, an approach :data:`APPROACH_M` long going straight on from the street's
end (node ``B``), so that every oncoming vehicle is on the network, within the gap keeper's sight,
before it reaches the street: departing on ``back`` itself, cars appeared 35-70 m in front of an ego
coming off the last row and braked at their limit for it. As many vehicles as the flow holds are on
the street and on the approach at the start, spaced by exponential gaps drawn from the seed (type
``oncoming_car``: they keep their lane, so the lane they depart on is the lane they pass the
bottlenecks in); with
``following_vph`` a flow on ``fwd`` from :data:`FOLLOW_BEGIN_S`, behind the ego. SUMO's drivers
ignore POIs: following traffic drives through cones. The ego's ``speedFactor`` is given (1): SUMO draws
each vehicle's speed factor from one stream in the order the vehicles are built, so an ego drawing one
would shift every later vehicle's, and the field without the ego (the free-flow run that says whether a
polite pass exists) would run other speeds (on field 89014 `oncoming.2` at 12.9 m/s against 15.0 with it).

Unless ``allow_blocked``, the field is redrawn until
:func:`~sumo_acodwa.planning.passage.classify_passage` finds it comfortable, as every generated
field (0.4 m on every side, no reversing). Files are byte-identical for the same arguments
(netconvert's header, which names its input files and the time, is dropped).
"""

from __future__ import annotations

import json
import logging
import math
import re
import subprocess
import tempfile
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np

from sumo_acodwa.config import Config
from sumo_acodwa.drivable import DrivableArea
from sumo_acodwa.errors import InputError, NoPathError, ScenarioError
from sumo_acodwa.geometry import Disc, Rect, Shape, ShapeSet
from sumo_acodwa.scenario import generate as g

log = logging.getLogger(__name__)

LANE_W_M = 3.2                 # lane width [m]
SPEED_MPS = 13.89              # speed limit [m/s] (50 km/h)
LENGTH_M = (250.0, 300.0)      # street length drawn in this range [m]
RADIUS_M = (150.0, 300.0)      # curved street: arc radius drawn in this range [m]
SHAPE_STEP_M = 5.0             # curved street: shape point spacing along the arc [m]
KINDS = ("parked", "stopped", "van", "cones")
VAN_L_M, VAN_W_M = 6.0, 2.1    # a delivery van [m]
KERB_GAP_M = 0.05              # a parked car's body from the road edge [m]
CONE_R_M = 0.3                 # cone radius [m]
CONE_STEP_M = 2.2              # cone spacing [m]: a 1.6 m gap, narrower than the 1.8 m ego
FIRST_M = 35.0                 # first bottleneck at least this far along the street [m]
LAST_M = 30.0                  # last bottleneck ends at least this far before the end [m]
GAP_M = (20.0, 45.0)           # free street between bottlenecks [m]
#: the road edge keeps this in the comfortable check (obstacles keep COMFORTABLE_M 0.4 m): at 0.4 m
#: Hybrid A* finds no path past any obstacle on a 6.4 m street although one with 0.39 m exists
#: (measured on 1x1 streets: the search ends at the first obstacle, "search space exhausted")
ROAD_MARGIN_M = 0.3
DEPART_POS_M = 10.0            # the ego's front bumper on fwd_0 at the start [m]
APPROACH_M = 300.0             # the oncoming traffic's approach (edge back_in) beyond the street's end [m]
FOLLOW_BEGIN_S = 4.0           # following traffic departs from this time [s]
MAX_VPH = 2000.0


@dataclass(frozen=True)
class Piece:
    """One obstacle: a car or van stopped on ``lane`` (front bumper at lane position ``pos``,
    ``lat`` [m] left of the lane centre) or a cone (its centre at ``pos``, ``lat``)."""

    kind: str          # parked, stopped, van, cone
    lane: int
    pos: float
    lat: float


@dataclass(frozen=True)
class Bottleneck:
    """A group of obstacles; ``from_m``..``to_m`` its extent along the ego's lanes (lane positions)."""

    kind: str
    from_m: float
    to_m: float
    needs_oncoming: bool
    pieces: tuple[Piece, ...]


def street_shape(length_m: float, radius_m: float, turn: int) -> list[tuple[float, float]]:
    """The street's centre line from node A at (0, 0), heading east: straight (``radius_m`` 0)
    or an arc of ``radius_m`` turning left (``turn`` +1) or right (-1)."""
    if radius_m <= 0:
        return [(0.0, 0.0), (round(length_m, 2), 0.0)]
    n = max(2, int(math.ceil(length_m / SHAPE_STEP_M)))
    pts = []
    for k in range(n + 1):
        a = (length_m * k / n) / radius_m
        pts.append((round(radius_m * math.sin(a), 2), round(turn * radius_m * (1.0 - math.cos(a)), 2)))
    return pts


def build_net(out: Path, name: str, lanes: int, shape: list[tuple[float, float]]) -> Path:
    """``<name>.net.xml`` in ``out`` by netconvert (header dropped: byte-identical for the same shape)."""
    import sumolib
    (ax, ay), (bx, by) = shape[0], shape[-1]
    fwd = " ".join(f"{x:.2f},{y:.2f}" for x, y in shape)
    back = " ".join(f"{x:.2f},{y:.2f}" for x, y in reversed(shape))
    # the approach goes straight on from B along the street's last heading
    (px, py) = shape[-2]
    h = math.atan2(by - py, bx - px)
    cx, cy = bx + APPROACH_M * math.cos(h), by + APPROACH_M * math.sin(h)
    nod = ('<nodes>\n'
           f'    <node id="A" x="{ax:.2f}" y="{ay:.2f}" type="dead_end"/>\n'
           f'    <node id="B" x="{bx:.2f}" y="{by:.2f}" type="priority"/>\n'
           f'    <node id="C" x="{cx:.2f}" y="{cy:.2f}" type="dead_end"/>\n</nodes>\n')
    edg = ('<edges>\n'
           f'    <edge id="fwd" from="A" to="B" numLanes="{lanes}" speed="{SPEED_MPS}" width="{LANE_W_M:.2f}" '
           f'priority="1" shape="{fwd}"/>\n'
           f'    <edge id="back" from="B" to="A" numLanes="{lanes}" speed="{SPEED_MPS}" width="{LANE_W_M:.2f}" '
           f'priority="1" shape="{back}"/>\n'
           f'    <edge id="back_in" from="C" to="B" numLanes="{lanes}" speed="{SPEED_MPS}" width="{LANE_W_M:.2f}" '
           'priority="1"/>\n</edges>\n')
    net = out / f"{name}.net.xml"
    with tempfile.TemporaryDirectory(prefix="street-") as tmp:
        t = Path(tmp)
        (t / "s.nod.xml").write_text(nod, encoding="utf-8")
        (t / "s.edg.xml").write_text(edg, encoding="utf-8")
        try:
            r = subprocess.run([sumolib.checkBinary("netconvert"), "-n", "s.nod.xml", "-e", "s.edg.xml",
                                "--offset.disable-normalization", "true", "--no-turnarounds", "true",
                                "--opposites.guess", "true", "--no-warnings", "true", "-o", "s.net.xml"],
                               cwd=t, capture_output=True, text=True, timeout=120)
        except (OSError, subprocess.SubprocessError) as exc:
            raise ScenarioError(f"netconvert could not be run: {exc}") from None
        if r.returncode != 0 or not (t / "s.net.xml").exists():
            raise ScenarioError(f"netconvert failed: {' '.join(r.stderr.split())[-300:]}")
        text = (t / "s.net.xml").read_text(encoding="utf-8")
    text = re.sub(r"<!-- generated on .*?-->\s*", "", text, count=1, flags=re.S)
    net.write_text(text, encoding="utf-8")
    return net


# ----------------------------------------------------------------------------- bottlenecks


def _parked_row(rng: np.random.Generator, at: float, k: int) -> list[Piece]:
    lat = -(0.5 * LANE_W_M - 0.5 * g.CAR_W - KERB_GAP_M)
    out, end = [], at + g.CAR_L
    for _ in range(k):
        out.append(Piece("parked", 0, round(end, 2), round(lat, 2)))
        end += g.CAR_L + float(rng.uniform(0.8, 2.5))
    return out


def _cones(rng: np.random.Generator, at: float, lanes: int) -> list[Piece]:
    """A closure of the kerb side of lane 0: taper out, along, taper back (lateral offsets in lane 0)."""
    kerb = -(0.5 * LANE_W_M - CONE_R_M - 0.1)
    far = float(rng.uniform(0.0, 0.9)) if lanes == 1 else 0.5 * LANE_W_M - CONE_R_M - 0.1
    taper = max(2, int(math.ceil((far - kerb) / 1.5)))      # lateral step <= 1.5 m: the gaps stay closed
    along = int(rng.integers(3, 8))
    lats = [kerb + (far - kerb) * i / taper for i in range(taper)] + [far] * along \
        + [kerb + (far - kerb) * i / taper for i in range(taper - 1, -1, -1)]
    out, s = [], at + CONE_R_M
    prev = None
    for lat in lats:
        if prev is not None:
            dlat = lat - prev
            s += math.sqrt(max(CONE_STEP_M ** 2 - dlat ** 2, 0.5 ** 2))
        out.append(Piece("cone", 0, round(s, 2), round(lat, 2)))
        prev = lat
    return out


def _bottleneck(rng: np.random.Generator, kind: str, at: float, lanes: int) -> Bottleneck:
    if kind == "parked":
        ps = _parked_row(rng, at, int(rng.integers(3, 7)))
    elif kind == "stopped":
        lane = int(rng.integers(0, lanes))
        ps = [Piece("stopped", lane, round(at + g.CAR_L, 2), round(float(rng.uniform(-0.3, 0.3)), 2))]
    elif kind == "van":
        if lanes == 1:
            ps = [Piece("van", 0, round(at + VAN_L_M, 2), round(float(rng.uniform(-0.2, 0.4)), 2))]
        else:
            row = _parked_row(rng, at, int(rng.integers(2, 5)))
            mid = 0.5 * (row[0].pos - g.CAR_L + row[-1].pos)
            lat = -(0.5 * LANE_W_M - 0.5 * VAN_W_M - KERB_GAP_M)   # SUMO inserts no body beyond its lane
            ps = row + [Piece("van", 1, round(mid + 0.5 * VAN_L_M, 2), round(lat, 2))]
    elif kind == "cones":
        ps = _cones(rng, at, lanes)
    else:
        raise InputError(f"obstacle kind {kind!r}: use {', '.join(KINDS)}")
    lo = min(p.pos - _length(p) for p in ps)
    hi = max(p.pos + (CONE_R_M if p.kind == "cone" else 0.0) for p in ps)
    needs = lanes == 1 or kind == "van"
    return Bottleneck(kind, round(lo, 2), round(hi, 2), needs, tuple(ps))


def _length(p: Piece) -> float:
    return {"cone": CONE_R_M, "van": VAN_L_M}.get(p.kind, g.CAR_L)


def draw_bottlenecks(rng: np.random.Generator, lane_length_m: float, lanes: int, mix: tuple[str, ...],
                     count: int | None) -> list[Bottleneck]:
    """``count`` bottlenecks (None: 2-4 from ``rng``) of kinds drawn from ``mix``, in order along the
    street, :data:`GAP_M` apart, between FIRST_M and ``lane_length_m`` - LAST_M (fewer if they do not fit)."""
    n = int(rng.integers(2, 5)) if count is None else count
    out: list[Bottleneck] = []
    at = FIRST_M + float(rng.uniform(0.0, 15.0))
    for _ in range(n):
        b = _bottleneck(rng, str(mix[int(rng.integers(0, len(mix)))]), at, lanes)
        if b.to_m > lane_length_m - LAST_M:
            break
        out.append(b)
        at = b.to_m + float(rng.uniform(*GAP_M))
    return out


# ----------------------------------------------------------------------------- geometry of the pieces


def _piece_pose(lane_slot: g.Slot, p: Piece) -> tuple[float, float, float, float, float]:
    """Centre x, y, ENU yaw, length, width of a piece as SUMO places it (lateral offset along the
    lane's normal at the body's centre)."""
    if p.kind == "cone":
        cx, cy = lane_slot.point(p.pos)
        h = lane_slot.heading(p.pos)
        return cx - p.lat * math.sin(h), cy + p.lat * math.cos(h), 0.0, 2 * CONE_R_M, 2 * CONE_R_M
    L, W = (VAN_L_M, VAN_W_M) if p.kind == "van" else (g.CAR_L, g.CAR_W)
    fx, fy = lane_slot.point(p.pos)
    bx, by = lane_slot.point(p.pos - L)
    yaw = math.atan2(fy - by, fx - bx)
    cx, cy = fx - 0.5 * L * math.cos(yaw), fy - 0.5 * L * math.sin(yaw)
    return cx - p.lat * math.sin(yaw), cy + p.lat * math.cos(yaw), yaw, L, W


def _shapes(pieces: list[Piece], slots: dict[int, g.Slot]) -> ShapeSet:
    shapes: list[Shape] = []
    for k, p in enumerate(pieces):
        x, y, yaw, L, W = _piece_pose(slots[p.lane], p)
        shapes.append(Disc(x, y, CONE_R_M, id=f"cone_{k}") if p.kind == "cone"
                      else Rect(x, y, yaw, L, W, id=f"{p.kind}_{k}"))
    return ShapeSet.from_shapes(shapes)


# ----------------------------------------------------------------------------- XML


def _routes_xml(head: str, lay: g.RouteLayout, pieces: list[Piece], lanes: int, seeded: list[tuple[int, float, str]],
                oncoming_vph: float, following_vph: float, end_s: float) -> str:
    ego = lay.ego_lane
    sx, sy, sa = lay.start
    lines = ['<?xml version="1.0" encoding="UTF-8"?>', f"<!-- {head} -->", "<routes>",
             '    <vType id="ego_type" length="4.5" width="1.8" maxSpeed="13.89" accel="2.5" decel="4.5" '
             'vClass="passenger" color="0,200,0"/>',
             f'    <vType id="obstacle_car" length="{g.CAR_L}" width="{g.CAR_W}" minGap="{g.OBSTACLE_MIN_GAP_M:.2f}" '
             'vClass="passenger" color="0,120,255"/>',
             f'    <vType id="obstacle_van" length="{VAN_L_M}" width="{VAN_W_M}" minGap="{g.OBSTACLE_MIN_GAP_M:.2f}" '
             'vClass="passenger" color="255,255,255"/>',
             '    <vType id="oncoming_car" length="4.5" width="1.8" vClass="passenger" color="200,200,200" '
             'lcKeepRight="0" lcSpeedGain="0"/>',
             '    <vType id="traffic_car" length="4.5" width="1.8" vClass="passenger" color="200,200,200"/>',
             '    <route id="r_ego" edges="fwd"/>', '    <route id="r_fwd" edges="fwd"/>',
             '    <route id="r_back" edges="back_in back"/>', '    <route id="r_back_street" edges="back"/>',
             # speedFactor given: the ego draws none from SUMO's stream, so every later vehicle draws the speed
             # factor it draws without the ego (the free-flow run that judges a polite pass, benchmarks/traffic.py)
             f'    <vehicle id="ego" type="ego_type" route="r_ego" depart="0.00" departLane="{ego.index}" speedFactor="1" '
             f'departPos="{lay.depart_pos:.2f}" departPosLat="0.00" departSpeed="2.78">\n'
             f'        <param key="start" value="{sx:.2f},{sy:.2f},{sa:.2f}"/>\n'
             f'        <param key="goal" value="{lay.goal[0]:.2f},{lay.goal[1]:.2f}"/>\n'
             '    </vehicle>']
    for k, p in enumerate(pieces):
        if p.kind == "cone":
            continue
        L = VAN_L_M if p.kind == "van" else g.CAR_L
        t = "obstacle_van" if p.kind == "van" else "obstacle_car"
        lines.append(f'    <vehicle id="{p.kind}_{k}" type="{t}" route="r_fwd" depart="0.00" departLane="{p.lane}" '
                     f'departPos="{p.pos:.2f}" departPosLat="{p.lat:.2f}" departSpeed="0.00">\n'
                     f'        <stop lane="fwd_{p.lane}" startPos="{p.pos - L:.2f}" endPos="{p.pos:.2f}" '
                     'duration="100000"/>\n    </vehicle>')
    for k, (lane, pos, route) in enumerate(seeded):
        lines.append(f'    <vehicle id="oncoming_seed_{k}" type="oncoming_car" route="{route}" depart="0.00" '
                     f'departLane="{lane}" departPos="{pos:.2f}" departSpeed="max"/>')
    rnd = ' departLane="random"' if lanes > 1 else ' departLane="0"'
    if oncoming_vph > 0:
        lines.append(f'    <flow id="oncoming" type="oncoming_car" route="r_back" begin="0" end="{end_s:.0f}" '
                     f'period="exp({oncoming_vph / 3600.0:.6f})"{rnd} departSpeed="max"/>')
    if following_vph > 0:
        lines.append(f'    <flow id="following" type="traffic_car" route="r_fwd" begin="{FOLLOW_BEGIN_S:.0f}" '
                     f'end="{end_s:.0f}" period="exp({following_vph / 3600.0:.6f})"{rnd} departSpeed="max"/>')
    lines.append("</routes>")
    return "\n".join(lines) + "\n"


def _additional_xml(head: str, pieces: list[Piece], slots: dict[int, g.Slot]) -> str:
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             f"<!-- {head}. Cones are POIs (width = diameter) -->", "<additional>"]
    for k, p in enumerate(pieces):
        if p.kind == "cone":
            x, y, *_ = _piece_pose(slots[p.lane], p)
            lines.append(f'    <poi id="cone_{k}" type="cone" x="{x:.2f}" y="{y:.2f}" color="orange" '
                         f'width="{2 * CONE_R_M:.2f}" height="{2 * CONE_R_M:.2f}"/>')
    lines.append("</additional>")
    return "\n".join(lines) + "\n"


def _seeded_oncoming(rng: np.random.Generator, lane_length_m: float, lanes: int, vph: float) -> list[tuple[int, float]]:
    """Oncoming vehicles on the street at the start: front bumpers spaced by exponential gaps of mean
    SPEED_MPS * 3600 / vph (the flow's own spacing at its speed), at least 15 m apart per lane."""
    if vph <= 0:
        return []
    mean = SPEED_MPS * 3600.0 / vph
    out: list[tuple[int, float]] = []
    last: dict[int, float] = {}
    pos = float(rng.exponential(mean))
    while pos < lane_length_m - 1.0:
        lane = int(rng.integers(0, lanes))
        if pos >= g.CAR_L + 1.0 and pos - last.get(lane, -1e9) >= 15.0:
            out.append((lane, round(pos, 2)))
            last[lane] = pos
        pos += float(rng.exponential(mean))
    return sorted(out, key=lambda lp: lp[1])


# ----------------------------------------------------------------------------- the scenario


def street_name(lanes: int, curved: bool, seed: int) -> str:
    return f"street_{lanes}x{lanes}_{'curved' if curved else 'straight'}_s{seed}"


def generate_street(seed: int, out_dir: Path | str, lanes: int = 1, curved: bool = False,
                    oncoming_vph: float = 0.0, following_vph: float = 0.0, mix: tuple[str, ...] = KINDS,
                    bottlenecks: int | None = None, allow_blocked: bool = False,
                    max_draws: int = g.MAX_TRIES, name: str | None = None) -> Path:
    """Write a two-way street scenario (module docstring); return its .sumocfg. InputError (exit 2)
    for bad arguments, NoPathError if no draw of ``max_draws`` is comfortable."""
    if lanes not in (1, 2):
        raise InputError(f"--lanes {lanes}: a street has 1 or 2 lanes each way")
    for what, v in (("--moving (oncoming veh/h)", oncoming_vph), ("--following", following_vph)):
        if not (0.0 <= v <= MAX_VPH) or math.isnan(v):
            raise InputError(f"{what} {v:g}: must be between 0 and {MAX_VPH:.0f} veh/h")
    bad = [k for k in mix if k not in KINDS]
    if bad or not mix:
        raise InputError(f"--mix {','.join(mix)}: give one or more of {', '.join(KINDS)}")
    if bottlenecks is not None and not (0 <= bottlenecks <= 8):
        raise InputError(f"--bottlenecks {bottlenecks}: must be between 0 and 8")
    if max_draws < 1:
        raise InputError(f"max draws {max_draws}: must be at least 1")
    out = Path(out_dir)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise InputError(f"output directory {out} cannot be created: {exc.strerror}") from None
    name = name or street_name(lanes, curved, seed)
    rng = np.random.default_rng(seed)
    length = round(float(rng.uniform(*LENGTH_M)), 1)
    radius = round(float(rng.uniform(*RADIUS_M)), 1) if curved else 0.0
    turn = 1 if rng.random() < 0.5 else -1
    net_path = build_net(out, name, lanes, street_shape(length, radius, turn))
    net = g._read(net_path)
    lay = _layout(net)
    slots = {s.index: s for s in lay.slots}
    lane_len = min(s.length_m for s in slots.values())
    cfg = Config()
    from sumo_acodwa.sim.scene import drivable_area
    area = drivable_area(str(net_path), net, route_edges=list(lay.edges), margin_m=cfg.map.area_margin_m)
    box = area.bounds()
    cache: dict = {}
    bns: list[Bottleneck] = []
    draws = 0
    for draws in range(1, max_draws + 1):   # noqa: B007 - the count is logged
        bns = draw_bottlenecks(rng, lane_len, lanes, tuple(mix), bottlenecks)
        pieces = [p for b in bns for p in b.pieces]
        if allow_blocked or _comfortable(area, pieces, slots, lay, cfg, box, cache):
            break
    else:
        raise NoPathError(lay.start[:2], lay.goal, f"no passable street in {max_draws} draws (seed {seed}); "
                          "use --allow-blocked")
    pieces = [p for b in bns for p in b.pieces]
    # on the street and on its approach
    approach_len = min(ln.getLength() for ln in net.getEdge("back_in").getLanes())
    seeded = [(lane, pos, "r_back_street") for lane, pos in _seeded_oncoming(rng, lane_len, lanes, oncoming_vph)]
    seeded += [(lane, pos, "r_back") for lane, pos in _seeded_oncoming(rng, approach_len, lanes, oncoming_vph)]
    end_s = 300.0
    head = (f"{name}: generated by sumo_acodwa generate (network street), {lanes} lane(s) each way, "
            f"{f'arc radius {radius:.0f} m' if radius else 'straight'}, {length:.0f} m, {len(bns)} bottlenecks "
            f"({', '.join(b.kind for b in bns)}), oncoming {oncoming_vph:g} veh/h, following {following_vph:g} veh/h, "
            f"from seed {seed}")
    (out / f"{name}.rou.xml").write_text(_routes_xml(head, lay, pieces, lanes, seeded, oncoming_vph, following_vph,
                                                     end_s), encoding="utf-8")
    (out / f"{name}.add.xml").write_text(_additional_xml(head, pieces, slots), encoding="utf-8")
    cfg_path = out / f"{name}.sumocfg"
    cfg_path.write_text(g._cfg_xml(name), encoding="utf-8")
    info = {"name": name, "seed": seed, "lanes": lanes, "curved": curved, "length_m": length, "radius_m": radius,
            "turn": turn, "oncoming_vph": oncoming_vph, "following_vph": following_vph, "end_s": end_s,
            "lane_width_m": LANE_W_M, "speed_mps": SPEED_MPS, "ego_edge": "fwd", "oncoming_edge": "back",
            "approach_edge": "back_in", "approach_m": APPROACH_M,
            "bottlenecks": [{k: v for k, v in asdict(b).items() if k != "pieces"} | {"n": len(b.pieces)}
                            for b in bns]}
    (out / f"{name}.street.json").write_text(json.dumps(info, indent=1, sort_keys=True) + "\n", encoding="utf-8")
    log.info("generated %s: %d bottlenecks after %d draws", cfg_path, len(bns), draws)
    return cfg_path


def _layout(net: Any) -> g.RouteLayout:
    """The route fields' layout on ``fwd``, the ego's front bumper at DEPART_POS_M: from a start
    1 m from the dead end (the route fields' 5.5 m) Hybrid A* finds no comfortable path past
    obstacles on these streets although one exists (it reports "search space exhausted" after few
    expansions); from 2.75 m on it finds one."""
    from dataclasses import replace
    lay = g.route_layout(net, [net.getEdge("fwd")])
    sx, sy, syaw = lay.ego_lane.vehicle(DEPART_POS_M)
    return replace(lay, start=(round(sx, 2), round(sy, 2), round((90.0 - math.degrees(syaw)) % 360.0, 2)),
                   depart_pos=DEPART_POS_M)


def _comfortable(area: DrivableArea, pieces: list[Piece], slots: dict[int, g.Slot], lay: g.RouteLayout, cfg: Config,
                 box: tuple[float, float, float, float], cache: dict) -> bool:
    from sumo_acodwa.planning.passage import classify_passage
    s = lay.start
    try:
        return classify_passage(
            area, _shapes(pieces, slots), (s[0], s[1], math.radians(90.0 - s[2])), lay.goal, g.CAR_L, g.CAR_W,
            cfg.vehicle, g.COMFORTABLE_M, g.COMFORTABLE_M, reverse=False, field_cell_m=cfg.map.field_cell_m,
            cfg=cfg.hybrid, goal_tolerance_m=cfg.planner.goal_tolerance_m, area_margin_m=cfg.map.area_margin_m,
            plan_box=box, field_cache=cache, road_margin_m=ROAD_MARGIN_M).kind == "comfortable"
    except RuntimeError as exc:
        log.warning("classify_passage: %s; the draw counts as not comfortable", exc)
        return False
