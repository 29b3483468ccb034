"""How the ego behaved among other road users, judged by exact geometry from a run's outputs.

Pure functions over SUMO's FCD output (``--fcd-output fcd.xml --fcd-output.acceleration true``)
and the run's ``steps.csv``; sumolib only to read lane shapes (:func:`lanes_from_net`), never
libsumo. Used by ``benchmarks/traffic.py`` and its tests.

Conventions: FCD gives every vehicle's **front bumper** (x, y) and navigational angle (0 = north,
clockwise); its body is the ``length`` x ``width`` rectangle behind it (the vType's, from the
route files). The ego's pose is its centre from ``steps.csv`` (x_m, y_m, yaw_rad), whose
``time_s`` carries FCD's label, so a row and the FCD timestep of the same label are the same
state. A lane is **oncoming** at an ego pose when its direction there differs from the ego's
heading by more than 90 degrees (junction-internal lanes are not lanes here).

:func:`judge` measures, per run:

- contacts: every vehicle whose rectangle overlaps the ego's (static: it never moved in the FCD;
  moving otherwise), and every POI (disc) and polygon of the additional files the ego touches;
- ``in_oncoming_s``: seconds with a part of the ego's body :data:`IN_LANE_M` or more inside an
  oncoming lane (the depth: how far the deepest corner lies from every lane of the ego's
  direction); ``wrong_way_m``: metres driven with the ego's centre in an oncoming lane (and, given
  the stretches where the ego's own lanes are blocked, ``wrong_way_excess_m``: those outside them);
- head-on standoffs: spells of more than :data:`STANDOFF_S` in which the ego is in an oncoming
  lane while a vehicle heading against it stands (speed < :data:`STOPPED_MPS`) in front of it
  within :data:`STANDOFF_RANGE_M` (rectangle to rectangle);
- unconnected entries: where the ego's centre passed from a lane of one edge to another edge the
  lane does not lead to (``lane->edge@time``; lanes of the ego's heading; junction areas skipped);
- hard brakers: vehicles that braked at their deceleration limit (FCD acceleration <=
  -decel + :data:`HARD_BRAKE_SLACK_MPS2`, :func:`braking_at_limit`) within :data:`HARD_BRAKE_RANGE_M` of
  the ego (``hard_brakers``), and of those the ones that braked **because of the ego**
  (``hard_brakers_by_ego``, :func:`ego_in_path`): the ego's body lay in the strip the vehicle was about
  to drive through, its own width plus :data:`PATH_MARGIN_M` either side, from its front bumper
  :data:`HARD_BRAKE_RANGE_M` straight ahead along its heading (the ego was its leader, or stood or drove
  across its lane in front of it).

The per-step tests (:func:`standing_in_front`, :func:`braking_at_limit`, :func:`ego_in_path`,
:func:`body_in_oncoming`) take arrays of one step or of many; ``sim/watch.py`` applies the same ones
to what SUMO gives during a run, so a run's ``summary.csv`` and this judgement of its FCD agree.

:func:`polite_pass` says whether the oncoming flow leaves a gap at every bottleneck that needs the
oncoming lane, in order, for a kinematic pass from a stand (the ego's vType's acceleration, the speed
the local planner passes at beside the obstacles) that no oncoming vehicle has to brake for (its way to a
stop at its vType's decel plus its minGap), from where SUMO's run without the ego has the oncoming cars.
"""

from __future__ import annotations

import csv
import io
import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt

IN_LANE_M = 0.2              # a body this deep in an oncoming lane is in it [m]
STOPPED_MPS = 0.1            # a vehicle slower than this stands [m/s]
STANDOFF_RANGE_M = 15.0      # an oncoming vehicle standing this close in front of the ego [m]
STANDOFF_S = 3.0             # ... for longer than this is a head-on standoff [s]
STANDOFF_LATERAL_M = 3.2     # "in front": its centre within a lane width of the ego's axis [m]
HARD_BRAKE_SLACK_MPS2 = 0.5  # braking within this of the vType's decel is braking at the limit [m/s^2]
HARD_BRAKE_RANGE_M = 30.0    # ... counted when the vehicle is this close to the ego [m]
PATH_MARGIN_M = 0.3          # the strip a vehicle drives through: its width plus this either side [m]
WRONG_WAY_ALLOWANCE_M = 10.0  # wrong way within this before and after a blocked stretch is allowed [m]
NEAR_M = 40.0                # vehicles farther than this from the ego's centre are not checked [m]
DEFAULT_VTYPE = (5.0, 1.8, 4.5)   # SUMO's DEFAULT_VEHTYPE: length, width, decel


