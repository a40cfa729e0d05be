"""The study runner: validate, start or join a Dask cluster, run the missing cases,
store results as they come, write the report."""

from __future__ import annotations

import math
import os
import sys
import time
from pathlib import Path

from . import worker
from .fmu import COMPONENTS, read_components
from .results import Store, flatten, input_columns
from .spec import StudyError, load_study

REPO = Path(__file__).resolve().parents[2]


class RunError(Exception):
    """The study cannot run (missing files, no scheduler): the message says what to do."""


def _target_dir() -> Path:
    t = os.environ.get("CARGO_TARGET_DIR")
    return Path(t).resolve() if t else REPO / "target"


def default_master() -> Path:
    return Path(os.environ.get("AIAUV_MASTER", _target_dir() / "release" / worker.MASTER))


def default_fmu_dir() -> Path:
    return Path(os.environ.get("AIAUV_FMU_DIR", _target_dir() / "fmu"))


def load_assets(master: Path, fmu_dir: Path) -> dict:
    """{"digest", "files": {name: bytes}}: what a worker needs to run a case."""
    paths = {worker.MASTER: master}
    paths.update({f: fmu_dir / f for f in worker.SSPS.values()})
    paths.update({f: fmu_dir / f for f in COMPONENTS.values()})
    # The FMI 3.0 builds, in 3.0/ beside the 2.0 ones as the master's --fmi 3 looks for them.
    paths.update({f"3.0/{f}": fmu_dir / "3.0" / f for f in COMPONENTS.values()})
    missing = [str(p) for p in paths.values() if not p.is_file()]
    if missing:
        raise RunError(f"missing {', '.join(missing)}: run `cargo xtask package-fmu` and "
                       "`cargo build --release -p aiauv-master` (or `cargo xtask study`, which does both)")  # fmt: skip
    files = {n: p.read_bytes() for n, p in paths.items()}
    return {"digest": worker.assets_digest(files), "files": files}


def _fmt_time(s: float) -> str:
    if not math.isfinite(s):
        return "?"
    s = int(round(s))
    return f"{s // 3600}:{s % 3600 // 60:02d}:{s % 60:02d}"


class Progress:
    def __init__(self, total: int, reused: int, enabled: bool):
        self.total, self.reused, self.enabled = total, reused, enabled
        self.done = self.failed = 0
        self.t0 = time.monotonic()
        self.last = 0.0

    def update(self, failed: bool, force: bool = False):
        self.done += 1
        self.failed += failed
        now = time.monotonic()
        if self.enabled and (force or now - self.last >= 1.0 or self.done == self.total):
            self.last = now
            el = now - self.t0
            rate = self.done / el * 60 if el > 0 else float("nan")
            eta = (self.total - self.done) / (self.done / el) if self.done and el > 0 else float("nan")
            print(f"aiauv-study: {self.done}/{self.total} cases, {self.failed} failed, {rate:.1f} cases/min, "
                  f"elapsed {_fmt_time(el)}, ETA {_fmt_time(eta)}", file=sys.stderr, flush=True)  # fmt: skip


def _task():
    """The task function, sent by value: a local function cannot be pickled by
    reference, so Dask falls back to cloudpickle, which (worker registered by value)
    carries worker.run_case's code with it. Scheduler and workers then need no
    aiauv_study installed."""
    run_case = worker.run_case

    def aiauv_case(case: dict, assets: dict, timeout: float | None = None) -> dict:
        return run_case(case, assets, timeout)

    return aiauv_case


def _connect(scheduler: str | None, workers: int | None, dashboard: bool, connect_timeout: float):
    from dask.distributed import Client, LocalCluster

    if scheduler:
        try:
            client = Client(scheduler, timeout=connect_timeout)
        except (OSError, TimeoutError) as e:
            raise RunError(f"no Dask scheduler answers at {scheduler} within {connect_timeout:g} s ({e}); "
                           f"start one with `dask scheduler` and workers with `dask worker {scheduler}`, "
                           "or leave out --scheduler for a local cluster") from None  # fmt: skip
        return client, None
    n = workers or os.cpu_count() or 1
    cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, host="127.0.0.1",
                           dashboard_address="127.0.0.1:0" if dashboard else None)  # fmt: skip
    return Client(cluster), cluster


