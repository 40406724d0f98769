#!/usr/bin/env python3
"""Reads the SUMO outputs of one `overtake simulate` run folder with sumo-tools' own XML
reader (sumolib, from $SUMO_HOME/tools or /usr/share/sumo/tools), as a SUMO user's script
would, and prints what it found as JSON:

  {"fcd": {"steps": N, "vehicles": [ids]}, "tripinfo": [ids], "collisions": N,
   "statistic": {"loaded": N, "inserted": N}}

usage: read_sumo_outputs.py RUN_DIR
"""
import json
import os
import sys

sys.path.insert(0, os.path.join(os.environ.get("SUMO_HOME", "/usr/share/sumo"), "tools"))
import sumolib  # noqa: E402


def main(run):
    steps = 0
    vehicles = set()
    last = None
    for step, vehicle in sumolib.xml.parse_fast_nested(os.path.join(run, "sumo-fcd.xml"), "timestep", ["time"],
                                                        "vehicle", ["id"]):
        if step.time != last:
            steps += 1
            last = step.time
        vehicles.add(vehicle.id)
    trips = [t.id for t in sumolib.xml.parse_fast(os.path.join(run, "sumo-tripinfo.xml"), "tripinfo", ["id"])]
    collisions = sum(1 for _ in sumolib.xml.parse_fast(os.path.join(run, "sumo-collisions.xml"), "collision",
                                                       ["collider"]))
    stats = next(sumolib.xml.parse(os.path.join(run, "sumo-statistics.xml"), "vehicles"))
    print(json.dumps({"fcd": {"steps": steps, "vehicles": sorted(vehicles)}, "tripinfo": sorted(trips),
                      "collisions": collisions,
                      "statistic": {"loaded": int(stats.loaded), "inserted": int(stats.inserted)}}))


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
