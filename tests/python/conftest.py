"""Shared fixtures of the Python test suite.

The packaged plant FMU is built once per session with `cargo xtask package-fmu`, which
writes target/fmu/aiauv_plant.fmu. Set AIAUV_FMU_FRESH=1 to use the FMU already there
(e.g. when .ci/run packaged it just before pytest).
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import fmpy
import pytest

HERE = Path(__file__).resolve().parent
REPO_ROOT = HERE.parents[1]
sys.path.insert(0, str(HERE))

from plant_fmu import MODEL_IDENTIFIER, PlantFmu  # noqa: E402


def _target_dir() -> Path:
    if "CARGO_TARGET_DIR" in os.environ:
        return Path(os.environ["CARGO_TARGET_DIR"]).resolve()
    out = subprocess.run(
        ["cargo", "metadata", "--format-version", "1", "--no-deps"],
        cwd=REPO_ROOT, capture_output=True, text=True, check=True,
    )  # fmt: skip
    return Path(json.loads(out.stdout)["target_directory"])


@pytest.fixture(scope="session")
def plant_fmu_path() -> Path:
    path = _target_dir() / "fmu" / f"{MODEL_IDENTIFIER}.fmu"
    if os.environ.get("AIAUV_FMU_FRESH") == "1":
        if not path.exists():
            pytest.fail(f"AIAUV_FMU_FRESH=1 but {path} does not exist")
        return path
    cmd = ["cargo", "xtask", "package-fmu"]
    proc = subprocess.run(cmd, cwd=REPO_ROOT, capture_output=True, text=True, timeout=1800)
    if proc.returncode != 0:
        pytest.fail(f"{' '.join(cmd)} failed ({proc.returncode}):\n{proc.stderr[-4000:]}")
    if not path.exists():
        pytest.fail(f"{' '.join(cmd)} succeeded but did not write {path}")
    return path


@pytest.fixture(scope="session")
def plant(plant_fmu_path, tmp_path_factory) -> PlantFmu:
    unzip = tmp_path_factory.mktemp("aiauv_plant")
    fmpy.extract(str(plant_fmu_path), str(unzip))
    return PlantFmu(plant_fmu_path, unzip)
