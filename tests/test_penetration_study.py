"""Penetration-rate studies (issue 29): the ``[automate]`` axis of a study file, its bad values,
and a small real-SUMO study on real_berlin_mixed (shares 0 and 1, one seed, 70 simulated seconds)
whose study-level traffic.csv and report table hold every vehicle by share and class."""

from __future__ import annotations

import csv
import math
import re
import subprocess
import sys
from pathlib import Path

import pytest

from sumo_acodwa.errors import StudyError
from sumo_acodwa.study import results
from sumo_acodwa.study.engines import LocalEngine
from sumo_acodwa.study.forkserver import warm_tasks
from sumo_acodwa.study.report import TRAFFIC_OUT, report
from sumo_acodwa.study.runner import run_study
from sumo_acodwa.study.spec import load_study

REPO = Path(__file__).resolve().parents[1]
MIXED = REPO / "scenarios" / "real_berlin_mixed"
SHIPPED = REPO / "scenarios" / "studies" / "penetration.toml"


def small_mixed(d: Path, end_s: int = 70, flow_end_s: int = 10) -> Path:
    """real_berlin_mixed cut short: SUMO's end at ``end_s``, both flows ending at ``flow_end_s``
    (commuters depart every 8 s: 2 of them at 10 s; 1 background car)."""
    d.mkdir(parents=True, exist_ok=True)
    cfg = (MIXED / "real_berlin_mixed.sumocfg").read_text()
    cfg = cfg.replace("../../networks/", f"{REPO.as_posix()}/networks/").replace(
        "../real_berlin/", f"{REPO.as_posix()}/scenarios/real_berlin/").replace(
        '<end value="240"/>', f'<end value="{end_s}"/>')
    rou = re.sub(r'end="100"', f'end="{flow_end_s}"', (MIXED / "real_berlin_mixed.rou.xml").read_text())
    (d / "real_berlin_mixed.sumocfg").write_text(cfg)
    (d / "real_berlin_mixed.rou.xml").write_text(rou)
    return d / "real_berlin_mixed.sumocfg"


def write_study(d: Path, automate: str = 'vtype = "commuter"\nshares = [0, 1.0]', scenario: str = "") -> Path:
    scen = scenario or small_mixed(d / "scn").as_posix()
    p = d / "pen.toml"
    p.write_text(f'[study]\nseed = 29\nrepeats = 1\ntimeout_s = 900\nplot = false\nscenarios = ["{scen}"]\n\n'
                 f'[automate]\n{automate}\n\n[[planners]]\nname = "aco-dwa"\nlocal_planner = "aco-dwa"\n')
    return p


def test_shipped_study_expands_shares_x_seeds():
    """penetration.toml: 5 shares x 3 seeds of vType commuter on real_berlin_mixed, which has no ego."""
    st = load_study(SHIPPED)
    assert st.automate is not None and st.automate.vtype == "commuter"
    assert sorted(st.automate.shares) == [0.0, 0.1, 0.25, 0.5, 1.0]
    assert len(st.runs) == 15 and len({r.run_id for r in st.runs}) == 15
    assert sorted({r.share for r in st.runs}) == [0.0, 0.1, 0.25, 0.5, 1.0]
    assert {r.seed for r in st.runs} == {29000, 29001, 29002}
    assert all(dict(r.automate) == {"commuter": r.share} for r in st.runs)


def test_a_fleet_study_warms_up_with_nobody_automated():
    """The fork server's warm-up of a fleet study drives no agent (an agent's replanning worker
    would leave a thread, and a process with threads cannot fork); other studies' warm-ups keep theirs."""
    tasks = [{"scenario": "s.sumocfg", "overrides": {"a": 1}, "seed": 7, "automate": {"commuter": x}} for x in (1.0, 0.5)]
    warm = warm_tasks(tasks + [{"scenario": "s.sumocfg", "overrides": {"a": 2}, "seed": 7}])
    assert [w["automate"] for w in warm] == [{"commuter": 0.0}, {}]
    assert [w["overrides"]["run.max_sim_time_s"] for w in warm] == [4.0, 4.0]


