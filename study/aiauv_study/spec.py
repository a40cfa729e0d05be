"""Study files (TOML): parsing, validation with file and line, expansion into cases.

The format is documented in study/README.md. Everything is checked before any case
runs; a problem raises :class:`StudyError` naming the file, the line and what was
expected.
"""

from __future__ import annotations

import difflib
import hashlib
import itertools
import json
import math
import random
import re
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

from .fmu import COMPONENTS, Variable

ORDERINGS = ("gauss-seidel", "jacobi")
STARTS = ("bent", "straight")
#: the system files a case can run: the plant's true xi, or its measured xi_measured, to the controller
SYSTEMS = ("default", "sensed")
EE_AXES = ("dx", "dy", "dz", "droll", "dpitch", "dyaw")
#: the settings presets: the controller's, then the plant's sensor grades (`aiauv-master presets`;
#: a test checks the two agree); a plant grade only acts on the sensed system (xi_measured)
PRESETS = ("real-robot", "noisy-measurements", "real-sensors", "navigation-grade", "mems")
#: settings that are not FMU variables
SPECIAL = (
    ["stop", "step", "ordering", "start", "system", "fmi", "preset", "settle", "set_at", "ee_offset",
     "ee.position", "ee.orientation"]
    + [f"ee.{a}" for a in EE_AXES]
)
STUDY_KEYS = ("name", "description")
GROUP_KEYS = ("name", "description", "mode", "vary", "cross", "set", "draws", "seed")
MODES = ("grid", "each", "zip", "random")
SPEC_KEYS = ("uniform", "relative", "choice", "ball")
DEFAULTS = {"stop": 20.0, "step": 0.001, "ordering": "gauss-seidel", "start": "bent",
            "system": "default", "fmi": 2, "settle": [0.001, 0.001]}  # fmt: skip
#: the FMI versions a case can run: the 2.0 FMUs, or the 3.0 ones (in 3.0/ beside them) through the
#: same system file (`aiauv-master case --fmi 3`)
FMI_VERSIONS = (2, 3)


class StudyError(Exception):
    """A problem in a study file: `file:line: message`."""

    def __init__(self, file: Path | str, line: int | None, message: str):
        self.file, self.line, self.message = str(file), line, message
        where = f"{self.file}:{line}" if line else self.file
        super().__init__(f"{where}: {message}")


@dataclass
class Case:
    group: str
    index: int  # within the group
    inputs: dict  # canonical: see canonical_inputs
    case_id: str = ""
    swept: dict = field(default_factory=dict)  # the group's vary/cross values of this case

    def master_args(self) -> list[str]:
        """Arguments of `aiauv-master case` after --system FILE."""
        i = self.inputs
        a = ["--stop", repr(i["stop"]), "--step", repr(i["step"]), "--ordering", i["ordering"],
             "--settle", f"{i['settle'][0]!r},{i['settle'][1]!r}", "--start", i["start"]]  # fmt: skip
        if i.get("fmi", 2) != 2:
            a += ["--fmi", str(i["fmi"])]
        if i["ee_offset"] is not None:
            a += ["--ee-offset", ",".join(repr(float(x)) for x in i["ee_offset"])]
        for p in preset_list(i.get("preset")):
            a += ["--preset", p]  # in order, before the --set values, which may change their parameters
        for k, v in i["set"].items():
            a += ["--set", f"{k}={format_value(v)}"]
        for change in set_at_args(i.get("set_at", [])):
            a += ["--set-at", change]
        return a


def preset_list(preset) -> list[str]:
    """The canonical `preset` (absent, one name, or a list applied in order) as a list."""
    if preset is None:
        return []
    return [preset] if isinstance(preset, str) else list(preset)


def format_value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    return repr(float(v))


def set_at_args(schedule: list[dict]) -> list[str]:
    """A canonical `set_at` schedule ([{"t", "set": {name: value}}]) as the master's
    `--set-at T:C.V=X` values, in the order given."""
    return [f"{e['t']!r}:{k}={format_value(v)}" for e in schedule for k, v in e["set"].items()]


SET_AT_EXAMPLE = '[{t = 20.0, "plant.current_ned[1]" = 0.0}]'


