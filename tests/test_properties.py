"""Property tests of the planning core (hypothesis): window, safety, no exceptions."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from sumo_acodwa.config import Config
from sumo_acodwa.drivable import DrivableArea
from sumo_acodwa.errors import NoPathError
from sumo_acodwa.geometry import Disc, Polygon, Rect, ShapeSet
from sumo_acodwa.planning.controller import Controller
from sumo_acodwa.planning.world import EgoState, Snapshot

AREA = DrivableArea.box(0.0, -7.0, 45.0, 7.0)
CFG = {p: Config().with_overrides({"planner.global_planner": "astar", "planner.local_planner": p})
       for p in ("aco-dwa", "dwa")}


def world(seed: int, n: int, n_moving: int):
    rng = np.random.default_rng(seed)
    shapes = []
    for k in range(n):
        x, y = rng.uniform(10, 40), rng.uniform(-6, 6)
        kind = k % 3
        if kind == 0:
            shapes.append(Rect(x, y, rng.uniform(-np.pi, np.pi), 4.5, 1.8))
        elif kind == 1:
            shapes.append(Disc(x, y, rng.uniform(0.2, 0.6)))
        else:
            a = rng.uniform(0, np.pi)
            c, s = math.cos(a), math.sin(a)
            shapes.append(Polygon(tuple((x + c * u - s * v, y + s * u + c * v)
                                        for u, v in ((1.5, 0.3), (-1.5, 0.3), (-1.5, -0.3), (1.5, -0.3)))))
    moving = [Rect(rng.uniform(15, 45), rng.uniform(-5, 5), math.pi, 4.5, 1.8, vx=-rng.uniform(1, 6))
              for _ in range(n_moving)]
    return ShapeSet.from_shapes(shapes), ShapeSet.from_shapes(moving)


@settings(max_examples=150, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.filter_too_much])
@given(seed=st.integers(0, 10**6), n=st.integers(0, 10), n_moving=st.integers(0, 2),
       x=st.floats(2.5, 9.0), y=st.floats(-4.5, 4.5), yaw=st.floats(-1.2, 1.2),
       v=st.floats(0.0, 13.89), w=st.floats(-1.0, 1.0), planner=st.sampled_from(["aco-dwa", "dwa"]))
def test_command_in_window_safe_and_no_exception(seed, n, n_moving, x, y, yaw, v, w, planner):
    static, moving = world(seed, n, n_moving)
    everything = static.concat(moving)
    pose = np.array([[x, y, yaw]])
    # a valid state: the ego on the road, clear of every obstacle
    assume(bool(AREA.contains(np.array([[x, y]]))[0]))
    assume(everything.n == 0 or float(everything.rect_distance(pose, 4.5, 1.8).min()) > 0.6)
    cfg = CFG[planner]
    ctrl = Controller(cfg, np.random.default_rng(seed))
    snap = Snapshot(0.0, EgoState(x, y, yaw, v, w), static, moving, AREA, (42.0, 0.0), 0.1)
    try:
        ctrl.prepare(snap)
    except NoPathError:
        assume(False)
    cmd = ctrl.step(snap)     # never raises on valid input
    veh, dt = cfg.vehicle, 0.1
    # inside U_s (eq 4) and U_d (eq 6), braking included
    assert 0.0 <= cmd.v <= max(veh.v_max_mps, v) + 1e-9
    assert v - veh.decel_mps2 * dt - 1e-9 <= cmd.v <= v + veh.accel_mps2 * dt + 1e-9
    assert abs(cmd.w - w) <= veh.dw_max_radps2 * dt + 1e-9 and abs(cmd.w) <= veh.w_max_radps + 1e-9
    # the commanded pose is the arc of (v, w) over one period
    assert math.isfinite(cmd.x) and math.isfinite(cmd.y) and math.isfinite(cmd.yaw)
    if not cmd.trace.braking:
        # an admissible command was sent: its next pose overlaps nothing (moving obstacles predicted)
        nxt = np.array([[cmd.x, cmd.y, cmd.yaw]])
        if static.n:
            assert not static.rect_overlaps(nxt, 4.5, 1.8).any()
        if moving.n:
            assert not moving.rect_overlaps(nxt, 4.5, 1.8, t=np.array([dt])).any()