def run_study(path, scheduler: str | None = None, workers: int | None = None, out=None, *,
              master=None, fmu_dir=None, dashboard: bool = True, batch: int = 20,
              flush_seconds: float = 30.0, timeout: float | None = None, progress: bool = True,
              report: bool = True, connect_timeout: float = 5.0, _stop_after: int | None = None) -> dict:  # fmt: skip
    """Runs the study file `path` on Dask; returns a summary dict.

    scheduler: address of an existing scheduler (tcp://host:port); None starts a
    LocalCluster of `workers` processes (default: one per core), one thread each, on
    127.0.0.1. out: the results folder (default out/study/<study name>). Cases whose
    id is in out/ already (same inputs, same assets) are not run again.
    """
    path = Path(path)
    master = Path(master) if master else default_master()
    fmu_dir = Path(fmu_dir) if fmu_dir else default_fmu_dir()
    for f in COMPONENTS.values():
        if not (fmu_dir / f).is_file():
            raise RunError(f"{fmu_dir / f} does not exist: run `cargo xtask package-fmu` (or `cargo xtask study`)")
    variables = read_components(fmu_dir)
    study = load_study(path, variables)  # every error before anything runs
    out = Path(out) if out else REPO / "out" / "study" / study.name
    assets = load_assets(master, fmu_dir)
    store = Store(out)
    done = store.done(assets["digest"])
    unique: dict[str, object] = {}
    for c in study.cases:
        unique.setdefault(c.case_id, c)
    todo = [c for cid, c in unique.items() if cid not in done]
    if _stop_after is not None:
        todo = todo[:_stop_after]
    summary = {"study": study.name, "cases": len(study.cases), "unique": len(unique),
               "reused": len(unique) - len([c for c in unique if c not in done]),
               "computed": 0, "failed": 0, "out": str(out), "interrupted": False,
               "dashboard": None}  # fmt: skip
    if progress:
        print(f"aiauv-study: {study.name}: {len(study.cases)} cases in {len(study.groups)} groups, "
              f"{summary['reused']} already in {out}, {len(todo)} to run", file=sys.stderr, flush=True)  # fmt: skip
    t0 = time.monotonic()
    if todo:
        client, cluster = _connect(scheduler, workers, dashboard, connect_timeout)
        futures = []
        try:
            import cloudpickle
            from dask.distributed import as_completed

            cloudpickle.register_pickle_by_value(worker)
            link = getattr(client, "dashboard_link", None) if dashboard else None
            summary["dashboard"] = link
            nworkers = len(client.scheduler_info().get("workers", {}))
            if progress:
                where = scheduler or "a local cluster"
                print(f"aiauv-study: {where}, {nworkers} workers" + (f"; dashboard {link}" if link else ""),
                      file=sys.stderr, flush=True)  # fmt: skip
            afut = client.scatter([assets], broadcast=True)[0]
            payload = [{"case_id": c.case_id, "args": c.master_args(),
                        "system": c.inputs.get("system", "default")} for c in todo]  # fmt: skip
            futures = client.map(_task(), payload, assets=afut, timeout=timeout, pure=False,
                                 key=[f"aiauv-case-{c.case_id}-{os.getpid()}-{int(t0)}" for c in todo])  # fmt: skip
            prog = Progress(len(todo), summary["reused"], progress)
            last_flush = time.monotonic()
            for fut in as_completed(futures):
                try:
                    res = fut.result()
                except Exception as e:  # the worker could not run the case at all
                    cid = fut.key.split("-")[2]
                    res = {"case_id": cid, "exit": -1, "metrics": None,
                           "error": f"worker error: {type(e).__name__}: {e}", "worker": None}  # fmt: skip
                row = flatten(res, assets["digest"])
                done[row["case_id"]] = row
                store.add(row)
                summary["computed"] += 1
                summary["failed"] += bool(row["failed"])
                prog.update(bool(row["failed"]))
                if len(store.pending) >= batch or time.monotonic() - last_flush >= flush_seconds:
                    store.flush()
                    last_flush = time.monotonic()
        except KeyboardInterrupt:
            summary["interrupted"] = True
            print("aiauv-study: interrupted; the cases done so far are kept, a rerun computes the rest",
                  file=sys.stderr, flush=True)  # fmt: skip
        finally:
            store.flush()
            for f in futures:
                f.cancel()
            client.close(timeout=10)
            if cluster is not None:
                cluster.close(timeout=10)
    summary["wall"] = time.monotonic() - t0
    if summary["interrupted"] or _stop_after is not None:
        return summary
    summary["results"] = str(store.merge(study, input_columns(study, variables), done))
    summary["failed_total"] = sum(bool(done[c.case_id].get("failed")) for c in study.cases)
    if report:
        from .report import write_report

        summary["report"] = str(write_report(study, out))
    if progress:
        print(f"aiauv-study: wrote {summary['results']}" + (f" and {summary.get('report')}" if report else ""),
              file=sys.stderr, flush=True)  # fmt: skip
    return summary


__all__ = ["RunError", "StudyError", "run_study", "load_assets", "default_master", "default_fmu_dir"]