@dataclass(frozen=True)
class Fcd:
    """FCD rows as arrays (one entry per vehicle per timestep)."""

    step: np.ndarray      # int: round(time / step length)
    t: np.ndarray         # time label [s]
    vid: np.ndarray       # str
    x: np.ndarray         # front bumper [m]
    y: np.ndarray
    angle: np.ndarray     # navigational [deg]
    speed: np.ndarray     # [m/s]
    accel: np.ndarray     # [m/s^2] (NaN without --fcd-output.acceleration)
    lane: np.ndarray      # str
    pos: np.ndarray       # lane position of the front bumper [m]
    vtype: np.ndarray     # str

    def __len__(self) -> int:
        return int(self.t.size)

    def select(self, mask: np.ndarray) -> Fcd:
        return Fcd(*(getattr(self, f)[mask] for f in self.__dataclass_fields__))


@dataclass(frozen=True)
class EgoTrack:
    """The ego's centre per control step (steps.csv)."""

    step: np.ndarray
    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    yaw: np.ndarray       # ENU [rad]
    speed: np.ndarray


@dataclass(frozen=True)
class VType:
    length: float
    width: float
    decel: float


@dataclass(frozen=True)
class LaneSet:
    """Lane centrelines (non-internal) with their widths: ``shapes[k]`` is an (n, 2) array; ``links``:
    lane id -> the lanes its connections lead to (empty: not known)."""

    ids: tuple[str, ...]
    shapes: tuple[np.ndarray, ...]
    widths: np.ndarray
    links: dict[str, frozenset[str]] = field(default_factory=dict)


def read_fcd(path: str | Path, step_length_s: float = 0.1) -> Fcd:
    """SUMO's FCD XML (``.xml`` or ``.xml.gz``) as arrays."""
    import gzip
    cols: dict[str, list] = {k: [] for k in ("t", "vid", "x", "y", "angle", "speed", "accel", "lane", "pos", "vtype")}
    with (gzip.open(path, "rb") if str(path).endswith(".gz") else open(path, "rb")) as fh:
        _parse_fcd(fh, cols)
    arr = {k: np.array(v, dtype=object if k in ("vid", "lane", "vtype") else float) for k, v in cols.items()}
    return Fcd(np.rint(arr["t"] / step_length_s).astype(int), **arr)


def _parse_fcd(fh: io.BufferedIOBase, cols: dict[str, list]) -> None:
    t = 0.0
    for ev, el in ET.iterparse(fh, events=("start", "end")):
        if el.tag == "timestep":
            if ev == "start":
                t = float(el.get("time", "0"))
            else:
                el.clear()
        elif el.tag == "vehicle" and ev == "end":
            cols["t"].append(t)
            cols["vid"].append(el.get("id", ""))
            cols["x"].append(float(el.get("x", "nan")))
            cols["y"].append(float(el.get("y", "nan")))
            cols["angle"].append(float(el.get("angle", "nan")))
            cols["speed"].append(float(el.get("speed", "nan")))
            cols["accel"].append(float(el.get("acceleration", "nan")))
            cols["lane"].append(el.get("lane", ""))
            cols["pos"].append(float(el.get("pos", "nan")))
            cols["vtype"].append(el.get("type", ""))


def read_ego(steps_csv: str | Path, step_length_s: float = 0.1) -> EgoTrack:
    """The ego's centre, heading and speed per row of steps.csv."""
    with open(steps_csv, newline="", encoding="utf-8") as fh:
        rows = list(csv.DictReader(fh))
    col = {k: np.array([float(r[k]) for r in rows]) for k in ("time_s", "x_m", "y_m", "yaw_rad", "speed_mps")}
    return EgoTrack(np.rint(col["time_s"] / step_length_s).astype(int), col["time_s"], col["x_m"], col["y_m"],
                    col["yaw_rad"], col["speed_mps"])


def read_vtypes(route_files: list[str | Path]) -> dict[str, VType]:
    """vType id -> length, width, decel (SUMO's defaults where an attribute is missing)."""
    out: dict[str, VType] = {}
    for f in route_files:
        for el in ET.parse(str(f)).getroot().iter("vType"):
            out[el.get("id", "")] = VType(float(el.get("length", DEFAULT_VTYPE[0])),
                                          float(el.get("width", DEFAULT_VTYPE[1])),
                                          float(el.get("decel", DEFAULT_VTYPE[2])))
    return out


