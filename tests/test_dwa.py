"""DWA: the vectorised rollouts and scores against a plain scalar implementation of eqs 4-8."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sumo_acodwa.config import Config, DWAConfig, VehicleConfig
from sumo_acodwa.drivable import DrivableArea
from sumo_acodwa.geometry import Disc, Rect, ShapeSet
from sumo_acodwa.planning import dwa
from sumo_acodwa.planning.clearance_field import ClearanceField
from sumo_acodwa.planning.world import EgoState

L, W = 4.5, 1.8


# ----------------------------------------------------------------------------- scalar reference


def ref_lookup(field: ClearanceField, x: float, y: float) -> float:
    s = field.spec
    fx = (x - s.x0) / s.cell
    fy = (y - s.y0) / s.cell
    ci = min(max(math.floor(fx), 0), s.nx - 1)
    ri = min(max(math.floor(fy), 0), s.ny - 1)
    return float(field.window(slice(ri, ri + 1), slice(ci, ci + 1))[0, 0]) - math.hypot(fx - ci - 0.5, fy - ri - 0.5) * s.cell


def ref_pose(x, y, yaw, v, w, t):
    if abs(w) < 1e-12:
        return x + v * t * math.cos(yaw), y + v * t * math.sin(yaw), yaw
    return (x + v / w * (math.sin(yaw + w * t) - math.sin(yaw)),
            y - v / w * (math.cos(yaw + w * t) - math.cos(yaw)), yaw + w * t)


def ref_clearance(field, px, py, pyaw, fp, spacing):
    offs, outer, inner = dwa.centreline_cover(L, W)
    c, s = math.cos(pyaw), math.sin(pyaw)
    lb0 = min(ref_lookup(field, px + c * o, py + s * o) for o in offs) - outer
    if lb0 <= 0:
        return lb0
    m = min(ref_lookup(field, px + c * bx - s * by, py + s * bx + c * by) for bx, by in fp)
    lb1 = math.sqrt(max(m * m - spacing * spacing / 4, 0.0)) if m > 0 else m
    return max(lb0, lb1)


def ref_evaluate(field, x, y, yaw, v0, w0, target, dt, veh: VehicleConfig, cfg: DWAConfig, c_now,
                 min_clearance=0.2):
    # eq 4 and eq 6
    v_lo, v_hi = max(0.0, v0 - veh.decel_mps2 * dt), min(veh.v_max_mps, v0 + veh.accel_mps2 * dt)
    w_lo, w_hi = max(-veh.w_max_radps, w0 - veh.dw_max_radps2 * dt), min(veh.w_max_radps, w0 + veh.dw_max_radps2 * dt)
    vs, v = [], v_lo
    while v <= v_hi + 1e-9:
        vs.append(v)
        v += cfg.v_res_mps
    vs = [v_lo + cfg.v_res_mps * i for i in range(len(vs))]
    if v_hi - vs[-1] > 1e-9:
        vs.append(v_hi)
    n_w = int(math.floor((w_hi - w_lo) / cfg.w_res_radps + 1e-9)) + 1
    ws = [w_lo + cfg.w_res_radps * i for i in range(n_w)]
    if w_hi - ws[-1] > 1e-9:
        ws.append(w_hi)
    if w_lo < 0 < w_hi and not any(abs(w) < 1e-12 for w in ws):
        ws = sorted(ws + [0.0])
    pairs = [(v, w) for v in vs for w in ws]
    if veh.curvature_limit:   # a car: |w| <= v tan(max_steer) / wheelbase, unless nothing in the window is
        k = math.tan(veh.max_steer_rad) / veh.wheelbase_m
        car = [(v, w) for v, w in pairs if abs(w) <= v * k + 1e-12]
        pairs = car or pairs
    win = dwa.Window(v_lo, v_hi, w_lo, w_hi)
    times = dwa.sample_times(win, cfg, math.hypot(L / 2, W / 2), dt)
    fp, spacing = dwa.footprint_points(L, W, cfg.footprint_spacing_m)
    thr_hi = min(cfg.dist_threshold_m, max(c_now - 0.02, 0.0))
    thr_lo = min(min_clearance, thr_hi)
    rows = []
    for v, w in pairs:
        # creeping: the minimum clearance at or below the creep speed, the threshold from twice it
        u = min(max((v - cfg.creep_speed_mps) / cfg.creep_speed_mps, 0.0), 1.0)
        thr = thr_lo + (thr_hi - thr_lo) * u
        poses = [ref_pose(x, y, yaw, v, w, t) for t in times]
        clear = [ref_clearance(field, *p, fp, spacing) for p in poses]
        t_free = math.inf
        for k, cv in enumerate(clear):
            if cv < thr:
                t_free = 0.0 if k == 0 else times[k - 1]
                break
        stop = max(v / veh.brake_decel_mps2, abs(w) / veh.brake_yaw_decel_radps2)
        adm = dt + 0.5 * stop <= t_free + 1e-12
        kh = min(int(np.searchsorted(times, cfg.heading_time_s - 1e-9)), len(times) - 1)
        hx, hy, hyaw = poses[kh]
        diff = math.atan2(target[1] - hy, target[0] - hx) - hyaw
        diff = (diff + math.pi) % (2 * math.pi) - math.pi
        heading = math.pi - abs(diff)
        dist = cfg.dist_cap_m if math.isinf(t_free) else min(v * t_free, cfg.dist_cap_m)
        if v < 1e-9:
            dist = 0.0   # standing still has no free arc
        rows.append((v, w, poses, min(clear), t_free, adm, heading, dist, thr))
    rows = ref_curvature_dist(rows, cfg, times[-1])
    raw = np.array([[r[6], r[7], r[0]] for r in rows])
    adm = np.array([r[5] for r in rows])
    floors = (cfg.floor_heading_rad, cfg.floor_dist_m, cfg.floor_speed_mps)
    terms = np.zeros_like(raw)
    if adm.any():
        for j in range(3):
            lo, hi = raw[adm, j].min(), raw[adm, j].max()
            span = max(hi - lo, floors[j])
            if span > 1e-12:
                terms[:, j] = [min(max((val - lo) / span, 0.0), 1.0) for val in raw[:, j]]
    return rows, raw, adm, terms


def ref_curvature_dist(rows, cfg: DWAConfig, horizon: float):
    """Fox et al.'s free distance belongs to the curvature: a forward arc clear through the horizon takes
    the least free distance of the hit forward arcs of nearly its curvature, at least its own reach."""
    tol, out = cfg.dist_curvature_tol, list(rows)
    for i, (v, w, *_rest) in enumerate(rows):
        if v <= 1e-9 or not math.isinf(rows[i][4]) or tol <= 0.0:
            continue
        near = [r[0] * r[4] for r in rows if r[0] > 1e-9 and math.isfinite(r[4]) and abs(r[1] / r[0] - w / v) <= tol]
        if near:
            out[i] = rows[i][:7] + (min(max(min(near), v * horizon), cfg.dist_cap_m),) + rows[i][8:]
    return out


def _world(seed: int):
    rng = np.random.default_rng(seed)
    area = DrivableArea.box(0.0, -7.0, 60.0, 7.0)
    shapes = [Rect(rng.uniform(8, 50), rng.uniform(-5, 5), rng.uniform(-1, 1), 4.5, 1.8) for _ in range(6)]
    shapes += [Disc(rng.uniform(8, 50), rng.uniform(-5, 5), 0.3) for _ in range(4)]
    static = ShapeSet.from_shapes(shapes)
    return area, static, ClearanceField.build(area, static, 0.1, 3.2)


@pytest.mark.parametrize("seed,tol", [(s, 0.0) for s in range(6)] + [(s, 0.01) for s in range(3)])
def test_vectorised_rollouts_match_scalar_reference(seed, tol):
    area, static, field = _world(seed)
    rng = np.random.default_rng(100 + seed)
    cfg = Config().with_overrides({"dwa.dist_curvature_tol": tol})
    veh, dc = cfg.vehicle, cfg.dwa
    x, y, yaw = rng.uniform(3, 20), rng.uniform(-4, 4), rng.uniform(-0.6, 0.6)
    v0, w0 = rng.uniform(0, 10), rng.uniform(-0.6, 0.6)
    target = (x + 15.0, rng.uniform(-5, 5))
    fp, sp = dwa.footprint_points(L, W, dc.footprint_spacing_m)
    c_now = float(dwa.static_clearance(field, np.array([[[x, y, yaw]]]), L, W, fp, sp, 0.0, np.inf, "all")[0, 0])
    ev = dwa.evaluate(EgoState(x, y, yaw, v0, w0, length=L, width=W), field, ShapeSet.empty(), np.zeros((0, 3)),
                      target, 0.1, veh, dc, dc.heading_time_s, c_now, min_clearance=0.2)
    rows, raw, adm, terms = ref_evaluate(field, x, y, yaw, v0, w0, target, 0.1, veh, dc, c_now)
    assert len(rows) == len(ev.v)
    assert ev.v == pytest.approx([r[0] for r in rows], abs=1e-12)
    assert ev.w == pytest.approx([r[1] for r in rows], abs=1e-12)
    ref_poses = np.array([r[2] for r in rows])
    assert np.max(np.abs(ev.poses - ref_poses)) < 1e-9
    assert np.array_equal(ev.admissible, adm)
    tf = np.array([r[4] for r in rows])
    assert np.array_equal(np.isinf(ev.t_free), np.isinf(tf))
    fin = np.isfinite(tf)
    assert np.max(np.abs(ev.t_free[fin] - tf[fin]), initial=0.0) < 1e-9
    assert np.max(np.abs(ev.raw - raw)) < 1e-9
    assert np.max(np.abs(ev.terms - terms)) < 1e-9
    # the per-candidate minimum clearance is exact wherever it decides the threshold
    mins = np.array([r[3] for r in rows])
    thr = np.array([r[8] for r in rows])
    assert ev.thresholds == pytest.approx(thr, abs=1e-12)
    near = mins < thr
    assert np.array_equal(ev.clear.min(axis=1) < ev.thresholds, near)


def test_clearance_mode_minimum_is_exact_below_cap():
    area, static, field = _world(3)
    cfg = Config().with_overrides({"dwa.dist_term": "clearance"})
    ev = dwa.evaluate(EgoState(10, 0, 0.2, 5.0, 0.1, length=L, width=W), field, ShapeSet.empty(), np.zeros((0, 3)),
                      (30, 0), 0.1, cfg.vehicle, cfg.dwa, 1.0, 1.0)
    fp, sp = dwa.footprint_points(L, W, cfg.dwa.footprint_spacing_m)
    full = dwa.static_clearance(field, ev.poses, L, W, fp, sp, ev.threshold, 3.0, "all")
    auto_min = np.minimum(ev.clear.min(axis=1), 3.0)
    assert np.max(np.abs(auto_min - np.minimum(full.min(axis=1), 3.0))) < 1e-12


def test_clearance_is_a_lower_bound_of_exact_geometry():
    area, static, field = _world(1)
    rng = np.random.default_rng(9)
    poses = np.column_stack([rng.uniform(5, 55, 400), rng.uniform(-5, 5, 400), rng.uniform(-3, 3, 400)])
    fp, sp = dwa.footprint_points(L, W, 0.5)
    lb = dwa.static_clearance(field, poses[:, None, :], L, W, fp, sp, 0.5, np.inf, "all")[:, 0]
    exact = static.rect_distance(poses, L, W).min(axis=1)
    assert np.all(lb <= np.minimum(exact, 3.2) + 1e-9)
    overlapping = exact == 0
    assert np.all(lb[overlapping] <= 0.0)


@pytest.mark.parametrize("seed", range(40))
def test_commands_stay_in_the_window(seed):
    rng = np.random.default_rng(seed)
    area, static, field = _world(seed % 6)
    cfg = Config()
    veh = cfg.vehicle
    v0, w0, dt = rng.uniform(0, 14), rng.uniform(-1, 1), 0.1
    ego = EgoState(rng.uniform(2, 30), rng.uniform(-4, 4), rng.uniform(-1, 1), v0, w0, length=L, width=W)
    ev = dwa.evaluate(ego, field, ShapeSet.empty(), np.zeros((0, 3)), (40, 0), dt, veh, cfg.dwa, 1.0, 1.0)
    for v, w in zip(ev.v, ev.w):  # U_s (eq 4) and U_d (eq 6)
        assert 0 <= v <= veh.v_max_mps + 1e-12 and abs(w) <= veh.w_max_radps + 1e-12
        assert v0 - veh.decel_mps2 * dt - 1e-9 <= v <= max(v0 - veh.decel_mps2 * dt, v0 + veh.accel_mps2 * dt) + 1e-9
        assert w0 - veh.dw_max_radps2 * dt - 1e-9 <= w <= w0 + veh.dw_max_radps2 * dt + 1e-9
    vb, wb = dwa.braking_command(v0, w0, veh, dt)
    assert 0 <= vb <= v0 and v0 - vb <= veh.decel_mps2 * dt + 1e-9
    assert abs(wb - w0) <= veh.dw_max_radps2 * dt + 1e-9 and abs(wb) <= abs(w0)


def test_resolutions_follow_table_1():
    cfg = Config()
    win = dwa.dynamic_window(5.0, 0.0, cfg.vehicle, 0.1)
    v, w = dwa.sample_candidates(win, cfg.dwa, cfg.vehicle)
    for vals, res in ((v, 0.02), (w, math.radians(1.0))):
        d = np.diff(np.unique(vals))
        assert np.all(d <= res + 1e-12)                       # never coarser than Table 1
        assert np.mean(np.isclose(d, res)) > 0.85             # the lattice step is the resolution
    assert np.unique(v).size == 36 and 0.0 in w
    assert win.v_lo == pytest.approx(4.55) and win.v_hi == pytest.approx(5.25)


def test_obstacle_close_ahead_brakes_at_full_deceleration():
    area = DrivableArea.box(0, -6, 60, 6)
    static = ShapeSet.from_shapes([Rect(14.0, 0.0, 0.0, 4.5, 1.8)])
    cfg = Config()
    from sumo_acodwa.planning.controller import Controller
    from sumo_acodwa.planning.world import Snapshot
    ctrl = Controller(cfg.with_overrides({"planner.global_planner": "astar", "planner.local_planner": "dwa"}),
                      np.random.default_rng(0))
    # 8 m/s with 7.25 m to the obstacle: stopping needs 0.8 + 7.1 m; nothing is admissible
    snap = Snapshot(0.0, EgoState(5.0, 0.0, 0.0, 8.0, 0.0), static, ShapeSet.empty(), area, (50.0, 0.0))
    cmd = ctrl.step(snap)
    assert cmd.trace.braking and cmd.trace.control is not None and cmd.trace.control.row()["n_admissible"] == 0
    assert cmd.v == pytest.approx(8.0 - cfg.vehicle.brake_decel_mps2 * 0.1)
    assert cmd.w == 0.0


def test_rollout_closed_form_is_continuous_at_zero_yaw_rate():
    p0 = dwa.rollout_poses(1.0, 2.0, 0.3, np.array([5.0]), np.array([0.0]), np.array([2.0]))[0, 0]
    p1 = dwa.rollout_poses(1.0, 2.0, 0.3, np.array([5.0]), np.array([1e-9]), np.array([2.0]))[0, 0]
    assert p0 == pytest.approx([1 + 10 * math.cos(0.3), 2 + 10 * math.sin(0.3), 0.3])
    assert np.max(np.abs(p0 - p1)) < 1e-8


def test_oscillation_guard_holds_one_direction():
    g = dwa.OscillationGuard(DWAConfig(osc_window=6, osc_sign_changes=4, osc_commit_steps=3))
    fired = [g.record(w, 0.0) for w in (0.1, -0.1, 0.1, -0.1, 0.1, -0.1)]
    assert fired[-1] and g.events == 1
    allowed = g.allowed(np.array([-0.2, 0.0, 0.2]))
    assert allowed.tolist() == [True, True, False]  # committed to the last sign (negative)


def test_candidates_split_over_threads_give_the_clearance_of_one_thread_bit_for_bit(monkeypatch):
    """static_clearance spreads its candidates (every parts-th row) over threads: the same values bit
    for bit in every mode, with the exact refinement near the obstacles; a replanning job, and the
    control loop while one computes, use one."""
    from sumo_acodwa.planning import footprint_clearance as clearance
    from sumo_acodwa.planning import replan
    area, static, field = _world(2)
    rng = np.random.default_rng(5)
    C, S = 900, 30
    start = np.column_stack([rng.uniform(4, 50, C), rng.uniform(-5, 5, C), rng.uniform(-0.8, 0.8, C)])
    t = np.arange(S) * 0.2
    v = rng.uniform(0.5, 6, C)[:, None]
    poses = np.stack([start[:, :1] + v * t * np.cos(start[:, 2:]), start[:, 1:2] + v * t * np.sin(start[:, 2:]),
                      np.broadcast_to(start[:, 2:], (C, S))], -1)
    fp, sp = dwa.footprint_points(L, W, 0.5)
    thr = rng.uniform(0.2, 0.8, (C, 1))
    parts_used = []
    real = clearance.in_threads
    monkeypatch.setattr(clearance, "in_threads", lambda fn, parts: (parts_used.append(parts), real(fn, parts)))

    def values(threads: int) -> list[bytes]:
        monkeypatch.setenv("SUMO_ACODWA_THREADS", str(threads))
        return [dwa.static_clearance(field, poses, L, W, fp, sp, thr, 3.0, refine, obstacles=obs).tobytes()
                for refine, obs in (("all", None), ("auto", None), ("auto", static))]

    one = values(1)
    exact = dwa.static_clearance(field, poses, L, W, fp, sp, thr, 3.0, "auto", obstacles=static)
    assert np.sum(exact < 3.2) > 1000 and np.sum(exact <= 0.0) > 100   # near obstacles and overlapping them
    for threads in (2, 3, 5):
        assert values(threads) == one, threads
    assert parts_used[-3:] == [5, 5, 5]
    # in a replanning job: one thread whatever is asked
    parts_used.clear()
    monkeypatch.setenv("SUMO_ACODWA_THREADS", "4")
    out, *_ = replan._timed(lambda: dwa.static_clearance(field, poses, L, W, fp, sp, thr, 3.0, "auto",
                                                         obstacles=static), np.zeros(len(replan.WORK_US), np.int64))
    assert out.tobytes() == one[2] and parts_used == [1]
    # beside a job computing in the replanner's worker: one thread too (the worker has the other core)
    import threading
    started, release = threading.Event(), threading.Event()
    r = replan.Replanner(latency_steps=5)
    r.request(0, "route", lambda: (started.set(), release.wait(30)))
    try:
        assert started.wait(30) and replan.working()
        beside = dwa.static_clearance(field, poses, L, W, fp, sp, thr, 3.0, "auto", obstacles=static)
    finally:
        release.set()
        r.close()
    assert beside.tobytes() == one[2] and parts_used == [1, 1] and not replan.working()
    assert values(4) == one and parts_used[-1] == 4      # and spread again once it is done


def test_leader_stops_are_where_braking_at_the_limit_stands_them():
    """Of the vehicles in motion only the one ahead going the ego's way is a leader; braking at 4.5 m/s^2
    from 9 m/s it stands 9 m further on (v^2 / 2d), straight on without a path, along its path with one."""
    from sumo_acodwa.prediction import PathPrediction
    ego = EgoState(0.0, 0.0, 0.0, 8.0, 0.0)
    shapes = [Rect(20.0, 0.0, 0.0, 4.5, 1.8, 9.0, 0.0, id="leader"),
              Rect(40.0, 3.5, math.pi, 4.5, 1.8, -9.0, 0.0, id="oncoming"),
              Rect(30.0, -10.0, 0.5 * math.pi, 4.5, 1.8, 0.0, 9.0, id="crossing"),
              Rect(-15.0, 0.0, 0.0, 4.5, 1.8, 9.0, 0.0, id="behind"),
              Rect(25.0, 3.5, 0.0, 4.5, 1.8, 0.05, 0.0, id="creeping")]
    moving = ShapeSet.from_shapes(shapes)
    dims = np.array([[s.yaw, s.length, s.width] for s in shapes])
    got = dwa.leader_stops(moving, dims, ego, 4.5)
    assert got is not None
    stops, sdims = got
    assert stops.n == 1 and stops.ids == ("stop:leader",)
    assert stops.centre[0] == pytest.approx([29.0, 0.0])
    assert np.hypot(*stops.vel[0]) == 0.0
    assert sdims[0] == pytest.approx([0.0, 4.5, 1.8])
    # on a path that bends left (radius 20 m) 5 m ahead of its front: the front stops 4 m into the bend,
    # the rear 0.5 m before it; the centre half way, turned from rear to front (prediction.py)
    bend = np.array([[10.0, 0.0], [27.25, 0.0]] + [[27.25 + 20 * math.sin(a), 20 - 20 * math.cos(a)]
                                                   for a in np.linspace(0.0, 1.5, 151)[1:]])
    paths = PathPrediction.build(moving.centre, [bend, None, None, None, None], [9.0, 9, 9, 9, 0.05],
                                 [0.0] * 5, [13.9] * 5, dims[:, 0], dims[:, 1])
    stops, sdims = dwa.leader_stops(moving.with_paths(paths), dims, ego, 4.5)
    fx, fy = 27.25 + 20 * math.sin(0.2), 20 - 20 * math.cos(0.2)
    assert stops.centre[0] == pytest.approx([0.5 * (fx + 26.75), 0.5 * fy], abs=0.02)
    assert sdims[0, 0] == pytest.approx(math.atan2(fy, fx - 26.75), abs=0.005)
    assert dwa.leader_stops(moving.subset([1, 2, 3, 4]), dims[1:], ego, 4.5) is None


def test_follower_keeps_room_to_stop_behind_a_braking_leader():
    """10 m/s, 2 m behind a car at 10 m/s: predicted at its speed the leader leaves the gap as it is,
    so every speed clears it; braking at 4.5 m/s^2 it stands 11.1 m on, while the ego, braking one
    period later, needs 12.1 m: keeping the speed is not admissible, slowing by one window's step is."""
    area = DrivableArea.box(0.0, -6.0, 200.0, 6.0)
    field = ClearanceField.build(area, ShapeSet.empty(), 0.1, 3.2)
    cfg = Config()
    veh, dc = cfg.vehicle, cfg.dwa
    ego = EgoState(5.0, 0.0, 0.0, 10.0, 0.0, length=4.5, width=1.8)
    leader = Rect(5.0 + 4.5 + 2.0, 0.0, 0.0, 4.5, 1.8, 10.0, 0.0, id="leader")
    moving = ShapeSet.from_shapes([leader])
    dims = np.array([[0.0, 4.5, 1.8]])

    def run() -> dwa.Evaluation:
        return dwa.evaluate(ego, field, moving, dims, (150.0, 0.0), 0.1, veh, dc, dc.heading_time_s, 2.0)

    ev = run()
    straight = np.abs(ev.w) < 1e-12
    keep = straight & (ev.v > 9.9) & (ev.v <= 10.0)       # about the leader's speed, not faster
    assert keep.sum() == 5
    assert ev.clear[keep].min() > dc.dist_threshold_m          # the prediction alone is cleared
    assert not ev.admissible[keep].any()
    assert ev.admissible[straight & np.isclose(ev.v, ev.window.v_lo)].all()
    assert ev.v[ev.admissible & straight].max() < 9.9         # (turning ones may steer out beside it)
    # the same without leaders (no vehicle's heading within -1 rad of the ego's): keeping 10 m/s is admissible
    import sumo_acodwa.planning.dwa as dwa_mod
    old = dwa_mod.LEADER_YAW_RAD
    try:
        dwa_mod.LEADER_YAW_RAD = -1.0
        assert run().admissible[keep].all()
    finally:
        dwa_mod.LEADER_YAW_RAD = old
