"""`leapo.batch`: the same summaries as `leapo-sim batch --json`, the same answer from threads,
processes and a real local Dask cluster, per-run errors, and work units that pickle.

Timings (the summaries' and metrics' `plan_ms`) are the only thing allowed to differ."""

import copy
import multiprocessing
import os
import pickle
from concurrent.futures import Future, ProcessPoolExecutor, ThreadPoolExecutor

import pytest

import leapo
from leapo import _batch, _leapo

SEEDS = 4

# Two small scenarios of the sweeps below: a built-in and a dict (a copy of head_on, renamed).
HEAD_ON = {**_leapo.scenario_dict("head_on"), "name": "head_on_copy"}
SCENARIOS = ["circle", HEAD_ON]

# The robot starts at (0, 2): this obstacle overlaps it, so every run of it fails.
STARTS_IN_COLLISION = {
    **_leapo.scenario_dict("circle"),
    "name": "starts_in_collision",
    "obstacles": [{"start": [0.5, 2.0], "motion": {"kind": "constant", "velocity": [1.0, 0.0]}}],
}


def without_timings(value):
    """A copy of a batch result, summary or metrics dict without the `plan_ms` entries."""
    if isinstance(value, dict):
        return {k: without_timings(v) for k, v in value.items() if k != "plan_ms"}
    if isinstance(value, list):
        return [without_timings(v) for v in value]
    return value


def plain(value) -> bool:
    """Whether `value` is built of dicts, lists, str, int, float, bool and None only."""
    if isinstance(value, dict):
        return all(isinstance(k, str) and plain(v) for k, v in value.items())
    if isinstance(value, list):
        return all(plain(v) for v in value)
    return value is None or isinstance(value, (str, int, float, bool))


@pytest.fixture(scope="module")
def on_threads():
    return leapo.batch(SCENARIOS, seeds=SEEDS)


def test_summaries_are_what_the_command_line_prints(on_threads, leapo_sim, tmp_path, to_toml):
    path = tmp_path / "head_on_copy.toml"
    path.write_text(to_toml(HEAD_ON))
    cli = leapo_sim("batch", "--scenario", f"circle,{path}", "--seeds", str(SEEDS), "--json")
    assert set(on_threads["scenarios"]) == set(cli["scenarios"]) == {"circle", "head_on_copy"}
    for name, summary in on_threads["scenarios"].items():
        # Bit-identical runs summarised by the same Rust code: exact equality.
        assert without_timings(summary) == without_timings(cli["scenarios"][name]), name
        assert summary["runs"] == SEEDS
        assert set(summary["plan_ms"]) == {"median", "p99", "max"}
        assert 0 < summary["plan_ms"]["median"] <= summary["plan_ms"]["max"]


def test_runs_are_listed_in_scenario_and_seed_order_with_their_metrics(on_threads):
    runs = on_threads["runs"]
    assert [(r["scenario"], r["seed"]) for r in runs] == [
        (name, seed) for name in ("circle", "head_on_copy") for seed in range(SEEDS)
    ]
    assert all(set(r) == {"scenario", "seed", "metrics"} for r in runs)
    one = leapo.simulate("circle", seed=2, planner={"scp": {"time_budget_ms": 1e9}})
    assert without_timings(runs[2]["metrics"]) == without_timings(one.metrics)


def test_processes_give_the_same_answer(on_threads):
    with ProcessPoolExecutor(2, mp_context=multiprocessing.get_context("spawn")) as pool:
        on_processes = leapo.batch(SCENARIOS, seeds=SEEDS, executor=pool)
    assert without_timings(on_processes) == without_timings(on_threads)


def test_a_local_dask_cluster_gives_the_same_answer(on_threads):
    distributed = pytest.importorskip(
        "distributed",
        reason="dask.distributed is not installed (scripts/test-all.sh installs it): "
        "the cluster test did not run",
    )
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
        dashboard_address=None,
    ) as cluster, distributed.Client(cluster) as client:
        worker_pids = set(client.run(os.getpid).values())
        assert len(worker_pids) == 2 and os.getpid() not in worker_pids
        with distributed.get_task_stream(client) as tasks:
            on_cluster = leapo.batch(SCENARIOS, seeds=SEEDS, executor=client.get_executor())
    ran = [t for t in tasks.data if t["key"].startswith("run_unit")]
    assert len(ran) == len(SCENARIOS) * SEEDS, "every run is a task on the cluster"
    assert without_timings(on_cluster) == without_timings(on_threads)


def test_a_bad_scenario_fails_its_own_runs_only(on_threads):
    unreadable = {"name": "unreadable", "steps": 70}
    result = leapo.batch(
        ["circle", STARTS_IN_COLLISION, unreadable, HEAD_ON], seeds=SEEDS
    )
    by_scenario = {}
    for run in result["runs"]:
        by_scenario.setdefault(run["scenario"], []).append(run)
    assert [r["seed"] for r in by_scenario["starts_in_collision"]] == list(range(SEEDS))
    for run in by_scenario["starts_in_collision"]:
        assert set(run) == {"scenario", "seed", "error"}
        assert run["error"].startswith("InvalidInputError: ")
        assert "overlaps the robot at the start" in run["error"]
    for run in by_scenario["unreadable"]:
        assert run["error"].startswith("InvalidInputError: ")
        assert "scenario dict is not a valid scenario" in run["error"]
    assert len(by_scenario["unreadable"]) == SEEDS
    # The good scenarios are complete and unchanged; the bad ones have no summary.
    assert set(result["scenarios"]) == {"circle", "head_on_copy"}
    assert without_timings(result["scenarios"]) == without_timings(on_threads["scenarios"])
    good = [r for r in result["runs"] if "metrics" in r]
    assert without_timings(good) == without_timings(on_threads["runs"])


