"""Configuration: frozen dataclasses holding the paper's defaults; TOML in, TOML out.

Every field carries its unit in its name (``_m``, ``_s``, ``_mps`` ...) and its
valid range in its metadata. :func:`config_from_dict` rejects an unknown key or
an out-of-range value with a :class:`~sumo_acodwa.errors.ConfigError` that names
it (``dwa.predict_time_s = -1.0: must be > 0``).

Sections (TOML tables): ``vehicle``, ``map``, ``aco``, ``dwa``, ``adapt``,
``planner``, ``hybrid``, ``recovery``, ``run``, ``rules``, ``traffic``, ``mppi``. Table references are to the paper (Tables 1 and 2).
"""

from __future__ import annotations

import dataclasses
import json
import math
import sys
from collections.abc import Mapping
from dataclasses import dataclass, field, fields
from pathlib import Path
from typing import Any

from sumo_acodwa import registry
from sumo_acodwa.errors import ConfigError

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib


def _f(default: Any, lo: float | None = None, hi: float | None = None, *,
       lo_open: bool = False, choices: tuple | None = None, doc: str = "") -> Any:
    """A dataclass field with its valid range (``lo``/``hi``) or its choices."""
    return field(default=default, metadata={"lo": lo, "hi": hi, "lo_open": lo_open,
                                            "choices": choices, "doc": doc})


# Named fixed weight sets (heading l, clearance m, speed n) of classic DWA.
# Each set is normalised to sum 1 before use (paper, step 6).
WEIGHT_SETS: dict[str, tuple[float, float, float]] = {
    # The project's classic default: heading-led, as in most DWA set-ups.
    "default": (0.6, 0.25, 0.15),
    # Paper Fig. 1: all weight coefficients large.
    "fig1_high": (0.9, 0.9, 0.9),
    # Paper Fig. 2: small angle (heading) weight.
    "fig2_low_heading": (0.2, 0.9, 0.9),
    # Paper Fig. 3: small distance and speed weights.
    "fig3_low_dist_speed": (0.9, 0.2, 0.2),
    # Clearance-led and speed-led sets, for sweeps.
    "cautious": (0.4, 0.5, 0.1),
    "fast": (0.5, 0.15, 0.35),
}


@dataclass(frozen=True)
class VehicleConfig:
    """Ego kinematic limits (length and width in SUMO: the ego's vType's unless set here, see them)."""

    length_m: float = _f(4.5, 0.5, 30.0, doc="footprint length [m]; in SUMO the ego's vType length, unless set "
                         "here to other than 4.5 (the SUMO vehicle is then given it)")
    width_m: float = _f(1.8, 0.3, 5.0, doc="footprint width [m]; in SUMO the ego's vType width, unless set "
                        "here to other than 1.8 (the SUMO vehicle is then given it)")
    v_max_mps: float = _f(13.89, 0.1, 70.0, doc="u_amax of eq 4 [m/s] (50 km/h)")
    accel_mps2: float = _f(2.5, 0.0, 20.0, lo_open=True, doc="max acceleration, upper edge of eq 6 [m/s^2]")
    decel_mps2: float = _f(4.5, 0.0, 20.0, lo_open=True, doc="max deceleration, lower edge of eq 6 [m/s^2]")
    brake_decel_mps2: float = _f(4.5, 0.0, 20.0, lo_open=True, doc="braking used in eq 5 [m/s^2]")
    w_max_radps: float = _f(1.0, 0.0, 10.0, lo_open=True, doc="omega_rmax of eq 4 [rad/s]")
    dw_max_radps2: float = _f(2.0, 0.0, 50.0, lo_open=True, doc="max yaw acceleration, eq 6 [rad/s^2]")
    brake_yaw_decel_radps2: float = _f(2.0, 0.0, 50.0, lo_open=True, doc="yaw braking used in eq 5 [rad/s^2]")
    curvature_limit: bool = _f(True, doc="enforce |w| <= v tan(max_steer) / wheelbase (a car cannot turn on the spot)")
    max_steer_rad: float = _f(0.5, 0.0, 1.5, lo_open=True,
                              doc="max steering angle [rad]; turning radius R = wheelbase / tan(max_steer) = "
                                  "4.94 m at the defaults, a passenger car's ~5 m")
    wheelbase_m: float = _f(2.7, 0.1, 20.0, doc="wheelbase [m]")


@dataclass(frozen=True)
class MapConfig:
    """Raster map (the paper's 'raster method')."""

    puff_radius_m: float = _f(0.5, 0.0, 5.0, doc="Table 1 puffing radius: obstacle inflation [m]")
    field_cell_m: float = _f(0.1, 0.02, 1.0, doc="cell of the fine clearance field used by DWA [m]")
    route_cell_m: float = _f(0.5, 0.1, 10.0, doc="cell of the route grid used by ACO / A* [m]")
    route_margin_m: float = _f(0.3, 0.0, 5.0, doc="extra inflation of the route grid, room to steer a long car through a gap [m]")
    area_margin_m: float = _f(30.0, 0.0, 1000.0, doc="margin of the planning area around start and goal [m]")
    min_clearance_m: float = _f(0.2, 0.0, 2.0, doc="hard minimum clearance of the footprint: route cells are lethal "
                                "within half the ego's width plus this, and the DWA creeps down to it [m]")
    cost_scale: float = _f(3.0, 0.0, 1000.0, doc="route cost factor at the lethal edge, falling to 0 at half width + "
                           "puff radius + route margin (the graded costmap; 0 = lethal zone only)")


@dataclass(frozen=True)
class ACOConfig:
    """Ant colony global route (eqs 1-3), Table 2 defaults."""

    iterations: int = _f(100, 1, 100000, doc="K, Table 2")
    ants: int = _f(80, 1, 100000, doc="M, Table 2")
    alpha: float = _f(2.0, 0.0, 20.0, doc="pheromone exponent, Table 2")
    beta: float = _f(7.0, 0.0, 50.0, doc="heuristic exponent, Table 2")
    rho: float = _f(0.2, 0.0, 1.0, doc="evaporation, Table 2")
    q: float = _f(100.0, 0.0, 1e9, lo_open=True, doc="pheromone intensity Q, Table 2")
    tau0: float = _f(0.0, 0.0, 1e12, doc="initial pheromone; 0 = auto: ants * Q / cell, a whole colony's deposit on one edge")
    deposit: str = _f("ant-quantity", choices=("ant-quantity", "ant-cycle"),
                      doc="eq 3: Q/D_ij per edge (ant-quantity, the paper's) or Q/L_k (ant-cycle)")
    heuristic: str = _f("goal-distance", choices=("goal-distance", "edge-length"),
                        doc="eq 2: 1/(distance to goal) (project reading) or 1/D_ij (literal)")
    mmas: bool = _f(False, doc="MAX-MIN bounds on pheromone")
    mmas_ratio: float = _f(50.0, 1.0, 1e6, doc="tau_max / tau_min under MMAS")
    max_walk_factor: float = _f(4.0, 1.0, 100.0, doc="an ant gives up after this many x (free cells)^0.5 x 10 steps")
    straggler_factor: float = _f(2.0, 1.0, 1000.0, doc="an iteration ends when its walks reach this many x the first arrival's steps")


