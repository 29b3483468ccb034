"""Recovery when the car makes no progress: Nav2's behaviours (replan, back up, wait) for a car.

A small state machine whose state appears in every step's trace:

- ``follow``: the local planner follows the route. :meth:`Recovery.stalled` watches the
  progress along the route; ``recovery.stall_s`` without ``stall_progress_m`` of progress at
  standstill is a stall (a red light or a standing stop line is not: the rules hold the car
  there on purpose).
- on a stall with a moving vehicle within ``wait_near_m``: ``wait`` (up to ``max_wait_s`` in
  all), because the way is likely to clear by itself;
- otherwise an attempt: the controller replans from the current pose *and heading* with
  reverse arcs allowed (Hybrid A*), in a worker thread while the car holds still (``plan``,
  ``planner.replan_latency_steps`` control steps; see :mod:`~sumo_acodwa.planning.replan`).
  A route that starts in reverse is driven as ``backup``:
  the car follows its reverse poses at ``backup_speed_mps`` (the poses are collision-free by
  exact geometry against the static obstacles; a moving vehicle predicted on its next
  :data:`YIELD_LOOK_S` makes the car wait where it stands, if it stands clear of it, until that
  vehicle has passed; one predicted within :data:`HANDOVER_S` that it cannot stand clear of hands
  the car back to the local planner, which has the moving-obstacle rules; a forward leg from the own
  lane into an oncoming lane waits there for a gap in the oncoming traffic long enough for the whole leg,
  :func:`entry_blocker`), and
  then ``track``s the route's first ``recovery.track_m`` forward exactly as planned (the DWA,
  which aims at a look-ahead point, cuts the corners of a path threaded through a narrow gap
  and stalls there again); then ``follow`` resumes on the rest;
- on a stall in a mutual wait with a peer (another agent of this planner, ``Snapshot.peers``) that
  goes first (:func:`yield_to_peer`, :func:`goes_first`: a deterministic order both compute alike):
  ``yield``: back straight out of its way (:func:`straight_backup`, up to :data:`PEER_PULLBACK_M`)
  and stand until it has passed, ``recovery.yield_max_s`` in all, with no attempt spent (wait
  reason ``yield:<peer>``, which the run's stuck rule counts as progress);
- after ``max_attempts`` attempts: ``gave_up``, with the reason of the last failure. An
  attempt that gets the car on (``reset_after_m`` driven after it) gives the budget back: a
  field with several narrow places may need an attempt at each of them.

:class:`RecoveryBehaviour` runs the machine for the controller (when to wait, when to attempt,
the replan, the manoeuvre's steps: :func:`hold_step`, :func:`backup_step`, :func:`straight_backup`,
:func:`manoeuvre`).
"""

from __future__ import annotations

import contextlib
import logging
import math
from collections.abc import Callable
from dataclasses import dataclass, field, replace

import numpy as np

from sumo_acodwa.config import RecoveryConfig, TrafficConfig, VehicleConfig
from sumo_acodwa.errors import NoPathError
from sumo_acodwa.geometry import Rect, ShapeSet, rect_dims, standing_rects
from sumo_acodwa.planning.clearance_field import ClearanceField
from sumo_acodwa.planning.costmap import Costmap
from sumo_acodwa.planning.follower import RouteFollower
from sumo_acodwa.planning.footprint_clearance import exact_static_clearance
from sumo_acodwa.planning.oncoming import ACROSS_STEP_M, depth_beyond_divide, oncoming_room
from sumo_acodwa.planning.planners import PlannerServer, PlanRequest
from sumo_acodwa.planning.replan import Job
from sumo_acodwa.planning.route import Route, arc_lengths, reverse_lead
from sumo_acodwa.planning.world import Command, Snapshot, StepTrace

log = logging.getLogger(__name__)

FOLLOW, WAIT, PLAN, BACKUP, TRACK, GAVE_UP = "follow", "wait", "plan", "backup", "track", "gave_up"
YIELD = "yield"   # the car stands back for another agent of this planner that goes first (yield_to_peer)
MANOEUVRE_STATES = (PLAN, BACKUP, TRACK)   # the car moves (or holds) on the recovery's orders, not the route's
#: the states in which the recovery, not the local planner, commands the car
COMMANDING_STATES = (*MANOEUVRE_STATES, YIELD)
STILL_MPS = 0.3      # a vehicle at most this fast stands still (it may be waiting for the ego)
STANDING_SIDE_M = 0.2   # the manoeuvre keeps this much from a standing vehicle on every side [m]
#: the manoeuvre's next this many seconds are checked against moving traffic (its prediction): a
#: car predicted to meet them makes it wait where it stands, if it stands clear (an oncoming car at
#: 15 m/s covers 90 m: more than it needs to stop for a car across its lane) [s]
YIELD_LOOK_S = 6.0
#: traffic predicted this soon on the manoeuvre, where the car cannot stand clear of it, hands the
#: car to the local planner, which has the moving-obstacle rules [s]
HANDOVER_S = 3.0
#: a vehicle driving against the car's heading within this [m] ahead of it, or one standing in a lane against
#: its heading within ONCOMING_STANDING_M [m] ahead, is oncoming traffic the manoeuvre keeps out of the way of
ONCOMING_REACH_M, ONCOMING_STANDING_M = 80.0, 25.0
#: a peer (another agent of this planner) standing at most this far from the stalled car [m], by exact
#: geometry, may be in a mutual wait with it (:func:`yield_to_peer`)
PEER_NEAR_M = 1.0
#: a car's way, for the mutual-wait rule: its rectangle stretched this far ahead of its front [m]
PEER_WAY_M = 2.0
#: a car whose rectangle stretched this far ahead [m] meets a static obstacle is held by it (it cannot go
#: first however the peer stands)
PEER_BLOCKED_M = 1.0
#: fronts nearer than this along the pair's mean heading [m] are level: the smaller id goes first
PEER_LEVEL_M = 0.5
#: the yielding car backs straight up by at most this [m] to take its body out of the peer's way
PEER_PULLBACK_M = 1.5
#: a forward leg of the manoeuvre from the car's own lane into an oncoming lane waits for the oncoming traffic
#: (:func:`entry_blocker`) over the time the leg keeps a side of the car in that lane and ENTRY_MARGIN_S [s]
#: more; a leg that ends there counts ENTRY_TAIL_S [s] on top (the local planner drives the rest of the pass;
#: 4 s at 3 m/s is about the half of a van the leg does not take the car past)
ENTRY_MARGIN_S, ENTRY_TAIL_S = 2.0, 4.0
#: the leg ahead is looked at for at most this long [s] (15 m of ``recovery.track_m`` at 1 m/s take 15 s)
ENTRY_LOOK_MAX_S = 30.0
#: a reverse pose is deeper in an oncoming lane than the car stands only where its body reaches more than this
#: farther beyond the divide (:func:`body_depth`; the divide is read every ACROSS_STEP_M across the road) [m]
DEEPER_M = 1.5 * ACROSS_STEP_M
#: a car standing with a side over the centre line before a leg deeper into the oncoming lane, with oncoming
#: traffic it must wait for, backs straight out by up to BACK_OUT_M [m] (RecoveryBehaviour._back_out), to
#: BACK_OUT_MARGIN_M [m] past its first pose wholly in its own lanes
BACK_OUT_M, BACK_OUT_MARGIN_M = 4.0, 0.3


