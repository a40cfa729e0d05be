#!/usr/bin/env bash
# The project's test command (README): sets up what it needs, then runs every
# tier of tests: Rust unit and integration tests, generated-file drift checks,
# the packaged FMUs in fmpy and against Pinocchio.
set -euo pipefail
cd "$(dirname "$0")/.."

missing=()
for tool in cargo python3 cc nm valgrind; do
  command -v "$tool" >/dev/null || missing+=("$tool")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "tests/run.sh: missing ${missing[*]}." >&2
  echo "  Rust: https://rustup.rs ; on Debian/Ubuntu: apt-get install gcc binutils python3-venv valgrind" >&2
  exit 2
fi

echo "== Python environment (tests/setup_venv.sh)"
bash tests/setup_venv.sh

echo "== build prerequisites: C compiler, libclang, font (cargo xtask setup)"
cargo xtask setup

echo "== generated files are up to date (cargo xtask check)"
cargo xtask check

echo "== Rust tests (release)"
cargo test --workspace --release

echo "== memory safety: the conformance suite under valgrind (tests/valgrind.sh)"
bash tests/valgrind.sh

echo "== package the FMUs (cargo xtask package-fmu: the libraries linked for glibc 2.17)"
cargo xtask package-fmu

# The Rust tests above load the native build of the FMU libraries; these two
# run on the packaged glibc 2.17 builds (same sources, another link), built
# and test binaries reused: the hostile-master suite, and the six pinned runs
# (same digests as the native build, to the bit).
echo "== the packaged FMU libraries: conformance suite, pinned runs"
AIAUV_CONFORMANCE_LIB_DIR=target/x86_64-unknown-linux-gnu/release \
  cargo test --release -p aiauv-conformance --test conformance
AIAUV_PINNED_SYSTEM=target/fmu/aiauv_tracking.ssp \
  cargo test --workspace --release --test pinned_runs

echo "== Python tests: packaged FMUs in fmpy, Pinocchio oracle"
AIAUV_FMU_FRESH=1 .venv/bin/python -m pytest tests/python -q -p no:cacheprovider
