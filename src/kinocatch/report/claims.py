"""The paper's claims, this reproduction's numbers and a verdict on each (REPORT.md's table).

Each claim is built from the metrics files; nothing is typed by hand except the paper's own
numbers (:data:`kinocatch.evaluation.statistics.PAPER_TABLE1` and the claims' texts).
"""

from __future__ import annotations

# "the RL stage beats its non-learned part beyond the noise" (the issue on impact-aware
# catching): at least this many more points of test success, or this fraction less mean peak
# force, than the zero-action base
MARGIN_SUCCESS_POINTS = 6.0
MARGIN_FORCE_FRACTION = 0.10


def ci_above(a: dict, b: dict, key: str) -> bool | None:
    """Whether ``a``'s 95 % interval of ``key`` lies entirely above ``b``'s (None: unknown)."""
    ia, ib = a.get(f"{key}_ci95"), b.get(f"{key}_ci95")
    if not ia or not ib or None in ia or None in ib:
        return None
    return ia[0] > ib[1]


def ci(r: dict, key: str, scale: float = 1.0, digits: int = 1) -> str:
    v, iv = r.get(key), r.get(f"{key}_ci95") or [None, None]
    if v is None:
        return "-"
    s = f"{v * scale:.{digits}f}"
    if iv[0] is not None:
        s += f" [{iv[0] * scale:.{digits}f}, {iv[1] * scale:.{digits}f}]"
    return s


def paired_ci(train: dict) -> str:
    """`` (paired 95 % interval lo to hi)`` of the policy's success margin over its base on the
    test throws, when metrics/train.json has it."""
    iv = train.get("margin_success_points_ci95")
    return "" if not iv else f", paired 95 % interval {iv[0]:+.1f} to {iv[1]:+.1f}"


def other_runs(reruns: dict, scale: float | None = None) -> str:
    """Other train_rl runs' test success margins, by joint-correction scale (``scale`` first)."""
    groups: dict[float | None, list[str]] = {}
    for label, r in reruns.items():
        run = f"{label.replace('_', ' ')} {r['margin_success_points']:+.1f}"
        groups.setdefault(r.get("residual_scale_rad", scale), []).append(run)
    parts = [
        ("" if s == scale else f"with {s:g} rad joint corrections: ") + ", ".join(runs)
        for s, runs in sorted(groups.items(), key=lambda g: g[0] != scale)
    ]
    where = "; the margin in other residual-policy runs (studies/results/train_rerun.json): "
    return where + "; ".join(parts) + " points" if parts else ""


def verdict(ok: bool | None) -> str:
    return {True: "reproduced", False: "**not reproduced**", None: "n/a"}[ok]


def matches(r: dict, key: str, paper_value: float) -> str:
    """Verdict on a number the paper reports for a reference (the baseline), not a claim to beat.

    Reproduced when the paper's value lies inside our 95 % interval; otherwise not, saying in
    which direction ours differs (a baseline far stronger than the paper's is not a reproduction
    of it either).
    """
    iv = r.get(f"{key}_ci95")
    if not iv or None in iv:
        return verdict(None)
    if iv[0] <= paper_value <= iv[1]:
        return verdict(True)
    side = "higher" if iv[0] > paper_value else "lower"
    return f"{verdict(False)} (here {side})"


def refined_claim(refined: dict, base: dict) -> tuple[str, str, str, str]:
    """The paper's comparison for ``ours_refined`` (the latent search with the impact term):
    its peak-force interval below the baseline's, its success not below the baseline's
    interval."""
    apart = ci_above(base, refined, "peak_contact_force_n")
    lo = (base.get("success_rate_ci95") or [None])[0]
    held = None if lo is None or "success_rate" not in refined else refined["success_rate"] >= lo
    return (
        "`ours_refined` (latent search with the impact term) softer than the baseline "
        "(peak-force CIs apart, success not below the baseline's interval)",
        "32.1 vs 120.7 N",
        f"{ci(refined, 'peak_contact_force_n')} vs {ci(base, 'peak_contact_force_n')} N; "
        f"success {ci(refined, 'success_rate', 100)} %",
        verdict(None if apart is None or held is None else bool(apart and held)),
    )


