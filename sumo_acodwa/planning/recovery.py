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
  ``planner.replan_latency_steps`` control steps; see :mod:`~sumo_acodwa.planning.replan`). A route that starts in reverse is driven as ``backup``:
  the car follows its reverse poses at ``backup_speed_mps`` (the poses are collision-free by
  exact geometry against the static obstacles; a moving vehicle predicted to come near it
  within 3 s hands the car back to the local planner, which has the moving-obstacle rules), and
  then ``track``s the route's first ``recovery.track_m`` forward exactly as planned (the DWA,
  which aims at a look-ahead point, cuts the corners of a path threaded through a narrow gap
  and stalls there again); then ``follow`` resumes on the rest;
- after ``max_attempts`` attempts: ``gave_up``, with the reason of the last failure. An
  attempt that gets the car on (``reset_after_m`` driven after it) gives the budget back: a
  field with several narrow places may need an attempt at each of them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from sumo_acodwa.config import RecoveryConfig

FOLLOW, WAIT, PLAN, BACKUP, TRACK, GAVE_UP = "follow", "wait", "plan", "backup", "track", "gave_up"
MANOEUVRE_STATES = (PLAN, BACKUP, TRACK)   # the car moves (or holds) on the recovery's orders, not the route's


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
    _odo_m: float = 0.0          # distance driven while following [m]
    _odo_at_attempt: float = 0.0
    _last_t: float | None = None

    def stalled(self, time_s: float, s_route: float, v: float, held_by_rules: bool) -> bool:
        """Whether the car, following, has made no progress for ``stall_s`` (the timer restarts
        with progress, with motion, and while the rules hold it)."""
        if not self.cfg.enabled or self.state != FOLLOW:
            self._last_t = None
            return False
        if self._last_t is not None:
            self._odo_m += abs(v) * max(0.0, time_s - self._last_t)
        self._last_t = time_s
        if self.attempts and self._odo_m - self._odo_at_attempt >= self.cfg.reset_after_m:
            self.attempts = 0
        if self._since is None or s_route > self._best_s + self.cfg.stall_progress_m or abs(v) > 0.2 \
                or held_by_rules:
            self._best_s = max(self._best_s, s_route)
            self._since = time_s
            return False
        return time_s - self._since >= self.cfg.stall_s

    def restart_timer(self, time_s: float) -> None:
        self._since = time_s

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
        self.state = BACKUP if self._dir[min(1, len(self._dir) - 1)] < 0 else TRACK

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

    def ahead(self, times: np.ndarray) -> np.ndarray:
        """The manoeuvre's poses ``(T, 3)`` after ``times`` [s] from now (the last pose held)."""
        end = float(self._back_s[-1])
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
