"""The teacher frontier's figures and table: what distilling buys, against the teacher's success."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np


def with_nan(x):
    """``x`` with every JSON null (a NaN written out) back as NaN, so comparisons hold."""
    if isinstance(x, dict):
        return {k: with_nan(v) for k, v in x.items()}
    if isinstance(x, list):
        return [with_nan(v) for v in x]
    return float("nan") if x is None else x


def _err(row: dict, key: str, ci: str, scale: float = 1.0) -> tuple[float, list[list[float]]]:
    v = row[key] * scale
    lo, hi = (np.asarray(row[ci], dtype=float) * scale).tolist()
    return v, [[max(v - lo, 0.0)], [max(hi - v, 0.0)]]


def frontier_figure(metrics: dict):
    """Two panels over the teacher's test success (%): ours minus the teacher in points, and
    the ratio of mean peak contact forces (ours / teacher); 95 % paired intervals; the paper's
    point as a star."""
    metrics = with_nan(metrics)
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    paper = metrics["paper"]
    for name, row in metrics["teachers"].items():
        if not np.isfinite(row["success_gain_pts"]):
            continue
        x = 100 * row["teacher_success"]
        for ax, (key, ci) in zip(
            axes,
            (("success_gain_pts", "success_gain_ci95"), ("force_ratio", "force_ratio_ci95")),
            strict=True,
        ):
            y, yerr = _err(row, key, ci)
            ax.errorbar(x, y, yerr=yerr, fmt="o", capsize=3, color="C0")
            ax.annotate(name, (x, y), textcoords="offset points", xytext=(5, 4), fontsize=8)
    px = 100 * paper["teacher_success"]
    axes[0].plot(px, paper["success_gain_pts"], "*", ms=14, color="C3", label="paper")
    axes[1].plot(px, paper["force_ratio"], "*", ms=14, color="C3", label="paper")
    axes[0].axhline(0.0, color="k", lw=0.8)
    axes[1].axhline(1.0, color="k", lw=0.8)
    axes[0].set_ylabel("success gain, ours - teacher (points)")
    axes[1].set_ylabel("mean peak force, ours / teacher")
    for ax in axes:
        ax.set_xlabel("teacher success on the test throws (%)")
        ax.grid(alpha=0.3)
        ax.legend(loc="best")
    fig.suptitle("ours distilled from each teacher, paired on the same test throws (95 % CI)")
    fig.tight_layout()
    return fig


def validation_figure(rows: dict[str, list[dict]], picks: dict[str, tuple[str, int]]):
    """Validation success of the teacher runs against training steps, the picks (teacher ->
    (run, step)) marked."""
    fig, ax = plt.subplots(figsize=(7, 3.6))
    for run, rs in rows.items():
        if not rs:
            continue
        steps = [r["step"] for r in rs]
        ax.plot(steps, [100 * r["val_success_rate"] for r in rs], ".-", label=run)
        for name, (pick_run, step) in picks.items():
            for r in rs:
                if pick_run == run and r["step"] == step:
                    ax.plot(step, 100 * r["val_success_rate"], "o", mfc="none", ms=10, color="k")
                    ax.annotate(
                        name,
                        (step, 100 * r["val_success_rate"]),
                        textcoords="offset points",
                        xytext=(4, -12),
                        fontsize=8,
                    )
    ax.set_xlabel("training step")
    ax.set_ylabel("validation success (%)")
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    return fig


def _cell(row: dict, key: str, ci: str, scale: float = 1.0, digits: int = 1) -> str:
    v = row.get(key)
    if v is None or not np.isfinite(v):
        return "-"
    lo, hi = row[ci]
    return f"{v * scale:.{digits}f} [{lo * scale:.{digits}f}, {hi * scale:.{digits}f}]"


def teachers_table(metrics: dict):
    """The frontier as a table of strings, one row per teacher (95 % intervals)."""
    import pandas as pd

    out = []
    for name, r in with_nan(metrics)["teachers"].items():
        out.append(
            {
                "teacher": name,
                "teacher succ. (%)": _cell(r, "teacher_success", "teacher_success_ci95", 100),
                "ours succ. (%)": _cell(r, "ours_success", "ours_success_ci95", 100),
                "gain (points)": _cell(r, "success_gain_pts", "success_gain_ci95"),
                "teacher F (N)": _cell(r, "teacher_force_n", "teacher_force_n_ci95"),
                "ours F (N)": _cell(r, "ours_force_n", "ours_force_n_ci95"),
                "force ratio": _cell(r, "force_ratio", "force_ratio_ci95", digits=2),
                "teacher v_rel/v": _cell(
                    r, "teacher_rel_contact_ratio", "teacher_rel_contact_ratio_ci95", digits=2
                ),
                "ours v_rel/v": _cell(
                    r, "ours_rel_contact_ratio", "ours_rel_contact_ratio_ci95", digits=2
                ),
                "kept": r["n_kept"],
            }
        )
    return pd.DataFrame(out)


FRONTIER_HEADING = "## Where the paper's contrast holds"
PAPER_REGIME = (0.45, 0.65)  # teacher test success around the paper's 54.7 % teacher


def _fmt(v, ci, scale=1.0, digits=1, sign=False) -> str:
    if v is None or not np.isfinite(v):
        return "-"
    f = f"{{:{'+' if sign else ''}.{digits}f}}"
    return f"{f.format(v * scale)} [{f.format(ci[0] * scale)}, {f.format(ci[1] * scale)}]"


def regime_teacher(metrics: dict) -> str | None:
    """The policy teacher in the paper's regime: test success in :data:`PAPER_REGIME`,
    nearest the paper's 54.7 % (None if none is)."""
    paper = metrics["paper"]["teacher_success"]
    inside = [
        (abs(r["teacher_success"] - paper), n)
        for n, r in metrics["teachers"].items()
        if r.get("reference_teacher", n) == n
        and PAPER_REGIME[0] <= r["teacher_success"] <= PAPER_REGIME[1]
    ]
    return min(inside)[1] if inside else None