@dataclass
class Recovery:
    """The recovery state of one ego (held by the controller)."""

    cfg: RecoveryConfig
    state: str = FOLLOW
    attempts: int = 0
    waited_s: float = 0.0
    reason: str = ""
    _best_s: float = -math.inf
    _since: float | None = None
    _back: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    _back_s: np.ndarray = field(default_factory=lambda: np.zeros(0))
    _at: float = 0.0
    _dir: np.ndarray = field(default_factory=lambda: np.zeros(0))
    _odo_m: float = 0.0          # distance driven forward [m]
    _odo_at_attempt: float = 0.0
    _last_t: float | None = None
    yielded_s: float = 0.0       # this manoeuvre's waits for traffic to pass [s]
    peer: str = ""               # the peer the car yields to (state YIELD, or backing up before it)
    peer_waited_s: float = 0.0   # time yielded to peers in all (recovery.yield_max_s) [s]
    _then_yield: bool = False    # the manoeuvre driven is the pull-back before a yield
    #: the room oncoming vehicles are left (the gap keeper's, ``traffic``: :func:`oncoming_room`); None: no
    #: entry check (:func:`entry_blocker`)
    traffic: TrafficConfig | None = None
    gap_for: str = ""            # the oncoming vehicle the manoeuvre stands for before entering its lane
    backed_out: bool = False     # this manoeuvre starts with a back-out of the oncoming lane (back_out)
    _hold_s: float = -1.0        # where the back-out ends along the manoeuvre [m] (-1: none)

    def stalled(self, time_s: float, s_route: float, v: float, held_by_rules: bool) -> bool:
        """Whether the car, following, has made no progress for ``stall_s`` (the timer restarts
        with progress, with motion, and while the rules hold it)."""
        if self._last_t is not None:   # forward driving in any state (tracking the way out counts)
            self._odo_m += max(v, 0.0) * max(0.0, time_s - self._last_t)
        self._last_t = time_s
        if self.attempts and self.state == FOLLOW and self._odo_m - self._odo_at_attempt >= self.cfg.reset_after_m:
            self.attempts = 0
        if not self.cfg.enabled or self.state != FOLLOW:
            return False
        if self._since is None or s_route > self._best_s + self.cfg.stall_progress_m or abs(v) > 0.2 \
                or held_by_rules:
            self._best_s = max(self._best_s, s_route)
            self._since = time_s
            return False
        return time_s - self._since >= self.cfg.stall_s

    def start_wait(self, time_s: float, dt: float) -> bool:
        """Wait for traffic instead of an attempt, while the wait budget lasts."""
        if self.waited_s + self.cfg.stall_s > self.cfg.max_wait_s:
            return False
        self.waited_s += self.cfg.stall_s
        self.state = WAIT
        self._since = time_s
        return True

    def end_wait(self, time_s: float) -> None:
        """A wait lasts ``stall_s``; then the car follows (and may stall again) once more."""
        if self.state == WAIT and time_s - (self._since or 0.0) >= self.cfg.stall_s:
            self.resume(time_s)

    def attempt(self) -> bool:
        """Count an attempt; False (and ``gave_up``) when none is left."""
        if self.attempts >= self.cfg.max_attempts:
            self.state = GAVE_UP
            return False
        self.attempts += 1
        self._odo_at_attempt = self._odo_m
        return True

    def start_yield(self, peer: str, back: np.ndarray | None) -> None:
        """Yield to ``peer``: back up along the poses ``back (K, 3)`` first (None: no room), then stand."""
        self.peer = peer
        if back is not None and len(back) > 1:
            self.start_backup(back)
            self._then_yield = True
        else:
            self.state = YIELD

    def wait_reason(self) -> str:
        """``yield:<peer>`` while the car yields to that peer (pulling back or standing), ``gap:<vehicle>``
        while the manoeuvre stands before entering the oncoming lane for that vehicle (:func:`entry_blocker`),
        else ""."""
        if self.peer and (self.state == YIELD or self._then_yield):
            return f"yield:{self.peer}"
        return f"gap:{self.gap_for}" if self.gap_for and self.state in MANOEUVRE_STATES else ""

    def start_plan(self) -> None:
        """Hold still while the attempt's replan is computed."""
        self.state = PLAN

    def start_backup(self, poses: np.ndarray, directions: np.ndarray | None = None) -> None:
        """Drive the poses ``(R, 3)`` (the first is where the car stands) exactly; ``directions (R,)``
        +1 / -1 is the motion into each pose (default: all reverse)."""
        self._back = poses
        self._back_s = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(poses[:, :2], axis=0).T))])
        self._dir = -np.ones(len(poses)) if directions is None else np.asarray(directions, float)
        self._at = 0.0
        self.yielded_s = 0.0
        self.gap_for = ""
        self.backed_out = False
        self._hold_s = -1.0
        self.state = BACKUP if self._dir[min(1, len(self._dir) - 1)] < 0 else TRACK

    def back_out(self, back: np.ndarray) -> None:
        """Put a straight reverse ``back (K, 3)`` (its first pose where the car stands) and the way forward
        again to where it stands before the rest of the manoeuvre: the car waits for the gap at the end of
        ``back``, with its body out of the oncoming lane (or less deep in it), rather than with its nose over
        the centre line in front of the traffic it waits for."""
        k = int(np.clip(np.searchsorted(self._back_s, self._at, side="right") - 1, 0, len(self._back) - 2))
        poses = np.vstack([back, back[-2::-1], self._back[k + 1:]])
        dirs = np.concatenate([-np.ones(len(back)), np.ones(len(back) - 1), self._dir[k + 1:]])
        self.start_backup(poses, dirs)
        self.backed_out = True
        self._hold_s = float(self._back_s[len(back) - 1])

    def direction(self) -> float:
        """+1 / -1: the motion of the manoeuvre's current segment."""
        k = int(np.clip(np.searchsorted(self._back_s, self._at, side="right"), 1, len(self._back) - 1))
        return float(self._dir[k])

    def _pose_at(self, at: float) -> tuple[float, float, float, int]:
        k = int(np.clip(np.searchsorted(self._back_s, at, side="right") - 1, 0, len(self._back) - 2))
        seg = self._back_s[k + 1] - self._back_s[k]
        u = 0.0 if seg <= 0 else (at - self._back_s[k]) / seg
        a, b = self._back[k], self._back[k + 1]
        dyaw = (b[2] - a[2] + math.pi) % (2 * math.pi) - math.pi
        return float(a[0] + u * (b[0] - a[0])), float(a[1] + u * (b[1] - a[1])), float(a[2] + u * dyaw), k

    def remaining_m(self) -> float:
        """How much of the manoeuvre is still to drive [m]."""
        return float(self._back_s[-1]) - self._at

    def ahead(self, times: np.ndarray) -> np.ndarray:
        """The manoeuvre's poses ``(T, 3)`` after ``times`` [s] from now (the last pose held; during a
        back-out its end, where the car waits for the gap: the way on is looked at again from there)."""
        end = self._hold_s if 0.0 <= self._at < self._hold_s else float(self._back_s[-1])
        return np.array([self._pose_at(min(self._at + self.cfg.backup_speed_mps * t, end))[:3] for t in times])

    def backup_pose(self, dt: float) -> tuple[float, float, float, bool]:
        """The next pose of the manoeuvre (backing up, then tracking) and whether it is its last."""
        self._at = min(self._at + self.cfg.backup_speed_mps * dt, float(self._back_s[-1]))
        x, y, yaw, k = self._pose_at(self._at)
        self.state = BACKUP if self._dir[k + 1] < 0 else TRACK
        return x, y, yaw, self._at >= self._back_s[-1] - 1e-9

    def resume(self, time_s: float) -> None:
        """Follow again (a recovery's new route starts its arc length at 0 again)."""
        self.state = FOLLOW
        self._since = time_s
        self._best_s = -math.inf
        self.peer, self._then_yield = "", False
        self.gap_for = ""

    def end_manoeuvre(self, time_s: float) -> None:
        """The manoeuvre's last pose is reached: follow again, or stand yielding after a pull-back."""
        if self._then_yield:
            self._then_yield = False
            self.state = YIELD
        else:
            self.resume(time_s)


