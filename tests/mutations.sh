#!/usr/bin/env bash
# Proves that the closed-loop tests can fail: applies one deliberate defect
# ("mutation") to the controller at a time, runs the closed-loop tests of the
# Rust loop (fmu-controller/model/tests) and of the model crates' loop
# (system/tests/sensed_loop.rs) against it, and prints which tests catch it.
# Every mutation must be caught by at least one test: the script exits 1 if
# one is not. The sources are restored after each mutation (and on exit).
#
#   bash tests/mutations.sh            # every mutation (about 10 min per mutation on 2 cores)
#   bash tests/mutations.sh lag-off    # one
#
# The README's test section lists the result. The pinned digests of
# master/tests/pinned_runs.rs catch every mutation by construction (any change
# of the outputs changes a sha256); they are not what this run is about, so
# they are not run here.
set -euo pipefail
cd "$(dirname "$0")/.."

# name | file | sed expression | what it breaks
MUTATIONS=(
  "gains-x0.3|fmu-controller/model/src/config.rs|s/let mut lambda = Vec14::repeat(5.0);/let mut lambda = Vec14::repeat(1.5);/; s/lambda.fixed_rows_mut::<6>(0).fill(0.1);/lambda.fixed_rows_mut::<6>(0).fill(0.03);/|the super-twisting law's sliding-surface gains lambda at 0.3x"
  "lag-off|fmu-controller/model/src/lag.rs|s/(time_constant > 0.0).then_some(ThrusterLag { time_constant })/(time_constant < 0.0).then_some(ThrusterLag { time_constant })/|the controller's thruster-lag model off (as if told thruster_time_constant = 0)"
  "band-off|fmu-controller/model/src/observer.rs|s/if w > 0.0 { l\[i\] \/ (w \* w \* w) } else { 0.0 }/if w < 0.0 { l[i] \/ (w * w * w) } else { 0.0 }/|the observer's linear band off (omega_o ignored)"
  "clamp-30N|fmu-controller/model/src/allocation.rs|s/let f_max = settings.thrust_max;/let f_max = 0.6 * settings.thrust_max;/|the allocation clamps the thrusters at 30 N instead of thrust_max = 50 N"
)

# The closed-loop test targets run against each mutation.
TESTS=(
  "-p aiauv-controller-model --test thruster_lag"
  "-p aiauv-controller-model --test sensor_noise"
  "-p aiauv-controller-model --test real_robot"
  "-p aiauv-controller-model --test large_setpoints"
  "-p aiauv-system --test sensed_loop"
)

backup=$(mktemp -d)
restore() {
  for f in "$backup"/*.path; do
    [ -e "$f" ] || continue
    cp "${f%.path}" "$(cat "$f")"
  done
}
trap restore EXIT

only="${1:-}"
uncaught=()
echo "| mutation | what it breaks | caught by |"
echo "|---|---|---|"
for m in "${MUTATIONS[@]}"; do
  IFS='|' read -r name file expr what <<<"$m"
  [ -n "$only" ] && [ "$only" != "$name" ] && continue
  key=$(echo "$file" | tr '/' '_')
  cp "$file" "$backup/$key"
  echo "$file" >"$backup/$key.path"
  sed -i "$expr" "$file"
  if cmp -s "$file" "$backup/$key"; then
    echo "tests/mutations.sh: mutation $name did not apply to $file (the source changed?)" >&2
    exit 2
  fi
  failed=()
  for t in "${TESTS[@]}"; do
    # shellcheck disable=SC2086
    out=$(cargo test --release $t --no-fail-fast 2>&1) || true
    while read -r line; do
      failed+=("${t##*--test }::$line")
    done < <(printf '%s\n' "$out" | sed -n 's/^test \(.*\) \.\.\. FAILED$/\1/p')
    if printf '%s\n' "$out" | grep -q "^error\[E[0-9]*\]\|could not compile"; then
      echo "tests/mutations.sh: $name does not compile with $t" >&2
      exit 2
    fi
  done
  cp "$backup/$key" "$file"
  rm "$backup/$key" "$backup/$key.path"
  if [ ${#failed[@]} -eq 0 ]; then
    uncaught+=("$name")
    echo "| $name | $what | **none** |"
  else
    echo "| $name | $what | ${failed[*]} |"
  fi
done
if [ ${#uncaught[@]} -gt 0 ]; then
  echo "tests/mutations.sh: not caught: ${uncaught[*]}" >&2
  exit 1
fi
