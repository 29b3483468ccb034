"""MPPI as a local controller (planning/mppi.py): its sampling keeps the car's limits, its rollouts
are the DWA's arcs, it drives free roads and a slalom without contact, brakes for a stopped car, is
deterministic for a seed, and runs through the CLI in SUMO."""

from __future__ import annotations

import csv
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from sumo_acodwa import registry
from sumo_acodwa.config import Config
from sumo_acodwa.drivable import DrivableArea
from sumo_acodwa.errors import ConfigError
from sumo_acodwa.geometry import Rect, ShapeSet
from sumo_acodwa.kinematic import Field, passable, random_field, run_closed_loop
from sumo_acodwa.planning import dwa, mppi
from sumo_acodwa.planning.episode import GOAL

ROOT = Path(__file__).resolve().parent.parent
PAPER3 = ROOT / "scenarios" / "paper_3" / "paper_3.sumocfg"
MPPI = Config().with_overrides({"planner.local_planner": "mppi"})


def test_mppi_is_a_registered_local_planner_with_a_validated_section():
    assert "mppi" in registry.LOCAL_NAMES
    assert isinstance(registry.local_planner("mppi", MPPI), mppi.MPPIController)
    with pytest.raises(ConfigError, match="mppi.samples = 0: must be >= 8"):
        Config().with_overrides({"mppi.samples": 0})
    with pytest.raises(ConfigError, match="mppi.temperature = 0.0: must be > 0"):
        Config().with_overrides({"mppi.temperature": 0.0})


def test_feasible_sequences_keep_every_limit_of_the_car():
    veh, dt, v_top = Config().vehicle, 0.1, 6.0
    rng = np.random.default_rng(3)
    v0, w0 = 8.0, 0.4      # above the cap and turning: it must brake at the limit, not jump to v_top
    v, w = mppi.feasible(rng.normal(3.0, 5.0, (64, 30)), rng.normal(0.0, 2.0, (64, 30)), v0, w0, veh, dt, v_top)
    dv = np.diff(v, axis=1, prepend=v0)
    dw = np.diff(w, axis=1, prepend=w0)
    assert v.min() >= 0.0 and dv.max() <= veh.accel_mps2 * dt + 1e-12 and dv.min() >= -veh.decel_mps2 * dt - 1e-12
    assert np.abs(dw).max() <= veh.dw_max_radps2 * dt + 1e-12 and np.abs(w).max() <= veh.w_max_radps + 1e-12
    # 8.0 -> 6.0 at 0.45 m/s a step: 7.55, 7.1, 6.65, 6.2, then at most the cap
    assert v[:, :4] == pytest.approx(np.tile([7.55, 7.1, 6.65, 6.2], (64, 1)))
    assert v[:, 4:].max() <= v_top + 1e-12
    # the curvature limit holds wherever the yaw-rate limit lets it (after the first few steps)
    k = math.tan(veh.max_steer_rad) / veh.wheelbase_m
    assert (np.abs(w[:, 10:]) <= k * v[:, 10:] + 1e-9).all()


def test_rollouts_of_constant_controls_are_the_dwa_arcs():
    v, w = np.array([0.0, 3.0, 7.5, 5.0]), np.array([0.0, 0.0, 0.6, -1.0])
    T, dt = 30, 0.1
    poses = mppi.rollout_sequences(1.0, -2.0, 0.3, np.repeat(v[:, None], T, 1), np.repeat(w[:, None], T, 1), dt)
    ref = dwa.rollout_poses(1.0, -2.0, 0.3, v, w, dt * np.arange(1, T + 1))
    assert np.abs(poses - ref).max() < 1e-9


def test_softmax_prefers_the_cheapest_sequence_by_the_temperature():
    wts = mppi.softmax_weights(np.array([1.0, 1.0 + 0.02 * math.log(2.0), 50.0]), 0.02)
    assert wts == pytest.approx([2 / 3, 1 / 3, 0.0], abs=1e-12)


def test_reaches_the_goal_on_a_free_road():
    f = random_field(1, 0, MPPI)
    r = run_closed_loop(f, MPPI, 1, max_steps=400)
    assert r.end_reason == GOAL and r.collisions == 0
    # 78 m from a standing start: up to speed and braking into the 2 m goal circle in under 16 s
    assert r.steps < 160 and r.path_length_m == pytest.approx(76.0, abs=1.0)