# -- the manoeuvre's steps -------------------------------------------------------
def standing(moving: ShapeSet) -> np.ndarray:
    """(n,) bool: the vehicles standing still (at most :data:`STILL_MPS`)."""
    return np.hypot(moving.vel[:, 0], moving.vel[:, 1]) <= STILL_MPS


def _traffic_hits(moving: ShapeSet, poses: np.ndarray, t: np.ndarray, length_m: float, width_m: float,
                  here: tuple[float, float, float] | None = None) -> np.ndarray:
    """``(T,)``: whether a moving obstacle, as predicted (along its lanes, else at constant velocity),
    overlaps the car's rectangle at each of ``poses (T, 3)`` after ``t (T,)`` [s], grown by 1 m (0.5 m a side) for a vehicle in
    motion and by :data:`STANDING_SIDE_M` a side for one standing still (:func:`standing`). A car
    standing still, waiting for the ego (SUMO's drivers brake for the ego's body,
    sim/footprint.py), is an obstacle the manoeuvre keeps clear of, not traffic to hand the car
    back for: a handover would leave both waiting for each other.

    ``here``: the car's pose now. A standing vehicle the car, standing there, already comes within that
    margin of (two cars 0.12 m apart) is met only where a pose gets nearer to it than the car is now
    (exact distances): it does not come near, the car is near it, and the way out leads away from it."""
    hits = np.zeros(len(poses), bool)
    if not moving.n:
        return hits
    still = standing(moving)
    if (~still).any():
        hits |= moving.subset(~still).rect_overlaps(poses, length_m + 1.0, width_m + 1.0, t=t).any(axis=1)
    if still.any():
        grow = 2.0 * STANDING_SIDE_M
        st = moving.subset(still)
        inside = np.zeros(st.n, bool) if here is None else \
            np.asarray(st.rect_overlaps(np.array([here]), length_m + grow, width_m + grow)[0], bool)
        if (~inside).any():
            hits |= st.subset(~inside).rect_overlaps(poses, length_m + grow, width_m + grow, t=t).any(axis=1)
        if inside.any():
            near = st.subset(inside)
            now = near.rect_distance(np.array([here]), length_m, width_m)[0]
            hits |= (near.rect_distance(poses, length_m, width_m, t=t) < now - 1e-3).any(axis=1)
    return hits


def _traffic_near(moving: ShapeSet, poses: np.ndarray, t: np.ndarray, length_m: float, width_m: float,
                  here: tuple[float, float, float] | None = None) -> bool:
    """Whether :func:`_traffic_hits` finds any."""
    return bool(_traffic_hits(moving, poses, t, length_m, width_m, here).any())


def _look_times(horizon_s: float) -> np.ndarray:
    """The sample times of a look ahead for traffic: every 0.25 s up to ``horizon_s``."""
    return np.arange(1, int(round(horizon_s / 0.25)) + 1) * 0.25


def _traffic_where_it_stands(moving: ShapeSet, snap: Snapshot, t: np.ndarray) -> bool:
    """Whether traffic comes near the car standing where it is (:func:`_traffic_hits`) at ``t``."""
    ego = snap.ego
    return _traffic_near(moving, np.tile([ego.x, ego.y, ego.yaw], (len(t), 1)), t, ego.length, ego.width,
                         (ego.x, ego.y, ego.yaw))


def _run_into(moving: ShapeSet, snap: Snapshot, t: np.ndarray) -> bool:
    """Whether a vehicle in motion, as predicted, overlaps the car's own rectangle standing where it is
    at ``t`` (no margin: one passing close by the standing car, as a car in the next lane of the car's
    direction passes one turned out towards the oncoming lane, does not)."""
    ego = snap.ego
    real = np.array([k != "virtual" for k in moving.kinds], bool) & ~standing(moving) if moving.n \
        else np.zeros(0, bool)
    if not real.any():
        return False
    here = np.tile([ego.x, ego.y, ego.yaw], (len(t), 1))
    return bool(np.asarray(moving.subset(real).rect_overlaps(here, ego.length, ego.width, t=t), bool).any())


def lane_depth(snap: Snapshot, poses: np.ndarray) -> np.ndarray:
    """``(K,)``: how many of 15 points of the car's body (5 along it, both sides and the middle) lie on a
    lane against its heading at each of ``poses (K, 3)`` (zeros without a lane map): how deep it
    stands in an oncoming lane."""
    poses = np.atleast_2d(np.asarray(poses, float))
    if snap.lanes is None or not len(poses):
        return np.zeros(len(poses), int)
    ego = snap.ego
    a = np.linspace(-0.5, 0.5, 5) * ego.length
    b = np.array([-0.5, 0.0, 0.5]) * ego.width
    u, v = (m.reshape(-1) for m in np.meshgrid(a, b))                    # (15,)
    c, sn = np.cos(poses[:, 2])[:, None], np.sin(poses[:, 2])[:, None]
    pts = np.stack([poses[:, :1] + u * c - v * sn, poses[:, 1:2] + u * sn + v * c], -1)   # (K, 15, 2)
    return snap.lanes.wrong_way(pts, poses[:, 2:3]).sum(axis=1)


def oncoming_traffic(snap: Snapshot, traffic: ShapeSet) -> bool:
    """Whether oncoming traffic comes at the car: a vehicle ahead of it (within :data:`ONCOMING_REACH_M`)
    driving against its heading, or one standing ahead (within :data:`ONCOMING_STANDING_M`) in a lane
    against its heading (it waits for the car). A car in an oncoming lane in front of either is in
    their way: the manoeuvre does not back it deeper into that lane, nor does the car wait there."""
    ego = snap.ego
    if snap.lanes is None or not traffic.n:
        return False
    d = traffic.centre - np.array([ego.x, ego.y])
    ahead = d @ np.array([math.cos(ego.yaw), math.sin(ego.yaw)])
    dist = np.hypot(d[:, 0], d[:, 1])
    speed = np.hypot(traffic.vel[:, 0], traffic.vel[:, 1])
    toward = (traffic.vel @ np.array([math.cos(ego.yaw), math.sin(ego.yaw)])) < -0.5 * speed
    real = np.array([k != "virtual" for k in traffic.kinds], bool)    # not a stop line nor a gap hold
    moving = real & (speed > STILL_MPS) & toward & (ahead > 0.0) & (dist <= ONCOMING_REACH_M)
    still = real & (speed <= STILL_MPS) & (ahead > 0.0) & (dist <= ONCOMING_STANDING_M)
    if still.any():
        still[still] = snap.lanes.wrong_way(traffic.centre[still], ego.yaw)
    return bool((moving | still).any())


