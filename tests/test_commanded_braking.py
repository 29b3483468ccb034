"""An automated vehicle another scene brakes is predicted braking, against real SUMO (sim/scene.py
``COMMANDED_BRAKE_MPS2``). At 100 egos on the Berlin cut (benchmarks/fleet.py) auto_17 braked at its
limit in a junction (no window admitted a trajectory past auto_54's path); auto_54, predicting it at its
speed along its lane, planned to pass behind it and ran into its side."""

from __future__ import annotations

import numpy as np
import pytest

from sumo_acodwa.sim.scene import PATH_AHEAD_S


@pytest.mark.sumo
@pytest.mark.parametrize("second_speed, braking", [(7.55, True), (8.0, False), (7.95, False)])
def test_a_vehicle_another_scene_brakes_is_predicted_to_stop(queue_scenes, second_speed, braking):
    """queue.sumocfg at 3 s: auto.1's scene drives it east 30 m behind auto.0 at 8 m/s, then commands
    ``second_speed``. auto.0's scene predicts auto.1 along its lane: braking at 4.5 m/s^2 (harder than
    the 1 m/s^2 threshold) it stands after v^2 / 9 m and stays there; held at its speed (8.0) or
    slowing at 0.5 m/s^2 (7.95) it goes on at SUMO's speed, v t."""
    b, sa, sb = queue_scenes
    c = b.conn
    ax, ay, _ = sa.ego_pose()
    x = ax - 30.0
    for v in (8.0, 8.0, second_speed):
        x += 0.1 * v
        sb.place(x, ay, 0.0, v)
        c.simulationStep()
    mv = sa.moving()
    k = mv.ids.index("auto.1")
    v_sumo = c.vehicle.getSpeed("auto.1")
    assert v_sumo == pytest.approx(second_speed, abs=0.05)
    t = np.array([1.0, 3.0, PATH_AHEAD_S])
    d = mv.motion(t)[k, :, 0]          # eastwards along the straight lane
    if braking:
        stop = v_sumo ** 2 / (2 * 4.5)
        assert d[0] == pytest.approx(v_sumo - 2.25, abs=0.05)
        assert d[1] == pytest.approx(stop, abs=0.05) and d[2] == pytest.approx(stop, abs=0.05)
    else:
        assert d == pytest.approx(v_sumo * t, abs=0.05)