@dataclass(frozen=True)
class DWAConfig:
    """Dynamic window approach (eqs 4-8), Table 1 defaults."""

    v_res_mps: float = _f(0.02, 0.001, 5.0, doc="Table 1 linear speed resolution [m/s]")
    w_res_radps: float = _f(math.radians(1.0), 1e-4, 1.0, doc="Table 1 angular resolution '1', read as 1 deg/s [rad/s]")
    predict_time_s: float = _f(3.0, 0.0, 30.0, lo_open=True, doc="Table 1 prediction time '30', read as 3.0 s")
    sample_dt_s: float = _f(0.5, 0.001, 5.0, doc="rollout sample spacing in time, upper bound [s]")
    max_sample_spacing_m: float = _f(1.0, 0.05, 5.0, doc="largest move of any footprint point between rollout samples [m]")
    footprint_spacing_m: float = _f(0.5, 0.05, 2.0, doc="spacing of the footprint's boundary samples [m]")
    dist_threshold_m: float = _f(0.5, 0.0, 5.0, doc="Table 1 distance threshold: clearance a chosen trajectory keeps [m]")
    creep_speed_mps: float = _f(1.0, 0.0, 10.0, doc="at or below this speed a trajectory may keep only map.min_clearance_m "
                                "(a driver squeezing past); the threshold grows linearly to dist_threshold_m at twice it [m/s]")
    dist_term: str = _f("free-distance", choices=("free-distance", "clearance"),
                        doc="eq 8 dist: arc length before contact (Fox et al.) or smallest clearance along the rollout")
    dist_cap_m: float = _f(50.0, 0.1, 500.0, doc="cap of the free-distance dist term [m]")
    dist_curvature_tol: float = _f(0.0, 0.0, 1.0, doc="> 0: the free-distance dist term belongs to the arc's "
                                   "curvature (Fox et al.): an arc clear through its horizon takes the least free "
                                   "distance of the hit arcs within this of its curvature, at least its own reach, "
                                   "not the cap; 0.01 ends the creep round a van but drives faster into junctions "
                                   "and passes (off: docs/results.md section 7, 'Why the swing-out creeps') [1/m]")
    clearance_cap_m: float = _f(3.0, 0.1, 50.0, doc="cap of the clearance dist term, and of the clearance field [m]")
    normalisation: str = _f("minmax", choices=("minmax", "max"), doc="eq 8 terms: min-max over the admissible set (with floors), or / max")
    floor_heading_rad: float = _f(0.2, 0.0, 10.0, doc="smallest heading spread mapped onto [0, 1] [rad]")
    floor_dist_m: float = _f(1.0, 0.0, 100.0, doc="smallest dist spread mapped onto [0, 1] [m]")
    floor_speed_mps: float = _f(0.5, 0.0, 10.0, doc="smallest speed spread mapped onto [0, 1] [m/s]")
    heading_time_s: float = _f(1.0, 0.0, 30.0, doc="the heading term is taken at the rollout pose this far ahead [s]")
    weights: str = _f("default", choices=tuple(WEIGHT_SETS), doc="fixed (l, m, n) set of classic DWA")
    osc_window: int = _f(20, 4, 1000, doc="steps watched by the oscillation guard")
    osc_sign_changes: int = _f(4, 2, 1000, doc="yaw-rate sign changes in the window that count as oscillation")
    osc_progress_m: float = _f(1.0, 0.0, 100.0, doc="progress to target below which alternation is oscillation [m]")
    osc_commit_steps: int = _f(15, 1, 1000, doc="steps the guard holds one turning direction")
    moving_hold_s: float = _f(3.0, 0.0, 30.0, doc="a rollout's end pose must stay clear of moving obstacles this much longer [s]")
    verify_candidates: int = _f(32, 1, 100000, doc="best candidates checked with exact geometry before one is sent")
    escape_inside: bool = _f(True, doc="a car standing inside the distance threshold with no admissible candidate may "
                             "take the candidates that bring it nearer to nothing (clearance non-decreasing, never a contact)")
    rear_gap_decel_mps2: float = _f(4.0, 0.0, 20.0, doc="gap acceptance for a vehicle coming from behind the ego's way: "
                                    "a candidate that puts the body into its lane is admissible only where it could "
                                    "stay behind braking at this deceleration (its reaction, its stopping distance less "
                                    "the ego's and rear_gap_margin_m within the gap; MOBIL's safe braking, 4 m/s^2); "
                                    "the vehicle is no reason to escape either way, and a vehicle behind the ego in its "
                                    "lane is its own driver's; 0 disables (every vehicle is predicted at its speed "
                                    "through the ego) [m/s^2]")
    rear_gap_reaction_s: float = _f(0.5, 0.0, 10.0, doc="the reaction time of a vehicle from behind in the gap "
                                    "acceptance (dwa.rear_gap_decel_mps2) [s]")
    rear_gap_margin_m: float = _f(2.5, 0.0, 50.0, doc="the gap a vehicle from behind keeps to the ego when it has "
                                  "braked (dwa.rear_gap_decel_mps2; SUMO's default minGap) [m]")


