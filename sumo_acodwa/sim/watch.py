"""How the ego and the traffic around it meet, read from SUMO once per step: :class:`Watch`.

The run's own measure of what ``metrics/interaction.py`` judges afterwards from SUMO's FCD
output, with the same tests and thresholds (docs/outputs.md, summary.csv):

- a **standoff step**: a vehicle heading against the ego stands in front of it
  (:func:`~sumo_acodwa.metrics.interaction.standing_in_front`), its rectangle within
  ``STANDOFF_RANGE_M`` of the ego's, while the ego's body lies ``IN_LANE_M`` or more inside an
  oncoming lane (:func:`~sumo_acodwa.metrics.interaction.body_in_oncoming`, on the network's lanes
  near the ego);
- **hard brakers because of the ego**: vehicles braking at their vType's deceleration limit
  (:func:`~sumo_acodwa.metrics.interaction.braking_at_limit`, ``vehicle.getDecel``) while the
  ego's body lies in the strip they are about to drive through
  (:func:`~sumo_acodwa.metrics.interaction.ego_in_path`);
- an **unconnected entry**: the ego's lane (SUMO's ``getLaneID``, kept only where it is a normal
  lane whose direction at the ego's centre is within 90 deg of its heading: SUMO also maps a car
  passing through an oncoming lane onto that lane) changes to one of another edge that the lane
  left does not lead to over the network's connections
  (:func:`~sumo_acodwa.metrics.interaction.unconnected_entries`).

What it reads: the ego's context subscription (the vehicles ``sim/scene.py`` reads: position,
angle, speed, size, acceleration; read again, no new query), the scene's stopped and parked
vehicles (never counted, as the FCD judge skips vehicles that never move), and once per
vehicle its deceleration (``vehicle.getDecel``). The exact geometry runs only for the vehicles
that pass the cheap tests first (standing against the ego in front of it, or braking at their
limit), so a step without such a vehicle costs the reading and a few array operations.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
import numpy.typing as npt

from sumo_acodwa.metrics import interaction as ia
from sumo_acodwa.sim.scene import (
    VAR_ACCELERATION,
    VAR_ANGLE,
    VAR_LENGTH,
    VAR_POSITION,
    VAR_SPEED,
    VAR_WIDTH,
    Scene,
)

#: the network's lanes within this of the ego's centre are the ones its body is judged against [m]
#: (the FCD judge takes every lane within 50 m of the ego's path; a lane that decides it lies
#: within a lane width or two of the body)
LANES_NEAR_M = 20.0

_LANES: dict[int, tuple[Any, ia.LaneSet, np.ndarray]] = {}


def network_lanes(net: Any) -> tuple[ia.LaneSet, np.ndarray]:
    """The passenger lanes of a sumolib network (:func:`~sumo_acodwa.metrics.interaction.lanes_from_net`)
    and their bounding boxes ``(n, 4)`` (x0, y0, x1, y1) grown by half their width; read once per network."""
    hit = _LANES.get(id(net))
    if hit is None or hit[0] is not net:
        lanes = ia.lanes_from_net(net)
        boxes = np.array([(s[:, 0].min() - 0.5 * w, s[:, 1].min() - 0.5 * w, s[:, 0].max() + 0.5 * w,
                           s[:, 1].max() + 0.5 * w) for s, w in zip(lanes.shapes, lanes.widths)]).reshape(-1, 4)
        hit = _LANES[id(net)] = (net, lanes, boxes)
    return hit[1], hit[2]


def _half_diagonal(length: npt.ArrayLike, width: npt.ArrayLike) -> np.ndarray:
    """Half the diagonal [m] of rectangles: no point of one lies farther from its centre."""
    return 0.5 * np.hypot(length, width)


@dataclass(frozen=True)
class Seen:
    """One step of :meth:`Watch.observe`: ``standoff`` the step is a standoff step; ``hard_brakers`` the
    vehicles braking at their limit because of the ego; ``entry`` an unconnected entry (``lane->edge``)
    or ""."""

    standoff: bool = False
    hard_brakers: tuple[str, ...] = ()
    entry: str = ""


class Watch:
    """The interaction of one ego with the traffic, one :meth:`observe` per step (module doc)."""

    def __init__(self, scene: Scene, net: Any) -> None:
        """``scene``: the ego's scene (its connection, context subscription and static vehicles); ``net``:
        the network (sumolib, the agent's shared one)."""
        self.scene = scene
        self.lanes, self._boxes = network_lanes(net)
        self._index = {lid: k for k, lid in enumerate(self.lanes.ids)}
        self._decel: dict[str, float] = {}
        self._last_lane = ""

    def _decel_of(self, vid: str) -> float:
        d = self._decel.get(vid)
        if d is None:
            try:
                d = float(self.scene.c.vehicle.getDecel(vid))
            except self.scene.b.error:
                d = ia.DEFAULT_VTYPE[2]
            self._decel[vid] = d
        return d

    def _near_lanes(self, x: float, y: float) -> ia.LaneSet:
        b, r = self._boxes, LANES_NEAR_M
        k = np.flatnonzero((b[:, 0] <= x + r) & (b[:, 2] >= x - r) & (b[:, 1] <= y + r) & (b[:, 3] >= y - r))
        L = self.lanes
        return ia.LaneSet(tuple(L.ids[i] for i in k), tuple(L.shapes[i] for i in k), L.widths[k])

    def _own_lane(self, lane_id: str, x: float, y: float, yaw: float) -> str:
        """SUMO's lane of the ego where it is a normal passenger lane running the ego's way there, else ""."""
        k = self._index.get(lane_id)
        if k is None:
            return ""
        shape = self.lanes.shapes[k]
        a, b = shape[:-1], shape[1:]
        d = ia._point_segment(np.array([x, y]), a, b)           # to each segment
        i = int(np.argmin(d))
        rel = abs((math.atan2(b[i, 1] - a[i, 1], b[i, 0] - a[i, 0]) - yaw + math.pi) % (2 * math.pi) - math.pi)
        return lane_id if rel <= 0.5 * math.pi else ""

    def _entry(self, lane: str) -> str:
        if not lane:
            return ""
        last, self._last_lane = self._last_lane, lane
        if not last:
            return ""
        bad = ia.unconnected_entries(np.array([last, lane], dtype=object), self.lanes.links)
        return f"{bad[0][1]}->{bad[0][2]}" if bad else ""

    def observe(self, x: float, y: float, yaw: float, lane_id: str) -> Seen:
        """The step SUMO has just made, with the ego's centre and ENU yaw [rad] and the lane SUMO has it on."""
        sc = self.scene
        entry = self._entry(self._own_lane(lane_id, x, y, yaw))
        res = sc.context()
        skip = sc.static_vehicles.keys() | sc.off_road_stopped
        # only a vehicle that stands or brakes can be either (most steps have none)
        ids = [v for v, w in res.items() if (w[VAR_SPEED] < ia.STOPPED_MPS or w[VAR_ACCELERATION] < 0.0)
               and v != sc.ego_id and v not in skip]
        if not ids:
            return Seen(entry=entry)
        var = [res[v] for v in ids]
        fx = np.array([w[VAR_POSITION][0] for w in var])
        fy = np.array([w[VAR_POSITION][1] for w in var])
        length = np.array([float(w[VAR_LENGTH]) for w in var])
        width = np.array([float(w[VAR_WIDTH]) for w in var])
        speed = np.array([float(w[VAR_SPEED]) for w in var])
        accel = np.array([float(w[VAR_ACCELERATION]) for w in var])
        cx, cy, oyaw = ia.front_to_centre(fx, fy, np.array([float(w[VAR_ANGLE]) for w in var]), length)
        dist = np.hypot(cx - x, cy - y)
        standoff = False
        front = np.flatnonzero(ia.standing_in_front(x, y, yaw, cx, cy, oyaw, speed)
                               & (dist <= ia.STANDOFF_RANGE_M + _half_diagonal(sc.length, sc.width)
                                  + _half_diagonal(length, width)))      # a bound of the exact gap below
        ego = None
        if front.size:
            ego = ia.corners(x, y, yaw, sc.length, sc.width)
            gap = ia.rect_gap(np.repeat(ego, front.size, axis=0), ia.corners(cx[front], cy[front], oyaw[front],
                                                                             length[front], width[front]))
            if (gap <= ia.STANDOFF_RANGE_M).any():
                _, depth = ia.body_in_oncoming(self._near_lanes(x, y), np.array([x]), np.array([y]), np.array([yaw]),
                                               sc.length, sc.width)
                standoff = bool(depth[0] >= ia.IN_LANE_M)
        brakers: tuple[str, ...] = ()
        # the ego can lie in a vehicle's strip only ahead of its centre and within the strip's reach (bounds)
        ahead = (x - cx) * np.cos(oyaw) + (y - cy) * np.sin(oyaw) > -_half_diagonal(sc.length, sc.width)
        reach = 0.5 * length + ia.HARD_BRAKE_RANGE_M + 0.5 * width + ia.PATH_MARGIN_M + _half_diagonal(sc.length,
                                                                                                      sc.width)
        cand = np.flatnonzero((accel < 0.0) & ahead & (dist <= reach))
        if cand.size:
            decel = np.array([self._decel_of(ids[i]) for i in cand])
            hard = cand[ia.braking_at_limit(accel[cand], decel)]
            if hard.size:
                ego = ia.corners(x, y, yaw, sc.length, sc.width) if ego is None else ego
                hit = ia.ego_in_path(np.repeat(ego, hard.size, axis=0), cx[hard], cy[hard], oyaw[hard], length[hard],
                                     width[hard])
                brakers = tuple(ids[i] for i in hard[hit])
        return Seen(standoff, brakers, entry)
