#!/usr/bin/env python3
"""Runs `leapo-sim predict-eval --json` over scenarios, predictors, propagations and calibrations
and prints the prediction tables (markdown) of docs/results/table-i.md (`--table table-i`) and
docs/results/calibration.md (`--table calibration`). Usage:

    cargo build --release -p leapo-sim && python3 scripts/prediction-table.py --seeds 50
    python3 scripts/prediction-table.py --smoke     # 2 seeds; calibration on circle, lds and cv
"""
import argparse
import json
import subprocess

from cargo_target import sim_binary

BIN = str(sim_binary())  # honours CARGO_TARGET_DIR and $LEAPO_SIM_BIN


def run(scenario, predictor, propagation, calibration, seeds):
    out = subprocess.run(
        [BIN, "predict-eval", "--scenario", scenario, "--predictor", predictor,
         "--propagation", propagation, "--calibration", calibration, "--seeds", str(seeds), "--json"],
        check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def fmt(v, digits=2):
    return "-" if v is None else f"{v:.{digits}f}"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--seeds", type=int, default=50)
    ap.add_argument("--table", choices=["table-i", "calibration", "all"], default="all")
    ap.add_argument("--smoke", action="store_true",
                    help="2 seeds; the calibration table on circle with lds and cv only")
    args = ap.parse_args()
    scenarios, predictors = ["circle", "sine", "two"], ["lds", "gru", "gp", "cv", "ct", "oracle"]
    if args.smoke:
        args.seeds, scenarios, predictors = 2, ["circle"], ["lds", "cv"]
    if args.table in ("table-i", "all"):
        table_i(args.seeds, ["lds", "cv"] if args.smoke else predictors)
    if args.table in ("calibration", "all"):
        calibration(args.seeds, scenarios, predictors)


def table_i(seeds, predictors):
    print(f"Table I, scenario circle, {seeds} seeds (RMSE [m] at step k, mean over seeds):\n")
    print("| predictor | 10 | 20 | 30 | 40 | 50 | mean of the five | mean over steps 20-50 | mean over all steps |")
    print("|---|---|---|---|---|---|---|---|---|")
    print("| paper: GP (one run) | 0.74 | 1.66 | 1.06 | 2.1 | 0.53 | 1.22 | | |")
    print("| paper: GP+RNN (one run) | 0.74 | 0.41 | 0.46 | 0.27 | 0.24 | 0.42 | | |")
    for p in predictors:
        r = run("circle", p, "joint", "miss-ratio", seeds)
        cells = " | ".join(fmt(r["rmse_at"][k]) for k in ["10", "20", "30", "40", "50"])
        print(f"| {p} | {cells} | {fmt(r['rmse_at_mean'])} | {fmt(r['rmse_mean_steps_20_50'])} | "
              f"{fmt(r['rmse_mean'])} |")


def calibration(seeds, scenarios, predictors):
    print(f"\nCoverage and width of the 95% boxes ({seeds} seeds): half-width = mean box half-width "
          "d_i per axis [m] at step 8 and over steps 1-8; update = observe + predict, median / p99 [µs]:\n")
    print("| scenario | predictor | propagation | calibration | coverage | step 1 | step 8 | "
          "half-width step 8 | half-width mean | RMSE mean | update µs |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for s in scenarios:
        for p in predictors:
            combos = [("joint", "miss-ratio"), ("joint", "miss-floor")]
            if p in ("cv", "oracle"):  # their boxes have one calibration of their own
                combos = combos[:1]
            if p in ("lds", "gp"):
                combos += [("independent", "miss-floor"), ("joint", "model"), ("independent", "model")]
            for prop, cal in combos:
                r = run(s, p, prop, cal, seeds)
                shown_prop = prop if p in ("lds", "gru", "gp") else "-"
                shown_cal = {"cv": "own misses", "oracle": "exact"}.get(p, cal)
                u = r["update_us"]
                print(f"| {s} | {p} | {shown_prop} | {shown_cal} | {fmt(r['coverage'], 3)} | "
                      f"{fmt(r['coverage_by_step'][0], 3)} | {fmt(r['coverage_by_step'][-1], 3)} | "
                      f"{fmt(r['half_width_by_step'][-1])} | {fmt(r['half_width_mean'])} | "
                      f"{fmt(r['rmse_mean'])} | {u['median']:.0f} / {u['p99']:.0f} |")


if __name__ == "__main__":
    main()