@dataclass(frozen=True)
class FollowerConfig:
    """Route following (planning/follower.py): the look-ahead point and the speed caps of the route ahead."""

    lookahead_min_m: float = _f(8.0, 0.5, 200.0, doc="look-ahead target distance on the route, minimum [m]")
    lookahead_time_s: float = _f(1.5, 0.0, 20.0, doc="look-ahead grows with speed by this time [s]")
    lookahead_visible: bool = _f(True, doc="pull the look-ahead point back until the route grid sees it")
    approach_decel_mps2: float = _f(2.0, 0.0, 20.0, doc="speed cap sqrt(2 a d) + 1 m/s near the goal; 0 disables")
    corner_turn_m: float = _f(4.0, 0.1, 1000.0, doc="a bend turning by phi within this distance is taken at "
                              "w_max * this / phi (w_max * R on a bend of radius R) [m]")
    corner_decel_mps2: float = _f(2.0, 0.0, 20.0, doc="braking assumed ahead of route corners; 0 disables the corner cap")
    corner_lateral_accel_mps2: float = _f(6.0, 0.0, 20.0, doc="a bend of radius R = corner_turn_m / phi is also taken at "
                                          "no more than sqrt(this * R), the lateral acceleration a driver accepts; "
                                          "0: the yaw-rate limit alone [m/s^2]")
    passage_decel_mps2: float = _f(2.0, 0.0, 20.0, doc="braking assumed ahead of narrow stretches of the route (clearance "
                                   "below dwa.dist_threshold_m), which are approached down to dwa.creep_speed_mps; 0 disables")


@dataclass(frozen=True)
class AdaptConfig:
    """ACO adaptation of the DWA weights (eqs 9-12)."""

    sensor_range_m: float = _f(20.0, 1.0, 500.0, doc="obstacles sensed within this range, forward half-plane [m]")
    dense_threshold: int = _f(3, 1, 1000, doc="M above or at this count makes the area dense")
    max_sensed: int = _f(12, 2, 200, doc="nearest obstacles kept for the gap pairs")
    levels: tuple = _f((0.1, 0.3, 0.5, 0.7, 0.9), doc="discrete levels each weight takes, in (0, 1]")
    ants: int = _f(10, 1, 1000, doc="ants per control step")
    iterations: int = _f(2, 1, 100, doc="colony iterations per control step")
    alpha: float = _f(2.0, 0.0, 20.0, doc="eq 1 exponent on pheromone over weight levels")
    rho: float = _f(0.2, 0.0, 1.0, doc="evaporation per iteration")
    tau0: float = _f(1.0, 0.0, 1e6, lo_open=True, doc="initial pheromone of every level")
    tau_min: float = _f(0.05, 0.0, 1e6, lo_open=True, doc="lower pheromone bound")
    tau_max: float = _f(5.0, 0.0, 1e6, lo_open=True, doc="upper pheromone bound")
    sigma: float = _f(0.9, 0.0, 10.0, lo_open=True, doc="inflation influence coefficient of eqs 11-12")
    a_coef_mps: float = _f(0.2, 0.0, 100.0, doc="a of eq 10 [m/s]")
    b_coef_mps: float = _f(0.05, 0.0, 100.0, doc="b of eq 10 [m/s]")
    epsilon_m: float = _f(0.5, 0.0, 100.0, doc="epsilon of eq 12 [m]")
    route_gaps_only: bool = _f(True, doc="only gaps the global route passes through earn pheromone")
    reward_max: float = _f(10.0, 0.0, 1e6, lo_open=True, doc="clip of the eq 12 deposit (guards its pole)")
    gate: bool = _f(True, doc="reward an ant only if its choice keeps up with the fixed weights' choice (heading, free time)")
    gate_heading_rad: float = _f(0.3, 0.0, 10.0, doc="largest loss of the raw heading term against the fixed choice [rad]")
    gate_free: bool = _f(True, doc="with gate: the ant's choice must keep the distance threshold as long as the fixed choice")
    weights_from: str = _f("pheromone", choices=("best", "pheromone"), doc="step weights: the best ant's, or the pheromone-expected levels")
    final_gate: bool = _f(True, doc="use the step's weights only if their choice passes the gate, else the fixed weights")


@dataclass(frozen=True)
class PlannerConfig:
    """Which planners run, and the goal tolerance."""

    local_planner: str = _f("aco-dwa", choices=registry.LOCAL_NAMES,
                            doc="local planner: " + registry.help_text(registry.LOCAL_PLANNERS))
    global_planner: str = _f("aco", choices=registry.GLOBAL_NAMES,
                             doc="global planner: " + registry.help_text(registry.GLOBAL_PLANNERS))
    refine: str = _f("hybrid", choices=("hybrid", "none"),
                     doc="make the grid route drivable: Hybrid A* for the ego's rectangle and turning radius in a "
                     "corridor around it (hybrid), or follow the grid route's waypoints as they are (none)")
    refine_corridor_m: float = _f(4.0, 0.5, 100.0, doc="half width of the corridor around the grid route in which "
                                  "the refinement searches [m]")
    goal_tolerance_m: float = _f(2.0, 0.0, 100.0, lo_open=True, doc="goal reached when the centre is this close [m]")
    replan_deviation_m: float = _f(6.0, 0.5, 1000.0, doc="replan the route when the ego strays this far from it [m]")
    replan_latency_steps: int = _f(10, 0, 1000, doc="a replan runs in a worker thread while the car drives on (or, "
                                   "stalled, holds still); its route is taken this many control steps after the "
                                   "request (fixed, so runs repeat); 0 = inside the requesting step, blocking it")
    replan_budget_ms: float = _f(50.0, 0.0, 1e5, doc="computation a replan gets per control step: a job needing more "
                                 "than replan_latency_steps of it is taken when it would have finished at this rate, "
                                 "counted in planner work (Hybrid A* expansions, ant moves), not measured, so runs "
                                 "repeat; the car follows the old route or holds still meanwhile. 0 = no limit: the "
                                 "loop waits at replan_latency_steps for however long the job takes [ms]")
    wrong_way_cost: float = _f(2.0, 0.0, 1000.0, doc="with a lane map (SUMO networks): extra route cost per metre "
                               "driven against a lane's direction (heading more than ~107 deg off it), in metres of "
                               "free road; allowed, to pass an obstacle, but dear; 0 = off [-]")
    off_route_cost: float = _f(0.3, 0.0, 1000.0, doc="with a lane map: extra route cost per metre on lanes not of the "
                               "ego's SUMO route edges (junctions free), so the route keeps to them; 0 = off [-]")
    lane_body_cost: float = _f(2.0, 0.0, 1000.0, doc="with a lane map: extra route cost per metre, times the share of "
                               "the car's width over its lane's edge, where that side lies on a lane against the "
                               "heading (the body over the oncoming lane; docs/algorithm.md): the passes through "
                               "the oncoming lane end with the blockages (docs/results.md section 7). 0 = off "
                               "(examples/free_lanes.toml) [-]")


