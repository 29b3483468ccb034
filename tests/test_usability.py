"""What a new user trips over (issue 13): each case against the real CLI and SUMO where SUMO is involved."""

from __future__ import annotations

import csv
import math
import os
import re
import shutil
import subprocess
import sys
import textwrap
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from sumo_acodwa.config import Config, load_config
from sumo_acodwa.metrics.records import STEP_COLUMNS, SUMMARY_COLUMNS, RunStats
from sumo_acodwa.paramdoc import documented_toml, parameters, params_text
from sumo_acodwa.sim.cosim import default_out_dir, hash_note, place_sumo_outputs

ROOT = Path(__file__).resolve().parents[1]
SCN = ROOT / "scenarios"
P3F = SCN / "paper_3_fast" / "paper_3_fast.sumocfg"
P4F = SCN / "paper_4_fast" / "paper_4_fast.sumocfg"
SHORT = ["--global-planner", "astar", "--no-plot", "--set", "run.max_sim_time_s=1.0"]   # ~10 steps


def env(**extra: str) -> dict[str, str]:
    e = dict(os.environ)
    e["PYTHONPATH"] = str(ROOT) + os.pathsep + e.get("PYTHONPATH", "")
    e.update(extra)
    return e


def cli(*args: str, cwd: Path = ROOT, environ: dict | None = None) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "sumo_acodwa", *args], capture_output=True, text=True, cwd=cwd,
                          timeout=300, env=environ or env())


def refused(r: subprocess.CompletedProcess, pattern: str) -> str:
    assert r.returncode == 2, (r.returncode, r.stdout[-800:], r.stderr[-2000:])
    lines = [x for x in r.stderr.splitlines() if x.strip()]
    assert len(lines) == 1 and "Traceback" not in r.stderr, r.stderr
    assert re.search(pattern, lines[0]), lines[0]
    return lines[0]


def summary(path: Path) -> dict[str, str]:
    rows = list(csv.DictReader(path.open()))
    assert len(rows) == 1
    return rows[0]


# -- item 1: SUMO's lane-based collision warnings about the ego ---------------------------------

_WARN_SCRIPT = textwrap.dedent("""
    import sys
    from sumo_acodwa.scenario.files import read_scenario
    from sumo_acodwa.sim import backend as be
    from sumo_acodwa.sim.cosim import wait_for_ego
    scn = read_scenario(sys.argv[1])
    b = be.start(["-c", str(scn.cfg), *be.SUMO_DEFAULTS], hide_collisions_of=None if sys.argv[2] == "show" else "ego")
    c = b.conn
    wait_for_ego(b, scn, "ego")
    c.vehicle.setSpeedMode("ego", 32)
    reports = 0
    for _ in range(5):   # the ego placed on top of stopped_9, as moveToXY places it
        x, y = c.vehicle.getPosition("stopped_9")
        c.vehicle.moveToXY("ego", "", -1, x, y, c.vehicle.getAngle("stopped_9"), 2)
        be.step(b)
        reports += sum("ego" in (k.collider, k.victim) for k in c.simulation.getCollisions())
    b.close()
    print("reports", reports, "hidden", b.hidden_warnings)
""")


@pytest.mark.sumo
@pytest.mark.parametrize("mode", ["hide", "show"])
def test_sumo_collision_warnings_hidden_by_default(mode):
    cfg = SCN / "corridor_dense" / "corridor_dense.sumocfg"
    r = subprocess.run([sys.executable, "-c", _WARN_SCRIPT, str(cfg), mode], capture_output=True, text=True,
                       env=env(), timeout=120, cwd=ROOT)
    assert r.returncode == 0, r.stderr
    reports, hidden = map(int, re.search(r"reports (\d+) hidden (\d+)", r.stdout).groups())
    assert reports >= 1                       # SUMO still reports them (summary.csv keeps the count) ...
    shown = len(re.findall(r"^Warning: .*'ego'.*collision|^Warning: .*collision.*'ego'", r.stderr, re.M))
    if mode == "hide":
        assert shown == 0 and hidden >= 1, r.stderr   # ... but does not print them
    else:
        assert shown >= 1 and hidden == 0, r.stderr


# -- item 3: replans apart from the control step ------------------------------------------------

def test_run_stats_keep_replans_apart():
    st = RunStats()
    for k in range(20):
        st.add(float(k), 0.0, 1.0, 900.0 if k == 5 else 10.0 + k % 2, False, False, 1.0, False, k == 5)
    s = st.summary()
    assert s["replans"] == 1 and s["replan_total_ms"] == 900.0
    assert s["mean_compute_ms"] == pytest.approx(np.mean([10.0 + k % 2 for k in range(20) if k != 5]))
    assert s["mean_compute_ms"] <= s["p95_compute_ms"] <= 11.0


