import os
from typing import Any, Literal, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt
from typing_extensions import Self, final

__all__ = [
    "__version__",
    "LeapoError",
    "InvalidInputError",
    "SolverError",
    "ObstaclePredictor",
    "Prediction",
    "Planner",
    "Obstacle",
    "Plan",
    "Navigator",
    "TrackedObject",
    "Decision",
    "SimulationResult",
    "simulate",
    "scenarios",
    "predict_eval",
    "scenario_dict",
    "run_outcome",
    "summarise",
    "crowd_episode",
    "crowd_summary",
]

__version__: str

class LeapoError(Exception):
    """Base class of every error leapo raises."""

class InvalidInputError(LeapoError, ValueError):
    """Bad input: wrong shape, NaN or infinite values, bad settings, unknown names."""

class SolverError(LeapoError):
    """A numerical failure inside leapo that is not the caller's input."""

_Position = Union[Sequence[float], npt.NDArray[np.float64]]
_Scenario = Union[str, "os.PathLike[str]", Mapping[str, Any]]
_PredictorName = Literal["lds", "gru", "gp", "cv", "ct", "bank", "oracle"]

@final
class Prediction:
    """An obstacle-centre prediction for steps 1..H; every array has shape (H, 2) or (H,)."""

    @property
    def times(self) -> npt.NDArray[np.float64]: ...
    @property
    def mean(self) -> npt.NDArray[np.float64]: ...
    @property
    def var(self) -> npt.NDArray[np.float64]: ...
    @property
    def half_widths(self) -> npt.NDArray[np.float64]: ...
    def __len__(self) -> int: ...

@final
class ObstaclePredictor:
    """LEAP-O's online predictor of one obstacle (GP whose prior mean is learned online:
    linear dynamics by default, or the GRU)."""

    def __new__(
        cls, settings: Optional[Mapping[str, Any]] = None, **overrides: Any
    ) -> Self:
        """The default ``PredictorSettings``, then ``settings`` (its fields, nested like its
        TOML), then each keyword argument, one top-level field (``horizon``, ``dt``, ``window``,
        ``gru_min_points``, ``mean``, ``propagation``, ``calibration``, a float
        ``confidence``, and ``seed``, the GRU's)."""
    def observe(self, time: float, position: _Position) -> None: ...
    def predict(self) -> Prediction: ...
    def reset(self) -> None: ...
    @property
    def n_observations(self) -> int: ...
    @property
    def horizon(self) -> int: ...

@final
class Obstacle:
    """A predicted obstacle: per-step box centres and half-widths, grown by the disc radius."""

    def __new__(
        cls,
        center: npt.NDArray[np.float64],
        half_widths: npt.NDArray[np.float64],
        radius: float = 2.0,
    ) -> Self: ...
    @property
    def center(self) -> npt.NDArray[np.float64]: ...
    @property
    def half_widths(self) -> npt.NDArray[np.float64]: ...
    @property
    def radius(self) -> float: ...

@final
class Plan:
    """A planned trajectory with its status."""

    @property
    def states(self) -> npt.NDArray[np.float64]: ...
    @property
    def inputs(self) -> npt.NDArray[np.float64]: ...
    @property
    def status(self) -> str: ...
    @property
    def ok(self) -> bool: ...
    @property
    def is_fallback(self) -> bool: ...
    @property
    def iterations(self) -> int: ...
    @property
    def solve_ms(self) -> float: ...
    @property
    def cost(self) -> float: ...
    @property
    def clearance(self) -> npt.NDArray[np.float64]: ...

@final
class Planner:
    """The chance-constrained trajectory planner."""

    def __new__(
        cls, settings: Optional[Mapping[str, Any]] = None, **overrides: Any
    ) -> Self:
        """The default planner; ``settings`` replaces some fields of the Rust ``PlannerConfig``
        (a dict nested like the planner TOML, e.g. ``{"scp": {"time_budget_ms": 100.0}}``),
        and each keyword argument one top-level field over that (``horizon=6``)."""
    @staticmethod
    def reference(
        settings: Optional[Mapping[str, Any]] = None, **overrides: Any
    ) -> Planner:
        """The NLP of the paper's public code (like for like with the Python peer)."""
    def plan(
        self,
        state: _Position,
        reference: npt.NDArray[np.float64],
        obstacles: Sequence[Obstacle] = ...,
    ) -> Plan: ...
    def reset(self) -> None: ...
    @property
    def horizon(self) -> int: ...
    @property
    def steps(self) -> int:
        """N: the plan's steps, and the points of a reference and of each obstacle's boxes."""
    @property
    def step_times(self) -> list[float]:
        """The times from now, s, of the plan's states, the reference's points and the boxes."""
    @property
    def settings(self) -> dict[str, Any]:
        """The planner's settings (the Rust ``PlannerConfig``) as a dict."""

