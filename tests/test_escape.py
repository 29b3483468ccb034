"""A car standing inside the distance threshold of a standing car gets out (planning/dwa.py:
:func:`~sumo_acodwa.planning.dwa.escape_inside`), never nearer to it than it is."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from sumo_acodwa.config import Config, weight_set
from sumo_acodwa.drivable import DrivableArea
from sumo_acodwa.geometry import Rect, ShapeSet
from sumo_acodwa.kinematic import Field, run_closed_loop
from sumo_acodwa.planning import dwa
from sumo_acodwa.planning.clearance_field import ClearanceField
from sumo_acodwa.planning.world import EgoState

L, W = 4.5, 1.8


def _scene(gap: float, yaw: float) -> tuple[ClearanceField, ShapeSet, np.ndarray, float]:
    """A car standing at the origin of a 12 m wide road, a standing car on its right ``gap`` [m] from its
    side (their sides parallel for ``yaw`` 0), the goal 60 m ahead."""
    area = DrivableArea.box(-20.0, -6.0, 80.0, 6.0)
    field = ClearanceField.build(area, ShapeSet.empty(), 0.1, 3.2)
    other = Rect(1.0, -(W + gap), 0.0, L, W, id="other", kind="vehicle")
    moving = ShapeSet.from_shapes([other])
    return field, moving, np.array([[0.0, L, W]]), yaw


def _clearance_to(moving: ShapeSet, field: ClearanceField, x: float, y: float, yaw: float) -> float:
    rects = ShapeSet.from_shapes([Rect(float(moving.centre[0, 0]), float(moving.centre[0, 1]), 0.0, L, W)])
    return float(dwa.exact_static_clearance(field, rects, np.array([[x, y, yaw]]), L, W)[0])


def _c_now(field, moving, dims, x, y, yaw):
    """The controller's clearance now (planning/dwa_control.py): exact to the static ones, the discs to
    the vehicles."""
    here = np.array([[[x, y, yaw]]])
    c = float(dwa.exact_static_clearance(field, ShapeSet.empty(), here[0], L, W)[0])
    return min(c, float(dwa.moving_clearance(moving, dims, here, np.zeros(1), L, W, 3.0)[0, 0]))


def test_a_car_a_tenth_of_a_metre_from_a_standing_car_gets_out_never_nearer():
    cfg = Config()
    veh, dc = cfg.vehicle, cfg.dwa
    field, moving, dims, yaw = _scene(0.1, 0.0)
    x, y, v, w = 0.0, 0.0, 0.0, 0.0
    c0 = _clearance_to(moving, field, x, y, yaw)
    assert abs(c0 - 0.1) < 1e-6
    c_disc = _c_now(field, moving, dims, x, y, yaw)
    assert c_disc < 0.0              # the disc covers overlap: every candidate reads under zero

    def evaluate(d, x, y, yaw, v, w):
        return dwa.evaluate(EgoState(x, y, yaw, v, w, length=L, width=W), field, moving, dims, (60.0, 0.0), 0.1,
                            veh, d, dc.heading_time_s, _c_now(field, moving, dims, x, y, yaw),
                            min_clearance=cfg.map.min_clearance_m, obstacles=ShapeSet.empty())

    off = evaluate(replace(dc, escape_inside=False), x, y, yaw, v, w)
    assert not off.admissible.any()                        # without the escape the car stands for good
    ev = evaluate(dc, x, y, yaw, v, w)
    assert ev.admissible.any()
    assert (ev.v[ev.admissible] > 0.0).all()               # standing still is no way out
    # no admitted candidate turns towards the car (right, w < 0, brings the front corner nearer)
    assert (ev.w[ev.admissible] >= -1e-9).all()
    weights = np.asarray(weight_set(dc.weights))
    closest = c0
    out_at = None
    for k in range(200):                                   # 20 s
        ev = evaluate(dc, x, y, yaw, v, w)
        g = ev.scores(weights)
        if ev.admissible.any():
            j = int(np.argmax(g))
            v, w = float(ev.v[j]), float(ev.w[j])
        else:
            v, w = dwa.braking_command(v, w, veh, 0.1)
        x, y, yaw = dwa.arc_pose(x, y, yaw, v, w, 0.1)
        c = _clearance_to(moving, field, x, y, yaw)
        assert c >= closest - dwa.ESCAPE_TOL_M - 1e-9, (k, c, closest)   # never nearer
        closest = min(closest, c)
        if out_at is None and _c_now(field, moving, dims, x, y, yaw) >= dc.dist_threshold_m:
            out_at = k
    assert out_at is not None and out_at < 150              # out of the threshold within 15 s
    assert x > 4.0                                            # on its way to the goal


def _side_by_side() -> Field:
    """A car standing 0.1 m beside a standing car (on its right, 2 m further on), on an 8 m road; the
    goal 53 m ahead."""
    area = DrivableArea.box(0.0, -4.0, 80.0, 4.0)
    car = Rect(22.0, 1.0 - W - 0.1, 0.0, L, W, 0.0, 0.0, id="other")
    return Field(area, ShapeSet.empty(), (20.0, 1.0, 0.0), (75.0, 1.0), 0, 1, moving=(car,))


def test_in_the_closed_loop_the_car_beside_a_standing_car_drives_out_alone():
    """The DWA alone (the recovery off): without the escape the car stands where it is until the run
    calls it stuck; with it, it drives along the standing car, never nearer than 0.1 m, and on to the
    goal."""
    base = {"planner.global_planner": "astar", "recovery.enabled": False}
    stuck = run_closed_loop(_side_by_side(), Config().with_overrides({**base, "dwa.escape_inside": False}), 0,
                            max_steps=600)
    assert not stuck.reached and stuck.end_reason == "stuck"
    assert np.allclose(stuck.poses[-1], [20.0, 1.0, 0.0])
    r = run_closed_loop(_side_by_side(), Config().with_overrides(base), 0, max_steps=600)
    assert r.reached and r.collisions == 0
    assert r.min_clearance_m >= 0.1 - dwa.ESCAPE_TOL_M
