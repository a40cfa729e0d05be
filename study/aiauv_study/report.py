"""report.md and PNG figures from results.parquet.

Generic figures, per group:
- a metric against each swept numeric variable (t_s, worst after-settling ratio to the
  paper's Table 3, largest thrust), one line per control law / ordering / start shape;
- for groups that move the end-effector set-point (ee offsets): a settled / not map over
  the two offset components that vary most, coloured by t_s;
- where a group has a controller.control_law axis: the laws compared case by case;
- a variable swept by two or more groups (the same noise levels with different
  controllers): the groups overlaid, the end-effector error at the end and the thrust's
  peak-to-peak and total variation over the last 5 s against it.
"""

from __future__ import annotations

import math
from pathlib import Path

import pyarrow.parquet as pq

from .spec import set_at_args

LAW = "controller.control_law"
LAW_NAMES = {0: "super-twisting", 1: "PD"}
EE_COLS = ("ee_dx", "ee_dy", "ee_dz", "ee_droll", "ee_dpitch", "ee_dyaw")
EE_KEYS = {"ee.position": EE_COLS[:3], "ee.orientation": EE_COLS[3:], "ee_offset": EE_COLS}
EE_KEYS.update({f"ee.{a[3:]}": (a,) for a in EE_COLS})


def _num(x, fmt="{:.3g}"):
    if x is None or isinstance(x, float) and not math.isfinite(x):
        return "-"
    if isinstance(x, bool):
        return "yes" if x else "no"
    if isinstance(x, float):
        return fmt.format(x)
    return str(x)


def _columns_of(key: str) -> tuple[str, ...]:
    """Result columns a swept key shows in."""
    if key in EE_KEYS:
        return EE_KEYS[key]
    if key == "settle":
        return ("settle_position",)
    if ":" in key:  # plant.x[1:3]: the first of the range
        base, rng = key.rsplit("[", 1)
        return (f"{base}[{rng.split(':')[0]}]",)
    return (key,)


def _label(r: dict) -> str:
    """Line label: control law, ordering, start shape."""
    parts = []
    if r.get(LAW) is not None:
        parts.append(LAW_NAMES.get(r[LAW], f"law {r[LAW]}"))
    parts.append(r["ordering"])
    if r["start"] != "bent":
        parts.append(r["start"])
    return ", ".join(parts)


def _winner(a: dict, b: dict) -> tuple[str, str]:
    """Which of two cases tracks better: settled beats not settled, then the earlier
    t_s, then the smaller worst after-settling ratio; (winner 'a'/'b'/'tie', by how much)."""
    sa, sb = bool(a["settled"]), bool(b["settled"])
    if sa != sb:
        return ("a" if sa else "b"), "only it settles"
    if sa and sb:
        ta, tb = a["t_s"], b["t_s"]
        if ta != tb:
            w = "a" if ta < tb else "b"
            return w, f"t_s {abs(ta - tb):.3f} s earlier"
        ra, rb = a["worst_after_ratio"], b["worst_after_ratio"]
        if ra is not None and rb is not None and ra != rb:
            w = "a" if ra < rb else "b"
            return w, f"worst Table-3 ratio {max(ra, rb) / min(ra, rb):.2f}x smaller"
        return "tie", "same t_s and errors"
    fa, fb = a["final_ee_position_error"], b["final_ee_position_error"]
    if fa is not None and fb is not None and fa != fb:
        w = "a" if fa < fb else "b"
        return w, f"neither settles; final end-effector error {max(fa, fb) / max(min(fa, fb), 1e-300):.2f}x smaller"
    return "tie", "neither settles"


def _axis(ax, xlabel: str, ylabel: str):
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3)


