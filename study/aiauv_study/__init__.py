"""aiauv_study: robustness studies of the AIAUV FMUs on Dask (study/README.md).

    from aiauv_study import run_study
    summary = run_study("studies/quick.toml", workers=2, out="out/study/quick")

One case is one run of the Rust master (`aiauv-master case`); a study file (TOML)
lists groups of cases; results go to a Parquet file and a report with figures.
"""

from .runner import RunError, default_fmu_dir, default_master, load_assets, run_study
from .spec import Case, Study, StudyError, load_study

__all__ = ["Case", "RunError", "Study", "StudyError", "default_fmu_dir", "default_master",
           "load_assets", "load_study", "run_study"]
