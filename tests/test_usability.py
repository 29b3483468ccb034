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
from sumo_acodwa.sim.cosim import default_out_dir, place_sumo_outputs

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
    # the roadside-parked car is no obstacle, and the load says so
    assert "1 parked/stopped vehicles stand off the drivable area" in r.stderr
