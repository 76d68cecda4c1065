"""leapo: learned, uncertainty-aware obstacle prediction and chance-constrained planning.

The LEAP-O method, implemented in Rust (``leapo-core``) and exposed here with numpy arrays.
"""

from ._errors import InvalidInputError, LeapoError, SolverError
from ._leapo import Obstacle, ObstaclePredictor, Plan, Planner, Prediction, __version__

__all__ = [
    "InvalidInputError",
    "LeapoError",
    "Obstacle",
    "ObstaclePredictor",
    "Plan",
    "Planner",
    "Prediction",
    "SolverError",
    "__version__",
]
