import math
from dataclasses import replace

import numpy as np
import pytest

from sumo_acodwa.config import AdaptConfig, Config, VehicleConfig
from sumo_acodwa.drivable import DrivableArea
from sumo_acodwa.geometry import Disc, Rect, ShapeSet
from sumo_acodwa.planning import dwa
from sumo_acodwa.planning.clearance_field import ClearanceField
from sumo_acodwa.planning.weights import (
    Sensed,
    WeightAdapter,
    deposit,
    first_crossing,
    gaps,
    passable,
    passing_number,
    sense,
)
from sumo_acodwa.planning.world import EgoState


def test_sense_forward_half_plane_and_azimuth():
    s = ShapeSet.from_shapes([Disc(5, 0, 0.5, id="ahead"), Disc(-5, 0, 0.5, id="behind"),
                              Disc(0, 5, 0.5, id="left"), Disc(50, 0, 0.5, id="far")])
    got = sense(0, 0, 0.0, s, AdaptConfig(sensor_range_m=20))
    ids = [s.ids[i] for i in got.index]
    assert ids == ["ahead", "left"]
    assert got.dist == pytest.approx([4.5, 4.5])
    assert got.theta == pytest.approx([0.0, math.pi / 2])


def test_eq9_law_of_cosines():
    pts = np.array([[3.0, 0.0], [0.0, 4.0]])
    sensed = Sensed(pts, np.array([3.0, 4.0]), np.array([0.0, math.pi / 2]), np.array([0, 1]))
    pairs, dij, segs = gaps(sensed)
    assert pairs.tolist() == [[0, 1]]
    assert dij == pytest.approx([5.0])            # with the 2 the paper drops: a 3-4-5 triangle
    assert dij[0] == pytest.approx(np.hypot(*(pts[0] - pts[1])))
    assert np.allclose(segs[0], pts)


def test_eq10_and_eq11():
    veh = VehicleConfig()
    cfg = AdaptConfig()
    d0 = passing_number(0.0, 0.0, veh, 0.5, cfg)
    assert d0 == pytest.approx(1.8 + 1.0 + cfg.b_coef_mps * veh.v_max_mps / (0.5 * veh.accel_mps2))
    d1 = passing_number(1.0, 0.0, veh, 0.5, cfg)
    assert d1 - d0 == pytest.approx(cfg.a_coef_mps * 1.0 / veh.w_max_radps)   # grows with theta_max
    assert passing_number(0.0, 2.5, veh, 0.5, cfg) < d0                        # shrinks with acceleration
    assert passable(np.array([3.0, 4.0]), 3.3, 0.9).tolist() == [False, True]


def test_eq12_branches_and_pole_guard():
    cfg = AdaptConfig(sigma=0.9, epsilon_m=0.5, reward_max=10.0)
    # delta > epsilon: narrow passable gaps earn most, the widest earns nothing
    r = deposit(np.array([4.0, 8.0, 20.0]), 2.0, 20.0, cfg)
    assert r[0] == pytest.approx((0.9 * 20 - 4) / (4 - 0.9 * 2))
    assert r[0] > r[1] > 0.0 and r[2] == 0.0
    # delta <= epsilon: all gaps alike, the second branch
    r2 = deposit(np.array([5.0]), 5.0, 5.2, cfg)
    assert r2[0] == pytest.approx((5.0 - 0.9 * 5.2) / (5.0 - 0.9 * 5.0))
    # the pole at D_ij = sigma * D_min is clipped
    cfg_pole = AdaptConfig(sigma=1.0)
    assert deposit(np.array([2.0]), 2.0, 9.0, cfg_pole)[0] == cfg_pole.reward_max


def test_first_crossing():
    segs = np.array([[[5, -1], [5, 1]], [[2, -1], [2, 1]], [[8, 5], [8, 6]]], float)
    lines = np.array([[[0, 0], [3, 0], [6, 0], [9, 0]], [[0, 3], [3, 3], [6, 3], [9, 3]]], float)
    gap, at = first_crossing(lines, segs)
    assert gap.tolist() == [1, -1] and at.tolist() == [0, -1]