def contrast_claims(ev: dict) -> list[tuple[str, str, str, str]]:
    """The paper's contrast (ours against the direct policy, paired on the same throws): the
    success gap in points and the force ratio, beside the paper's +30.4 points and 0.27."""
    c = ev.get("contrast", {}).get("baseline")
    if not c:
        return []
    gap, giv = c["success_gap_points"], c["success_gap_points_ci95"]
    ratio, riv = c["force_ratio"], c["force_ratio_ci95"]
    paper = c["paper"]
    if None in (gap, ratio, *giv, *riv):  # e.g. a tiny profile where nothing was touched
        return [
            (
                "The contrast: success gap and force ratio, ours against the direct policy",
                f"{paper['success_gap_points']:+.1f} points, {paper['force_ratio']:.2f}",
                "-",
                verdict(None),
            )
        ]
    return [
        (
            "The contrast: success gap, ours minus the direct policy (paired on the test throws)",
            f"{paper['success_gap_points']:+.1f} points",
            f"{gap:+.1f} [{giv[0]:+.1f}, {giv[1]:+.1f}] points",
            verdict(bool(giv[0] > 0)),
        ),
        (
            "The contrast: mean peak force, ours / the direct policy (paired)",
            f"{paper['force_ratio']:.2f}",
            f"{ratio:.2f} [{riv[0]:.2f}, {riv[1]:.2f}]",
            verdict(bool(riv[1] < 1.0)),
        ),
    ]


def sensitivity_claims(sens: dict) -> list[tuple[str, str, str, str]]:
    """The paper's sensitivity sentence (above 70 % at errors of the estimated initial state up
    to 0.05 m and 0.3 m/s) under the ``launch`` reading, the error on the estimate a synthesis is
    conditioned on: by its own plan-once pipeline (``ours_once``) and by ``ours``, which
    re-queries from the later readings."""
    top = sens.get("readings", {}).get("launch", sens)
    rows = []
    for name, what in (
        ("ours_once", "the paper's plan-once pipeline `ours_once`"),
        ("ours", "`ours`, re-querying from later readings"),
    ):
        r = top.get("methods", {}).get(name)
        if r is None:
            continue
        v = r["success_mean"][-1]
        rows.append(
            (
                f"Sensitivity: {what} above 70 % at the largest error of the launch estimate "
                "(0.05 m, 0.3 m/s; reading `launch`)",
                "> 70 %",
                f"{v:.1%} (+- {r['success_std'][-1]:.1%})",
                verdict(v > 0.7),
            )
        )
    return rows


def paper_claims(train: dict, ev: dict, sens: dict):
    """(claim, paper, this reproduction, verdict) rows of what the paper states, from the
    stages' metrics: its Table I, its contrast, its sensitivity sentence and "real-time
    synthesis without online nonlinear optimization" (a plan within one control period)."""
    claims = table1_claims(ev) + contrast_claims(ev)
    ours = ev["methods"].get("ours", {})
    claims += sensitivity_claims(sens)
    lat = ours.get("plan_latency_ms")
    control_period_ms = ev.get("control_period_ms", float("nan"))
    claims.append(
        (
            "Real-time synthesis without online nonlinear optimization (ours plans within one "
            f"{control_period_ms:g} ms control period)",
            "real time",
            "-" if lat is None else f"{lat:.3f} ms per plan",
            verdict(None if lat is None else lat <= control_period_ms),
        )
    )
    return claims


def table1_claims(ev: dict) -> list[tuple[str, str, str, str]]:
    """The rows of the paper's Table I: the baseline's and ours' numbers, and ours against the
    baseline (95 % intervals apart)."""
    M = ev["methods"]
    ours, base = M.get("ours", {}), M.get("baseline", {})
    paper = ev.get("paper", {})
    pb, po = paper.get("baseline", {}), paper.get("ours", {})

    def lower_better(key):
        if key not in ours or ours.get(key) is None:
            return None
        return ours[key] <= po[key]

    def beats_baseline(key, higher=False):
        return ci_above(ours, base, key) if higher else ci_above(base, ours, key)

    claims = []
    sr = ours.get("success_rate")
    claims.append(
        (
            "Baseline (the direct RL policy executed directly) success",
            f"{pb['success_rate']:.1%}",
            ci(base, "success_rate", 100) + " %",
            matches(base, "success_rate", pb["success_rate"]),
        )
    )
    claims.append(
        (
            "Baseline peak contact force",
            f"{pb['peak_contact_force_n']} N",
            ci(base, "peak_contact_force_n") + " N",
            matches(base, "peak_contact_force_n", pb["peak_contact_force_n"]),
        )
    )
    claims.append(
        (
            "Ours success",
            f"{po['success_rate']:.1%}",
            ci(ours, "success_rate", 100) + " %",
            verdict(None if sr is None else sr >= po["success_rate"]),
        )
    )
    for key, lab, unit in (
        ("peak_contact_force_n", "Ours peak contact force", "N"),
        ("net_force_n", "Ours net force", "N"),
        ("peak_velocity_mm_s", "Ours peak velocity", "mm/s"),
    ):
        claims.append(
            (lab, f"{po[key]} {unit}", ci(ours, key) + f" {unit}", verdict(lower_better(key)))
        )
    claims.append(
        (
            "Ours better than the baseline (95 % CIs apart): success",
            "85.1 vs 54.7 %",
            "yes" if beats_baseline("success_rate", True) else "no",
            verdict(beats_baseline("success_rate", True)),
        )
    )
    claims.append(
        (
            "Ours better than the baseline (95 % CIs apart): peak force",
            "32.1 vs 120.7 N",
            "yes" if beats_baseline("peak_contact_force_n") else "no",
            verdict(beats_baseline("peak_contact_force_n")),
        )
    )
    return claims


