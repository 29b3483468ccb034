"""Shared fixtures: small seeded worlds for the planning core."""

from __future__ import annotations

import numpy as np
import pytest

from sumo_acodwa.config import Config
from sumo_acodwa.drivable import DrivableArea
from sumo_acodwa.geometry import Disc, Polygon, Rect, ShapeSet


@pytest.fixture
def cfg() -> Config:
    return Config()


@pytest.fixture
def small_world():
    """A 40 x 12 m road with a parked car, a cone and a barrier."""
    area = DrivableArea.box(0.0, -6.0, 40.0, 6.0)
    static = ShapeSet.from_shapes([
        Rect(15.0, 2.5, 0.1, 4.5, 1.8, id="car"),
        Disc(22.0, -2.0, 0.3, id="cone"),
        Polygon(((28.0, 1.0), (29.0, 1.0), (29.0, 5.0), (28.0, 5.0)), id="barrier"),
    ])
    return area, static


def rng(seed: int = 0) -> np.random.Generator:
    return np.random.default_rng(seed)


def pytest_configure(config) -> None:
    """On a cold numba cache (a fresh checkout), compile the kernels once, on every core, before the
    tests start (:mod:`sumo_acodwa.warmup`), instead of in each test worker as its tests call them."""
    if hasattr(config, "workerinput"):      # a pytest-xdist worker: the controller did it
        return
    from sumo_acodwa.warmup import ensure_compiled
    ensure_compiled()


@pytest.fixture(autouse=True)
def _no_move_left_pending(monkeypatch):
    """A test that closes libsumo with a ``moveToXY`` still pending fails: libsumo applies the move at
    the first step of the next simulation in this process, to the vehicle of that id there, which
    then vanishes (sim/scene.py, ``moves_pending``), so a later test in the same worker would fail for
    this one's sake. Step once before closing."""
    try:
        import libsumo
    except ImportError:
        yield
        return
    from sumo_acodwa.sim.scene import forget_commands, moves_pending
    left: list[float] = []
    close = libsumo.close

    def checked_close(*args, **kwargs):
        if moves_pending(libsumo):
            left.append(float(libsumo.simulation.getTime()))
        try:
            return close(*args, **kwargs)
        finally:
            # the scenes' last commands are this simulation's: a test closing libsumo itself left them, and a
            # later test's simulation in this worker found one at its own t = 0.1 s and was failed here
            forget_commands(libsumo)

    monkeypatch.setattr(libsumo, "close", checked_close)
    yield
    assert not left, f"libsumo closed at t={left} with a moveToXY pending: step once before closing"


@pytest.fixture
def queue_scenes():
    """tests/data/fleet/queue.sumocfg in SUMO at 3 s, with a scene for auto.0 and one for auto.1 (context
    radius 60 m) on the two-way street's drivable area: ``(backend, scene of auto.0, scene of auto.1)``."""
    from pathlib import Path

    from sumo_acodwa.sim import backend as be
    from sumo_acodwa.sim.scene import Scene, drivable_area

    data = Path(__file__).resolve().parent / "data"
    b = be.start(["-c", str(data / "fleet" / "queue.sumocfg"), *be.SUMO_DEFAULTS])
    try:
        for _ in range(30):
            b.conn.simulationStep()
        area = drivable_area(str(data / "lanes" / "twoway.net.xml"))
        yield b, Scene(b, "auto.0", area, 60.0), Scene(b, "auto.1", area, 60.0)
    finally:
        b.close()
