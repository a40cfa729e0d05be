#!/usr/bin/env python3
"""Rust dynamics vs Pinocchio, timed in ONE run (docs: dynamics/README.md, "Reference timings").

1. Runs the criterion benches of `aiauv-dynamics`
   (`cargo bench -p aiauv-dynamics --bench dynamics -- --warm-up-time 1 --measurement-time 3`)
   and reads each median from target/criterion/<id>/new/estimates.json.
2. Compiles tests/bench/pinocchio_bench.cpp against the headers of the `pin` wheel (cmeel
   prefix, header-only, Eigen from `cmeel-eigen`) with g++ -O3 into target/pinocchio_bench/,
   checks that its model gives the same M, bias and ABA acceleration as the Python oracle
   (aiauv_pinocchio.py, built from the tables of dynamics/README.md), and runs it: medians of
   CRBA, RNEA (nonLinearEffects), ABA and CRBA + Cholesky.
3. Times the same Pinocchio calls from Python (timeit) and the Python call overhead.
4. Prints one table with ratios and the targets of dynamics/README.md's benchmark table.

Absolute times drift between runs and machines, so only the ratios of one run mean much.
Run through tests/bench_vs_pinocchio.sh (which sets up the venv), or with the venv python.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
import timeit
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
REPO = HERE.parent
sys.path.insert(0, str(HERE / "python"))

import aiauv_pinocchio as ap  # noqa: E402
import pinocchio as pin  # noqa: E402

RUST_BENCH_IDS = ["mass_matrix", "bias", "forward_dynamics_hydro", "rk4_step", "advance_1ms"]
CXX_SOURCE = HERE / "bench" / "pinocchio_bench.cpp"
# Preprocessor settings that Pinocchio's CMake config exports to its users (boost::mpl
# variant sizes for the joint collection); without them the joint variant does not compile.
PINOCCHIO_DEFINES = [
    "-DBOOST_MPL_LIMIT_LIST_SIZE=30",
    "-DBOOST_MPL_LIMIT_VECTOR_SIZE=30",
    "-DBOOST_MPL_CFG_NO_PREPROCESSED_HEADERS",
]
# MuJoCo 4.0 (C), one step with fluid forces on, RK4: the reference of dynamics/README.md
# ("Reference timings"), measured once on the project's build machine, not in this run.
MUJOCO_RK4_US = 17.8


def target_dir() -> Path:
    out = subprocess.run(
        ["cargo", "metadata", "--format-version", "1", "--no-deps"],
        cwd=REPO, capture_output=True, text=True, check=True,
    )  # fmt: skip
    return Path(json.loads(out.stdout)["target_directory"])


# --- Rust ----------------------------------------------------------------------------------


def run_rust_benches(target: Path) -> tuple[dict[str, float], str | None]:
    """Medians in ns by bench id; the message says why some are missing."""
    if not (REPO / "dynamics" / "benches" / "dynamics.rs").exists():
        return {}, "dynamics/benches/dynamics.rs does not exist yet"
    started = time.time()
    cmd = ["cargo", "bench", "-p", "aiauv-dynamics", "--bench", "dynamics", "--",
           "--warm-up-time", "1", "--measurement-time", "3"]  # fmt: skip
    print("+ " + " ".join(cmd), flush=True)
    proc = subprocess.run(cmd, cwd=REPO)
    if proc.returncode != 0:
        return {}, f"cargo bench failed with status {proc.returncode}"
    medians, missing = {}, []
    for bench_id in RUST_BENCH_IDS:
        est = target / "criterion" / bench_id / "new" / "estimates.json"
        # Only numbers written by this run count: a stale file would compare two runs.
        if not est.exists() or est.stat().st_mtime < started:
            missing.append(bench_id)
            continue
        medians[bench_id] = json.loads(est.read_text())["median"]["point_estimate"]
    return medians, (f"no fresh estimates for {', '.join(missing)}" if missing else None)


# --- Pinocchio, C++ ------------------------------------------------------------------------


def cmeel_prefix() -> Path:
    import cmeel  # the wheel-installed C++ prefix (headers + shared libraries)

    for p in cmeel.__path__:
        prefix = Path(p).parent / "cmeel.prefix"
        if (prefix / "include" / "pinocchio").is_dir():
            return prefix
    # cmeel keeps its prefix beside the package in site-packages
    for site in map(Path, sys.path):
        if (site / "cmeel.prefix" / "include" / "pinocchio").is_dir():
            return site / "cmeel.prefix"
    raise RuntimeError("cmeel.prefix with Pinocchio headers not found")


def build_cxx_bench(target: Path, native: bool) -> Path:
    prefix = cmeel_prefix()
    eigen = prefix / "include" / "eigen3"
    if not (eigen / "Eigen" / "Core").exists():
        raise RuntimeError(f"Eigen headers not found under {eigen} (pip install cmeel-eigen)")
    cxx = os.environ.get("CXX", "g++")
    if shutil.which(cxx) is None:
        raise RuntimeError(f"C++ compiler {cxx!r} not found (Debian: apt-get install g++)")
    flags = ["-O3", "-DNDEBUG", "-std=c++17", *PINOCCHIO_DEFINES]
    if native:
        flags.append("-march=native")
    cmd = [cxx, *flags, f"-I{prefix / 'include'}", f"-I{eigen}", str(CXX_SOURCE)]
    key = hashlib.sha256((CXX_SOURCE.read_text() + " ".join(cmd) + pin.__version__).encode())
    out_dir = target / "pinocchio_bench"
    out_dir.mkdir(parents=True, exist_ok=True)
    exe = out_dir / f"pinocchio_bench_{key.hexdigest()[:16]}"
    if not exe.exists():  # the header-only build takes about a minute and a half
        print(f"+ {' '.join(cmd)} -o {exe}", flush=True)
        subprocess.run([*cmd, "-o", str(exe)], check=True)
    return exe


def model_file(path: Path, q: np.ndarray, v: np.ndarray) -> None:
    def fmt(xs) -> str:
        return " ".join(repr(float(x)) for x in xs)

    lines = [f"gravity 0 0 {ap.GRAVITY!r}"]
    for m, c, inertia in zip(ap.link_mass(), ap.link_com(), ap.link_inertia_com()):
        i = inertia
        lines.append(f"body {fmt([m, *c, i[0, 0], i[0, 1], i[0, 2], i[1, 1], i[1, 2], i[2, 2]])}")
    for axis, p in zip(ap.JOINT_AXIS, ap.joint_placement()):
        lines.append(f"joint {axis} {fmt(p)}")
    lines.append(f"check_q {fmt(q)}")
    lines.append(f"check_v {fmt(v)}")
    path.write_text("\n".join(lines) + "\n")


def run_cxx_bench(exe: Path) -> dict[str, float]:
    model = ap.build_model()
    data = model.createData()
    q, v = ap.random_state(np.random.default_rng(11))
    with tempfile.TemporaryDirectory() as tmp:
        f = Path(tmp) / "model.txt"
        model_file(f, q, v)
        out = json.loads(subprocess.run([str(exe), str(f)], capture_output=True, text=True,
                                        check=True).stdout)  # fmt: skip
    # Same chain as the oracle, or the timings would compare different problems. The text
    # round-trip uses repr() (exact), so only summation-order rounding remains.
    checks = {
        "M": (np.array(out["M"]), ap.mass_matrix(model, data, q)),
        "bias": (np.array(out["bias"]), ap.bias(model, data, q, v)),
        "aba": (np.array(out["aba_ddq"]), pin.aba(model, data, q, v, np.zeros(model.nv))),
    }
    for name, (got, ref) in checks.items():
        rel = np.linalg.norm(got - ref) / np.linalg.norm(ref)
        if rel > 1e-12:
            raise RuntimeError(f"C++ benchmark model differs from the oracle: {name} {rel:.3e}")
    return out["timings_ns"]


# --- Pinocchio, Python ---------------------------------------------------------------------


def python_timings() -> dict[str, float]:
    model = ap.build_model()
    data = model.createData()
    q, v = ap.random_state(np.random.default_rng(5))
    tau = np.zeros(model.nv)

    def median_ns(stmt, number=2000, repeat=31) -> float:
        return float(np.median(timeit.repeat(stmt, number=number, repeat=repeat))) / number * 1e9

    return {
        "crba": median_ns(lambda: pin.crba(model, data, q)),
        "rnea": median_ns(lambda: pin.nonLinearEffects(model, data, q, v)),
        "aba": median_ns(lambda: pin.aba(model, data, q, v, tau)),
        # A binding that does almost no work: the cost of crossing into C++ from Python.
        "overhead": median_ns(lambda: model.nq),
    }


# --- report --------------------------------------------------------------------------------


def us(ns: float | None) -> str:
    return "-" if ns is None else f"{ns / 1000:.3f} us"


def main() -> int:
    ap_ = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap_.add_argument("--skip-rust", action="store_true", help="do not run cargo bench")
    ap_.add_argument("--native", action="store_true",
                     help="compile the C++ benchmark with -march=native (the Rust build is "
                          "not, so the default compares the same instruction set)")  # fmt: skip
    ap_.add_argument("--strict", action="store_true",
                     help="exit 1 if a benchmark target is missed")  # fmt: skip
    args = ap_.parse_args()

    target = target_dir()
    rust, rust_note = ({}, "skipped (--skip-rust)") if args.skip_rust else run_rust_benches(target)
    try:
        cxx, cxx_note = run_cxx_bench(build_cxx_bench(target, args.native)), None
    except (RuntimeError, subprocess.CalledProcessError) as e:
        cxx, cxx_note = {}, f"C++ benchmark unavailable: {e}"
    py = python_timings()

    rows = [
        # label, Rust id, Pinocchio key, target [ns] (None: no target), target text
        ("mass matrix M(q) vs CRBA", "mass_matrix", "crba", 500.0, "<= 0.5 us"),
        ("bias C zeta + g vs RNEA", "bias", "rnea", None, "-"),
        ("forward dyn. (hydro) vs ABA", "forward_dynamics_hydro", "aba", 2000.0, "<= 2 us"),
        ("RK4 step (hydro) vs MuJoCo", "rk4_step", None, 10000.0, "<= 10 us"),
        ("advance 1 ms (doStep work)", "advance_1ms", None, None, "-"),
        ("CRBA + Cholesky", None, "crba_cholesky", None, "-"),
    ]
    header = (f"{'computation':<30} {'Rust':>11} {'Pin. C++':>11} {'Pin. Py':>11} "
              f"{'Rust/ref':>9} {'target':>10}  met")  # fmt: skip
    print()
    print(header)
    print("-" * len(header))
    missed = []
    for label, rid, pkey, tgt, tgt_text in rows:
        r = rust.get(rid) if rid else None
        c = cxx.get(pkey) if pkey else None
        p = py.get(pkey) if pkey else None
        ref = MUJOCO_RK4_US * 1000 if rid == "rk4_step" else c
        ratio = f"{r / ref:.2f}" if r is not None and ref else "-"
        met = "-"
        if tgt is not None and r is not None:
            met = "yes" if r <= tgt else "NO"
            if r > tgt:
                missed.append(label)
        cref = f"{MUJOCO_RK4_US:.3f} us" if rid == "rk4_step" else us(c)
        print(f"{label:<30} {us(r):>11} {cref:>11} {us(p):>11} {ratio:>9} {tgt_text:>10}  {met}")
    print()
    march = " -march=native" if args.native else ""
    print(f"Pinocchio {pin.__version__}: C++ -O3{march}, header-only, median of 201 batches "
          "of 2000 calls over 64 random states.")  # fmt: skip
    print(f"Pinocchio from Python: timeit median, including a call overhead of "
          f"{py['overhead']:.0f} ns (a no-op binding).")  # fmt: skip
    print("RK4 reference: MuJoCo 4.0, one step with fluid forces on (dynamics/README.md, 17.8 us).")
    print("Rust: criterion medians (target/criterion/<id>/new/estimates.json).")
    for note in (rust_note, cxx_note):
        if note:
            print(f"note: {note}")
    if args.strict and (missed or rust_note):
        print(f"targets missed: {', '.join(missed) or '-'}; {rust_note or ''}")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