def artifact_targets(
    residual: dict, ev: dict, syn: dict, runs: dict
) -> list[tuple[str, str, str, str]]:
    """(target, goal, this reproduction, verdict) rows of this artifact's own targets: the
    direct policy at the paper's baseline success, ``ours_refined``'s comparison, the residual
    policy against its scripted base, and the latency goals."""
    reruns, own_scale = runs.get("reruns", {}), runs.get("committed", {}).get("residual_scale_rad")
    M = ev["methods"]
    ours, base = M.get("ours", {}), M.get("baseline", {})
    pb = ev.get("paper", {}).get("baseline", {})
    rows = []
    bsr = base.get("success_rate")
    rows.append(
        (
            "The direct policy catches at least the paper's baseline (success)",
            f">= {pb.get('success_rate', float('nan')):.1%}",
            ci(base, "success_rate", 100) + " %",
            verdict(None if bsr is None else bsr >= pb["success_rate"]),
        )
    )
    if "ours_refined" in M:
        rows.append(refined_claim(M["ours_refined"], base))
    pol, zero = residual.get("test_success_rate"), residual.get("zero_action_test_success_rate")
    fpol = residual.get("test_peak_contact_force_n")
    fzero = residual.get("zero_action_test_peak_contact_force_n")
    if None not in (pol, zero, fpol, fzero):
        d_sr, d_f = pol - zero, (fzero - fpol) / fzero if fzero else 0.0
        rows.append(
            (
                "`residual_rl` beats its scripted base beyond the noise "
                f"(>= {MARGIN_SUCCESS_POINTS:g} points success or "
                f">= {MARGIN_FORCE_FRACTION * 100:g} % less mean peak force)",
                f">= {MARGIN_SUCCESS_POINTS:g} points",
                f"policy {pol:.1%} / {fpol:.1f} N vs its zero-action base {zero:.1%} / "
                f"{fzero:.1f} N ({d_sr * 100:+.1f} points of success{paired_ci(residual)}, "
                f"{abs(d_f):.1%} {'less' if d_f >= 0 else 'more'} force"
                f"{other_runs(reruns, own_scale)})",
                verdict(bool(d_sr * 100 >= MARGIN_SUCCESS_POINTS or d_f >= MARGIN_FORCE_FRACTION)),
            )
        )
    p50 = syn.get("single_p50_ms")
    rows.append(
        (
            "Synthesis in microseconds (single query p50, 1 thread)",
            "<= 0.05 ms",
            "-" if p50 is None else f"{p50 * 1000:.1f} us",
            verdict(None if p50 is None else p50 <= 0.05),
        )
    )
    sr = ours.get("success_rate")
    sp = ev.get("online_opt_over_ours_plan_time")
    oo_sr = M.get("online_opt", {}).get("success_rate", 1.0)
    fast = None if sp is None or sr is None else bool(sp >= 500 and sr >= oo_sr)
    bench = syn.get("online_opt_over_api_p50")
    bench_txt = "" if bench is None else f" ({bench:.0f}x warm, in the latency benchmark)"
    rows.append(
        (
            "Faster than online_opt at >= its success",
            ">= 500x",
            "-"
            if sp is None
            else f"{sp:.0f}x in the episode loop{bench_txt}; success {sr:.1%} vs {oo_sr:.1%}",
            verdict(fast),
        )
    )
    return rows
