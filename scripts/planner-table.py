#!/usr/bin/env python3
"""Prints the planner results table: built-in scenarios, one batch JSON per build, side by side.

Usage: planner-table.py NAME=BATCH.json [NAME=BATCH.json ...]
       planner-table.py --smoke [BASE_BINARY NEW_BINARY]   (runs both builds on 2 seeds first;
                                                          without them, this build twice)

Each BATCH.json is the output of
  leapo-sim batch --scenario circle,sine,two,crossing,head_on,converging,sudden_turn --seeds N --json
"""
import json
import subprocess
import sys

from cargo_target import sim_binary

SCENARIOS = "circle,sine,two,crossing,head_on,converging,sudden_turn"


def run(binary, seeds):
    out = subprocess.run(
        [binary, "batch", "--scenario", SCENARIOS, "--seeds", str(seeds), "--json"],
        check=True, capture_output=True, text=True,
    ).stdout
    return json.loads(out)


def table(builds):
    names = [n for n, _ in builds]
    # No planner times: two builds run side by side share the machine, so theirs differ.
    cols = ["collision runs", "tracking mean", "detour mean", "min clearance",
            "fallbacks", "recoveries"]
    print("| scenario | build | " + " | ".join(cols) + " |")
    print("|---|---|" + "---|" * len(cols))
    for sc in SCENARIOS.split(","):
        for name, data in builds:
            s = data["scenarios"][sc]
            vals = [s["collision_runs"], f'{s["tracking_error_mean"]:.3f}',
                    f'{s.get("detour_mean", float("nan")):.2f}', f'{s["min_clearance"]:.2f}',
                    s["fallbacks"], s["recoveries"]]
            print(f"| {sc} | {name} | " + " | ".join(str(v) for v in vals) + " |")
    print(f"\nseeds: {builds[0][1]['seeds']}; builds: {', '.join(names)}")


def main(argv):
    if argv and argv[0] == "--smoke":
        base, new = argv[1:3] if len(argv) >= 3 else [str(sim_binary())] * 2
        table([("base", run(base, 2)), ("new", run(new, 2))])
        return
    builds = []
    for arg in argv:
        name, path = arg.split("=", 1)
        with open(path) as f:
            builds.append((name, json.load(f)))
    table(builds)


if __name__ == "__main__":
    main(sys.argv[1:])
