"""The robustness-study runner (study/aiauv_study) on real Dask clusters.

- studies/quick.toml on a LocalCluster of 2 worker processes, and on a scheduler and 2
  workers started here as separate processes (`dask scheduler`, `dask worker`, bound to
  127.0.0.1, stopped by their process ids): both give the same metrics, bit for bit
  (every column but the wall times and the worker's name), as the same cases run one by
  one without Dask (worker.run_case in this process).
- A worker killed (SIGKILL) while the study runs: the study still completes every case.
- Resume: a study interrupted (SIGINT) after some cases computes only the missing ones
  when run again.
- Bad input: every kind of error in a study file names the file, the line and what was
  expected; a scheduler that does not answer is an error within seconds.
The machinery tests use 1-3 s stop times; only the quick study runs 10 s cases.
"""

from __future__ import annotations

import contextlib
import math
import os
import signal
import socket
import subprocess
import sys
import threading
import time
from pathlib import Path

import psutil
import pyarrow.parquet as pq
import pytest

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "study"))

from aiauv_study import RunError, StudyError, load_assets, load_study, run_study  # noqa: E402
from aiauv_study import worker  # noqa: E402
from aiauv_study.fmu import read_components  # noqa: E402
from aiauv_study.results import flatten  # noqa: E402
from aiauv_study.spec import PRESETS  # noqa: E402

QUICK = REPO / "studies" / "quick.toml"
#: columns that may differ between two runs of the same case
VARYING = {"wall_time", "loop_time", "process_wall", "worker"}
BIN = Path(sys.executable).parent


@pytest.fixture(scope="module")
def fmu_dir(plant_fmu_path) -> Path:
    # plant_fmu_path (conftest) packages both FMUs and the .ssp; the master binary:
    p = subprocess.run(["cargo", "build", "--release", "--quiet", "-p", "aiauv-master", "--bin", "aiauv-master"],
                       cwd=REPO, capture_output=True, text=True, timeout=1800)  # fmt: skip
    assert p.returncode == 0, p.stderr[-3000:]
    return plant_fmu_path.parent


@pytest.fixture(scope="module")
def master(fmu_dir) -> Path:
    return fmu_dir.parent / "release" / "aiauv-master"


@pytest.fixture(scope="module")
def variables(fmu_dir):
    return read_components(fmu_dir)


@pytest.fixture(scope="module")
def serial(fmu_dir, master, variables):
    """The quick study's cases run one by one, without Dask: case_id -> row."""
    assets = load_assets(master, fmu_dir)
    study = load_study(QUICK, variables)
    rows = {}
    for c in study.cases:
        if c.case_id not in rows:
            r = worker.run_case({"case_id": c.case_id, "args": c.master_args()}, assets)
            rows[c.case_id] = flatten(r, assets["digest"])
    return rows


def same_metrics(table_rows: list[dict], serial: dict):
    assert table_rows and len(table_rows) == 8
    for r in table_rows:
        s = serial[r["case_id"]]
        for k, v in s.items():
            if k in VARYING:
                continue
            w = r[k]
            same = (v == w) or (isinstance(v, float) and isinstance(w, float) and math.isnan(v) and math.isnan(w))
            assert same, f"{r['group']}[{r['index']}] {k}: Dask {w!r} vs serial {v!r}"


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Cluster:
    """A scheduler and n workers as separate processes, stopped by their pids."""

    def __init__(self, tmp: Path, n: int):
        self.port = free_port()
        self.address = f"tcp://127.0.0.1:{self.port}"
        env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}  # no study package there
        self.procs: list[subprocess.Popen] = []
        log = open(tmp / "scheduler.log", "w")
        self.procs.append(subprocess.Popen(
            [str(BIN / "dask"), "scheduler", "--host", "127.0.0.1", "--port", str(self.port), "--no-dashboard"],
            stdout=log, stderr=subprocess.STDOUT, cwd=tmp, env=env))  # fmt: skip
        self.workers = []
        for i in range(n):
            d = tmp / f"worker{i}"
            d.mkdir()
            wlog = open(tmp / f"worker{i}.log", "w")
            p = subprocess.Popen(
                [str(BIN / "dask"), "worker", self.address, "--nworkers", "1", "--nthreads", "1", "--no-nanny",
                 "--no-dashboard", "--host", "127.0.0.1", "--local-directory", str(d)],
                stdout=wlog, stderr=subprocess.STDOUT, cwd=d, env=env)  # fmt: skip
            self.procs.append(p)
            self.workers.append(p)
        from dask.distributed import Client

        deadline = time.monotonic() + 60
        while True:
            try:
                with Client(self.address, timeout=5) as c:
                    c.wait_for_workers(n, timeout=max(1, deadline - time.monotonic()))
                break
            except (OSError, TimeoutError):
                if time.monotonic() > deadline:
                    self.stop()
                    raise

    def stop(self):
        for p in reversed(self.procs):
            if p.poll() is None:
                p.terminate()
        for p in self.procs:
            try:
                p.wait(timeout=15)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait(timeout=5)


