"""``pure-pursuit``: pure pursuit of the route follower's look-ahead point, through the same
safety filter as the DWA planners.

The arc through the ego and the look-ahead point at distance L, at angle alpha off the
heading, has curvature kappa = 2 sin(alpha) / L. Each candidate (v, w) of the dynamic window
scores how well it drives that arc, |w - kappa v| against the yaw-rate limit, and, less,
how close it is to the fastest admissible speed; the safety filter then takes the best
candidate that exact geometry confirms. No clearance term: staying clear is the route's
and the filter's job.
"""

from __future__ import annotations

import math

import numpy as np

from sumo_acodwa.config import Config
from sumo_acodwa.planning.local import LocalInput, Scored

#: weight of the speed shortfall against the curvature error [-]
SPEED_WEIGHT = 0.3


class PurePursuit:
    def __init__(self, cfg: Config) -> None:
        self.cfg = cfg

    def score(self, inp: LocalInput) -> Scored:
        ego, ev, veh = inp.snap.ego, inp.ev, inp.veh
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
        scores = np.where(ok, -(e_w + SPEED_WEIGHT * e_v), -np.inf)
        return Scored(scores, tuple(float(x) for x in inp.fixed))  # type: ignore[arg-type]