def _save(fig, axes, title: str, path: Path):
    """A row of panels with the legend in the first: titled, written, closed."""
    import matplotlib.pyplot as plt

    axes[0].legend(fontsize=7)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def _plot_metrics(rows, key, path: Path, title: str) -> bool:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    col = _columns_of(key)[0]
    pts = [r for r in rows if isinstance(r.get(col), (int, float)) and not isinstance(r.get(col), bool)]
    if len({r[col] for r in pts}) < 2:
        return False
    metrics = [("t_s", "t_s [s] (missing: not settled)"), ("worst_after_ratio", "worst after / Table 3"),
               ("max_thrust", "largest |thrust| [N]")]  # fmt: skip
    fig, axes = plt.subplots(1, 3, figsize=(13, 3.8))
    lines: dict[str, list] = {}
    for r in pts:
        lines.setdefault(_label(r), []).append(r)
    for ax, (m, ylabel) in zip(axes, metrics):
        for label, rs in sorted(lines.items()):
            rs = sorted(rs, key=lambda r: r[col])
            xs = [r[col] for r in rs]
            ys = [r[m] if r[m] is not None else float("nan") for r in rs]
            ax.plot(xs, ys, marker="o", ms=3, lw=1, label=label)
            bad = [r[col] for r in rs if r["failed"]]
            if bad:
                ax.plot(bad, [0] * len(bad), "rx", ms=6)
        if m == "worst_after_ratio" and any((r[m] or 0) > 0 for r in pts):
            ax.set_yscale("log")
        _axis(ax, key, ylabel)
    _save(fig, axes, title, path)
    return True


def _plot_envelope(rows, path: Path, title: str) -> bool:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rs = [r for r in rows if r["ee_dx"] is not None]
    if len(rs) < 2:
        return False
    spread = sorted(EE_COLS, key=lambda c: -(max(r[c] for r in rs) - min(r[c] for r in rs)))
    a, b = spread[0], spread[1]
    panels = sorted({(r["start"], r["ordering"]) for r in rs})
    fig, axes = plt.subplots(1, len(panels), figsize=(5 * len(panels), 4.2), squeeze=False)
    ts = [r["t_s"] for r in rs if r["t_s"] is not None]
    vmin, vmax = (min(ts), max(ts)) if ts else (0, 1)
    sc = None
    for ax, (start, ordering) in zip(axes[0], panels):
        sub = [r for r in rs if (r["start"], r["ordering"]) == (start, ordering)]
        ok = [r for r in sub if r["settled"]]
        no = [r for r in sub if not r["settled"]]
        if ok:
            sc = ax.scatter([r[a] for r in ok], [r[b] for r in ok], c=[r["t_s"] for r in ok],
                            cmap="viridis", vmin=vmin, vmax=vmax, s=30, edgecolors="k", linewidths=0.3)  # fmt: skip
        if no:
            ax.scatter([r[a] for r in no], [r[b] for r in no], marker="x", c="red", s=30, label="not settled")
            ax.legend(fontsize=7)
        ax.set_xlabel(f"{a} [{'m' if a in EE_COLS[:3] else 'rad'}]")
        ax.set_ylabel(f"{b} [{'m' if b in EE_COLS[:3] else 'rad'}]")
        ax.set_title(f"start {start}, {ordering}", fontsize=9)
        ax.grid(alpha=0.3)
    if sc is not None:
        cb = fig.colorbar(sc, ax=axes[0].tolist(), label="t_s [s]")
        cb.formatter.set_useOffset(False)
        cb.update_ticks()
    fig.suptitle(title, fontsize=10)
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return True


ACROSS = [("final_ee_position_error", "end-effector position error at the end [m]"),
          ("thrust_p2p_last5", "thrust peak-to-peak, last 5 s [N]"),
          ("thrust_tv_last5", "thrust TV, last 5 s [N/s]")]  # fmt: skip


