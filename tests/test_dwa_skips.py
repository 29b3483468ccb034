"""The DWA's static clearance leaves out the exact step where it cannot lift the finer bound
(planning/footprint_clearance.py), against the full computation, value for value; the moving
obstacles' clearance against its definition, pair by pair, obstacles near and far."""

from __future__ import annotations

import math

import numpy as np

from sumo_acodwa.config import Config
from sumo_acodwa.drivable import DrivableArea
from sumo_acodwa.geometry import Rect, ShapeSet
from sumo_acodwa.planning import dwa
from sumo_acodwa.planning import footprint_clearance as fc
from sumo_acodwa.planning.clearance_field import ClearanceField
from sumo_acodwa.planning.world import EgoState

L, W = 4.5, 1.8


def _window_near_the_edge(field: ClearanceField) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """A dynamic window's rollouts of a car 1.4 m from the kerb of a 3.6 m wide street, turning towards it:
    poses, thresholds, the samples up to the stopping times, the footprint points."""
    cfg = Config()
    veh, dc = cfg.vehicle, cfg.dwa
    win = dwa.dynamic_window(6.0, -0.1, veh, 0.1)
    v, w = dwa.sample_candidates(win, dc, veh)
    t = dwa.sample_times(win, dc, 0.5 * math.hypot(L, W), 0.1)
    poses = dwa.rollout_poses(20.0, 1.8 - 0.9 - 0.55, -0.02, v, w, t)
    thr = dwa.clearance_thresholds(v, dc.dist_threshold_m, 0.2, dc.creep_speed_mps)[:, None]
    relevant = t[None, :] <= (0.1 + 0.5 * dwa.stop_time(v, w, veh))[:, None] + t[0] + 1e-9
    fp, _ = dwa.footprint_points(L, W, dc.footprint_spacing_m)
    return poses, thr, relevant, fp


def test_the_exact_step_is_left_out_only_where_it_gives_back_the_finer_bound(monkeypatch):
    area = DrivableArea.box(0.0, -1.8, 80.0, 1.8)
    bare = ClearanceField.build(area, ShapeSet.empty(), 0.1, 3.0)
    poses, thr, relevant, fp = _window_near_the_edge(bare)
    sp = dwa.footprint_points(L, W, Config().dwa.footprint_spacing_m)[1]

    def clearance(field: ClearanceField, obstacles: ShapeSet) -> np.ndarray:
        return fc.static_clearance(field, poses, L, W, fp, sp, thr, thr, "auto", obstacles, relevant)

    assert fc._exact_adds_nothing(bare, ShapeSet.empty())
    left_out = clearance(bare, ShapeSet.empty())
    raster = fc.static_clearance(bare, poses, L, W, fp, sp, thr, thr, "auto", None, relevant)
    in_doubt = (raster < thr) & relevant
    assert in_doubt.sum() > 50                       # the refinement has samples to work on
    assert (left_out[in_doubt] > raster[in_doubt]).sum() > 50
    with monkeypatch.context() as m:
        m.setattr(fc, "_exact_adds_nothing", lambda field, obstacles: False)
        full = clearance(bare, ShapeSet.empty())
    assert np.array_equal(left_out, full)
    # a parked car in the street: its field is no longer the road edge's, nor are the obstacles none
    car = ShapeSet.from_shapes([Rect(40.0, -0.5, 0.0, 4.5, 1.8, id="parked")])
    parked = ClearanceField.build(area, car, 0.1, 3.0)
    assert not fc._exact_adds_nothing(parked, ShapeSet.empty())
    assert not fc._exact_adds_nothing(bare, car)
    assert not fc._exact_adds_nothing(parked, car)


