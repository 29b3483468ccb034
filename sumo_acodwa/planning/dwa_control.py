"""The dynamic window approach as a local controller (planning/control.py), with its scorers.

Every step :class:`DWAController` samples the dynamic window's (v, w) candidates and rolls
them out (planning/dwa.py: arcs, admissibility by clearance, the objective's heading,
clearance and speed terms), lets its *scorer* give each candidate a score, and sends the
best-scored one that exact geometry confirms (planning/safety.py), or brakes. The scorers
are what DWB calls critics, weighted:

- :class:`FixedWeights` (``dwa``): the objective G with the configured weight set at every step;
- :class:`ColonyWeights` (``aco-dwa``): the weights the ant colony adapts to the obstacle
  density and the gaps (planning/weights.py, the paper's eqs 9-12).

An oscillation guard (``dwa.osc_*``) holds one turning direction for a while when the chosen
yaw rate alternates without progress.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Any, Protocol

import numpy as np

from sumo_acodwa.config import AdaptConfig, Config, DWAConfig, weight_set
from sumo_acodwa.planning import dwa, safety
from sumo_acodwa.planning.control import ControlInput, ControlResult
from sumo_acodwa.planning.weights import Adaptation, WeightAdapter, sense


@dataclass(frozen=True)
class Scored:
    """A scorer's answer: one score per candidate of the window (higher is better; -inf or nan:
    never chosen), the (heading, clearance, speed) weights it used, and the colony's adaptation
    when there was one."""

    scores: np.ndarray
    weights: tuple[float, float, float]
    adaptation: Adaptation | None = None


class Scorer(Protocol):
    """Scores the window's candidates ``ev`` of one step."""

    def score(self, ev: dwa.Evaluation, inp: ControlInput) -> Scored: ...


def _triple(w: np.ndarray) -> tuple[float, float, float]:
    return float(w[0]), float(w[1]), float(w[2])


class FixedWeights:
    """The classic DWA: the objective G with one weight set at every step."""

    def __init__(self, weights: tuple[float, float, float]) -> None:
        self.weights = np.asarray(weights, float)

    def score(self, ev: dwa.Evaluation, inp: ControlInput) -> Scored:
        return Scored(ev.scores(self.weights), _triple(self.weights))


class ColonyWeights:
    """The DWA with weights the ant colony adapts in dense areas (planning/weights.py): a weight
    provider on top of the DWA's score matrix. The colony (its pheromone over weight levels) lives
    as long as the scorer; it is made at the first step, for the car of that step."""

    def __init__(self, cfg: AdaptConfig, fixed: tuple[float, float, float], puff_radius_m: float,
                 dist_threshold_m: float) -> None:
        self.cfg = cfg
        self.fixed = fixed
        self.puff_radius_m = puff_radius_m
        self.dist_threshold_m = dist_threshold_m
        self.adapter: WeightAdapter | None = None

    def score(self, ev: dwa.Evaluation, inp: ControlInput) -> Scored:
        if self.adapter is None:
            self.adapter = WeightAdapter(self.cfg, inp.veh, self.puff_radius_m, self.fixed, self.dist_threshold_m)
        ego, snap = inp.snap.ego, inp.snap
        everything = snap.static.concat(inp.traffic) if inp.traffic.n else snap.static
        sensed = sense(ego.x, ego.y, ego.yaw, everything, self.cfg)
        ad = self.adapter.adapt(ev, sensed, ego.x, ego.y, ego.accel, inp.rng,
                                inp.route.polyline(inp.route_s, inp.route_s + self.cfg.sensor_range_m + 5.0))
        w = np.asarray(ad.weights)
        return Scored(ev.scores(w), _triple(w), ad)


@dataclass(frozen=True)
class DWARecord:
    """One DWA step: the window's size, the weights and the colony's adaptation (when there was one),
    whether the oscillation guard caught an alternation; ``tau_best_levels``/``tau_max``: the
    colony's pheromone summary (nan without the colony)."""

    weights: tuple[float, float, float]
    n_candidates: int
    n_admissible: int
    oscillation: bool
    adaptation: Adaptation | None = None
    tau_best_levels: tuple[float, float, float] = (math.nan,) * 3
    tau_max: float = math.nan

    @property
    def dense(self) -> bool:
        return bool(self.adaptation.dense) if self.adaptation else False

    @property
    def adapted(self) -> bool:
        return bool(self.adaptation.adapted) if self.adaptation else False

    def row(self) -> dict[str, Any]:
        ad = self.adaptation
        return dict(w_heading=self.weights[0], w_clearance=self.weights[1], w_speed=self.weights[2],
                    dense=self.dense, n_sensed=ad.n_sensed if ad else 0, gap_m=ad.gap_m if ad else math.nan,
                    gap_passable=ad.gap_passable if ad else False, reward=ad.reward if ad else 0.0,
                    adapted=self.adapted, n_candidates=self.n_candidates, n_admissible=self.n_admissible,
                    oscillation=self.oscillation)