@final
class TrackedObject:
    """One detected object: the perception's id, when it was observed (s, at or before the
    step's ``now``), its centre (x, y) and its disc radius."""

    def __new__(
        cls, id: int, time: float, position: _Position, radius: float = 2.0
    ) -> Self: ...
    @property
    def id(self) -> int: ...
    @property
    def time(self) -> float: ...
    @property
    def position(self) -> npt.NDArray[np.float64]: ...
    @property
    def radius(self) -> float: ...

@final
class Decision:
    """One period's decision of a Navigator."""

    @property
    def input(self) -> npt.NDArray[np.float64]:
        """The input to apply now, (steer, accel), shape (2,)."""
    @property
    def source(self) -> Literal["plan", "recovery", "fallback"]: ...
    @property
    def plan(self) -> Plan: ...
    @property
    def reference(self) -> npt.NDArray[np.float64]:
        """The reference r_1..r_N planned along, shape (N, 2)."""
    @property
    def obstacles(self) -> dict[int, Obstacle]:
        """What was avoided: track id -> its boxes at now + i dt, i = 1..H."""
    @property
    def predictor_failures(self) -> dict[int, str]:
        """Tracks whose model failed (id -> why), avoided as constant-velocity boxes."""

@final
class Navigator:
    """LEAP-O for a robot: one ``step`` per control period (tracks by id, re-timed
    predictions, failure policy, planner, recovery)."""

    def __new__(
        cls,
        settings: Optional[Mapping[str, Any]] = None,
        *,
        preset: Literal["car", "pedestrian"] = "car",
        predictor: Optional[Literal["lds", "gru", "gp", "cv", "ct", "bank"]] = None,
        confidence: Optional[float] = None,
        horizon: Optional[int] = None,
        dt: Optional[float] = None,
        recovery: Optional[bool] = None,
        forget_after: Optional[float] = None,
    ) -> Self:
        """The preset's settings (``car``: the paper's car among vehicles; ``pedestrian``: a
        pedestrian-sized robot among walkers), then ``settings`` (``NavigatorSettings``
        fields, nested like its TOML), then the keyword arguments."""
    @property
    def settings(self) -> dict[str, Any]:
        """The resolved ``NavigatorSettings``, in the shape ``settings=`` takes."""
    def step(
        self,
        now: float,
        state: _Position,
        reference: npt.NDArray[np.float64],
        objects: Sequence[TrackedObject] = ...,
    ) -> Decision:
        """Bad input raises InvalidInputError and changes nothing."""
    def step_to_goal(
        self,
        now: float,
        state: _Position,
        goal: _Position,
        speed: float,
        objects: Sequence[TrackedObject] = ...,
        *,
        path: Optional[npt.NDArray[np.float64]] = None,
    ) -> Decision:
        """One period towards ``goal`` at ``speed`` (through ``path`` when given): the
        reference is built every period, around the people in the way when ``route`` is on.
        Bad input raises InvalidInputError and changes nothing."""
    @property
    def tracked_ids(self) -> list[int]: ...
    @property
    def horizon(self) -> int: ...
    @property
    def steps(self) -> int:
        """N: the plan's steps, and the points of a reference."""
    @property
    def step_times(self) -> list[float]:
        """The times from now, s, of the plan's states and of a reference's points."""
    @property
    def dt(self) -> float: ...
    def reset(self) -> None: ...

