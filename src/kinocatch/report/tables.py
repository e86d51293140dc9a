"""Table I and the per-variant table as text: markdown, CSV-ready frames and LaTeX, from the
statistics of :mod:`kinocatch.evaluation.statistics`.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from kinocatch.evaluation.statistics import METRICS, PAPER_METRICS, PAPER_TABLE1

LABELS = {
    "success_rate": "Succ. (%)",
    "peak_contact_force_n": "Peak F_c (N)",
    "net_force_n": "Net F (N)",
    "peak_velocity_mm_s": "Peak v (mm/s)",
    "rel_contact_speed_m_s": "Contact v_rel (m/s)",
    "plan_latency_ms": "Plan (ms)",
}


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
