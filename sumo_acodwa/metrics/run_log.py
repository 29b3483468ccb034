"""What one ego's run did, step by step: its summary row and its trajectory plot's track (no SUMO).

The SUMO agent (sim/agent.py) and the fleet feed it one step at a time; :meth:`RunLog.summary`
gives the ``summary.csv`` row (docs/outputs.md). :meth:`RunLog.meet` counts what ``sim/watch.py``
saw of the traffic in a step: head-on standoffs in spells (a spell longer than
:data:`~sumo_acodwa.metrics.interaction.STANDOFF_S` is a standoff, its length counted in steps times
the step length, as the FCD judge counts it: :func:`~sumo_acodwa.metrics.interaction.standoff_count`),
the distinct vehicles that braked at their limit because of the ego, and the junction entries from an
unconnected lane.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from sumo_acodwa.config import Config
from sumo_acodwa.metrics.interaction import standoff_count
from sumo_acodwa.metrics.records import RunStats
from sumo_acodwa.planning.controller import Controller
from sumo_acodwa.planning.world import Command, Snapshot


@dataclass
class Track:
    """What an agent drove, for the trajectory plot: its centres, speeds, every route, the moving
    vehicles' centres."""

    xy: list = field(default_factory=list)
    speeds: list = field(default_factory=list)
    routes: list = field(default_factory=list)
    others: dict[str, list] = field(default_factory=dict)


class RunLog:
    """One run's statistics (:class:`~sumo_acodwa.metrics.records.RunStats`), track and rule counts."""

    def __init__(self) -> None:
        self.stats = RunStats()
        self.track = Track()
        self.red_violations = 0
        self._speed_excess = -math.inf
        self.wrong_way_m = 0.0     # driven with the centre on a lane against the heading [m]
        self.in_oncoming_s = 0.0   # with a side of the body over such a lane [s]
        self.gap_wait_s = 0.0      # held for a gap in the oncoming traffic [s]
        self.queue_wait_s = 0.0    # stood in a queue (planning/queue.py) [s]
        self._last_xy: tuple[float, float] | None = None
        self.standoff_steps = 0    # steps in which an oncoming vehicle stood in front of the ego in its lane
        self._spells: list[int] = []   # their spells of consecutive steps, the last one possibly still running
        self._spell_open = False
        self.hard_brakers: set[str] = set()   # vehicles that braked at their limit because of the ego
        self.unconnected: list[str] = []      # junction entries from a lane not leading there (lane->edge@time)
        self._dt = 0.0

    def begin(self, snap: Snapshot, v: float, route: np.ndarray | None) -> None:
        """The first snapshot: where the run starts, at speed ``v``, and its first route's waypoints."""
        self.stats.start_at(snap.ego.x, snap.ego.y)
        if route is not None:
            self.track.routes.append(route)
        self.track.xy.append((snap.ego.x, snap.ego.y))
        self.track.speeds.append(v)
        self._last_xy = (snap.ego.x, snap.ego.y)

    def rules(self, red_crossings: int, v: float, lane_limit_mps: float) -> None:
        """The traffic rules' count of the step: red lights crossed, the speed against the lane's limit."""
        self.red_violations += red_crossings
        self._speed_excess = max(self._speed_excess, v - lane_limit_mps)

    def record(self, snap: Snapshot, cmd: Command, clear: float, compute_ms: float, sumo_hit: bool,
               route: np.ndarray | None, row: dict[str, Any]) -> None:
        """The step that led to ``snap`` (commanded by ``cmd``, ``clear`` the exact clearance after it;
        ``row`` its steps.csv row); ``route``: the waypoints of the route followed (recorded when the
        step replanned)."""
        e, tr = snap.ego, cmd.trace
        if self._last_xy is not None and row.get("wrong_way"):
            self.wrong_way_m += math.hypot(e.x - self._last_xy[0], e.y - self._last_xy[1])
        self._last_xy = (e.x, e.y)
        self.in_oncoming_s += snap.dt if row.get("in_oncoming") else 0.0
        wait = str(row.get("wait") or "")
        self.gap_wait_s += snap.dt if wait.startswith("gap") else 0.0
        self.queue_wait_s += snap.dt if wait.startswith("queue:") else 0.0
        self.stats.add(e.x, e.y, clear, compute_ms, tr.dense, tr.adapted, e.v, sumo_hit, tr.replanned)
        self.track.xy.append((e.x, e.y))
        self.track.speeds.append(e.v)
        if tr.replanned and route is not None:
            self.track.routes.append(route)
        for vid, c in zip(snap.moving.ids, snap.moving.centre):
            self.track.others.setdefault(vid, []).append(c)

    def meet(self, standoff: bool, hard_brakers: Iterable[str], entry: str, time_s: float, dt_s: float) -> None:
        """What the ego's watch saw in the step that led to ``time_s`` (sim/watch.py): a standoff step,
        the vehicles braking at their limit because of the ego, an unconnected entry (``lane->edge``
        or "")."""
        self._dt = dt_s
        if standoff:
            self.standoff_steps += 1
            if self._spell_open:
                self._spells[-1] += 1
            else:
                self._spells.append(1)
        self._spell_open = standoff
        self.hard_brakers.update(hard_brakers)
        if entry:
            self.unconnected.append(f"{entry}@{time_s:.1f}")

    def interaction(self) -> dict[str, Any]:
        """The interaction columns of the summary (docs/outputs.md)."""
        lengths = [n * self._dt for n in self._spells]
        return dict(standoff_s=self.standoff_steps * self._dt, standoffs=standoff_count(lengths),
                    max_standoff_s=max(lengths, default=0.0), hard_brakers=len(self.hard_brakers),
                    unconnected_entries=len(self.unconnected))

    def summary(self, cfg: Config, ctrl: Controller | None, *, scenario: str, ego: str, seed: int, reason: str,
                dt_s: float, wall_s: float, end_detail: str) -> dict[str, Any]:
        """The run's ``summary.csv`` row (docs/outputs.md)."""
        rec = ctrl.recovery if ctrl is not None else None
        first = ctrl.first_route if ctrl is not None else None
        excess = self._speed_excess
        return dict(
            scenario=scenario, ego=ego, planner=cfg.planner.local_planner,
            global_planner=cfg.planner.global_planner, weights=cfg.dwa.weights, seed=seed,
            reached_goal=reason == "goal", collision=reason == "collision", stuck=reason == "stuck",
            end_reason=reason, sim_time_s=self.stats.steps * dt_s,
            oscillations=ctrl.oscillations if ctrl else 0, recoveries=rec.attempts if rec else 0,
            recovery_detail=(f"{rec.state}: {rec.reason}" if rec.reason else rec.state) if rec else "",
            route_length_m=first.length_m if first else math.nan,
            aco_best_iteration=first.best_iteration if first else 0,
            wall_time_s=wall_s, red_light_violations=self.red_violations,
            speed_excess_max_mps=max(excess, 0.0) if math.isfinite(excess) else math.nan,
            end_detail=end_detail, wrong_way_m=self.wrong_way_m, in_oncoming_s=self.in_oncoming_s,
            gap_wait_s=self.gap_wait_s, queue_wait_s=self.queue_wait_s, **self.interaction(),
            **self.stats.summary())
