"""Shared helpers of the leapo tests: the Rust command line for agreement tests."""

import importlib.util
import json
import subprocess
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[3]


def _cargo_target():
    """scripts/cargo_target.py (where cargo puts the binary), loaded by path."""
    spec = importlib.util.spec_from_file_location("cargo_target", ROOT / "scripts" / "cargo_target.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def sim_binary() -> Path:
    """The release `leapo-sim` binary: $LEAPO_SIM_BIN, else <cargo's target dir>/release/leapo-sim
    (CARGO_TARGET_DIR and cargo's configuration honoured: cargo metadata is asked)."""
    return _cargo_target().sim_binary()


@pytest.fixture(scope="session")
def leapo_sim():
    """Runs the Rust CLI with the given arguments and returns its stdout parsed as JSON."""
    binary = sim_binary()
    if not binary.exists():
        pytest.fail(
            f"the Rust binary {binary} is missing: these tests compare Python with it; build it "
            "with `cargo build --release -p leapo-sim` (scripts/test-all.sh does) or set "
            "LEAPO_SIM_BIN",
            pytrace=False,
        )

    def run(*args: str):
        out = subprocess.run([str(binary), *args], check=True, capture_output=True, text=True)
        return json.loads(out.stdout) if out.stdout.strip() else None

    return run


@pytest.fixture(scope="session")
def to_toml():
    """A scenario dict (flat fields, inline tables, [[obstacles]]) as TOML text."""
    return scenario_toml


def scenario_toml(s) -> str:
    """A scenario dict of the CIRCLE form as TOML text (enough for these tests)."""

    def value(v):
        if isinstance(v, dict):
            return "{ " + ", ".join(f"{k} = {value(x)}" for k, x in v.items()) + " }"
        if isinstance(v, (list, tuple, np.ndarray)):
            return "[" + ", ".join(value(x) for x in v) + "]"
        if isinstance(v, str):
            return f'"{v}"'
        return repr(float(v)) if isinstance(v, float) else str(v)

    lines = [f"{k} = {value(v)}" for k, v in s.items() if k != "obstacles"]
    for o in s["obstacles"]:
        lines.append("[[obstacles]]")
        lines += [f"{k} = {value(v)}" for k, v in o.items()]
    return "\n".join(lines) + "\n"