@dataclass(frozen=True)
class HybridConfig:
    """Kinematic Hybrid A* over (x, y, heading) for the ego's rectangle (planning/hybrid_astar.py)."""

    heading_bins: int = _f(72, 8, 720, doc="heading cells of the closed set (72 = 5 deg)")
    xy_cell_m: float = _f(0.5, 0.05, 5.0, doc="position cell of the closed set [m]")
    step_m: float = _f(1.5, 0.1, 10.0, doc="arc length of one motion primitive [m]")
    steer_samples: int = _f(9, 2, 31, doc="curvatures per direction, evenly in [-1/R, 1/R] (odd: straight included)")
    reverse: bool = _f(False, doc="allow reverse arcs (the caller may override per call)")
    reverse_penalty: float = _f(2.0, 1.0, 100.0, doc="cost factor on reverse arc length")
    direction_change_penalty_m: float = _f(5.0, 0.0, 1000.0, doc="cost of a cusp (forward <-> reverse) [m]")
    steer_penalty: float = _f(2.0, 0.0, 100.0, doc="extra cost per metre at full steering, times |curvature| R")
    steer_change_penalty: float = _f(1.0, 0.0, 100.0, doc="extra cost per metre of a change of curvature, times |dk| R")
    clearance_weight: float = _f(1.0, 0.0, 100.0, doc="extra cost per metre driven with no clearance beyond the margin")
    clearance_reach_m: float = _f(1.0, 0.0, 20.0, doc="beyond the margin, the clearance cost falls linearly to 0 here [m]")
    lane_clearance_floor: bool = _f(False, doc="with a lane map: the clearance cost at the margin is at least the lane "
                                    "term's most a metre (planner.wrong_way_cost + planner.lane_body_cost / 2), so the "
                                    "route past a van keeps dwa.dist_threshold_m (docs/algorithm.md 'Lanes and "
                                    "directions'); off: the passes it frees cost gaps and brought oncoming cars to "
                                    "brake on fresh streets (docs/results.md section 7)")
    analytic_every: int = _f(5, 1, 100000, doc="try the analytic (Dubins / Reeds-Shepp) expansion every N expansions")
    analytic_near_m: float = _f(12.0, 0.0, 1000.0, doc="and at every expansion this close to the goal [m]")
    max_expansions: int = _f(200000, 100, 100000000, doc="give up (NoPathError) after this many expansions")
    margin_m: float = _f(0.2, 0.0, 5.0, doc="hard minimum clearance of the rectangle, the squeeze a driver accepts [m]")
    heuristic_cell_m: float = _f(0.5, 0.05, 5.0, doc="cell of the 2D obstacle-aware cost-to-go grid [m]")
    heuristic_weight: float = _f(1.5, 1.0, 10.0, doc="weighted A*: f = g + weight * h")
    sample_spacing_m: float = _f(0.1, 0.01, 1.0, doc="largest move of any footprint point between checked samples [m]")
    goal_heading_tol_rad: float = _f(0.1, 0.0, 3.2, doc="with a goal heading: a node within the position tolerance "
                                     "ends the search when its heading is this close [rad]")
    max_time_s: float = _f(0.0, 0.0, 1e6, doc="give up after this long; 0 = no limit [s]")


@dataclass(frozen=True)
class RecoveryConfig:
    """Recovery when the car makes no progress (planning/recovery.py; Nav2's replan -> back up -> wait)."""

    enabled: bool = _f(True, doc="replan, back up and wait when stalled; false: stand until the run's stuck limit")
    stall_s: float = _f(4.0, 0.1, 1000.0, doc="no progress along the route for this long counts as stalled [s]")
    stall_progress_m: float = _f(0.5, 0.0, 100.0, doc="progress along the route that resets the stall timer [m]")
    max_attempts: int = _f(4, 1, 100, doc="replan/back-up attempts before giving up")
    reset_after_m: float = _f(20.0, 0.0, 1e6, lo_open=True, doc="driving this far after an attempt gives the attempts back: "
                              "the budget is for one place, not for the whole field [m]")
    backup_speed_mps: float = _f(1.0, 0.1, 5.0, doc="speed of the recovery manoeuvre (backing up, then tracking) [m/s]")
    track_m: float = _f(15.0, 0.0, 500.0, doc="after a recovery replan, drive this much of the route forward exactly "
                        "as planned before the local planner takes over again [m]")
    wait_near_m: float = _f(8.0, 0.0, 200.0, doc="with a moving vehicle this close, a stalled car waits first [m]")
    max_wait_s: float = _f(10.0, 0.0, 1000.0, doc="longest wait for traffic before replanning anyway [s]")
    queue_gap_m: float = _f(6.0, 0.0, 100.0, doc="a car standing with a vehicle of the traffic standing at most this far "
                            "ahead of its front, in its way and heading its way, waits in a queue: no stall "
                            "(planning/queue.py) [m]")
    queue_wait_max_s: float = _f(180.0, 0.0, 1e6, doc="queue waits count as progress up to this long in all; then a "
                                 "car standing in a queue is stalled as any other [s]")
    yield_max_s: float = _f(30.0, 0.0, 1e6, doc="a car stalled in a mutual wait with another agent of this planner "
                            "that goes first backs out of its way and stands (wait yield:<agent>, counted as progress, "
                            "no attempt spent) up to this long in all; 0: never yields (planning/recovery.py) [s]")


@dataclass(frozen=True)
class RunConfig:
    """Co-simulation settings (used by sim/, ignored by the planning core)."""

    stuck_time_s: float = _f(30.0, 0.0, 1e6, lo_open=True, doc="end the run after this long without progress [s]")
    stuck_progress_m: float = _f(1.0, 0.0, 1e6, doc="progress towards the goal, or along the route being followed, that resets the stuck timer [m]")
    context_radius_m: float = _f(100.0, 1.0, 5000.0, doc="radius of the context subscription for moving traffic "
                                 "[m]; two cars closing at 2 x 13.9 m/s cover 60 m in the 3 s horizon and a stop "
                                 "(with traffic.gap_acceptance, at least traffic.sight_m)")
    max_sim_time_s: float = _f(0.0, 0.0, 1e7, doc="extra time limit on the run; 0 = SUMO's end time only [s]")
    settle_steps: int = _f(5, 0, 1000, doc="before the first plan, hold the ego at its start while the static world still "
                           "changes (vehicles reaching their stops and parking spaces), at most this many steps")
    traffic_sees_footprint: bool = _f(True, doc="SUMO vehicles on a lane the ego's body covers, other than the one SUMO "
                                      "maps its front bumper to, brake for it as for a standing leader (sim/footprint.py)")
    at_goal: str = _f("remove", choices=("remove", "release"), doc="at its goal the ego leaves the network "
                      "(remove), or is handed back to SUMO's driver and drives on along its route (release)")
    on_stuck: str = _f("remove", choices=("remove", "release", "hold"), doc="an ego that ends stuck (or gap_wait) "
                       "leaves the network, as SUMO's time-to-teleport takes a stuck car out of the way (remove), is "
                       "handed back to SUMO's driver (release: it does not see POIs), or stands where it stopped "
                       "until the end (hold: it blocks every car behind it); summary.csv's end_detail says which")


