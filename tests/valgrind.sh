#!/usr/bin/env bash
# Memory safety of the FMUs: runs the conformance suite (tests/conformance),
# which loads the release shared libraries with dlopen and drives them
# through the FMI 2.0 C API, under valgrind memcheck. Any invalid read or
# write, use of uninitialised memory, or definite/indirect leak fails it.
#
# Iteration counts are reduced (AIAUV_CONFORMANCE_QUICK=1: valgrind runs code
# 20-50x slower); the hang test is skipped there. Runtime on 2 cores: about
# 3 minutes. Debian package: valgrind.
#
#   bash tests/valgrind.sh            # the whole suite
#   bash tests/valgrind.sh fmu_state  # a subset (libtest filter)
set -euo pipefail
cd "$(dirname "$0")/.."

if ! command -v valgrind >/dev/null; then
  echo "tests/valgrind.sh: valgrind is missing (Debian/Ubuntu: apt-get install valgrind)" >&2
  exit 2
fi

# Build the FMUs and the suite natively first, so that nothing of cargo runs
# under valgrind.
cargo build --release --quiet -p fmu-plant -p fmu-controller
bin=$(cargo test --release --quiet -p aiauv-conformance --test conformance --no-run --message-format=json 2>/dev/null \
  | grep -o '"executable":"[^"]*/conformance-[0-9a-f]*"' | tail -n 1 | cut -d'"' -f4)
if [ -z "$bin" ] || [ ! -x "$bin" ]; then
  echo "tests/valgrind.sh: cannot find the conformance test binary" >&2
  exit 2
fi

echo "== valgrind memcheck: $bin"
start=$(date +%s)
status=0
AIAUV_CONFORMANCE_QUICK=1 AIAUV_CONFORMANCE_NO_BUILD=1 \
  valgrind --quiet --error-exitcode=86 --leak-check=full \
    --errors-for-leak-kinds=definite,indirect --show-leak-kinds=definite,indirect \
    --num-callers=30 \
    "$bin" --test-threads=2 "$@" || status=$?
echo "== valgrind run took $(( $(date +%s) - start )) s"
case $status in
  0) echo "valgrind: no memory errors, no leaks; all tests passed" ;;
  86) echo "valgrind: memory errors or leaks (see above)" >&2 ;;
  *) echo "valgrind: no memory errors or leaks, but tests failed (exit $status)" >&2 ;;
esac
exit $status
