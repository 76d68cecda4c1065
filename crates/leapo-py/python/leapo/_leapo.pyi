from typing import Literal, Sequence, Union

import numpy as np
import numpy.typing as npt

__version__: str

_Position = Union[Sequence[float], npt.NDArray[np.float64]]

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

class ObstaclePredictor:
    """LEAP-O's online predictor of one obstacle (GP whose prior mean is a GRU)."""

    def __init__(
        self,
        horizon: int = 8,
        dt: float = 0.1,
        mean: Literal["gru", "constant"] = "gru",
        propagation: Literal["joint", "independent"] = "joint",
        confidence: float = 0.95,
        window: int = 60,
        gru_min_points: int = 9,
        seed: int = 0,
    ) -> None: ...
    def observe(self, time: float, position: _Position) -> None: ...
    def predict(self) -> Prediction: ...
    def reset(self) -> None: ...
    @property
    def n_observations(self) -> int: ...
    @property
    def horizon(self) -> int: ...

class Obstacle:
    """A predicted obstacle: per-step box centres and half-widths, grown by the disc radius."""

    def __init__(
        self,
        center: npt.NDArray[np.float64],
        half_widths: npt.NDArray[np.float64],
        radius: float = 2.0,
    ) -> None: ...
    @property
    def center(self) -> npt.NDArray[np.float64]: ...
    @property
    def half_widths(self) -> npt.NDArray[np.float64]: ...
    @property
    def radius(self) -> float: ...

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

class Planner:
    """The chance-constrained trajectory planner."""

    def __init__(self, horizon: int = 8, dt: float = 0.1) -> None: ...
    @staticmethod
    def reference(horizon: int = 8, dt: float = 0.1) -> Planner: ...
    def plan(
        self,
        state: _Position,
        reference: npt.NDArray[np.float64],
        obstacles: Sequence[Obstacle] = ...,
    ) -> Plan: ...
    def reset(self) -> None: ...
    @property
    def horizon(self) -> int: ...
