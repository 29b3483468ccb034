"""The controller in a closed loop without SUMO (kinematic integration), and its input checks."""

import numpy as np
import pytest

from sumo_acodwa.config import Config
from sumo_acodwa.drivable import DrivableArea
from sumo_acodwa.errors import GoalError, NoPathError
from sumo_acodwa.geometry import Rect, ShapeSet
from sumo_acodwa.kinematic import random_field, run_closed_loop
from sumo_acodwa.planning.controller import Controller
from sumo_acodwa.planning.world import EgoState, Snapshot


@pytest.mark.parametrize("seed", [0, 2, 4])
def test_aco_dwa_reaches_goal_without_collision(seed):
    cfg = Config().with_overrides({"aco.iterations": 20})
    f = random_field(seed, 20, cfg)
    r = run_closed_loop(f, cfg, seed)
    assert r.collisions == 0
    # it may creep past an obstacle down to the hard minimum clearance, never closer
    # (less the distance a footprint point moves between two rollout samples at creeping speed)
    assert r.min_clearance_m >= cfg.map.min_clearance_m - 0.03
    assert r.reached, f"seed {seed}: stuck={r.stuck} after {r.steps} steps"
    assert r.path_length_m >= np.hypot(f.goal[0] - f.start[0], f.goal[1] - f.start[1]) - 2.0


@pytest.mark.parametrize("mover", [
    Rect(70.0, 3.5, np.pi, 4.5, 1.8, vx=-8.0, id="oncoming_next_lane"),
    Rect(30.0, 0.0, 0.0, 4.5, 1.8, vx=2.0, id="slow_car_ahead"),     # to be overtaken
    Rect(60.0, -5.0, np.pi / 2, 4.5, 1.8, vy=2.0, id="crossing"),
])
def test_moving_obstacle_is_avoided(mover):
    from sumo_acodwa.kinematic import Field
    area = DrivableArea.box(0, -7, 90, 7)
    cfg = Config().with_overrides({"planner.global_planner": "astar"})
    f = Field(area, ShapeSet.empty(), (6.0, 0.0, 0.0), (84.0, 0.0), 0, 0, (mover,))
    r = run_closed_loop(f, cfg, 0)
    assert r.collisions == 0 and r.reached, (r.collisions, r.steps, r.stuck)
    assert r.min_clearance_m > 0.3


def _snap(goal, static):
    return Snapshot(0.0, EgoState(5.0, 0.0, 0.0), static, ShapeSet.empty(), DrivableArea.box(0, -6, 60, 6), goal)


def test_goal_errors():
    static = ShapeSet.from_shapes([Rect(30, 0, 0, 4.5, 1.8, id="parked_7")])
    c = Controller(Config(), np.random.default_rng(0))
    with pytest.raises(GoalError, match=r"goal \(80.00, 0.00\) is off the drivable area"):
        c.prepare(_snap((80.0, 0.0), static))
    with pytest.raises(GoalError, match="inside obstacle parked_7"):
        c.prepare(_snap((30.5, 0.2), static))


def test_blocked_field_raises_no_path():
    wall = ShapeSet.from_shapes([Rect(30, 0, 0, 1.0, 12.5, id="wall")])
    c = Controller(Config(), np.random.default_rng(0))
    with pytest.raises(NoPathError, match=r"no passage from start \(5.00, 0.00\) to goal \(55.00, 0.00\)"):
        c.prepare(_snap((55.0, 0.0), wall))