def lane_safe(snap: Snapshot, traffic: ShapeSet, poses: np.ndarray, directions: np.ndarray | None = None) -> np.ndarray:
    """The manoeuvre's poses ``(R, 3)`` (the first where the car stands) up to the first one reached in
    reverse (``directions (R,)`` -1, the motion into each pose; default all reverse) that lies deeper in
    an oncoming lane than the car stands now while oncoming traffic comes (:func:`oncoming_traffic`): its
    body reaching more than :data:`DEEPER_M` farther beyond the divide (:func:`body_depth`), or any of it
    on such a lane (:func:`lane_depth`) where none is now; all of them without such traffic. A forward leg into the oncoming lane is
    the pass itself, the local planner's and the gap keeper's to judge, and is not cut: cut, the car
    crept into the same place under the local planner and stalled there with its nose over the line."""
    if len(poses) < 2 or not oncoming_traffic(snap, traffic):
        return poses
    back = np.ones(len(poses), bool) if directions is None else np.asarray(directions) < 0
    # deeper: the body reaches farther beyond the divide (a count of the body's points on such lanes
    # jitters by one as a car backs along a bend at an angle to it: 3, 4, 3, 3, 4 over 1 s of an abort's
    # return on field 67038, and the return was cut at its first pose, again every step, while the car stood
    # in the oncoming lane); from its own lane, any point of the body on one
    count = lane_depth(snap, poses)
    reach = body_depth(snap, poses)
    deeper = np.flatnonzero(back & ((reach > reach[0] + DEEPER_M) | ((count[0] == 0) & (count > 0))))
    return poses[:deeper[0]] if len(deeper) else poses


def body_depth(snap: Snapshot, poses: np.ndarray) -> np.ndarray:
    """``(K,)`` [m]: how far beyond the divide to the lanes against its heading the car's body reaches at each
    of ``poses (K, 3)``, over its cross-sections at the rear, the middle and the front
    (:func:`~sumo_acodwa.planning.oncoming.depth_beyond_divide`; 0 where it keeps to lanes of its heading or
    off the lanes, zeros without a lane map)."""
    poses = np.atleast_2d(np.asarray(poses, float))
    if snap.lanes is None or not len(poses):
        return np.zeros(len(poses))
    ego = snap.ego
    c, sn = np.cos(poses[:, 2]), np.sin(poses[:, 2])
    out = np.zeros(len(poses))
    for a in (-0.5 * ego.length, 0.0, 0.5 * ego.length):
        xy = np.stack([poses[:, 0] + a * c, poses[:, 1] + a * sn], -1)
        _, deep = depth_beyond_divide(snap.lanes, xy, poses[:, 2], 0.5 * ego.width)
        out = np.maximum(out, np.nan_to_num(deep, nan=0.0))
    return out


def entry_blocker(rec: Recovery, snap: Snapshot) -> str:
    """The oncoming vehicle for which the manoeuvre's forward leg ahead must not leave the car's own lane
    yet, or "": the gap acceptance of the gap keeper (planning/oncoming.py) for the recovery's way out.

    Asked where the leg ahead, driven at ``recovery.backup_speed_mps``, takes the car deeper into a lane
    against its heading than it stands now (:func:`lane_depth`): from its own lane, or from a stand with its
    nose over the centre line (an emergency stop at a van's corner; :meth:`RecoveryBehaviour.step` backs it
    out first where it can). A leg that keeps or lessens the depth (the way out of that lane) is not held. Of
    all the vehicles the snapshot holds (``snap.moving``: as far as the gap keeper looks,
    ``traffic.sight_m``, not only those the local planner reaches), none coming against the car's heading
    may come, as predicted (along its lanes), within its room to stop (:func:`oncoming_room` at its speed)
    of the car's front at the leg's poses (the rectangle grown by 0.5 m a side, as :func:`_traffic_hits`),
    over the time until the leg's last pose in such a lane (:data:`ENTRY_TAIL_S` more where the leg ends
    there) and :data:`ENTRY_MARGIN_S` on top. A
    car that crept out at 1 m/s on a look of :data:`YIELD_LOOK_S` held the oncoming lane for 8 s and more
    while a car at 13 m/s came down it, which braked at its limit (fields 86041, 86165)."""
    ego, cfg, moving = snap.ego, rec.traffic, snap.moving
    if cfg is None or snap.lanes is None or not moving.n or rec.direction() < 0:
        return ""
    speed = np.hypot(moving.vel[:, 0], moving.vel[:, 1])
    head = np.array([math.cos(ego.yaw), math.sin(ego.yaw)])
    real = np.array([k != "virtual" for k in moving.kinds], bool)
    # coming against the car's heading, and not yet past its rear (a car beside it still meets the leg's
    # first poses, which turn out towards its lane)
    toward = real & (speed > STILL_MPS) & ((moving.vel @ head) < -0.5 * speed) \
        & ((moving.centre - np.array([ego.x, ego.y])) @ head + moving.radius > -0.5 * ego.length)
    if not toward.any():
        return ""
    span = rec.remaining_m() / rec.cfg.backup_speed_mps
    t = _look_times(min(span + ENTRY_TAIL_S + ENTRY_MARGIN_S, ENTRY_LOOK_MAX_S))
    poses = rec.ahead(t)
    inside = lane_depth(snap, poses) > lane_depth(snap, np.array([[ego.x, ego.y, ego.yaw]]))[0]
    if not inside.any():
        return ""
    last = float(t[np.flatnonzero(inside)[-1]])
    if last >= span:
        last = span + ENTRY_TAIL_S          # the leg ends in the oncoming lane
    keep = t <= last + ENTRY_MARGIN_S
    for k in np.flatnonzero(toward):
        room = oncoming_room(float(speed[k]), cfg)
        p = poses[keep].copy()      # the rectangle stretched forward by the room
        p[:, 0] += 0.5 * room * np.cos(p[:, 2])
        p[:, 1] += 0.5 * room * np.sin(p[:, 2])
        one = moving.subset(np.arange(moving.n) == k)
        if np.asarray(one.rect_overlaps(p, ego.length + 1.0 + room, ego.width + 1.0, t=t[keep]), bool).any():
            return str(moving.ids[k])
    return ""


def hold_step(rec: Recovery, snap: Snapshot, moving: ShapeSet, route_s: float, replanned: bool) -> Command | None:
    """Stand still while the recovery replan is computed (the plan starts from this pose). A
    moving vehicle predicted to come within 0.5 m of the car in the next
    :data:`HANDOVER_S` hands it to the local planner (None), as in :func:`backup_step`."""
    if moving.n and _traffic_where_it_stands(moving, snap, _look_times(HANDOVER_S)):
        log.info("t=%.1f s: traffic near the car waiting for its recovery plan: the local planner takes over",
                 snap.time_s)
        rec.resume(snap.time_s)
        return None
    return _stand(rec, snap, route_s, replanned)


def _stand(rec: Recovery, snap: Snapshot, route_s: float, replanned: bool) -> Command:
    """Stand still where the car is, in the recovery's current state."""
    ego = snap.ego
    trace = StepTrace(replanned=replanned, target=(ego.x, ego.y), route_s_m=route_s, recovery=rec.state,
                      wait=rec.wait_reason())
    return Command(0.0, 0.0, ego.x, ego.y, ego.yaw, trace)