def test_quick_on_a_local_cluster_equals_the_cases_one_by_one(fmu_dir, master, serial, tmp_path):
    t0 = time.monotonic()
    s = run_study(QUICK, workers=2, out=tmp_path, master=master, fmu_dir=fmu_dir, dashboard=False, progress=False)
    assert s["computed"] == 8 and s["reused"] == 0 and s["failed"] == 0, s
    assert time.monotonic() - t0 < 120
    rows = pq.read_table(tmp_path / "results.parquet").to_pylist()
    same_metrics(rows, serial)
    assert {r["group"] for r in rows} == {"default", "current", "setpoint", "model-error"}
    assert all(r["settled"] for r in rows)
    # Every input is a column: the grid's ordering, the current, the offset, the model error.
    by = {(r["group"], r["index"]): r for r in rows}
    assert by[("default", 1)]["ordering"] == "jacobi"
    assert by[("current", 0)]["plant.current_ned[2]"] == 0.3
    assert by[("setpoint", 0)]["ee_dz"] == -0.1 and by[("default", 0)]["ee_dz"] is None
    assert by[("model-error", 1)]["plant.added_mass_ca"] == 1.3
    report = (tmp_path / "report.md").read_text()
    assert "## Group `model-error`" in report and (tmp_path / "model_error_plant_added_mass_ca.png").is_file()
    # Run again: nothing to compute, the same table.
    s2 = run_study(QUICK, workers=2, out=tmp_path, master=master, fmu_dir=fmu_dir, dashboard=False,
                   progress=False)  # fmt: skip
    assert s2["computed"] == 0 and s2["reused"] == 8, s2


def test_quick_on_a_separate_scheduler_and_workers(fmu_dir, master, serial, tmp_path):
    cluster = Cluster(tmp_path, 2)
    try:
        out = tmp_path / "out"
        s = run_study(QUICK, scheduler=cluster.address, out=out, master=master, fmu_dir=fmu_dir,
                      progress=False)  # fmt: skip
        assert s["computed"] == 8 and s["failed"] == 0, s
        rows = pq.read_table(out / "results.parquet").to_pylist()
        same_metrics(rows, serial)
        assert len({r["worker"] for r in rows}) == 2, "both workers ran cases"
    finally:
        cluster.stop()
    # The files came from the client: each worker's temp folder named by their hash.
    assert all(p.poll() is not None for p in cluster.procs)


def short_study(path: Path, n: int, stop: float) -> Path:
    values = ", ".join(f"{0.05 * i:.2f}" for i in range(n))
    path.write_text(f"""[study]
name = "short"
stop = {stop}

[[group]]
name = "current"
[group.vary]
"plant.current_ned[1]" = [{values}]
""")
    return path


def test_a_killed_worker_loses_no_case(fmu_dir, master, tmp_path):
    cluster = Cluster(tmp_path, 2)
    try:
        study = short_study(tmp_path / "short.toml", 12, 3.0)
        out = tmp_path / "out"
        result = {}

        def go():
            result["summary"] = run_study(study, scheduler=cluster.address, out=out, master=master,
                                          fmu_dir=fmu_dir, progress=False, batch=1)  # fmt: skip

        th = threading.Thread(target=go)
        th.start()
        # Kill worker 0 while it runs a case: once a part is written (the study is under way)
        # and an aiauv-master process is among the worker's descendants (a case in flight).
        victim = cluster.workers[0]
        deadline = time.monotonic() + 60
        running = []
        while time.monotonic() < deadline:
            if list((out / "parts").glob("part-*.parquet")):
                kids = psutil.Process(victim.pid).children(recursive=True)
                running = [k for k in kids if "aiauv-master" in " ".join(k.cmdline())]
                if running:
                    break
            time.sleep(0.01)
        assert running, "worker 0 never ran a case while the study was under way"
        victim.send_signal(signal.SIGKILL)
        victim.wait(timeout=10)
        for k in running:  # the case the worker ran, orphaned by the kill: ours to stop
            with contextlib.suppress(psutil.NoSuchProcess):
                k.kill()
        th.join(timeout=120)
        assert not th.is_alive(), "the study did not finish"
        s = result["summary"]
        assert s["computed"] == 12 and s["failed"] == 0, s
        rows = pq.read_table(out / "results.parquet").to_pylist()
        assert len(rows) == 12 and all(r["steps"] == 3000 for r in rows)
    finally:
        cluster.stop()