@final
class SimulationResult:
    """One closed-loop run: T = periods + 1 steps (the last one only observed), M obstacles."""

    @property
    def metrics(self) -> dict[str, Any]:
        """The run's measures, as ``leapo-sim run --json`` prints them (non-finite numbers,
        e.g. ``min_clearance`` without obstacles, are None as in that JSON)."""
    @property
    def times(self) -> npt.NDArray[np.float64]:
        """Times t_k, shape (T,)."""
    @property
    def robot(self) -> npt.NDArray[np.float64]:
        """The robot's true states (x, y, theta, v), shape (T, 4)."""
    @property
    def reference(self) -> npt.NDArray[np.float64]:
        """The reference r(t_k), shape (T, 2)."""
    @property
    def inputs(self) -> npt.NDArray[np.float64]:
        """The inputs applied (steer, accel), shape (T - 1, 2)."""
    @property
    def recovery(self) -> npt.NDArray[np.bool_]:
        """Whether the recovery mode chose the input, per period, shape (T - 1,)."""
    @property
    def obstacles(self) -> npt.NDArray[np.float64]:
        """The obstacles' true centres, shape (M, T, 2)."""
    @property
    def clearance(self) -> npt.NDArray[np.float64]:
        """Exact signed clearance robot rectangle to each true disc, shape (M, T)."""
    @property
    def tracked(self) -> npt.NDArray[np.bool_]:
        """Whether each obstacle was within detection range, shape (M, T)."""
    @property
    def plans(self) -> list[Plan]:
        """The plan of every period (T - 1 of them)."""
    def predictions(self, obstacle: int) -> list[Optional[Prediction]]:
        """Obstacle ``obstacle``'s prediction at every step (None where not tracked), T entries."""
    def to_json(self) -> str:
        """The whole run record, as ``leapo-sim run --record FILE`` writes it."""
    @property
    def scenario(self) -> str: ...
    @property
    def seed(self) -> int: ...
    @property
    def predictor(self) -> str: ...
    @property
    def planner(self) -> str: ...
    @property
    def horizon(self) -> int: ...
    @property
    def dt(self) -> float: ...
    @property
    def run_interval(self) -> Tuple[float, float]:
        """When the Rust run started and ended (GIL released), seconds on a monotonic clock
        shared by every run of the process."""
    def __len__(self) -> int: ...

def scenarios() -> list[str]:
    """The names of the built-in scenarios."""

def simulate(
    scenario: _Scenario,
    seed: int = 0,
    predictor: Optional[_PredictorName] = None,
    planner: Union[Literal["default", "reference"], Mapping[str, Any]] = "default",
    horizon: Optional[int] = None,
    recovery: Optional[bool] = None,
    confidence: Optional[float] = None,
    rk4_substeps: int = 10,
    mcap: Optional[Union[str, "os.PathLike[str]"]] = None,
    calibration: Optional[Literal["miss_ratio", "miss_floor", "model"]] = None,
    settings: Optional[Mapping[str, Any]] = None,
) -> SimulationResult:
    """Runs ``scenario`` in closed loop, with the GIL released.

    The layers, each over the one before, as ``leapo-sim run``: the ``planner`` preset or
    dict, then ``settings`` (``NavigatorSettings`` fields, as ``run --settings FILE``), then
    each keyword argument given (defaults: ``lds``, H = 8, recovery on, γ = 0.95, the
    ``miss_ratio`` calibration).

    ``scenario`` is a built-in name (see ``scenarios()``), a path to a scenario TOML file (a str
    ending in ``.toml``, or any ``os.PathLike``), or a dict with the TOML file's fields.
    ``planner`` is a preset or a dict of the Rust ``PlannerConfig`` fields (missing ones
    default; ``horizon`` and ``dt`` are the run's). ``recovery=False`` applies the planner's
    first input whatever its status. ``calibration`` sizes the predictors' boxes, as
    ``leapo-sim run --calibration`` does.

    ``mcap``: a path to write the run's MCAP log to (Foxglove schemas, as ``leapo-sim run``
    writes); a file that cannot be written raises ``LeapoError``.

    Raises ``InvalidInputError`` for an unknown scenario, predictor or calibration name, a bad
    dict key or value, a horizon < 1, a negative seed, or a scenario that starts in a collision.
    """

def predict_eval(
    scenario: _Scenario,
    predictor: _PredictorName = "lds",
    seeds: int = 10,
    propagation: Literal["joint", "independent"] = "joint",
    confidence: float = 0.95,
    horizon: int = 8,
    calibration: Literal["miss_ratio", "miss_floor", "model"] = "miss_ratio",
) -> dict[str, Any]:
    """Prediction accuracy and calibration over seeds 0..seeds with the robot on its
    reference: the object ``leapo-sim predict-eval --json`` prints, as a dict (GIL released)."""

# The Rust side of ``leapo.batch`` (``leapo/_batch.py``); plain dicts in and out.
def scenario_dict(scenario: _Scenario) -> dict[str, Any]:
    """``scenario`` read and validated, as the dict of its fields."""

def run_outcome(result: SimulationResult) -> dict[str, Any]:
    """What the run ``result`` contributes to its scenario's summary."""

def summarise(outcomes: list[dict[str, Any]]) -> dict[str, Any]:
    """The summary of one scenario's run outcomes: what ``leapo-sim batch --json`` prints."""

def crowd_episode(unit: dict[str, Any]) -> dict[str, Any]:
    """One crowd episode from a work unit: ``{"scene": name, "metrics": dict}``."""

def crowd_summary(scene: str, predictor: str, metrics: list[dict[str, Any]]) -> dict[str, Any]:
    """The summary of one predictor's episodes: what ``leapo-sim crowd --json`` prints."""
