"""Compiling the kernels ahead of a run: the record of their signatures, the shares, and a run on
a cold numba cache that then compiles nothing itself (real SUMO)."""

from __future__ import annotations

import inspect
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

from sumo_acodwa import warmup as kernels
from sumo_acodwa.kernel_signatures import SIGNATURES

ROOT = Path(__file__).resolve().parents[1]
CORRIDOR = ROOT / "scenarios" / "corridor_dense" / "corridor_dense.sumocfg"


def test_every_module_with_kernels_is_listed_and_the_record_fits_the_kernels():
    package = ROOT / "sumo_acodwa"
    defining = sorted("sumo_acodwa." + ".".join(p.relative_to(package).with_suffix("").parts)
                      for p in package.rglob("*.py")
                      if re.search(r"^@(kernel|njit)\b", p.read_text(), re.M) and p.name != "jit.py")
    assert defining == sorted(kernels.MODULES)
    ds = kernels.dispatchers()
    assert len(ds) >= 80
    assert set(SIGNATURES) <= set(ds)
    # all but kernels called only from other kernels have a signature; one numba inlines into its callers
    # (jit.inline_kernel) and that no code outside a kernel calls is compiled only there and needs none
    inlined = {q for q, d in ds.items() if d.targetoptions.get("inline") == "always"}
    assert len([q for q in ds if not SIGNATURES.get(q) and q not in inlined]) <= 3
    names = kernels._type_names()
    for qual, sigs in SIGNATURES.items():
        n_args = len(inspect.signature(ds[qual].py_func).parameters)
        for s in sigs:
            assert len(kernels.parse(s, names)) == n_args, (qual, s)


def test_shares_keep_each_module_whole_in_order_and_balance_the_compile_time():
    todo = {"m.a": ["1", "2"], "m.b": ["1"], "n.c": ["1"], "o.d": ["1"], "o.e": ["1"], "p.f": ["1"]}
    cost = {"m.a": 5.0, "m.b": 1.0, "n.c": 4.0, "o.d": 1.5, "o.e": 1.5}      # p.f: the default 0.5 s
    parts = kernels.shares(todo, 2, cost)
    # m (6 s) to the first, n (4 s) and o (3 s) to the second, p (0.5 s) to the first again
    assert parts == [{"m.a": ["1", "2"], "m.b": ["1"], "p.f": ["1"]}, {"n.c": ["1"], "o.d": ["1"], "o.e": ["1"]}]
    assert kernels.shares(todo, 9, cost) == [{"m.a": ["1", "2"], "m.b": ["1"]}, {"n.c": ["1"]},
                                             {"o.d": ["1"], "o.e": ["1"]}, {"p.f": ["1"]}]
    assert kernels.shares(todo, 1, cost) == [todo]
    assert kernels.shares({}, 2) == []


def test_a_signature_the_code_no_longer_takes_is_skipped_and_named():
    qual = "sumo_acodwa.geometry._seg_distance"          # six floats
    errors: list[str] = []
    took = kernels.compile_kernels({qual: ["(Array(bool, 2, 'C', False, aligned=True),) * 6"]}, errors)
    assert list(took) == [qual] and len(errors) == 1
    assert errors[0].startswith(f"{qual}: TypingError")
    with pytest.raises(Exception, match="(?i)typing"):
        kernels.compile_kernels({qual: ["(Array(bool, 2, 'C', False, aligned=True),) * 6"]})


def test_a_process_checks_the_cache_once(monkeypatch):
    kernels.ensure_compiled()

    def no_second_look() -> dict:
        raise AssertionError("the cache was looked at again")

    monkeypatch.setattr(kernels, "missing", no_second_look)
    assert kernels.ensure_compiled() == 0.0


@pytest.mark.sumo
@pytest.mark.slow
def test_a_run_on_a_cold_cache_compiles_ahead_and_then_nothing_itself(tmp_path):
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path / "cache"), NUMBA_DEBUG_CACHE="1")
    cmd = [sys.executable, "-m", "sumo_acodwa", "run", str(CORRIDOR), "--no-plot", "--force", "--out"]
    first = subprocess.run(cmd + [str(tmp_path / "first")], capture_output=True, text=True, env=env, timeout=600)
    assert first.returncode == 0, first.stderr
    assert "goal after 369 steps" in first.stdout
    note = re.search(r"note: compiling (\d+) of the planner's kernels .* on (\d+) process", first.stderr)
    assert note and int(note[1]) >= 70, first.stderr
    assert re.search(r"note: compiled in \d+ s\n", first.stderr), first.stderr
    # the run itself loaded every kernel it called from the cache: numba saved nothing in it
    assert "[cache] data loaded from" in first.stdout
    assert "[cache] data saved to" not in first.stdout
    again = subprocess.run(cmd + [str(tmp_path / "again")], capture_output=True, text=True, env=env, timeout=600)
    assert again.returncode == 0 and "note:" not in again.stderr, again.stderr
    assert "goal after 369 steps" in again.stdout and "[cache] data saved to" not in again.stdout


def test_a_study_passes_the_compile_notes_on_and_says_nothing_on_a_warm_cache(tmp_path, monkeypatch):
    from io import StringIO

    from sumo_acodwa.study import runner
    kernels.ensure_compiled()                   # the cache this test process uses: warm
    quiet = StringIO()
    runner._compile_kernels(quiet)
    assert quiet.getvalue() == ""
    fake = tmp_path / "python"                  # a stand-in interpreter that compiles nothing and says so
    fake.write_text("#!/bin/sh\necho \"note: compiling 3 of the planner's kernels ($*)\"\necho 'note: compiled in 9 s'\n")
    fake.chmod(0o755)
    monkeypatch.setattr(sys, "executable", str(fake))
    notes = StringIO()
    runner._compile_kernels(notes)
    assert notes.getvalue() == ("note: compiling 3 of the planner's kernels (-m sumo_acodwa.warmup --quiet)\n"
                                "note: compiled in 9 s\n")


def test_the_compile_says_how_far_it_is(tmp_path, monkeypatch):
    """A cold cache takes 35-80 s: between its first and last line the compile says how many kernels
    are done, each quarter of them."""
    fake = tmp_path / "python"       # a stand-in compiling process: names each kernel of its --only share
    fake.write_text("#!/bin/sh\necho '[cache] numba says something'\n"
                    "echo \"$4\" | tr , '\\n' | sed 's/^/compiled: /'\n")
    fake.chmod(0o755)
    monkeypatch.setattr(sys, "executable", str(fake))
    todo = {f"mod{i % 2}.k{i}": ["sig"] for i in range(8)}
    lines: list[str] = []
    kernels._compile(todo, 2, lines.append)
    assert lines[0].startswith("note: compiling 8 of the planner's kernels") and "on 2 processes" in lines[0]
    assert [re.sub(r" \(\d+ s\)$", "", x) for x in lines[1:-1]] == [
        "note: compiled 2 of 8 kernels", "note: compiled 4 of 8 kernels", "note: compiled 6 of 8 kernels"]
    assert re.fullmatch(r"note: compiled in \d+ s", lines[-1])


def test_a_compiling_process_names_each_kernel_it_compiled(tmp_path):
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path / "cache"))
    r = subprocess.run([sys.executable, "-m", "sumo_acodwa.warmup", "--only", "sumo_acodwa.planning.raster.tile_cell"],
                       capture_output=True, text=True, env=env, timeout=300)
    assert r.returncode == 0, r.stderr
    assert [x for x in r.stdout.splitlines() if x.startswith(kernels.DONE_MARK)] == [
        "compiled: sumo_acodwa.planning.raster.tile_cell"]