def test_runs_without_automate_keep_their_ids(tmp_path):
    """The ``automate`` part of a run id is there only with ``[automate]``: older studies resume."""
    from sumo_acodwa.study.spec import run_id
    st = load_study(REPO / "scenarios" / "studies" / "example.toml")
    r = st.runs[0]
    assert r.automate == {} and r.share is None
    assert run_id(r.source, r.overrides, r.seed) == r.run_id
    assert run_id(r.source, r.overrides, r.seed, {"car": 0.5}) != r.run_id


@pytest.mark.parametrize("automate, key, words", [
    ('vtype = "commuter"\nshares = [0, 1.5]', "automate.shares[1]", "must be a fraction in [0, 1]"),
    ('vtype = "commuter"\nshares = [0, -0.1]', "automate.shares[1]", "must be a fraction in [0, 1]"),
    ('vtype = "commuter"\nshares = [0.5, 0.5]', "automate.shares[1]", "listed twice"),
    ('vtype = "commuter"\nshares = [true]', "automate.shares[0]", "must be a fraction"),
    ('vtype = "commuter"\nshares = []', "automate.shares", "non-empty list"),
    ('vtype = "commuter"\nshares = "0.5"', "automate.shares", "non-empty list"),
    ('vtype = "commuter"', "automate.shares", "missing"),
    ('shares = [0, 1]', "automate.vtype", "missing"),
    ('vtype = ""\nshares = [0, 1]', "automate.vtype", "non-empty string"),
    ('vtype = "bus"\nshares = [0, 1]', "automate.vtype", "'bus' is no vType of scenario"),
    ('vtype = "commuter"\nshares = [0, 1]\nshare = 2', "automate.share", "unknown key"),
])
def test_bad_automate_values_name_file_and_key(tmp_path, automate, key, words):
    """Each bad value: a StudyError naming the file and the key; from the CLI one line and exit 2,
    and nothing is left behind."""
    study = write_study(tmp_path, automate, scenario=(MIXED / "real_berlin_mixed.sumocfg").as_posix())
    with pytest.raises(StudyError) as exc:
        load_study(study)
    msg = str(exc.value)
    assert msg.startswith(f"{study}: {key}: ") and words in msg, msg
    out = tmp_path / "out"
    cp = subprocess.run([sys.executable, "-m", "sumo_acodwa", "batch", str(study), "--out", str(out)],
                        capture_output=True, text=True, cwd=REPO, timeout=120)
    assert cp.returncode == 2 and cp.stdout == ""
    assert cp.stderr.strip().splitlines() == [f"error: {msg}"]
    assert not out.exists()


def test_automate_needs_no_ego_but_a_plain_study_does(tmp_path):
    """real_berlin_mixed has no vehicle "ego": fine for a study that automates a vType, an error
    (naming the scenario key) for one that drives the scenario's ego."""
    scn = (MIXED / "real_berlin_mixed.sumocfg").as_posix()
    assert load_study(write_study(tmp_path, scenario=scn)).automate is not None
    plain = tmp_path / "plain.toml"
    plain.write_text(f'[study]\nscenarios = ["{scn}"]\n[[planners]]\nname = "a"\nlocal_planner = "aco-dwa"\n')
    with pytest.raises(StudyError, match=r"scenarios\[0\]: no vehicle 'ego'"):
        load_study(plain)


def _num(row: dict[str, str], col: str) -> float:
    return float(row[col]) if row[col] != "" else math.nan


