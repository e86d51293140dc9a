"""REPORT.md: the paper's claims, this reproduction's numbers and a verdict, from the metrics.

Run by the ``report`` stage (``python -m kinocatch.report``); nothing in the report is typed by
hand except the paper's own numbers (:data:`kinocatch.evaluation.statistics.PAPER_TABLE1`
and the claims below).  Stage wall times come from papermill's record in the executed notebooks.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

from kinocatch.io import write_text
from kinocatch.params import REPO_ROOT
from kinocatch.report.diagnostics import build_diagnostics
from kinocatch.report.docsync import sync_block, sync_values

# "the RL stage beats its non-learned part beyond the noise" (the issue on impact-aware
# catching): at least this many more points of test success, or this fraction less mean peak
# force, than the zero-action base
MARGIN_SUCCESS_POINTS = 6.0
MARGIN_FORCE_FRACTION = 0.10

STAGES = [
    ("env_check", "00_env_check"),
    ("train_rl", "01_train_rl"),
    ("build_dataset", "02_build_dataset"),
    ("fit_manifold", "03_fit_manifold"),
    ("evaluate", "04_evaluate"),
    ("sensitivity", "05_sensitivity"),
]


def _load_if_present(root: Path, rel: str) -> dict:
    """A results file that may not exist yet (benchmarks): its JSON, or ``{}``."""
    return _load(root, rel) if (root / rel).is_file() else {}


def _load(root: Path, rel: str) -> dict:
    path = root / rel
    if not path.is_file():
        raise FileNotFoundError(f"{rel} is missing; run the stage that writes it (dvc repro)")
    try:
        return json.loads(path.read_text())
    except json.JSONDecodeError as err:
        raise ValueError(f"{rel} is not valid JSON: {err}") from err


def _ci_above(a: dict, b: dict, key: str) -> bool | None:
    """Whether ``a``'s 95 % interval of ``key`` lies entirely above ``b``'s (None: unknown)."""
    ia, ib = a.get(f"{key}_ci95"), b.get(f"{key}_ci95")
    if not ia or not ib or None in ia or None in ib:
        return None
    return ia[0] > ib[1]


def _ci(r: dict, key: str, scale: float = 1.0, digits: int = 1) -> str:
    v, ci = r.get(key), r.get(f"{key}_ci95") or [None, None]
    if v is None:
        return "-"
    s = f"{v * scale:.{digits}f}"
    if ci[0] is not None:
        s += f" [{ci[0] * scale:.{digits}f}, {ci[1] * scale:.{digits}f}]"
    return s


def _num(v, digits: int = 2) -> str:
    return "-" if v is None else f"{v:.{digits}f}"


def _paired_ci(train: dict) -> str:
    """`` (paired 95 % interval lo to hi)`` of the policy's success margin over its base on the
    test throws, when metrics/train.json has it."""
    ci = train.get("margin_success_points_ci95")
    return "" if not ci else f", paired 95 % interval {ci[0]:+.1f} to {ci[1]:+.1f}"


def _other_runs(reruns: dict, scale: float | None = None) -> str:
    """Other train_rl runs' test success margins, by joint-correction scale (``scale`` first)."""
    groups: dict[float | None, list[str]] = {}
    for label, r in reruns.items():
        run = f"{label.replace('_', ' ')} {r['margin_success_points']:+.1f}"
        groups.setdefault(r.get("residual_scale_rad", scale), []).append(run)
    parts = [
        ("" if s == scale else f"with {s:g} rad joint corrections: ") + ", ".join(runs)
        for s, runs in sorted(groups.items(), key=lambda g: g[0] != scale)
    ]
    where = "; the margin in other train_rl runs (benchmarks/results/train_rerun.json): "
    return where + "; ".join(parts) + " points" if parts else ""


def _verdict(ok: bool | None) -> str:
    return {True: "reproduced", False: "**not reproduced**", None: "n/a"}[ok]