def backup_step(rec: Recovery, snap: Snapshot, moving: ShapeSet, route_s: float, replanned: bool,
                who: str | None = None) -> Command | None:
    """One step of the recovery manoeuvre along the recovery route's poses (free of static
    obstacles by construction). A moving vehicle predicted to come within
    0.5 m of the manoeuvre's next :data:`YIELD_LOOK_S` holds the car where it stands, if it is
    clear of it there (at most ``max_wait_s`` per manoeuvre); else, predicted within
    :data:`HANDOVER_S`, it ends the manoeuvre: None, and the local planner, which has the
    rules for moving obstacles, takes over; so does a
    static obstacle that has appeared on its next 1.5 s (a car stopped there since the plan). Before a
    forward leg from the own lane into an oncoming lane the car stands (a gap wait) while
    :func:`entry_blocker` names an oncoming vehicle (``who``: its answer for this step, if asked already),
    unless a vehicle in motion would run into it there."""
    ego, dt = snap.ego, snap.dt
    if who is None:
        who = entry_blocker(rec, snap)
    if who and not _run_into(moving, snap, _look_times(HANDOVER_S)):
        # the leg ahead takes the car into the oncoming lane: it waits in its own lane for the gap (a wait
        # for a gap, bounded by traffic.gap_wait_max_s as the gap keeper's)
        if rec.gap_for != who:
            log.info("t=%.1f s: the recovery manoeuvre waits in the own lane for a gap (%s)", snap.time_s, who)
        rec.gap_for = who
        return _stand(rec, snap, route_s, replanned)
    rec.gap_for = ""
    if moving.n:
        t = _look_times(YIELD_LOOK_S)
        hits = _traffic_hits(moving, rec.ahead(t), t, ego.length, ego.width, (ego.x, ego.y, ego.yaw))
        if hits.any():
            if rec.yielded_s + dt <= rec.cfg.max_wait_s and not _traffic_where_it_stands(moving, snap, t):
                # the way ahead meets traffic within YIELD_LOOK_S, where the car stands it does not:
                # let it pass, then go on (the manoeuvre is the car's only way on; the local planner,
                # handed a car half across an oncoming lane, may squeeze on into the traffic)
                if rec.yielded_s == 0.0:
                    log.info("t=%.1f s: the recovery manoeuvre waits for traffic to pass", snap.time_s)
                rec.yielded_s += dt
                return _stand(rec, snap, route_s, replanned)
            if t[np.argmax(hits)] <= HANDOVER_S:
                log.info("t=%.1f s: traffic near the recovery manoeuvre: the local planner takes over", snap.time_s)
                rec.resume(snap.time_s)
                return None
    if snap.lanes is not None and moving.n:
        # the manoeuvre's next second backs the car deeper into an oncoming lane while traffic comes: the
        # local planner takes over (it keeps to the lanes' rules) rather than back into that traffic
        nxt = np.vstack([[ego.x, ego.y, ego.yaw], rec.ahead(np.arange(1, 5) * 0.25)])
        if rec.direction() < 0 and len(lane_safe(snap, moving, nxt)) < len(nxt):
            log.info("t=%.1f s: the recovery manoeuvre would back deeper into an oncoming lane in front of traffic: "
                     "the local planner takes over", snap.time_s)
            rec.resume(snap.time_s)
            return None
    if snap.static.n:
        # the poses were free when planned; a car that has stopped on them since (a new static
        # obstacle) ends the manoeuvre too, checked exactly over its next 1.5 s
        near = snap.static.near((ego.x, ego.y), 2.0 * rec.cfg.backup_speed_mps + ego.length)
        if near.any() and snap.static.subset(near).rect_overlaps(rec.ahead(np.arange(1, 7) * 0.25),
                                                                 ego.length, ego.width).any():
            log.info("t=%.1f s: an obstacle on the recovery manoeuvre: the local planner takes over", snap.time_s)
            rec.resume(snap.time_s)
            return None
    x, y, yaw, last = rec.backup_pose(dt)
    sign = rec.direction()
    state = rec.state
    if last:
        rec.end_manoeuvre(snap.time_s)
    d = math.hypot(x - ego.x, y - ego.y)
    dyaw = (yaw - ego.yaw + math.pi) % (2 * math.pi) - math.pi
    trace = StepTrace(replanned=replanned, target=(x, y), route_s_m=route_s, recovery=state, wait=rec.wait_reason())
    return Command(sign * d / dt, dyaw / dt, x, y, yaw, trace)


def straight_backup(snap: Snapshot, field: ClearanceField, traffic: ShapeSet,
                    length_m: float = 1.5) -> np.ndarray | None:
    """Poses ``(K, 3)`` of backing up straight by up to ``length_m`` where no pose overlaps a static
    obstacle, leaves the drivable area or gets closer to the obstacles than the car is now, nor comes
    within 0.5 m of the ``traffic``; None when not even 0.3 m is free.

    Where the car already stands within 0.5 m of a vehicle standing (:func:`standing`; two cars 0.12 m
    apart), that would end the way back at its first pose: then the car may come within
    :data:`STANDING_SIDE_M` (the manoeuvre's margin) of the vehicles standing, and never nearer to one
    than it is now (exact distances; a third car 0.53 m behind it let it back 0.3 m)."""
    ego = snap.ego
    d = np.arange(0.0, length_m + 1e-9, 0.1)
    poses = np.stack([ego.x - d * math.cos(ego.yaw), ego.y - d * math.sin(ego.yaw), np.full_like(d, ego.yaw)], -1)
    near = snap.static.subset(snap.static.near((ego.x, ego.y), length_m + ego.length)) if snap.static.n \
        else snap.static
    clear = exact_static_clearance(field, near, poses, ego.length, ego.width)
    ok = (clear > 0.0) & (clear >= clear[0] - 1e-3)
    if traffic.n:
        grown = traffic.rect_overlaps(poses, ego.length + 1.0, ego.width + 1.0)       # (K, n)
        close = standing(traffic)
        if not (grown[0] & close).any():
            close[:] = False
        ok &= ~grown[:, ~close].any(axis=1)
        if close.any():
            d = traffic.subset(close).rect_distance(poses, ego.length, ego.width)    # (K, m) exact
            ok &= (d >= np.minimum(d[0], STANDING_SIDE_M) - 1e-3).all(axis=1)
    k = int(np.argmin(ok)) if not ok.all() else len(ok)
    return poses[:k] if k >= 4 else None