@dataclass(frozen=True)
class RulesConfig:
    """Traffic rules for the ego on SUMO networks (sim/rules.py): speed limits, signals, yielding.

    Not in the paper. The rules reach the planner only as a speed cap and as virtual
    standing obstacles (stop lines), so the DWA brakes for them by its own admissibility.
    """

    enabled: bool = _f(True, doc="obey speed limits, traffic lights and right of way (false: measured only)")
    limit_decel_mps2: float = _f(2.0, 0.0, 20.0, lo_open=True,
                                 doc="braking assumed towards a slower lane ahead: cap sqrt(v_lane^2 + 2 a d) [m/s^2]")
    yellow_decel_mps2: float = _f(3.0, 0.0, 20.0, lo_open=True,
                                  doc="at yellow, stop if the stop line can be reached braking at most this [m/s^2]")
    yield_gap_s: float = _f(1.5, 0.0, 60.0, doc="time gap kept to a priority foe's occupancy of the conflict area [s]")
    foe_horizon_s: float = _f(10.0, 0.0, 120.0, lo_open=True, doc="foes reaching the conflict area later than this are ignored [s]")
    conflict_margin_m: float = _f(1.0, 0.0, 20.0, doc="the conflict area of two junction lanes, grown by this on either side [m]")
    stop_line_offset_m: float = _f(0.5, 0.0, 20.0, doc="the virtual stop line stands this far before the real one [m]")
    lookahead_m: float = _f(150.0, 1.0, 5000.0, doc="signals and junctions are read up to this far ahead on the route [m]")


@dataclass(frozen=True)
class TrafficConfig:
    """The ego as a road user among oncoming traffic (planning/oncoming.py): before the route takes
    the car's body over a lane of the opposite direction (to pass parked cars on a two-way street),
    it waits, wholly in its own lane, until the oncoming traffic leaves a gap to finish the pass.

    Not in the paper. Works on SUMO networks (it needs the lane map's directions)."""

    gap_acceptance: bool = _f(True, doc="wait behind a blockage until the oncoming lane is free for the whole "
                              "pass (false: enter the oncoming lane whenever the local planner finds room; "
                              "examples/free_lanes.toml turns it off with planner.lane_body_cost; docs/results.md "
                              "section 7 says what each does)")
    gap_margin_s: float = _f(1.5, 0.0, 60.0, doc="time an oncoming vehicle must still need to reach the end of the "
                             "pass when the ego has finished it [s]")
    pass_speed_mps: float = _f(8.0, 0.5, 40.0, doc="the speed assumed for a pass through the oncoming lane "
                               "(the lane's limit if lower): once lined up beside a parked row at the kerb the local "
                               "planner speeds up at its limit to 10-12 m/s (fields 75022 and 75030) [m/s]")
    pass_accel_mps2: float = _f(2.5, 0.1, 10.0, doc="the acceleration assumed from the wait to the pass speed, and the "
                                "braking before a standing vehicle in the pass: the local planner's, "
                                "vehicle.accel_mps2 at the defaults [m/s^2]")
    pass_narrow_mps: float = _f(2.0, 0.1, 40.0, doc="the speed assumed where a pass is narrow (pass_narrow_m), and "
                                "where the car swings out round the blockage's first obstacle at less than that speed: "
                                "the local planner creeps past a stopped car or a van standing well into the lane at "
                                "1-2 m/s, swings out behind a parked row from its wait at about 2 m/s, and passes a "
                                "row of parked cars at the kerb near pass_speed_mps [m/s]")
    pass_narrow_m: float = _f(1.25, 0.0, 10.0, doc="a pass is narrow where a car centred in the free width of the road "
                              "beside the obstacles keeps less than this to either side (a 2.1 m van 0.3 m left of its "
                              "3.2 m lane's centre on a street of one lane each way leaves 0.8 m, a parked car at the "
                              "kerb 1.4 m) [m]")
    return_s: float = _f(0.0, 0.0, 10.0, doc="the ego's body is taken to be back in its own lane this long after the "
                         "route's end of the pass, at the speed it leaves the pass at: the room an oncoming vehicle is left "
                         "is counted from there (the body gets back 8-34 m after the blockage at 6-14 m/s) [s]")
    oncoming_reaction_s: float = _f(0.0, 0.0, 10.0, doc="an oncoming vehicle is left its speed times this on top of its "
                                    "way to a stop (SUMO's drivers keep a safe gap of v tau + v^2 / 2b, tau 1 s: nearer "
                                    "to the ego's body over their lane they brake at their limit) [s]")
    wait_decel_mps2: float = _f(3.0, 0.1, 20.0, doc="the ego waits before a pass only if it can stop before it "
                                "braking at most this; closer, it is committed [m/s^2]")
    exit_buffer_m: float = _f(6.0, 0.0, 100.0, doc="room kept between the end of the pass and an oncoming "
                              "vehicle's front, beyond the way it needs to stop [m]")
    oncoming_decel_mps2: float = _f(4.0, 0.1, 20.0, doc="an oncoming vehicle is left the way to a stop at this "
                                    "deceleration beyond the end of the pass (SUMO's drivers brake for the ego's "
                                    "body over their lane: sim/footprint.py) [m/s^2]")
    row_by_row: bool = _f(False, doc="cut a blockage's stretch into one pass per row where the own lane between two "
                          "rows holds the swing in, a stand wholly in the lane and the swing out (27-29 m with a "
                          "4.5 m car; planning/oncoming.py tuck_fits), each with its own gap decision (the next pass's gap "
                          "is checked from inside the current one either way: the car pulls in between the rows and "
                          "waits there when it is not there); the first wait line stands at most 9 m before the blockage "
                          "(false, the default: one pass per stretch of the route, two rows between which the route "
                          "lingers over the centre line timed as one long pass; docs/results.md section 7 says why)")
    gone_by: bool = _f(False, doc="an ego wholly in its own lane lets an oncoming vehicle count as gone by once its rear "
                       "will have passed the ego's front before the body nears the oncoming lanes (gone_by_margin_m), "
                       "and rolls on in its lane beside it until it has, so that it leaves at the start of the gap "
                       "behind it (false, the default: the vehicle counts until its rear has passed the ego's rear; "
                       "docs/results.md section 7 says what each does)")
    gone_by_margin_m: float = _f(0.4, 0.0, 2.0, doc="with gone_by: an oncoming vehicle counts as gone by only if its "
                                 "rear will have passed the ego's front before the body, driven along the route as the "
                                 "pass is timed, comes within this of the oncoming lanes, and only for an ego whose body "
                                 "keeps this now; until the vehicle has passed the ego's front a standing virtual wall "
                                 "along the divide keeps the body about this far off the oncoming lanes at speed (about "
                                 "0.2 m creeping). A car centred in its 3.2 m lane keeps 0.7 m from the divide, so the "
                                 "vehicle going by keeps about this plus 0.7 m from the ego [m]")
    merge_gap_m: float = _f(12.0, 0.0, 200.0, doc="stretches in the oncoming lane closer than this are passed as one "
                            "(a row of parked cars with short gaps between them) [m]")
    sight_m: float = _f(600.0, 0.0, 5000.0, doc="an oncoming vehicle is assumed just beyond this distance from the ego, "
                        "driving at the lane's limit: one not yet seen may be there; the context subscription reaches "
                        "this far. A pass of a 35 m row of parked cars from the wait point takes about 14 s; with "
                        "250 m an unseen car at 50 km/h is at its end in 11 s, and the ego never went; with 400 m no "
                        "pass longer than about 100 m (25 s from a stand) is ever taken, on an empty street too; a car "
                        "that does come into sight aborts the pass while it can be aborted [m]")
    lateral_reach_m: float = _f(7.0, 0.5, 50.0, doc="vehicles within this of the route count as on the ego's street [m]")
    lane_margin_m: float = _f(1.0, 0.0, 20.0, doc="a vehicle closes the gap only if its body comes within this of "
                              "the depth the pass's body enters the oncoming lanes (measured from the centre line): "
                              "a car in the outer oncoming lane of two does not, unless the pass enters that lane [m]")
    pass_moving_hold_s: float = _f(0.5, 0.0, 30.0, doc="during a pass the gap keeper has let the ego into, a "
                                   "rollout's end pose is held clear of moving vehicles this long (dwa.moving_hold_s "
                                   "elsewhere) [s]")
    pass_from_pull_out: bool = _f(True, doc="a pass the gap keeper lets the ego into starts where the route leaves "
                                  "its lane's centre for it (the swing-out), not at the stretch's entry: from there "
                                  "the local controller drives it as a pass (pass_moving_hold_s, no lane bar on the "
                                  "escape from moving vehicles, no cruise)")
    wait_back_max_m: float = _f(9.0, 0.0, 100.0, doc="a car held before a pass waits no farther than this before the "
                                "blockage's first obstacle, however early the route leaves its lane's centre for it "
                                "(aimed along its own lane meanwhile); 0: at the route's pull-out [m]")
    depth_wall: bool = _f(True, doc="in a pass, while an oncoming vehicle drives in a lane beyond the pass's depth (the "
                          "outer oncoming lane of two, which the gap decision leaves out: lane_margin_m), a virtual wall "
                          "lane_margin_m beyond that depth keeps the local controller's arcs out of that lane")
    gap_wait_max_s: float = _f(600.0, 0.0, 1e6, lo_open=True, doc="end the run (end_reason 'gap wait') after waiting "
                               "this long in all for a gap in the oncoming traffic (10 minutes: longer than the "
                               "generated streets' 300 s, so a gap late in a run is still taken) [s]")


