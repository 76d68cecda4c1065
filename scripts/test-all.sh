#!/usr/bin/env bash
# Every check and test of leapo: Rust formatting, lints, docs and tests, then the Python package
# built and installed into its own virtual environment (.venv-test) and tested with pytest.
# Needs only the Rust toolchain and Python >= 3.9 with venv and pip.
set -euo pipefail
cd "$(dirname "$0")/.."
export CARGO_TERM_COLOR=never
# The proptests draw from a fixed seed, so that a run can be repeated; scripts/proptest-random.sh
# runs them from fresh seeds with more cases (before a stop; a case it finds becomes a test).
export PROPTEST_RNG_SEED="${PROPTEST_RNG_SEED:-20261221}"
jobs="${CARGO_BUILD_JOBS:-2}"

echo "== cargo fmt"
cargo fmt --all -- --check
echo "== cargo clippy"
cargo clippy --workspace --all-targets -j "$jobs" -- -D warnings
echo "== cargo doc"
RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps -j "$jobs" --quiet
echo "== cargo test (release: the GRU, GP and solver tests want optimised code)"
cargo test --release -j "$jobs"
# The harness hides a passing test's output: say here which data-reading tests skipped.
if [ ! -d ../shared/data/ethucy ]; then
    echo "note: ../shared/data/ethucy is absent: the ETH/UCY tests (tests/tracks/ethucy.rs) skipped"
fi
echo "== the robot-loop example (leapo-core's Navigator with a toy world of its own)"
cargo run --release -j "$jobs" --quiet -p leapo-core --example robot_loop
echo "== leapo-sim release binary (the Python agreement tests compare with it)"
cargo build --release -p leapo-sim -j "$jobs"

echo "== python: build and install leapo into .venv-test"
python3 -m venv .venv-test
py=.venv-test/bin/python
# distributed: the Dask LocalCluster of the leapo.batch cluster test (tests/test_batch.py);
# mcap-protobuf-support: decodes the logs' protobuf messages (tests/test_mcap.py);
# websockets: the Foxglove WebSocket client of the live-view test (tests/test_live.py)
"$py" -m pip install --quiet --disable-pip-version-check pytest numpy mypy mcap mcap-protobuf-support websockets distributed
CARGO_BUILD_JOBS="$jobs" "$py" -m pip install --quiet --disable-pip-version-check ./crates/leapo-py
echo "== pytest (includes the stub check, python -m mypy.stubtest leapo)"
"$py" -m pytest crates/leapo-py/tests -q -rs
