"""The fmpy example of the top-level README.md runs as written and prints what it says.

The example is the Python block between the markers `<!-- readme-fmpy-example -->` and
`<!-- /readme-fmpy-example -->` of README.md. It is run here as written, except that its FMU
path, target/fmu/aiauv_plant.fmu (relative to the repository root, where the README's
reader runs it), becomes the FMU this session tests (conftest.py: the same file unless
CARGO_TARGET_DIR moves it). Checked:
- it prints exactly the value its comment gives;
- that value is the closed form of the case (model numbers of test_plant_fmpy.py, from
  dynamics/README.md) to the 6 decimals printed;
- the simulated u and x at 10 s agree with the closed form to a bound set from the
  measurement.
"""

from __future__ import annotations

import contextlib
import io
import math
import re
from pathlib import Path

from test_plant_fmpy import DRAG_K, M_AXIAL_ADDED, M_TOTAL

REPO_ROOT = Path(__file__).resolve().parents[2]
README = REPO_ROOT / "README.md"
BEGIN, END = "<!-- readme-fmpy-example -->", "<!-- /readme-fmpy-example -->"
FMU_IN_README = '"target/fmu/aiauv_plant.fmu"'

# The case (README.md): straight and level from rest, 2 x 20 N surge thrust, CG = CB, so
# (m + A11) du/dt = F - k u^2: u = U tanh(t / T), x = U T ln cosh(t / T).
F = 40.0
T_END = 10.0
U = math.sqrt(F / DRAG_K)  # 2.19978 m/s
TAU = (M_TOTAL + M_AXIAL_ADDED) / (DRAG_K * U)  # 5.005 s
U_END = U * math.tanh(T_END / TAU)  # 2.120338 m/s
X_END = U * TAU * math.log(math.cosh(T_END / TAU))  # 14.56689 m
# Measured against the closed form at 10 s: u 8.0e-15 m/s, x 2.0e-14 m (round-off of 10^4
# RK4 steps at dt_internal = 1 ms; the truncation error, ~(dt/T)^4 relative, is below it).
# Bounds 1e-13 m/s and 2e-13 m, 10x: room for another build's rounding, and still 13
# orders of magnitude below the 1.26 m/s by which the previous example (default CG, the
# body flipping over) missed this speed.
U_TOL = 1e-13
X_TOL = 2e-13


def _example() -> tuple[str, str]:
    """(the README section of the example, the example's code)."""
    text = README.read_text()
    assert text.count(BEGIN) == 1 and text.count(END) == 1, f"{README}: one {BEGIN} ... {END} block"
    before, rest = text.split(BEGIN)
    block = rest.split(END)[0]
    m = re.fullmatch(r"\s*```python\n(.*?)```\s*", block, re.DOTALL)
    assert m, f"{README}: the block between the markers is not one ```python fence"
    section = before[before.rfind("\n## ") :] + block
    return section, m.group(1)


def test_the_readme_example_prints_the_closed_form(plant_fmu_path):
    section, code = _example()
    assert code.count(FMU_IN_README) == 1, f"the example loads {FMU_IN_README}"
    # The comment of the print line states the value the example prints.
    (line,) = [ln for ln in code.splitlines() if ln.startswith("print(")]
    m = re.search(r"#.*= ([0-9]+\.[0-9]+)\s*$", line)
    assert m, f"the print line's comment gives no value: {line}"
    stated = m.group(1)
    assert stated == f"{U_END:.6f}", f"the comment says {stated}, the closed form is {U_END:.9f}"

    namespace: dict = {}
    out = io.StringIO()
    as_run = code.replace(FMU_IN_README, repr(str(plant_fmu_path)))
    with contextlib.redirect_stdout(out):
        exec(compile(as_run, str(README), "exec"), namespace)
    assert out.getvalue() == stated + "\n", f"the example printed {out.getvalue()!r}, its comment says {stated}"

    res = namespace["res"]
    assert res["time"][-1] == T_END
    assert abs(res["zeta[1]"][-1] - U_END) <= U_TOL, (float(res["zeta[1]"][-1]), U_END)
    assert abs(res["xi[1]"][-1] - X_END) <= X_TOL, (float(res["xi[1]"][-1]), X_END)
    # The numbers of the prose around the example.
    for number in (f"{U:.5f} m/s", f"{TAU:.3f} s"):
        assert number in section, f"README: the example's text does not give {number}"