def _matches(r: dict, key: str, paper_value: float) -> str:
    """Verdict on a number the paper reports for a reference (the baseline), not a claim to beat.

    Reproduced when the paper's value lies inside our 95 % interval; otherwise not, saying in
    which direction ours differs (a baseline far stronger than the paper's is not a reproduction
    of it either).
    """
    ci = r.get(f"{key}_ci95")
    if not ci or None in ci:
        return _verdict(None)
    if ci[0] <= paper_value <= ci[1]:
        return _verdict(True)
    side = "higher" if ci[0] > paper_value else "lower"
    return f"{_verdict(False)} (here {side})"


def stage_durations(root: Path) -> dict[str, float]:
    out = {}
    for stage, nb in STAGES:
        p = root / "notebooks" / "executed" / f"{nb}.ipynb"
        if p.is_file():
            meta = json.loads(p.read_text()).get("metadata", {}).get("papermill", {})
            if meta.get("duration") is not None:
                out[stage] = float(meta["duration"])
    return out


def build_report(root: Path = REPO_ROOT) -> str:
    env = _load(root, "metrics/env_check.json")
    train = _load(root, "metrics/train.json")
    data = _load(root, "metrics/dataset.json")
    man = _load(root, "metrics/manifold.json")
    ev = _load(root, "metrics/eval.json")
    sens = _load(root, "metrics/sensitivity.json")
    syn = _load_if_present(root, "benchmarks/results/synthesis.json")
    runs = _load_if_present(root, "benchmarks/results/train_rerun.json")
    reruns, own_scale = runs.get("reruns", {}), runs.get("committed", {}).get("residual_scale_rad")
    M = ev["methods"]
    ours, base = M.get("ours", {}), M.get("baseline", {})
    paper = ev.get("paper", {})
    pb, po = paper.get("baseline", {}), paper.get("ours", {})

    def lower_better(key):
        if key not in ours or ours.get(key) is None:
            return None
        return ours[key] <= po[key]

    def beats_baseline(key, higher=False):
        return _ci_above(ours, base, key) if higher else _ci_above(base, ours, key)

    claims = []
    sr = ours.get("success_rate")
    claims.append(
        (
            "Baseline (RL policy executed directly) success",
            f"{pb['success_rate']:.1%}",
            _ci(base, "success_rate", 100) + " %",
            _matches(base, "success_rate", pb["success_rate"]),
        )
    )
    claims.append(
        (
            "Baseline peak contact force",
            f"{pb['peak_contact_force_n']} N",
            _ci(base, "peak_contact_force_n") + " N",
            _matches(base, "peak_contact_force_n", pb["peak_contact_force_n"]),
        )
    )
    claims.append(
        (
            "Ours success",
            f"{po['success_rate']:.1%}",
            _ci(ours, "success_rate", 100) + " %",
            _verdict(None if sr is None else sr >= po["success_rate"]),
        )
    )
    for key, lab, unit in (
        ("peak_contact_force_n", "Ours peak contact force", "N"),
        ("net_force_n", "Ours net force", "N"),
        ("peak_velocity_mm_s", "Ours peak velocity", "mm/s"),
    ):
        claims.append(
            (lab, f"{po[key]} {unit}", _ci(ours, key) + f" {unit}", _verdict(lower_better(key)))
        )
    claims.append(
        (
            "Ours better than the baseline (95 % CIs apart): success",
            "85.1 vs 54.7 %",
            "yes" if beats_baseline("success_rate", True) else "no",
            _verdict(beats_baseline("success_rate", True)),
        )
    )
    claims.append(
        (
            "Ours better than the baseline (95 % CIs apart): peak force",
            "32.1 vs 120.7 N",
            "yes" if beats_baseline("peak_contact_force_n") else "no",
            _verdict(beats_baseline("peak_contact_force_n")),
        )
    )
    pol, zero = train.get("test_success_rate"), train.get("zero_action_test_success_rate")
    fpol = train.get("test_peak_contact_force_n")
    fzero = train.get("zero_action_test_peak_contact_force_n")
    if None not in (pol, zero, fpol, fzero):
        d_sr, d_f = pol - zero, (fzero - fpol) / fzero if fzero else 0.0
        claims.append(
            (
                "The RL stage beats its non-learned part beyond the noise "
                f"(>= {MARGIN_SUCCESS_POINTS:g} points success or "
                f">= {MARGIN_FORCE_FRACTION * 100:g} % less mean peak force)",
                "(issue target)",
                f"policy {pol:.1%} / {fpol:.1f} N vs its zero-action base {zero:.1%} / "
                f"{fzero:.1f} N ({d_sr * 100:+.1f} points of success{_paired_ci(train)}, "
                f"{abs(d_f):.1%} {'less' if d_f >= 0 else 'more'} force"
                f"{_other_runs(reruns, own_scale)})",
                _verdict(bool(d_sr * 100 >= MARGIN_SUCCESS_POINTS or d_f >= MARGIN_FORCE_FRACTION)),
            )
        )
    top = sens["methods"].get("ours", {}).get("success_mean", [None])[-1]
    claims.append(
        (
            "Sensitivity: ours above 70 % at the largest perturbation (0.05 m, 0.3 m/s)",
            "> 70 %",
            "-" if top is None else f"{top:.1%}",
            _verdict(None if top is None else top > 0.7),
        )
    )
    p50 = syn.get("single_p50_ms")
    claims.append(
        (
            "Synthesis in microseconds (single query p50 <= 0.05 ms, 1 thread)",
            "microseconds",
            "-" if p50 is None else f"{p50 * 1000:.1f} us",
            _verdict(None if p50 is None else p50 <= 0.05),
        )
    )
    sp = ev.get("online_opt_over_ours_plan_time")
    oo_sr = M.get("online_opt", {}).get("success_rate", 1.0)
    fast = None if sp is None or sr is None else bool(sp >= 500 and sr >= oo_sr)
    bench = syn.get("online_opt_over_api_p50")
    bench_txt = "" if bench is None else f" ({bench:.0f}x warm, in the latency benchmark)"
    claims.append(
        (
            "No online optimization needed: >= 500x faster than online_opt at >= its success",
            ">= 500x",
            "-"
            if sp is None
            else f"{sp:.0f}x in the episode loop{bench_txt}; success {sr:.1%} vs {oo_sr:.1%}",
            _verdict(fast),
        )
    )

    lines = [
        "# Reproduction report",
        "",
        "Generated by the `report` stage from the metrics files (`python -m kinocatch.report`); "
        "do not edit by hand.",
        f"Profile: `{ev.get('profile')}`; test throws per method: {ev.get('n_test_throws')}.",
        "",
        "## The paper's claims",
        "",
        "| claim | paper | this reproduction (95 % CI) | verdict |",
        "|---|---|---|---|",
    ]
    lines += [f"| {a} | {b} | {c} | {d} |" for a, b, c, d in claims]
    lines += ["", "## Table I (all methods)", ""]
    t1 = root / "tables" / "table1.md"
    lines += [t1.read_text() if t1.is_file() else "(tables/table1.md missing)", ""]
    lines += [
        "## Where this reproduction falls short",
        "",
    ]
    short = [c for c in claims if "not" in c[3]]
    if short:
        lines += [f"- {c[0]}: paper {c[1]}, here {c[2]}." for c in short]
    else:
        lines.append("- Every claim above is reproduced.")
    lines += [
        "",
        "See docs/design.md for why, and for what was tried.",
        "",
        "## What this artifact adds beyond the paper",
        "",
        "- Ablations behind the same interface: `ours_stiff` (manifold + stiff tracking), "
        "`ours_no_geo` (no L_geo / L_tan), `ours_refined` (latent refinement), `ours_replan` "
        "(re-querying the manifold every control step from a refit launch state), "
        "`ours_corrected` / `ours_replan_corrected` (the same with the decoded catch pose moved "
        "by IK onto the predicted interception point).",
        "- Extra baselines: `nearest` (nearest stored trajectory), `promp` (conditional ProMP), "
        "`online_opt` (CasADi + IPOPT direct transcription, solve time per throw).",
        f"- Latency benchmarks (`benchmarks/results/synthesis.json`): manifold p50 "
        f"{syn.get('single_p50_ms', float('nan')):.4f} ms, p99 "
        f"{syn.get('single_p99_ms', float('nan')):.4f} ms, "
        f"batch 1024 {syn.get('batch1024_ms', float('nan')):.2f} ms (bfloat16 layers: "
        f"{syn.get('batch1024_bf16_ms', float('nan')):.2f} ms); kNN p50 "
        f"{syn.get('knn', {}).get('single_p50_ms', float('nan')):.4f} ms; ProMP p50 "
        f"{syn.get('promp', {}).get('single_p50_ms', float('nan')):.4f} ms; `online_opt`'s "
        f"IPOPT plan p50 {syn.get('online_opt', {}).get('single_p50_ms', float('nan')):.1f} ms "
        "in the same run.",
    ]
    above = [
        f"`{n}` {_ci(r, 'success_rate', 100)} %"
        for n, r in M.items()
        if n != "baseline" and _ci_above(r, base, "success_rate")
    ]
    lines.append(
        f"- Methods whose 95 % success interval lies above the baseline's "
        f"({_ci(base, 'success_rate', 100)} %): " + (", ".join(above) or "none") + "."
    )
    tr = sens.get("transient")
    if tr:

        def at_max(summary: dict) -> str:
            return ", ".join(
                f"{n} {r['success_mean'][-1]:.1%}" for n, r in summary["methods"].items()
            )

        lines.append(
            f"- A second sensitivity analysis: the same launch-state errors, but lasting only for "
            f"the first {tr['bias_steps'] + 1} object estimates (the launch-estimation window). "
            f"Success at the largest level: {at_max(tr)} (error for the whole episode: "
            f"{at_max(sens)})."
        )
    lines += [
        "",
        "## Pipeline numbers",
        "",
        f"- env check: scripted catcher {env['scripted_success_rate']:.1%}, env/raw throughput "
        f"{env['env_vs_raw_throughput_ratio']:.2f}",
        f"- RL: {train['total_timesteps']} steps in {train['train_wall_s'] / 60:.1f} min "
        f"({train['env_steps_per_s']:.0f} env steps/s), action mode `{train.get('action_mode')}`; "
        f"test success {train['test_success_rate']:.1%}",
        f"- dataset: {data['n_trajectories']} trajectories (policy success "
        f"{data['policy_success_rate']:.1%}; {data.get('n_removed_by_filter', 0)} successes "
        f"removed by the impact-aware filter), H = {data['horizon']}; median relative contact "
        f"speed {_num(data.get('median_rel_contact_speed_m_s'))} m/s against an incoming "
        f"{_num(data.get('median_incoming_speed_m_s'))} m/s",
        f"- manifold (held out): generation RMSE {man['gen_rmse_q_rad']:.4f} rad / "
        f"{man['gen_rmse_qdot_rad_s']:.3f} rad/s (no_geo: {man['no_geo']['gen_rmse_q_rad']:.4f} / "
        f"{man['no_geo']['gen_rmse_qdot_rad_s']:.3f}); limit violations "
        f"{man['limit_violation_rate']:.1%} (no_geo {man['no_geo']['limit_violation_rate']:.1%})"
        + (
            f"; palm at the catch {100 * man['gen_palm_error_tc_m']:.1f} cm from the data's "
            f"(reconstruction {100 * man['rec_palm_error_tc_m']:.1f} cm)"
            if "gen_palm_error_tc_m" in man
            else ""
        ),
    ]
    dur = stage_durations(root)
    if dur:
        # a resumed train_rl run only re-evaluates: count the accumulated training wall time
        train_s = float(train.get("train_wall_s", 0.0))
        if "train_rl" in dur and dur["train_rl"] < train_s:
            dur["train_rl"] += train_s
        lines += [
            "",
            "Stage wall times of the last run of each stage (papermill; train_rl "
            "includes the training wall time accumulated over resumes):",
            "",
            "| stage | wall time (min) |",
            "|---|---|",
        ]
        lines += [f"| {k} | {v / 60:.1f} |" for k, v in dur.items()]
        lines.append(f"| total | {sum(dur.values()) / 60:.1f} |")
    lines += ["", "## Figures", ""]
    gifs = [m for m in ("baseline", "ours") if (root / "figures" / f"catch_{m}.gif").is_file()]
    if gifs:
        lines += ["**A caught test throw, close up (slow motion)**", ""]
        lines += ["| " + " | ".join(f"`{m}`" for m in gifs) + " |", "|" + "---|" * len(gifs)]
        lines += ["| " + " | ".join(f"![{m}](figures/catch_{m}.gif)" for m in gifs) + " |", ""]
    for fig, cap in (
        ("catch_sequences", "Catch sequences, ours and baseline"),
        ("impact_profiles", "Impact profiles (force peak-aligned, speed relative to the palm)"),
        ("sensitivity", "Sensitivity to the initial-state estimate"),
        ("manifold_interpolation", "Geodesic vs linear latent interpolation"),
        ("manifold_latent", "Latent space"),
        ("train_curves", "RL learning curves"),
        ("object_variants", "The ten object variants"),
    ):
        if (root / "figures" / f"{fig}.png").is_file():
            lines += [f"**{cap}**", "", f"![{cap}](figures/{fig}.png)", ""]
    return "\n".join(lines) + "\n"


