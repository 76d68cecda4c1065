#!/usr/bin/env python3
"""Prints docs/results/calibration-sweep.md: the coverage and step-8 half-width of the manoeuvre
test's settings, `lds` and `gru`, on the generated manoeuvre family (family seed 1, the one the
settings are chosen on) and on circle (not used for choosing), at H = 8 and H = 20. Usage:

    cargo build --release -p leapo-sim --example calibration_sweep
    python3 scripts/calibration-sweep-table.py --family-count 200 --seeds 50

`--smoke` runs 2 family scenarios, 2 seeds of circle and two settings (for tests).
"""
import argparse
import json
import subprocess

from cargo_target import target_directory

BIN = str(target_directory() / "release" / "examples" / "calibration_sweep")
PREDICTORS = ["lds", "gru"]
# (label, horizon, the calibration as a TOML inline table)
SETTINGS = [
    ("default: 1-3 misses at 0.1, hold 7", 8, "{ miss_ratio = {} }"),
    ("no manoeuvre test", 8, "{ miss_ratio = { manoeuvre_significance = 0.0 } }"),
    ("hold 0", 8, "{ miss_ratio = { manoeuvre_hold = 0 } }"),
    ("hold 3", 8, "{ miss_ratio = { manoeuvre_hold = 3 } }"),
    ("hold 5", 8, "{ miss_ratio = { manoeuvre_hold = 5 } }"),
    ("significance 0.03", 8, "{ miss_ratio = { manoeuvre_significance = 0.03 } }"),
    ("significance 0.2, hold 3", 8,
     "{ miss_ratio = { manoeuvre_significance = 0.2, manoeuvre_hold = 3 } }"),
    ("significance 0.2, hold 1", 8,
     "{ miss_ratio = { manoeuvre_significance = 0.2, manoeuvre_hold = 1 } }"),
    ("1-5 misses, hold 3", 8, "{ miss_ratio = { manoeuvre_window = 5, manoeuvre_hold = 3 } }"),
    ("10 misses per step, hold 3", 8, "{ miss_ratio = { window = 10, manoeuvre_hold = 3 } }"),
    ("conformal, hold 7", 8, "{ conformal = {} }"),
    ("conformal, hold 3", 8, "{ conformal = { manoeuvre_hold = 3 } }"),
    ("default: hold 7", 20, "{ miss_ratio = {} }"),
    ("hold 12", 20, "{ miss_ratio = { manoeuvre_hold = 12 } }"),
    ("hold 19 (H - 1, the old rule)", 20, "{ miss_ratio = { manoeuvre_hold = 19 } }"),
]


def sweep(predictor, where, seeds, horizon, calibration):
    cmd = [BIN, predictor, where, str(seeds), str(horizon), calibration]
    return json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--family-count", type=int, default=200)
    ap.add_argument("--seeds", type=int, default=50, help="seeds of circle")
    ap.add_argument("--smoke", action="store_true", help="2 scenarios, 2 seeds, 2 settings")
    args = ap.parse_args()
    settings = SETTINGS
    if args.smoke:
        args.family_count, args.seeds, settings = 2, 2, SETTINGS[:2]
    places = [(f"family:1:{args.family_count}", 1), ("circle", args.seeds)]
    cells = " | ".join(f"{p} family / circle" for p in PREDICTORS)
    print(f"Coverage (step-8 half-width [m]): family seed 1, {args.family_count} scenarios (used "
          f"for choosing); circle, {args.seeds} seeds (not used).\n")
    print(f"| H | setting | {cells} | {' | '.join(f'{p} family, step 1 / 8 / H' for p in PREDICTORS)} |")
    print("|---|---|" + "---|" * (2 * len(PREDICTORS)))
    for label, horizon, calibration in settings:
        row, steps = [], []
        for p in PREDICTORS:
            family, circle = (sweep(p, where, seeds, horizon, calibration) for where, seeds in places)
            row.append(f"{family['coverage']:.3f} ({family['half_width_step_8']:.2f}) / "
                       f"{circle['coverage']:.3f} ({circle['half_width_step_8']:.2f})")
            by_step = family["coverage_by_step"]
            steps.append(f"{by_step[0]:.3f} / {by_step[7]:.3f} / {by_step[-1]:.3f}")
        print(f"| {horizon} | {label} | {' | '.join(row)} | {' | '.join(steps)} |")


if __name__ == "__main__":
    main()
