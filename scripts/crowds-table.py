#!/usr/bin/env python3
"""docs/results/crowds.md: CrowdNav's circle crossing (invisible and visible robot) and the
ETH/UCY scenes, replayed (`--people replay`, non-reactive) and with reacting people
(`--people orca`), per predictor, from
`leapo-sim crowd --json`, beside CrowdNav's published rows. Usage, from the repository root:

    cargo build --release -p leapo-sim && python3 scripts/crowds-table.py > docs/results/crowds.md

`--circle N`, `--scene N` and `--univ N` set the episodes of each circle crossing (default 500),
of biwi_hotel and crowds_zara01 (50) and of students001 (50); `--smoke` runs 2 of each (for
tests). The scenes are skipped, with a message on stderr, when ../shared/data/ethucy is absent.
"""
import argparse
import json
import subprocess
import sys
import time

from cargo_target import ROOT, sim_binary

BIN = str(sim_binary())  # honours CARGO_TARGET_DIR and $LEAPO_SIM_BIN
ETHUCY = ROOT.parent / "shared" / "data" / "ethucy"
SCENES = ["biwi_hotel.txt", "crowds_zara01.txt", "students001.txt"]
PREDICTORS = "lds,cv,oracle"
KINDS = ["robot_moving", "at_rest", "robot_closed", "person_closed", "appeared"]
# Chen et al., "Crowd-Robot Interaction", ICRA 2019, Table I: invisible robot, 500 episodes,
# a holonomic disc robot: (success, collision, time to goal [s]).
CROWDNAV = [
    ("ORCA", 0.43, 0.57, 10.86),
    ("CADRL", 0.78, 0.22, 10.80),
    ("LSTM-RL", 0.95, 0.03, 11.82),
    ("SARL", 1.00, 0.00, 10.55),
    ("LM-SARL", 1.00, 0.00, 10.46),
]
HEADER = ("| setting | predictor | episodes | success | collision | timeout | time to goal, "
          "mean [s] | discomfort share | min clearance, mean [m] | path, mean [m] | "
          "jerk, mean [m/s³] | collisions: moving / at rest / robot closed / person closed / "
          "appeared | moving, avoidable |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|")


def crowd(args):
    """The reports of one `crowd --json` run and its wall time [s]."""
    start = time.monotonic()
    out = subprocess.run([BIN, "crowd", *args, "--json"], check=True, capture_output=True,
                         text=True)
    return [json.loads(line) for line in out.stdout.splitlines()], time.monotonic() - start


def row(setting, r):
    kinds = " / ".join(str(r["collision_kinds"][k]) for k in KINDS)
    return (f"| {setting} | {r['predictor']} | {r['episodes']} | {r['success_rate']:.3f} | "
            f"{r['collision_rate']:.3f} | {r['timeout_rate']:.3f} | "
            f"{r['time_to_goal_mean']:.2f} | {r['discomfort_share']:.3f} | "
            f"{r['min_clearance_mean']:.2f} | {r['path_length_mean']:.2f} | "
            f"{r['jerk_mean']:.2f} | {kinds} | {r['robot_moving_avoidable']} |")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--smoke", action="store_true", help="2 episodes per setting")
    parser.add_argument("--circle", type=int, default=500, help="circle crossing episodes")
    parser.add_argument("--scene", type=int, default=50, help="biwi_hotel, crowds_zara01 episodes")
    parser.add_argument("--univ", type=int, default=50, help="students001 episodes")
    args = parser.parse_args()
    if args.smoke:
        args.circle = args.scene = args.univ = 2
    circle = str(args.circle)
    runs = [("circle crossing, invisible robot", ["--input", "circle_crossing",
                                                  "--episodes", circle]),
            ("circle crossing, visible robot", ["--input", "circle_crossing", "--robot-visible",
                                                "--episodes", circle])]
    if ETHUCY.exists():
        for people in ["replay", "orca"]:
            runs += [(f"{name[:-4]}, {'replayed' if people == 'replay' else 'ORCA'} people",
                      ["--input", str(ETHUCY / name), "--people", people, "--episodes",
                       str(args.univ if name.startswith("students") else args.scene)])
                     for name in SCENES]
    else:
        print(f"skipped the scenes: {ETHUCY} is absent", file=sys.stderr)
    print("# Crowd benchmarks: CrowdNav's circle crossing and ETH/UCY, replayed and reacting\n")
    flags = " ".join(sys.argv[1:])
    print("**Regenerate:** `cargo build --release -p leapo-sim && python3 scripts/crowds-table.py "
          f"{flags} > docs/results/crowds.md` (seed 0, 2 threads, predictors "
          f"`{PREDICTORS}`, the default settings).\n".replace("  ", " "))
    print("Ours is a kinematic car-like (non-holonomic) robot planning 3 s ahead in steps of "
          "0.1 s and then 0.2 s (the pedestrian preset). On the circle crossing it is "
          "CrowdNav's 0.3 m disc, planned as a disc, at most 1 m/s, reference speed 1 m/s, "
          "deciding every 0.25 s; on the scenes it is the preset's 0.6 m x 0.5 m rectangle, at "
          "most 1.5 m/s, reference speed 1.2 m/s, deciding every 0.1 s. CrowdNav's robot is "
          "holonomic, the easier one. Rates: success = "
          "reached the goal within 25 s without a collision; collision = any contact (the "
          "episode goes on); timeout = neither. Discomfort = share of steps closer than 0.2 m "
          "to a person's disc.\n")
    print("CrowdNav, quoted from Chen et al. 2019 (ICRA, Table I; invisible robot, holonomic, "
          "500 episodes):\n")
    print("| planner | success | collision | time to goal [s] |\n|---|---|---|---|")
    for name, success, collision, ttg in CROWDNAV:
        print(f"| {name} (quoted from Chen et al. 2019) | {success:.2f} | {collision:.2f} | "
              f"{ttg:.2f} |")
    print("\nOurs, measured:\n")
    print(HEADER)
    timings = []
    for setting, args in runs:
        reports, seconds = crowd([*args, "--predictor", PREDICTORS])
        timings.append((setting, seconds))
        for r in reports:
            print(row(setting, r))
    print("\nA timeout is a robot that did not reach its goal within the limit. The cost-to-go's "
          "pull towards a goal that ends the reference (CHANGELOG, Unreleased) removed the most "
          "common one, a robot parked 0.3-0.6 m beside its goal. ORCA people who see the robot "
          "wait to enter while their first position is within a second of its travel (a "
          "recorded person would otherwise appear on top of it).")
    print("\nWall time per setting (all predictors; machine shared with other builds): "
          + ", ".join(f"{s} {t:.0f} s" for s, t in timings) + ".")


if __name__ == "__main__":
    main()
