#!/usr/bin/env python3
"""Prints docs/results/prediction.md: the predictor bank, each of its members, the GP + GRU and
the GP alone, on the paper's scenarios and on the generated manoeuvre family, with an optional
closed-loop table on the family. Usage:

    cargo build --release -p leapo-sim && python3 scripts/prediction-bank-table.py --seeds 50 \\
        --family-count 200 --closed-loop-seeds 5

`--smoke` runs 2 seeds and 2 family scenarios (for tests).
"""
import argparse
import json
import subprocess

from cargo_target import sim_binary

BIN = str(sim_binary())  # honours CARGO_TARGET_DIR and $LEAPO_SIM_BIN
PREDICTORS = ["bank", "lds", "ct", "cv", "gru", "gp"]
SCENARIOS = ["circle", "sine", "two"]


def predict_eval(predictor, where, seeds, calibration=None):
    cmd = [BIN, "predict-eval", "--predictor", predictor, "--seeds", str(seeds), "--json"] + where
    if calibration:
        cmd += ["--calibration", calibration]
    return json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)


def family(count, seed):
    return ["--family", "manoeuvre", "--count", str(count), "--family-seed", str(seed)]


def fmt(v, digits=3):
    return "-" if v is None else f"{v:.{digits}f}"


def row(name, r, rmse_key):
    u = r["update_us"]
    return (f"| {name} | {fmt(r[rmse_key])} | {fmt(r['coverage'])} | "
            f"{fmt(r['half_width_by_step'][-1], 2)} | {u['median']:.0f} / {u['p99']:.0f} |")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--seeds", type=int, default=50)
    ap.add_argument("--family-count", type=int, default=200)
    ap.add_argument("--closed-loop-seeds", type=int, default=0,
                    help="seeds per family scenario in closed loop (0: no closed-loop table)")
    ap.add_argument("--closed-loop-family-seed", type=int, default=2,
                    help="family seed of the closed-loop table (1 is the one settings are chosen on)")
    ap.add_argument("--closed-loop-count", type=int, default=None,
                    help="family scenarios in closed loop (default: --family-count)")
    ap.add_argument("--closed-loop-predictors", default="lds,gru,bank")
    ap.add_argument("--no-prediction", action="store_true",
                    help="print the closed-loop table only")
    ap.add_argument("--calibration", default=None, help="as predict-eval's (default: its default)")
    ap.add_argument("--smoke", action="store_true", help="2 seeds, 2 family scenarios")
    args = ap.parse_args()
    if args.smoke:
        args.seeds, args.family_count = 2, 2
        args.closed_loop_seeds = min(args.closed_loop_seeds, 1)
        args.closed_loop_count = 2
    cal = args.calibration
    header = ("| predictor | RMSE [m] | coverage | step-8 half-width [m] | update median / p99 [µs] |\n"
              "|---|---|---|---|---|")
    for s in [] if args.no_prediction else SCENARIOS:
        print(f"\n**{s}**, {args.seeds} seeds, RMSE over the predictions made at steps 20-50:\n")
        print(header)
        for p in PREDICTORS:
            print(row(p, predict_eval(p, ["--scenario", s], args.seeds, cal), "rmse_mean_steps_20_50"))
    families = [(1, "used to choose the settings"), (2, "held out")]
    for seed, use in [] if args.no_prediction else families:
        print(f"\n**manoeuvre family**, {args.family_count} scenarios of family seed {seed} ({use}), "
              "one noise seed each, RMSE over every prediction:\n")
        print(header)
        for p in PREDICTORS:
            print(row(p, predict_eval(p, family(args.family_count, seed), 1, cal), "rmse_mean"))
    if not args.no_prediction:
        print(f"\n**Table I**, circle, {args.seeds} seeds (RMSE [m] at step k):\n")
        print("| predictor | 20 | 30 | 40 | 50 | mean over steps 20-50 |\n|---|---|---|---|---|---|")
        for p in ["gru", "bank", "gp"]:
            r = predict_eval(p, ["--scenario", "circle"], args.seeds, cal)
            cells = " | ".join(fmt(r["rmse_at"][k]) for k in ["20", "30", "40", "50"])
            print(f"| {p} | {cells} | {fmt(r['rmse_mean_steps_20_50'])} |")
    if args.closed_loop_seeds:
        count = args.closed_loop_count or args.family_count
        seed = args.closed_loop_family_seed
        runs = count * args.closed_loop_seeds
        print(f"\n**Closed loop on the manoeuvre family** (family seed {seed}, {count} scenarios "
              f"x {args.closed_loop_seeds} seeds = {runs} runs):\n")
        print("| predictor | collision runs | mean tracking error [m] | fallback plans |\n|---|---|---|---|")
        for p in args.closed_loop_predictors.split(","):
            cmd = [BIN, "batch", "--predictor", p, "--seeds", str(args.closed_loop_seeds), "--json"]
            cmd += family(count, seed)
            r = json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)
            s = list(r["scenarios"].values())
            collisions = sum(x["collision_runs"] for x in s)
            tracking = sum(x["tracking_error_mean"] * x["runs"] for x in s) / sum(x["runs"] for x in s)
            fallbacks = sum(x["fallbacks"] for x in s)
            print(f"| {p} | {collisions} | {tracking:.3f} | {fallbacks} |")


if __name__ == "__main__":
    main()
