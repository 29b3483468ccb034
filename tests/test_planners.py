"""Planners as plug-ins (issue 12): one registry feeds config, CLI, study; the safety filter serves
any local planner; the third local planner (pure pursuit) drives a SUMO scenario."""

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
from sumo_acodwa.errors import ConfigError, StudyError
from sumo_acodwa.planning.controller import Controller
from sumo_acodwa.planning.dwa_control import ColonyWeights, DWAController
from sumo_acodwa.planning.mppi import MPPIController
from sumo_acodwa.planning.pursuit import PurePursuitController
from sumo_acodwa.study.spec import load_study

ROOT = Path(__file__).resolve().parent.parent
PAPER3 = ROOT / "scenarios" / "paper_3" / "paper_3.sumocfg"


def test_registry_names_feed_config_cli_and_study(tmp_path):
    assert registry.LOCAL_NAMES == ("aco-dwa", "dwa", "pure-pursuit", "mppi")
    assert registry.GLOBAL_NAMES == ("aco", "astar", "hybrid-astar")
    # config validation: every registered name is accepted, anything else refused with the list
    for name in registry.LOCAL_NAMES:
        assert Config().with_overrides({"planner.local_planner": name}).planner.local_planner == name
    with pytest.raises(ConfigError, match="aco-dwa, dwa, pure-pursuit, mppi"):
        Config().with_overrides({"planner.local_planner": "teb"})
    # the CLI's choices and --help
    out = subprocess.run([sys.executable, "-m", "sumo_acodwa", "run", "--help"], capture_output=True, text=True,
                         cwd=ROOT, timeout=60).stdout
    assert "{aco-dwa,dwa,pure-pursuit,mppi}" in out and "{aco,astar,hybrid-astar}" in out
    assert "pure pursuit of the route's look-ahead point" in " ".join(out.split())
    # the study file's planner list
    text = f"""
[study]
name = "s"
scenarios = ["{PAPER3}"]

[[planners]]
name = "pp"
local_planner = "pure-pursuit"
global_planner = "hybrid-astar"
"""
    (tmp_path / "s.toml").write_text(text)
    study = load_study(tmp_path / "s.toml")
    assert [p.local_planner for p in study.planners] == ["pure-pursuit"]
    (tmp_path / "s.toml").write_text(text.replace('"pure-pursuit"', '"teb"'))
    with pytest.raises(StudyError, match="pure-pursuit"):
        load_study(tmp_path / "s.toml")


def test_the_controller_takes_its_local_controller_from_the_registry():
    def local(name):
        return Controller(Config().with_overrides({"planner.local_planner": name}), np.random.default_rng(0)).local
    assert isinstance(local("pure-pursuit"), PurePursuitController)
    assert isinstance(local("mppi"), MPPIController)
    dflt = Controller(Config(), np.random.default_rng(0)).local
    assert isinstance(dflt, DWAController) and isinstance(dflt.scorer, ColonyWeights)


@pytest.mark.sumo
def test_pure_pursuit_drives_paper_3_through_the_safety_filter(tmp_path):
    """The third local planner reaches the goal without contact, and steers the way pure pursuit
    says: the sign of the yaw rate is the sign of the arc to the look-ahead point."""
    from sumo_acodwa.sim.cosim import RunOptions, run_scenario
    cfg = Config().with_overrides({"planner.local_planner": "pure-pursuit", "planner.global_planner": "astar"})
    res = run_scenario(RunOptions(PAPER3, tmp_path / "o", plot=False), cfg)
    assert res.summary["end_reason"] == "goal" and res.summary["planner"] == "pure-pursuit"
    rows = list(csv.DictReader((tmp_path / "o" / "steps.csv").open()))
    assert all(r["collision"] == "" for r in rows) and float(res.summary["min_clearance_m"]) > 0.2
    agree = n = 0
    for prev, r in zip(rows, rows[1:]):
        if r["braking"] == "1" or r["recovery"] != "follow":
            continue
        x, y, yaw = float(prev["x_m"]), float(prev["y_m"]), float(prev["yaw_rad"])
        tx, ty = float(r["target_x_m"]), float(r["target_y_m"])
        kappa = 2.0 * math.sin(math.atan2(ty - y, tx - x) - yaw) / max(math.hypot(tx - x, ty - y), 1e-6)
        if abs(kappa) * float(r["speed_mps"]) < 0.05:
            continue
        n += 1
        agree += (float(r["yaw_rate_radps"]) > 0) == (kappa > 0)
    assert n >= 15 and agree / n >= 0.9
    # and it is not the DWA: the same run with dwa drives other rows
    res2 = run_scenario(RunOptions(PAPER3, tmp_path / "d", plot=False),
                        cfg.with_overrides({"planner.local_planner": "dwa"}))
    rows2 = list(csv.DictReader((tmp_path / "d" / "steps.csv").open()))
    assert res2.summary["end_reason"] == "goal"
    assert [r["yaw_rate_radps"] for r in rows2[:40]] != [r["yaw_rate_radps"] for r in rows[:40]]
