"""`leapo.batch`: Monte-Carlo sweeps over scenarios and seeds on any `concurrent.futures.Executor`.

A sweep is cut into work units, one per (scenario, seed): a plain dict in (the scenario's fields,
the seed, the `simulate` settings) and a plain dict out (the run's metrics and its contribution to
the summary, or the run's error). Units pickle cleanly, so an executor may run them in threads,
in processes or on the workers of a cluster (Dask's `Client.get_executor()`); the summaries are
computed afterwards by the Rust code behind `leapo-sim batch --json`.
"""

from __future__ import annotations

import copy
import inspect
import os
from concurrent.futures import Executor, ThreadPoolExecutor
from typing import Any, Mapping, Optional, Sequence, Union

from . import _leapo
from ._leapo import InvalidInputError

# The planner's real-time budget stops a plan at a wall time, which makes a run depend on the
# machine's load; sweeps lift it, as `leapo-sim batch` does, unless the caller sets one.
# (A JSON-like settings dict cannot hold infinity; 10^9 ms is never reached.)
_NO_BUDGET_MS = 1e9

_PRESETS = ("default", "reference")


def run_unit(unit: Mapping[str, Any]) -> dict[str, Any]:
    """Runs one work unit: `{"scenario": dict, "seed": int, "settings": dict}` in,
    `{"scenario": name, "seed": seed, "metrics": dict, "outcome": dict}` out, or
    `{"scenario": name, "seed": seed, "error": "ErrorClass: message"}` if the run failed.

    Module-level so that executors pickle it by reference (workers import `leapo`)."""
    import leapo  # the package's public simulate, whatever implements it

    scenario, seed = unit["scenario"], unit["seed"]
    done: dict[str, Any] = {"scenario": scenario["name"], "seed": seed}
    try:
        result = leapo.simulate(scenario, seed=seed, **unit["settings"])
        done["metrics"] = result.metrics
        done["outcome"] = _leapo.run_outcome(result)
    except Exception as e:  # noqa: BLE001 - a run's failure is its result; the sweep goes on
        done["error"] = _error_text(e)
    return done


def batch(
    scenarios: Sequence[Union[str, "os.PathLike[str]", Mapping[str, Any]]],
    seeds: int = 100,
    predictor: str = "lds",
    planner: Union[str, Mapping[str, Any]] = "default",
    horizon: int = 8,
    executor: Optional[Executor] = None,
    **simulate_options: Any,
) -> dict[str, Any]:
    """Runs seeds 0..seeds-1 of every scenario in closed loop, one `simulate` call per run, on
    `executor` (default: a thread pool of one thread per core; `simulate` releases the GIL).

    `scenarios` are built-in names, TOML paths or dicts (read here, then sent to the workers as
    dicts); `simulate_options` are further `simulate` arguments (`recovery`, `confidence`,
    `rk4_substeps`, `calibration`). The planner's real-time budget is lifted unless `planner` is a dict that
    sets `scp.time_budget_ms`, so a run's result depends only on its inputs and seed, wherever
    it runs.

    Returns `{"scenarios": {name: summary}, "runs": [...]}`: the summary is the object
    `leapo-sim batch --json` prints for the scenario (over its runs that did not fail), and
    `runs` has one dict per run in (scenario, seed) order with `scenario`, `seed` and either
    `metrics` (as `SimulationResult.metrics`) or `error` (the exception's class and message).
    A run that fails, or a scenario that cannot be read, costs only its own runs.

    Raises `InvalidInputError` for a bad `seeds`, an unknown or per-run option (`mcap`), an
    unknown planner preset or two scenarios with the same name, and `TypeError` for a
    `scenarios` that is not a list or an `executor` that is not an `Executor`.
    """
    if isinstance(scenarios, (str, bytes, os.PathLike, Mapping)) or not isinstance(
        scenarios, Sequence
    ):
        raise TypeError(
            f"scenarios must be a list of names, TOML paths or dicts, got {type(scenarios).__name__}"
        )
    if isinstance(seeds, bool) or not isinstance(seeds, int) or seeds < 1:
        raise InvalidInputError(f"seeds must be an integer >= 1, got {seeds!r}")
    if executor is not None and not isinstance(executor, Executor):
        raise TypeError(
            f"executor must be a concurrent.futures.Executor, got {type(executor).__name__}"
        )
    settings = _settings(predictor, planner, horizon, simulate_options)

    runs: list[Optional[dict[str, Any]]] = []
    units: list[tuple[int, dict[str, Any]]] = []
    names: set[str] = set()
    for i, given in enumerate(scenarios):
        try:
            scenario = _leapo.scenario_dict(given)
        except Exception as e:  # noqa: BLE001 - an unreadable scenario fails its own runs only
            name = _label(given, i)
            runs += [{"scenario": name, "seed": s, "error": _error_text(e)} for s in range(seeds)]
        else:
            name = scenario["name"]
            for seed in range(seeds):
                units.append((len(runs), {"scenario": scenario, "seed": seed, "settings": settings}))
                runs.append(None)
        if name in names:
            raise InvalidInputError(f"two scenarios are named {name!r}; names must be unique")
        names.add(name)

    if executor is None:
        with ThreadPoolExecutor(max_workers=os.cpu_count() or 1) as pool:
            _run_all(pool, units, runs)
    else:
        _run_all(executor, units, runs)

    outcomes: dict[str, list[dict[str, Any]]] = {}
    for run in runs:
        assert run is not None  # every slot was filled by _run_all
        outcome = run.pop("outcome", None)
        if outcome is not None:
            outcomes.setdefault(run["scenario"], []).append(outcome)
    return {
        "scenarios": {name: _leapo.summarise(o) for name, o in outcomes.items()},
        "runs": runs,
    }