@dataclass(frozen=True)
class MPPIConfig:
    """Model-predictive path integral control (planning/mppi.py, Nav2's MPPI controller as the model):
    sampled (v, w) sequences over a horizon, scored by weighted critics, averaged by a softmax."""

    samples: int = _f(256, 8, 100000, doc="K: control sequences sampled per step")
    horizon_steps: int = _f(30, 2, 1000, doc="T: steps of each sequence")
    model_dt_s: float = _f(0.1, 0.01, 1.0, doc="length of one step of a sequence [s]; T x model_dt is the horizon")
    v_std_mps: float = _f(1.0, 0.0, 20.0, doc="standard deviation of the speed noise [m/s]")
    w_std_radps: float = _f(0.2, 0.0, 10.0, doc="standard deviation of the yaw-rate noise [rad/s]")
    noise_correlation: float = _f(0.8, 0.0, 0.99, doc="correlation of the noise from one step to the next [-]")
    temperature: float = _f(0.02, 0.0, 1000.0, lo_open=True, doc="lambda of the softmax over the sequences' costs")
    path_weight: float = _f(4.0, 0.0, 1e6, doc="critic: mean distance of the poses from the route [1/m]")
    progress_weight: float = _f(6.0, 0.0, 1e6, doc="critic: progress along the route at the horizon's end, "
                                "per v_max x horizon [-]")
    heading_weight: float = _f(1.0, 0.0, 1e6, doc="critic: angle off the bearing to the look-ahead point at "
                               "dwa.heading_time_s [1/rad]")
    obstacle_weight: float = _f(1.0, 0.0, 1e6, doc="critic: the static layer's cost, 1 at the lethal edge "
                                "falling to 0 at obstacle_reach_m, averaged over the poses [-]")
    obstacle_reach_m: float = _f(1.0, 0.0, 20.0, lo_open=True, doc="clearance of the car's sides beyond which "
                                 "the obstacle critics cost nothing [m]")
    moving_weight: float = _f(6.0, 0.0, 1e6, doc="critic: the same cost against the predicted moving obstacles [-]")
    speed_weight: float = _f(1.0, 0.0, 1e6, doc="critic: mean squared shortfall below the speed cap, as a share of it [-]")
    smooth_weight: float = _f(0.5, 0.0, 1e6, doc="critic: mean squared change of the controls per step, per "
                              "the step's limits [-]")
    collision_cost: float = _f(1000.0, 0.0, 1e9, lo_open=True, doc="cost of a sequence with a pose under the "
                               "lethal clearance (map.min_clearance_m beside the car) [-]")


