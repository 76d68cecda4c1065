#!/usr/bin/env bash
# The proptests from a fresh random seed each, with more cases than CI's fixed-seed run. Run it
# before a stop (the proptests live in leapo-core and leapo-sim); a failing case it prints, with
# its seed, becomes a regression test.
#   bash scripts/proptest-random.sh [CASES]   (default 1024 cases per property)
set -euo pipefail
cd "$(dirname "$0")/.."
seed=$(od -An -N8 -tu8 /dev/urandom | tr -d ' ')
echo "PROPTEST_RNG_SEED=$seed PROPTEST_CASES=${1:-1024}"
PROPTEST_RNG_SEED="$seed" PROPTEST_CASES="${1:-1024}" \
    cargo test --release -j "${CARGO_BUILD_JOBS:-2}" -p leapo-core -p leapo-sim