def _plot_across(lines: dict[str, list], key: str, path: Path, title: str) -> bool:
    """The groups that sweep `key`, overlaid: one line per group and law / ordering."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    col = _columns_of(key)[0]
    xs = {r[col] for rs in lines.values() for r in rs if isinstance(r.get(col), (int, float))}
    if len(lines) < 2 or len(xs) < 2:
        return False
    fig, axes = plt.subplots(1, len(ACROSS), figsize=(14, 4.2))
    for ax, (m, ylabel) in zip(axes, ACROSS):
        for label, rs in sorted(lines.items()):
            rs = sorted(rs, key=lambda r: r[col])
            ys = [r[m] if r[m] is not None and r[m] > 0 else float("nan") for r in rs]
            ax.plot([r[col] for r in rs], ys, marker="o", ms=3, lw=1, label=label)
        ax.set_yscale("log")
        positive = sorted(x for x in xs if x > 0)
        if min(xs) >= 0 and positive:
            # 0 (a perfect sensor) on the same axis as the decades above it
            ax.set_xscale("symlog", linthresh=positive[0])
            ax.set_xlim(left=0.0)
        _axis(ax, key, ylabel)
    _save(fig, axes, title, path)
    return True


def _across_groups(study, by_group, case_of, out: Path) -> list[str]:
    """One overlay figure per numeric variable that two or more groups sweep."""
    groups_of: dict[str, list] = {}
    for g in study.groups:
        for k in g["keys"]:
            if k not in (LAW, "set_at") and k not in EE_KEYS:
                groups_of.setdefault(k, []).append(g)
    lines_md, drawn = [], set()
    for k, gs in groups_of.items():
        # zip groups vary their keys together: one figure for the first of them
        together = tuple(g["name"] for g in gs) if all(g["mode"] == "zip" for g in gs) else None
        if len(gs) < 2 or (together and together in drawn):
            continue
        if together:
            drawn.add(together)
        lines: dict[str, list] = {}
        for g in gs:
            for r in by_group.get(g["name"], []):
                if k in getattr(case_of.get((g["name"], r["index"])), "swept", {}):
                    lines.setdefault(f"{g['name']}: {_label(r)}", []).append(r)
        name = f"across_{_safe(k)}.png"
        names = [g["name"] for g in gs]
        if _plot_across(lines, k, out / name, f"groups {', '.join(names)}: against {k}"):
            quoted = ", ".join(f"`{n}`" for n in names)
            lines_md += [f"## Against `{k}`, groups overlaid", "",
                         f"The groups {quoted} sweep `{k}` alike: the "
                         "end-effector position error at the end of the run (the plant's true pose) and the "
                         "thrust's peak-to-peak and total variation over the last 5 s (largest thruster / "
                         "sum of the 7) against it, a line per group and law / ordering (a missing point: 0 "
                         "or no value).", "", f"![against {k}]({name})", ""]  # fmt: skip
    return lines_md


def write_report(study, out: Path) -> Path:
    out = Path(out)
    rows = pq.read_table(out / "results.parquet").to_pylist()
    by_group: dict[str, list] = {}
    for r in rows:
        by_group.setdefault(r["group"], []).append(r)
    case_of = {(c.group, c.index): c for c in study.cases}
    lines = [f"# Study `{study.name}`", ""]
    if study.description:
        lines += [study.description, ""]
    n_set = sum(bool(r["settled"]) for r in rows)
    n_fail = sum(bool(r["failed"]) for r in rows)
    lines += [f"Study file `{study.path}`: {len(rows)} cases in {len(study.groups)} groups; "
              f"{n_set} settled, {n_fail} failed (an FMU stopped the run). Results: `results.parquet` "
              "(one row per case, every input and metric). Settled: the end-effector within the settling "
              "band (default 1 mm, 1 mrad) of its set-point from t_s to the end. Ratio: after-settling "
              "maximum error over the paper's Table 3, worst of the 14 DOF. TV: thrust total variation "
              "over the last 5 s (sum of |dF| of the 7 commanded thrusts per second; chattering).", ""]  # fmt: skip
    for g in study.groups:
        rs = sorted(by_group.get(g["name"], []), key=lambda r: r["index"])
        slug = "".join(ch if ch.isalnum() else "_" for ch in g["name"])
        lines += [f"## Group `{g['name']}`", ""]
        if g["description"]:
            lines += [g["description"], ""]
        ts = sorted(r["t_s"] for r in rs if r["t_s"] is not None)
        lines += [f"{len(rs)} cases ({g['mode']}), {sum(bool(r['settled']) for r in rs)} settled, "
                  f"{sum(bool(r['failed']) for r in rs)} failed" +
                  (f"; t_s median {ts[len(ts) // 2]:.3f} s, max {ts[-1]:.3f} s" if ts else "") + ".", ""]  # fmt: skip
        keys = g["keys"]
        for k in keys:
            # the laws are the lines (and compared below); vector offsets go on the map
            if k in (LAW, "set_at") or len(EE_KEYS.get(k, ())) > 1:
                continue
            # the cases that sweep k (in mode "each" the others keep k at its default)
            rk = [r for r in rs if k in getattr(case_of.get((g["name"], r["index"])), "swept", {})]
            if _plot_metrics(rk, k, out / f"{slug}_{_safe(k)}.png", f"{g['name']}: metrics vs {k}"):
                lines += [f"![{g['name']}: metrics vs {k}]({slug}_{_safe(k)}.png)", ""]
        if any(k in EE_KEYS for k in keys) and _plot_envelope(rs, out / f"{slug}_envelope.png",
                                                               f"{g['name']}: settled (colour: t_s) / not (x)"):
            lines += [f"![{g['name']}: envelope]({slug}_envelope.png)", ""]
        # cases with timed changes: how the end-effector held before the last one and
        # when it settled again after it
        changes = any(r.get("last_change_time") is not None for r in rs)
        extra = ["max ee error 5 s before change [m]", "t_s after change [s]"] if changes else []
        head = ["#"] + keys + ["settled", "t_s [s]", "ratio", "max thrust [N]", "max tau_q [N m]",
                               "TV last 5 s [N/s]", "energy [N s]"] + extra + ["note"]  # fmt: skip
        lines += ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
        for r in rs:
            c = case_of.get((g["name"], r["index"]))
            sw = [(" ".join(set_at_args(c.swept.get(k, []))) if k == "set_at" else _num(c.swept.get(k))) if c else "-"
                  for k in keys]  # fmt: skip
            note = ""
            if r["failed"]:
                msg = (r["failure_message"] or "").splitlines()
                note = f"failed at t = {_num(r['failure_time'])} s: {msg[0][:120] if msg else ''}"
            cells = [str(r["index"])] + sw + [_num(r["settled"]), _num(r["t_s"], "{:.3f}"),
                     _num(r["worst_after_ratio"]), _num(r["max_thrust"], "{:.1f}"),
                     _num(r["max_joint_torque"], "{:.2f}"), _num(r["thrust_tv_last5"]),
                     _num(r["thrust_energy"], "{:.1f}")]  # fmt: skip
            if changes:
                cells += [_num(r.get("max_ee_position_error_before_last_change")),
                          _num(r.get("t_s_after_last_change"), "{:.3f}")]  # fmt: skip
            cells.append(note.replace("|", "/"))
            lines.append("| " + " | ".join(cells) + " |")
        lines.append("")
        if LAW in keys or any(k.startswith(LAW) for k in keys):
            lines += _law_comparison(rs, case_of, g)
    lines += _across_groups(study, by_group, case_of, out)
    path = out / "report.md"
    path.write_text("\n".join(lines) + "\n")
    return path


def _safe(k: str) -> str:
    return "".join(ch if ch.isalnum() else "_" for ch in k).strip("_")


def _law_comparison(rs, case_of, g) -> list[str]:
    """Pairs of cases equal but for the control law."""
    groups: dict[str, dict] = {}
    for r in rs:
        c = case_of.get((g["name"], r["index"]))
        if c is None:
            continue
        rest = {k: v for k, v in c.swept.items() if k != LAW}
        groups.setdefault(repr(sorted(rest.items(), key=lambda kv: kv[0])), {})[r.get(LAW)] = (r, rest)
    laws = sorted({r.get(LAW) for r in rs if r.get(LAW) is not None})
    if len(laws) < 2:
        return []
    la, lb = laws[0], laws[1]
    na, nb = LAW_NAMES.get(la, f"law {la}"), LAW_NAMES.get(lb, f"law {lb}")
    out = [f"### Control laws case by case: {na} ({LAW} = {la}) vs {nb} ({LAW} = {lb})", "",
           f"| case | t_s {na} | t_s {nb} | ratio {na} | ratio {nb} | winner | by |", "|---|---|---|---|---|---|---|"]  # fmt: skip
    wins = {"a": 0, "b": 0, "tie": 0}
    for _, pair in sorted(groups.items()):
        if la not in pair or lb not in pair:
            continue
        (a, rest), (b, _) = pair[la], pair[lb]
        w, how = _winner(a, b)
        wins[w] += 1
        name = ", ".join(f"{k} = {_num(v)}" for k, v in rest.items()) or "-"
        out.append(f"| {name} | {_num(a['t_s'], '{:.3f}')} | {_num(b['t_s'], '{:.3f}')} | "
                   f"{_num(a['worst_after_ratio'])} | {_num(b['worst_after_ratio'])} | "
                   f"{ {'a': na, 'b': nb, 'tie': 'tie'}[w] } | {how} |")  # fmt: skip
    out += ["", f"{na} wins {wins['a']}, {nb} wins {wins['b']}, {wins['tie']} ties.", ""]
    return out
