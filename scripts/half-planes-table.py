#!/usr/bin/env python3
"""docs/results/crowd-pairs.md, "Choosing M": the half-plane rows a subproblem holds per step
(`planner.half_planes_per_step`), measured on a generated crowd only: the built-in circle
crossing with 20 people on a 5 m circle, invisible robot, `lds`, seeds 1 and 2, for the
0.3 m disc robot and for the pedestrian preset's rectangle. Each row is a settings file over
the defaults (`--settings`); the budget is lifted, so outcomes are seeded and do not depend on
the machine; plan times do. Usage, from the repository root:

    python3 scripts/half-planes-table.py [--episodes N] [--smoke]

`--smoke` runs 2 episodes of one seed, two values of M (for tests).
"""
import argparse
import json
import subprocess
import tempfile
from pathlib import Path

from cargo_target import sim_binary
from dense_crowd import write_layouts

EVERY = 1000  # more rows than any step has pairs: every half-plane pair has one


def crowd(layout, settings, episodes, seed):
    out = subprocess.run([str(sim_binary()), "crowd", "--input", str(layout), "--episodes",
                          str(episodes), "--seed", str(seed), "--predictor", "lds", "--json",
                          "--settings", str(settings)], check=True, capture_output=True, text=True)
    return json.loads(out.stdout.splitlines()[0])


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=30)
    parser.add_argument("--smoke", action="store_true", help="2 episodes, seed 1, two M")
    args = parser.parse_args()
    seeds, ms = ([1], [EVERY, 3]) if args.smoke else ([1, 2], [EVERY, 12, 6, 3])
    episodes = 2 if args.smoke else args.episodes
    print("| robot | seed | M | success | collision episodes | moving, avoidable | timeout "
          "| plan ms p50 | plan ms p99 |\n|---|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as directory:
        for name, layout in write_layouts(directory):
            for seed in seeds:
                for m in ms:
                    settings = Path(directory) / f"m{m}.toml"
                    settings.write_text(f"[planner]\nhalf_planes_per_step = {m}\n")
                    r = crowd(layout, settings, episodes, seed)
                    p = r["plan_ms"]
                    label = "every pair" if m == EVERY else str(m)
                    print(f"| {name} | {seed} | {label} | {r['success_rate']:.2f} | "
                          f"{r['collision_episodes']} | {r['robot_moving_avoidable']} | "
                          f"{r['timeout_rate']:.2f} | {p['median']:.1f} | {p['p99']:.1f} |",
                          flush=True)


if __name__ == "__main__":
    main()
