#!/usr/bin/env python3
"""docs/results/look-ahead.md: the plan's coarse steps beyond H (issue 23 part 2), measured on
generated families only: CrowdNav's circle crossing for the pedestrian robot (`crowd --input
circle_crossing`, planned at 0.1 s, `lds` and `oracle`) and the manoeuvre family, family seed
1, for the car (`batch --family manoeuvre`, `lds`). Each row is a settings file over the defaults
(`--settings`); the budget is lifted in both commands, so outcomes are seeded and do not depend
on the machine. Usage, from the repository root:

    python3 scripts/look-ahead-table.py [--episodes N] [--count N] [--smoke]

`--smoke` runs 2 episodes and 2 family scenarios, two rows each (for tests).
"""
import argparse
import json
import subprocess
import tempfile
from pathlib import Path

from cargo_target import sim_binary

CROWD = [("none (0.8 s)", "coarse_steps = 0\n"),
         ("11 x 0.2 s (3.0 s), held: the preset", ""),
         ("11 x 0.2 s (3.0 s), predicted", "", "predicted"),
         ("6 x 0.4 s (3.2 s), held", "coarse_steps = 6\ncoarse_stride = 4\n"),
         ("16 x 0.2 s (4.0 s), held", "coarse_steps = 16\n")]
CAR = [("none (0.8 s)", ""),
       ("6 x 0.2 s (2.0 s), held", "coarse_steps = 6\ncoarse_stride = 2\n"),
       ("6 x 0.2 s (2.0 s), predicted", "coarse_steps = 6\ncoarse_stride = 2\n", "predicted"),
       ("3 x 0.4 s (2.0 s), held", "coarse_steps = 3\ncoarse_stride = 4\n")]


def settings_file(directory, row):
    """A settings TOML for a row: its planner fields and its coarse boxes."""
    path = Path(directory) / f"{abs(hash(row))}.toml"
    boxes = row[2] if len(row) > 2 else "held"
    path.write_text(f'coarse_boxes = "{boxes}"\n[planner]\n{row[1]}')
    return path


def run(args):
    out = subprocess.run([str(sim_binary()), *args], check=True, capture_output=True, text=True)
    return [json.loads(line) for line in out.stdout.splitlines() if line.strip()]


def crowd_table(directory, rows, episodes):
    print("| pedestrian look-ahead | predictor | success | collision | timeout | time to goal [s] "
          "| moving, avoidable | plan ms p50 | plan ms p99 |\n|---|---|---|---|---|---|---|---|---|")
    for row in rows:
        for r in run(["crowd", "--input", "circle_crossing", "--episodes", str(episodes),
                      "--predictor", "lds,oracle", "--json",
                      "--settings", str(settings_file(directory, row))]):
            p = r["plan_ms"]
            print(f"| {row[0]} | {r['predictor']} | {r['success_rate']:.2f} | "
                  f"{r['collision_rate']:.2f} | {r['timeout_rate']:.2f} | "
                  f"{r['time_to_goal_mean']:.2f} | {r['robot_moving_avoidable']} | "
                  f"{p['median']:.1f} | {p['p99']:.0f} |", flush=True)


def car_table(directory, rows, count, seeds):
    print("\n| car look-ahead | runs | collision runs | tracking mean [m] | max_deviation mean [m] "
          "| min clearance [m] | plan ms p50 (median scenario) |\n|---|---|---|---|---|---|---|")
    for row in rows:
        (r,) = run(["batch", "--family", "manoeuvre", "--count", str(count), "--family-seed", "1",
                    "--seeds", str(seeds), "--json",
                    "--settings", str(settings_file(directory, row))])
        sc = list(r["scenarios"].values())
        runs = sum(s["runs"] for s in sc)
        mean = lambda key: sum(s[key] * s["runs"] for s in sc) / runs
        p50 = sorted(s["plan_ms"]["median"] for s in sc)[len(sc) // 2]
        print(f"| {row[0]} | {runs} | {sum(s['collision_runs'] for s in sc)} | "
              f"{mean('tracking_error_mean'):.2f} | {mean('max_deviation_mean'):.2f} | "
              f"{min(s['min_clearance'] for s in sc):.2f} | {p50:.1f} |", flush=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--smoke", action="store_true", help="2 episodes, 2 scenarios, 2 rows")
    parser.add_argument("--episodes", type=int, default=100)
    parser.add_argument("--count", type=int, default=250)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as directory:
        if args.smoke:
            crowd_table(directory, CROWD[:2], 2)
            car_table(directory, CAR[:2], 2, 1)
        else:
            crowd_table(directory, CROWD, args.episodes)
            car_table(directory, CAR, args.count, 2)


if __name__ == "__main__":
    main()
