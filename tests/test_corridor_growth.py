"""The planning area grows when the route's corridor has no way: a wall across the ego's street in a
100 m grid city, the way round along the parallel street (outside the corridor of the route's edges,
their neighbours and 30 m); at start-up, and during the run when two cars stop side by side across
the street after the first route was planned."""

from __future__ import annotations

import csv
import logging
import subprocess
from pathlib import Path

import numpy as np
import pytest

from sumo_acodwa.config import Config
from sumo_acodwa.sim.backend import sumo_binary
from sumo_acodwa.sim.cosim import RunOptions, run_scenario
from sumo_acodwa.sim.scene import drivable_area, read_net

ROUTES = """<routes>
    <vType id="ego_type" length="4.5" width="1.8" maxSpeed="13.89" accel="2.5" decel="4.5" vClass="passenger"/>
    <vehicle id="ego" type="ego_type" depart="0.00" departPos="10" departSpeed="0.00">
        <route edges="A0B0 B0C0"/>
    </vehicle>
</routes>
"""
#: two cars that stop side by side across the ego's street at x = 150 m about 5 s in (the ego's first
#: route is planned before): b_east in the ego's lane, b_west in the oncoming one
BLOCKERS = """    <vType id="car" length="4.5" width="1.8" vClass="passenger"/>
    <vehicle id="b_east" type="car" depart="1.0" departPos="20" departLane="0">
        <route edges="B0C0"/><stop lane="B0C0_0" endPos="49" duration="1000"/>
    </vehicle>
    <vehicle id="b_west" type="car" depart="1.0" departPos="20" departLane="0">
        <route edges="C0B0"/><stop lane="C0B0_0" endPos="49" duration="1000"/>
    </vehicle>
</routes>"""
CONFIG = """<configuration>
    <input>
        <net-file value="grid.net.xml"/>
        <route-files value="grid.rou.xml"/>
        <additional-files value="grid.add.xml"/>
    </input>
    <time><begin value="0"/><end value="300"/><step-length value="0.1"/></time>
</configuration>
"""


def _grid_city(d: Path, wall: bool, blockers: bool = False) -> Path:
    """A 3 x 3 grid of 100 m blocks (netgenerate), the ego on the bottom street from A0 to C0; with
    ``wall`` a barrier across that street at x = 150 m, with ``blockers`` two cars stopping there."""
    netgen = Path(sumo_binary(False)).with_name("netgenerate")
    subprocess.run([str(netgen), "--grid", "--grid.number", "3", "--grid.length", "100", "--default.lanenumber", "1",
                    "--default-junction-type", "priority", "--no-turnarounds", "true", "-o", str(d / "grid.net.xml")],
                   check=True, capture_output=True)
    (d / "grid.rou.xml").write_text(ROUTES.replace("</routes>", BLOCKERS) if blockers else ROUTES)
    poly = '    <poly id="wall" type="barrier" color="red" fill="1" shape="148,-8 152,-8 152,8 148,8"/>\n' if wall else ""
    (d / "grid.add.xml").write_text(f"<additional>\n{poly}</additional>\n")
    (d / "grid.sumocfg").write_text(CONFIG)
    return d / "grid.sumocfg"


def test_the_corridor_leaves_out_the_parallel_street_and_the_wider_one_holds_it(tmp_path):
    _grid_city(tmp_path, wall=False)
    net = read_net(tmp_path / "grid.net.xml")
    narrow = drivable_area(tmp_path / "grid.net.xml", net, route_edges=["A0B0", "B0C0"], margin_m=30.0)
    wide = drivable_area(tmp_path / "grid.net.xml", net, route_edges=["A0B0", "B0C0"], margin_m=120.0,
                         every_edge=True)
    middle = np.array([[150.0, 100.0 - 1.6]])          # on the parallel street, half way
    assert not narrow.contains(middle)[0] and wide.contains(middle)[0]
    # the neighbours alone, however wide the margin, do not reach it either
    assert not drivable_area(tmp_path / "grid.net.xml", net, route_edges=["A0B0", "B0C0"],
                             margin_m=120.0).contains(middle)[0]


@pytest.mark.sumo
def test_a_wall_across_the_route_is_driven_round_along_the_parallel_street(tmp_path, caplog):
    s, ys = _run(tmp_path, caplog, _grid_city(tmp_path, wall=True))
    assert s["end_reason"] == "goal" and not s["collision"], s
    assert any("no passage within the route's corridor (" in r.getMessage() for r in caplog.records)
    assert ys.max() > 90.0                               # it went round by the street 100 m up
    assert s["path_length_m"] > 350.0


def _run(tmp_path: Path, caplog, cfg_file: Path) -> tuple[dict, np.ndarray]:
    with caplog.at_level(logging.INFO, logger="sumo_acodwa.sim.agent"):
        res = run_scenario(RunOptions(cfg_file, tmp_path / "o", plot=False), Config())
    with open(tmp_path / "o" / "steps.csv", newline="") as fh:
        ys = np.array([float(r["y_m"]) for r in csv.DictReader(fh)])
    return res.summary, ys


@pytest.mark.sumo
def test_cars_stopping_across_the_route_during_the_run_grow_the_area(tmp_path, caplog):
    s, ys = _run(tmp_path, caplog, _grid_city(tmp_path, wall=False, blockers=True))
    assert s["end_reason"] == "goal" and not s["collision"], s
    grown = [r.getMessage() for r in caplog.records if "no passage within the route's corridor any more" in r.getMessage()]
    assert len(grown) == 1, grown                        # once, during the run (not at start-up)
    assert not any("no passage within the route's corridor (" in r.getMessage() for r in caplog.records)
    assert ys.max() > 90.0 and s["path_length_m"] > 350.0   # round by the street 100 m up