def test_an_interrupted_study_resumes_with_the_missing_cases(fmu_dir, master, tmp_path):
    # 16 cases of 8 s (about 0.4-1.2 s each on one worker): the interruption after the third
    # lands with most of the study still to run. The child gets the default SIGINT action:
    # a test run started in the background of a non-interactive shell (as CI may start it)
    # inherits SIGINT ignored, and Python then never raises KeyboardInterrupt (seen in CI:
    # the study ran to its end and exited 0).
    study = short_study(tmp_path / "short.toml", 16, 8.0)
    out = tmp_path / "out"
    env = dict(os.environ, PYTHONPATH=str(REPO / "study"))
    cmd = [sys.executable, "-m", "aiauv_study", str(study), "--workers", "1", "--out", str(out), "--batch", "1",
           "--no-dashboard", "--master", str(master), "--fmu-dir", str(fmu_dir), "--quiet"]  # fmt: skip
    p = subprocess.Popen(cmd, env=env, stderr=subprocess.PIPE, text=True,
                         preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))  # fmt: skip
    try:
        deadline = time.monotonic() + 90
        while len(list((out / "parts").glob("part-*.parquet"))) < 3 and time.monotonic() < deadline:
            time.sleep(0.02)
        p.send_signal(signal.SIGINT)
        _, err = p.communicate(timeout=60)
    finally:
        if p.poll() is None:
            p.kill()
            p.wait(timeout=10)
    assert p.returncode == 130, err
    assert not (out / "results.parquet").exists()
    done = sum(pq.read_table(f).num_rows for f in (out / "parts").glob("part-*.parquet"))
    assert 3 <= done < 16, f"{done} cases done before the interruption"
    s = run_study(study, workers=1, out=out, master=master, fmu_dir=fmu_dir, dashboard=False, progress=False)
    assert s["reused"] == done and s["computed"] == 16 - done, s
    rows = pq.read_table(out / "results.parquet").to_pylist()
    assert len(rows) == 16 and not any(r["failed"] for r in rows)


def test_a_failing_case_is_recorded_and_the_study_goes_on(fmu_dir, master, tmp_path):
    study = tmp_path / "fail.toml"
    limits = "\n".join(f'"plant.tau_q_max[{j}]" = 1e300\n"controller.tau_q_max[{j}]" = 1e300' for j in range(1, 9))
    study.write_text(f"""[study]
stop = 1.0

[[group]]
name = "singular"
mode = "zip"
[group.set]
{limits}
[group.vary]
"plant.xi0[5]" = [0.0, 1.5]
"plant.zeta0[5]" = [0.0, 1.0]
"controller.xi[5]" = [0.0, 1.5]
""")
    s = run_study(study, workers=1, out=tmp_path / "out", master=master, fmu_dir=fmu_dir, dashboard=False,
                  progress=False)  # fmt: skip
    assert s["computed"] == 2 and s["failed"] == 1, s
    rows = {r["index"]: r for r in pq.read_table(tmp_path / "out" / "results.parquet").to_pylist()}
    assert not rows[0]["failed"] and rows[0]["steps"] == 1000
    assert rows[1]["failed"] and "fmi2DoStep" in rows[1]["failure_message"]
    assert 0 < rows[1]["failure_time"] < 1.0 and rows[1]["exit"] == 1
    assert "failed at t = " in (tmp_path / "out" / "report.md").read_text()


