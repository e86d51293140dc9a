"""Table I and friends: bootstrap intervals, method tables (md / csv / tex), paper numbers.

Every number in a table comes from the per-episode DataFrame of
:func:`kinocatch.evaluation.run_episodes`; nothing is typed by hand except the paper's own
reported values (:data:`PAPER_TABLE1`), shown beside ours.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

# the paper's Table I (peak v is reported in mm/s, see SPEC 3.7)
PAPER_TABLE1 = {
    "baseline": {
        "success_rate": 0.547,
        "peak_contact_force_n": 120.7,
        "net_force_n": 9.85,
        "peak_velocity_mm_s": 187.3,
    },
    "ours": {
        "success_rate": 0.851,
        "peak_contact_force_n": 32.1,
        "net_force_n": 4.3,
        "peak_velocity_mm_s": 83.1,
    },
}
METRICS = (
    "success_rate",
    "peak_contact_force_n",
    "net_force_n",
    "peak_velocity_mm_s",
    "rel_contact_speed_m_s",
)
PAPER_METRICS = METRICS[:4]  # the paper reports no contact speed
LABELS = {
    "success_rate": "Succ. (%)",
    "peak_contact_force_n": "Peak F_c (N)",
    "net_force_n": "Net F (N)",
    "peak_velocity_mm_s": "Peak v (mm/s)",
    "rel_contact_speed_m_s": "Contact v_rel (m/s)",
    "plan_latency_ms": "Plan (ms)",
}


def bootstrap_ci(
    x: np.ndarray, n_boot: int, seed: int, stat=np.mean, level: float = 0.95
) -> tuple[float, float, float]:
    """Point estimate and percentile bootstrap interval of ``stat`` over the finite values."""
    x = np.asarray(x, dtype=float)
    x = x[np.isfinite(x)]
    if x.size == 0:
        return float("nan"), float("nan"), float("nan")
    rng = np.random.default_rng(seed)
    idx = rng.integers(0, x.size, size=(n_boot, x.size))
    boots = stat(x[idx], axis=1)
    a = (1 - level) / 2
    return float(stat(x)), float(np.quantile(boots, a)), float(np.quantile(boots, 1 - a))


def method_summary(df: pd.DataFrame, n_boot: int, seed: int) -> dict:
    """Per method: each Table-I metric with its 95 % bootstrap interval, plus latency.

    Success is over all episodes (an unstable episode is a failure).  Peak and net contact
    force are over the episodes with contact, the peak (rebound) velocity over the successful
    catches: after a miss it measures the object falling past the hand, not the impact.
    Episodes flagged unstable (MuJoCo bad-velocity warning) are left out of the force and
    velocity statistics; their count is reported.
    """
    out = {}
    for name, g in df.groupby("method", sort=False):
        row: dict = {"n_episodes": int(len(g))}
        succ = g["success"].to_numpy(dtype=float)
        row["success_rate"], *ci = bootstrap_ci(succ, n_boot, seed)
        row["success_rate_ci95"] = ci
        unstable = g["unstable"].to_numpy(dtype=bool) if "unstable" in g else np.zeros(len(g), bool)
        row["n_unstable"] = int(unstable.sum())
        stable = g[~unstable]
        touched = stable[np.isfinite(stable["first_contact_time_s"])]
        caught = stable[stable["success"].astype(bool)]
        for m in METRICS[1:]:
            src = caught if m == "peak_velocity_mm_s" else touched
            if m not in src:  # rows of an older run lack the newer columns
                row[m], row[f"{m}_ci95"] = float("nan"), [float("nan"), float("nan")]
                continue
            row[m], *ci = bootstrap_ci(src[m].to_numpy(), n_boot, seed)
            row[f"{m}_ci95"] = ci
        lat = g["plan_latency_ms"].to_numpy()
        row["plan_latency_ms"], *ci = bootstrap_ci(lat, n_boot, seed, stat=np.median)
        row["plan_latency_ms_ci95"] = ci
        out[str(name)] = row
    return out


def _fmt(v: float, ci, scale: float = 1.0, digits: int = 1) -> str:
    if not np.isfinite(v):
        return "-"
    return f"{v * scale:.{digits}f} [{ci[0] * scale:.{digits}f}, {ci[1] * scale:.{digits}f}]"


def table1(summary: dict) -> pd.DataFrame:
    """Table I as a DataFrame of strings: ours (with 95 % CI) and the paper's numbers."""
    rows = []
    for name, r in summary.items():
        row = {"method": name}
        for m in METRICS:
            scale = 100.0 if m == "success_rate" else 1.0
            row[LABELS[m]] = _fmt(r[m], r[f"{m}_ci95"], scale, 2 if m.endswith("_m_s") else 1)
            if m in PAPER_METRICS:
                paper = PAPER_TABLE1.get(name, {}).get(m)
                row[f"paper {LABELS[m]}"] = "-" if paper is None else f"{paper * scale:.1f}"
        lat = r["plan_latency_ms"]
        row[LABELS["plan_latency_ms"]] = f"{lat:.3f}" if np.isfinite(lat) else "-"
        row["n"] = r["n_episodes"]
        rows.append(row)
    return pd.DataFrame(rows)


def per_variant(df: pd.DataFrame) -> pd.DataFrame:
    """Success (%) and mean peak force per method and object variant."""
    g = df.groupby(["variant", "method"], sort=True)
    t = pd.DataFrame(
        {"success_%": 100 * g["success"].mean(), "peak_force_n": g["peak_contact_force_n"].mean()}
    ).reset_index()
    return t.pivot(index="variant", columns="method", values=["success_%", "peak_force_n"]).round(1)


def to_markdown(df: pd.DataFrame) -> str:
    cols = [str(c) for c in df.columns]
    lines = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    for _, r in df.iterrows():
        lines.append("| " + " | ".join(str(v) for v in r.to_numpy()) + " |")
    return "\n".join(lines) + "\n"


def to_latex(df: pd.DataFrame, caption: str) -> str:
    cols = [str(c) for c in df.columns]
    esc = lambda s: str(s).replace("%", r"\%").replace("_", r"\_")  # noqa: E731
    lines = [
        r"\begin{table}[htbp]",
        r"\centering",
        rf"\caption{{{esc(caption)}}}",
        r"\scriptsize",
        r"\begin{tabular}{" + "l" * len(cols) + "}",
        r"\toprule",
        " & ".join(esc(c) for c in cols) + r" \\",
        r"\midrule",
    ]
    for _, r in df.iterrows():
        lines.append(" & ".join(esc(v) for v in r.to_numpy()) + r" \\")
    lines += [r"\bottomrule", r"\end{tabular}", r"\end{table}", ""]
    return "\n".join(lines)
