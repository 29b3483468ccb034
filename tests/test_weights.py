import math

import numpy as np
import pytest

from sumo_acodwa.config import AdaptConfig, Config, VehicleConfig
from sumo_acodwa.geometry import Disc, DrivableArea, Rect, ShapeSet
from sumo_acodwa.planning import dwa
from sumo_acodwa.planning.grid import ClearanceField
from sumo_acodwa.planning.weights import (Sensed, WeightAdapter, deposit, first_crossing, gaps, passable,
                                          passing_number, sense)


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


def _dense_eval():
    area = DrivableArea.box(0, -8, 60, 8)
    static = ShapeSet.from_shapes([Rect(14, 3.2, 0, 4.5, 1.8), Rect(14, -3.2, 0, 4.5, 1.8), Disc(16, 7, 0.3),
                                   Rect(26, 0.0, 0, 4.5, 1.8), Disc(13, -6.5, 0.3)])
    field = ClearanceField.build(area, static, 0.1, 3.2)
    cfg = Config()
    ev = dwa.evaluate(5, 0, 0, 4.0, 0.0, 4.5, 1.8, field, ShapeSet.empty(), np.zeros((0, 3)), (40, 0), 0.1,
                      cfg.vehicle, cfg.dwa, 1.0, 3.0)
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