#: Runs one case through the worker in a fresh process, then the master's command line of
#: that case under /usr/bin/time (a child forked from Python would count Python's pages);
#: prints the peak memory of the worker process and of the master's process [kB].
_CASE_MEMORY = r"""
import json, resource, subprocess, sys, tempfile
from pathlib import Path
sys.path.insert(0, sys.argv[1])
from aiauv_study import load_assets, worker
assets = load_assets(Path(sys.argv[2]), Path(sys.argv[3]))
args = ["--stop", sys.argv[4]]
r = worker.run_case({"case_id": "memory", "args": args}, assets)
root = worker.install(assets)
with tempfile.NamedTemporaryFile("r") as f:
    cmd = ["/usr/bin/time", "-f", "%M", "-o", f.name, str(root / worker.MASTER), "case",
           "--system", str(root / worker.SSPS["default"]), *args]
    subprocess.run(cmd, capture_output=True, check=True)
    master = int(f.read().split()[-1])
print(json.dumps({"exit": r["exit"], "master": master,
                  "worker": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss}))
"""


@pytest.mark.skipif(not Path("/usr/bin/time").is_file(), reason="needs /usr/bin/time (Debian: apt-get install time)")
def test_a_case_costs_no_more_memory_the_longer_it_runs(fmu_dir, master):
    """A 600 s case at most 2x the memory of a 20 s one, in the master's process and in the
    worker's (study/README.md gives the measured numbers)."""
    import json

    def peak(stop: str) -> dict:
        p = subprocess.run([sys.executable, "-c", _CASE_MEMORY, str(REPO / "study"), str(master), str(fmu_dir), stop],
                           capture_output=True, text=True, timeout=900)  # fmt: skip
        assert p.returncode == 0, p.stderr[-3000:]
        return json.loads(p.stdout.strip().splitlines()[-1])

    short, long = peak("20"), peak("600")
    print(f"memory of a case, 20 s vs 600 s [kB]: {short} vs {long}")
    assert short["exit"] == 0 and long["exit"] == 0, (short, long)
    assert long["master"] <= 2 * short["master"], (short, long)
    assert long["worker"] <= 2 * short["worker"], (short, long)


def test_the_sensed_system_runs_the_measured_loop(fmu_dir, master, tmp_path):
    # system = "sensed" runs aiauv_tracking_sensed.ssp (plant.xi_measured -> controller.xi):
    # without noise the measured xi is the true one bit for bit, so every metric equals the
    # default system's; with noise the run differs.
    study = tmp_path / "sensed.toml"
    study.write_text("""[study]
stop = 1.0

[[group]]
name = "systems"
mode = "zip"
[group.vary]
system = ["default", "sensed", "sensed"]
"plant.xi_noise_std[1:3]" = [0.0, 0.0, 1e-4]
""")
    s = run_study(study, workers=1, out=tmp_path / "out", master=master, fmu_dir=fmu_dir, dashboard=False,
                  progress=False)  # fmt: skip
    assert s["computed"] == 3 and s["failed"] == 0, s
    rows = {r["index"]: r for r in pq.read_table(tmp_path / "out" / "results.parquet").to_pylist()}
    assert [rows[i]["system"] for i in range(3)] == ["default", "sensed", "sensed"]
    metrics = [k for k in rows[0] if k.startswith(("rms_", "max_", "ee_final")) and isinstance(rows[0][k], float)]
    assert metrics, sorted(rows[0])
    assert all(rows[0][k] == rows[1][k] for k in metrics), [(k, rows[0][k], rows[1][k]) for k in metrics]
    assert any(rows[0][k] != rows[2][k] for k in metrics)


def test_fmi_3_cases_give_the_fmi_2_results(fmu_dir, master, tmp_path):
    # fmi = 3 runs the case through the FMI 3.0 FMUs (aiauv-master case --fmi 3, the 3.0 archives
    # shipped to the workers in 3.0/): the same maths, so every metric equals the 2.0 run's, on
    # the default and the sensed system (with noise, seeded), with a preset; the column says which.
    study = tmp_path / "fmi.toml"
    study.write_text("""[study]
stop = 1.0

[[group]]
name = "versions"
mode = "zip"
[group.vary]
fmi = [2, 3, 2, 3]
system = ["default", "default", "sensed", "sensed"]
preset = ["real-robot", "real-robot", "navigation-grade", "navigation-grade"]
""")
    s = run_study(study, workers=1, out=tmp_path / "out", master=master, fmu_dir=fmu_dir, dashboard=False,
                  progress=False)  # fmt: skip
    assert s["computed"] == 4 and s["failed"] == 0, s
    rows = {r["index"]: r for r in pq.read_table(tmp_path / "out" / "results.parquet").to_pylist()}
    assert [rows[i]["fmi"] for i in range(4)] == [2, 3, 2, 3]
    metrics = [k for k in rows[0] if k.startswith(("rms_", "max_", "ee_final")) and isinstance(rows[0][k], float)]
    assert metrics, sorted(rows[0])
    for a, b in [(0, 1), (2, 3)]:
        assert all(rows[a][k] == rows[b][k] for k in metrics), [(k, rows[a][k], rows[b][k]) for k in metrics]
    assert any(rows[0][k] != rows[2][k] for k in metrics)


