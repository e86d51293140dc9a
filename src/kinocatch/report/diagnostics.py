"""docs/diagnostics.md: every benchmark and study result, rendered from its JSON.

The benchmark scripts in ``benchmarks/`` write ``benchmarks/results/<name>.json``, the studies
in ``studies/`` write ``studies/results/<name>.json``; this module renders all of them into
one page, so no number is copied by hand.  Each section opens with the
first paragraph of its script's docstring (what it measures), then the scalar results as a
table, lists of runs as tables, and a ``note`` the JSON carries (for instance, that it was
measured on an earlier version of the world).  ``python -m kinocatch.report --diagnostics``
rewrites the page; a test fails when the committed page differs from the JSON files.
"""

from __future__ import annotations

import ast
import json
from pathlib import Path

HEADER = (
    "# Diagnostics\n\n"
    "Generated from `benchmarks/results/*.json` and `studies/results/*.json` by "
    "`python -m kinocatch.report --diagnostics`; do not edit by hand. Each section is one "
    "results file of a script in `benchmarks/` (speed and scale) or `studies/` (run it to "
    "refresh its JSON). Studies run on validation throws (`studies/harness.py`), never on the "
    "test throws of Table I.\n"
)


def _fmt(v) -> str:
    if isinstance(v, bool) or v is None:
        return str(v).lower() if isinstance(v, bool) else "-"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if v != v:  # NaN
            return "-"
        return f"{v:.4g}"
    if isinstance(v, list):
        if all(not isinstance(x, (dict, list)) for x in v):
            items = ", ".join(_fmt(x) for x in v[:8])
            return f"[{items}{', ...' if len(v) > 8 else ''}]"
        if all(isinstance(x, list) for x in v):
            items = "; ".join(_fmt(x) for x in v[:8])
            return f"[{items}{'; ...' if len(v) > 8 else ''}]"
    if isinstance(v, dict):
        return ", ".join(f"{k}: {_fmt(x)}" for k, x in v.items())
    return str(v).replace("|", "/")


def _flatten(d: dict, prefix: str = "") -> tuple[list[tuple[str, object]], list[tuple[str, list]]]:
    """Scalar leaves (dotted key, value) and lists of dicts (dotted key, rows)."""
    scalars, tables = [], []
    for k, v in d.items():
        key = f"{prefix}{k}"
        if isinstance(v, dict):
            s, t = _flatten(v, key + ".")
            scalars += s
            tables += t
        elif isinstance(v, list) and v and all(isinstance(x, dict) for x in v):
            tables.append((key, v))
        else:
            scalars.append((key, v))
    return scalars, tables


def _table(rows: list[dict]) -> list[str]:
    cols: list[str] = []
    flat = []
    for r in rows:
        s, _ = _flatten(r)
        flat.append(dict(s))
        cols += [c for c, _ in s if c not in cols]
    lines = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    lines += ["| " + " | ".join(_fmt(f.get(c)) for c in cols) + " |" for f in flat]
    return lines


def script_summary(path: Path) -> str:
    """First paragraph of a benchmark script's docstring (empty if there is none)."""
    if not path.is_file():
        return ""
    doc = ast.get_docstring(ast.parse(path.read_text())) or ""
    return " ".join(doc.split("\n\n")[0].split())


FOLDERS = ("benchmarks", "studies")


def script_of(root: Path, folder: str, stem: str) -> str:
    """The script that writes ``<folder>/results/<stem>.json``: ``<stem>.py``, or the script
    whose name ``stem`` extends (``direct_trials_joint`` is ``direct_trials.py``'s)."""
    parts = stem.split("_")
    for k in range(len(parts), 0, -1):
        name = "_".join(parts[:k])
        if (root / folder / f"{name}.py").is_file():
            return f"{folder}/{name}.py"
    return f"{folder}/{stem}.py"


def build_diagnostics(root: Path) -> str:
    results = [(f, p) for f in FOLDERS for p in sorted((root / f / "results").glob("*.json"))]
    lines = [HEADER]
    lines += ["| result | script |", "|---|---|"]
    lines += [f"| [{p.stem}](#{p.stem}) | `{script_of(root, f, p.stem)}` |" for f, p in results]
    for folder, p in results:
        d = json.loads(p.read_text())
        lines += ["", f"## {p.stem}", ""]
        summary = script_summary(root / script_of(root, folder, p.stem))
        if summary:
            lines += [summary, ""]
        note = d.pop("note", None) if isinstance(d, dict) else None
        if note:
            lines += [f"> **Note.** {note}", ""]
        scalars, tables = _flatten(d) if isinstance(d, dict) else ([("value", d)], [])
        if scalars:
            lines += ["| quantity | value |", "|---|---|"]
            lines += [f"| {k} | {_fmt(v)} |" for k, v in scalars]
        for key, rows in tables:
            lines += ["", f"`{key}`:", ""] + _table(rows)
    return "\n".join(lines) + "\n"