def case_hash(inputs: dict) -> str:
    text = json.dumps(inputs, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()[:16]


# ---------------------------------------------------------------------------------------
# Lines of keys: tomllib gives none, so the text is scanned for table headers and keys.

_HEADER = re.compile(r"^\s*(\[\[?)\s*([^\]]+?)\s*\]\]?\s*(#.*)?$")
_KEY = re.compile(r"""^\s*("(?:[^"\\]|\\.)*"|'[^']*'|[A-Za-z0-9_\-\.\s"']+?)\s*=""")


def _norm_key(text: str) -> str:
    """A TOML key as written ("a.b", a . b, 'x[1]') to the dotted string."""
    parts = re.findall(r""""((?:[^"\\]|\\.)*)"|'([^']*)'|([A-Za-z0-9_\-]+)""", text)
    return ".".join(a or b or c for a, b, c in parts)


class Lines:
    """Where each table and key of a study file is."""

    def __init__(self, text: str):
        self.keys: dict[tuple, int] = {}
        self.tables: dict[tuple, int] = {}
        table: tuple = ()
        groups = -1
        in_multiline = False
        for n, raw in enumerate(text.splitlines(), start=1):
            if raw.count('"""') % 2 == 1 or raw.count("'''") % 2 == 1:
                in_multiline = not in_multiline
                if not in_multiline:
                    continue
            if in_multiline:
                continue
            m = _HEADER.match(raw)
            if m and not raw.lstrip().startswith("#"):
                name = _norm_key(m.group(2))
                if m.group(1) == "[[" and name == "group":
                    groups += 1
                    table = ("group", groups)
                elif name.startswith("group.") and groups >= 0:
                    table = ("group", groups, name[len("group."):])
                else:
                    table = (name,)
                self.tables.setdefault(table, n)
                continue
            m = _KEY.match(raw)
            if m and not raw.lstrip().startswith("#"):
                key = _norm_key(m.group(1))
                self.keys.setdefault(table + (key,), n)
                # an inline table `vary = { ... }` on this line
                rest = raw[m.end():].strip()
                if rest.startswith("{"):
                    for inner in re.finditer(r"""("(?:[^"\\]|\\.)*"|'[^']*'|[A-Za-z0-9_\-\.]+)\s*=""", rest):
                        self.keys.setdefault(table + (key, _norm_key(inner.group(1))), n)

    def of(self, *path) -> int | None:
        """Line of a key (or, failing that, of the innermost table around it)."""
        path = tuple(path)
        for k in range(len(path), 0, -1):
            p = path[:k]
            if p in self.keys:
                return self.keys[p]
            if p in self.tables:
                return self.tables[p]
        return None


# ---------------------------------------------------------------------------------------


def _flatten(d: dict, prefix: str = "") -> dict:
    """Nested tables from bare dotted keys (plant.added_mass_ca = ...) back to one key;
    a random-draw spec ({uniform = [..]} etc.) stays a value."""
    out = {}
    for k, v in d.items():
        key = f"{prefix}{k}"
        if isinstance(v, dict) and v and not set(v) <= set(SPEC_KEYS):
            out.update(_flatten(v, key + "."))
        else:
            out[key] = v
    return out


_RANGE = re.compile(r"^(.*)\[(\d+):(\d+)\]$")


class Validator:
    def __init__(self, path: Path, text: str, variables: dict[str, dict[str, Variable]]):
        self.path, self.lines, self.vars = path, Lines(text), variables

    def err(self, where: tuple, message: str):
        raise StudyError(self.path, self.lines.of(*where), message)

    # --- keys ---------------------------------------------------------------------------
    def expand_key(self, key: str, where: tuple) -> list[tuple[str, Variable | None]]:
        """A setting key to the names it sets: FMU variables (with ranges expanded) or a
        special setting."""
        if key in SPECIAL:
            return [(key, None)]
        comp, dot, name = key.partition(".")
        if not dot or comp not in COMPONENTS:
            close = difflib.get_close_matches(key, SPECIAL, n=1)
            hint = f" (did you mean '{close[0]}'?)" if close else ""
            self.err(where, f"unknown setting '{key}'{hint}: expected plant.<variable>, "
                            f"controller.<variable> or one of {', '.join(SPECIAL)}")  # fmt: skip
        names = [name]
        m = _RANGE.match(name)
        if m:
            base, lo, hi = m.group(1), int(m.group(2)), int(m.group(3))
            if lo > hi or lo < 1:
                self.err(where, f"'{key}': an index range [a:b] needs 1 <= a <= b")
            names = [f"{base}[{i}]" for i in range(lo, hi + 1)]
        out = []
        table = self.vars[comp]
        for n in names:
            v = table.get(n)
            if v is None:
                close = difflib.get_close_matches(n, list(table), n=3)
                hint = f" (close: {', '.join(close)})" if close else ""
                self.err(where, f"'{key}': {COMPONENTS[comp]} has no variable '{n}'{hint}")
            if v.causality not in ("parameter", "input"):
                self.err(where, f"'{key}': {comp}.{n} has causality {v.causality}; only parameters "
                                "and inputs can be set")  # fmt: skip
            if v.type not in ("Real", "Integer", "Boolean"):
                self.err(where, f"'{key}': {comp}.{n} is a {v.type}; only Real, Integer and Boolean can be set")
            out.append((f"{comp}.{n}", v))
        return out

    # --- values -------------------------------------------------------------------------
    def check_value(self, key: str, var: Variable | None, value, where: tuple):
        """One value of a setting: type and range; returns it normalised."""

        def bad(expected: str):
            self.err(where, f"'{key}' = {value!r}: expected {expected}")

        def real(x, what="a number"):
            if isinstance(x, bool) or not isinstance(x, (int, float)) or not math.isfinite(x):
                bad(what)
            return float(x)

        if var is not None:
            if var.type == "Real":
                x = real(value, "a finite number (Real)")
            elif var.type == "Integer":
                if isinstance(value, bool) or not isinstance(value, int):
                    bad("an integer (Integer)")
                x = value
            else:
                if not isinstance(value, bool):
                    bad("true or false (Boolean)")
                return value
            if var.min is not None and x < var.min or var.max is not None and x > var.max:
                lo = var.min if var.min is not None else "-inf"
                hi = var.max if var.max is not None else "inf"
                bad(f"a value in the FMU's range [{lo}, {hi}]")
            return x
        if key in ("stop", "step"):
            x = real(value, "a number of seconds > 0")
            if x <= 0:
                bad("a number of seconds > 0")
            return x
        if key == "ordering":
            if value not in ORDERINGS:
                bad(" or ".join(f'"{o}"' for o in ORDERINGS))
            return value
        if key == "start":
            if value not in STARTS:
                bad(" or ".join(f'"{o}"' for o in STARTS))
            return value
        if key == "system":
            if value not in SYSTEMS:
                bad(" or ".join(f'"{o}"' for o in SYSTEMS))
            return value
        if key == "fmi":
            if isinstance(value, bool) or value not in FMI_VERSIONS:
                bad(" or ".join(str(v) for v in FMI_VERSIONS))
            return value
        if key == "preset":
            names = [value] if isinstance(value, str) else value
            if not isinstance(names, list) or not names or any(n not in PRESETS for n in names):
                bad(" or ".join(f'"{o}"' for o in PRESETS) + ", or a list of them applied in order")
            return value
        if key == "settle":
            if not isinstance(value, list) or len(value) != 2:
                bad("[position m, orientation rad], both > 0")
            v = [real(x, "[position m, orientation rad], both > 0") for x in value]
            if min(v) <= 0:
                bad("[position m, orientation rad], both > 0")
            return v
        if key == "set_at":
            return self.check_set_at(value, where)
        n = {"ee_offset": 6, "ee.position": 3, "ee.orientation": 3}.get(key)
        if n:
            what = f"a list of {n} numbers"
            if not isinstance(value, list) or len(value) != n:
                bad(what)
            return [real(x, what) for x in value]
        return real(value)  # ee.dx ...

    def check_set_at(self, value, where: tuple) -> list[dict]:
        """A schedule of timed changes: a list of tables {t = seconds, "<component>.<input>" =
        value, ...}; returns [{"t": float, "set": {name: value}}] in the order given."""
        if not isinstance(value, list) or not all(isinstance(e, dict) for e in value):
            self.err(where, f"'set_at' = {value!r}: expected a list of timed changes, e.g. {SET_AT_EXAMPLE}")
        out = []
        for e in value:
            t = e.get("t")
            if isinstance(t, bool) or not isinstance(t, (int, float)) or not math.isfinite(t) or t < 0:
                self.err(where, f"'set_at': t = {t!r}: expected the time of the change in seconds, a finite "
                                f"number >= 0, e.g. {SET_AT_EXAMPLE}")  # fmt: skip
            sets = {}
            for k, x in _flatten({k: x for k, x in e.items() if k != "t"}).items():
                if k in SPECIAL:
                    self.err(where, f"'set_at': '{k}' cannot change during a run; a timed change sets an "
                                    "input of plant.<variable> or controller.<variable>")  # fmt: skip
                for n, var in self.expand_key(k, where):
                    if var.causality != "input" and not (var.causality == "parameter" and var.variability == "tunable"):
                        self.err(where, f"'set_at': {n} has causality {var.causality} and variability "
                                        f"{var.variability}; a timed change needs an input or a tunable parameter")  # fmt: skip
                    if var.connected_from:
                        self.err(where, f"'set_at': {n} is connected to {var.connected_from}, which sets it "
                                        "before every step; only inputs no connection drives can change")  # fmt: skip
                    sets[n] = self.check_value(k, var, x, where)
            if not sets:
                self.err(where, f"'set_at': the change at t = {t!r} sets nothing, e.g. {SET_AT_EXAMPLE}")
            out.append({"t": float(t), "set": sets})
        return out

    def random_spec(self, key, var, spec, where):
        """A random-draw spec, checked; returns a function rng -> value."""
        if not isinstance(spec, dict) or len(spec) != 1 or next(iter(spec)) not in SPEC_KEYS:
            self.err(where, f"'{key}': in a random group each value is a table with one of "
                            f"{', '.join(SPEC_KEYS)}, e.g. {{uniform = [0.0, 0.5]}} or {{relative = 0.5}}")  # fmt: skip
        kind, arg = next(iter(spec.items()))
        vector = key in ("ee.position", "ee.orientation")
        if kind == "ball":
            if not vector:
                self.err(where, f"'{key}': 'ball' draws a 3-vector: use it with ee.position or ee.orientation")
            if isinstance(arg, bool) or not isinstance(arg, (int, float)) or not arg > 0:
                self.err(where, f"'{key}' = {{ball = {arg!r}}}: expected a radius > 0")
            r = float(arg)

            def draw(rng):
                while True:
                    p = [r * (2 * rng.random() - 1) for _ in range(3)]
                    if sum(x * x for x in p) <= r * r:
                        return p

            return draw
        if vector or key in ("settle", "ee_offset", "set_at"):
            if kind != "choice":
                self.err(where, f"'{key}': draw it with {{choice = [...]}}" + (" or {ball = r}" if vector else ""))
        if kind == "choice":
            if not isinstance(arg, list) or not arg:
                self.err(where, f"'{key}' = {{choice = ...}}: expected a non-empty list")
            values = [self.check_value(key, var, v, where) for v in arg]
            return lambda rng: values[int(rng.random() * len(values))]
        numeric = var is None and key in ("stop", "step") or key.startswith("ee.") or (
            var is not None and var.type in ("Real", "Integer"))  # fmt: skip
        if not numeric:
            self.err(where, f"'{key}': {kind} draws numbers; use {{choice = [...]}}")
        integer = var is not None and var.type == "Integer"
        if kind == "uniform":
            if (not isinstance(arg, list) or len(arg) != 2
                    or any(isinstance(x, bool) or not isinstance(x, (int, float)) for x in arg)
                    or not arg[0] <= arg[1]):  # fmt: skip
                self.err(where, f"'{key}' = {{uniform = {arg!r}}}: expected [low, high] with low <= high")
            lo, hi = (self.check_value(key, var, x, where) for x in arg)
        else:  # relative
            if isinstance(arg, bool) or not isinstance(arg, (int, float)) or not 0 < arg < 10:
                self.err(where, f"'{key}' = {{relative = {arg!r}}}: expected a fraction > 0, e.g. 0.5 for +-50 %")
            if var is None or var.start is None:
                self.err(where, f"'{key}': 'relative' needs an FMU variable with a start value")
            d = float(var.start)
            if d == 0.0:
                self.err(where, f"'{key}': its default is 0, so a relative range around it is empty; use uniform")
            lo, hi = sorted((d * (1 - arg), d * (1 + arg)))
            self.check_value(key, var, int(lo) if integer else lo, where)
            self.check_value(key, var, int(hi) if integer else hi, where)
        if integer:
            return lambda rng: int(math.floor(lo + (hi - lo + 1) * rng.random()))
        return lambda rng: lo + (hi - lo) * rng.random()


def _settings(inputs_flat: dict) -> dict:
    """Canonical inputs of a case from its settings (special keys and FMU names)."""
    s = dict(DEFAULTS)
    s["settle"] = list(DEFAULTS["settle"])
    ee = None
    fmu = {}
    set_at = []
    for k, v in inputs_flat.items():
        if k in ("stop", "step", "ordering", "start", "system", "fmi", "preset", "settle"):
            s[k] = v
        elif k == "set_at":
            set_at = v
        elif k == "ee_offset":
            ee = list(v)
        elif k in ("ee.position", "ee.orientation") or k.startswith("ee."):
            ee = ee or [0.0] * 6
            if k == "ee.position":
                ee[0:3] = v
            elif k == "ee.orientation":
                ee[3:6] = v
            else:
                ee[EE_AXES.index(k[3:])] = v
        else:
            fmu[k] = v
    out = {"stop": s["stop"], "step": s["step"], "ordering": s["ordering"], "start": s["start"],
           "settle": s["settle"], "ee_offset": ee, "set": dict(sorted(fmu.items()))}  # fmt: skip
    # Only when not the default, so the default system's case ids stay what they were.
    if s["system"] != "default":
        out["system"] = s["system"]
    if s["fmi"] != 2:
        out["fmi"] = s["fmi"]
    if "preset" in s:
        out["preset"] = s["preset"]
    if set_at:
        out["set_at"] = set_at
    return out


@dataclass
class Study:
    path: Path
    name: str
    description: str
    groups: list[dict]  # name, description, mode, keys (swept setting keys)
    cases: list[Case]


def load_study(path: Path | str, variables: dict[str, dict[str, Variable]]) -> Study:
    """Reads, validates and expands a study file against the FMUs' variables."""
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as e:
        raise StudyError(path, None, f"cannot read the study file ({e.strerror})") from None
    try:
        doc = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        m = re.search(r"line (\d+)", str(e))
        line = int(m.group(1)) if m else (len(text.splitlines()) if "end of document" in str(e) else None)
        raise StudyError(path, line, f"not valid TOML: {e}") from None
    v = Validator(path, text, variables)
    for k in doc:
        if k not in ("study", "group"):
            v.err((k,), f"unknown top-level key or table '{k}': expected [study] and [[group]] tables")
    study = doc.get("study", {})
    if not isinstance(study, dict):
        v.err(("study",), "'study' must be a table [study]")
    common: dict = {}
    for k, val in _flatten(study).items():
        if k in STUDY_KEYS:
            if not isinstance(val, str):
                v.err(("study", k), f"'{k}' = {val!r}: expected a string")
            continue
        for name, var in v.expand_key(k, ("study", k)):
            common[name] = v.check_value(k, var, val, ("study", k))
    groups = doc.get("group")
    if not isinstance(groups, list) or not groups:
        v.err(("study",), "no [[group]]: a study lists at least one group of cases")
    cases: list[Case] = []
    seen_names: set[str] = set()
    out_groups = []
    for gi, g in enumerate(groups):
        where = ("group", gi)
        for k in g:
            if k not in GROUP_KEYS:
                close = difflib.get_close_matches(k, GROUP_KEYS, n=1)
                hint = f" (did you mean '{close[0]}'?)" if close else ""
                v.err(where + (k,), f"group {gi + 1}: unknown key '{k}'{hint}; expected one of {', '.join(GROUP_KEYS)}")
        name = g.get("name")
        if not isinstance(name, str) or not name:
            v.err(where + ("name",), f"group {gi + 1}: expected name = \"...\" (a non-empty string)")
        if name in seen_names:
            v.err(where + ("name",), f"group '{name}': the name is used by an earlier group")
        seen_names.add(name)
        mode = g.get("mode", "grid")
        if mode not in MODES:
            v.err(where + ("mode",), f"group '{name}': mode = {mode!r}: expected one of {', '.join(MODES)}")
        for t in ("vary", "cross", "set"):
            if t in g and not isinstance(g[t], dict):
                v.err(where + (t,), f"group '{name}': '{t}' must be a table [group.{t}]")
        fixed = dict(common)
        for k, val in _flatten(g.get("set", {})).items():
            for n, var in v.expand_key(k, where + ("set", k)):
                fixed[n] = v.check_value(k, var, val, where + ("set", k))

        def axes(table: str, random_ok: bool):
            out = []  # (key, [(name, var)], values or draw)
            for k, val in _flatten(g.get(table, {})).items():
                w = where + (table, k)
                names = v.expand_key(k, w)
                if random_ok:
                    out.append((k, names, v.random_spec(k, names[0][1], val, w)))
                    continue
                if not isinstance(val, list):
                    v.err(w, f"group '{name}': '{k}' in [{table}] is a list of values, e.g. [0.0, 0.3]")
                if not val:
                    v.err(w, f"group '{name}': '{k}' is an empty list: a grid axis needs at least one value")
                out.append((k, names, [v.check_value(k, names[0][1], x, w) for x in val]))
            return out

        vary = axes("vary", mode == "random")
        cross = axes("cross", False)
        keys = [k for k, _, _ in vary] + [k for k, _, _ in cross]
        dup = {k for k in keys if keys.count(k) > 1} | ({k for k in keys} & set(_flatten(g.get("set", {}))))
        if dup:
            k = sorted(dup)[0]
            v.err(where + ("vary", k), f"group '{name}': '{k}' is given twice (in vary, cross or set)")
        if mode == "random":
            draws, seed = g.get("draws"), g.get("seed")
            if isinstance(draws, bool) or not isinstance(draws, int) or draws < 1:
                v.err(where + ("draws",), f"group '{name}': a random group needs draws = N (an integer >= 1)")
            if isinstance(seed, bool) or not isinstance(seed, int):
                v.err(where + ("seed",), f"group '{name}': a random group needs seed = N (an integer), "
                                         "so its draws are the same every run")  # fmt: skip
            if not vary:
                v.err(where + ("vary",), f"group '{name}': a random group draws the keys of [group.vary]: none given")
            rng = random.Random(seed)
            base_points = [[(k, names, draw(rng)) for k, names, draw in vary] for _ in range(draws)]
        else:
            for t in ("draws", "seed"):
                if t in g:
                    v.err(where + (t,), f"group '{name}': '{t}' is for mode = \"random\"")
            if mode == "grid":
                base_points = [list(zip([k for k, _, _ in vary], [n for _, n, _ in vary], combo))
                               for combo in itertools.product(*[vals for _, _, vals in vary])]  # fmt: skip
            elif mode == "zip":  # the i-th value of every axis together
                lengths = {k: len(vals) for k, _, vals in vary}
                if not vary:
                    v.err(where + ("vary",), f"group '{name}': mode = \"zip\" pairs the lists of [group.vary]: none given")
                if len(set(lengths.values())) > 1:
                    k = max(lengths, key=lambda k: lengths[k] != next(iter(lengths.values())))
                    v.err(where + ("vary", k), f"group '{name}': mode = \"zip\" needs lists of one length; got "
                                               + ", ".join(f"{k}: {n}" for k, n in lengths.items()))  # fmt: skip
                base_points = [[(k, names, vals[i]) for k, names, vals in vary]
                               for i in range(next(iter(lengths.values())))]  # fmt: skip
            else:  # each: one axis at a time
                if not vary:
                    v.err(where + ("vary",), f"group '{name}': mode = \"each\" sweeps the keys of [group.vary]: none given")
                base_points = [[(k, names, x)] for k, names, vals in vary for x in vals]
        cross_points = [list(zip([k for k, _, _ in cross], [n for _, n, _ in cross], combo))
                        for combo in itertools.product(*[vals for _, _, vals in cross])]  # fmt: skip
        gcases = []
        for bp in base_points:
            for cp in cross_points:
                flat = dict(fixed)
                swept = {}
                for k, names, x in bp + cp:
                    swept[k] = x
                    for n, _ in names:
                        flat[n] = x
                inputs = _settings(flat)
                h, t = inputs["step"], inputs["stop"]
                if abs(round(t / h) * h - t) > 1e-9 * t:
                    v.err(where, f"group '{name}': the step {h} s does not divide the stop time {t} s")
                c = Case(group=name, index=len(gcases), inputs=inputs, swept=swept)
                c.case_id = case_hash(inputs)
                gcases.append(c)
        cases += gcases
        out_groups.append({"name": name, "description": g.get("description", ""), "mode": mode,
                           "keys": keys, "cases": len(gcases)})  # fmt: skip
    return Study(path=path, name=study.get("name", path.stem), description=study.get("description", ""),
                 groups=out_groups, cases=cases)  # fmt: skip