@pytest.mark.sumo
@pytest.mark.slow
def test_small_penetration_study_traffic_by_share_and_class(tmp_path, monkeypatch):
    """Shares 0 and 1 of the 2 commuters, one seed, on the local engine. The study's traffic.csv has
    every vehicle of both runs with the run's share: at share 0 no vehicle is automated (the human
    baseline still has its tripinfo rows), at share 1 every commuter is and nothing else; the
    numbers are finite and positive. The report's table has a row per share and class, the share-1
    automated row with both agents and no contacts."""
    study = write_study(tmp_path)
    monkeypatch.setattr(LocalEngine, "warm_wait_s", 300.0)   # the runs are forked from the warmed-up server
    res = run_study(study, out=tmp_path / "out", engine="local", workers=2)
    assert res.all_ok, (tmp_path / "out" / "summary.csv").read_text()
    d = res.out_dir
    assert "Traceback" not in (d / "forkserver.log").read_text()   # it warmed up and forked
    runs = {float(r["share"]): r for r in results.latest_rows(d / "summary.csv").values()}
    assert set(runs) == {0.0, 1.0}
    assert res.agents == (int(runs[1.0]["agents_reached_goal"]), 2)
    assert runs[0.0]["agents"] == "0" and runs[0.0]["end_reason"] == "no automated vehicle"
    assert runs[1.0]["agents"] == "2" and runs[1.0]["agents_contacts"] == "0"
    assert {r["automate_vtype"] for r in runs.values()} == {"commuter"}

    with open(d / "traffic.csv", newline="") as fh:
        rows = list(csv.DictReader(fh))
    assert list(rows[0])[:7] == results.TRAFFIC_RUN_COLUMNS
    by_share: dict[float, list[dict[str, str]]] = {0.0: [], 1.0: []}
    for r in rows:
        by_share[float(r["share"])].append(r)
        assert r["run_id"] == runs[float(r["share"])]["run_id"] and r["seed"] == "29000"
    for share, vs in by_share.items():
        # 5 parked/stopped cars, 2 commuters, 1 background car: every one departed, each run
        assert sorted(v["vtype"] for v in vs) == sorted(
            ["parked_car"] * 3 + ["stopped_car"] * 2 + ["commuter"] * 2 + ["traffic_car"]), share
        for v in vs:
            for col in ("duration_s", "route_length_m", "depart_s"):
                assert math.isfinite(_num(v, col)) and _num(v, col) >= 0, (v["id"], col)
            assert math.isfinite(_num(v, "time_loss_s")) and _num(v, "time_loss_s") >= 0
        movers = [v for v in vs if v["vtype"] in ("commuter", "traffic_car")]
        assert all(_num(v, "duration_s") > 0 and _num(v, "route_length_m") > 0 for v in movers)
    assert {v["id"] for v in by_share[0.0] if v["automated"] == "1"} == set()
    assert {v["id"] for v in by_share[1.0] if v["automated"] == "1"} == {
        v["id"] for v in by_share[1.0] if v["vtype"] == "commuter"} == {"commuter.0", "commuter.1"}
    # a commuter finishes its 280 m before the end (70 s), driven by SUMO or by the planner
    for vs in by_share.values():
        done = [v for v in vs if v["vtype"] == "commuter" and v["finished"] == "1"]
        assert done and all(15.0 < _num(v, "duration_s") < 70.0 for v in done)
    assert 1 <= int(runs[1.0]["agents_reached_goal"]) <= 2

    out = report(d)
    with open(out / "traffic_by_share.csv", newline="") as fh:
        tab = list(csv.DictReader(fh))
    assert list(tab[0]) == TRAFFIC_OUT
    cell = {(float(r["share"]), r["vehicle_class"]): r for r in tab}
    assert set(cell) == {(s, c) for s in (0.0, 1.0) for c in ("automated", "human", "all")}
    assert cell[(0.0, "automated")]["trips_per_run"] == "0.0" and cell[(0.0, "automated")]["duration_s_n"] == "0"
    assert cell[(1.0, "automated")]["trips_per_run"] == "2.0"
    assert cell[(1.0, "automated")]["agents"] == "2" and cell[(1.0, "automated")]["agents_contacts"] == "0"
    # trips: the parked and stopped cars are none; 2 commuters and 1 background car at share 0
    assert cell[(0.0, "human")]["trips_per_run"] == "3.0" and cell[(1.0, "human")]["trips_per_run"] == "1.0"
    assert cell[(0.0, "all")]["trips_per_run"] == cell[(1.0, "all")]["trips_per_run"] == "3.0"
    for key in ((0.0, "human"), (0.0, "all"), (1.0, "automated"), (1.0, "human"), (1.0, "all")):
        m = float(cell[key]["duration_s_mean"])
        assert math.isfinite(m) and 15.0 < m <= 70.0 + 1e-6, key      # unfinished trips count to the end
        assert 0.0 <= float(cell[key]["time_loss_s_mean"]) < m, key
        assert int(cell[key]["duration_s_n"]) == 1, key          # one run (seed) per share
    md = (out / "report.md").read_text()
    assert "## Traffic by automated share of vType 'commuter'" in md
    assert md.count("| aco-dwa | 100 | automated | 1 | 2.0 |") == 1 and md.count("| aco-dwa | 0 | human | 1 | 3.0 |") == 1