TABLE1_START = "<!-- table1:start (tables/table1.md; python -m kinocatch.report --sync-readme) -->"
TABLE1_END = "<!-- table1:end -->"


def sync_readme_table(readme: str, table: str) -> str:
    """``readme`` with the text between the Table I markers replaced by ``table``."""
    if readme.count(TABLE1_START) != 1 or readme.count(TABLE1_END) != 1:
        raise ValueError("README must hold exactly one pair of Table I markers")
    head, rest = readme.split(TABLE1_START)
    _, tail = rest.split(TABLE1_END)
    return f"{head}{TABLE1_START}\n{table.strip()}\n{TABLE1_END}{tail}"


def claims_table(report: str) -> str:
    """The claims table of a REPORT.md text (for the README)."""
    block = report.split("## The paper's claims", 1)[1].split("\n## ", 1)[0]
    return "\n".join(line for line in block.strip().splitlines() if line.startswith("|"))


def synced_docs(root: Path) -> dict[Path, str]:
    """README.md and docs/*.md as they should read: generated blocks and marked values filled.

    The README takes Table I and the claims table of REPORT.md; every page takes the values of
    its ``<!--v ...-->`` markers (:mod:`kinocatch.report.docsync`).
    """
    readme = root / "README.md"
    text = readme.read_text()
    text = sync_readme_table(text, (root / "tables" / "table1.md").read_text())
    text = sync_block(text, "claims", claims_table((root / "REPORT.md").read_text()))
    out = {readme: sync_values(text, root)}
    for page in sorted((root / "docs").glob("*.md")):
        out[page] = sync_values(page.read_text(), root)
    return out


