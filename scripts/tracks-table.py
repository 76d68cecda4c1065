#!/usr/bin/env python3
"""Runs `leapo-sim eval-tracks --json` on the three ETH/UCY scenes of ../shared/data and prints the
README's pedestrian table (markdown). Usage, from the repository root:

    cargo build --release -p leapo-sim && python3 scripts/tracks-table.py
"""
import json
import os
import subprocess

BIN = "target/release/leapo-sim"
DATA = os.path.join("..", "shared", "data", "ethucy")
SCENES = ["biwi_hotel.txt", "crowds_zara01.txt", "students001.txt"]


def run(predictor, protocol, scene_calibration):
    args = [BIN, "eval-tracks", "--json", "--predictor", predictor, "--protocol", protocol,
            "--scene-calibration", scene_calibration]
    for s in SCENES:
        args += ["--input", os.path.join(DATA, s)]
    return json.loads(subprocess.run(args, check=True, capture_output=True, text=True).stdout)


def cell(scores):
    return (f"{scores['ade']:.3f} / {scores['fde']:.3f} | {scores['coverage']:.3f} | "
            f"{scores['nll']:.2f}")


def main():
    if not os.path.isdir(DATA):
        raise SystemExit(f"no data at {DATA}: this table needs ../shared/data/ethucy")
    print("| scene | protocol | predictor | scene calibration | ADE / FDE [m] | coverage | NLL |")
    print("|---|---|---|---|---|---|---|")
    for protocol in ["strict", "online"]:
        for predictor in ["gru", "gp"]:
            for cal in ["none", "conformal"]:
                r = run(predictor, protocol, cal)
                for f, c in zip(r["files"], r["cv"]["files"]):
                    scene = os.path.basename(f["path"]).removesuffix(".txt")
                    print(f"| {scene} | {protocol} | {predictor} | {cal} | {cell(f)} |")
                    if predictor == "gru":
                        print(f"| {scene} | {protocol} | cv | {cal} | {cell(c)} |")


if __name__ == "__main__":
    main()
