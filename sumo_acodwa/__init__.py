"""sumo_acodwa: ACO global route and ACO-adapted DWA, co-simulated with Eclipse SUMO.

The planning core (:mod:`sumo_acodwa.planning`, :mod:`sumo_acodwa.geometry`,
:mod:`sumo_acodwa.config`) is pure numpy and never imports SUMO; only
:mod:`sumo_acodwa.sim` talks to SUMO.
"""

__version__ = "0.1.0"