def sync_docs(root: Path) -> list[Path]:
    """Rewrite the pages of :func:`synced_docs` that differ; returns them."""
    changed = []
    for page, text in synced_docs(root).items():
        if page.read_text() != text:
            write_text(page, text)
            changed.append(page)
    return changed


def main(argv: list[str] | None = None) -> int:
    """``python -m kinocatch.report [ROOT]`` writes REPORT.md (the report stage);
    ``--sync-readme`` also refreshes the README's Table I and claims blocks and every marked
    number in README.md and docs/ (:mod:`kinocatch.report.docsync`), and ``--diagnostics``
    rewrites docs/diagnostics.md from benchmarks/results/*.json."""
    args = list(argv or [])
    sync = "--sync-readme" in args
    diag = "--diagnostics" in args
    args = [a for a in args if a not in ("--sync-readme", "--diagnostics")]
    root = Path(args[0]) if args else REPO_ROOT
    if diag:
        write_text(root / "docs" / "diagnostics.md", build_diagnostics(root))
        print(f"wrote {root / 'docs' / 'diagnostics.md'}")
        if not sync:
            return 0
    write_text(root / "REPORT.md", build_report(root))
    print(f"wrote {root / 'REPORT.md'}")
    if sync:
        for page in sync_docs(root):
            print(f"synced {page}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