def frontier_claims(metrics: dict, names: tuple[str, ...]) -> list[tuple[str, str, str, str]]:
    """Claim rows of the paper's contrast for the teachers ``names`` (the paper's regime and
    Table I's teacher): the teacher's success, ours' gain and the force ratio."""
    paper = metrics["paper"]
    rows = []
    for n in names:
        r = metrics["teachers"].get(n)
        if r is None:
            continue
        gain_ok = bool(np.isfinite(r["success_gain_pts"]) and r["success_gain_ci95"][0] > 0)
        if not gain_ok:
            gain_verdict = "**not reproduced**"
        elif r["success_gain_ci95"][1] < paper["success_gain_pts"]:
            gain_verdict = "reproduced (a smaller gain)"
        else:
            gain_verdict = "reproduced"
        lo, hi = r["force_ratio_ci95"]
        if not np.isfinite(r["force_ratio"]):
            ratio_verdict = "-"
        elif lo <= paper["force_ratio"]:
            ratio_verdict = "reproduced"
        elif hi < 1.0:
            ratio_verdict = f"**not reproduced** (gentler, but far from {paper['force_ratio']:.2f})"
        else:
            ratio_verdict = "**not reproduced**"
        rows += [
            (
                f"`{n}`: the teacher executed directly, success",
                f"{100 * paper['teacher_success']:.1f}%",
                _fmt(r["teacher_success"], r["teacher_success_ci95"], 100) + " %",
                "in the paper's regime"
                if PAPER_REGIME[0] <= r["teacher_success"] <= PAPER_REGIME[1]
                else "outside the paper's regime",
            ),
            (
                f"`{n}`: success gain, ours from it minus it (paired)",
                f"{paper['success_gain_pts']:+.1f} points",
                _fmt(r["success_gain_pts"], r["success_gain_ci95"], sign=True) + " points",
                gain_verdict,
            ),
            (
                f"`{n}`: mean peak force, ours from it / it (paired)",
                f"{paper['force_ratio']:.2f}",
                _fmt(r["force_ratio"], r["force_ratio_ci95"], digits=2),
                ratio_verdict,
            ),
        ]
    return rows


def mechanism_lines(metrics: dict) -> list[str]:
    """Per teacher, the numbers behind the frontier: its success against ours' gain, and the
    contact ratio (the give) against the force."""
    out = []
    for n, r in metrics["teachers"].items():
        if not np.isfinite(r.get("ours_success", float("nan"))):
            out.append(f"- `{n}`: {r['n_kept']} catches kept, too few for a manifold.")
            continue
        out.append(
            f"- `{n}` ({r['n_kept']} catches kept): teacher {100 * r['teacher_success']:.1f} %, "
            f"ours {100 * r['ours_success']:.1f} % ({r['success_gain_pts']:+.1f} points); "
            f"contact ratio teacher {r['teacher_rel_contact_ratio']:.2f}, kept catches "
            f"{_or_dash(r.get('kept_rel_contact_ratio'))}, ours {r['ours_rel_contact_ratio']:.2f}; "
            f"median peak force teacher {r['teacher_force_n']:.1f} N, "
            f"ours {r['ours_force_n']:.1f} N"
        )
    return out


