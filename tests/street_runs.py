"""A run of a two-way street field for the tests: SUMO's FCD (accelerations included) beside steps.csv."""

from __future__ import annotations

import csv
from pathlib import Path

from sumo_acodwa.config import Config


def drive_street(cfg: Path, out: Path, seed: int = 42, end_s: float | None = None,
                 config: Config | None = None):
    """``run_scenario`` on ``cfg`` into ``out`` (no plot) with ``out/fcd.xml.gz``, to SUMO's ``--end``
    ``end_s`` if given: the run's result and steps.csv's rows."""
    from sumo_acodwa.sim.cosim import RunOptions, run_scenario
    end = ["--end", f"{end_s:g}"] if end_s is not None else []
    res = run_scenario(RunOptions(cfg, out, plot=False, seed=seed,
                                  sumo_args=[*end, "--fcd-output", str(out / "fcd.xml.gz"),
                                             "--fcd-output.acceleration", "true"]),
                       config if config is not None else Config())
    with open(out / "steps.csv", newline="") as fh:
        return res, list(csv.DictReader(fh))
