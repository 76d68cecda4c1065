#!/usr/bin/env python3
"""The closed loop beside the Python peer (../shared/peers): scenarios 1-3, seeds 0-9, per-run
metrics from `leapo-sim run SCENARIO --seed N --json`, medians over seeds like the peer's README.
Usage, from the repository root:

    cargo build --release -p leapo-sim && python3 scripts/peer-table.py
    python3 scripts/peer-table.py --smoke    # seeds 0-1 of circle, default planner: seconds

The peer's figures are quoted from its README, so this needs no peer installed.
"""
import argparse
import json
import statistics
import subprocess

from cargo_target import sim_binary

BIN = str(sim_binary())  # honours CARGO_TARGET_DIR and $LEAPO_SIM_BIN
# The peer's README, "Figures measured on this machine" (sklearn GP + CasADi/IPOPT, seeds 0-9).
PEER = {
    "circle": dict(collision_runs=0, clearance="3.57 (2.32)", tracking=5.23, plan_ms=11.0),
    "sine": dict(collision_runs=1, clearance="2.56 (-0.01)", tracking=8.96, plan_ms=11.0),
    "two": dict(collision_runs=0, clearance="3.51 (2.32)", tracking=5.82, plan_ms=18.8),
}


def runs(scenario, planner, seeds):
    out = []
    for seed in range(seeds):
        text = subprocess.run([BIN, "run", scenario, "--seed", str(seed), "--planner", planner,
                               "--json", "--no-mcap", "--no-plot"],
                              capture_output=True, text=True)
        if text.returncode != 0:  # a build without the log/plot flags
            text = subprocess.run([BIN, "run", scenario, "--seed", str(seed), "--planner", planner,
                                   "--json"], check=True, capture_output=True, text=True)
        out.append(json.loads(text.stdout))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--smoke", action="store_true", help="seeds 0-1 of circle, default planner")
    args = ap.parse_args()
    seeds, scenarios, planners = 10, list(PEER), ["default", "reference"]
    if args.smoke:
        seeds, scenarios, planners = 2, ["circle"], ["default"]
    print(f"| scenario | who | runs with a collision / {seeds} | min clearance, median (worst) [m] | "
          "tracking error, median [m] | planner ms, median of run medians |")
    print("|---|---|---|---|---|---|")
    for scenario in scenarios:
        peer = PEER[scenario]
        print(f"| {scenario} | peer (its README) | {peer['collision_runs']} | {peer['clearance']} | "
              f"{peer['tracking']:.2f} | {peer['plan_ms']:.1f} |")
        for planner in planners:
            r = runs(scenario, planner, seeds)
            clearance = [m["min_clearance"] for m in r]
            print(f"| {scenario} | leapo, {planner} planner | "
                  f"{sum(m['collision_steps'] > 0 for m in r)} | "
                  f"{statistics.median(clearance):.2f} ({min(clearance):.2f}) | "
                  f"{statistics.median(m['tracking_error_mean'] for m in r):.2f} | "
                  f"{statistics.median(m['plan_ms']['median'] for m in r):.1f} |")


if __name__ == "__main__":
    main()
