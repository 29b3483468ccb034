"""``pure-pursuit``: pure pursuit of the route follower's look-ahead point, as a local controller
(planning/control.py).

The arc through the ego and the look-ahead point at distance L, at angle alpha off the
heading, has curvature kappa = 2 sin(alpha) / L. Pure pursuit drives that arc as fast as the
dynamic window and the obstacles allow: among the window's admissible (v, w) candidates
(planning/dwa.py, the same rollouts and speed caps as the DWA) it prefers the one that drives
that arc best, |w - kappa v| against the yaw-rate limit, and, less, the one closest to the
fastest admissible speed; the safety filter then sends the best candidate that exact geometry
confirms, or brakes. No clearance term: staying clear is the route's and the filter's job.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from sumo_acodwa.config import Config, DWAConfig
from sumo_acodwa.planning import dwa
from sumo_acodwa.planning.control import ControlInput, ControlResult
from sumo_acodwa.planning.dwa_control import guarded, safe_command, window
from sumo_acodwa.planning.world import empty_row

#: weight of the speed shortfall against the curvature error [-]
SPEED_WEIGHT = 0.3


@dataclass(frozen=True)
class PursuitRecord:
    """One pure-pursuit step: the curvature pursued [1/m] and the window's size."""

    kappa: float
    n_candidates: int
    n_admissible: int
    oscillation: bool
    dense: bool = False
    adapted: bool = False

    def row(self) -> dict[str, Any]:
        return empty_row() | dict(n_candidates=self.n_candidates, n_admissible=self.n_admissible,
                                  oscillation=self.oscillation)


def pursuit_scores(ev: dwa.Evaluation, inp: ControlInput) -> tuple[np.ndarray, float]:
    """Each candidate's score (higher is better; -inf: inadmissible) and the curvature pursued."""
    ego, veh = inp.snap.ego, inp.veh
    dx, dy = inp.target[0] - ego.x, inp.target[1] - ego.y
    ld = max(math.hypot(dx, dy), 1e-6)
    alpha = math.atan2(dy, dx) - ego.yaw
    kappa = 2.0 * math.sin(alpha) / ld
    v = np.asarray(ev.v, float)
    w = np.asarray(ev.w, float)
    ok = np.asarray(ev.admissible, bool)
    v_hi = float(v[ok].max()) if ok.any() else float(v.max(initial=0.0))
    e_w = np.abs(w - kappa * np.maximum(v, 0.0)) / max(veh.w_max_radps, 1e-6)
    e_v = (v_hi - v) / max(v_hi, 1e-6)
    return np.where(ok, -(e_w + SPEED_WEIGHT * e_v), -np.inf), kappa


class PurePursuitController:
    """Pure pursuit through the safety filter (module doc)."""

    def __init__(self, cfg: DWAConfig, min_clearance_m: float, pass_moving_hold_s: float) -> None:
        self.cfg = cfg
        self.min_clearance_m = min_clearance_m
        self.pass_moving_hold_s = pass_moving_hold_s
        self.guard = dwa.OscillationGuard(cfg)

    @property
    def oscillations(self) -> int:
        return self.guard.events

    def compute(self, inp: ControlInput) -> ControlResult:
        ev = guarded(window(inp, self.cfg, self.min_clearance_m, self.pass_moving_hold_s), self.guard)
        scores, kappa = pursuit_scores(ev, inp)
        v, w, braking = safe_command(ev, scores, inp, self.cfg)
        osc = self.guard.record(w, inp.route_s)
        return ControlResult(v, w, braking, PursuitRecord(kappa, len(ev.v), int(ev.admissible.sum()), osc))


def pure_pursuit(cfg: Config) -> PurePursuitController:
    """``pure-pursuit``: the window and caps of ``dwa.*``."""
    return PurePursuitController(cfg.dwa, cfg.map.min_clearance_m, cfg.traffic.pass_moving_hold_s)
