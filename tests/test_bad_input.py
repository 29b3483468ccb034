"""Bad input: each case exits with code 2 and one line on stderr naming the problem, no traceback."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

pytestmark = pytest.mark.sumo

ROOT = Path(__file__).resolve().parents[1]
PAPER3 = ROOT / "scenarios" / "paper_3" / "paper_3.sumocfg"


def cli(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "sumo_acodwa", *args], capture_output=True, text=True, cwd=ROOT,
                          timeout=300)


def one_line(r: subprocess.CompletedProcess, pattern: str) -> str:
    assert r.returncode == 2, (r.returncode, r.stdout[-500:], r.stderr[-2000:])
    assert "Traceback" not in r.stderr
    lines = [x for x in r.stderr.splitlines() if x.strip()]
    assert len(lines) == 1, r.stderr
    assert re.search(pattern, lines[0]), lines[0]
    return lines[0]


@pytest.fixture
def scen(tmp_path) -> Path:
    """A private copy of paper_3 with the network beside it."""
    d = tmp_path / "s"
    shutil.copytree(PAPER3.parent, d)
    shutil.copy(ROOT / "networks" / "plaza" / "plaza.net.xml", d / "plaza.net.xml")
    cfg = d / "paper_3.sumocfg"
    cfg.write_text(cfg.read_text().replace("../../networks/plaza/plaza.net.xml", "plaza.net.xml"))
    return cfg


def edit(path: Path, old: str, new: str) -> None:
    text = path.read_text()
    assert old in text, old
    path.write_text(text.replace(old, new))


def test_missing_sumocfg(tmp_path):
    one_line(cli("run", str(tmp_path / "nope.sumocfg")), r"scenario file not found: .*nope\.sumocfg")


def test_malformed_cfg(scen):
    scen.write_text(scen.read_text().replace("</configuration>", ""))
    one_line(cli("run", str(scen)), r"malformed XML in scenario file .*paper_3\.sumocfg: line \d+")


def test_malformed_net(scen):
    net = scen.parent / "plaza.net.xml"
    net.write_text(net.read_text()[:-40])
    one_line(cli("run", str(scen)), r"malformed XML in net file .*plaza\.net\.xml")


def test_malformed_routes(scen):
    edit(scen.parent / "paper_3.rou.xml", "</routes>", "<vehicle id=\"x\"</routes>")
    one_line(cli("run", str(scen)), r"malformed XML in route file .*paper_3\.rou\.xml: line \d+")


def test_malformed_additional(scen):
    edit(scen.parent / "paper_3.add.xml", "</additional>", "<poly id=\"oops\" shape=\"1,1 2,2\"></additional>")
    one_line(cli("run", str(scen)), r"malformed XML in additional file .*paper_3\.add\.xml")


def test_net_named_but_missing(scen):
    (scen.parent / "plaza.net.xml").unlink()
    one_line(cli("run", str(scen)), r"net file not found: .*plaza\.net\.xml")


def test_no_ego_vehicle(scen):
    edit(scen.parent / "paper_3.rou.xml", 'id="ego"', 'id="someone"')
    one_line(cli("run", str(scen)), r"no vehicle 'ego' in .*paper_3\.rou\.xml")


def test_unknown_ego_option(scen):
    one_line(cli("run", str(scen), "--ego", "ghost"), r"no vehicle 'ghost'")


def test_goal_off_the_network(tmp_path):
    one_line(cli("run", str(PAPER3), "--goal", "80,80", "--out", str(tmp_path / "o")),
             r"goal \(80\.00, 80\.00\) is off the drivable area")


def test_goal_param_off_the_network(scen, tmp_path):
    edit(scen.parent / "paper_3.rou.xml", 'value="32.50,47.50"', 'value="-40,10"')
    one_line(cli("run", str(scen), "--out", str(tmp_path / "o")), r"goal \(-40\.00, 10\.00\) is off the drivable area")


def test_malformed_goal_param(scen):
    edit(scen.parent / "paper_3.rou.xml", 'value="32.50,47.50"', 'value="north"')
    one_line(cli("run", str(scen)), r"param goal='north' .* is not a list of numbers")


def test_goal_inside_an_obstacle(tmp_path):
    one_line(cli("run", str(PAPER3), "--goal", "17,17", "--out", str(tmp_path / "o")),
             r"goal \(17\.00, 17\.00\) is inside obstacle barrier_1")


def test_field_with_no_passage(scen, tmp_path):
    # a wall of barriers across the whole plaza at y = 25
    edit(scen.parent / "paper_3.add.xml", "</additional>",
         '    <poly id="wall" type="barrier" shape="-1,24 51,24 51,26 -1,26" fill="1"/>\n</additional>')
    one_line(cli("run", str(scen), "--out", str(tmp_path / "o")),
             r"no passage from start \(12\.50, 2\.50\) to goal \(32\.50, 47\.50\)")


@pytest.mark.parametrize("value, fragment", [("-1", r"dwa\.predict_time_s = -1\.0: must be > 0"),
                                             ("nan", r"dwa\.predict_time_s = nan: must be a finite number")])
def test_bad_parameter_values(value, fragment):
    one_line(cli("run", str(PAPER3), "--set", f"dwa.predict_time_s={value}"), fragment)


def test_unknown_parameter_key():
    one_line(cli("run", str(PAPER3), "--set", "dwa.predict_time=2"), r"unknown parameter 'dwa\.predict_time'")


def test_bad_config_file(tmp_path):
    bad = tmp_path / "c.toml"
    bad.write_text("[aco]\nants = -3\n")
    one_line(cli("run", str(PAPER3), "--config", str(bad)), r"aco\.ants = -3: must be >= 1")
    bad.write_text("[aco\n")
    one_line(cli("run", str(PAPER3), "--config", str(bad)), r"is not valid TOML")


@pytest.mark.skipif(os.geteuid() == 0, reason="root can write anywhere; a file stands in for the directory")
def test_unwritable_out_readonly(tmp_path):
    d = tmp_path / "ro"
    d.mkdir()
    d.chmod(0o500)
    one_line(cli("run", str(PAPER3), "--out", str(d / "x")), r"output directory .* is not writable")


def test_unwritable_out(tmp_path):
    f = tmp_path / "a_file"
    f.write_text("not a directory")
    one_line(cli("run", str(PAPER3), "--out", str(f / "sub")), r"error: \S*a_file is a file, not a folder")


def test_invalid_sumo_option(tmp_path):
    one_line(cli("run", str(PAPER3), "--out", str(tmp_path / "o"), "--bogus-option", "1"),
             r"SUMO could not load the scenario: On processing option '--bogus-option': No option with the name")
    one_line(cli("run", str(PAPER3), "--out", str(tmp_path / "o"), "--", "--step-length", "fast"),
             r"SUMO could not load the scenario: Invalid Number Format \(double\) fast")


def test_unknown_command_option():
    one_line(cli("generate", "--network", "corridor", "--density", "dense", "--seed", "1", "--out", "x", "--frobnicate"),
             r"unknown option\(s\) for generate: --frobnicate")


def test_entity_bomb_is_refused(scen):
    rou = scen.parent / "paper_3.rou.xml"
    bomb = ('<?xml version="1.0"?>\n<!DOCTYPE lolz [<!ENTITY lol "lol">'
            + "".join(f'<!ENTITY lol{i} "{"&lol%s;" % (i - 1 if i > 1 else "")}' * 10 + '">' for i in range(1, 10))
            + ']>\n')
    rou.write_text(bomb + rou.read_text().split("?>", 1)[1])
    one_line(cli("run", str(scen)), r"route file .*paper_3\.rou\.xml line 2: XML DOCTYPE declarations are refused")


def test_invalid_study_file(tmp_path):
    st = tmp_path / "study.toml"
    st.write_text('[study]\nname = "x"\nbogus_key = 1\n')
    r = cli("batch", str(st), "--out", str(tmp_path / "o"))
    one_line(r, r"bogus_key")
    assert not (tmp_path / "o" / "runs").exists()


@pytest.mark.parametrize("name, pattern", [("p.txt", r"preview --out \S*p\.txt: the picture is a PNG; give a file name "
                                                     r"ending in \.png, e\.g\. \S*p\.png"),
                                           ("pimg", r"preview --out \S*pimg: .* e\.g\. \S*pimg\.png")])
def test_preview_out_not_a_png(tmp_path, name, pattern):
    one_line(cli("preview", str(PAPER3), "--out", str(tmp_path / "new" / name)), pattern)
    assert not (tmp_path / "new").exists()


def test_preview_out_unwritable(tmp_path):
    # /proc takes no new files, for root too (a read-only folder would not stop root)
    one_line(cli("preview", str(PAPER3), "--out", "/proc/field.png"),
             r"preview --out /proc/field\.png cannot be written")
    f = tmp_path / "afile"
    f.write_text("x")
    one_line(cli("preview", str(PAPER3), "--out", str(f / "sub" / "p.png")),
             r"folder \S*afile/sub cannot be created: Not a directory")


def test_generate_refusals_leave_no_folder(tmp_path):
    out = tmp_path / "g" / "deep"
    one_line(cli("generate", "--net", str(ROOT / "networks/corridor/corridor.net.xml"), "--from", "ZZZ", "--to", "ZZZ",
                 "--density", "dense", "--seed", "1", "--out", str(out)), r"--from 'ZZZ': no such edge")
    one_line(cli("generate", "--network", "corridor", "--density", "dense", "--seed", "1", "--moving", "-3",
                 "--out", str(out)), r"error: --moving -3: must be a flow of 0 or more vehicles per hour")
    assert list(tmp_path.iterdir()) == []


def test_output_prefix_through_a_file_blames_the_file(tmp_path):
    (tmp_path / "afile").write_text("x")
    r = subprocess.run([sys.executable, "-m", "sumo_acodwa", "run", str(PAPER3), "--out", "okout",
                        "--output-prefix", "../afile/x."], capture_output=True, text=True, cwd=tmp_path, timeout=300)
    one_line(r, r"--output-prefix '\.\./afile/x\.': afile is a file, not a folder")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["afile"]


def test_dask_scheduler_unreachable_leaves_nothing(tmp_path):
    pytest.importorskip("dask.distributed")
    st = tmp_path / "study.toml"
    st.write_text(f'[study]\nname = "x"\nscenarios = ["{PAPER3}"]\n[[planners]]\nname = "a"\nlocal_planner = "dwa"\n')
    one_line(cli("batch", str(st), "--out", str(tmp_path / "o"), "--engine", "dask",
                 "--scheduler", "tcp://127.0.0.1:1"),
             r"cannot connect to the Dask scheduler tcp://127\.0\.0\.1:1")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["study.toml"]
    (tmp_path / "o").mkdir()      # an existing study folder keeps what it had, and gets nothing new
    (tmp_path / "o" / "notes.txt").write_text("mine")
    one_line(cli("batch", str(st), "--out", str(tmp_path / "o"), "--scheduler", "tcp://127.0.0.1:1"),
             r"--scheduler needs --engine dask")
    assert sorted(p.name for p in (tmp_path / "o").iterdir()) == ["notes.txt"]


def test_negative_goal_coordinates_are_a_value(tmp_path):
    # argparse alone reads "-10,-3.5" as an option ("expected one argument"); the goal is parsed, and judged
    one_line(cli("run", str(PAPER3), "--goal", "-10,-3.5", "--out", str(tmp_path / "o")),
             r"goal \(-10\.00, -3\.50\) is off the drivable area")
    one_line(cli("preview", str(PAPER3), "--goal", "-10,-3.5", "--out", str(tmp_path / "p.png")),
             r"goal \(-10\.00, -3\.50\) is off the drivable area")


def test_goal_at_the_start_is_one_line(tmp_path):
    # the colony cannot route to where it stands: one line saying so, not two WARNINGs and "no ant reached the goal"
    one_line(cli("run", str(PAPER3), "--goal", "12.5,3", "--out", str(tmp_path / "o")),
             r"goal \(12\.50, 3\.00\) is 0\.50 m from the start \(12\.50, 2\.50\) of 'ego', within "
             r"planner\.goal_tolerance_m = 2 m: nothing to drive")
    assert not (tmp_path / "o").exists()
