"""Results on disk: Parquet part files written as cases finish, merged at the end.

<out>/parts/part-<n>.parquet hold one row per computed case (case_id, the assets
digest, the metrics, the worker); <out>/results.parquet, written at the end, one row per
case of the study (group, index, every input, every metric). A rerun reads both and
computes only the cases whose id (a hash of the inputs) is not there for the same
assets (master binary, FMUs, .ssp), and those that gave no answer (exit -1: the worker
could not run it, or it timed out).
"""

from __future__ import annotations

from pathlib import Path

import pyarrow as pa
import pyarrow.parquet as pq

from .spec import preset_list, set_at_args

DOFS = ("x", "y", "z", "phi", "theta", "psi", "q1", "q2", "q3", "q4", "q5", "q6", "q7", "q8")
PER_DOF = ("after_max", "after_ratio", "before_max", "rms_error")
SCALARS = [
    ("failed", pa.bool_()), ("failure_message", pa.string()), ("failure_time", pa.float64()),
    ("settled", pa.bool_()), ("t_s", pa.float64()), ("steps", pa.int64()), ("steps_total", pa.int64()),
    ("end_time", pa.float64()),
    ("initial_ee_position_error", pa.float64()), ("initial_ee_orientation_error", pa.float64()),
    ("final_ee_position_error", pa.float64()), ("final_ee_orientation_error", pa.float64()),
    ("max_thrust", pa.float64()), ("max_joint_torque", pa.float64()),
    ("thrust_tv_run", pa.float64()), ("thrust_tv_last5", pa.float64()), ("thrust_p2p_last5", pa.float64()),
    ("thrust_energy", pa.float64()), ("worst_after_ratio", pa.float64()),
    ("max_ee_position_error", pa.float64()), ("max_ee_orientation_error", pa.float64()),
    ("last_change_time", pa.float64()),
    ("max_ee_position_error_before_last_change", pa.float64()),
    ("max_ee_orientation_error_before_last_change", pa.float64()),
    ("max_ee_position_error_after_last_change", pa.float64()),
    ("max_ee_orientation_error_after_last_change", pa.float64()),
    ("t_s_after_last_change", pa.float64()),
    ("saturated_steps", pa.float64()), ("saturated_time", pa.float64()), ("last_saturated", pa.float64()),
    ("saturated_after_settling", pa.float64()),
]  # fmt: skip
VECTORS = ("ee_setpoint", "ee_start")
TIMES = [("wall_time", pa.float64()), ("loop_time", pa.float64()), ("process_wall", pa.float64())]


def metric_fields() -> list[pa.Field]:
    f = [pa.field(n, t) for n, t in SCALARS]
    f += [pa.field(f"{m}_{d}", pa.float64()) for m in PER_DOF for d in DOFS]
    f += [pa.field(f"{v}_{i}", pa.float64()) for v in VECTORS for i in range(1, 7)]
    f += [pa.field("warnings", pa.string()), pa.field("exit", pa.int64()), pa.field("worker", pa.string())]
    f += [pa.field(n, t) for n, t in TIMES]
    return f


PART_SCHEMA = pa.schema([pa.field("case_id", pa.string()), pa.field("assets", pa.string())] + metric_fields())
METRIC_NAMES = [f.name for f in metric_fields()]


def flatten(result: dict, assets: str) -> dict:
    """One worker result (worker.run_case) to a row of PART_SCHEMA."""
    m = result.get("metrics") or {}
    row = {"case_id": result["case_id"], "assets": assets, "exit": result["exit"],
           "worker": result.get("worker"), "process_wall": result.get("process_wall")}  # fmt: skip
    for n, _ in SCALARS:
        row[n] = m.get(n)
    for p in PER_DOF:
        d = m.get(p) or {}
        for k in DOFS:
            row[f"{p}_{k}"] = d.get(k)
    ratios = [row[f"after_ratio_{k}"] for k in DOFS if row[f"after_ratio_{k}"] is not None]
    row["worst_after_ratio"] = max(ratios) if ratios else None
    for v in VECTORS:
        vals = m.get(v) or [None] * 6
        for i in range(6):
            row[f"{v}_{i + 1}"] = vals[i]
    row["warnings"] = "\n".join(m.get("warnings") or []) or None
    for n in ("wall_time", "loop_time"):
        row[n] = m.get(n)
    if result.get("error"):  # no JSON from the master: a failed case with its message
        row["failed"] = True
        row["settled"] = False
        row["failure_message"] = result["error"]
    return row


