"""The closed-loop verdict of every tier, for the Python tests (fmpy, libcosim): the same
definitions as the Rust crate's `aiauv_dynamics::verdict` (dynamics/src/verdict.rs), which the
Rust master's report and case JSON use; test_scenario_masters.py checks that both give the
same verdict on the same run.

- Settled: the end effector inside the band (1 mm position error, 1 mrad orientation error
  against the set-point) from t_s to the end of the run, for at least SETTLE_DWELL (5 s) of
  recorded time; t_s is the time of the last entry into the band (the first sample if it
  never left it).
- Saturated: a sample on which a command reached its limit, counted before any clamp (on a
  packaged FMU's outputs: |command| >= the limit, since the allocation clips to exactly it).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

SETTLE_POSITION = 1e-3
SETTLE_ORIENTATION = 1e-3
SETTLE_DWELL = 5.0
THRUST_LIMIT = 50.0


@dataclass
class Verdict:
    t_s: float | None
    """Settled at t_s (dwell met), or None."""
    entered: float | None
    """The last entry into the band, whatever the dwell."""
    saturated_steps: int
    last_saturated: float | None
    saturated_after_settling: int

    @property
    def settled(self) -> bool:
        return self.t_s is not None


def verdict(time: np.ndarray, inside: np.ndarray, saturated: np.ndarray | None = None,
            complete: bool = True, dwell: float = SETTLE_DWELL) -> Verdict:  # fmt: skip
    """The verdict of samples at `time`: `inside` the band (NaN errors must be False) and
    `saturated` (None: never)."""
    time = np.asarray(time, dtype=float)
    inside = np.asarray(inside, dtype=bool)
    sat = np.zeros(len(time), bool) if saturated is None else np.asarray(saturated, dtype=bool)
    outside = np.flatnonzero(~inside)
    if outside.size == 0:
        entered = float(time[0]) if len(time) else None
        first_in = 0
    elif outside[-1] + 1 < len(inside) and complete:
        first_in = outside[-1] + 1
        entered = float(time[first_in])
    else:
        first_in, entered = len(time), None
    t_s = entered if entered is not None and time[-1] - entered >= dwell - 1e-9 else None
    hits = np.flatnonzero(sat)
    return Verdict(
        t_s=t_s,
        entered=entered,
        saturated_steps=int(hits.size),
        last_saturated=float(time[hits[-1]]) if hits.size else None,
        saturated_after_settling=int(sat[first_in:].sum()) if t_s is not None else 0,
    )


def _euler_rotation(e: np.ndarray) -> np.ndarray:
    """R = Rz(psi) Ry(theta) Rx(phi) per row of e = [[phi, theta, psi], ...] (N x 3 x 3)."""
    c, s = np.cos(e), np.sin(e)
    cf, ct, cp = c.T
    sf, st, sp = s.T
    return np.stack(
        [
            np.stack([cp * ct, cp * st * sf - sp * cf, cp * st * cf + sp * sf], -1),
            np.stack([sp * ct, sp * st * sf + cp * cf, sp * st * cf - cp * sf], -1),
            np.stack([-st, ct * sf, ct * cf], -1),
        ],
        -2,
    )


def ee_errors(run: dict[str, np.ndarray], setpoint: dict[str, tuple[str, float]]) -> tuple[np.ndarray, np.ndarray]:
    """(position error [m], orientation error [rad]) per row: |p_sp - p_ee| and the angle of
    R_sp R_ee^T, from the plant's ee_position/ee_euler outputs and the controller's set-point
    start values {name: (type, value)}."""
    p_sp = np.array([setpoint[f"ee_setpoint_position[{k}]"][1] for k in (1, 2, 3)])
    e_sp = np.array([[setpoint[f"ee_setpoint_euler[{k}]"][1] for k in (1, 2, 3)]])
    p = np.column_stack([run[f"ee_position[{k}]"] for k in (1, 2, 3)])
    e = np.column_stack([run[f"ee_euler[{k}]"] for k in (1, 2, 3)])
    pos = np.linalg.norm(p_sp - p, axis=1)
    # trace(R_sp R^T) = sum of the elementwise product.
    tr = np.einsum("ij,nij->n", _euler_rotation(e_sp)[0], _euler_rotation(e))
    return pos, np.arccos(np.clip((tr - 1) / 2, -1, 1))


def inside_band(pos: np.ndarray, ang: np.ndarray) -> np.ndarray:
    """In the band; a NaN counts as outside."""
    return (pos <= SETTLE_POSITION) & (ang <= SETTLE_ORIENTATION)


def saturated_rows(run: dict[str, np.ndarray], thrust_max: float = THRUST_LIMIT,
                   tau_q_max: float | None = None) -> np.ndarray:  # fmt: skip
    """Rows on which a commanded thrust (`tau_thr`) is at `thrust_max`, or a commanded joint
    torque (`tau_q`, when recorded and `tau_q_max` is given) at `tau_q_max`; NaN counts."""
    thr = np.column_stack([run[f"tau_thr[{j}]"] for j in range(1, 8)])
    sat = np.any(~(np.abs(thr) < thrust_max), axis=1)
    if tau_q_max is not None and "tau_q[1]" in run:
        tq = np.column_stack([run[f"tau_q[{i}]"] for i in range(1, 9)])
        sat |= np.any(~(np.abs(tq) < tau_q_max), axis=1)
    return sat


def run_verdict(run: dict[str, np.ndarray], setpoint: dict[str, tuple[str, float]],
                thrust_max: float = THRUST_LIMIT, tau_q_max: float | None = None,
                complete: bool = True) -> Verdict:  # fmt: skip
    """The verdict on a recorded run (columns as the Rust master's CSV and the fmpy loop)."""
    pos, ang = ee_errors(run, setpoint)
    return verdict(run["time"], inside_band(pos, ang), saturated_rows(run, thrust_max, tau_q_max), complete)
