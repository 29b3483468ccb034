"""Waiting in a queue: the ego standing behind a vehicle that stands in its way, heading its way.

A car at a red light or behind a stopped car has a queue behind it; the cars in the queue stand for as
long as the queue does, often longer than the recovery's ``stall_s`` and the run's ``stuck_time_s``.
That is no stall: there is nothing to replan round or back away from, and a manoeuvre out of the
queue (into the next lane, against the traffic waiting there) is what a driver does not do. So a car
that stands with a vehicle of the traffic (not a parked or stopped one: those are static obstacles)
standing just ahead on its route, heading the same way, **waits in the queue**: the wait reason is
``queue:<vehicle>`` (steps.csv ``wait``), the recovery does not count the time as stalled and the run's
stuck clock counts it as progress, up to ``recovery.queue_wait_max_s`` in all; beyond it the car is
stalled as any other and the recovery takes over (a queue that does not move for that long stands
behind a car that will not move).
"""

from __future__ import annotations

import math

import numpy as np

from sumo_acodwa.geometry import ShapeSet, rect_dims
from sumo_acodwa.planning.oncoming import along_route
from sumo_acodwa.planning.recovery import STILL_MPS, standing
from sumo_acodwa.planning.route import Route
from sumo_acodwa.planning.world import EgoState

#: the leader heads the route's way: the cosine of its heading against the route's tangent [-]
SAME_WAY_COS = 0.7


def queue_leader(route: Route, s_ego: float, ego: EgoState, moving: ShapeSet, gap_m: float) -> str:
    """The id of the vehicle of ``moving`` the ego, standing at route arc length ``s_ego`` [m], queues
    behind (module doc), or "": one standing, heading the route's way, its centre within the ego's
    width of the route, and its rear within ``gap_m`` [m] of the ego's front."""
    if abs(ego.v) > STILL_MPS or not moving.n:
        return ""
    reach = ego.length + gap_m + 2.0 * float(moving.radius.max())
    near = standing(moving) & moving.near((ego.x, ego.y), reach)
    if not near.any():
        return ""
    idx = np.flatnonzero(near)
    dims = rect_dims(moving.subset(near))          # a standing vehicle's heading is its body's, not its velocity's
    s_k, d_k, cos_k = along_route(route, moving.centre[idx], dims[:, 0], s_ego, s_ego + reach)
    front = s_ego + 0.5 * ego.length
    rear = s_k - 0.5 * dims[:, 1]
    ok = (d_k <= ego.width) & (cos_k >= SAME_WAY_COS) & (s_k > front) & (rear - front <= gap_m)
    if not ok.any():
        return ""
    k = int(np.argmin(np.where(ok, s_k, math.inf)))
    return str(moving.ids[idx[k]])