def read_statics(additional_files: list[str | Path]) -> list[tuple[str, object]]:
    """(id, shapely geometry) of every POI (a disc of diameter ``width``, 0.6 m without) and polygon."""
    import shapely
    out: list[tuple[str, object]] = []
    for f in additional_files:
        root = ET.parse(str(f)).getroot()
        for el in root.iter("poi"):
            r = 0.5 * float(el.get("width", "0.6"))
            out.append((el.get("id", ""), shapely.Point(float(el.get("x", "0")), float(el.get("y", "0"))).buffer(
                r, quad_segs=16)))
        for el in root.iter("poly"):
            pts = [tuple(map(float, p.split(","))) for p in el.get("shape", "").split()]
            if len(pts) >= 3:
                out.append((el.get("id", ""), shapely.make_valid(shapely.Polygon(pts))))
            elif len(pts) == 2:
                out.append((el.get("id", ""), shapely.LineString(pts)))
    return out


def lanes_from_net(net: Any, bbox: tuple[float, float, float, float] | None = None) -> LaneSet:
    """The network's non-internal lanes that allow passenger cars (sumolib net), within ``bbox``
    (xmin, ymin, xmax, ymax) when given."""
    ids, shapes, widths, links = [], [], [], {}
    for e in net.getEdges(withInternal=False):
        for ln in e.getLanes():
            if not ln.allows("passenger"):
                continue
            s = np.array([p[:2] for p in ln.getShape()], dtype=float)
            if bbox is not None and (s[:, 0].max() < bbox[0] or s[:, 0].min() > bbox[2] or s[:, 1].max() < bbox[1]
                                     or s[:, 1].min() > bbox[3]):
                continue
            ids.append(ln.getID())
            shapes.append(s)
            widths.append(float(ln.getWidth()))
            links[ln.getID()] = frozenset(c.getToLane().getID() for c in ln.getOutgoing())
    return LaneSet(tuple(ids), tuple(shapes), np.array(widths), links)


# ----------------------------------------------------------------------------- geometry


def front_to_centre(fx: np.ndarray, fy: np.ndarray, angle_deg: np.ndarray,
                    length: np.ndarray | float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """FCD front bumper and navigational angle -> centre x, y and ENU yaw (arrays)."""
    yaw = np.radians(90.0 - np.asarray(angle_deg, dtype=float))
    return fx - 0.5 * length * np.cos(yaw), fy - 0.5 * length * np.sin(yaw), yaw


def corners(cx: npt.ArrayLike, cy: npt.ArrayLike, yaw: npt.ArrayLike, length: npt.ArrayLike,
            width: npt.ArrayLike) -> np.ndarray:
    """(N, 4, 2) corners of oriented rectangles (counter-clockwise)."""
    cx, cy, yaw, length, width = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (cx, cy, yaw, length, width)))
    c, s = np.cos(yaw), np.sin(yaw)
    a = np.stack([0.5 * length, -0.5 * length, -0.5 * length, 0.5 * length], axis=-1)
    b = np.stack([0.5 * width, 0.5 * width, -0.5 * width, -0.5 * width], axis=-1)
    x = cx[..., None] + c[..., None] * a - s[..., None] * b
    y = cy[..., None] + s[..., None] * a + c[..., None] * b
    return np.stack([x, y], axis=-1).reshape(-1, 4, 2)


