#!/usr/bin/env python3
"""docs/results/crowd-pairs.md: the planner's cost and outcome among replayed ETH/UCY crowds, one
row per build and scene, from `leapo-sim crowd --json` (predictor `lds`, seed 0, the default
settings, so the planner's 50 ms budget is on). Usage, from the repository root:

    python3 scripts/crowd-pairs-table.py [--episodes N] [--scenes A,B] [NAME=BINARY ...]

Without NAME=BINARY it runs this build's release `leapo-sim` (scripts/cargo_target.py). The
builds run one after another, scene by scene, so that they share the machine's load. `--smoke`
runs 2 episodes of biwi_hotel (for tests). The scenes come from ../shared/data/ethucy.
"""
import argparse
import json
import subprocess
import time

from cargo_target import ROOT, sim_binary

ETHUCY = ROOT.parent / "shared" / "data" / "ethucy"
HEADER = ("| scene | build | episodes | success | collision episodes | moving, avoidable | "
          "plan ms p50 | plan ms p99 | plan ms max | most people tracked | wall [s] |\n"
          "|---|---|---|---|---|---|---|---|---|---|---|")


def crowd(binary, scene, episodes):
    """The `lds` report of one `crowd --json` run and its wall time [s]."""
    start = time.monotonic()
    out = subprocess.run([binary, "crowd", "--input", str(ETHUCY / scene), "--episodes",
                          str(episodes), "--predictor", "lds", "--json"],
                         check=True, capture_output=True, text=True)
    return json.loads(out.stdout.splitlines()[0]), time.monotonic() - start


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--smoke", action="store_true", help="2 episodes of biwi_hotel")
    parser.add_argument("--episodes", type=int, default=10)
    parser.add_argument("--scenes", default="students001.txt")
    parser.add_argument("builds", nargs="*", metavar="NAME=BINARY")
    args = parser.parse_args()
    builds = [b.split("=", 1) for b in args.builds] or [["this build", str(sim_binary())]]
    episodes = 2 if args.smoke else args.episodes
    scenes = ["biwi_hotel.txt"] if args.smoke else args.scenes.split(",")
    print(HEADER)
    for scene in scenes:
        for name, binary in builds:
            r, wall = crowd(binary, scene, episodes)
            p = r["plan_ms"]
            print(f"| {scene.removesuffix('.txt')} | {name} | {r['episodes']} | "
                  f"{r['success_rate']:.2f} | {r['collision_episodes']} | "
                  f"{r['robot_moving_avoidable']} | {p['median']:.2f} | {p['p99']:.1f} | "
                  f"{p['max']:.1f} | {r['max_tracked']} | {wall:.0f} |", flush=True)


if __name__ == "__main__":
    main()