def _crossings_numpy(path, segs):
    """The segment-segment crossing test, vectorised over every polyline segment and gap
    (the reference the compiled scan in weights.py replaced)."""
    p = path[:, :-1, None, :]
    r = (path[:, 1:] - path[:, :-1])[:, :, None]
    q = segs[None, None, :, 0]
    s = (segs[:, 1] - segs[:, 0])[None, None]
    rxs = r[..., 0] * s[..., 1] - r[..., 1] * s[..., 0]
    qp = q - p
    with np.errstate(divide="ignore", invalid="ignore"):
        tt = (qp[..., 0] * s[..., 1] - qp[..., 1] * s[..., 0]) / rxs
        uu = (qp[..., 0] * r[..., 1] - qp[..., 1] * r[..., 0]) / rxs
    hit = (np.abs(rxs) > 1e-12) & (tt >= 0) & (tt <= 1) & (uu >= 0) & (uu <= 1)
    key = np.where(hit, np.arange(path.shape[1] - 1)[None, :, None] + tt, np.inf).reshape(len(path), -1)
    best = key.argmin(axis=1)
    found = np.isfinite(key[np.arange(len(path)), best])
    return np.where(found, best % len(segs), -1), np.where(found, best // len(segs), -1), hit.any(axis=(0, 1))


def test_first_crossing_matches_the_vectorised_test():
    """The compiled pairwise scan against the vectorised formula on random polylines and gaps,
    with collinear and shared-endpoint cases (grid coordinates) among them."""
    from sumo_acodwa.planning.weights import _segments_cross
    rng = np.random.default_rng(3)
    n_found = 0
    for trial in range(200):
        A, S, P = rng.integers(1, 6), rng.integers(2, 9), rng.integers(1, 30)
        if trial % 2:
            lines, segs = rng.integers(0, 6, (A, S, 2)).astype(float), rng.integers(0, 6, (P, 2, 2)).astype(float)
        else:
            lines, segs = rng.uniform(0, 10, (A, S, 2)), rng.uniform(0, 10, (P, 2, 2))
        gap, at, crossed = _crossings_numpy(lines, segs)
        g2, a2 = first_crossing(lines, segs)
        assert g2.tolist() == gap.tolist() and a2.tolist() == at.tolist()
        assert _segments_cross(lines[0], segs).tolist() == _crossings_numpy(lines[:1], segs)[2].tolist()
        n_found += int((gap >= 0).sum())
    assert n_found > 100


def _dense_eval():
    area = DrivableArea.box(0, -8, 60, 8)
    static = ShapeSet.from_shapes([Rect(14, 3.2, 0, 4.5, 1.8), Rect(14, -3.2, 0, 4.5, 1.8), Disc(16, 7, 0.3),
                                   Rect(26, 0.0, 0, 4.5, 1.8), Disc(13, -6.5, 0.3)])
    field = ClearanceField.build(area, static, 0.1, 3.2)
    cfg = Config()
    ev = dwa.evaluate(EgoState(5, 0, 0, 4.0, 0.0, length=4.5, width=1.8), field, ShapeSet.empty(), np.zeros((0, 3)),
                      (40, 0), 0.1, cfg.vehicle, cfg.dwa, 1.0, 3.0)
    return cfg, static, ev


def test_adapter_rewards_the_gap_and_keeps_pheromone():
    cfg, static, ev = _dense_eval()
    sensed = sense(5, 0, 0, static, cfg.adapt)
    assert sensed.count >= cfg.adapt.dense_threshold
    ad = WeightAdapter(cfg.adapt, cfg.vehicle, 0.5, (0.6, 0.25, 0.15), 0.5)
    tau0 = ad.tau.copy()
    out = ad.adapt(ev, sensed, 5, 0, 0.0, np.random.default_rng(0))
    assert out.dense
    assert out.weights.sum() == pytest.approx(1.0)
    assert not np.array_equal(ad.tau, tau0)                 # pheromone moved ...
    tau1 = ad.tau.copy()
    ad.adapt(ev, sensed, 5, 0, 0.0, np.random.default_rng(1))
    assert not np.array_equal(ad.tau, tau1)                 # ... and persists into the next step
    if out.adapted:
        assert out.reward > 0 and out.gap_passable and out.gap_m > 0


def test_sparse_area_keeps_fixed_weights():
    cfg, static, ev = _dense_eval()
    ad = WeightAdapter(cfg.adapt, cfg.vehicle, 0.5, (0.6, 0.25, 0.15), 0.5)
    few = sense(5, 0, 0, static.subset(np.array([True, False, False, False, False])), cfg.adapt)
    out = ad.adapt(ev, few, 5, 0, 0.0, np.random.default_rng(0))
    assert not out.dense and not out.adapted
    assert out.weights == pytest.approx([0.6, 0.25, 0.15])


def test_expected_weights_follow_the_pheromone():
    cfg = Config().adapt
    ad = WeightAdapter(cfg, Config().vehicle, 0.5, (0.6, 0.25, 0.15), 0.5)
    # uniform pheromone: every weight is the mean level, so the normalised weights are equal
    assert ad.expected_weights() == pytest.approx([1 / 3, 1 / 3, 1 / 3])
    ad.tau[:] = cfg.tau_min
    ad.tau[0, -1] = cfg.tau_max          # heading: almost surely the top level 0.9
    w = ad.expected_weights()
    p = np.array([cfg.tau_min] * 4 + [cfg.tau_max]) ** cfg.alpha
    l = float(p @ np.asarray(cfg.levels) / p.sum())
    p0 = np.full(5, cfg.tau_min) ** cfg.alpha
    m = float(p0 @ np.asarray(cfg.levels) / p0.sum())          # 0.5, the mean level
    assert l == pytest.approx(0.8998, abs=1e-3) and m == pytest.approx(0.5)
    assert w == pytest.approx(np.array([l, m, m]) / (l + 2 * m))


def test_gate_keeps_heading_and_free_time_of_the_fixed_choice():
    cfg, static, ev = _dense_eval()
    fixed = np.array([0.6, 0.25, 0.15])
    k_f = int(np.argmax(ev.scores(fixed)))
    # make every other candidate 1 rad worse on the raw heading the gate reads (the scores,
    # from the normalised terms, stay as they are), and one of them short of free time
    raw = ev.raw.copy()
    raw[np.arange(len(raw)) != k_f, 0] -= 1.0
    ev = replace(ev, raw=raw)
    acfg = replace(cfg.adapt, gate=True, gate_heading_rad=0.5, final_gate=True, weights_from="pheromone")
    ad = WeightAdapter(acfg, cfg.vehicle, 0.5, tuple(fixed), 0.5)
    others = np.flatnonzero(ev.admissible & (np.arange(len(raw)) != k_f)
                            & (ev.t_free >= min(ev.t_free[k_f], ev.t[-1])))[:3]
    assert len(others) == 3
    assert ad._keeps_up(ev, np.array([k_f]), k_f).tolist() == [True]
    assert ad._keeps_up(ev, others, k_f).tolist() == [False, False, False]
    wide = WeightAdapter(replace(acfg, gate_heading_rad=10.0), cfg.vehicle, 0.5, tuple(fixed), 0.5)
    assert wide._keeps_up(ev, others, k_f).all()
    tf = ev.t_free.copy()
    tf[others[0]] = 0.5 * min(ev.t_free[k_f], ev.t[-1])
    assert wide._keeps_up(replace(ev, t_free=tf), others, k_f).tolist() == [False, True, True]
    no_free = WeightAdapter(replace(acfg, gate_heading_rad=10.0, gate_free=False), cfg.vehicle, 0.5, tuple(fixed), 0.5)
    assert no_free._keeps_up(replace(ev, t_free=tf), others, k_f).all()
    sensed = sense(5, 0, 0, static, acfg)
    for seed in range(6):
        out = ad.adapt(ev, sensed, 5, 0, 0.0, np.random.default_rng(seed))
        k = int(np.argmax(ev.scores(out.weights)))
        # whatever the colony does, the trajectory sent loses at most 0.5 rad of heading
        assert ev.raw[k, 0] >= ev.raw[k_f, 0] - 0.5
        if out.adapted:
            assert out.weights == pytest.approx(ad.expected_weights())
        else:
            assert out.weights == pytest.approx(fixed / fixed.sum())


def _colony_reference(ad, ev, x, y, segs, reward_gap, k_fixed, rng):
    """The weight colony's iterations stated with numpy (eq 1 as a Gumbel-max draw over the levels,
    step 6, eq 8 over the admissible candidates, eq 12's reward through the vectorised crossing
    test), what the compiled ``_colony`` must reproduce."""
    cfg = ad.cfg
    lines = np.concatenate([np.broadcast_to([x, y], (len(ev.v), 1, 2)), ev.poses[..., :2]], axis=1)
    t_line = np.concatenate([[0.0], ev.t])
    free_needed = min(ev.t_free[k_fixed], float(ev.t[-1]))
    heading_needed = ev.raw[k_fixed, 0] - cfg.gate_heading_rad
    noise = rng.gumbel(size=(cfg.iterations, cfg.ants, 3, len(ad.levels)))
    best = (-1.0, None, -1)
    for it in range(cfg.iterations):
        pick = np.argmax(cfg.alpha * np.log(ad.tau)[None] + noise[it], axis=2)
        w = ad.levels[pick]
        w = w / w.sum(axis=1, keepdims=True)
        g = ev.terms[:, 0:1] * w[:, 0] + ev.terms[:, 1:2] * w[:, 1] + ev.terms[:, 2:3] * w[:, 2]   # (C, A)
        chosen = np.argmax(np.where(ev.admissible[:, None], g, -np.inf), axis=0)
        gap, at, _ = _crossings_numpy(lines[chosen], segs)
        r = np.where(gap >= 0, reward_gap[gap], 0.0)
        through = t_line[np.minimum(at + 1, len(t_line) - 1)]
        r = np.where((ev.t_free[chosen] >= through) & (ev.raw[chosen, 0] >= heading_needed)
                     & (ev.t_free[chosen] >= free_needed), r, 0.0)
        ad.tau *= 1.0 - cfg.rho
        for a in range(cfg.ants):
            ad.tau[np.arange(3), pick[a]] += r[a]
        np.clip(ad.tau, cfg.tau_min, cfg.tau_max, out=ad.tau)
        a = int(np.argmax(r))
        if r[a] > best[0]:
            best = (float(r[a]), w[a], int(gap[a]))
    return best


def test_the_compiled_colony_matches_its_numpy_statement():
    """The compiled weight colony against the same iterations in numpy: the best reward, its weights
    and gap, and the pheromone, on a dense step from many pheromone tables and seeds."""
    cfg, static, ev = _dense_eval()
    sensed = sense(5, 0, 0, static, cfg.adapt)
    _, dij, segs = gaps(sensed)
    rewarded = 0
    for seed in range(40):
        tau = np.random.default_rng(100 + seed).uniform(0.05, 4.0, (3, len(cfg.adapt.levels)))
        mine = WeightAdapter(cfg.adapt, cfg.vehicle, 0.5, (0.6, 0.25, 0.15), 0.5)
        ref = WeightAdapter(cfg.adapt, cfg.vehicle, 0.5, (0.6, 0.25, 0.15), 0.5)
        mine.tau[:], ref.tau[:] = tau, tau
        _, reward_gap = mine._gap_rewards(sensed, dij, segs, 0.0, None)
        k_fixed = int(np.argmax(ev.scores(mine.fixed)))
        r, w, gap = mine._search(ev, 5, 0, segs, reward_gap, k_fixed, np.random.default_rng(seed))
        r_ref, w_ref, gap_ref = _colony_reference(ref, ev, 5, 0, segs, reward_gap, k_fixed, np.random.default_rng(seed))
        assert (r, gap) == (r_ref, gap_ref)
        assert w.tolist() == w_ref.tolist()
        assert mine.tau.tolist() == ref.tau.tolist()
        rewarded += r > 0
    assert rewarded >= 10          # the gate passes some ants: the reward path is exercised