BAD = [
    ("bad fmi version", '[group.set]\nfmi = 4', 7, "expected 2 or 3"),
    ("unknown variable", '[group.vary]\n"plant.added_mass_cx" = [1.0]', 7,
     "aiauv_plant.fmu has no variable 'added_mass_cx' (close: added_mass_ca"),
    ("out of range", '[group.vary]\n"controller.control_law" = [0, 5]', 7,
     "expected a value in the FMU's range [0.0, 1.0]"),
    ("wrong type", '[group.set]\n"plant.added_mass_ca" = "big"', 7, "expected a finite number (Real)"),
    ("integer expected", '[group.vary]\n"controller.measurement_gate_samples" = [1.5]', 7, "expected an integer"),
    ("empty grid", '[group.vary]\n"plant.added_mass_ca" = []', 7, "empty list: a grid axis needs at least one value"),
    ("typo in a group key", '[group.vray]\n"plant.added_mass_ca" = [1.0]', 6, "unknown key 'vray' (did you mean 'vary'?)"),
    ("unknown setting", '[group.vary]\nordring = ["jacobi"]', 7, "unknown setting 'ordring' (did you mean 'ordering'?)"),
    ("bad ordering", '[group.vary]\nordering = ["jacoby"]', 7, 'expected "gauss-seidel" or "jacobi"'),
    ("bad system", '[group.set]\nsystem = "measured"', 7, 'expected "default" or "sensed"'),
    ("bad preset", '[group.set]\npreset = "paper"', 7, 'expected "real-robot" or "noisy-measurements"'),
    ("bad preset in a list", '[group.set]\npreset = ["real-robot", "paper"]', 7, "or a list of them applied in order"),
    ("output variable", '[group.vary]\n"plant.xi[1]" = [0.0]', 7, "has causality output"),
    ("bad index range", '[group.set]\n"plant.xi0[3:1]" = 0.0', 7, "index range [a:b] needs 1 <= a <= b"),
    ("range past the end", '[group.set]\n"plant.xi0[10:15]" = 0.0', 7, "has no variable 'xi0[15]'"),
    ("random without seed", 'mode = "random"\ndraws = 3\n[group.vary]\n"plant.added_mass_ca" = {relative = 0.5}', 4,
     "needs seed = N"),
    ("relative around 0", 'mode = "random"\ndraws = 3\nseed = 1\n[group.vary]\n"plant.current_ned[1]" = {relative = 0.5}',
     10, "its default is 0"),
    ("zip of unequal lists", 'mode = "zip"\n[group.vary]\n"plant.added_mass_ca" = [1.0, 1.1]\n"plant.drag_cross_cd" = [1.0]',
     9, "needs lists of one length"),
    ("step that does not divide", '[group.set]\nstep = 0.003', 4, "does not divide the stop time"),
    ("not TOML", '[group.vary]\n"plant.added_mass_ca" = [1.0,', 7, "not valid TOML"),
    ("set_at not a list", '[group.set]\nset_at = 20.0', 7, "expected a list of timed changes"),
    ("set_at negative time", '[group.set]\nset_at = [{t = -1.0, "plant.current_ned[1]" = 0.0}]', 7,
     "t = -1.0: expected the time of the change in seconds, a finite number >= 0"),
    ("set_at without time", '[group.set]\nset_at = [{"plant.current_ned[1]" = 0.0}]', 7, "t = None"),
    ("set_at of nothing", '[group.set]\nset_at = [{t = 20.0}]', 7, "the change at t = 20.0 sets nothing"),
    ("set_at unknown input", '[group.set]\nset_at = [{t = 20.0, "plant.current_nde[1]" = 0.0}]', 7,
     "aiauv_plant.fmu has no variable 'current_nde[1]'"),
    ("set_at fixed parameter", '[group.set]\nset_at = [{t = 20.0, "plant.added_mass_ca" = 1.0}]', 7,
     "plant.added_mass_ca has causality parameter and variability fixed"),
    ("set_at connected input", '[group.set]\nset_at = [{t = 20.0, "plant.tau_thr[1]" = 0.0}]', 7,
     "plant.tau_thr[1] is connected to controller.tau_thr[1]"),
    ("set_at special key", '[group.set]\nset_at = [{t = 20.0, stop = 30.0}]', 7, "'stop' cannot change during a run"),
    ("set_at in a vary list", '[group.vary]\nset_at = [[{t = 1e400, "plant.current_ned[1]" = 0.0}]]', 7,
     "t = inf"),
]  # fmt: skip


