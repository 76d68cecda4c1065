"""`leapo.crowd`: the episodes of `leapo-sim crowd` on any `concurrent.futures.Executor`.

A crowd run is cut into work units, one per (predictor, episode): a plain dict in (the input,
the episode's index, the predictor, the seed, the horizon, γ, the settings and the people's
options) and a plain
dict out (the episode's measures, or its error). Units pickle cleanly, so an executor may run them
in threads, in processes or on the workers of a cluster (Dask's `Client.get_executor()`; the input
file must then be readable on the workers); the summaries are made afterwards by the Rust code
behind `leapo-sim crowd --json`.
"""

from __future__ import annotations

import os
from concurrent.futures import Executor, ThreadPoolExecutor
from typing import Any, Mapping, Optional, Sequence, Union

from . import _leapo
from ._leapo import InvalidInputError


def run_crowd_unit(unit: Mapping[str, Any]) -> dict[str, Any]:
    """Runs one work unit: `{"input", "episode", "predictor", "seed", "horizon", "confidence",
    "settings", "people", "robot_visible"}` in, `{"predictor", "episode", "scene", "metrics"}` out, or
    `{"predictor", "episode", "error": "ErrorClass: message"}` if the episode failed.

    Module-level so that executors pickle it by reference (workers import `leapo`)."""
    done: dict[str, Any] = {"predictor": unit["predictor"], "episode": unit["episode"]}
    try:
        done.update(_leapo.crowd_episode(dict(unit)))
    except Exception as e:  # noqa: BLE001 - an episode's failure is its result
        done["error"] = f"{type(e).__name__}: {e}"
    return done


def crowd(
    input: Union[str, "os.PathLike[str]"],
    episodes: int = 50,
    predictor: Union[str, Sequence[str]] = "lds",
    seed: int = 0,
    horizon: Optional[int] = None,
    confidence: Optional[float] = None,
    settings: Optional[Mapping[str, Any]] = None,
    people: Optional[str] = None,
    robot_visible: Optional[bool] = None,
    executor: Optional[Executor] = None,
) -> list[dict[str, Any]]:
    """Runs `leapo-sim crowd --input INPUT --json` with the same options: episodes 0..episodes-1
    of a recording, a crowd scenario TOML file or `"circle_crossing"`, for every predictor (a
    name, comma-separated names or a list), on `executor` (default: a thread pool of one thread
    per core; episodes release the GIL). `settings` is a dict of `NavigatorSettings` fields, as
    `leapo-sim crowd --settings FILE` reads them from a file (`leapo.simulate`'s `settings=`),
    over the scenario robot's; `horizon` (default 8) and `confidence` (γ, default 0.95) win over
    it. `people` is `"replay"` or `"orca"` (default: replay for
    a recording); `robot_visible` is `True` (`--robot-visible`), `False` (`--robot-invisible`)
    or `None` (the scenario's default).

    Returns one dict per predictor, in order: the object `leapo-sim crowd --json` prints, but for
    `plan_ms` (the planner's wall times stay on the workers).

    Raises `InvalidInputError` for a bad option or the first episode that failed (its class and
    message, naming a bad setting by its path), and `TypeError` for an `executor` that is not an
    `Executor` or `settings` that is not a mapping.
    """
    if isinstance(episodes, bool) or not isinstance(episodes, int) or episodes < 1:
        raise InvalidInputError(f"episodes must be an integer >= 1, got {episodes!r}")
    if executor is not None and not isinstance(executor, Executor):
        raise TypeError(
            f"executor must be a concurrent.futures.Executor, got {type(executor).__name__}"
        )
    if settings is not None and not isinstance(settings, Mapping):
        raise TypeError(f"settings must be a mapping, got {type(settings).__name__}")
    names = predictor.split(",") if isinstance(predictor, str) else list(predictor)
    units = [
        {"input": os.fspath(input), "episode": e, "predictor": name, "seed": seed,
         "horizon": horizon, "confidence": confidence,
         "settings": None if settings is None else dict(settings),
         "people": people, "robot_visible": robot_visible}
        for name in names
        for e in range(episodes)
    ]
    if executor is None:
        with ThreadPoolExecutor(max_workers=os.cpu_count() or 1) as pool:
            done = list(pool.map(run_crowd_unit, units))
    else:
        done = [f.result() for f in [executor.submit(run_crowd_unit, u) for u in units]]
    for d in done:
        if "error" in d:
            raise InvalidInputError(f"{d['predictor']} episode {d['episode']}: {d['error']}")
    reports = []
    for name in names:
        mine = [d for d in done if d["predictor"] == name]
        reports.append(_leapo.crowd_summary(mine[0]["scene"], name,
                                            [d["metrics"] for d in mine]))
    return reports