def _point_segment(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    ab = b - a
    t = np.clip(np.einsum("...i,...i", p - a, ab) / np.maximum(np.einsum("...i,...i", ab, ab), 1e-12), 0.0, 1.0)
    return np.linalg.norm(p - (a + t[..., None] * ab), axis=-1)


def rects_separated(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Whether pairs of rectangles (N, 4, 2) each are apart: the separating-axis test on their edge
    normals (False: they overlap or touch)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    sep = np.zeros(a.shape[0], dtype=bool)
    for poly in (a, b):
        for k in range(2):
            e = poly[:, (k + 1) % 4] - poly[:, k]
            n = np.stack([-e[:, 1], e[:, 0]], axis=-1)
            pa = np.einsum("nki,ni->nk", a, n)
            pb = np.einsum("nki,ni->nk", b, n)
            sep |= (pa.max(axis=1) < pb.min(axis=1)) | (pb.max(axis=1) < pa.min(axis=1))
    return sep


def rect_gap(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Distance [m] between pairs of convex quadrilaterals (N, 4, 2) each; 0 where they overlap
    (:func:`rects_separated`)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    sep = rects_separated(a, b)
    d = np.full(a.shape[0], np.inf)
    for p, q in ((a, b), (b, a)):
        for i in range(4):
            for k in range(4):
                d = np.minimum(d, _point_segment(p[:, i], q[:, k], q[:, (k + 1) % 4]))
    return np.where(sep, d, 0.0)


def _lane_fields(lanes: LaneSet, px: np.ndarray, py: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(lanes, points) distance [m] of each point to each lane's centreline and the lane's heading [rad]
    at the nearest point; inf for points before the lane's start or beyond its end (flat ends)."""
    n = px.size
    p = np.stack([px, py], axis=-1)
    D = np.full((len(lanes.shapes), n), np.inf)
    H = np.zeros((len(lanes.shapes), n))
    for i, shape in enumerate(lanes.shapes):
        for a, b in zip(shape[:-1], shape[1:]):
            d = _point_segment(p, a, b)
            better = d < D[i]
            D[i] = np.where(better, d, D[i])
            H[i] = np.where(better, math.atan2(b[1] - a[1], b[0] - a[0]), H[i])
        if len(shape) >= 2:
            for end, nxt in ((shape[0], shape[1]), (shape[-1], shape[-2])):
                out_dir = end - nxt            # pointing out of the lane at this end
                beyond = (p - end) @ out_dir > 0.0
                at_end = np.isclose(D[i], np.hypot(*(p - end).T))
                D[i] = np.where(beyond & at_end, np.inf, D[i])
    return D, H


def lane_relation(lanes: LaneSet, px: np.ndarray, py: np.ndarray, yaw: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """For points with a heading: ``(in_oncoming, depth)``. ``in_oncoming``: the point lies in a lane
    whose direction there differs from ``yaw`` by more than 90 deg and in no lane of the heading's
    direction; ``depth`` [m]: its distance to the nearest lane of the heading's direction (0 when in
    one; inf when none is near)."""
    D, H = _lane_fields(lanes, px, py)
    same = np.abs((H - yaw + math.pi) % (2 * math.pi) - math.pi) <= 0.5 * math.pi
    inside = D <= 0.5 * lanes.widths[:, None]
    in_same = (inside & same).any(axis=0)
    in_opp = (inside & ~same).any(axis=0)
    depth = np.where(same, np.maximum(D - 0.5 * lanes.widths[:, None], 0.0), np.inf).min(axis=0, initial=np.inf)
    return in_opp & ~in_same, np.where(in_same, 0.0, depth)


def lane_of(lanes: LaneSet, px: np.ndarray, py: np.ndarray, yaw: np.ndarray) -> np.ndarray:
    """The lane of the heading's direction each point lies in (the nearest centreline of those), "" in none."""
    D, H = _lane_fields(lanes, px, py)
    same = np.abs((H - yaw + math.pi) % (2 * math.pi) - math.pi) <= 0.5 * math.pi
    ok = same & (D <= 0.5 * lanes.widths[:, None])
    best = np.where(ok, D, np.inf).argmin(axis=0) if len(lanes.ids) else np.zeros(px.size, dtype=int)
    ids = np.array(lanes.ids + ("",), dtype=object)
    return np.where(ok.any(axis=0), ids[best] if len(lanes.ids) else "", "")


def _edge(lane_id: str) -> str:
    return lane_id.rsplit("_", 1)[0]


def unconnected_entries(lane_seq: np.ndarray, links: dict[str, frozenset[str]], hops: int = 2
                        ) -> list[tuple[int, str, str]]:
    """Where the ego went from one edge to another that the lane it left does not lead to: ``[(row, lane
    left, edge entered), ...]``. ``links``: lane -> the lanes its connections lead to; an edge reached
    through up to ``hops`` connections counts as led to (an edge of 0.2 m between two junction
    halves is over in one step). Rows with no lane (inside a junction) are skipped; a change of lane
    within an edge is no entry."""
    out = []
    last = ""
    for i, lane in enumerate(lane_seq):
        if not lane:
            continue
        if last and _edge(lane) != _edge(last) and links.get(last) is not None:
            reach, front = set(), {last}
            for _ in range(hops):
                front = {nxt for ln in front for nxt in links.get(ln, ())}
                reach |= {_edge(ln) for ln in front}
            if _edge(lane) not in reach:
                out.append((i, last, _edge(lane)))
        last = lane
    return out


# ----------------------------------------------------------------------------- per-step tests


def body_in_oncoming(lanes: LaneSet, x: np.ndarray, y: np.ndarray, yaw: np.ndarray, length_m: float,
                     width_m: float) -> tuple[np.ndarray, np.ndarray]:
    """For ego centre poses (S,): ``(centre_opp, intrusion)``: the centre lies in an oncoming lane
    (:func:`lane_relation`), and how deep [m] the body's deepest corner lies in one, measured from the
    nearest lane of the heading's direction (0 with none near). The body is in an oncoming lane when
    ``intrusion >= IN_LANE_M``."""
    x, y, yaw = (np.atleast_1d(np.asarray(v, dtype=float)) for v in (x, y, yaw))
    ec = corners(x, y, yaw, length_m, width_m)
    S = x.size
    opp, depth = lane_relation(lanes, np.concatenate([x, ec[:, :, 0].ravel()]),
                               np.concatenate([y, ec[:, :, 1].ravel()]), np.concatenate([yaw, np.repeat(yaw, 4)]))
    corner_depth = np.where(opp[S:], depth[S:], 0.0).reshape(S, 4)
    corner_depth[~np.isfinite(corner_depth)] = 0.0
    return opp[:S], (corner_depth.max(axis=1) if S else np.zeros(0))


def standing_in_front(ex: npt.ArrayLike, ey: npt.ArrayLike, eyaw: npt.ArrayLike, cx: np.ndarray, cy: np.ndarray,
                      oyaw: np.ndarray, speed: np.ndarray) -> np.ndarray:
    """Which vehicles (centres ``cx, cy``, ENU yaw, speed; the ego's centre and yaw at the same step,
    broadcast) head against the ego (more than 90 deg apart), stand (slower than :data:`STOPPED_MPS`)
    and have their centre ahead of the ego's and within :data:`STANDOFF_LATERAL_M` of its axis. A
    head-on standoff step adds: their rectangle within :data:`STANDOFF_RANGE_M` of the ego's
    (:func:`rect_gap`) and the ego's body in an oncoming lane (:func:`body_in_oncoming`)."""
    ex, ey, eyaw = (np.asarray(v, dtype=float) for v in (ex, ey, eyaw))
    rel = np.abs((oyaw - eyaw + math.pi) % (2 * math.pi) - math.pi)
    ux, uy = np.cos(eyaw), np.sin(eyaw)
    lon = (cx - ex) * ux + (cy - ey) * uy
    lat = -(cx - ex) * uy + (cy - ey) * ux
    return (rel > 0.5 * math.pi) & (speed < STOPPED_MPS) & (lon > 0) & (np.abs(lat) < STANDOFF_LATERAL_M)


def standoff_count(lengths_s: list[float]) -> int:
    """How many spells of standoff steps (their lengths [s]: steps times the step length) last longer than
    :data:`STANDOFF_S` (30 steps of 0.1 s are 3 s, not more, whatever the rounding of 30 x 0.1)."""
    return int(sum(x > STANDOFF_S + 1e-9 for x in lengths_s))


def braking_at_limit(accel: np.ndarray, decel: np.ndarray) -> np.ndarray:
    """Which vehicles brake at their deceleration limit: acceleration [m/s^2] at most ``-decel`` (their
    vType's) plus :data:`HARD_BRAKE_SLACK_MPS2` (harder braking, up to their emergencyDecel, counts too)."""
    return np.asarray(accel, dtype=float) <= -np.asarray(decel, dtype=float) + HARD_BRAKE_SLACK_MPS2


def ego_in_path(ego_corners: np.ndarray, cx: np.ndarray, cy: np.ndarray, oyaw: np.ndarray, length: np.ndarray,
                width: np.ndarray) -> np.ndarray:
    """Whether the ego's rectangle (corners (N, 4, 2), one per vehicle) overlaps the strip each vehicle
    (centre, ENU yaw, length, width) is about to drive through: from its front bumper
    :data:`HARD_BRAKE_RANGE_M` straight ahead, its width plus :data:`PATH_MARGIN_M` either side. The strip
    is straight: on a bend of radius R its far end lies ``30^2 / (2 R)`` off the lane's centre (3 m at
    R = 150 m), so there a vehicle braking for the ego farther than about ``sqrt(2 R x 2.1 m)`` ahead (the
    strip's and the ego's half widths; 25 m at R = 150 m) is not counted."""
    cx, cy, oyaw, length, width = np.broadcast_arrays(*(np.atleast_1d(np.asarray(v, dtype=float))
                                                        for v in (cx, cy, oyaw, length, width)))
    reach = 0.5 * length + 0.5 * HARD_BRAKE_RANGE_M       # centre to the strip's middle
    strip = corners(cx + reach * np.cos(oyaw), cy + reach * np.sin(oyaw), oyaw, HARD_BRAKE_RANGE_M,
                    width + 2.0 * PATH_MARGIN_M)
    return ~rects_separated(np.asarray(ego_corners, dtype=float).reshape(-1, 4, 2), strip)


# ----------------------------------------------------------------------------- the judgement


def _spells(steps: np.ndarray) -> list[tuple[int, int]]:
    """Runs of consecutive step numbers: [(first, last), ...]."""
    if steps.size == 0:
        return []
    s = np.unique(steps)
    cut = np.flatnonzero(np.diff(s) > 1)
    starts = np.concatenate([[s[0]], s[cut + 1]])
    ends = np.concatenate([s[cut], [s[-1]]])
    return list(zip(starts.tolist(), ends.tolist()))


def along(line: np.ndarray, px: np.ndarray, py: np.ndarray) -> np.ndarray:
    """Arc length [m] along the polyline ``line`` (n, 2) of the points' nearest points on it."""
    p = np.stack([np.asarray(px, float), np.asarray(py, float)], axis=-1)
    best = np.full(p.shape[0], np.inf)
    s_out = np.zeros(p.shape[0])
    s0 = 0.0
    for a, b in zip(line[:-1], line[1:]):
        ab = b - a
        L = float(np.hypot(*ab))
        t = np.clip(((p - a) @ ab) / max(L * L, 1e-12), 0.0, 1.0)
        d = np.hypot(*(p - (a + t[:, None] * ab)).T)
        better = d < best
        best = np.where(better, d, best)
        s_out = np.where(better, s0 + t * L, s_out)
        s0 += L
    return s_out


def judge(fcd: Fcd, ego: EgoTrack, vtypes: dict[str, VType], lanes: LaneSet, statics: list | None = None,
          ego_id: str = "ego", ego_length_m: float = 4.5, ego_width_m: float = 1.8,
          step_length_s: float = 0.1, ref_line: np.ndarray | None = None,
          allowed: list[tuple[float, float]] | None = None) -> dict:
    """The interaction measures of one run (module docstring) as a flat dict. With ``ref_line`` (the
    ego's lane, (n, 2)) and ``allowed`` (stretches along it where its own lanes are blocked, from, to [m]),
    also ``wrong_way_excess_m``: the wrong-way metres driven with the centre outside every allowed
    stretch widened by :data:`WRONG_WAY_ALLOWANCE_M` on either side (a bottleneck's length plus
    about 20 m, issue 27)."""
    import shapely
    dt = step_length_s
    out: dict = {}
    ec = corners(ego.x, ego.y, ego.yaw, ego_length_m, ego_width_m)            # (S, 4, 2)
    # lanes: the centre (wrong way) and the corners (how deep the body is in an oncoming lane)
    S = ego.x.size
    centre_opp, intrusion = body_in_oncoming(lanes, ego.x, ego.y, ego.yaw, ego_length_m, ego_width_m)
    in_lane = intrusion >= IN_LANE_M
    moved = np.concatenate([[0.0], np.hypot(np.diff(ego.x), np.diff(ego.y))]) if S else np.zeros(0)
    out["wrong_way_m"] = float(moved[centre_opp].sum())
    bad = unconnected_entries(lane_of(lanes, ego.x, ego.y, ego.yaw), lanes.links) if lanes.links else []
    out["unconnected_entries"] = [f"{a}->{b}@{ego.t[i]:.1f}" for i, a, b in bad]
    if ref_line is not None:
        s_ego = along(ref_line, ego.x, ego.y)
        ok = np.zeros(S, dtype=bool)
        for lo, hi in allowed or []:
            ok |= (s_ego >= lo - WRONG_WAY_ALLOWANCE_M) & (s_ego <= hi + WRONG_WAY_ALLOWANCE_M)
        out["wrong_way_excess_m"] = float(moved[centre_opp & ~ok].sum())
    out["in_oncoming_s"] = float(in_lane.sum() * dt)
    out["max_intrusion_m"] = float(intrusion.max()) if S else 0.0
    # other vehicles at the ego's steps
    idx = {int(s): i for i, s in enumerate(ego.step)}
    rows = np.array([idx.get(int(s), -1) for s in fcd.step]) if len(fcd) else np.zeros(0, dtype=int)
    keep = (rows >= 0) & (fcd.vid != ego_id)
    f = fcd.select(keep)
    r = rows[keep]
    dims = np.array([(vt.length, vt.width, vt.decel) for vt in
                     (vtypes.get(str(t), VType(*DEFAULT_VTYPE)) for t in f.vtype)]).reshape(-1, 3)
    cx, cy, oyaw = front_to_centre(f.x, f.y, f.angle, dims[:, 0])
    near = np.hypot(cx - ego.x[r], cy - ego.y[r]) <= NEAR_M
    max_speed: dict[str, float] = {}
    for v, sp in zip(fcd.vid, fcd.speed):
        max_speed[v] = max(max_speed.get(v, 0.0), float(sp))
    static_v = np.array([max_speed.get(v, 0.0) < STOPPED_MPS for v in f.vid], dtype=bool)
    gap = np.full(len(f), np.inf)
    if near.any():
        oc = corners(cx[near], cy[near], oyaw[near], dims[near, 0], dims[near, 1])
        gap[near] = rect_gap(ec[r[near]], oc)
    hit = gap <= 0.0
    out["contacts_moving"] = sorted({str(v) for v in f.vid[hit & ~static_v]})
    out["contacts_static"] = sorted({str(v) for v in f.vid[hit & static_v]})
    out["min_gap_moving_m"] = float(gap[~static_v].min()) if (~static_v).any() else math.inf
    if statics:
        ego_polys = shapely.polygons(ec)
        hits = set()
        for sid, geom in statics:
            d = shapely.distance(ego_polys, geom)
            if (d <= 0.0).any():
                hits.add(sid)
        out["contacts_static"] = sorted(set(out["contacts_static"]) | hits)
    # head-on standoffs: an opposing vehicle standing in front of the ego while the ego is in an oncoming lane
    rel = np.abs((oyaw - ego.yaw[r] + math.pi) % (2 * math.pi) - math.pi)
    opposing = rel > 0.5 * math.pi
    facing = standing_in_front(ego.x[r], ego.y[r], ego.yaw[r], cx, cy, oyaw, f.speed) & ~static_v \
        & (gap <= STANDOFF_RANGE_M) & in_lane[r] if len(f) else np.zeros(0, dtype=bool)
    spells = _spells(ego.step[np.unique(r[facing])]) if facing.any() else []
    lengths = [(b - a + 1) * dt for a, b in spells]
    out["standoff_s"] = float(len(np.unique(r[facing])) * dt) if facing.any() else 0.0
    out["standoffs"] = standoff_count(lengths)
    out["max_standoff_s"] = float(max(lengths, default=0.0))
    out["min_standoff_gap_m"] = float(gap[facing].min()) if facing.any() else math.inf
    # hard braking near the ego
    hard = ~static_v & braking_at_limit(f.accel, dims[:, 2]) & (gap <= HARD_BRAKE_RANGE_M)
    out["hard_brakers"] = sorted({str(v) for v in f.vid[hard]})
    out["hard_brakers_oncoming"] = sorted({str(v) for v in f.vid[hard & opposing]})
    by_ego = np.zeros(len(f), dtype=bool)
    if hard.any():
        by_ego[hard] = ego_in_path(ec[r[hard]], cx[hard], cy[hard], oyaw[hard], dims[hard, 0], dims[hard, 1])
    out["hard_brakers_by_ego"] = sorted({str(v) for v in f.vid[by_ego]})
    return out


# ----------------------------------------------------------------------------- polite pass


@dataclass(frozen=True)
class Oncoming:
    """An oncoming vehicle as the flow would bring it without the ego: at time ``t0`` its front
    bumper at ``s0`` along the ego's lane (decreasing as it drives), speed ``v`` [m/s], body ``length``,
    its vType's ``decel`` (comfortable braking) [m/s^2] and ``min_gap`` [m] (SUMO's defaults). With
    ``track`` (times, fronts along the ego's lane, speeds: its FCD rows, in time order) it is where the
    track has it; else it drives on at ``v``."""

    t0: float
    s0: float
    v: float
    length: float = 4.5
    decel: float = 4.5
    min_gap: float = 2.5
    track: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None

    def time_at(self, s: float) -> float:
        """When [s] its front reaches ``s`` [m] (before its first row: back along ``v``)."""
        if self.track is None or s >= self.s0:
            return self.t0 + (self.s0 - s) / self.v
        t, ss, _ = self.track
        i = int(np.searchsorted(-ss, -s))        # the first row at or past s
        if i >= len(ss):
            return math.inf                      # not there before the track ends
        if i == 0 or ss[i - 1] == ss[i]:
            return float(t[i])
        u = (ss[i - 1] - s) / (ss[i - 1] - ss[i])
        return float(t[i - 1] + u * (t[i] - t[i - 1]))

    def speed_at(self, s: float) -> float:
        """Its speed [m/s] where its front is at ``s`` [m]."""
        if self.track is None or s >= self.s0:
            return self.v
        _, ss, v = self.track
        i = min(int(np.searchsorted(-ss, -s)), len(ss) - 1)
        return float(v[i])


@dataclass(frozen=True)
class Bottleneck:
    """A bottleneck that needs the oncoming lane: ``from_m``..``to_m`` along the ego's lane and the
    least free width [m] of the road beside its obstacles (inf: not known)."""

    from_m: float
    to_m: float
    free_m: float = math.inf


PASS_SPEED_MPS = 5.0     # the speed the ego passes a blockage at, from a stand [m/s]
NARROW_MPS = 2.0         # ... where the road beside it leaves less than NARROW_M either side of the ego [m/s]
NARROW_M = 1.25          # [m]
CRUISE_MPS = 10.0        # nominal speed between bottlenecks [m/s]
WAIT_GAP_M = 6.0         # the ego waits with its front this far behind a bottleneck's first obstacle [m]
PULL_IN_M = 5.0          # and is back wholly in its own lane with its rear this far past the last one [m]


def pass_time(dist_m: float, accel_mps2: float, speed_mps: float) -> float:
    """Time [s] to drive ``dist_m`` from a stand, accelerating at ``accel_mps2`` up to ``speed_mps``."""
    ramp = speed_mps * speed_mps / (2.0 * accel_mps2)
    if dist_m <= ramp:
        return math.sqrt(2.0 * dist_m / accel_mps2)
    return speed_mps / accel_mps2 + (dist_m - ramp) / speed_mps


def polite_pass(oncoming: list[Oncoming], bottlenecks: list[Bottleneck | tuple[float, float]], ego_s0: float,
                end_s: float, ego_length_m: float = 4.5, ego_width_m: float = 1.8,
                ego_accel_mps2: float = 2.5) -> tuple[bool, list[dict]]:
    """Whether a pass exists at every bottleneck (along the ego's lane, those that need the oncoming lane,
    in order) that no oncoming vehicle has to brake for: a kinematic pass from a stand.

    The ego stands with its front :data:`WAIT_GAP_M` before the bottleneck (room to swing out round its
    first obstacle) and drives, from a stand at its vType's acceleration up to :data:`PASS_SPEED_MPS`
    (:data:`NARROW_MPS` where the free width beside the obstacles leaves less than :data:`NARROW_M` either
    side of its body: the local planner creeps past a stopped car or a van standing well into the lane,
    a parked row from a stand it passes at about 4-4.5 m/s on average, about this model's), until its rear
    is :data:`PULL_IN_M` past the last obstacle, back in its own lane: ``T`` = :func:`pass_time`. Its body
    is taken to be in the oncoming lane all that time. It may leave at ``t`` when every oncoming vehicle
    (where its FCD track has it, :meth:`Oncoming.time_at`) either has its rear past the ego's front at ``t`` or, at
    ``t + T``, still has its front its way to a stop at its ``decel`` plus its ``min_gap`` beyond the ego's
    front (so it need not brake at all: the gap shrinks all through the pass, least at its end). From the
    time the ego can first be at its wait (:data:`CRUISE_MPS` from ``ego_s0``, or ``T`` after it left the
    wait of the previous bottleneck and on at CRUISE_MPS), the earliest such ``t`` with ``t + T <= end_s``
    is taken. A car that comes to a gap rolling needs less; a pass that exists from a stand exists.
    Returns ``(every bottleneck has one, [per bottleneck: need_s (T), longest_window_s (the longest spell
    of times it may leave), pass_at_s or None])``."""
    ready = 0.0
    s_prev = ego_s0
    ok = True
    info = []
    for bn in bottlenecks:
        b = bn if isinstance(bn, Bottleneck) else Bottleneck(*bn)
        w, e = b.from_m - WAIT_GAP_M, b.to_m + PULL_IN_M + ego_length_m
        narrow = 0.5 * (b.free_m - ego_width_m) < NARROW_M
        T = pass_time(e - w, ego_accel_mps2, NARROW_MPS if narrow else PASS_SPEED_MPS)
        ready += max(w - s_prev, 0.0) / CRUISE_MPS
        busy = []
        for o in oncoming:
            if o.v <= 0:
                continue
            gone = o.time_at(w - o.length)                      # its rear past the ego's front at the wait
            # leaving later, it would have to brake (its speed where it is then)
            u = o.speed_at(e + o.v * o.v / (2.0 * o.decel) + o.min_gap)
            late = o.time_at(e + u * u / (2.0 * o.decel) + o.min_gap) - T
            if gone > late:
                busy.append((late, gone))
        busy.sort()
        free, t = [], ready
        for lo, hi in busy:
            if lo > t:
                free.append((t, lo))
            t = max(t, hi)
        free.append((t, math.inf))
        last = end_s - T                                         # the pass over by the scenario's end
        spans = [(a, min(z, last)) for a, z in free if min(z, last) >= a]
        longest = max((z - a for a, z in spans), default=0.0)
        at = spans[0][0] if spans else None
        info.append({"from_m": b.from_m, "to_m": b.to_m, "free_m": round(b.free_m, 2), "narrow": bool(narrow),
                     "need_s": round(T, 2), "longest_window_s": round(min(longest, 1e6), 2),
                     "pass_at_s": None if at is None else round(at, 2)})
        if at is None:
            ok = False
            break
        ready = at + T
        s_prev = e
    return ok, info
