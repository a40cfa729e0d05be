"""What runs on a Dask worker: the case's files put in place once, then one run of the
Rust master per case.

Standard library only, and sent to the workers by value (cloudpickle), so a worker
needs Python with dask.distributed and nothing of this project: the master binary, the
FMUs and the .ssp come as bytes from the client (scattered once to every worker) and
are written into a temporary folder named by their hash, once per machine.
"""

from __future__ import annotations

import hashlib
import json
import os
import socket
import subprocess
import tempfile
import time
from pathlib import Path

MASTER = "aiauv-master"
SSP = "aiauv_tracking.ssp"
#: system (the study key `system`) -> its .ssp beside the FMUs
SSPS = {"default": SSP, "sensed": "aiauv_tracking_sensed.ssp"}

_installed: dict[str, Path] = {}


def assets_digest(files: dict[str, bytes]) -> str:
    h = hashlib.sha256()
    for name in sorted(files):
        h.update(name.encode() + b"\0" + hashlib.sha256(files[name]).digest())
    return h.hexdigest()[:16]


def install(assets: dict) -> Path:
    """Writes assets = {"digest": ..., "files": {name: bytes}} into
    <tmp>/aiauv-study-<digest>/ unless it is there already; returns that folder."""
    digest = assets["digest"]
    if digest in _installed:
        return _installed[digest]
    root = Path(tempfile.gettempdir()) / f"aiauv-study-{digest}"
    if not (root / ".complete").is_file():
        # Written into a fresh folder, then renamed: workers of one machine may race.
        tmp = Path(tempfile.mkdtemp(prefix=f"aiauv-study-{digest}-", dir=root.parent))
        for name, data in assets["files"].items():
            p = tmp / name
            p.parent.mkdir(parents=True, exist_ok=True)
            p.write_bytes(data)
            if name == MASTER:
                p.chmod(0o755)
        (tmp / ".complete").write_text(digest)
        try:
            os.rename(tmp, root)
        except OSError:  # another worker won the race (or an incomplete one is there)
            if not (root / ".complete").is_file():
                import shutil

                shutil.rmtree(root, ignore_errors=True)
                os.rename(tmp, root)
            else:
                import shutil

                shutil.rmtree(tmp, ignore_errors=True)
    _installed[digest] = root
    return root


def run_case(case: dict, assets: dict, timeout: float | None = None) -> dict:
    """Runs `aiauv-master case` for case = {"case_id", "args", "system" (optional)}; returns
    {"case_id", "exit", "metrics" (the master's JSON or None), "error", "worker", "process_wall"}."""
    root = install(assets)
    ssp = SSPS[case.get("system", "default")]
    cmd = [str(root / MASTER), "case", "--system", str(root / ssp), *case["args"]]
    t0 = time.perf_counter()
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
        code, out, err = p.returncode, p.stdout, p.stderr
    except subprocess.TimeoutExpired as e:
        code, out, err = -1, "", f"timed out after {timeout} s: {e}"
    wall = time.perf_counter() - t0
    metrics = None
    if code in (0, 1) and out.strip():
        try:
            metrics = json.loads(out)
        except json.JSONDecodeError:
            metrics = None
    error = None
    if metrics is None:
        tail = "\n".join(err.strip().splitlines()[-6:])
        error = f"aiauv-master case exited with {code}: {tail}"
    return {"case_id": case["case_id"], "exit": code, "metrics": metrics, "error": error,
            "worker": f"{socket.gethostname()}:{os.getpid()}", "process_wall": wall}  # fmt: skip
