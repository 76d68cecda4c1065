#!/usr/bin/env python3
"""docs/results/route.md: the coarse route of `Navigator::step_to_goal` (`route`), off and on,
for the crowd robot (`leapo-sim crowd`, `lds`, the budget lifted so that outcomes are seeded and
do not depend on the machine). Chosen on generated crowds only: CrowdNav's circle crossing (500
episodes, seed 0, invisible and visible robot) and the same layout with 20 people on a 5 m
circle (100 episodes, seed 1, the 0.3 m disc robot and the pedestrian preset's rectangle).
The ETH/UCY replays (50 episodes each, `lds` and `oracle`) are reported, not used for choosing.
Usage, from the repository root:

    cargo build --release -p leapo-sim && python3 scripts/route-table.py

`--smoke` runs 2 episodes of each generated crowd and no replay (for tests). The replays are
skipped, with a message on stderr, when ../shared/data/ethucy is absent.
"""
import argparse
import json
import subprocess
import sys
import tempfile
from pathlib import Path

from cargo_target import ROOT, sim_binary
from dense_crowd import write_layouts

ETHUCY = ROOT.parent / "shared" / "data" / "ethucy"
SCENES = ["biwi_hotel", "crowds_zara01", "students001"]
SETTINGS = [("off", 'route = "none"\n'), ("on (the default)", "")]
HEADER = ("| crowd | route | predictor | episodes | success | collision episodes | timeout | "
          "time to goal, mean [s] | path, mean [m] | moving, avoidable |\n"
          "|---|---|---|---|---|---|---|---|---|---|")


def crowd(args, settings):
    out = subprocess.run([str(sim_binary()), "crowd", *args, "--json", "--settings",
                          str(settings)], check=True, capture_output=True, text=True)
    return [json.loads(line) for line in out.stdout.splitlines()]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--smoke", action="store_true", help="2 episodes, no replays")
    args = parser.parse_args()
    circle, dense, scene = (2, 2, 0) if args.smoke else (500, 100, 50)
    with tempfile.TemporaryDirectory() as directory:
        directory = Path(directory)
        runs = [("circle crossing, invisible", ["--input", "circle_crossing", "--episodes",
                                                str(circle), "--seed", "0", "--predictor", "lds"]),
                ("circle crossing, visible", ["--input", "circle_crossing", "--robot-visible",
                                              "--episodes", str(circle), "--seed", "0",
                                              "--predictor", "lds"])]
        for name, layout in write_layouts(directory):
            runs.append((f"20 people, {name}", ["--input", str(layout), "--episodes",
                                                str(dense), "--seed", "1", "--predictor", "lds"]))
        if scene and ETHUCY.is_dir():
            for s in SCENES:
                runs.append((f"{s}, replayed", ["--input", str(ETHUCY / f"{s}.txt"),
                                                "--episodes", str(scene), "--predictor",
                                                "lds,oracle"]))
        elif scene:
            print(f"{ETHUCY} is absent: the replays are skipped", file=sys.stderr)
        print(HEADER)
        for label, run in runs:
            for setting, text in SETTINGS:
                settings = directory / "settings.toml"
                settings.write_text(text)
                for r in crowd(run, settings):
                    print(f"| {label} | {setting} | {r['predictor']} | {r['episodes']} | "
                          f"{r['success_rate']:.3f} | {r['collision_episodes']} | "
                          f"{r['timeout_rate']:.3f} | {r['time_to_goal_mean']:.2f} | "
                          f"{r['path_length_mean']:.2f} | {r['robot_moving_avoidable']} |",
                          flush=True)


if __name__ == "__main__":
    main()
