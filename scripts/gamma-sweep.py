"""The README's worked sweep on a cluster: `leapo.batch` over scenarios x seeds for each box
confidence γ, run by Dask workers, printed as a markdown table.

    .venv-test/bin/python scripts/gamma-sweep.py                  # a local cluster, 2 processes
    .venv-test/bin/python scripts/gamma-sweep.py --scheduler tcp://HOST:8786   # a running one
    .venv-test/bin/python scripts/gamma-sweep.py --smoke     # circle, 2 seeds, 2 γ, 1 worker

Needs `leapo` and `distributed` in the interpreter (scripts/test-all.sh puts both in .venv-test);
on a multi-node cluster every worker needs the same `leapo` installed.
"""

import argparse
import time

from distributed import Client, LocalCluster

import leapo


def table_rows(sweeps, scenarios):
    """The table's rows: one per γ and scenario."""
    rows = []
    for gamma, sweep in sweeps.items():
        failed = {}
        for run in sweep["runs"]:
            if "error" in run:
                failed[run["scenario"]] = failed.get(run["scenario"], 0) + 1
        for name in scenarios:
            s = sweep["scenarios"].get(name)
            if s is None:
                rows.append(f"| {gamma} | {name} | 0 | {failed.get(name, 0)} | | | | | | |")
                continue
            seeds = ", ".join(map(str, s["collision_seeds"]))
            collisions = f"{s['collision_runs']}" + (f" (seed {seeds})" if seeds else "")
            periods = sum(s["statuses"].values())
            rows.append(f"| {gamma} | {name} | {s['runs']} | {failed.get(name, 0)} | {collisions} "
                        f"| {s['min_clearance']:.2f} | {s['tracking_error_mean']:.2f} "
                        f"| {s['detour_mean']:.2f} "
                        f"| {s['statuses'].get('infeasible', 0)} / {s['fallbacks']} of {periods} "
                        f"| {s['recoveries']} |")
    return rows


def check_smoke(sweeps, rows, scenarios, seeds):
    """Fails (exit status 1) unless every γ ran every seed of every scenario without an error, with
    a mean tracking error in [0, 50) m, and the table has one 10-column row per γ and scenario."""
    problems = []
    if len(rows) != len(sweeps) * len(scenarios):
        problems.append(f"{len(rows)} rows for {len(sweeps)} γ x {len(scenarios)} scenarios")
    problems += [f"row with {row.count('|') - 1} columns: {row}" for row in rows
                 if row.count("|") != 11]
    for gamma, sweep in sweeps.items():
        errors = [run["error"] for run in sweep["runs"] if "error" in run]
        if errors:
            problems.append(f"γ = {gamma}: {errors[0]}")
        for name in scenarios:
            summary = sweep["scenarios"].get(name, {})
            if summary.get("runs", 0) != seeds:
                problems.append(f"γ = {gamma}, {name}: {summary.get('runs', 0)} runs of {seeds}")
            elif not 0.0 <= summary["tracking_error_mean"] < 50.0:
                problems.append(f"γ = {gamma}, {name}: tracking error "
                                f"{summary['tracking_error_mean']} m out of range")
    if problems:
        raise SystemExit("gamma-sweep.py --smoke: " + "; ".join(problems))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--scenarios", default="circle,sine,two")
    parser.add_argument("--seeds", type=int, default=100)
    parser.add_argument("--gammas", default="0.8,0.9,0.95,0.99")
    parser.add_argument("--workers", type=int, default=2, help="processes of the local cluster")
    parser.add_argument("--scheduler", help="address of a running Dask scheduler")
    parser.add_argument("--smoke", action="store_true",
                        help="circle, 2 seeds, γ 0.9 and 0.99 on 1 local worker, and check the "
                             "table (for tests)")
    args = parser.parse_args()
    if args.smoke:
        args.scenarios, args.seeds, args.gammas, args.workers = "circle", 2, "0.9,0.99", 1
    scenarios = args.scenarios.split(",")

    if args.scheduler:
        client = Client(args.scheduler)
    else:
        cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1,
                               host="127.0.0.1", dashboard_address=None)
        client = Client(cluster)
    with client:
        workers = len(client.scheduler_info()["workers"])
        start = time.perf_counter()
        sweeps = {
            gamma: leapo.batch(scenarios, seeds=args.seeds, executor=client.get_executor(),
                               confidence=gamma)
            for gamma in map(float, args.gammas.split(","))
        }
        seconds = time.perf_counter() - start

    rows = table_rows(sweeps, scenarios)
    print("| γ | scenario | runs | failed | runs with a collision | min clearance [m] "
          "| tracking error, mean [m] | detour, mean [m] | infeasible / fallback plans "
          "| recovery periods |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for row in rows:
        print(row)
    runs = sum(len(s["runs"]) for s in sweeps.values())
    print(f"\n{runs} runs on {workers} Dask workers in {seconds:.0f} s")
    if args.smoke:
        check_smoke(sweeps, rows, scenarios, args.seeds)


if __name__ == "__main__":
    main()
