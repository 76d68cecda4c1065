#!/usr/bin/env python3
"""Runs `leapo-sim eval-tracks --json` on the three ETH/UCY scenes of ../shared/data and prints the
pedestrian table of docs/results/ethucy.md (markdown). Usage, from the repository root:

    cargo build --release -p leapo-sim && python3 scripts/tracks-table.py
    python3 scripts/tracks-table.py --smoke    # biwi_hotel, strict, two variants: seconds

Means do not depend on the scene calibration (it only rescales boxes), so each row shows the
coverage of the predictor's own boxes and of the scene-conformal ones side by side. "+ cv" is
`--scene-combination with-cv`, "+ damping" `--scene-damping fitted` (both scene learners, causal).
"""
import argparse
import json
import os
import subprocess

from cargo_target import sim_binary

BIN = str(sim_binary())  # honours CARGO_TARGET_DIR and $LEAPO_SIM_BIN
DATA = os.path.join("..", "shared", "data", "ethucy")
SCENES = ["biwi_hotel.txt", "crowds_zara01.txt", "students001.txt"]
# Strict 8 + 12 constant velocity, as published elsewhere (ADE / FDE, m).
PUBLISHED_CV = {"biwi_hotel": "0.32 / 0.61", "crowds_zara01": "0.43 / 0.95",
                "students001": "0.46 / 1.02"}
RECOMMENDED = ("gp", "with_cv", "fitted")
# (predictor, scene combination, scene damping) per row, after constant velocity itself.
VARIANTS = [("cv", "none", "fitted")] + [
    (p, c, d) for p in ["gp", "gru"]
    for c, d in [("none", "none"), ("with_cv", "none"), ("with_cv", "fitted")]]


def run(predictor, protocol, combination, damping, calibration, scenes):
    args = [BIN, "eval-tracks", "--json", "--predictor", predictor, "--protocol", protocol,
            "--scene-combination", combination.replace("_", "-"), "--scene-damping", damping,
            "--scene-calibration", calibration]
    for s in scenes:
        args += ["--input", os.path.join(DATA, s)]
    return json.loads(subprocess.run(args, check=True, capture_output=True, text=True).stdout)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--smoke", action="store_true",
                    help="biwi_hotel only, strict protocol, constant velocity and the recommended")
    args = ap.parse_args()
    scenes, protocols, variants = SCENES, ["strict", "online"], VARIANTS
    if args.smoke:
        scenes, protocols = SCENES[:1], ["strict"]
        variants = [VARIANTS[0], RECOMMENDED]
    if not os.path.isdir(DATA):
        raise SystemExit(f"no data at {DATA}: this table needs ../shared/data/ethucy")
    print("| scene | protocol | predictor | ADE / FDE [m] | coverage, own boxes | "
          "coverage, scene conformal | NLL, scene conformal | published CV |")
    print("|---|---|---|---|---|---|---|---|")
    for protocol in protocols:
        rows = {}
        for i, (predictor, combination, damping) in enumerate(variants):
            own = run(predictor, protocol, combination, damping, "none", scenes)
            conf = run(predictor, protocol, combination, damping, "conformal", scenes)
            name = predictor + (" + cv" if combination == "with_cv" else "") + \
                (" + damping" if damping == "fitted" else "")
            if (predictor, combination, damping) == RECOMMENDED:
                name = f"**{name}**"
            pairs = [(name, own["files"], conf["files"])]
            if i == 0:
                pairs.insert(0, ("cv", own["cv"]["files"], conf["cv"]["files"]))
            for label, fo, fc in pairs:
                for o, c in zip(fo, fc):
                    scene = os.path.basename(o["path"]).removesuffix(".txt")
                    published = PUBLISHED_CV[scene] if label == "cv" and protocol == "strict" \
                        else ""
                    rows.setdefault(scene, []).append(
                        f"| {scene} | {protocol} | {label} | {o['ade']:.3f} / {o['fde']:.3f} | "
                        f"{o['coverage']:.3f} | {c['coverage']:.3f} | {c['nll']:.2f} | "
                        f"{published} |")
        for scene in rows:
            print("\n".join(rows[scene]))


if __name__ == "__main__":
    main()
