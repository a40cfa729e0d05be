#!/usr/bin/env bash
# Memory safety of the FMUs: runs the conformance suite (tests/conformance),
# which loads the release shared libraries with dlopen and drives them
# through the FMI 2.0 C API (test conformance) and the FMI 3.0 libraries
# through the FMI 3.0 C API (test conformance3), under valgrind memcheck.
# Any invalid read or write, use of uninitialised memory, or
# definite/indirect leak fails it.
#
# Iteration counts are reduced (AIAUV_CONFORMANCE_QUICK=1: valgrind runs code
# 20-50x slower); the hang test is skipped there. Runtime on 2 cores: about
# 3.5 minutes for FMI 2.0, 40 s for FMI 3.0 (conformance3, reduced alike).
# Debian package: valgrind.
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
cargo build --release --quiet -p fmu-plant -p fmu-controller -p fmu-plant-fmi3 -p fmu-controller-fmi3
test_bin() {
  cargo test --release --quiet -p aiauv-conformance --test "$1" --no-run --message-format=json 2>/dev/null \
    | grep -o "\"executable\":\"[^\"]*/$1-[0-9a-f]*\"" | tail -n 1 | cut -d'"' -f4
}
bin=$(test_bin conformance)
bin3=$(test_bin conformance3)
if [ -z "$bin" ] || [ ! -x "$bin" ] || [ -z "$bin3" ] || [ ! -x "$bin3" ]; then
  echo "tests/valgrind.sh: cannot find the conformance test binaries" >&2
  exit 2
fi

start=$(date +%s)
status=0
for b in "$bin" "$bin3"; do
  echo "== valgrind memcheck: $b"
  s=0
  AIAUV_CONFORMANCE_QUICK=1 AIAUV_CONFORMANCE_NO_BUILD=1 \
    valgrind --quiet --error-exitcode=86 --leak-check=full \
      --errors-for-leak-kinds=definite,indirect --show-leak-kinds=definite,indirect \
      --num-callers=30 \
      "$b" --test-threads=2 "$@" || s=$?
  # A memory error (86) outranks failing tests.
  if [ "$s" -ne 0 ] && [ "$status" -ne 86 ]; then status=$s; fi
done
echo "== valgrind run took $(( $(date +%s) - start )) s"
case $status in
  0) echo "valgrind: no memory errors, no leaks; all tests passed" ;;
  86) echo "valgrind: memory errors or leaks (see above)" >&2 ;;
  *) echo "valgrind: no memory errors or leaks, but tests failed (exit $status)" >&2 ;;
esac
exit $status
