"""The public names of the package and their stub."""

import subprocess
import sys
from pathlib import Path

import pytest

import leapo

PUBLIC = {
    "InvalidInputError", "LeapoError", "SolverError",
    "Obstacle", "ObstaclePredictor", "Plan", "Planner", "Prediction", "SimulationResult",
    "Navigator", "TrackedObject", "Decision",
    "batch", "crowd", "predict_eval", "scenarios", "simulate", "__version__",
}


def test_every_public_name_is_exported():
    assert set(leapo.__all__) == PUBLIC
    for name in PUBLIC:
        assert hasattr(leapo, name), name


def test_exception_hierarchy():
    assert issubclass(leapo.InvalidInputError, leapo.LeapoError)
    assert issubclass(leapo.InvalidInputError, ValueError)
    assert issubclass(leapo.SolverError, leapo.LeapoError)
    assert not issubclass(leapo.SolverError, ValueError)


def test_classes_live_in_leapo():
    for name in ("Obstacle", "ObstaclePredictor", "Plan", "Planner", "Prediction", "SimulationResult"):
        assert getattr(leapo, name).__module__ == "leapo", name


def test_version():
    assert isinstance(leapo.__version__, str) and leapo.__version__.count(".") == 2


def test_package_is_typed():
    assert (Path(leapo.__file__).parent / "py.typed").exists()
    assert (Path(leapo.__file__).parent / "_leapo.pyi").exists()


def test_stub_matches_the_module(tmp_path):
    """`python -m mypy.stubtest` against the installed package: every name, signature and
    default in `_leapo.pyi` agrees with the extension module (and nothing is missing)."""
    try:
        import mypy  # noqa: F401
    except ImportError:
        pytest.fail("mypy is needed for the stub check: pip install mypy", pytrace=False)
    out = subprocess.run(
        [sys.executable, "-m", "mypy.stubtest", "leapo", "--concise"],
        capture_output=True, text=True, cwd=tmp_path,
    )
    assert out.returncode == 0, f"stubtest found mismatches:\n{out.stdout}\n{out.stderr}"