def manoeuvre(back: np.ndarray, rest_poses: np.ndarray | None, track_m: float,
              rest_dirs: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """The recovery manoeuvre's poses ``(R, 3)`` and directions ``(R,)``: the recovery route's reverse
    lead ``back``, then the first ``track_m`` [m] of its forward poses ``rest_poses`` (None: no
    forward part with poses) with their directions ``rest_dirs`` (default all forward). A reverse
    leg that starts within the tracked part (forward, back, forward again: a three-point turn) is
    tracked to 5 m past its end at least, the local planner driving forward only; one further on
    is left to a later attempt (the manoeuvre is driven blind to moving traffic's intentions)."""
    poses, dirs = back, -np.ones(len(back))
    if rest_poses is not None and track_m > 0:
        s = arc_lengths(rest_poses)
        d = np.ones(len(rest_poses)) if rest_dirs is None else np.asarray(rest_dirs, float).copy()
        d[0] = 1.0
        end = track_m
        rev = np.flatnonzero(d < 0)
        while len(rev) and s[rev[0]] <= end:   # a reverse leg that starts within the tracked part
            leg_end = rev[0] + int(np.argmax(d[rev[0]:] > 0)) if (d[rev[0]:] > 0).any() else len(d) - 1
            end = max(end, float(s[leg_end]) + 5.0)
            rev = rev[rev > leg_end]
        keep = s <= end
        fwd, fd = rest_poses[keep], d[keep]
        poses = fwd if len(back) < 2 else np.vstack([back, fwd[1:]])
        dirs = fd if len(back) < 2 else np.concatenate([-np.ones(len(back)), fd[1:]])
    return poses, dirs


# -- two agents of this planner that wait for each other --------------------------
def _stretched(pose: tuple[float, float, float], length: float, reach: float) -> tuple[np.ndarray, float]:
    """The pose ``(1, 3)`` and length of a car's rectangle stretched ``reach`` [m] ahead of its front."""
    x, y, yaw = pose
    return np.array([[x + 0.5 * reach * math.cos(yaw), y + 0.5 * reach * math.sin(yaw), yaw]]), length + reach


def held_ahead(static: ShapeSet, pose: tuple[float, float, float], length: float, width: float) -> bool:
    """Whether a static obstacle stands within :data:`PEER_BLOCKED_M` ahead of a car's front (its rectangle
    stretched so far meets one): that car cannot go first, whoever yields to it."""
    if not static.n:
        return False
    p, L = _stretched(pose, length, PEER_BLOCKED_M)
    near = static.near(pose[:2], L + 1.0)
    return bool(near.any() and static.subset(near).rect_overlaps(p, L, width)[0].any())


def goes_first(a: tuple[str, tuple[float, float, float], float, float], b: tuple[str, tuple[float, float, float], float, float],
               static: ShapeSet) -> bool:
    """Whether car ``a`` goes before car ``b`` (each ``(id, centre pose, length, width)``) when they wait for
    each other: a deterministic order both compute alike from what both see. The one a static obstacle holds
    (:func:`held_ahead`: it stands behind a stopped car and must merge out) yields to the one whose way is
    free; else the one whose front is ahead along their mean heading goes (the one ahead at a merge); fronts
    level within :data:`PEER_LEVEL_M`, the smaller id goes."""
    ha, hb = held_ahead(static, a[1], a[2], a[3]), held_ahead(static, b[1], b[2], b[3])
    if ha != hb:
        return hb
    ya, yb = a[1][2], b[1][2]
    u = np.array([math.cos(ya) + math.cos(yb), math.sin(ya) + math.sin(yb)])
    if float(np.hypot(*u)) > 1e-6:
        fa = np.array(a[1][:2]) + 0.5 * a[2] * np.array([math.cos(ya), math.sin(ya)])
        fb = np.array(b[1][:2]) + 0.5 * b[2] * np.array([math.cos(yb), math.sin(yb)])
        ahead = float((fa - fb) @ u) / float(np.hypot(*u))
        if abs(ahead) > PEER_LEVEL_M:
            return ahead > 0.0
    return a[0] < b[0]


def _way_poses(snap: Snapshot, follower: RouteFollower | None) -> np.ndarray:
    """The car's way for the mutual-wait rule: its centre poses ``(K, 3)`` along the route's next
    :data:`PEER_WAY_M`, and its rectangle's pose stretched so far ahead along its heading (the route of a
    car standing askew may not lie where its body points)."""
    ego = snap.ego
    poses = [_stretched((ego.x, ego.y, ego.yaw), ego.length, PEER_WAY_M)[0]]
    if follower is not None and follower.route is not None and follower.route.length_m > 0:
        route = follower.route
        s = follower.s + np.arange(0.0, PEER_WAY_M + 0.5 + 1e-9, 0.5)
        pts = route.points_at(np.append(s, s[-1] + 0.5))
        d = np.diff(pts, axis=0)
        yaw = np.arctan2(d[:, 1], d[:, 0])
        ok = np.hypot(d[:, 0], d[:, 1]) > 1e-6
        if ok.any():
            poses.append(np.column_stack([pts[:-1][ok], yaw[ok]]))
    return np.vstack(poses)


def yield_to_peer(snap: Snapshot, traffic: ShapeSet, follower: RouteFollower | None = None) -> str:
    """The peer the stalled car yields to in a mutual wait, or "".

    A peer (``snap.peers``: another agent of this planner, running this rule too) standing still within
    :data:`PEER_NEAR_M` of the car, in the car's way (its rectangle on the route's next :data:`PEER_WAY_M`,
    or stretched so far ahead, grown by :data:`STANDING_SIDE_M` a side) while the car stands in the peer's
    (the peer's rectangle stretched :data:`PEER_WAY_M` ahead meets the car's, grown so): the two wait for
    each other, and neither waiting, replanning nor creeping ends it (on real_berlin_mixed one, behind a
    stopped car with its nose over the line, held the one beside it in the through lane until both ran out
    of time). :func:`goes_first` says which goes; the other yields."""
    if not snap.peers or not traffic.n:
        return ""
    ego = snap.ego
    here = np.array([[ego.x, ego.y, ego.yaw]])
    cand = np.array([i in snap.peers for i in traffic.ids], bool) & standing(traffic) & \
        traffic.near((ego.x, ego.y), ego.length + PEER_NEAR_M + 1.0)
    if not cand.any():
        return ""
    sub = traffic.subset(cand)
    dist = sub.rect_distance(here, ego.length, ego.width)[0]
    dims = rect_dims(sub)
    way = _way_poses(snap, follower)
    grow = 2.0 * STANDING_SIDE_M
    me = ShapeSet.from_rects([Rect(ego.x, ego.y, ego.yaw, ego.length + grow, ego.width + grow, id="ego")])
    mine = (snap.ego_id, (ego.x, ego.y, ego.yaw), ego.length, ego.width)
    for k in np.argsort(dist):
        if dist[k] > PEER_NEAR_M:
            break
        pid = str(sub.ids[k])
        one = sub.subset(np.arange(sub.n) == k)
        if not one.rect_overlaps(way, ego.length, ego.width + grow).any():
            continue          # not in the car's way
        ppose = (float(sub.centre[k, 0]), float(sub.centre[k, 1]), float(dims[k, 0]))
        pw, pl = _stretched(ppose, float(dims[k, 1]), PEER_WAY_M)
        if not me.rect_overlaps(pw, pl, float(dims[k, 2]))[0, 0]:
            continue          # the car is not in its way: it waits for something else
        if not goes_first(mine, (pid, ppose, float(dims[k, 1]), float(dims[k, 2])), snap.static):
            return pid
    return ""


def _index_of(shapes: ShapeSet, vid: str) -> int | None:
    """The index in ``shapes`` of the (first) obstacle of id ``vid``; None when it has none."""
    return next((k for k, i in enumerate(shapes.ids) if i == vid), None)


def _without_peer(moving: ShapeSet, snap: Snapshot, peer: str) -> ShapeSet:
    """``moving`` without the vehicle ``peer`` unless it closes on the car (its velocity towards the car)."""
    k = _index_of(moving, peer)
    if k is None:
        return moving
    ego = snap.ego
    if float(moving.vel[k] @ (np.array([ego.x, ego.y]) - moving.centre[k])) > 0.0:
        return moving
    return moving.subset(np.array([i != peer for i in moving.ids], bool))


def peer_clear(snap: Snapshot, traffic: ShapeSet, peer: str) -> bool:
    """Whether the peer the car yields to is out of its way: gone, more than :data:`PEER_NEAR_M` +
    :data:`PEER_WAY_M` away, or its rear past the car's front."""
    ego = snap.ego
    k = _index_of(traffic, peer)
    if k is None:
        return True
    one = traffic.subset(np.arange(traffic.n) == k)
    d = float(one.rect_distance(np.array([[ego.x, ego.y, ego.yaw]]), ego.length, ego.width)[0, 0])
    if d > PEER_NEAR_M + PEER_WAY_M:
        return True
    dims = rect_dims(one)[0]
    ahead = float((one.centre[0] - np.array([ego.x, ego.y])) @ np.array([math.cos(ego.yaw), math.sin(ego.yaw)]))
    return ahead - 0.5 * float(dims[1]) > 0.5 * ego.length


# -- the behaviour ---------------------------------------------------------------
class RecoveryBehaviour:
    """Nav2's recovery behaviour for one ego: it watches for a stall and, on one, waits for traffic
    or replans from the pose with reverse allowed and drives the manoeuvre (module doc).

    :meth:`step` returns the manoeuvre's command, or None when the local controller is to command;
    ``route_changed``: whether this step's recovery plan changed the route followed (adopted through
    ``on_route``, the controller's)."""

    def __init__(self, cfg: RecoveryConfig, server: PlannerServer, costmap: Costmap,
                 on_route: Callable[[Route], None], traffic: TrafficConfig | None = None) -> None:
        self.rec = Recovery(cfg, traffic=traffic)
        self.server = server
        self.costmap = costmap
        self.on_route = on_route
        self.route_changed = False
        self._peer_since: float | None = None      # since when the peer yielded to has not moved [s]
        self._peer_at: np.ndarray | None = None    # where it stood then

    @property
    def state(self) -> str:
        return self.rec.state

    def step(self, snap: Snapshot, moving: ShapeSet, traffic: ShapeSet, follower: RouteFollower, step_no: int,
             veh: VehicleConfig, rng: np.random.Generator, replanned: bool, queued: bool = False) -> Command | None:
        """Advance the state machine; the manoeuvre's command while one is in command. ``queued``: the car
        waits in a queue (planning/queue.py), which is no stall."""
        self.route_changed = self._advance(snap, traffic, follower, step_no, veh, rng, queued)
        rec = self.rec
        if rec.state == YIELD:
            return _stand(rec, snap, follower.s, replanned or self.route_changed)
        if rec.state not in MANOEUVRE_STATES:
            return None
        if rec.wait_reason():
            # pulling back for a peer that goes first: it creeps on past the car, which backs away from it
            # (a handover for it would give the car back to the local planner, which creeps into its way)
            moving = _without_peer(moving, snap, rec.peer)
        if rec.state == PLAN:
            return hold_step(rec, snap, moving, follower.s, replanned or self.route_changed)
        who = entry_blocker(rec, snap)
        if who and not rec.backed_out and self._back_out(snap, traffic):
            who = ""      # the back-out's reverse leg comes first: no entry to hold (entry_blocker's answer too)
        return backup_step(rec, snap, moving, follower.s, replanned or self.route_changed, who)

    def _back_out(self, snap: Snapshot, traffic: ShapeSet) -> bool:
        """Before a forward leg that would take a car standing with a side over the centre line deeper into the
        oncoming lane while an oncoming vehicle comes (:func:`entry_blocker` names one; the caller asks): back it
        straight out of that lane first (:func:`straight_backup`, up to :data:`BACK_OUT_M`, to the first pose
        wholly in its own lanes and :data:`BACK_OUT_MARGIN_M` on, else to its least depth), so that it waits for
        the gap there; whether it does.
        An emergency stop at a van's corner left a car with its front corner 0.75 m over the line; the manoeuvre drove on
        into the oncoming lane at 1 m/s with a car 68 m off at 13.6 m/s, which braked at its limit (77009)."""
        rec, ego = self.rec, snap.ego
        here = np.array([[ego.x, ego.y, ego.yaw]])
        if self.costmap.field is None or not lane_depth(snap, here)[0]:
            return False
        back = straight_backup(snap, self.costmap.field, traffic, BACK_OUT_M)
        if back is None:
            return False
        depth = lane_depth(snap, back)
        out = np.flatnonzero(depth == 0)
        if len(out):
            end = min(len(back) - 1, int(out[0]) + round(BACK_OUT_MARGIN_M / 0.1))
        else:
            end = int(np.argmin(depth))
            if depth[end] >= depth[0]:
                return False
        if end < 3:
            return False
        log.info("t=%.1f s: standing %d/15 over the centre line before a leg into the oncoming lane: backing out "
                 "%.1f m to wait for the gap", snap.time_s, int(depth[0]), 0.1 * end)
        rec.back_out(back[:end + 1])
        return True

    def _yielding(self, snap: Snapshot, traffic: ShapeSet) -> bool:
        """While the car yields to a peer (pulling back, then standing): count the time; stand until the
        peer is out of the way (:func:`peer_clear`), has not moved for ``2 stall_s`` (it waits for something
        else) or ``recovery.yield_max_s`` of yields in all are used up, then follow again."""
        rec = self.rec
        if not rec.wait_reason():
            return False
        rec.peer_waited_s += snap.dt
        if rec.state != YIELD:
            return True          # pulling back: the manoeuvre's own checks apply
        k = _index_of(traffic, rec.peer)
        moved = k is not None and self._peer_at is not None and \
            float(np.hypot(*(traffic.centre[k] - self._peer_at))) > 0.5
        if moved or self._peer_since is None:
            self._peer_since = snap.time_s
            self._peer_at = traffic.centre[k].copy() if k is not None else None
        idle = snap.time_s - self._peer_since >= 2.0 * rec.cfg.stall_s
        if peer_clear(snap, traffic, rec.peer) or idle or rec.peer_waited_s >= rec.cfg.yield_max_s:
            log.info("t=%.1f s: yielding to %s ends (%s)", snap.time_s, rec.peer,
                     "it is out of the way" if not idle and rec.peer_waited_s < rec.cfg.yield_max_s
                     else "it does not move" if idle else "recovery.yield_max_s")
            rec.resume(snap.time_s)
            self._peer_since = self._peer_at = None
            return False
        return True

    def _advance(self, snap: Snapshot, traffic: ShapeSet, follower: RouteFollower, step_no: int,
                 veh: VehicleConfig, rng: np.random.Generator, queued: bool = False) -> bool:
        """The state machine's step; True when a recovery plan changed the route.

        An attempt asks the replanner for a drivable route from the pose with reverse (the car
        holds still, ``plan``, until it is adopted ``planner.replan_latency_steps`` later)."""
        rec, ego = self.rec, snap.ego
        job = self.server.due(step_no, "recovery")
        if job is not None:
            return self._start(snap, traffic, job)
        if self._yielding(snap, traffic):
            return False
        rec.end_wait(snap.time_s)
        held = queued or (bool(snap.virtual.n) and bool(snap.virtual.near((ego.x, ego.y), ego.length + 10.0).any()))
        if not rec.stalled(snap.time_s, follower.s, ego.v, held):
            return False
        peer = yield_to_peer(snap, traffic, follower) if rec.peer_waited_s < rec.cfg.yield_max_s else ""
        if peer:
            # a mutual wait with an agent that goes first: take the body out of its way (back straight up,
            # if free) and stand until it has passed; no attempt is spent, and the run's stuck clock counts
            # the wait (its reason yield:<peer>) as progress, up to recovery.yield_max_s in all
            assert self.costmap.field is not None
            back = straight_backup(snap, self.costmap.field, traffic, PEER_PULLBACK_M)
            if back is not None and len(lane_safe(snap, traffic, back)) < len(back):
                back = None
            log.info("t=%.1f s: stalled in a mutual wait with %s, which goes first: yielding (%s)", snap.time_s, peer,
                     f"backing up {0.1 * (len(back) - 1):.1f} m first" if back is not None else "no room to back up")
            rec.start_yield(peer, back)
            self._peer_since = self._peer_at = None
            return False
        # no wait standing in an oncoming lane in front of traffic: an attempt may get the car out of its way
        in_their_way = bool(lane_depth(snap, np.array([[ego.x, ego.y, ego.yaw]]))[0]) and oncoming_traffic(snap, traffic)
        if not in_their_way and traffic_in_the_way(snap, traffic, follower, rec.cfg.wait_near_m) \
                and rec.start_wait(snap.time_s, snap.dt):
            log.info("t=%.1f s: stalled with traffic near: waiting", snap.time_s)
            return False
        if self.server.busy:     # a route replan is on its way: it may end the stall
            return False
        if not rec.attempt():
            rec.reason = rec.reason or "no progress"
            log.info("t=%.1f s: recovery gave up after %d attempts (%s)", snap.time_s, rec.attempts, rec.reason)
            return False
        self._request(snap, step_no, veh, rng)
        rec.start_plan()
        job = self.server.due(step_no, "recovery")   # latency 0: planned in this step
        return self._start(snap, traffic, job) if job is not None else False

    def _request(self, snap: Snapshot, step_no: int, veh: VehicleConfig, rng: np.random.Generator) -> bool:
        """Ask the replanner for a drivable route from the pose with reverse along the grid route.

        The vehicles standing next to the stalled car are obstacles to its way out (a car held nose
        to nose with it will not move while it is there): the map with them, built by the job on a
        copy of the static layer's cache taken now."""
        if self.server.busy:
            return False
        cm = self.costmap
        assert cm.field is not None and cm.grid is not None
        field, grid, grid_route = cm.field, cm.grid, self.server.grid_route
        # a child stream per request, as a route replan takes one: the run's later streams do not
        # depend on which kind of replan came first
        job_rng = rng.spawn(1)[0]
        standing = standing_traffic(snap)
        cache = cm.cache_copy() if standing.n else {}
        req = PlanRequest(snap, field, grid, veh, job_rng, reverse=True, unresolved=self.server.unresolved)
        refiner = self.server.refiner

        def job() -> Route:
            if not standing.n:
                return refiner.drivable(req, grid_route)
            s2 = replace(snap, static=snap.static.concat(standing))
            f2 = cm.static_with(snap, veh, s2.static, cache)
            return refiner.drivable(replace(req, snap=s2, field=f2), grid_route)
        return self.server.request(step_no, "recovery", job, snap, grid)

    def _start(self, snap: Snapshot, traffic: ShapeSet, job: Job) -> bool:
        """The recovery replan's result: start the manoeuvre (True: the route changed), or back up
        straight, or resume following."""
        rec, ego = self.rec, snap.ego
        x0, y0, yaw0 = job.info["pose"]
        if rec.state != PLAN or math.hypot(ego.x - x0, ego.y - y0) > 0.05 or abs(ego.yaw - yaw0) > 0.01:
            # the local planner took over meanwhile (traffic): the plan's start is gone
            with contextlib.suppress(NoPathError):   # its result is not wanted, found or not
                self.server.result(job)
            if rec.state == PLAN:
                rec.resume(snap.time_s)
            return False
        try:
            route = self.server.result(job)
        except NoPathError as exc:
            # too close for the planner's conservative start check (it nearly touches): back up
            # straight, if that is free by exact geometry, and try again from there
            assert self.costmap.field is not None
            back = straight_backup(snap, self.costmap.field, traffic)
            if back is not None and len(lane_safe(snap, traffic, back)) < len(back):
                back = None   # backing into an oncoming lane in front of traffic
            if back is None:
                rec.reason = f"no drivable path from the stalled pose, reverse allowed, nor room to back up ({exc})"
                rec.resume(snap.time_s)
                return False
            log.info("t=%.1f s: recovery attempt %d: backing up straight (%s)", snap.time_s, rec.attempts, exc)
            rec.start_backup(back)
            return False
        back, rest = reverse_lead(route)
        self.on_route(rest if rest is not None else route)
        log.info("t=%.1f s: recovery attempt %d: replanned from the pose (%.1f m in reverse first)",
                 snap.time_s, rec.attempts, float(arc_lengths(back)[-1]) if len(back) else 0.0)
        # the manoeuvre: the reverse poses, then the first recovery.track_m of the forward ones
        poses, dirs = manoeuvre(back, rest.poses if rest is not None else None, rec.cfg.track_m,
                                rest.directions if rest is not None else None)
        keep = len(lane_safe(snap, traffic, poses, dirs))
        if keep < len(poses):
            log.info("t=%.1f s: the recovery manoeuvre is cut after %d of %d poses: it would back deeper into "
                     "an oncoming lane in front of traffic", snap.time_s, keep, len(poses))
            poses, dirs = poses[:keep], dirs[:keep]
        if len(poses) > 1:
            rec.start_backup(poses, dirs)
        else:
            rec.resume(snap.time_s)
        return True


def traffic_in_the_way(snap: Snapshot, traffic: ShapeSet, follower: RouteFollower, wait_near_m: float) -> bool:
    """Whether waiting may clear a stall: a vehicle *moving* (over 0.5 m/s) within ``wait_near_m`` of
    the car and within a car's width of the route's next ``wait_near_m``. A car passing in a far lane
    does not block the way, and one standing still (it may be waiting for the ego, SUMO's drivers brake
    for the ego's body: sim/footprint.py) will not clear it by waiting: both only delay the attempt."""
    ego = snap.ego
    if not traffic.n:
        return False
    moving = (np.hypot(traffic.vel[:, 0], traffic.vel[:, 1]) > 0.5) & \
        traffic.near((ego.x, ego.y), wait_near_m + ego.length)
    route = follower.route
    if not moving.any() or route is None:
        return bool(moving.any())
    s0 = follower.s
    ahead = route.points_at(np.clip(np.arange(s0 - ego.length, s0 + wait_near_m + ego.length, 0.5),
                                    0.0, route.length_m))
    c = traffic.centre[moving]
    d = np.min(np.hypot(c[:, None, 0] - ahead[None, :, 0], c[:, None, 1] - ahead[None, :, 1]), axis=1)
    return bool((d - traffic.radius[moving] <= ego.width + 0.5).any())


#: a standing vehicle grown for the way out (:func:`standing_traffic`) leaves the car at least this [m]
START_KEEP_M = 0.04


def standing_traffic(snap: Snapshot) -> ShapeSet:
    """The vehicles standing still (:func:`standing`) within 15 m of the ego, grown by
    :data:`STANDING_SIDE_M` a side: the way out planned around them keeps its margin beyond the
    distance at which the manoeuvre would hand the car back for them (:func:`_traffic_near`).

    One that, grown so, would leave the car less than :data:`START_KEEP_M` (the car stands closer to it:
    two cars 0.12 m apart) is grown by less, so that it leaves the car that much (its corners reach
    ``sqrt 2`` times the growth further): grown by the full margin it would cover the car's own pose, and
    the planner, whose start must keep its margin, would refuse the way out of exactly the place the car
    is stuck in."""
    mv, ego = snap.moving, snap.ego
    if not mv.n:
        return mv
    keep = standing(mv) & mv.near((ego.x, ego.y), 15.0)
    if not keep.any():
        return mv.subset(keep)
    sub = mv.subset(keep)
    dims = rect_dims(sub)

    full = standing_rects(sub, dims, STANDING_SIDE_M)
    here = np.array([[ego.x, ego.y, ego.yaw]])
    close = full.rect_distance(here, ego.length, ego.width)[0] < START_KEEP_M
    if not close.any():
        return full
    d = sub.rect_distance(here, ego.length, ego.width)[0]      # (n,) exact, ungrown
    return standing_rects(sub, dims, np.where(close, np.clip((d - START_KEEP_M) / math.sqrt(2.0), 0.0, STANDING_SIDE_M),
                                              STANDING_SIDE_M))
