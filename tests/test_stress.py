"""Safety under stress, the subset that runs in CI (benchmarks/stress.py runs the full 200)."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

pytestmark = pytest.mark.sumo

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))
from stress import field_spec, run_one  # noqa: E402


@pytest.mark.parametrize("k", [0, 1, 2, 3, 7])
def test_generated_fields_no_collision_and_every_run_ends(k, tmp_path):
    spec = field_spec(k)
    row = run_one(spec, tmp_path, "astar", 300.0)
    assert row["status"] == "ok", row
    assert row["end_reason"] in ("goal", "stuck", "end_time", "gap_wait")   # gap_wait: waited out traffic.gap_wait_max_s
    assert not row["collision"], row
    if spec["moving"] == 0:   # oncoming SUMO traffic does not see the ego: only contact is ruled out there
        assert row["min_clearance_m"] > 0.2
