"""The package's import graph: no cycles, and no import that runs up a floor.

The graph is read from the source with ``ast``, not by importing: every ``import`` and
``from ... import`` anywhere in a module counts -- at module level, inside functions and
methods (imports deferred to the call), and under ``if TYPE_CHECKING:`` -- since each is a
dependency of the module on the one it names, whenever it runs. ``from P import a`` names the
module ``P.a`` when that is a module of the package, else ``P``; a package's ``__init__`` run
on the way to a submodule is not counted. What is not seen: modules named by strings
(``importlib.import_module``: the registry's ``module:class`` targets, the warm-up's list of
kernel modules).

Floors (:data:`FLOORS`, the longest prefix of a module's name decides): a module imports only
modules of its own floor or below. Bottom to top: the errors, the compiled-kernel helpers and
the planner names; shapes, the moving obstacles' predicted paths, the drivable area and the configuration; the planning core; the
records and route files; the SUMO side (and the kinematic loop that stands in for it);
scenario generation; studies; the command line and the package's public face.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parent.parent / "sumo_acodwa"

#: floor of each module, by the longest prefix of its dotted name (below the package name)
FLOORS: dict[str, int] = {
    "errors": 0, "jit": 0, "kernel_signatures": 0, "registry": 0,
    "geometry": 1, "prediction": 1, "drivable": 1, "config": 1, "paramdoc": 1,
    "planning": 2,
    "metrics": 3, "scenario.files": 3,
    "sim": 4, "kinematic": 4, "warmup": 4,
    "scenario": 5,
    "study": 6,
    "cli": 7, "__main__": 7, "": 7,          # "": the package's __init__ (EgoAgent, Config, the errors)
}
#: SUMO's Python packages: only the SUMO side and the scenario writer (sumolib reads and writes networks) import them
SUMO = {"libsumo", "traci", "sumolib"}
SUMO_ALLOWED = ("sim", "scenario.generate", "scenario.street")
#: cycles the graph may hold, each with why (none: the test fails on any cycle, and on one listed here
#: that is gone)
KNOWN_CYCLES: dict[frozenset[str], str] = {}


def modules(root: Path) -> dict[str, Path]:
    """Every module of the package under ``root``, by its dotted name below the package ("" for its __init__)."""
    out = {}
    for p in sorted(root.rglob("*.py")):
        parts = list(p.relative_to(root).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        out[".".join(parts)] = p
    return out


def imports(root: Path) -> tuple[dict[str, set[str]], dict[str, set[str]]]:
    """``(package, external)``: for each module, the package's modules it imports, and the top-level
    names of the other packages it imports (every import statement anywhere in the file)."""
    mods = modules(root)
    top = root.name
    graph: dict[str, set[str]] = {}
    external: dict[str, set[str]] = {}
    for name, path in mods.items():
        here = name.split(".") if name else []
        is_pkg = path.name == "__init__.py"
        named: set[str] = set()
        ext: set[str] = set()
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            if isinstance(node, ast.Import):
                targets = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom):
                if node.level:
                    base = here if is_pkg else here[:-1]
                    base = base[:len(base) - (node.level - 1)]
                    mod = ".".join([top, *base] + ([node.module] if node.module else []))
                else:
                    mod = node.module or ""
                subs = [f"{mod}.{a.name}" for a in node.names]
                in_pkg = [s for s in subs if s.startswith(top + ".") and s[len(top) + 1:] in mods]
                targets = in_pkg if len(in_pkg) == len(subs) else [mod] + in_pkg
            else:
                continue
            for t in targets:
                if t != top and not t.startswith(top + "."):
                    ext.add(t.split(".")[0])
                    continue
                rel = t[len(top) + 1:] if t != top else ""
                while rel not in mods:             # a name inside a module: the module
                    rel = rel.rpartition(".")[0]
                if rel != name:
                    named.add(rel)
        graph[name] = named
        external[name] = ext
    return graph, external


def cycles(graph: dict[str, set[str]]) -> list[frozenset[str]]:
    """The strongly connected components of more than one module (Tarjan's algorithm, iterative)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    out: list[frozenset[str]] = []
    for root in sorted(graph):
        if root in index:
            continue
        work = [(root, iter(sorted(graph[root])))]
        index[root] = low[root] = len(index)
        stack.append(root)
        on_stack.add(root)
        while work:
            v, it = work[-1]
            w = next(it, None)
            if w is not None:
                if w not in index:
                    index[w] = low[w] = len(index)
                    stack.append(w)
                    on_stack.add(w)
                    work.append((w, iter(sorted(graph.get(w, ())))))
                elif w in on_stack:
                    low[v] = min(low[v], index[w])
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[v])
            if low[v] == index[v]:
                comp = set()
                while True:
                    w = stack.pop()
                    on_stack.discard(w)
                    comp.add(w)
                    if w == v:
                        break
                if len(comp) > 1:
                    out.append(frozenset(comp))
    return out