class Store:
    def __init__(self, out: Path):
        self.out = Path(out)
        self.parts = self.out / "parts"
        self.parts.mkdir(parents=True, exist_ok=True)
        self.pending: list[dict] = []
        existing = sorted(self.parts.glob("part-*.parquet"))
        self.next = 1 + max((int(p.stem.split("-")[1]) for p in existing), default=0)

    def done(self, assets: str) -> dict[str, dict]:
        """case_id -> row of every case already computed with these assets."""
        rows: dict[str, dict] = {}
        files = sorted(self.parts.glob("part-*.parquet"))
        merged = self.out / "results.parquet"
        for f in ([merged] if merged.is_file() else []) + files:
            try:
                t = pq.read_table(f)
            except Exception:  # a part cut short by a hard kill: its cases run again
                continue
            names = set(t.column_names)
            if not {"case_id", "assets"} <= names:
                continue
            for r in t.to_pylist():
                # exit -1: the case did not run to an answer (worker lost, timeout):
                # it is tried again on a rerun.
                if r["assets"] == assets and r.get("exit") != -1:
                    rows[r["case_id"]] = {k: r.get(k) for k in ["case_id", "assets"] + METRIC_NAMES}
        return rows

    def add(self, row: dict):
        self.pending.append(row)

    def flush(self):
        if not self.pending:
            return
        t = pa.Table.from_pylist(self.pending, schema=PART_SCHEMA)
        path = self.parts / f"part-{self.next:05d}.parquet"
        tmp = path.with_suffix(".tmp")
        pq.write_table(t, tmp)
        tmp.rename(path)
        self.next += 1
        self.pending = []

    def merge(self, study, input_columns: list[tuple[str, pa.DataType]], rows: dict[str, dict]) -> Path:
        """results.parquet: one row per case of the study, inputs then metrics; the
        parts are removed once it is written."""
        fields = [pa.field("group", pa.string()), pa.field("index", pa.int64()),
                  pa.field("case_id", pa.string()), pa.field("assets", pa.string())]  # fmt: skip
        fields += [pa.field(n, t) for n, t in input_columns]
        fields += metric_fields()
        schema = pa.schema(fields)
        out = []
        for c in study.cases:
            r = {"group": c.group, "index": c.index, "case_id": c.case_id}
            r.update(input_row(c))
            m = rows.get(c.case_id, {})
            r["assets"] = m.get("assets")
            for n in METRIC_NAMES:
                r[n] = m.get(n)
            out.append(r)
        t = pa.Table.from_pylist(out, schema=schema)
        path = self.out / "results.parquet"
        tmp = path.with_suffix(".tmp")
        pq.write_table(t, tmp)
        tmp.rename(path)
        for p in self.parts.glob("part-*.parquet"):
            p.unlink()
        return path


def input_row(case) -> dict:
    """The inputs of a case as columns: stop, step, ordering, start, system, fmi, preset (names
    joined by "+", null without one), settle, the timed
    changes (`set_at`: the master's --set-at values separated by spaces, null without
    any), the end-effector offset (ee_dx ... ee_dyaw, null when the scenario's set-point
    is used) and every FMU start value it sets."""
    i = case.inputs
    r = {"stop": i["stop"], "step": i["step"], "ordering": i["ordering"], "start": i["start"],
         "system": i.get("system", "default"), "fmi": i.get("fmi", 2), "preset": "+".join(preset_list(i.get("preset"))) or None,
         "settle_position": i["settle"][0], "settle_orientation": i["settle"][1],
         "set_at": " ".join(set_at_args(i.get("set_at", []))) or None}  # fmt: skip
    off = i["ee_offset"]
    for k, a in enumerate(("dx", "dy", "dz", "droll", "dpitch", "dyaw")):
        r[f"ee_{a}"] = None if off is None else float(off[k])
    r.update(i["set"])
    return r


def input_columns(study, variables) -> list[tuple[str, pa.DataType]]:
    cols = [("stop", pa.float64()), ("step", pa.float64()), ("ordering", pa.string()), ("start", pa.string()),
            ("system", pa.string()), ("fmi", pa.int64()), ("preset", pa.string()), ("settle_position", pa.float64()), ("settle_orientation", pa.float64()),
            ("set_at", pa.string())]  # fmt: skip
    cols += [(f"ee_{a}", pa.float64()) for a in ("dx", "dy", "dz", "droll", "dpitch", "dyaw")]
    names: dict[str, pa.DataType] = {}
    for c in study.cases:
        for k in c.inputs["set"]:
            if k not in names:
                comp, _, var = k.partition(".")
                ty = variables[comp][var].type
                names[k] = {"Real": pa.float64(), "Integer": pa.int64(), "Boolean": pa.bool_()}[ty]
    return cols + sorted(names.items())
