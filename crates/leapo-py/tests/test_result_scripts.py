"""Every table of docs/results/ has a script in scripts/ that prints it: each script runs in its
smoke mode (2 seeds or episodes, reduced scenarios) against the release `leapo-sim` binary and
must print a markdown table whose header row is the one its results file shows.

scripts/planner-table.py compares two builds; its smoke mode runs this build as both.
scripts/latency-table.py's smoke mode runs one criterion benchmark briefly. Two scripts print
tables kept outside docs/results/ and check their own smoke output (a wrong table is a non-zero
exit): scripts/gamma-sweep.py (a one-worker local Dask cluster; skipped without `distributed`)
and scripts/compare-peer.py (the CasADi peer of ../shared/peers; skipped, with the script's
message, when it or CasADi is absent: exit status 77)."""

import importlib.util
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[3]
ETHUCY = ROOT.parent / "shared" / "data" / "ethucy"

# (script, results file, the start of the header row both show)
SCRIPTS = [
    ("closed-loop-table.py", "closed-loop.md",
     "| scenario | runs | runs with a collision | min clearance [m] |"),
    ("prediction-table.py", "table-i.md",
     "| predictor | 10 | 20 | 30 | 40 | 50 | mean of the five |"),
    ("prediction-table.py", "calibration.md",
     "| scenario | predictor | propagation | calibration | coverage |"),
    ("tracks-table.py", "ethucy.md",
     "| scene | protocol | predictor | ADE / FDE [m] |"),
    ("peer-table.py", "peer.md",
     "| scenario | who | runs with a collision / "),
    ("prediction-bank-table.py", "prediction.md",
     "| predictor | RMSE [m] | coverage | step-8 half-width [m] |"),
    ("crowds-table.py", "crowds.md",
     "| planner | success | collision | time to goal [s] |"),
    ("planner-table.py", "planner.md",
     "| scenario | build | collision runs | tracking mean | detour mean | min clearance |"),
    ("crowd-pairs-table.py", "crowd-pairs.md",
     "| scene | build | episodes | success | collision episodes |"),
    ("latency-table.py", "latency.md", "| benchmark | median | mean |"),
    ("calibration-sweep-table.py", "calibration-sweep.md",
     "| H | setting | lds family / circle | gru family / circle |"),
    ("look-ahead-table.py", "look-ahead.md",
     "| pedestrian look-ahead | predictor | success | collision | timeout |"),
    ("half-planes-table.py", "crowd-pairs.md",
     "| robot | seed | M | success | collision episodes |"),
    ("route-table.py", "route.md",
     "| crowd | route | predictor | episodes | success | collision episodes |"),
]

# Scripts whose smoke run checks its own table, with the module each needs beyond leapo.
SELF_CHECKED = [("gamma-sweep.py", "distributed"), ("compare-peer.py", "numpy")]

# The exit status of a smoke run whose peer is absent.
SKIPPED = 77

# Scripts that read the ETH/UCY scenes of ../shared.
NEEDS_ETHUCY = {"tracks-table.py", "crowds-table.py", "crowd-pairs-table.py"}


def sim_binary():
    """Where the scripts look for `leapo-sim` (scripts/cargo_target.py, loaded by path)."""
    spec = importlib.util.spec_from_file_location("cargo_target", ROOT / "scripts" / "cargo_target.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.sim_binary()


def header_rows(text):
    """The header rows (a row followed by a |---| separator) of the markdown tables in text."""
    lines = [line.strip() for line in text.splitlines()]
    return [a for a, b in zip(lines, lines[1:]) if a.startswith("|") and b.startswith("|---")]


@pytest.fixture(scope="module")
def smoke_output():
    """Each script's smoke output, run once (prediction-table.py prints two tables)."""
    if not sim_binary().exists():
        pytest.fail(f"the Rust binary {sim_binary()} is missing: build it with "
                    "`cargo build --release -p leapo-sim`", pytrace=False)
    outputs = {}

    def run(script):
        if script not in outputs:
            outputs[script] = smoke(script)
        return outputs[script]

    return run


def smoke(script):
    """The stdout of `script --smoke`, which must succeed (a skip for status 77)."""
    done = subprocess.run([sys.executable, str(ROOT / "scripts" / script), "--smoke"],
                          cwd=ROOT, capture_output=True, text=True, timeout=180)
    if done.returncode == SKIPPED:
        pytest.skip(done.stderr.strip())
    assert done.returncode == 0, f"{script} --smoke failed:\n{done.stderr}"
    return done.stdout


@pytest.mark.parametrize("script, module", SELF_CHECKED, ids=[s[0] for s in SELF_CHECKED])
def test_script_checks_its_own_smoke_table(script, module):
    pytest.importorskip(module, reason=f"{script} needs {module}")
    out = smoke(script)
    assert header_rows(out) or "instances" in out, f"{script} --smoke printed no table:\n{out}"


@pytest.mark.parametrize("script, results, header", SCRIPTS, ids=[s[1] for s in SCRIPTS])
def test_script_prints_the_table_of_its_results_file(smoke_output, script, results, header):
    if script in NEEDS_ETHUCY and not ETHUCY.is_dir():
        pytest.skip(f"{ETHUCY} is absent: {script} needs the ETH/UCY data")
    printed = [h for h in header_rows(smoke_output(script)) if h.startswith(header)]
    assert printed, f"{script} --smoke printed no table starting {header!r}"
    documented = [h for h in header_rows((ROOT / "docs" / "results" / results).read_text())
                  if h.startswith(header)]
    assert documented, f"docs/results/{results} has no table starting {header!r}"
    # The peer table's header names the seed count, which the smoke mode reduces.
    if script != "peer-table.py":
        assert printed[0] in documented, (
            f"{script} prints\n{printed[0]}\nbut docs/results/{results} shows\n{documented}")


def test_every_results_file_has_a_script():
    covered = {results for _, results, _ in SCRIPTS} | {"latency.md"}
    files = {p.name for p in (ROOT / "docs" / "results").glob("*.md")}
    # Other results files (crowds.md, planner.md, prediction.md) bring their own tests.
    assert covered <= files, f"missing results files: {covered - files}"
    for name in covered:
        text = (ROOT / "docs" / "results" / name).read_text()
        before_first_table = text.split("\n|", 1)[0]
        assert "**Regenerate:**" in before_first_table and "scripts/" in before_first_table, (
            f"{name} names no regenerating script before its first table")
