#!/usr/bin/env python3
"""Runs `leapo-sim batch --json` over the closed-loop scenarios and prints the closed-loop table
of docs/results/closed-loop.md (markdown). Usage, from the repository root:

    cargo build --release -p leapo-sim && python3 scripts/closed-loop-table.py --seeds 100
    python3 scripts/closed-loop-table.py --smoke      # 2 seeds of circle and sine, seconds

Planner times are wall times of this machine; everything else is seeded and repeats exactly.
"""
import argparse
import json
import subprocess

from cargo_target import sim_binary

BIN = str(sim_binary())  # honours CARGO_TARGET_DIR and $LEAPO_SIM_BIN
SCENARIOS = "circle,sine,two,crossing,head_on,converging,sudden_turn"
HEADER = ("| scenario | runs | runs with a collision | min clearance [m] | tracking error, mean [m] "
          "| planner ms, median / p99 / max | SCP iterations, mean | infeasible / fallback plans "
          "| recovery periods |")


def batch(scenarios, seeds, calibration):
    args = [BIN, "batch", "--scenario", scenarios, "--seeds", str(seeds), "--json"]
    if calibration:
        args += ["--calibration", calibration]
    out = subprocess.run(args, check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def row(name, s):
    seeds = ", ".join(map(str, s["collision_seeds"]))
    collisions = f"{s['collision_runs']}" + (f" (seed {seeds})" if seeds else "")
    ms = s["plan_ms"]
    periods = sum(s["statuses"].values())
    return (f"| {name} | {s['runs']} | {collisions} | {s['min_clearance']:.2f} "
            f"| {s['tracking_error_mean']:.2f} "
            f"| {ms['median']:.2f} / {ms['p99']:.1f} / {ms['max']:.0f} "
            f"| {s['scp_iterations_mean']:.2f} "
            f"| {s['statuses'].get('infeasible', 0)} / {s['fallbacks']} of {periods} "
            f"| {s['recoveries']} |")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--seeds", type=int, default=100)
    ap.add_argument("--scenarios", default=SCENARIOS, help="comma-separated scenario names")
    ap.add_argument("--calibration", help="the boxes' calibration (default: the CLI's)")
    ap.add_argument("--smoke", action="store_true", help="2 seeds of circle and sine")
    args = ap.parse_args()
    if args.smoke:
        args.seeds, args.scenarios = 2, "circle,sine"
    report = batch(args.scenarios, args.seeds, args.calibration)
    print(f"predictor {report['predictor']}, planner {report['planner']}, H = {report['horizon']}, "
          f"calibration {report['calibration']}, seeds 0-{args.seeds - 1}:\n")
    print(HEADER)
    print("|---|---|---|---|---|---|---|---|---|")
    for name in args.scenarios.split(","):
        print(row(name, report["scenarios"][name]))


if __name__ == "__main__":
    main()
