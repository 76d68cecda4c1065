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