def floor_of(name: str, floors: dict[str, int] = FLOORS) -> int:
    """The floor of the longest prefix of ``name`` in ``floors``."""
    parts = name.split(".") if name else []
    for k in range(len(parts), -1, -1):
        key = ".".join(parts[:k])
        if key in floors:
            return floors[key]
    raise KeyError(name)


def upward(graph: dict[str, set[str]], floors: dict[str, int] = FLOORS) -> list[str]:
    """Every import of a module on a higher floor than the importer's, as ``a (floor) -> b (floor)``."""
    return [f"{a or '__init__'} ({floor_of(a, floors)}) -> {b or '__init__'} ({floor_of(b, floors)})"
            for a in sorted(graph) for b in sorted(graph[a]) if floor_of(b, floors) > floor_of(a, floors)]


GRAPH, EXTERNAL = imports(PACKAGE)


def test_the_package_has_no_import_cycle_but_the_known_ones():
    found = set(cycles(GRAPH))
    assert found - set(KNOWN_CYCLES) == set(), "import cycles"
    assert set(KNOWN_CYCLES) - found == set(), "a known cycle is gone: take it out of KNOWN_CYCLES"


def test_no_module_imports_one_on_a_higher_floor():
    assert upward(GRAPH) == []


def test_the_floors_hold_what_the_layout_says():
    """The rules the floors stand for, spelled out (they fail with the floor table if it drifts)."""
    for name, deps in GRAPH.items():
        if floor_of(name) <= 1:          # geometry, drivable, config, jit, registry ...
            assert not {d for d in deps if d.startswith(("planning", "sim", "study", "scenario"))}, name
        if name.startswith("planning"):
            assert not {d for d in deps if d.startswith(("sim", "study", "scenario", "metrics"))}, name
    assert GRAPH["jit"] <= {"errors"} and GRAPH["registry"] == set() and GRAPH["errors"] == set()
    assert "jit" in GRAPH["geometry"] and "jit" in GRAPH["planning.replan"]
    assert GRAPH["planning"] == set()    # the planning package's __init__ pulls in nothing


def test_only_the_sumo_side_imports_sumo():
    users = {name for name, ext in EXTERNAL.items() if ext & SUMO}
    assert users and {u for u in users if not u.startswith(SUMO_ALLOWED)} == set()
    assert not any(EXTERNAL[n] & SUMO for n in GRAPH if n.startswith("planning"))


def test_every_module_has_a_floor():
    for name in GRAPH:
        floor_of(name)


def _package(tmp_path: Path, files: dict[str, str]) -> Path:
    root = tmp_path / "pkg"
    for rel, text in {"__init__.py": "", **files}.items():
        (root / rel).parent.mkdir(parents=True, exist_ok=True)
        (root / rel).write_text(text)
    return root


def test_the_checker_sees_deferred_and_type_checking_imports_and_reports_cycles_and_floors(tmp_path):
    root = _package(tmp_path, {
        "low.py": "def f():\n    from pkg.high import g\n",
        "high.py": "from typing import TYPE_CHECKING\nif TYPE_CHECKING:\n    from pkg import low\nimport traci\n",
        "mid/__init__.py": "",
        "mid/a.py": "from . import b\nfrom .b import NAME\n",
        "mid/b.py": "from pkg.mid import a\nNAME = 1\n",
        "top.py": "from pkg import low, mid\nfrom pkg.mid.a import x\n",
    })
    graph, external = imports(root)
    assert graph == {"": set(), "low": {"high"}, "high": {"low"}, "mid": set(), "mid.a": {"mid.b"},
                     "mid.b": {"mid.a"}, "top": {"low", "mid", "mid.a"}}
    assert external["high"] == {"typing", "traci"}
    assert set(cycles(graph)) == {frozenset({"low", "high"}), frozenset({"mid.a", "mid.b"})}
    floors = {"": 9, "low": 0, "high": 1, "mid": 1, "top": 2}
    assert upward(graph, floors) == ["low (0) -> high (1)"]
    with pytest.raises(KeyError):
        floor_of("other", {"low": 0})