def test_a_task_the_executor_loses_is_that_runs_error():
    class LosesSeedOne(ThreadPoolExecutor):
        """An executor whose task for seed 1 is lost, as with a worker that died."""

        def submit(self, fn, unit):
            if unit["seed"] == 1:
                lost = Future()
                lost.set_exception(ConnectionError("worker lost"))
                return lost
            return super().submit(fn, unit)

    with LosesSeedOne(2) as pool:
        result = leapo.batch(["circle"], seeds=3, executor=pool, predictor="cv")
    assert [set(r) for r in result["runs"]] == [
        {"scenario", "seed", "metrics"}, {"scenario", "seed", "error"},
        {"scenario", "seed", "metrics"},
    ]
    assert result["runs"][1]["error"] == "ConnectionError: worker lost"
    assert result["scenarios"]["circle"]["runs"] == 2
    assert result["scenarios"]["circle"]["collision_seeds"] == []


def test_work_units_are_plain_data_and_pickle():
    unit = {
        "scenario": _leapo.scenario_dict("two"),
        "seed": 3,
        "settings": _batch._settings("cv", "reference", 6, {"confidence": 0.9}),
    }
    assert plain(unit)
    assert pickle.loads(pickle.dumps(unit)) == unit
    done = _batch.run_unit(unit)
    assert plain(done) and set(done) == {"scenario", "seed", "metrics", "outcome"}
    assert pickle.loads(pickle.dumps(done)) == done
    assert (done["scenario"], done["seed"]) == ("two", 3)
    # The unit runs exactly the simulate call its settings say.
    direct = leapo.simulate("two", seed=3, **unit["settings"])
    assert without_timings(done["metrics"]) == without_timings(direct.metrics)
    assert direct.horizon == 6


def test_the_planner_budget_is_lifted_unless_given():
    assert _batch._settings("gru", "default", 8, {})["planner"]["scp"]["time_budget_ms"] == 1e9
    reference = _batch._settings("gru", "reference", 8, {})["planner"]
    assert reference["scp"]["time_budget_ms"] == 1e9
    assert reference == {**leapo.Planner.reference().settings, "scp": reference["scp"]}
    own = {"scp": {"time_budget_ms": 20.0, "max_iterations": 5}}
    assert _batch._settings("gru", own, 8, {})["planner"] == own
    partial = _batch._settings("gru", {"scp": {"max_iterations": 5}}, 8, {})["planner"]
    assert partial == {"scp": {"max_iterations": 5, "time_budget_ms": 1e9}}


def test_a_scenario_without_obstacles_has_infinite_clearance():
    empty = {**_leapo.scenario_dict("circle"), "name": "empty", "obstacles": []}
    result = leapo.batch([empty], seeds=2, predictor="cv")
    summary = result["scenarios"]["empty"]
    # As in the command line's JSON, where infinity is written null.
    assert summary["min_clearance"] is None and summary["collision_runs"] == 0
    assert all(r["metrics"]["min_clearance"] is None for r in result["runs"])


def test_confidence_reaches_every_run():
    low = leapo.batch(["circle"], seeds=1, predictor="cv", confidence=0.5)
    high = leapo.batch(["circle"], seeds=1, predictor="cv", confidence=0.99)
    one = leapo.simulate("circle", predictor="cv", confidence=0.5,
                         planner={"scp": {"time_budget_ms": 1e9}})
    assert without_timings(low["runs"][0]["metrics"]) == without_timings(one.metrics)
    assert without_timings(low["runs"]) != without_timings(high["runs"])


@pytest.mark.parametrize(
    "call, error, message",
    [
        (lambda: leapo.batch(["circle"], seeds=0), leapo.InvalidInputError, "seeds"),
        (lambda: leapo.batch(["circle"], seeds=1.5), leapo.InvalidInputError, "seeds"),
        (lambda: leapo.batch("circle"), TypeError, "list"),
        (lambda: leapo.batch(["circle"], executor=object()), TypeError, "Executor"),
        (lambda: leapo.batch(["circle"], confidnce=0.9), leapo.InvalidInputError, "confidnce"),
        (lambda: leapo.batch(["circle"], mcap="x.mcap"), leapo.InvalidInputError, "mcap"),
        (lambda: leapo.batch(["circle"], planner="fast"), leapo.InvalidInputError, "planner"),
        (lambda: leapo.batch(["circle", "circle"]), leapo.InvalidInputError, "circle"),
    ],
)
def test_bad_arguments_fail_the_call(call, error, message):
    with pytest.raises(error, match=message):
        call()


def test_a_bad_setting_value_is_every_runs_error():
    result = leapo.batch(["circle"], seeds=2, confidence=1.5)
    assert result["scenarios"] == {}
    assert all("must lie in (0, 1)" in r["error"] for r in result["runs"])
    assert len(result["runs"]) == 2


def test_the_given_scenarios_are_not_modified():
    given = copy.deepcopy(HEAD_ON)
    leapo.batch([given], seeds=1, predictor="cv")
    assert given == HEAD_ON
