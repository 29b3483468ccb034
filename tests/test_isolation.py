"""The planning core must import with SUMO absent."""

import subprocess
import sys

CODE = r"""
import sys, importlib.abc
class Block(importlib.abc.MetaPathFinder):
    def find_spec(self, name, path, target=None):
        if name.split('.')[0] in ('libsumo', 'traci', 'sumolib', 'sumo'):
            raise ImportError('blocked ' + name)
        return None
sys.meta_path.insert(0, Block())
import sumo_acodwa.planning.controller, sumo_acodwa.planning.aco, sumo_acodwa.planning.weights
import sumo_acodwa.geometry, sumo_acodwa.config, sumo_acodwa.kinematic, sumo_acodwa.planning.episode
bad = [m for m in sys.modules if m.split('.')[0] in ('libsumo', 'traci', 'sumolib', 'sumo')]
assert not bad, bad
try:
    import libsumo
except ImportError:
    print('blocked-ok')
"""


def test_planning_imports_without_sumo():
    out = subprocess.run([sys.executable, "-c", CODE], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert "blocked-ok" in out.stdout