@pytest.mark.parametrize("what, body, line, message", BAD, ids=[b[0] for b in BAD])
def test_bad_study_files_name_file_line_and_expectation(variables, tmp_path, what, body, line, message):
    f = tmp_path / "bad.toml"
    f.write_text(f'[study]\nstop = 1.0\n\n[[group]]\nname = "g"\n{body}\n')
    with pytest.raises(StudyError) as e:
        load_study(f, variables)
    text = str(e.value)
    assert text.startswith(f"{f}:{line}: "), text
    assert message in text, text


def test_the_shipped_studies_validate(variables):
    # Every shipped study file, the ones a new study adds included.
    shipped = sorted(p.stem for p in (REPO / "studies").glob("*.toml"))
    assert shipped == ["current-off", "disturbances", "envelope", "model-error", "quick", "real-robot",
                       "real-robot-disturbances", "sensors"], shipped  # fmt: skip
    for name in shipped:
        s = load_study(REPO / "studies" / f"{name}.toml", variables)
        assert s.cases, name
    sensors = {g["name"]: g["cases"] for g in load_study(REPO / "studies" / "sensors.toml", variables).groups}
    assert sensors == {"paper-and-pd": 16, "real-robot": 8, "real-sensors": 8, "current": 16, "model-error": 4,
                       "thruster-lag": 4, "drift": 2, "noise-level": 7, "noise-level-paper-and-pd": 14,
                       "noise-level-real-robot": 7}, sensors  # fmt: skip
    sizes = {g["name"]: g["cases"] for g in load_study(REPO / "studies" / "envelope.toml", variables).groups}
    assert sizes == {"axes": 96, "combined": 80}
    assert len(load_study(REPO / "studies" / "model-error.toml", variables).cases) == 400
    groups = {g["name"]: g["cases"] for g in load_study(REPO / "studies" / "disturbances.toml", variables).groups}
    assert groups == {
        "current": 50,
        "thruster-lag": 10,
        "sensor-noise": 8,
        "sensor-noise-settings": 8,
        "thruster-failure": 14,
    }, groups
    off = load_study(REPO / "studies" / "current-off.toml", variables).cases
    assert len(off) == 48 and all(c.inputs["set_at"] == [{"t": 20.0, "set": {"plant.current_ned[1]": 0.0,
                                                                               "plant.current_ned[2]": 0.0}}]
                                  for c in off)  # fmt: skip


def test_timed_changes_become_set_at_arguments(variables, tmp_path):
    """A `set_at` schedule reaches the master as --set-at T:C.V=X, in the order given, and a
    case without one keeps its id (the key is left out of the canonical inputs)."""
    f = tmp_path / "timed.toml"
    f.write_text('[study]\nstop = 40.0\n\n[[group]]\nname = "off"\n[group.set]\n'
                 'set_at = [{t = 20, "plant.current_ned[1:2]" = 0.0}, {t = 30.0, "plant.current_ned[3]" = 0.1}]\n'
                 '[[group]]\nname = "none"\n')  # fmt: skip
    s = load_study(f, variables)
    timed, plain = s.cases
    args = timed.master_args()
    changes = [args[i + 1] for i, a in enumerate(args) if a == "--set-at"]
    assert changes == ["20.0:plant.current_ned[1]=0.0", "20.0:plant.current_ned[2]=0.0",
                       "30.0:plant.current_ned[3]=0.1"]  # fmt: skip
    assert "--set-at" not in plain.master_args() and "set_at" not in plain.inputs


