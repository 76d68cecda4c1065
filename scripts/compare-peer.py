#!/usr/bin/env python3
"""Solve the Python peer's dumped planner NLPs with leapo's `Planner.reference()`, instance by
instance and in one process, and report time and objective ratios.

Setup (once), from the repository root, with the peer from ../shared/peers:

    python3 -m venv .venv-peer
    .venv-peer/bin/pip install numpy scipy casadi scikit-learn ./crates/leapo-py
    OPENBLAS_NUM_THREADS=1 .venv-peer/bin/python ../shared/peers/leapo_peer.py \\
        --scenario 1 --seed 0 --dump /tmp/peer-s1-0.jsonl --quiet

Then:

    OPENBLAS_NUM_THREADS=1 .venv-peer/bin/python scripts/compare-peer.py /tmp/peer-s1-0.jsonl [...]
    .venv-peer/bin/python scripts/compare-peer.py --smoke   # dumps and compares 15 steps itself

`--smoke` runs the peer (numpy GP) for the first 15 steps of scenario 1, seed 0, compares them
with --repeats 1 and checks the table; without the peer or CasADi it says so on stderr and exits
with status 77 (skipped).

Only instances with at least one obstacle (the LEAP-O NLP) are compared. Each instance is solved
by the peer's IPOPT (`solve_planner_nlp` with the dumped warm start, best of --repeats) and by
leapo's reference planner, which runs through the instances in order and warm-starts from its own
previous plan (reset when the obstacle set changes), as it would in the loop. Our objective is the
peer's objective evaluated at our plan: Σ||p_i − r_i||² − 10 Σ min(α_max, clearance_ij), the
clearance being the largest margin α our trajectory allows.
"""
import argparse
import importlib.util
import json
import os
import subprocess
import sys
import tempfile
import time

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402

import leapo  # noqa: E402

ALPHA_MIN, ALPHA_MAX, WEIGHT = 2.0, 10.0, 10.0


def percentile(values, q):
    return float(np.percentile(np.asarray(values), q)) if values else float("nan")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("dumps", nargs="*", help="JSONL files written by leapo_peer.py --dump")
    ap.add_argument("--peer", default=os.path.join(os.path.dirname(__file__), "..", "..", "shared", "peers"),
                    help="folder holding leapo_peer.py")
    ap.add_argument("--repeats", type=int, default=3, help="peer solves per instance (best taken)")
    ap.add_argument("--json", action="store_true", help="one JSON object instead of a table")
    ap.add_argument("--smoke", action="store_true",
                    help="dump 15 steps of scenario 1 with the peer, compare and check them")
    a = ap.parse_args()
    if a.smoke:
        smoke(a.peer)
        return
    if not a.dumps:
        ap.error("give at least one dump file, or --smoke")
    rows, summary = compare(a.dumps, a.peer, a.repeats)
    if a.json:
        print(json.dumps(dict(summary=summary, instances=rows)))
    else:
        print_table(rows, summary)


def smoke(peer):
    """15 steps of scenario 1, seed 0, dumped by the peer and compared: fails (status 1) unless
    some instances have an obstacle, every solve time is positive and our objective is within
    5 % of IPOPT's at the median; status 77 without the peer or CasADi."""
    script = os.path.join(peer, "leapo_peer.py")
    missing = [m for m in ("casadi", "scipy") if importlib.util.find_spec(m) is None]
    if not os.path.isfile(script) or missing:
        what = f"{script} is absent" if not os.path.isfile(script) else \
            f"{', '.join(missing)} not installed (see the setup above)"
        print(f"compare-peer.py --smoke: skipped: {what}", file=sys.stderr)
        sys.exit(77)
    with tempfile.TemporaryDirectory() as tmp:
        dump = os.path.join(tmp, "peer-s1-0.jsonl")
        subprocess.run([sys.executable, script, "--scenario", "1", "--seed", "0", "--steps", "15",
                        "--gp", "numpy", "--dump", dump, "--quiet"], check=True,
                       stdout=subprocess.DEVNULL)
        rows, summary = compare([dump], peer, 1)
    print_table(rows, summary)
    problems = []
    if not rows:
        problems.append("no instance with an obstacle")
    if any(not (r["peer_ms"] > 0 and r["ours_ms"] > 0) for r in rows):
        problems.append("a solve time that is not positive")
    gap = summary["objective_gap_where_peer_solved"]["median"]
    if not abs(gap) <= 0.05:
        problems.append(f"median objective gap {gap} beyond 5 %")
    if problems:
        raise SystemExit("compare-peer.py --smoke: " + "; ".join(problems))