def _run_all(
    executor: Executor,
    units: list[tuple[int, dict[str, Any]]],
    runs: list[Optional[dict[str, Any]]],
) -> None:
    """Fills `runs[slot]` with each unit's result; a unit the executor itself loses (a crashed
    worker, a lost connection) becomes that run's error."""
    futures = [(slot, unit, executor.submit(run_unit, unit)) for slot, unit in units]
    for slot, unit, future in futures:
        try:
            runs[slot] = future.result()
        except Exception as e:  # noqa: BLE001 - the executor's failure is this run's error
            runs[slot] = {
                "scenario": unit["scenario"]["name"],
                "seed": unit["seed"],
                "error": _error_text(e),
            }


def _settings(
    predictor: str,
    planner: Union[str, Mapping[str, Any]],
    horizon: int,
    options: Mapping[str, Any],
) -> dict[str, Any]:
    """The keyword arguments of every run's `simulate` call, checked for names here (a typo
    should fail the call, not every run) and with the planner's budget lifted."""
    import leapo

    if "mcap" in options:
        raise InvalidInputError("mcap is per run; batch cannot write one log for every run")
    settings = {"predictor": predictor, "planner": _planner_settings(planner),
                "horizon": horizon, **options}
    try:
        inspect.signature(leapo.simulate).bind(None, seed=0, **settings)
    except TypeError as e:
        raise InvalidInputError(f"not an option of simulate: {e}") from None
    except ValueError:
        pass  # no signature to check against; simulate itself will say
    return settings


def _planner_settings(planner: Union[str, Mapping[str, Any]]) -> Any:
    """`planner` as a settings dict with no real-time budget unless it sets one."""
    if isinstance(planner, str):
        if planner not in _PRESETS:
            raise InvalidInputError(
                f'planner must be "default", "reference" or a dict of planner settings, '
                f"got {planner!r}"
            )
        preset = _leapo.Planner() if planner == "default" else _leapo.Planner.reference()
        settings = preset.settings
    elif isinstance(planner, Mapping):
        settings = copy.deepcopy(dict(planner))
        if "time_budget_ms" in (settings.get("scp") or {}):
            return settings
    else:
        return planner  # simulate names the wrong type
    settings["scp"] = {**(settings.get("scp") or {}), "time_budget_ms": _NO_BUDGET_MS}
    return settings


def _label(scenario: Any, index: int) -> str:
    """A name for a scenario that could not be read."""
    name = scenario.get("name") if isinstance(scenario, Mapping) else None
    if isinstance(name, str):
        return name
    if isinstance(scenario, (str, os.PathLike)):
        return str(os.fspath(scenario))
    return f"scenarios[{index}]"


def _error_text(e: BaseException) -> str:
    return f"{type(e).__name__}: {e}"
