"""Write the two-way street scenarios (scenarios/street_*) with the street generator.

Run from the repository root: ``python scenarios/street_build.py``. Deterministic: the same files
come out each time (``sumo_acodwa.scenario.street``; the same as
``python -m sumo_acodwa generate --network street ...`` with the options below, under a fixed name).

The shipped files are the generator's streets before it gave the ego its own speed factor and the
oncoming flow its approach edge (``back_in``): the shipped scenarios' results in docs/results.md are
theirs. Written anew they differ (street_one_lane_parked's ego then waits for the flow it sees coming
down the approach: 1486 steps to its goal instead of 318, 0 contacts; street_one_lane_quiet 334
instead of 265, street_two_lane_curved 771 instead of 617; code ``aac6cf6``), so they are kept as they
are until their results are measured anew.
"""

from __future__ import annotations

from pathlib import Path

from sumo_acodwa.scenario.street import generate_street

ROOT = Path(__file__).resolve().parents[1]

#: name -> generate_street keyword arguments
STREETS = {
    # one lane each way, one row of parked cars in the ego's lane, 300 veh/h oncoming: the pass needs a gap
    "street_one_lane_parked": dict(seed=1, lanes=1, oncoming_vph=300.0, mix=("parked",), bottlenecks=1),
    # one lane each way without traffic: parked cars, a van and cones; every pass needs the oncoming lane
    # for its own length only
    "street_one_lane_quiet": dict(seed=3, lanes=1, oncoming_vph=0.0, mix=("parked", "van", "cones"), bottlenecks=3),
    # two lanes each way on an arc, 700 veh/h oncoming, 200 veh/h behind the ego: the double-parked vans
    # block both own lanes, the parked row only the kerb lane
    "street_two_lane_curved": dict(seed=2, lanes=2, curved=True, oncoming_vph=700.0, following_vph=200.0),
}


def main() -> None:
    for name, kw in STREETS.items():
        seed = int(kw.pop("seed"))
        print(generate_street(seed, ROOT / "scenarios" / name, name=name, **kw))


if __name__ == "__main__":
    main()
