#!/usr/bin/env bash
# Rust dynamics vs Pinocchio (C++ and Python) in one run; see bench_vs_pinocchio.py.
# Usage: bash tests/bench_vs_pinocchio.sh [--skip-rust] [--native] [--strict]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
bash "$here/setup_venv.sh"
exec "$here/../.venv/bin/python" "$here/bench_vs_pinocchio.py" "$@"