def test_a_preset_sets_what_the_master_lists(fmu_dir, master, variables, tmp_path):
    """`preset` names the master's presets (`aiauv-master presets`, from the Rust settings
    the closed-loop tests run); a case with one runs exactly as with its parameters spelt out
    as --set values, and a case without one keeps its id."""
    listed = subprocess.run([master, "presets"], capture_output=True, text=True, timeout=60)
    assert listed.returncode == 0, listed.stderr
    names = [line.split(":")[0] for line in listed.stdout.splitlines() if not line.startswith(" ")]
    assert tuple(names) == PRESETS
    one = subprocess.run([master, "presets", "real-robot"], capture_output=True, text=True, timeout=60)
    params = dict(line.split("=", 1) for line in one.stdout.split())
    assert params["controller.ik_level_gain"] == "4.0" and params["controller.anti_windup"] == "2", params
    spelt = ", ".join(f'"{k}" = {v}' for k, v in params.items())
    f = tmp_path / "preset.toml"
    f.write_text(f'[study]\nstop = 2.0\n\n[[group]]\nname = "named"\n[group.set]\npreset = "real-robot"\n'
                 f'[[group]]\nname = "spelt"\n[group.set]\n{spelt.replace(", ", chr(10))}\n'
                 '[[group]]\nname = "none"\n')  # fmt: skip
    s = load_study(f, variables)
    named, spelt_out, none = s.cases
    args = named.master_args()
    assert args[args.index("--preset") + 1] == "real-robot" and "--set" not in args
    assert "preset" not in none.inputs and "--preset" not in none.master_args()
    both = tmp_path / "both.toml"
    both.write_text('[study]\nstop = 2.0\n\n[[group]]\nname = "both"\n[group.set]\n'
                    'preset = ["real-robot", "noisy-measurements"]\n"controller.sta_bandwidth" = 6.0\n')  # fmt: skip
    args = load_study(both, variables).cases[0].master_args()
    assert [args[k + 1] for k, a in enumerate(args) if a == "--preset"] == ["real-robot", "noisy-measurements"]
    assert args.index("--preset") < args.index("--set")
    out = run_study(f, workers=1, out=tmp_path / "out", master=master, fmu_dir=fmu_dir, dashboard=False,
                    progress=False)  # fmt: skip
    assert out["computed"] == 3 and out["failed"] == 0, out
    rows = {r["group"]: r for r in pq.read_table(tmp_path / "out" / "results.parquet").to_pylist()}
    assert rows["named"]["preset"] == "real-robot" and rows["none"]["preset"] is None
    metrics = [k for k in rows["named"] if k.startswith(("rms_", "max_", "thrust_")) and isinstance(rows["named"][k], float)]
    assert metrics
    assert all(rows["named"][k] == rows["spelt"][k] for k in metrics)
    # and the preset changes the run (the CLIK's 0.03 m/s against 0.1 m/s)
    assert any(rows["named"][k] != rows["none"][k] for k in metrics)


def test_random_draws_are_seeded(variables):
    a = load_study(REPO / "studies" / "envelope.toml", variables)
    b = load_study(REPO / "studies" / "envelope.toml", variables)
    assert [c.case_id for c in a.cases] == [c.case_id for c in b.cases]
    for c in a.cases:
        if c.group == "combined":
            off = c.inputs["ee_offset"]
            assert math.dist(off[:3], [0, 0, 0]) <= 1.0 and math.dist(off[3:], [0, 0, 0]) <= 0.5


def test_a_scheduler_that_does_not_answer_is_an_error_within_seconds(fmu_dir, master, tmp_path):
    t0 = time.monotonic()
    with pytest.raises(RunError, match="no Dask scheduler answers at tcp://127.0.0.1:"):
        run_study(QUICK, scheduler=f"tcp://127.0.0.1:{free_port()}", out=tmp_path, master=master,
                  fmu_dir=fmu_dir, progress=False, connect_timeout=2.0)  # fmt: skip
    assert time.monotonic() - t0 < 15


