"""One episode's rules, for SUMO (sim/agent.py) and for the kinematic loop (kinematic.py).

HighwayEnv's ``step()`` template: each control step the caller asks
:meth:`Termination.before_command` (goal reached, end time) before it plans, and
:meth:`Termination.after_step` (contact by exact geometry, no progress) once the
world has moved; :func:`step_row` makes the ``steps.csv`` row of that step
(columns: ``metrics.records.STEP_COLUMNS``, docs/outputs.md). Both loops share
these, so a field ends the same way, after the same number of steps, in SUMO and
without it.

No SUMO here: SUMO's own collision list and the traffic rules' holds come in as
plain strings.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from sumo_acodwa.config import Config, RunConfig
from sumo_acodwa.geometry import ShapeSet
from sumo_acodwa.planning.recovery import GAVE_UP, MANOEUVRE_STATES
from sumo_acodwa.planning.world import Command, Snapshot, empty_row

GOAL, COLLISION, STUCK, END_TIME, GAP_WAIT = "goal", "collision", "stuck", "end_time", "gap_wait"
#: every ``end_reason`` :class:`Termination` gives
END_REASONS = (GOAL, COLLISION, STUCK, END_TIME, GAP_WAIT)

#: obstacles farther than this from the ego's centre [m] are not measured (a car is 4.5 m long)
MEASURE_RADIUS_M = 50.0
#: slack on time comparisons [s]: a 30 s limit at 0.1 s steps is 300 steps, whatever the rounding
_TIME_EPS_S = 1e-9


def exact_clearance(static: ShapeSet, moving: ShapeSet, pose: tuple[float, float, float], length: float,
                    width: float) -> tuple[float, list[str]]:
    """Exact clearance [m] of the ego rectangle (centre pose, ENU yaw) to every obstacle within
    ``MEASURE_RADIUS_M``, and the ids it overlaps (inf and none when nothing is that near)."""
    p = np.array([pose])
    d_min = math.inf
    hits: list[str] = []
    for s in (static, moving):
        if s.n == 0:
            continue
        near = s.near(pose[:2], MEASURE_RADIUS_M)
        if not near.any():
            continue
        sub = s.subset(near)
        d = sub.rect_distance(p, length, width)[0]
        ov = sub.rect_overlaps(p, length, width)[0]
        d_min = min(d_min, float(d.min()))
        hits.extend(sub.ids[i] for i in np.flatnonzero(ov))
    return d_min, hits


class Termination:
    """When an episode ends, and why: ``goal``, ``collision``, ``stuck`` or ``end_time``.

    - goal: the ego's centre within ``planner.goal_tolerance_m`` of the goal (asked before a command);
    - end time: the next step would pass ``end_time_s`` or ``run.max_sim_time_s`` after the
      first snapshot (when > 0);
    - collision: the ego's rectangle overlaps an obstacle (exact geometry, :func:`exact_clearance`);
    - stuck: ``run.stuck_time_s`` without coming ``run.stuck_progress_m`` closer to the goal, nor
      driving that far along the route being followed (a detour round a blocked street leads away
      from the goal for longer than that); a hold by the traffic rules (a red light, a car with
      priority) counts as progress, the steps of a recovery manoeuvre (its replan, backing up,
      tracking the way out: they move away from the goal on purpose and are bounded by
      ``recovery.max_attempts``) do not count, and a recovery that gave up ends the episode at once;
    - gap wait: a wait before a pass through the oncoming lane for a gap in the oncoming traffic
      (planning/oncoming.py) counts as progress, but ``traffic.gap_wait_max_s`` of such waits in all
      end the episode; a wait in a queue (planning/queue.py, bounded by the controller) and a yield to
      another agent in a mutual wait (planning/recovery.py, bounded by ``recovery.yield_max_s``) count
      as progress.
    """

    def __init__(self, run: RunConfig, goal_tolerance_m: float, gap_wait_max_s: float, first: Snapshot,
                 end_time_s: float = math.inf) -> None:
        """``run``: the ``run`` section (the stuck rule, ``max_sim_time_s``); ``goal_tolerance_m``: the
        planner's; ``gap_wait_max_s``: the traffic section's; ``first``: the snapshot the episode starts
        from (the one the route is planned on)."""
        self.goal = first.goal
        self.goal_tolerance_m = goal_tolerance_m
        self.stuck_time_s = run.stuck_time_s
        self.stuck_progress_m = run.stuck_progress_m
        self.end_s = end_time_s
        if run.max_sim_time_s > 0:
            self.end_s = min(self.end_s, first.time_s + run.max_sim_time_s)
        self.best_d_m = self.goal_distance(first)   # the closest the ego has come to the goal
        self.best_t_s = first.time_s                 # when it last made progress (stuck clock's zero)
        self._along: tuple[int, float] = (-1, 0.0)   # the route followed (its number) and the furthest along it [m]
        self.gap_wait_max_s = gap_wait_max_s
        self.gap_wait_s = 0.0   # time spent waiting for a gap in the oncoming traffic [s]
        self.reason = ""

    @classmethod
    def of(cls, cfg: Config, first: Snapshot, end_time_s: float = math.inf) -> Termination:
        """The episode's rules from ``cfg``'s sections."""
        return cls(cfg.run, cfg.planner.goal_tolerance_m, cfg.traffic.gap_wait_max_s, first, end_time_s)

    def goal_distance(self, snap: Snapshot) -> float:
        """The ego's centre's distance to the goal [m]."""
        return math.hypot(self.goal[0] - snap.ego.x, self.goal[1] - snap.ego.y)

    def before_command(self, snap: Snapshot) -> str:
        """``goal`` or ``end_time`` when the episode ends before commanding from ``snap``, else ""."""
        if self.goal_distance(snap) <= self.goal_tolerance_m:
            self.reason = GOAL
        elif snap.time_s + snap.dt > self.end_s + _TIME_EPS_S:
            self.reason = END_TIME
        return self.reason

    def after_step(self, snap: Snapshot, hits: Sequence[str], holds: Sequence[str] = (),
                   recovery_state: str = "", along: tuple[int, float] | None = None, wait: str = "") -> str:
        """``collision`` or ``stuck`` when the step that led to ``snap`` ends the episode, else "".
        ``hits``: the obstacles the ego overlaps; ``holds``: the traffic rules holding the ego;
        ``recovery_state``: the controller's (planning/recovery.py); ``along``: the number of the
        route being followed and the ego's progress along it [m] (``Controller.progress``); ``wait``: the
        controller's wait reason (``gap:VEHICLE`` while it waits for a gap in the oncoming traffic,
        ``queue:VEHICLE`` while it stands in a queue behind that vehicle, ``yield:AGENT`` while it yields to
        that agent)."""
        if hits:
            self.reason = COLLISION
            return self.reason
        d_now, t = self.goal_distance(snap), snap.time_s
        driven = False
        if along is not None:
            if along[0] != self._along[0]:
                self._along = along                  # a new route: its progress counts from here
            elif along[1] > self._along[1] + self.stuck_progress_m:
                self._along, driven = along, True
        if wait.startswith("gap"):
            self.gap_wait_s += snap.dt
            if self.gap_wait_s > self.gap_wait_max_s + _TIME_EPS_S:
                self.reason = GAP_WAIT
                return self.reason
        if recovery_state == GAVE_UP:
            # at once, whatever else holds the car: a car that gave up but was held by a gap wait crept on
            # under the local planner into the oncoming lane and was hit there (field 86041)
            self.reason = STUCK
        elif d_now < self.best_d_m - self.stuck_progress_m or holds or driven or wait:
            self.best_d_m, self.best_t_s = min(self.best_d_m, d_now), t
        elif recovery_state in MANOEUVRE_STATES:
            self.best_t_s += snap.dt
        elif t - self.best_t_s >= self.stuck_time_s - _TIME_EPS_S:
            self.reason = STUCK
        return self.reason


def lane_relation(snap: Snapshot) -> tuple[bool, bool]:
    """Whether the ego's centre is on a lane against its heading (``wrong_way``) and whether a side of
    its body is over such a lane (``in_oncoming``); both False without lanes or off them."""
    e = snap.ego
    if snap.lanes is None:
        return False, False
    xy = np.array([e.x, e.y])
    return bool(snap.lanes.wrong_way(xy, e.yaw)), bool(snap.lanes.sides_opposed(xy, e.yaw, 0.5 * e.width))


def step_row(snap: Snapshot, cmd: Command, compute_ms: float, clearance_m: float, hits: Sequence[str],
             sumo_hits: Sequence[str] = (), holds: Sequence[str] = (), lane_id: str = "") -> dict[str, Any]:
    """The ``steps.csv`` row of one step: ``cmd`` was planned ``compute_ms`` [ms] before the world moved
    to ``snap``; ``clearance_m`` and ``hits`` are :func:`exact_clearance` at ``snap``, ``sumo_hits``
    SUMO's own collision list, ``holds`` the traffic rules holding the ego, ``lane_id`` the lane SUMO
    has the ego on (keys: STEP_COLUMNS)."""
    e, tr = snap.ego, cmd.trace
    own = tr.control.row() if tr.control is not None else empty_row()
    wrong_way, in_oncoming = lane_relation(snap)
    return dict(
        time_s=snap.time_s, x_m=e.x, y_m=e.y, yaw_rad=e.yaw, speed_mps=e.v, yaw_rate_radps=e.w,
        w_heading=own["w_heading"], w_clearance=own["w_clearance"], w_speed=own["w_speed"], dense=own["dense"],
        n_obstacles=snap.static.n + snap.moving.n, min_clearance_m=clearance_m, compute_ms=compute_ms,
        cmd_x_m=cmd.x, cmd_y_m=cmd.y, cmd_yaw_rad=cmd.yaw, n_sensed=own["n_sensed"], gap_m=own["gap_m"],
        gap_passable=own["gap_passable"], reward=own["reward"], adapted=own["adapted"],
        n_candidates=own["n_candidates"], n_admissible=own["n_admissible"], braking=tr.braking,
        oscillation=own["oscillation"], replanned=tr.replanned, n_moving=snap.moving.n,
        collision=";".join(hits), sumo_collision=";".join(sumo_hits),
        target_x_m=tr.target[0], target_y_m=tr.target[1], recovery=tr.recovery,
        rule_holds=";".join(holds), wait=tr.wait, replan_wait_ms=tr.replan_wait_ms,
        dist_to_goal_m=math.hypot(snap.goal[0] - e.x, snap.goal[1] - e.y), lane=lane_id, wrong_way=wrong_way,
        in_oncoming=in_oncoming)


__all__ = ["Termination", "step_row", "exact_clearance", "END_REASONS", "GOAL", "COLLISION", "STUCK", "END_TIME", "GAP_WAIT",
           "MEASURE_RADIUS_M"]