def _slalom() -> Field:
    """Three parked cars on alternating sides of an 8 m road, each reaching 0.6 m past the
    centre line: the car cannot drive straight, it weaves."""
    area = DrivableArea.box(0.0, -4.0, 70.0, 4.0)
    cars = [Rect(22.0, -1.5, 0.0, 4.5, 1.8, id="a", kind="vehicle"), Rect(34.0, 1.5, 0.0, 4.5, 1.8, id="b", kind="vehicle"),
            Rect(46.0, -1.5, 0.0, 4.5, 1.8, id="c", kind="vehicle")]
    static = ShapeSet.from_shapes(cars)
    return Field(area, static, (6.0, 0.0, 0.0), (64.0, 0.0), 0, len(cars))


def test_weaves_through_a_static_slalom_without_contact():
    f = _slalom()
    assert passable(f.area, f.static, f.start[:2], f.goal, MPPI)
    r = run_closed_loop(f, MPPI, 0, max_steps=600)
    assert r.end_reason == GOAL and r.collisions == 0
    assert r.min_clearance_m >= MPPI.map.min_clearance_m - 1e-9
    # it passed beside each car on the free side: above it at x = 22 and 46, below it at 34
    y_at = np.interp([22.0, 34.0, 46.0], r.poses[:, 0], r.poses[:, 1])
    assert y_at[0] > 0.3 and y_at[1] < -0.3 and y_at[2] > 0.3


def test_brakes_for_a_car_stopped_ahead_on_a_one_lane_road():
    area = DrivableArea.box(0.0, -2.0, 120.0, 2.0)
    stopped = Rect(60.0, 0.0, 0.0, 4.5, 1.8, id="stopped", kind="vehicle")   # in the moving layer, at rest
    f = Field(area, ShapeSet.empty(), (6.0, 0.0, 0.0), (110.0, 0.0), 0, 0, (stopped,))
    cfg = MPPI.with_overrides({"recovery.enabled": False})
    r = run_closed_loop(f, cfg, 0, max_steps=250)
    assert r.collisions == 0 and r.end_reason != GOAL
    speed = np.hypot(*np.diff(r.poses[:, :2], axis=0).T) / 0.1
    assert speed.max() > 6.0            # it got going ...
    assert speed[-20:].max() < 1e-6     # ... and stands behind the car
    gap = (60.0 - 2.25) - (r.poses[-1, 0] + 2.25)
    assert cfg.map.min_clearance_m - 1e-9 <= gap < 3.0


def test_the_same_seed_drives_the_same_way():
    f = random_field(11, 12, MPPI)
    a = run_closed_loop(f, MPPI, 5, max_steps=120)
    b = run_closed_loop(f, MPPI, 5, max_steps=120)
    c = run_closed_loop(f, MPPI, 6, max_steps=120)
    assert np.array_equal(a.poses, b.poses)
    assert not np.array_equal(a.poses[:len(c.poses)], c.poses[:len(a.poses)])   # the noise is the run's stream


@pytest.mark.sumo
def test_runs_paper_3_in_sumo_through_the_cli(tmp_path):
    r = subprocess.run([sys.executable, "-m", "sumo_acodwa", "run", str(PAPER3), "--planner", "mppi", "--no-plot",
                        "--out", str(tmp_path / "o")], capture_output=True, text=True, cwd=ROOT, timeout=900)
    assert r.returncode == 0, r.stderr[-2000:]
    with (tmp_path / "o" / "summary.csv").open() as fh:
        row = next(csv.DictReader(fh))
    assert row["planner"] == "mppi" and row["end_reason"] == "goal" and row["reached_goal"] == "1"
    assert row["collision"] == "0" and row["sumo_collisions"] == "0"
    with (tmp_path / "o" / "steps.csv").open() as fh:
        steps = list(csv.DictReader(fh))
    # the record's columns: MPPI's sample count on every commanded step, the free ones at most that
    driven = [s for s in steps if s["n_candidates"] not in ("", "0")]
    assert driven and all(int(s["n_candidates"]) == MPPI.mppi.samples for s in driven)
    assert all(0 <= int(s["n_admissible"]) <= MPPI.mppi.samples for s in driven)
