"""Dense fields the old planner failed and the current one passes (issue 11, "What must be shown").

Every field is generated here from its seed by the current generator with
``allow_blocked=True`` (the same files the baseline was run on), is "comfortable" for the
Hybrid A* oracle on the field as SUMO loads it (a kinematic path of the 4.5 x 1.8 m ego,
turning radius 4.94 m, no reversing, 0.4 m on every side; asserted, so a changed generator
cannot silently swap the field), and is run with the default configuration (ACO-DWA, ACO
route with its Hybrid A* refinement, SUMO seed 42). Each must reach the goal without
contact by the project's exact geometry.

The baseline, commit cbf619d (grid route on the inflated raster, no refinement, no
creeping DWA), run on the same files with the same seed
(``PYTHONPATH=<cbf619d worktree> python -m sumo_acodwa run FIELD --planner aco-dwa``):

- corridor very_dense seed 4: refused, exit 2, "no passage from start (10.00, -7.00) to goal
  (230.00, -7.00): the goal is not reachable on the inflated raster"; now: goal, 317 steps,
  220 m driven (Hybrid A* 227 m), min clearance 0.48 m.
- corridor very_dense seed 30: refused, exit 2, the same message; now: goal, 439 steps,
  222 m (Hybrid A* 232 m), min clearance 0.26 m.
- corridor very_dense seed 34: refused, exit 2, the same message; now: goal, 341 steps,
  221 m (Hybrid A* 226 m), min clearance 0.22 m.
- corridor very_dense seed 53: refused, exit 2, the same message; now: goal, 356 steps,
  224 m (Hybrid A* 228 m), min clearance 0.44 m.

- corridor sparse seed 2010 with the gate of ``benchmarks/passable.py`` (field 10 of that
  benchmark: a wall across the whole road at x = 105.9 m leaving one 2.4 m gap, 0.3 m either
  side of the car; the oracle classifies it "tight"): refused, exit 2, the same message; now:
  goal, creeping through the gap.

Not here: corridor very_dense seed 1 (baseline stuck at (85.4, -1.7) after 79 m) is stuck
with the current code too, its front corner crept onto cone_44 at (132.7, -10.1). Of the
corridor very dense seeds 30-54 only 30, 34 and 53 were refused by the baseline; no plaza field
at dense or very dense (seeds 1-4 and 30-33) failed with it. One field's test takes about
52 s of CPU (seed 34: user time 52 s); aco.iterations is not the cost (the per-step local
planner is), so the default configuration is kept. The whole file: 4 passed in 194 s
(182 s of CPU, one core, the machine otherwise lightly loaded).
"""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

from sumo_acodwa.config import Config
from sumo_acodwa.scenario.generate import generate_scenario
from sumo_acodwa.sim.cosim import RunOptions, run_scenario

pytestmark = pytest.mark.sumo

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))
from passable import add_gate, classify_scenario  # noqa: E402

REFUSED = "refused, exit 2: no passage ... the goal is not reachable on the inflated raster"
# (network, density, seed, gate margin [m] or None, the oracle's kind): what the baseline cbf619d did
FIELDS = {
    ("corridor", "very_dense", 4, None, "comfortable"): REFUSED,
    ("corridor", "very_dense", 30, None, "comfortable"): REFUSED,
    ("corridor", "very_dense", 34, None, "comfortable"): REFUSED,
    ("corridor", "very_dense", 53, None, "comfortable"): REFUSED,
    ("corridor", "sparse", 2010, 0.3, "tight"): REFUSED,
}


@pytest.mark.parametrize("network,density,seed,gate,kind", list(FIELDS),
                         ids=[f"{n}-{d}-s{s}" + (f"-gate{g}" if g else "") for n, d, s, g, _ in FIELDS])
def test_old_failure_is_reached_without_contact(network, density, seed, gate, kind, tmp_path):
    cfg_path = generate_scenario(network, density, seed, tmp_path / "field", allow_blocked=True)
    if gate is not None:
        add_gate(next(cfg_path.parent.glob("*.add.xml")), seed, gate)
    verdict = classify_scenario(cfg_path)
    assert verdict["kind"] == kind, verdict
    res = run_scenario(RunOptions(cfg_path, tmp_path / "run", plot=False), Config())
    s = res.summary
    assert s["end_reason"] == "goal", s
    assert res.exit_code == 0
    assert not s["collision"]
    # a tight field is taken by creeping down to the hard minimum (0.2 m), never below it by more than
    # the raster's half cell
    assert s["min_clearance_m"] > (Config().map.min_clearance_m - 0.05 if kind == "tight" else 0.0)