# -- item 4: plausible bad input is exit 2, before anything starts -------------------------------

@pytest.mark.sumo
def test_negative_seed_refused_before_anything_starts(tmp_path):
    refused(cli("run", str(P3F), "--seed", "-1", "--out", str(tmp_path / "o")), r"--seed -1: must be an integer in 0\.\.")
    assert not (tmp_path / "o").exists()
    refused(cli("generate", "--network", "corridor", "--density", "dense", "--seed", "-1", "--out", str(tmp_path / "g")),
            r"--seed -1")
    assert not (tmp_path / "g").exists()


@pytest.mark.sumo
def test_sumo_refusing_leaves_no_half_folder(tmp_path):
    refused(cli("run", str(P3F), "--out", str(tmp_path / "o" / "deep"), "--", "--step-length", "fast"),
            r"SUMO could not load the scenario: Invalid Number Format")
    assert not (tmp_path / "o").exists()


def test_out_is_a_file(tmp_path):
    f = tmp_path / "hostname"
    f.write_text("x")
    refused(cli("run", str(P3F), "--out", str(f)), r"output folder .*hostname is a file, not a folder")


# -- items 4 and 9: prefixes with folders; SUMO outputs in the run's folder ----------------------

@pytest.mark.sumo
def test_prefix_folder_and_fcd_land_in_out(tmp_path):
    out = tmp_path / "out"
    r = cli("run", str(P3F), *SHORT, "--out", str(out), "--output-prefix", "sub/3.", "--seed", "3",
            "--", "--fcd-output", "fcd.xml", cwd=tmp_path)
    assert r.returncode == 1, r.stderr          # ends at run.max_sim_time_s
    assert summary(out / "sub" / "3.summary.csv")["seed"] == "3"
    assert (out / "sub" / "3.config.toml").exists() and (out / "sub" / "3.steps.csv").exists()
    fcd = out / "sub" / "3.fcd.xml"
    assert fcd.exists() and not (tmp_path / "fcd.xml").exists() and not (tmp_path / "sub").exists()
    # docs/outputs.md: FCD's time equals time_s, FCD's x, y are the front bumper of steps.csv's centre
    steps = {round(float(r["time_s"]), 3): r for r in csv.DictReader((out / "sub" / "3.steps.csv").open())}
    matched = 0
    for ts in ET.parse(fcd).getroot().iter("timestep"):
        row = steps.get(round(float(ts.get("time")), 3))
        ego = [v for v in ts.iter("vehicle") if v.get("id") == "ego"]
        if row is None or not ego:
            continue
        yaw = float(row["yaw_rad"])
        assert float(ego[0].get("x")) == pytest.approx(float(row["x_m"]) + 2.25 * math.cos(yaw), abs=0.011)
        assert float(ego[0].get("y")) == pytest.approx(float(row["y_m"]) + 2.25 * math.sin(yaw), abs=0.011)
        assert float(ego[0].get("speed")) == pytest.approx(float(row["speed_mps"]), abs=0.011)
        matched += 1
    assert matched >= 8


def test_place_sumo_outputs(tmp_path):
    args = ["--fcd-output", "f.xml", "--tripinfo-output=t/ti.xml", "--end", "10", "--summary-output", "/abs/s.xml",
            "--fcd-output.filter-edges.input-file", "e.txt"]
    got = place_sumo_outputs(args, tmp_path, "sub/3.")
    assert got == ["--fcd-output", str(tmp_path / "f.xml"), f"--tripinfo-output={tmp_path / 't' / 'ti.xml'}",
                   "--end", "10", "--summary-output", "/abs/s.xml", "--fcd-output.filter-edges.input-file", "e.txt"]
    assert (tmp_path / "sub").is_dir() and (tmp_path / "t" / "sub").is_dir()


# -- item 5: --gui without a display; --traci without stray output --------------------------------