def test_the_report_compares_control_laws_case_by_case(tmp_path):
    """controller.control_law is not in the FMUs yet: the report's law comparison and
    its figures are checked on a made-up results table."""
    import types

    import pyarrow as pa

    from aiauv_study.report import write_report
    from aiauv_study.spec import Case

    cases, rows = [], []
    for i, (cur, law) in enumerate([(c, law) for c in (0.0, 0.3, 0.6) for law in (0, 1)]):
        swept = {"plant.current_ned[1]": cur, "controller.control_law": law}
        cases.append(Case(group="g", index=i, inputs={}, swept=swept))
        settled = not (law == 1 and cur == 0.6)
        rows.append({"group": "g", "index": i, "case_id": f"c{i}", "ordering": "gauss-seidel", "start": "bent",
                     "plant.current_ned[1]": cur, "controller.control_law": law, "ee_dx": None,
                     "settled": settled, "failed": False, "failure_message": None, "failure_time": None,
                     "t_s": (9.0 + cur + law) if settled else None, "worst_after_ratio": 2.0 + law,
                     "max_thrust": 20.0 + 10 * cur, "max_joint_torque": 4.0, "thrust_tv_last5": 1.0,
                     "thrust_energy": 100.0, "final_ee_position_error": 1e-6 if settled else 0.01})  # fmt: skip
    import pyarrow.parquet as pqw

    pqw.write_table(pa.Table.from_pylist(rows), tmp_path / "results.parquet")
    study = types.SimpleNamespace(name="laws", description="", path="laws.toml", cases=cases,
                                  groups=[{"name": "g", "description": "", "mode": "grid",
                                           "keys": ["plant.current_ned[1]", "controller.control_law"], "cases": 6}])  # fmt: skip
    text = write_report(study, tmp_path).read_text()
    assert "### Control laws case by case: super-twisting (controller.control_law = 0) vs PD" in text
    assert "super-twisting wins 3, PD wins 0, 0 ties." in text, text
    assert "| plant.current_ned[1] = 0.6 | 9.600 | - | 2 | 3 | super-twisting | only it settles |" in text, text
    assert "t_s 1.000 s earlier" in text
    assert (tmp_path / "g_plant_current_ned_1.png").is_file()


def test_the_report_overlays_groups_that_sweep_the_same_variable(tmp_path):
    """Two groups sweeping the same noise level with different controllers (as
    studies/sensors.toml's noise-level groups do): one overlay figure against it, a line per
    group, with the perfect sensor's 0 on the axis; a variable only one group sweeps gets
    none. Made-up results."""
    import types

    import pyarrow as pa
    import pyarrow.parquet as pqw

    from aiauv_study.report import write_report
    from aiauv_study.spec import Case

    key = "plant.xi_noise_std[1:3]"
    cases, rows = [], []
    for gi, g in enumerate(["quiet", "loud"]):
        for i, noise in enumerate([0.0, 1e-4, 1e-3]):
            cases.append(Case(group=g, index=i, inputs={}, swept={key: noise, "plant.buoyancy_ratio": 1.0}))
            rows.append({"group": g, "index": i, "case_id": f"{g}{i}", "ordering": "gauss-seidel", "start": "bent",
                         "plant.xi_noise_std[1]": noise, "plant.buoyancy_ratio": 1.0, "ee_dx": None,
                         "settled": True, "failed": False, "failure_message": None, "failure_time": None,
                         "t_s": 10.0, "worst_after_ratio": 1.0, "max_thrust": 20.0, "max_joint_torque": 4.0,
                         "thrust_tv_last5": 1.0 + noise * 1e4 * (1 + gi), "thrust_p2p_last5": 0.1 + noise * 1e3,
                         "thrust_energy": 100.0, "final_ee_position_error": 1e-6 + noise})  # fmt: skip
    pqw.write_table(pa.Table.from_pylist(rows), tmp_path / "results.parquet")
    groups = [{"name": g, "description": "", "mode": "zip", "keys": [key], "cases": 3} for g in ("quiet", "loud")]
    groups[0]["keys"] = [key, "plant.buoyancy_ratio"]
    study = types.SimpleNamespace(name="noise", description="", path="noise.toml", cases=cases, groups=groups)
    text = write_report(study, tmp_path).read_text()
    assert f"## Against `{key}`, groups overlaid" in text, text
    assert "The groups `quiet`, `loud` sweep" in text
    figures = sorted(p.name for p in tmp_path.glob("across_*.png"))
    assert figures == ["across_plant_xi_noise_std_1_3.png"], figures
    assert "](across_plant_xi_noise_std_1_3.png)" in text
    assert "Against `plant.buoyancy_ratio`" not in text