@dataclass(frozen=True)
class CruiseConfig:
    """The cheap step of an ego with nothing near its route ahead (planning/cruise.py): pure pursuit
    at the follower's speed, no dynamic-window evaluation."""

    enabled: bool = _f(True, doc="cruise where the route's corridor ahead is clear; false: the local controller "
                       "evaluates every step")
    margin_m: float = _f(10.0, 0.0, 500.0, doc="the corridor reaches this far beyond what the car can cover in "
                         "dwa.predict_time_s, so the full controller takes over before anything is in reach [m]")
    lateral_margin_m: float = _f(1.0, 0.0, 10.0, doc="the car's body on the corridor keeps dwa.dist_threshold_m plus "
                                 "this from every static obstacle [m]")
    edge_margin_m: float = _f(0.2, 0.0, 10.0, doc="and map.min_clearance_m plus this from the road edge (a car in a "
                              "3 m lane has about 0.6 m to its edges) [m]")
    moving_margin_m: float = _f(1.0, 0.0, 20.0, doc="and dwa.dist_threshold_m plus this from every moving obstacle "
                                "predicted over the horizon [m]")
    max_deviation_m: float = _f(0.5, 0.0, 10.0, doc="cruise only this close to the route [m]")
    max_heading_error_rad: float = _f(0.1, 0.0, 3.2, doc="and with the heading this close to the route's [rad]")
    follow: bool = _f(True, doc="cruise behind leaders too: vehicles ahead in the route's corridor heading its way and "
                      "the rules' stop lines, at the speed of a car-following law (planning/cruise.py); false: any "
                      "of them in the corridor hands the step to the local controller")
    side_margin_m: float = _f(0.5, 0.0, 20.0, doc="with follow, a vehicle beside the lane, heading its way or the "
                              "opposite way (the next lane's traffic), keeps dwa.dist_threshold_m plus this from "
                              "the corridor, instead of moving_margin_m [m]")
    follow_gap_m: float = _f(2.0, 0.0, 50.0, doc="the standstill gap to a leader beyond dwa.dist_threshold_m (IDM's "
                             "s0) [m]")
    stop_gap_m: float = _f(1.0, 0.0, 50.0, doc="the standstill gap to a rules' stop line beyond dwa.dist_threshold_m "
                           "(IDM's s0 there) [m]")
    follow_headway_s: float = _f(1.0, 0.0, 10.0, doc="the time gap kept to a leader (IDM's T) [s]")
    follow_decel_mps2: float = _f(2.0, 0.0, 20.0, lo_open=True, doc="the strongest braking of a cruise step behind "
                                  "a leader (IDM's comfortable b); a leader that needs more hands the step to the "
                                  "local controller [m/s^2]")
    leader_decel_mps2: float = _f(4.5, 0.0, 20.0, lo_open=True, doc="the braking assumed of a leader in the safe "
                                  "speed (its worst case: the car stops behind it braking at vehicle.brake_decel_mps2 "
                                  "after one period) [m/s^2]")


@dataclass(frozen=True)
class Config:
    """All parameters of a run."""

    vehicle: VehicleConfig = field(default_factory=VehicleConfig)
    map: MapConfig = field(default_factory=MapConfig)
    aco: ACOConfig = field(default_factory=ACOConfig)
    dwa: DWAConfig = field(default_factory=DWAConfig)
    follower: FollowerConfig = field(default_factory=FollowerConfig)
    adapt: AdaptConfig = field(default_factory=AdaptConfig)
    planner: PlannerConfig = field(default_factory=PlannerConfig)
    hybrid: HybridConfig = field(default_factory=HybridConfig)
    recovery: RecoveryConfig = field(default_factory=RecoveryConfig)
    run: RunConfig = field(default_factory=RunConfig)
    rules: RulesConfig = field(default_factory=RulesConfig)
    traffic: TrafficConfig = field(default_factory=TrafficConfig)
    mppi: MPPIConfig = field(default_factory=MPPIConfig)
    cruise: CruiseConfig = field(default_factory=CruiseConfig)

    def __post_init__(self) -> None:
        for f in fields(self):
            _validate_section(f.name, getattr(self, f.name))
        if self.adapt.tau_min > self.adapt.tau_max:
            raise ConfigError(f"adapt.tau_min = {self.adapt.tau_min} must not exceed adapt.tau_max = {self.adapt.tau_max}")
        v = self.vehicle
        if v.brake_decel_mps2 > v.decel_mps2:
            raise ConfigError("vehicle.brake_decel_mps2 must not exceed vehicle.decel_mps2 (braking must stay in the window)")
        if v.brake_yaw_decel_radps2 > v.dw_max_radps2:
            raise ConfigError("vehicle.brake_yaw_decel_radps2 must not exceed vehicle.dw_max_radps2")
        if self.dwa.dist_threshold_m >= self.dwa.clearance_cap_m:
            raise ConfigError("dwa.dist_threshold_m must be below dwa.clearance_cap_m")

    def with_overrides(self, overrides: Mapping[str, Any]) -> Config:
        """A copy with dotted-key overrides, e.g. ``{"dwa.predict_time_s": 2.0}``."""
        data = config_to_dict(self)
        for key, value in overrides.items():
            section, _, name = key.partition(".")
            if section not in data or not name:
                raise ConfigError(f"unknown parameter {key!r}{_did_you_mean(key, data)}")
            data[section] = dict(data[section])
            if name not in data[section]:
                raise ConfigError(f"unknown parameter {key!r}{_did_you_mean(key, data)}")
            data[section][name] = value
        return config_from_dict(data)


def _did_you_mean(key: str, data: Mapping[str, Mapping[str, Any]]) -> str:
    """``; did you mean 'dwa.predict_time_s'?`` for a near-miss of a known dotted key, else ''."""
    import difflib
    known = [f"{sec}.{name}" for sec, names in data.items() for name in names]
    close = difflib.get_close_matches(key, known, n=1, cutoff=0.6)
    if not close and "." not in key:   # a bare name: the section was left out
        close = [k for k in known if k.endswith("." + key)][:1]
    return f"; did you mean {close[0]!r}? (python -m sumo_acodwa params lists them all)" if close else \
        " (python -m sumo_acodwa params lists them all)"


SECTIONS: dict[str, type] = {f.name: f.default_factory for f in fields(Config)}  # type: ignore[misc]


def _validate_section(section: str, obj: Any) -> None:
    for f in fields(obj):
        _check_value(f"{section}.{f.name}", getattr(obj, f.name), f)


