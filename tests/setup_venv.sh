#!/usr/bin/env bash
# Create (or refresh) the Python virtual environment of the test suite at <repo>/.venv and
# install tests/requirements.txt into it (every package pinned with ==).
#
# Idempotent: the venv keeps a stamp with the SHA-256 of requirements.txt and the Python
# version; when both are unchanged the script does nothing but say so.
#
# Usage: bash tests/setup_venv.sh            (PYTHON=python3.11 to choose the interpreter)
#        bash tests/setup_venv.sh --force    (reinstall even if the stamp matches)
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/.." && pwd)"
venv="$repo/.venv"
req="$here/requirements.txt"
stamp="$venv/.requirements.sha256"
python="${PYTHON:-python3}"
force=0
[[ "${1:-}" == "--force" ]] && force=1

# --- prerequisites: say exactly what is missing -------------------------------------------
missing=()
if ! command -v "$python" >/dev/null 2>&1; then
    missing+=("$python (Debian: apt-get install python3)")
else
    if ! "$python" -c 'import sys; sys.exit(0 if sys.version_info >= (3, 10) else 1)'; then
        missing+=("Python >= 3.10 (found $("$python" --version 2>&1))")
    fi
    if ! "$python" -c 'import venv' >/dev/null 2>&1; then
        missing+=("the Python 'venv' module (Debian: apt-get install python3-venv)")
    fi
    if ! "$python" -c 'import ensurepip' >/dev/null 2>&1; then
        pyver="$("$python" -c 'import sys; print(f"{sys.version_info[0]}.{sys.version_info[1]}")')"
        missing+=("the Python 'ensurepip' module, needed by venv (Debian: apt-get install python${pyver}-venv)")
    fi
fi
if [[ ! -f "$req" ]]; then
    missing+=("$req")
fi
if ((${#missing[@]})); then
    echo "setup_venv.sh: cannot create $venv, missing:" >&2
    for m in "${missing[@]}"; do echo "  - $m" >&2; done
    exit 1
fi

want="$( { sha256sum "$req" | cut -d' ' -f1; "$python" --version 2>&1; } | sha256sum | cut -d' ' -f1)"

if ((force == 0)) && [[ -x "$venv/bin/python" && -f "$stamp" && "$(cat "$stamp")" == "$want" ]]; then
    echo "setup_venv.sh: $venv is up to date with tests/requirements.txt"
    exit 0
fi

if [[ ! -x "$venv/bin/python" ]]; then
    echo "setup_venv.sh: creating $venv with $("$python" --version 2>&1)"
    "$python" -m venv "$venv"
fi

echo "setup_venv.sh: installing tests/requirements.txt"
rm -f "$stamp"
"$venv/bin/python" -m pip install --disable-pip-version-check --no-input -q -r "$req"
# A pinned closure must be self-consistent: fail now rather than at test time.
"$venv/bin/python" -m pip check --disable-pip-version-check
"$venv/bin/python" -c 'import pinocchio, fmpy, numpy, pytest, libcosimpy, dask.distributed, pyarrow.parquet, matplotlib' \
    || { echo "setup_venv.sh: installed packages do not import" >&2; exit 1; }
echo "$want" >"$stamp"
echo "setup_venv.sh: $venv ready"
