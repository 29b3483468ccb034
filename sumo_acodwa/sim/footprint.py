"""SUMO's traffic brakes for the ego's whole body, not only for the lane its front bumper maps to.

SUMO places a ``moveToXY``'d vehicle on one lane (the one its front bumper maps to) and its
car-following model sees it only there. An ego that stands or squeezes diagonally across the
centre line, front in its own lane and rear 1-2 m over the line, is invisible to the oncoming
cars whose lane its rear covers: they drive into it at full speed (docs/results.md sections 0
and 4: every contact with traffic in the passable-field benchmark was of this kind). A driver
would see a car standing across their lane and stop.

:class:`FootprintLeader` gives SUMO's drivers that sight: every step it samples the ego's
rectangle (its outline every 0.5 m and its centre), maps each point to the lane SUMO
finds for it (``simulation.convertRoad``), and keeps the points that lie inside the band a
vehicle driving on that lane's centre sweeps (half a car's width plus :data:`BAND_MARGIN_M`
from the centre line). On every such lane, a vehicle behind the nearest covered point (on the
lane itself, or on a lane leading into it) gets the speed from which it can still stop before
that point at its own deceleration, less its minimum gap and :data:`HOLD_EXTRA_M`:
``setSpeed(sqrt(2 b (gap - minGap - 3 m)))``. SUMO's speed mode still bounds the command by the
vehicle's own car-following and deceleration, so it only ever slows the car
down, never harder than the car can brake. The hold is released (``setSpeed(-1)``) as soon as
the ego's body leaves that lane. ``run.traffic_sees_footprint = false`` switches it off (a
vehicle the user's script commands by ``setSpeed`` would otherwise lose its speed).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

#: a point of the ego counts as in a lane when it is within half a car's width plus this of the
#: lane's centre line (where a car driving on that lane sweeps) [m]
BAND_MARGIN_M = 0.3
#: the held vehicle stops this much further from the ego's body than its own minimum gap, as a
#: driver keeps clear of a car manoeuvring across their lane (room for it to pull out) [m]
HOLD_EXTRA_M = 3.0
#: width assumed for the vehicles on a lane when the band is computed [m]
CAR_WIDTH_M = 1.8
#: spacing of the sampled points along the ego's outline [m]
SAMPLE_SPACING_M = 0.5


def footprint_points(x: float, y: float, yaw: float, length: float, width: float,
                     spacing_m: float = SAMPLE_SPACING_M) -> np.ndarray:
    """Points (k, 2) along the outline of the ego's rectangle at a centre pose, at most
    ``spacing_m`` apart (the corners included), and its centre."""
    nl, nw = max(1, math.ceil(length / spacing_m)), max(1, math.ceil(width / spacing_m))
    u = np.linspace(-0.5, 0.5, nl + 1)[:-1] * length        # along the length, corners included
    v = np.linspace(-0.5, 0.5, nw + 1)[:-1] * width
    hl, hw = 0.5 * length, 0.5 * width
    lx = np.concatenate([u, np.full(nw, hl), -u, np.full(nw, -hl), [0.0]])
    ly = np.concatenate([np.full(nl, -hw), v, np.full(nl, hw), -v, [0.0]])
    c, s = math.cos(yaw), math.sin(yaw)
    return np.stack([x + lx * c - ly * s, y + lx * s + ly * c], axis=1)


class FootprintLeader:
    """Holds the SUMO vehicles that would drive into the ego's body on a lane SUMO does not put
    it on (module doc); one per ego, :meth:`update` once per step after the ego's command."""

    def __init__(self, conn: Any, error: Any, ego_id: str, net: Any, length: float, width: float,
                 egos: set[str] | None = None) -> None:
        """``net``: the sumolib network (lanes leading into a lane); ``egos``: the vehicles the
        planner drives (never held: their speed is the planner's)."""
        self.c, self.error, self.ego_id, self.net = conn, error, ego_id, net
        self.length, self.width = length, width
        self.egos = egos if egos is not None else {ego_id}
        self.dt_s = float(conn.simulation.getDeltaT())
        self.held: dict[str, float] = {}   # vehicle id -> the speed it is held to [m/s]
        self.events = 0                      # steps in which some vehicle was held

    def covered(self, x: float, y: float, yaw: float) -> dict[str, float]:
        """Lane id -> the lane position [m] of the first point of the ego's body in that lane's band."""
        out: dict[str, float] = {}
        band = 0.5 * CAR_WIDTH_M + BAND_MARGIN_M
        for px, py in footprint_points(x, y, yaw, self.length, self.width):
            try:
                edge, pos, idx = self.c.simulation.convertRoad(float(px), float(py), False, "passenger")
                cx, cy = self.c.simulation.convert2D(edge, pos, idx)
            except self.error:
                continue
            if math.hypot(px - cx, py - cy) > band:
                continue
            lane = f"{edge}_{idx}"
            out[lane] = min(out.get(lane, math.inf), float(pos))
        return out

    def _behind(self, lane: str, pos: float) -> list[tuple[str, float]]:
        """The vehicles behind ``pos`` on ``lane`` and on the lanes leading into it: (id, gap [m]
        from their front bumper to ``pos``)."""
        found = []
        for vid in self.c.lane.getLastStepVehicleIDs(lane):
            p = float(self.c.vehicle.getLanePosition(vid))
            if p < pos:
                found.append((vid, pos - p))
        try:
            incoming = self.net.getLane(lane).getIncoming()
        except Exception:  # noqa: BLE001 - an internal lane sumolib does not know
            incoming = []
        for up in incoming:
            up_len = float(up.getLength())
            for vid in self.c.lane.getLastStepVehicleIDs(up.getID()):
                found.append((vid, pos + up_len - float(self.c.vehicle.getLanePosition(vid))))
        return found

    def update(self, x: float, y: float, yaw: float) -> int:
        """Hold the vehicles that would reach the ego's body at the centre pose (x, y, yaw) [m, rad]
        (where the ego stands after the next simulation step), release the others; how many are held.
        A vehicle is held only while the hold binds (it would otherwise be faster than the speed
        from which it stops before the ego's body within the next step); on the lane SUMO maps the
        ego to, SUMO's own car-following is stricter than the hold, which then never binds."""
        veh = self.c.vehicle
        want: dict[str, float] = {}
        for lane, pos in self.covered(x, y, yaw).items():
            for vid, gap in self._behind(lane, pos):
                if vid in self.egos:
                    continue
                free = gap - float(veh.getMinGap(vid)) - HOLD_EXTRA_M
                v_safe = math.sqrt(2.0 * float(veh.getDecel(vid)) * max(free, 0.0))
                if v_safe < float(veh.getSpeed(vid)) + float(veh.getAccel(vid)) * self.dt_s:
                    want[vid] = min(want.get(vid, math.inf), v_safe)
        for vid in list(self.held):
            if vid not in want:
                self._set(vid, -1.0)
                del self.held[vid]
        for vid, v in want.items():
            self._set(vid, v)
            self.held[vid] = v
        self.events += bool(want)
        return len(want)

    def release(self) -> None:
        """Give every held vehicle back to SUMO's own driving."""
        for vid in self.held:
            self._set(vid, -1.0)
        self.held.clear()

    def _set(self, vid: str, v: float) -> None:
        try:
            self.c.vehicle.setSpeed(vid, v)
        except self.error:
            pass   # the vehicle has left