def _check_value(key: str, value: Any, f: dataclasses.Field) -> None:
    """ConfigError unless ``value`` fits the field ``f`` (of ``key``): its default's type, and its
    choices or range."""
    default = f.default
    if isinstance(default, bool):
        if not isinstance(value, bool):
            raise ConfigError(f"{key} = {value!r}: must be true or false")
    elif isinstance(default, str):
        _check_choice(key, value, f.metadata)
    elif isinstance(default, tuple):
        _check_levels(key, value)
    else:
        _check_number(key, value, isinstance(default, int), f.metadata)


def _check_choice(key: str, value: Any, meta: Mapping[str, Any]) -> None:
    """A string field: a string, one of ``meta["choices"]`` when it has them."""
    if not isinstance(value, str):
        raise ConfigError(f"{key} = {value!r}: must be a string")
    if meta.get("choices") and value not in meta["choices"]:
        raise ConfigError(f"{key} = {value!r}: must be one of {', '.join(meta['choices'])}")


def _check_levels(key: str, value: Any) -> None:
    """A tuple field (the weight levels): a non-empty tuple of numbers in (0, 1]."""
    if not isinstance(value, tuple) or not value:
        raise ConfigError(f"{key} = {value!r}: must be a non-empty list of numbers")
    for v in value:
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or not 0 < v <= 1:
            raise ConfigError(f"{key} = {list(value)!r}: every level must be a number in (0, 1]")


def _check_number(key: str, value: Any, integer: bool, meta: Mapping[str, Any]) -> None:
    """A number field (an integer one when ``integer``): finite, within ``meta``'s ``lo`` (open when
    ``lo_open``) and ``hi``."""
    if integer:
        if isinstance(value, bool) or not isinstance(value, int):
            raise ConfigError(f"{key} = {value!r}: must be an integer")
    elif isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ConfigError(f"{key} = {value!r}: must be a number")
    if not math.isfinite(value):
        raise ConfigError(f"{key} = {value!r}: must be a finite number")
    lo, hi = meta.get("lo"), meta.get("hi")
    if lo is not None:
        if meta.get("lo_open") and value <= lo:
            raise ConfigError(f"{key} = {value!r}: must be > {lo}")
        if not meta.get("lo_open") and value < lo:
            raise ConfigError(f"{key} = {value!r}: must be >= {lo}")
    if hi is not None and value > hi:
        raise ConfigError(f"{key} = {value!r}: must be <= {hi}")


def config_from_dict(data: Mapping[str, Any]) -> Config:
    """Build a :class:`Config` from nested mappings; unknown keys raise ConfigError."""
    if not isinstance(data, Mapping):
        raise ConfigError("configuration must be a table of sections")
    sections: dict[str, Any] = {}
    for name, values in data.items():
        if name not in SECTIONS:
            raise ConfigError(f"unknown configuration section {name!r} (known: {', '.join(SECTIONS)})")
        if not isinstance(values, Mapping):
            raise ConfigError(f"configuration section {name!r} must be a table")
        cls = SECTIONS[name]
        known = {f.name: f for f in fields(cls)}
        kwargs: dict[str, Any] = {}
        for key, value in values.items():
            if key not in known:
                elsewhere = [f"{sec}.{key}" for sec, c in SECTIONS.items() if key in {g.name for g in fields(c)}]
                hint = (f"; did you mean {elsewhere[0]!r}? (python -m sumo_acodwa params lists them all)"
                        if elsewhere else _did_you_mean(f"{name}.{key}", {name: dict.fromkeys(known)}))
                raise ConfigError(f"unknown parameter '{name}.{key}'{hint}")
            if isinstance(known[key].default, tuple) and isinstance(value, list):
                value = tuple(value)
            if isinstance(known[key].default, float) and isinstance(value, int) and not isinstance(value, bool):
                value = float(value)
            kwargs[key] = value
        for key, value in kwargs.items():
            _check_value(f"{name}.{key}", value, known[key])
        sections[name] = cls(**kwargs)
    return Config(**sections)


def config_to_dict(cfg: Config) -> dict[str, dict[str, Any]]:
    """Nested plain dict of every parameter (tuples stay tuples)."""
    return {f.name: {g.name: getattr(getattr(cfg, f.name), g.name) for g in fields(getattr(cfg, f.name))}
            for f in fields(cfg)}


def load_config(path: str | Path) -> Config:
    """Read a TOML file; missing sections and keys take the defaults."""
    p = Path(path)
    try:
        raw = p.read_bytes()
    except FileNotFoundError:
        raise ConfigError(f"config file not found: {p}") from None
    except OSError as exc:
        raise ConfigError(f"config file {p} cannot be read: {exc.strerror}") from None
    try:
        data = tomllib.loads(raw.decode("utf-8"))
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise ConfigError(f"config file {p} is not valid TOML: {exc}") from None
    return config_from_dict(data)


def toml_value(v: Any) -> str:
    """A TOML value: booleans, numbers (nan and inf included), strings, paths, lists, inline tables."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, float)):
        return repr(v)
    if isinstance(v, (str, Path)):
        return json.dumps(str(v))   # a JSON string is a TOML basic string
    if isinstance(v, (tuple, list)):
        return "[" + ", ".join(toml_value(x) for x in v) + "]"
    if isinstance(v, Mapping):
        return "{" + ", ".join(f"{json.dumps(str(k))} = {toml_value(x)}" for k, x in v.items()) + "}"
    raise TypeError(f"cannot write {type(v).__name__} to TOML")


def dumps_toml(data: Mapping[str, Mapping[str, Any]], header: str = "") -> str:
    """Write a two-level mapping (tables of scalars and lists) as TOML."""
    lines = [f"# {line}" for line in header.splitlines()] if header else []
    for section, values in data.items():
        if lines:
            lines.append("")
        lines.append(f"[{section}]")
        for key, value in values.items():
            lines.append(f"{key} = {toml_value(value)}")
    return "\n".join(lines) + "\n"


def save_config(cfg: Config, path: str | Path, header: str = "") -> None:
    """Write every parameter (the resolved configuration) as TOML."""
    Path(path).write_text(dumps_toml(config_to_dict(cfg), header), encoding="utf-8")


def weight_set(name: str) -> tuple[float, float, float]:
    """The named fixed (l, m, n), normalised to sum 1."""
    try:
        w = WEIGHT_SETS[name]
    except KeyError:
        raise ConfigError(f"unknown weight set {name!r} (known: {', '.join(WEIGHT_SETS)})") from None
    s = sum(w)
    return (w[0] / s, w[1] / s, w[2] / s)