def window(inp: ControlInput, cfg: DWAConfig, min_clearance_m: float, pass_moving_hold_s: float) -> dwa.Evaluation:
    """The DWA's evaluation of the dynamic window under the input's speed cap (all candidates, with
    their admissibility): the rollouts' clearance to the static obstacles from the field, exact where
    the raster bound is in doubt, and to the predicted moving ones."""
    snap = inp.snap
    ego = snap.ego
    L, W = ego.length, ego.width
    here = np.array([[[ego.x, ego.y, ego.yaw]]])
    c_now = float(dwa.exact_static_clearance(inp.field, inp.near_static, here[0], L, W)[0])
    if inp.moving.n:
        c_now = min(c_now, float(dwa.moving_clearance(inp.moving, inp.moving_dims, here, np.zeros(1), L, W,
                                                      cfg.clearance_cap_m)[0, 0]))
    dcfg = cfg
    if inp.passing:
        # in a pass the gap keeper has found the time to finish: a rollout's end pose held still for
        # moving_hold_s in the oncoming lane is a stop the car will not make, and holding it makes every
        # fast candidate inadmissible against an oncoming car far off, so the car would creep
        dcfg = replace(dcfg, moving_hold_s=min(dcfg.moving_hold_s, pass_moving_hold_s))
    return dwa.evaluate(ego, inp.field, inp.moving, inp.moving_dims, inp.target, snap.dt, inp.veh, dcfg,
                        cfg.heading_time_s, c_now, inp.v_cap if math.isfinite(inp.v_cap) else None,
                        min_clearance=min_clearance_m, obstacles=inp.near_static,
                        lanes=None if inp.passing else snap.lanes, keep_lane=inp.keep_lane)


def guarded(ev: dwa.Evaluation, guard: dwa.OscillationGuard) -> dwa.Evaluation:
    """``ev`` restricted to the admissible candidates the oscillation guard allows (all admissible
    ones if it allows none)."""
    allowed = guard.allowed(ev.w)
    if not (ev.admissible & allowed).any():
        allowed = np.ones_like(allowed)
    return ev.restricted(ev.admissible & allowed)


def safe_command(ev: dwa.Evaluation, scores: np.ndarray, inp: ControlInput, cfg: DWAConfig) -> tuple[float, float, bool]:
    """The best-scored candidate of ``ev`` that exact geometry confirms (planning/safety.py), or the
    emergency braking command: (v, w, braking)."""
    moving, mdims = inp.moving, inp.moving_dims
    if cfg.rear_gap_decel_mps2 > 0.0 and moving.n:
        # a vehicle coming from behind its way is its driver's to keep clear of, as in the window (dwa.rear_gaps):
        # braking away from its prediction through the car would steer into the next lane or the oncoming one
        keep = ~dwa.rear_traffic(moving, mdims, inp.snap.ego)
        moving, mdims = moving.subset(keep), mdims[keep]
    k = safety.select(ev, scores, inp.snap, moving, inp.veh, cfg.verify_candidates)
    if k < 0:
        v, w = safety.emergency(ev, inp.snap, moving, mdims, inp.veh, inp.field, cfg)
        return v, w, True
    return float(ev.v[k]), float(ev.w[k]), False


class DWAController:
    """The dynamic window approach with a scorer (module doc)."""

    def __init__(self, cfg: DWAConfig, min_clearance_m: float, pass_moving_hold_s: float, scorer: Scorer) -> None:
        self.cfg = cfg
        self.min_clearance_m = min_clearance_m
        self.pass_moving_hold_s = pass_moving_hold_s
        self.scorer = scorer
        self.guard = dwa.OscillationGuard(cfg)
        #: the last step's window and weights (analysis: G over the window)
        self.last_evaluation: tuple[dwa.Evaluation, np.ndarray] | None = None

    @property
    def oscillations(self) -> int:
        return self.guard.events

    def compute(self, inp: ControlInput) -> ControlResult:
        ev = guarded(window(inp, self.cfg, self.min_clearance_m, self.pass_moving_hold_s), self.guard)
        scored = self.scorer.score(ev, inp)
        self.last_evaluation = (ev, np.asarray(scored.weights))
        v, w, braking = safe_command(ev, scored.scores, inp, self.cfg)
        osc = self.guard.record(w, inp.route_s)
        tau_levels, tau_max = ((math.nan,) * 3, math.nan)
        adapter = getattr(self.scorer, "adapter", None)
        if adapter is not None:
            tau_levels, tau_max = adapter.summary()
        return ControlResult(v, w, braking, DWARecord(scored.weights, len(ev.v), int(ev.admissible.sum()), osc,
                                                      scored.adaptation, tau_levels, tau_max))


def _dwa(cfg: Config, scorer: Scorer) -> DWAController:
    return DWAController(cfg.dwa, cfg.map.min_clearance_m, cfg.traffic.pass_moving_hold_s, scorer)


def fixed_dwa(cfg: Config) -> DWAController:
    """``dwa``: the classic DWA with the weight set ``dwa.weights``."""
    return _dwa(cfg, FixedWeights(weight_set(cfg.dwa.weights)))


def colony_dwa(cfg: Config) -> DWAController:
    """``aco-dwa``: the DWA with the colony's weights (``adapt.*``), ``dwa.weights`` outside dense areas."""
    return _dwa(cfg, ColonyWeights(cfg.adapt, weight_set(cfg.dwa.weights), cfg.map.puff_radius_m,
                                   cfg.dwa.dist_threshold_m))
