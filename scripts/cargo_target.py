"""Where cargo puts the release `leapo-sim` binary, honouring CARGO_TARGET_DIR and cargo's own
configuration (it asks `cargo metadata`); $LEAPO_SIM_BIN overrides it."""

import json
import os
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def target_directory() -> Path:
    """cargo's target directory for this workspace (./target if cargo cannot be asked)."""
    try:
        out = subprocess.run(
            ["cargo", "metadata", "--format-version", "1", "--no-deps"],
            cwd=ROOT, capture_output=True, text=True, check=True,
        )
        return Path(json.loads(out.stdout)["target_directory"])
    except (OSError, subprocess.CalledProcessError, ValueError, KeyError):
        return ROOT / "target"


def sim_binary() -> Path:
    """The release `leapo-sim` binary: $LEAPO_SIM_BIN, else <target>/release/leapo-sim."""
    if "LEAPO_SIM_BIN" in os.environ:
        return Path(os.environ["LEAPO_SIM_BIN"])
    return target_directory() / "release" / "leapo-sim"
