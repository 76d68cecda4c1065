#!/usr/bin/env python3
"""Runs the criterion benchmarks of `benches/` and prints the latency table of
docs/results/latency.md (markdown): one row per benchmark, criterion's median and mean. Usage,
from the repository root:

    python3 scripts/latency-table.py                 # every bench, criterion's default times
    python3 scripts/latency-table.py --smoke         # one prediction benchmark, checked

It reads criterion's own estimates (<target>/criterion/<group>/<bench>/new/estimates.json), so
figures come from the run this script started, on this machine, under its load.
"""
import argparse
import json
import subprocess
import time

from cargo_target import ROOT, target_directory

BENCHES = ["prediction", "planning", "recovery", "crowd_planning"]
# The smoke run's benchmark: one GRU rollout, microseconds, so the run takes a second.
SMOKE_BENCH = "gru_rollout_8"


def bench(names, criterion_args):
    args = ["cargo", "bench", "-j2", "-p", "leapo-benches", "--quiet"]
    for name in names:
        args += ["--bench", name]
    subprocess.run(args + ["--"] + criterion_args, cwd=ROOT, check=True,
                   stdout=subprocess.DEVNULL)


def fmt_ns(ns):
    if ns >= 1e6:
        return f"{ns / 1e6:.2f} ms"
    if ns >= 1e3:
        return f"{ns / 1e3:.1f} µs"
    return f"{ns:.0f} ns"


def estimates(since):
    """(benchmark id, median ns, mean ns) of every benchmark criterion reported on after `since`
    (a time.time()), so that reports of earlier runs are left out."""
    rows = []
    for path in sorted((target_directory() / "criterion").glob("**/new/estimates.json")):
        if path.stat().st_mtime < since:
            continue
        e = json.loads(path.read_text())
        bench_id = "/".join(path.relative_to(target_directory() / "criterion").parts[:-2])
        rows.append((bench_id, e["median"]["point_estimate"], e["mean"]["point_estimate"]))
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--smoke", action="store_true",
                    help=f"the {SMOKE_BENCH} benchmark only (0.05 s warm-up, 0.1 s measurement, "
                         "no plots), and check its row (for tests)")
    args = ap.parse_args()
    start = time.time()
    if args.smoke:
        bench(["prediction"], [SMOKE_BENCH, "--warm-up-time", "0.05", "--measurement-time", "0.1",
                               "--noplot"])
    else:
        bench(BENCHES, [])
    rows = estimates(start)
    print("| benchmark | median | mean |")
    print("|---|---|---|")
    for bench_id, median, mean in rows:
        print(f"| {bench_id} | {fmt_ns(median)} | {fmt_ns(mean)} |")
    if args.smoke:
        check_smoke(rows)


def check_smoke(rows):
    """Fails (exit status 1) unless the smoke run reported exactly its benchmark, with a median
    and a mean between 1 ns and 1 s."""
    ids = [bench_id for bench_id, _, _ in rows]
    if ids != [SMOKE_BENCH]:
        raise SystemExit(f"latency-table.py --smoke: criterion reported {ids}, not [{SMOKE_BENCH!r}]")
    _, median, mean = rows[0]
    if not (1.0 <= median < 1e9 and 1.0 <= mean < 1e9):
        raise SystemExit(f"latency-table.py --smoke: median {median} ns, mean {mean} ns out of range")


if __name__ == "__main__":
    main()
