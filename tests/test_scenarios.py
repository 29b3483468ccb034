"""Shipped scenarios and the generator, against real SUMO."""

from __future__ import annotations

import hashlib
from pathlib import Path

import pytest

from sumo_acodwa.config import Config
from sumo_acodwa.errors import InputError, NoPathError
from sumo_acodwa.scenario.files import read_scenario
from sumo_acodwa.scenario.generate import generate_scenario
from sumo_acodwa.sim import backend as be
from sumo_acodwa.sim.cosim import RunOptions, run_scenario, start_pose, wait_for_ego
from sumo_acodwa.sim.preview import astar_route
from sumo_acodwa.sim.scene import Scene, drivable_area

pytestmark = pytest.mark.sumo

ROOT = Path(__file__).resolve().parents[1]
# the real-network scenarios have their own tests (tests/test_real_networks.py), the two-way streets
# theirs (tests/test_street.py; whether the ego passes with oncoming traffic is issue 27's to measure)
SHIPPED = sorted(p.name for p in (ROOT / "scenarios").iterdir()
                 if (p / f"{p.name}.sumocfg").exists() and not p.name.startswith(("real_", "street_")))


def test_all_ten_scenarios_are_shipped():
    assert {"paper_3", "paper_4", "paper_5", "paper_3_fast", "paper_4_fast", "paper_5_fast", "corridor_sparse",
            "corridor_dense", "corridor_very_dense", "dynamic"} <= set(SHIPPED)


def load(cfg: Path, settle_steps: int = 5):
    """Start SUMO on a scenario, let parked vehicles settle, return (backend, scene, scenario)."""
    scn = read_scenario(cfg)
    b = be.start(["-c", str(scn.cfg), *be.SUMO_DEFAULTS])
    wait_for_ego(b, scn, "ego")
    for _ in range(settle_steps):
        be.step(b)
    return b, Scene(b, "ego", drivable_area(str(scn.net)), 60.0), scn


def astar_passage(scene: Scene, scn) -> float:
    """Length [m] of the A* route the controller plans on the scenario as SUMO placed it."""
    goal = scn.ego.point_param("goal", 2)
    return astar_route(scene, start_pose(scn, scene), (goal[0], goal[1])).length_m


@pytest.mark.parametrize("name", SHIPPED)
def test_shipped_scenario_aco_dwa_reaches_goal(name, tmp_path):
    res = run_scenario(RunOptions(ROOT / "scenarios" / name / f"{name}.sumocfg", tmp_path / "o", plot=False), Config())
    s = res.summary
    assert s["end_reason"] == "goal", f"{name}: {s['end_reason']} after {s['steps']} steps"
    # it may creep past obstacles down to the hard minimum clearance (map.min_clearance_m = 0.2 m),
    # held at the rollout samples; between them a footprint point moves at most a few decimetres
    assert not s["collision"] and s["min_clearance_m"] >= Config().map.min_clearance_m - 0.05
    assert s["planner"] == "aco-dwa" and s["global_planner"] == "aco"


def test_scenario_obstacles_are_where_the_files_put_them():
    b, scene, scn = load(ROOT / "scenarios" / "corridor_dense" / "corridor_dense.sumocfg")
    try:
        st = scene.static()
        kinds = {k: st.kinds.count(k) for k in set(st.kinds)}
        assert kinds == {"vehicle": 14, "poi": 5, "polygon": 8}
        # every obstacle lies (at least partly) on the drivable area
        assert scene.area.contains(st.centre).mean() > 0.8
        assert astar_passage(scene, scn) > 200.0
    finally:
        b.close()


DENSITIES = ("sparse", "dense", "very_dense")


@pytest.mark.parametrize("density", DENSITIES)
def test_generated_fields_are_valid_and_passable(density, tmp_path):
    counts = []
    for seed in range(20):
        cfg = generate_scenario("corridor", density, seed, tmp_path / f"s{seed}")
        b, scene, scn = load(cfg)
        try:
            st = scene.static()
            counts.append(tuple(sorted(map(tuple, st.centre.round(1).tolist()))))
            assert st.n >= {"sparse": 8, "dense": 20, "very_dense": 35}[density]
            assert astar_passage(scene, scn) > 200.0          # the passage A* promised, as SUMO placed it
            assert set(st.kinds) <= {"vehicle", "poi", "polygon"}
        finally:
            b.close()
    assert len(set(counts)) == 20    # the placement follows the seed: no two layouts alike


def test_same_seed_gives_byte_identical_files(tmp_path):
    def digest(d: Path) -> dict[str, str]:
        return {p.name: hashlib.sha256(p.read_bytes()).hexdigest() for p in sorted(d.iterdir())}
    a = generate_scenario("corridor", "dense", 11, tmp_path / "a")
    b = generate_scenario("corridor", "dense", 11, tmp_path / "b")
    c = generate_scenario("corridor", "dense", 12, tmp_path / "c")
    assert digest(a.parent) == digest(b.parent)
    assert digest(a.parent) != digest(c.parent)
    assert len(digest(a.parent)) == 4   # sumocfg, rou, add, and the network copied in


def test_generator_errors(tmp_path):
    with pytest.raises(InputError, match="unknown network 'nowhere'"):
        generate_scenario("nowhere", "dense", 0, tmp_path / "x")
    with pytest.raises(InputError, match="density 'thick'"):
        generate_scenario("corridor", "thick", 0, tmp_path / "x")
    with pytest.raises(NoPathError, match="no passable field of 567 obstacles in 3 draws"):
        generate_scenario("corridor", 150.0, 0, tmp_path / "x", max_draws=3)
    # a blocked field is written when asked for, and the run then reports no passage (exit 2)
    cfg = generate_scenario("corridor", 150.0, 0, tmp_path / "blocked", allow_blocked=True)
    with pytest.raises(NoPathError, match="no passage from start"):
        run_scenario(RunOptions(cfg, tmp_path / "o", plot=False), Config())


def test_generated_plaza_field_runs_to_the_goal(tmp_path):
    """The plaza is one 50 m wide lane: its start lies 12.5 m from the lane's centreline."""
    cfg = generate_scenario("plaza", "dense", 2, tmp_path / "g")
    b, scene, scn = load(cfg)
    try:
        assert scene.static().n >= 3
        assert 40.0 < astar_passage(scene, scn) < 60.0
    finally:
        b.close()
    res = run_scenario(RunOptions(cfg, tmp_path / "o", plot=False), Config())
    assert res.summary["end_reason"] == "goal" and not res.summary["collision"]


def test_generated_dynamic_field_runs(tmp_path):
    cfg = generate_scenario("corridor", "dense", 3, tmp_path / "g", moving_vph=600)
    res = run_scenario(RunOptions(cfg, tmp_path / "o", plot=False),
                       Config().with_overrides({"planner.global_planner": "astar"}))
    assert not res.summary["collision"]
    assert res.summary["end_reason"] in ("goal", "stuck", "end_time")