def compare(dumps, peer, repeats):
    """(one row per instance, the summary) of the dumps' instances with an obstacle."""
    sys.path.insert(0, peer)
    import leapo_peer as lp  # noqa: E402

    rows = []
    for path in dumps:
        recs = [json.loads(line) for line in open(path)]
        planner, previous = None, None
        for rec in recs:
            active = rec["active"]
            if not active:
                previous = None
                continue
            h = len(rec["reference"])
            ref = np.asarray(rec["reference"], float)
            pbar = np.asarray(rec["pbar"], float).reshape(len(active), h, 2)
            d = np.asarray(rec["d"], float).reshape(len(active), h, 2)
            best = None
            for _ in range(repeats + 1):
                sol = lp.solve_planner_nlp(rec["state"], ref, pbar, d, rec["warm_start"])
                if sol["first_solve"]:
                    continue
                if best is None or sol["solve_s"] < best["solve_s"]:
                    best = sol
            key = (path, tuple(active))
            if planner is None or previous != key:
                planner = leapo.Planner.reference(horizon=h)
            previous = key
            obstacles = [leapo.Obstacle(center=pbar[j], half_widths=d[j], radius=2.0)
                         for j in range(len(active))]
            start = time.perf_counter()
            plan = planner.plan(np.asarray(rec["state"], float), ref, obstacles)
            ours_ms = (time.perf_counter() - start) * 1e3
            tracking = float(np.sum((plan.states[:, :2] - ref) ** 2))
            clearance = plan.clearance
            objective = tracking - WEIGHT * float(np.sum(np.minimum(ALPHA_MAX, clearance)))
            rows.append(dict(
                file=path, k=rec["k"], obstacles=len(active),
                peer_ms=best["solve_s"] * 1e3, peer_ipopt_ms=best["ipopt_s"] * 1e3,
                peer_status=best["status"], peer_objective=best["objective"],
                ours_ms=ours_ms, ours_status=plan.status, ours_objective=objective,
                ours_min_clearance=float(clearance.min()),
                time_ratio=best["solve_s"] * 1e3 / ours_ms,
                objective_gap=(objective - best["objective"]) / max(1.0, abs(best["objective"])),
            ))
    solved = [r for r in rows if r["peer_status"] == "Solve_Succeeded"]
    summary = dict(
        instances=len(rows),
        peer_solved=len(solved),
        ours_feasible=sum(r["ours_min_clearance"] >= ALPHA_MIN - 1e-6 for r in rows),
        time_ratio=dict(median=percentile([r["time_ratio"] for r in rows], 50),
                        p99_of_times=percentile([r["peer_ms"] for r in rows], 99)
                        / percentile([r["ours_ms"] for r in rows], 99)),
        peer_ms=dict(median=percentile([r["peer_ms"] for r in rows], 50),
                     p99=percentile([r["peer_ms"] for r in rows], 99)),
        ours_ms=dict(median=percentile([r["ours_ms"] for r in rows], 50),
                     p99=percentile([r["ours_ms"] for r in rows], 99)),
        objective_gap_where_peer_solved=dict(
            median=percentile([r["objective_gap"] for r in solved], 50),
            p99=percentile([r["objective_gap"] for r in solved], 99)),
    )
    return rows, summary


def print_table(rows, summary):
    """The per-instance table and the summary."""
    print(f"{'file':>24} {'k':>3} {'peer ms':>8} {'ours ms':>8} {'ratio':>6} "
          f"{'peer obj':>10} {'ours obj':>10} {'gap':>8}  statuses")
    for r in rows:
        print(f"{os.path.basename(r['file']):>24} {r['k']:3d} {r['peer_ms']:8.2f} {r['ours_ms']:8.2f} "
              f"{r['time_ratio']:6.1f} {r['peer_objective']:10.2f} {r['ours_objective']:10.2f} "
              f"{100 * r['objective_gap']:7.2f}%  {r['peer_status']} / {r['ours_status']}")
    print(json.dumps(summary, indent=1))


if __name__ == "__main__":
    main()
