"""python -m aiauv_study STUDY_FILE [--scheduler ADDRESS] [--workers N] [--out DIR] ..."""

from __future__ import annotations

import argparse
import sys


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m aiauv_study",
                                description="Run a robustness study of the AIAUV FMUs on Dask.")
    p.add_argument("study", help="the study file (TOML), e.g. studies/quick.toml")
    p.add_argument("--scheduler", metavar="ADDRESS",
                   help="an existing Dask scheduler, e.g. tcp://10.0.0.5:8786 [default: a local cluster]")
    p.add_argument("--workers", type=int, metavar="N",
                   help="worker processes of the local cluster [default: one per core]")
    p.add_argument("--out", metavar="DIR", help="results folder [default: out/study/<study name>]")
    p.add_argument("--master", metavar="FILE", help="the aiauv-master binary [default: target/release/aiauv-master]")
    p.add_argument("--fmu-dir", metavar="DIR", help="the packaged FMUs and .ssp [default: target/fmu]")
    p.add_argument("--no-dashboard", action="store_true", help="start the local cluster without its dashboard")
    p.add_argument("--batch", type=int, default=20, metavar="N", help="cases per Parquet part file [default: 20]")
    p.add_argument("--timeout", type=float, metavar="S", help="give up a case after S seconds of wall time")
    p.add_argument("--check", action="store_true", help="only validate the study file and list its groups")
    p.add_argument("--quiet", action="store_true", help="no progress output")
    a = p.parse_args(argv)

    from .runner import RunError, default_fmu_dir, run_study
    from .spec import StudyError

    try:
        if a.check:
            from pathlib import Path

            from .fmu import read_components
            from .spec import load_study

            s = load_study(a.study, read_components(Path(a.fmu_dir) if a.fmu_dir else default_fmu_dir()))
            for g in s.groups:
                print(f"{g['name']}: {g['cases']} cases ({g['mode']}: {', '.join(g['keys']) or 'defaults'})")
            print(f"{len(s.cases)} cases, {len({c.case_id for c in s.cases})} distinct")
            return 0
        summary = run_study(a.study, scheduler=a.scheduler, workers=a.workers, out=a.out, master=a.master,
                            fmu_dir=a.fmu_dir, dashboard=not a.no_dashboard, batch=a.batch,
                            timeout=a.timeout, progress=not a.quiet)
    except StudyError as e:
        print(f"aiauv-study: error: {e}", file=sys.stderr)
        return 2
    except RunError as e:
        print(f"aiauv-study: error: {e}", file=sys.stderr)
        return 2
    if summary["interrupted"]:
        return 130
    return 0


if __name__ == "__main__":
    sys.exit(main())