@pytest.mark.sumo
def test_gui_without_display(tmp_path):
    e = {k: v for k, v in env().items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    refused(cli("run", str(P3F), "--gui", "--out", str(tmp_path / "o"), environ=e), r"--gui needs a display.*DISPLAY")
    if shutil.which("Xvfb") is None:   # a display that does not exist: sumo-gui's own words
        refused(cli("run", str(P3F), "--gui", "--out", str(tmp_path / "o"), environ=dict(e, DISPLAY=":77")),
                r"sumo-gui could not load the scenario: .*unable to open display")
    assert not (tmp_path / "o").exists()


@pytest.mark.sumo
def test_traci_prints_no_retrying(tmp_path):
    r = cli("run", str(P3F), *SHORT, "--traci", "--out", str(tmp_path / "o"))
    assert r.returncode == 1, r.stderr
    assert "Retrying" not in r.stdout + r.stderr
    assert r.stdout.startswith("paper_3_fast: aco-dwa (astar route), seed 42: end_time")


@pytest.mark.sumo
def test_sumo_end_option_ends_the_run(tmp_path):
    """SUMO's own --end after the scenario overrides the .sumocfg's (120 s on paper_3) for the run too."""
    r = cli("run", str(P3F), "--no-plot", "--out", str(tmp_path / "o"), "--", "--end", "2.5")
    assert r.returncode == 1, r.stderr
    s = summary(tmp_path / "o" / "summary.csv")
    assert s["end_reason"] == "end_time" and float(s["sim_time_s"]) == pytest.approx(2.5, abs=0.11)


# -- item 6: near-misses of the plugin's own options ------------------------------------------------

def test_near_miss_options_and_keys():
    refused(cli("run", str(P3F), "--planer", "dwa"), r"unknown option --planer: did you mean --planner\?")
    refused(cli("run", str(P3F), "--wieghts", "fig1_high"), r"did you mean --weights\?")
    refused(cli("run", str(P3F), "--set", "dwa.predict_time=2"),
            r"unknown parameter 'dwa\.predict_time'; did you mean 'dwa\.predict_time_s'\?")
    refused(cli("run", str(P3F), "--set", "predict_time_s=2"), r"did you mean 'dwa\.predict_time_s'\?")
    # --debug after the subcommand is the plugin's, not SUMO's: the seed is refused, not --debug
    refused(cli("run", str(P3F), "--debug", "--seed", "-2"), r"--seed -2")


@pytest.mark.sumo
def test_sumo_options_still_pass(tmp_path):
    r = cli("run", str(P3F), *SHORT, "--out", str(tmp_path / "o"), "--time-to-teleport", "-1", "--end", "50")
    assert r.returncode == 1, r.stderr
    assert summary(tmp_path / "o" / "summary.csv")["end_reason"] == "end_time"


# -- item 7: --version ----------------------------------------------------------------------------

def test_version():
    from sumo_acodwa import __version__
    for args in (["--version"], ["run", "--version"]):
        r = cli(*args)
        assert r.returncode == 0, r.stderr
        assert r.stdout.strip() == f"sumo_acodwa {__version__} (Eclipse SUMO 1.28.0)", r.stdout


# -- item 8: runSeeds drives sumo-acodwa-run ---------------------------------------------------------

@pytest.mark.sumo
def test_run_seeds_two_scenarios_two_seeds(tmp_path):
    import sumo
    text = (ROOT / "pyproject.toml").read_text()
    assert 'sumo-acodwa-run = "sumo_acodwa.cli:run_main"' in text
    app = tmp_path / "sumo-acodwa-run"   # what the entry point installs, run from this checkout
    app.write_text(f"#!/bin/sh\nexec {sys.executable} -c 'import sys; from sumo_acodwa.cli import run_main; "
                   "sys.exit(run_main())' \"$@\"\n")
    app.chmod(0o755)
    run_seeds = Path(sumo.SUMO_HOME) / "tools" / "runSeeds.py"
    r = subprocess.run([sys.executable, str(run_seeds), "-a", str(app), "-k", f"{P3F},{P4F}", "--seeds", "1,2", "--threads", "2",
                        *SHORT], capture_output=True, text=True, cwd=tmp_path, env=env(), timeout=300)
    # runSeeds.py itself exits 1 whatever its runs did (its main returns None): judge the runs
    for folder, name in (("paper_3", "paper_3_fast"), ("paper_4", "paper_4_fast")):
        for seed in (1, 2):
            s = summary(tmp_path / folder / f"{seed}.summary.csv")
            assert (s["scenario"], s["seed"], s["global_planner"]) == (name, str(seed), "astar")
    assert "Error" not in r.stderr, r.stderr


def test_runs_side_by_side_into_one_folder_leave_each_other_alone(tmp_path):
    """runSeeds.py --threads starts runs into one folder at once: each proves the folder writable with a
    probe file of its own, so none removes another's probe (and reports the folder unwritable), nor a
    file of the user's that happens to bear the probe's name."""
    import threading

    from sumo_acodwa.sim.cosim import prepare_out_dir
    sub = tmp_path / "paper_3"
    sub.mkdir()
    mine = sub / ".write-test"
    mine.write_text("the user's")
    errors: list[Exception] = []

    def runs(i: int) -> None:
        for j in range(150):
            try:
                prepare_out_dir(tmp_path, f"paper_3/{i}.{j}.")
            except Exception as exc:   # noqa: BLE001 - the test counts every failure
                errors.append(exc)
    threads = [threading.Thread(target=runs, args=(i,)) for i in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert errors == []
    assert mine.read_text() == "the user's"
    assert sorted(p.name for p in sub.iterdir()) == [".write-test"]


# -- item 10: no silent overwrite; folder names from what differs ------------------------------------

def test_default_out_dir_names_what_differs():
    base = Config()
    names = {
        default_out_dir("p", base, 42),
        default_out_dir("p", base.with_overrides({"dwa.weights": "fig2_low_heading"}), 42),
        default_out_dir("p", base.with_overrides({"dwa.predict_time_s": 2.0}), 42),
        default_out_dir("p", base.with_overrides({"dwa.predict_time_s": 2.5}), 42),
        default_out_dir("p", base, 42, {"goal": (1.0, 2.0)}),
        default_out_dir("p", base.with_overrides({"planner.local_planner": "dwa"}), 42),
    }
    assert len(names) == 6
    assert default_out_dir("p", base, 42) == Path("runs/p-aco-dwa-42")
    assert default_out_dir("p", base.with_overrides({"dwa.weights": "fig2_low_heading"}), 7) == \
        Path("runs/p-aco-dwa-fig2_low_heading-7")
    assert default_out_dir("p", base.with_overrides({"planner.local_planner": "dwa"}), 7) == Path("runs/p-dwa-default-7")


@pytest.mark.sumo
def test_finished_run_is_not_overwritten(tmp_path):
    out = tmp_path / "o"
    assert cli("run", str(P3F), *SHORT, "--out", str(out)).returncode == 1
    first = (out / "summary.csv").read_text()
    refused(cli("run", str(P3F), *SHORT, "--out", str(out), "--seed", "5"),
            r"summary\.csv exists: .* holds a finished run; add --force")
    assert (out / "summary.csv").read_text() == first
    assert cli("run", str(P3F), *SHORT, "--out", str(out), "--seed", "5", "--force").returncode == 1
    assert summary(out / "summary.csv")["seed"] == "5"


# -- item 12: outputs documented; parameters documented ------------------------------------------------

def _doc_rows(section: str) -> list[str]:
    text = (ROOT / "docs" / "outputs.md").read_text()
    part = text.split(f"## {section}", 1)[1].split("\n## ", 1)[0]
    return re.findall(r"^\| `([a-z0-9_]+)` \|", part, re.M)


def test_every_column_is_documented():
    assert _doc_rows("steps.csv") == STEP_COLUMNS
    assert _doc_rows("summary.csv") == SUMMARY_COLUMNS


def test_config_toml_is_commented_and_reads_back(tmp_path):
    cfg = Config().with_overrides({"dwa.predict_time_s": 2.0, "aco.ants": 7})
    text = documented_toml(cfg, "header")
    p = tmp_path / "c.toml"
    p.write_text(text)
    assert load_config(p) == cfg
    params = list(parameters())
    assert len(params) > 80
    for sec, name, _, _, rng, doc in params:
        assert doc, f"{sec}.{name} has no doc"
        m = re.search(rf"^# (.*)\n{re.escape(name)} = ", text.split(f"[{sec}]", 1)[1], re.M)
        assert m and doc in m.group(1) and rng in m.group(1), (sec, name)
    assert "(CHANGED)" in text.split("predict_time_s =")[0].rsplit("\n", 2)[-2]
    listing = params_text()
    assert all(f"{sec}.{name} = " in listing for sec, name, *_ in params)


def test_params_command():
    r = cli("params")
    assert r.returncode == 0
    assert re.search(r"dwa\.predict_time_s = 3\.0   valid \(0, 30\]\n\s+Table 1 prediction time", r.stdout)


# -- items 13 and 14: preview uses the run's goal and waits for parked vehicles --------------------------

@pytest.mark.sumo
def test_preview_route_end_goal_and_missing_folder(tmp_path):
    d = tmp_path / "s"
    shutil.copytree(SCN / "corridor_sparse", d)
    shutil.copytree(ROOT / "networks" / "corridor", tmp_path / "corridor")
    cfg = d / "corridor_sparse.sumocfg"
    cfg.write_text(cfg.read_text().replace("../../networks/corridor/", "../corridor/"))
    rou = d / "corridor_sparse.rou.xml"
    rou.write_text(re.sub(r'\s*<param key="goal" value="[^"]*"/>', "", rou.read_text()))
    png = tmp_path / "no" / "such" / "p.png"
    r = cli("preview", str(cfg), "--out", str(png))
    assert r.returncode == 0, r.stderr
    assert png.exists() and png.stat().st_size > 10000
    m = re.search(r"drives to \(([-\d.]+), ([-\d.]+)\) \(route end\)", r.stdout)
    assert m, r.stdout
    # the run's goal: 1 m before the end of the ego's last edge, on its lane (where the edge ends in a
    # dead end, as here, 1 m plus half the ego's 4.5 m)
    import sumolib
    net = sumolib.net.readNet(str(tmp_path / "corridor" / "corridor.net.xml"))
    edges = ET.parse(rou).getroot().find(".//vehicle[@id='ego']")
    route = edges.get("route")
    route_edges = (ET.parse(rou).getroot().find(f".//route[@id='{route}']").get("edges").split()
                   if route else edges.find("route").get("edges").split())
    last = net.getEdge(route_edges[-1])
    back = 1.0 if last.getOutgoing() else 1.0 + 0.5 * 4.5
    ends = [np.asarray(ln.getShape()[-1]) - back * (np.asarray(ln.getShape()[-1]) - np.asarray(ln.getShape()[-2]))
            / np.hypot(*(np.asarray(ln.getShape()[-1]) - np.asarray(ln.getShape()[-2])))
            for ln in last.getLanes()]
    got = np.array([float(m.group(1)), float(m.group(2))])
    assert min(np.hypot(*(got - e)) for e in ends) < 0.01
    assert float(m.group(1)) > 200          # the end of the corridor, not the start (x = 10)


@pytest.mark.sumo
def test_preview_waits_for_parking_vehicles(tmp_path):
    from sumo_acodwa.sim.preview import preview
    info = preview(SCN / "dynamic" / "dynamic.sumocfg", tmp_path / "d.png")
    # 4 parked + 4 stopped from the start, and parker_1, parker_2 once they reach their spaces (7.3 s, 11.9 s)
    assert info.counts["vehicle"] == 10 and info.settled_s > 11.0 and info.unsettled == 0
    assert info.goal == (230.0, -7.0) and info.goal_source == "goal param"


@pytest.mark.sumo
def test_own_scenario_walkthrough(tmp_path):
    """docs/own-scenario.md as written: its files, its netconvert command, its preview."""
    text = (ROOT / "docs" / "own-scenario.md").read_text()
    files = re.findall(r"^`(myroad/[\w.]+)`:\n\n```xml\n(.*?)```", text, re.M | re.S)
    assert len(files) == 5
    for name, body in files:
        (tmp_path / name).parent.mkdir(exist_ok=True)
        (tmp_path / name).write_text(body)
    cmd = re.search(r"^netconvert .*$", text, re.M).group(0).split()
    from sumo_acodwa.sim.backend import sumo_binary
    cmd[0] = str(Path(sumo_binary(False)).with_name("netconvert"))
    subprocess.run(cmd, cwd=tmp_path, check=True, capture_output=True, timeout=60)
    r = cli("preview", "myroad/myroad.sumocfg", "--out", "myroad/preview.png", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert r.stdout.startswith("wrote myroad/preview.png: myroad has 2 stopped or parked vehicles, 1 POIs and "
                               "1 polygons as obstacles; the ego starts at (5.00, -3.50) heading 90.0 deg"), r.stdout
    assert "an A* route of 107.3 m passes" in r.stdout
    # the roadside-parked car is no obstacle, and preview and run say so, naming it, as the doc shows
    warning = re.search(r"^WARNING sumo_acodwa\.sim\.scene: .*$", text, re.M).group(0)
    assert warning in r.stderr.splitlines() and warning.endswith(
        "are ignored as obstacles: parked_2 (a roadsideCapacity parkingArea or a parking=\"true\" stop puts cars "
        "beside the lanes; docs/own-scenario.md)")
    # the run prints what the doc shows (every line but its "..."), so the doc's numbers cannot drift
    run = cli("run", "myroad/myroad.sumocfg", "--no-plot", cwd=tmp_path)
    assert run.returncode == 0, run.stderr
    assert warning in run.stderr.splitlines()
    block = re.search(r"^python -m sumo_acodwa run myroad/myroad\.sumocfg\n```\n\n```\n(.*?)```", text, re.M | re.S)
    shown = [line for line in block.group(1).splitlines() if line.strip() != "..."]
    assert len(shown) == 4 and "goal after" in shown[0]
    assert [line for line in run.stdout.splitlines() if line in shown] == shown, run.stdout


# -- the API of your own loop (docs/api.md) -----------------------------------------------------------

def _libsumo(cfg_path: Path):
    import libsumo
    import sumolib

    from sumo_acodwa.sim import backend as be
    libsumo.start([sumolib.checkBinary("sumo"), "-c", str(cfg_path), *be.SUMO_DEFAULTS])
    return libsumo


@pytest.mark.sumo
def test_agent_for_a_vehicle_that_never_comes_ends_with_an_error():
    """A mistyped id (ego_A for ego_a) must not keep the README's loop waiting forever: the agent
    ends (done, "never entered") and step() raises EgoNotFoundError after enter_timeout_s."""
    from sumo_acodwa import EgoAgent, EgoNotFoundError
    c = _libsumo(SCN / "two_egos" / "two_egos.sumocfg")
    try:
        agents = [EgoAgent(c, "ego_a"), EgoAgent(c, "ego_A", enter_timeout_s=3.0)]
        with pytest.raises(EgoNotFoundError, match=r"vehicle 'ego_A' never entered the simulation \(the scenario's "
                                                   r"route files do not define it; waited until t=3\.1 s\)"):
            while not all(a.done for a in agents):
                for a in agents:
                    a.step()
                c.simulationStep()
        assert agents[1].done and agents[1].end_reason == "never entered" and not agents[1].waiting
        assert c.simulation.getTime() == pytest.approx(3.1)
        agents[0].close()
        c.simulationStep()    # ego_a's last moveToXY is applied: libsumo would carry it into the next simulation
    finally:
        c.close()


@pytest.mark.sumo
def test_agent_waits_for_a_late_depart_from_the_route_file(tmp_path):
    """A vehicle that departs at 8 s (its route file says so) is waited for past a 3 s timeout."""
    from sumo_acodwa import EgoAgent
    d = tmp_path / "s"
    shutil.copytree(SCN / "two_egos", d)
    rou = d / "two_egos.rou.xml"
    text = rou.read_text()
    rou.write_text(text.replace('<vehicle id="ego_b" type="ego_type" route="r_plaza" depart="0.00"',
                                '<vehicle id="ego_b" type="ego_type" route="r_plaza" depart="8.00"'))
    cfg = d / "two_egos.sumocfg"
    cfg.write_text(cfg.read_text().replace("../../networks/", str(ROOT / "networks") + "/"))
    c = _libsumo(cfg)
    try:
        a = EgoAgent(c, "ego_b", enter_timeout_s=3.0)
        while a.waiting:
            a.step()
            c.simulationStep()
        assert not a.done and c.simulation.getTime() == pytest.approx(8.2)
        a.close()
        c.simulationStep()    # the placement is applied (libsumo would carry it into the next simulation)
    finally:
        c.close()


@pytest.mark.sumo
def test_agent_takes_a_mapping_and_refuses_a_goal_off_the_network_up_front():
    import sumo_acodwa
    from sumo_acodwa import ConfigError, EgoAgent, GoalError
    exported = set(sumo_acodwa.__all__)
    assert {"EgoAgent", "Config", "InputError", "GoalError", "EgoNotFoundError", "ConfigError"} <= exported
    c = _libsumo(SCN / "paper_3" / "paper_3.sumocfg")
    try:
        with pytest.raises(GoalError, match=r"goal \(80\.00, 80\.00\) is off the drivable area: outside the network's "
                                            r"bounds x -25\.0\.\.75\.0, y -25\.0\.\.75\.0"):
            EgoAgent(c, "ego", goal=(80.0, 80.0))
        with pytest.raises(ConfigError, match=r"unknown parameter 'dwa\.predict_tme_s'"):
            EgoAgent(c, "ego", config={"dwa.predict_tme_s": 2.0})
        a = EgoAgent(c, "ego", config={"dwa.predict_time_s": 2.5})
        assert a.cfg == Config().with_overrides({"dwa.predict_time_s": 2.5}) != Config()
        assert EgoAgent(c, "ego", config=a.cfg).cfg is a.cfg
    finally:
        c.close()


def test_sumo_release_is_pinned_whole():
    """eclipse-sumo and libsumo 1.28.0 require sumo-data>=1.28.0 only: pyproject pins it, and what is
    installed is one release."""
    from importlib.metadata import version
    deps = (ROOT / "pyproject.toml").read_text()
    for pkg in ("eclipse-sumo", "sumo-data", "libsumo", "sumolib", "traci"):
        assert f'"{pkg}==1.28.0"' in deps, pkg
        assert version(pkg) == "1.28.0", pkg


@pytest.mark.sumo
def test_config_toml_says_what_the_folder_hash_stands_for(tmp_path):
    r = cli("run", str(SCN / "two_egos" / "two_egos.sumocfg"), *SHORT, cwd=tmp_path)
    assert r.returncode in (0, 1), r.stderr[-2000:]
    (folder,) = (tmp_path / "runs").iterdir()
    m = re.fullmatch(r"two_egos-aco-dwa-astar-([0-9a-f]{8})-42", folder.name)
    assert m, folder.name
    text = (folder / "config.toml").read_text()
    assert (f"# folder hash {m.group(1)} (in the default folder name) stands for what differs from the defaults: "
            "egos ego_a,ego_b; run.max_sim_time_s = 1.0\n") in text
    assert load_config(folder / "config.toml").run.max_sim_time_s == 1.0
    assert hash_note(Config()).startswith("folder hash: none")


def test_sumo_collision_line_says_what_to_make_of_it():
    from sumo_acodwa.cli import sumo_collision_words
    assert sumo_collision_words(0, 0) == "SUMO's lane-based collision check flagged nothing"
    text = sumo_collision_words(443, 1)
    assert text.startswith("SUMO's lane-based collision check flagged the ego in 443 step(s): not contacts, "
                           "nothing to act on (SUMO places a moveToXY'd car on one lane")
    assert text.endswith("; 1 SUMO warning line(s) about it hidden, --sumo-warnings shows them")


def test_objmode_clock_warning_is_not_shown_by_the_tests(request):
    """hybrid_kernels.search reads the clock in objmode inside a nogil kernel; numba warns when it compiles
    one. The module's own filter, set at import, holds in the main test process (conftest imports the
    kernels before pytest's warning capture) but not in a pytest-xdist worker (``-n 2``), which imports
    them while collecting, after which pytest restores the filters: pyproject's filterwarnings holds there."""
    import warnings

    import numba
    from _pytest.config import parse_warning_filter
    from numba import objmode

    def compile_and_catch(filters: list[str]) -> list[str]:
        @numba.njit(nogil=True)
        def clock(x):
            with objmode(t="float64"):
                t = 0.0
            return x + t

        with warnings.catch_warnings(record=True) as seen:
            warnings.resetwarnings()          # as a worker that imported the module while collecting
            warnings.simplefilter("always")
            for f in filters:
                warnings.filterwarnings(*parse_warning_filter(f, escape=False))
            assert clock(1.0) == 1.0
        return [str(w.message) for w in seen if "object mode" in str(w.message)]

    assert compile_and_catch([])              # numba does warn
    assert compile_and_catch(request.config.getini("filterwarnings")) == []


def test_readme_run_usage_lists_every_option_and_planner():
    """The README's `run` usage is checked against the parser and the planner registry, so it cannot
    fall behind them (it lacked pure-pursuit and --no-plot)."""
    from sumo_acodwa import registry
    from sumo_acodwa.cli import _subparser, make_parser
    readme = (ROOT / "README.md").read_text()
    usage = re.search(r"^python -m sumo_acodwa run SCENARIO\.sumocfg (.*?)```", readme, re.M | re.S).group(1)
    run = _subparser(make_parser(), "run")
    options = {o for a in run._actions for o in a.option_strings if o.startswith("--")} - {"--help",
                                                                                          "--configuration-file"}
    assert options and not [o for o in options if not re.search(rf"\[{re.escape(o)}[ \]]", usage)]
    assert f"[--planner {'|'.join(registry.LOCAL_NAMES)}]" in usage
    assert f"[--global-planner {'|'.join(registry.GLOBAL_NAMES)}]" in usage
    outputs = (ROOT / "docs" / "outputs.md").read_text()
    for column, names in (("planner", registry.LOCAL_NAMES), ("global_planner", registry.GLOBAL_NAMES)):
        row = re.search(rf"^\| `{column}` \|.*$", outputs, re.M).group(0)
        assert all(f"`{n}`" in row for n in names), row


def test_readme_own_loop_writes_into_an_ignored_folder():
    readme = (ROOT / "README.md").read_text()
    paths = re.findall(r'steps_csv="([^"]+)"', readme)
    assert paths
    for p in paths:
        r = subprocess.run(["git", "check-ignore", "-q", p], cwd=ROOT)
        assert r.returncode == 0, f"{p} would be written into the repository, not ignored by git"
    assert subprocess.run(["git", "check-ignore", "-q", "steps.ego_b.csv"], cwd=ROOT).returncode == 0


def test_every_option_of_every_command_has_help():
    import argparse

    from sumo_acodwa.cli import make_parser
    ap = make_parser()
    sub = next(a for a in ap._actions if isinstance(a, argparse._SubParsersAction))
    bare = [f"{name} {a.option_strings[0] if a.option_strings else a.dest}"
            for name, p in sub.choices.items() for a in p._actions
            if not a.help and a.dest not in ("help", "scenario", "study", "study_dir")]
    assert bare == []


def _run_on_a_terminal(args: list[str], cwd: Path) -> tuple[int, str, str]:
    """The CLI with stderr on a pseudo-terminal: exit code, stdout, what the terminal showed."""
    import pty
    master, slave = pty.openpty()
    p = subprocess.Popen([sys.executable, "-m", "sumo_acodwa", *args], stdout=subprocess.PIPE, stderr=slave,
                         cwd=cwd, env=env())
    os.close(slave)
    shown = b""
    while True:
        try:
            chunk = os.read(master, 65536)
        except OSError:       # the terminal's other end closed
            break
        if not chunk:
            break
        shown += chunk
    os.close(master)
    out = p.stdout.read().decode() if p.stdout else ""
    return p.wait(timeout=300), out, shown.decode().replace("\r\n", "\n")


@pytest.mark.sumo
def test_long_run_shows_its_progress_on_a_terminal_only(tmp_path):
    """On a terminal, a status line every 5 simulated seconds (time, distance to the goal, speed,
    what the ego does); with stderr not a terminal, nothing more than before."""
    args = ["run", str(SCN / "paper_3" / "paper_3.sumocfg"), "--no-plot", "--out"]
    code, out, shown = _run_on_a_terminal([*args, str(tmp_path / "tty")], tmp_path)
    assert code == 0 and "goal after 107 steps (10.7 s simulated)" in out, (out, shown)
    status = [line for line in shown.splitlines() if line.startswith("t=")]
    assert [s.split("  ")[0] for s in status] == ["t=5 s", "t=10 s"], shown
    assert all(re.fullmatch(r"t=\d+ s  ego: \d+\.\d m to the goal, \d+\.\d m/s, (following|adapting|braking|"
                            r"recovering \(\w+\))(, holding for .*)?", s) for s in status), status
    dists = [float(re.search(r"ego: ([\d.]+) m", s).group(1)) for s in status]
    assert dists[0] > dists[1] > 0.0
    piped = cli(*args, str(tmp_path / "pipe"))
    assert piped.returncode == 0 and piped.stderr == "", piped.stderr


def test_api_page_documents_every_argument_and_export():
    import inspect

    import sumo_acodwa
    from sumo_acodwa.sim.agent import EgoAgent
    page = (ROOT / "docs" / "api.md").read_text()
    args = [p for p in inspect.signature(EgoAgent.__init__).parameters if p != "self"]
    assert [a for a in args if f"| `{a}` |" not in page] == []
    head = re.search(r"^from sumo_acodwa import (.*)$", page, re.M).group(1).split(", ")
    assert set(head) <= set(sumo_acodwa.__all__) and all(hasattr(sumo_acodwa, n) for n in sumo_acodwa.__all__)
    for name in ("ConfigError", "GoalError", "EgoNotFoundError", "NoPathError", "ScenarioError"):
        assert f"`{name}`" in page, name


def test_generate_on_a_network_without_route_edges_says_which_it_took(tmp_path):
    r = cli("generate", "--help")
    assert "without them: along the network's longest passenger edge" in " ".join(r.stdout.split())
    r = cli("generate", "--net", str(ROOT / "networks" / "corridor" / "corridor.net.xml"), "--density", "sparse",
            "--seed", "1", "--out", str(tmp_path / "g"))
    assert r.returncode == 0, r.stderr
    assert r.stdout.splitlines()[-1] == "note: no --from/--to: the field follows the network's longest passenger edge"


def test_the_networks_own_traffic_light_warnings_are_one_line():
    """Issue 30 item 9: an OSM network's load-time warnings about its traffic-light programs (21 on the
    shipped Ingolstadt cut) are one note; other warnings pass as they are."""
    from sumo_acodwa.sim.backend import fold_network_warnings
    text = "".join(f"Warning: Missing green phase in tlLogic '33', program '{k}' for tl-index 12.\n" for k in range(21))
    text += "Warning: Vehicle 'x' has no route.\n"
    out = fold_network_warnings(text).splitlines()
    assert out[0] == "Warning: Vehicle 'x' has no route."
    assert out[1].startswith("note: SUMO warned 21 times about the network's own traffic-light programs (first: "
                             "Missing green phase in tlLogic '33', program '0'")
    assert len(out) == 2
    assert fold_network_warnings("Warning: Missing green phase in tlLogic 'a'.\n") == \
        "Warning: Missing green phase in tlLogic 'a'.\n"