def _pairs_reference(moving: ShapeSet, dims: np.ndarray, poses: np.ndarray, t: np.ndarray, cap: float) -> np.ndarray:
    """moving_clearance by its definition, every pair: the disc covers' least distance where the
    bounding circles come within ``cap`` (obstacles at constant velocity)."""
    e_off, e_r = dwa.disc_cover(L, W)
    e_R = math.hypot(0.5 * L, 0.5 * W)
    C, S = poses.shape[:2]
    out = np.full((C, S), cap)
    for k in range(moving.n):
        yaw_k, len_k, wid_k = dims[k]
        o_off, o_r = dwa.disc_cover(len_k, wid_k)
        o_R = math.hypot(0.5 * len_k, 0.5 * wid_k)
        for s in range(S):
            ck = moving.centre[k] + t[s] * moving.vel[k]
            for c in range(C):
                x, y, yaw = poses[c, s]
                if not math.hypot(x - ck[0], y - ck[1]) - e_R - o_R < cap:
                    continue
                ego = np.array([x, y]) + e_off[:, None] * np.array([math.cos(yaw), math.sin(yaw)])
                obs = ck + o_off[:, None] * np.array([math.cos(yaw_k), math.sin(yaw_k)])
                d = np.hypot(*(ego[:, None, :] - obs[None, :, :]).transpose(2, 0, 1)).min()
                out[c, s] = min(out[c, s], d - e_r - o_r)
    return out


def test_moving_clearance_is_the_disc_covers_distance_of_every_pair_near_and_far():
    cfg = Config()
    veh, dc = cfg.vehicle, cfg.dwa
    win = dwa.dynamic_window(8.0, 0.0, veh, 0.1)
    v, w = dwa.sample_candidates(win, dc, veh)
    t = dwa.sample_times(win, dc, 0.5 * math.hypot(L, W), 0.1)
    poses = dwa.rollout_poses(0.0, 0.0, 0.0, v, w, t)
    cars = [Rect(14.0, 3.5, math.pi, 4.5, 1.8, -8.0, 0.0, id="oncoming"),      # meets the rollouts
            Rect(24.0, -1.0, 0.0, 4.5, 1.8, 2.0, 0.0, id="ahead"),             # reached by the fast ones late
            Rect(-40.0, 30.0, 0.5, 4.5, 1.8, 1.0, 0.5, id="far"),              # never near any
            Rect(20.0, -20.0, math.pi / 2, 4.5, 1.8, 0.0, 6.0, id="crossing")]  # far until late
    moving = ShapeSet.from_shapes(cars)
    dims = np.array([[c.yaw, c.length, c.width] for c in cars])
    got = dwa.moving_clearance(moving, dims, poses, t, L, W, dc.clearance_cap_m)
    ref = _pairs_reference(moving, dims, poses, t, dc.clearance_cap_m)
    assert np.max(np.abs(got - ref)) < 1e-12
    assert (got < dc.clearance_cap_m).sum() > 100          # the near ones are paired
    # each obstacle alone: the far one changes nothing, the others do
    for k, car in enumerate(cars):
        one = dwa.moving_clearance(moving.subset(np.array([k])), dims[k:k + 1], poses, t, L, W, dc.clearance_cap_m)
        assert np.max(np.abs(one - _pairs_reference(moving.subset(np.array([k])), dims[k:k + 1], poses, t,
                                                    dc.clearance_cap_m))) < 1e-12
        assert (one < dc.clearance_cap_m).any() == (car.id != "far"), car.id


def test_a_window_with_far_traffic_scores_as_without_it():
    """An obstacle far from every rollout: the window's evaluation is the one without it, array for array."""
    cfg = Config()
    veh, dc = cfg.vehicle, cfg.dwa
    area = DrivableArea.box(0.0, -6.0, 200.0, 6.0)
    field = ClearanceField.build(area, ShapeSet.empty(), 0.1, 3.2)
    ego = EgoState(5.0, 0.0, 0.0, 8.0, 0.0, length=L, width=W)
    near = Rect(25.0, 3.0, math.pi, 4.5, 1.8, -6.0, 0.0, id="oncoming")
    far = Rect(150.0, -3.0, 0.0, 4.5, 1.8, 3.0, 0.0, id="far")

    def run(cars: list[Rect]) -> dwa.Evaluation:
        dims = np.array([[c.yaw, c.length, c.width] for c in cars])
        return dwa.evaluate(ego, field, ShapeSet.from_shapes(cars), dims, (150.0, 0.0), 0.1, veh, dc,
                            dc.heading_time_s, 2.0, obstacles=ShapeSet.empty())

    with_far, without = run([near, far]), run([near])
    for name in ("clear", "admissible", "t_free", "raw", "terms"):
        assert np.array_equal(getattr(with_far, name), getattr(without, name)), name
    assert not with_far.admissible.all()                  # the near one does decide something
