"""The README's worked sweep on a cluster: `leapo.batch` over scenarios x seeds for each box
confidence γ, run by Dask workers, printed as a markdown table.

    .venv-test/bin/python scripts/gamma-sweep.py                  # a local cluster, 2 processes
    .venv-test/bin/python scripts/gamma-sweep.py --scheduler tcp://HOST:8786   # a running one

Needs `leapo` and `distributed` in the interpreter (scripts/test-all.sh puts both in .venv-test);
on a multi-node cluster every worker needs the same `leapo` installed.
"""

import argparse
import time

from distributed import Client, LocalCluster

import leapo


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--scenarios", default="circle,sine,two")
    parser.add_argument("--seeds", type=int, default=100)
    parser.add_argument("--gammas", default="0.8,0.9,0.95,0.99")
    parser.add_argument("--workers", type=int, default=2, help="processes of the local cluster")
    parser.add_argument("--scheduler", help="address of a running Dask scheduler")
    args = parser.parse_args()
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

    print("| γ | scenario | runs | failed | runs with a collision | min clearance [m] "
          "| tracking error, mean [m] | detour, mean [m] | infeasible / fallback plans "
          "| recovery periods |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for gamma, sweep in sweeps.items():
        failed = {}
        for run in sweep["runs"]:
            if "error" in run:
                failed[run["scenario"]] = failed.get(run["scenario"], 0) + 1
        for name in scenarios:
            s = sweep["scenarios"].get(name)
            if s is None:
                print(f"| {gamma} | {name} | 0 | {failed.get(name, 0)} | | | | | | |")
                continue
            seeds = ", ".join(map(str, s["collision_seeds"]))
            collisions = f"{s['collision_runs']}" + (f" (seed {seeds})" if seeds else "")
            periods = sum(s["statuses"].values())
            print(f"| {gamma} | {name} | {s['runs']} | {failed.get(name, 0)} | {collisions} "
                  f"| {s['min_clearance']:.2f} | {s['tracking_error_mean']:.2f} "
                  f"| {s['detour_mean']:.2f} "
                  f"| {s['statuses'].get('infeasible', 0)} / {s['fallbacks']} of {periods} "
                  f"| {s['recoveries']} |")
    runs = sum(len(s["runs"]) for s in sweeps.values())
    print(f"\n{runs} runs on {workers} Dask workers in {seconds:.0f} s")


if __name__ == "__main__":
    main()