GIVE_RATIO = 0.8  # a teacher gives when it meets the object at most at this share of its speed


def giving_lines(metrics: dict) -> list[str]:
    """Which teachers give (median contact ratio <= :data:`GIVE_RATIO`) and whether `ours`
    distilled from them is softer than the final direct policy (force intervals apart)."""
    rows = metrics["teachers"]
    final = rows.get("direct_final")
    giving = [
        n
        for n, r in rows.items()
        if r["teacher_rel_contact_ratio"] <= GIVE_RATIO and r.get("reference_teacher", n) == n
    ]
    out = []
    if not giving:
        out.append(
            f"- No teacher gives (median contact ratio <= {GIVE_RATIO}): "
            + ", ".join(f"`{n}` {r['teacher_rel_contact_ratio']:.2f}" for n, r in rows.items())
            + "."
        )
    g = rows.get("direct_give")
    if g is not None:
        meets = g["teacher_rel_contact_ratio"] <= GIVE_RATIO and g["teacher_success"] >= 0.8
        out.append(
            f"- `direct_give`, the direct policy trained with the give term, meets the object at "
            f"{g['teacher_rel_contact_ratio']:.2f} of its speed and catches "
            f"{100 * g['teacher_success']:.1f} % (target: <= {GIVE_RATIO} and >= 80 %: "
            f"{'met' if meets else '**not met**'})."
        )
    for n in giving:
        r = rows[n]
        line = (
            f"`{n}` gives (median contact ratio {r['teacher_rel_contact_ratio']:.2f}); `ours` "
            f"from it meets the object at {r['ours_rel_contact_ratio']:.2f} of its speed, "
            f"median peak force {_fmt(r['ours_force_n'], r['ours_force_n_ci95'])} N"
        )
        if final is not None and np.isfinite(r["ours_force_n"]):
            below = r["ours_force_n_ci95"][1] < final["teacher_force_n_ci95"][0]
            line += (
                f" against the final direct policy's "
                f"{_fmt(final['teacher_force_n'], final['teacher_force_n_ci95'])} N "
                f"({r['ours_force_n'] / final['teacher_force_n']:.2f} x; intervals "
                f"{'apart' if below else 'overlapping'}), catching "
                f"{100 * r['ours_success']:.1f} %."
            )
        out.append("- " + line)
    return out


def _or_dash(v) -> str:
    return "-" if v is None or not np.isfinite(v) else f"{v:.2f}"


def frontier_section(metrics: dict, table_md: str) -> list[str]:
    """REPORT.md's section on the teacher frontier (empty without its metrics)."""
    if not metrics:
        return []
    metrics = with_nan(metrics)
    regime = regime_teacher(metrics)
    shown = tuple(n for n in (regime, "direct_final") if n)
    lines = [
        "",
        FRONTIER_HEADING,
        "",
        "The paper's contrast is a student against its own teacher: its manifold, distilled from "
        "a direct policy that caught 54.7 %, beat that policy by +30.4 points at 0.27 x the "
        "force. Table I's teacher here catches far more, so the frontier distils `ours` from "
        "teachers of every quality with one recipe (the same rollout throws, the same number of "
        "kept catches, the same keep rule, manifold and controller) and runs each against its "
        "teacher on the same test throws.",
        "",
        "| claim | paper | this reproduction (95 % CI) | verdict |",
        "|---|---|---|---|",
    ]
    lines += [f"| {a} | {b} | {c} | {d} |" for a, b, c, d in frontier_claims(metrics, shown)]
    if regime is None:
        lines += ["", "No teacher's test success lies in the paper's regime (45-65 %)."]
    lines += ["", table_md, "", "What decides each row:", ""]
    lines += mechanism_lines(metrics)
    lines += ["", *giving_lines(metrics)]
    lines += ["", "![teacher frontier](figures/teacher_frontier.png)"]
    return lines
