"""leapo: learned, uncertainty-aware obstacle prediction and chance-constrained planning.

The LEAP-O method, implemented in Rust (``leapo-core``) and exposed here with numpy arrays.
"""

from ._batch import batch
from ._crowd import crowd
from ._leapo import (
    Decision,
    InvalidInputError,
    LeapoError,
    Navigator,
    Obstacle,
    ObstaclePredictor,
    Plan,
    Planner,
    Prediction,
    SimulationResult,
    SolverError,
    TrackedObject,
    __version__,
    predict_eval,
    scenarios,
    simulate,
)

__all__ = [
    "Decision",
    "InvalidInputError",
    "LeapoError",
    "Navigator",
    "Obstacle",
    "ObstaclePredictor",
    "Plan",
    "Planner",
    "Prediction",
    "SimulationResult",
    "SolverError",
    "TrackedObject",
    "__version__",
    "batch",
    "crowd",
    "predict_eval",
    "scenarios",
    "simulate",
]
