"""Where every measured catcher sits in success against mean peak force, and the paper's target.

    python benchmarks/frontier.py

Simulates nothing: it reads the results files of the benchmarks that varied one lever of the
catch (``benchmarks/results/*.json``, all on validation throws of seed ``VALIDATION_SEED``,
never the test throws) and puts their rows in one picture, with the region that issue 16 asks
of ``ours`` (success at least the paper's 85.1 % at a mean peak force at most its 32.1 N).
The series differ in what the catcher knows and in how many throws they ran, which the legend
and ``frontier.json`` say; a row's success interval is about +-5 points at 150 throws and
+-1.5 points at 2000. Three conditions:

* the scripted catcher planned from the **true** launch state (``give_sweep``: palm speed of
  the give; ``aim_sweep``: where the object lands on the hand);
* catchers that see only the **perceived** object states, as in Table I: the zero-action base
  and the committed policy (``policy_margin``, ``policy_give``, ``residual_trials``), the
  short-budget PPO trials (``reward_trials``, ``residual_trials``), ``ours`` on differently
  filtered datasets (``filter_sweep``), ``ours_refined`` at several impact weights
  (``refine_impact``), and ``ours`` / ``ours_refined`` / the policy on 2000 throws
  (``ours_vs_baseline``);
* **softer pads** (``contact_pad``): a change of the world, not of a catcher.

Writes ``benchmarks/results/frontier.json`` (every point with its source) and
``benchmarks/results/frontier.png`` / ``.pdf``; prints which points lie in the target region.
"""

from __future__ import annotations

import json

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
from validation import VALIDATION_SEED

from kinocatch.io import save_figure, write_json
from kinocatch.params import REPO_ROOT

RESULTS = REPO_ROOT / "benchmarks" / "results"
TARGET_SUCCESS, TARGET_FORCE_N = 0.851, 32.1  # the paper's ours (issue 16's target)
MEAN_FORCE = "peak_contact_force_n_mean"  # the scripted sweeps' name for the same mean


def _load(name: str) -> dict:
    res = json.loads((RESULTS / f"{name}.json").read_text())
    if res.get("seed") != VALIDATION_SEED:
        raise SystemExit(f"{name}.json ran on seed {res.get('seed')}, not {VALIDATION_SEED}")
    return res


def _point(label: str, row: dict, n: int, force_key: str = "peak_contact_force_n") -> dict:
    return {"label": label, "success_rate": row["success_rate"], "force_n": row[force_key], "n": n}


def series() -> dict[str, dict]:
    """Every benchmark row as a point, grouped by series (with its condition)."""
    out: dict[str, dict] = {}

    def add(name, condition, points):
        out[name] = {"condition": condition, "points": points}

    give = _load("give_sweep")
    add(
        "scripted, give palm speed",
        "true state",
        [
            _point(f"{r['palm_speed_m_s']:g} m/s", r, give["n_throws"], MEAN_FORCE)
            for r in give["speeds"]
        ],
    )
    aim = _load("aim_sweep")
    add(
        "scripted, aim offset",
        "true state",
        [
            _point(
                f"{100 * r['aim_offset_m']:g} cm", r, aim["n_throws"], "peak_contact_force_n_mean"
            )
            for r in aim["settings"]
        ],
    )
    margin = _load("policy_margin")
    n = margin["n_throws"]
    add(
        "zero-action base",
        "perceived",
        [_point("policy_margin", margin["zero_action"], n)]
        + [_point("policy_give", _load("policy_give")["zero_action"], 500)]
        + [_point("residual_trials", _load("residual_trials")["zero_action"], 400)],
    )
    pg, rt = _load("policy_give"), _load("residual_trials")
    committed = [_point("policy_margin", margin["policy"], n)]
    committed += [
        _point(f"give {r['offset_m_s']:+g} m/s", r, pg["n_throws"]) for r in pg["offsets"]
    ]
    for label, pol in rt["policies"].items():
        if pol["residual_scale_rad"] == 0.1:
            committed += [
                _point(f"{k}", r, rt["n_throws"]) for k, r in pol["masked"].items() if k != "whole"
            ]
        else:  # the full run with smaller joint corrections, not kept
            add("policy, 0.03 rad run", "perceived", [_point(label, pol["masked"]["whole"], 400)])
    add("committed policy and variants", "perceived", committed)
    trials = [
        _point(f"scale {r['residual_scale_rad']:g} rad", r, rt["n_throws"]) for r in rt["trials"]
    ]
    rw = _load("reward_trials")
    trials += [_point(k, r, rw["n_throws"]) for k, r in rw["variants"].items()]
    add("short-budget PPO trials", "perceived", trials)
    fs = _load("filter_sweep")
    add(
        "ours, dataset filters",
        "perceived",
        [
            _point(
                "local {local_quantile} ratio {ratio_quantile} force {force_quantile}".format(**r),
                r,
                r["n_val_throws"],
            )
            for r in fs["settings"]
        ],
    )
    ri = _load("refine_impact")
    add(
        "ours_refined, impact weights",
        "perceived",
        [
            _point(f"w {r['refine_impact_weight']:g}, {r['refine_steps']} steps", r, ri["n_throws"])
            for r in ri["settings"]
        ],
    )
    ob = _load("ours_vs_baseline")
    add(
        "2000 throws",
        "perceived",
        [
            {
                "label": m,
                "success_rate": ob["success_rate"][m],
                "force_n": ob["peak_contact_force_n"][m],
                "n": ob["n_throws"],
            }
            for m in ob["success_rate"]
        ],
    )
    pads = _load("contact_pad")
    add(
        "softer pads (world change)",
        "perceived, another world",
        [
            _point(
                f"{who}, {1000 * p['timeconst_s']:g} ms / {p['dampratio']:g}", r, pads["n_throws"]
            )
            for p in pads["pads"]
            if p["timeconst_s"] > 0.01 and p.get("throws")
            for who, r in p["throws"].items()
        ],
    )
    return out


def in_target(pt: dict) -> bool:
    return pt["success_rate"] >= TARGET_SUCCESS and pt["force_n"] <= TARGET_FORCE_N


def plot(data: dict) -> plt.Figure:
    fig, ax = plt.subplots(figsize=(8.5, 5.5))
    corner = (0, 100 * TARGET_SUCCESS)  # the target region, up to 100 % and from 0 N
    ax.add_patch(
        plt.Rectangle(corner, TARGET_FORCE_N, 100 * (1 - TARGET_SUCCESS), color="0.9", zorder=0)
    )
    styles = {"true state": "s", "perceived": "o", "perceived, another world": "^"}
    for name, s in data.items():
        xs = [p["force_n"] for p in s["points"]]
        ys = [100 * p["success_rate"] for p in s["points"]]
        ax.scatter(xs, ys, marker=styles[s["condition"]], s=28, label=f"{name} ({s['condition']})")
    ax.scatter([TARGET_FORCE_N], [100 * TARGET_SUCCESS], marker="*", s=220, color="k", zorder=5)
    ax.annotate(
        "paper's ours (85.1 %, 32.1 N)",
        (TARGET_FORCE_N, 100 * TARGET_SUCCESS),
        textcoords="offset points",
        xytext=(-150, 10),
    )
    ax.axhline(100 * TARGET_SUCCESS, color="k", lw=0.6, ls="--")
    ax.axvline(TARGET_FORCE_N, color="k", lw=0.6, ls="--")
    ax.set_xlim(17, 47)
    ax.set_ylim(55, 100)
    ax.set_xlabel("mean peak contact force (N)")
    ax.set_ylabel("success (%)")
    ax.set_title("Validation throws: every measured catcher, and issue 16's target (upper left)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="lower right")
    return fig


def main() -> dict:
    data = series()
    hits = {
        name: [p["label"] for p in s["points"] if in_target(p)]
        for name, s in data.items()
        if any(in_target(p) for p in s["points"])
    }
    perceived = [
        p | {"series": name}
        for name, s in data.items()
        if s["condition"] == "perceived"
        for p in s["points"]
    ]
    catching = [p for p in perceived if p["success_rate"] >= TARGET_SUCCESS]
    out = {
        "seed": VALIDATION_SEED,
        "target": {"success_rate": TARGET_SUCCESS, "force_n": TARGET_FORCE_N},
        "series": data,
        "in_target": hits,
        "n_points": sum(len(s["points"]) for s in data.values()),
        "n_perceived": len(perceived),
        "n_in_target_perceived": sum(in_target(p) for p in perceived),
        # the softest of this world's catchers that see what Table I's see and catch as often
        # as the paper's ours
        "softest_perceived_at_target_success": min(catching, key=lambda p: p["force_n"]),
    }
    write_json(RESULTS / "frontier.json", out)
    save_figure(plot(data), RESULTS / "frontier")
    soft = out["softest_perceived_at_target_success"]
    print(
        f"{out['n_points']} points; softest perceived-state catcher at >= 85.1 %: "
        f"{soft['series']} {soft['label']}, {100 * soft['success_rate']:.1f} % at "
        f"{soft['force_n']:.1f} N; in the target region:"
    )
    for name, labels in hits.items():
        print(f"  {name}: {', '.join(labels)}")
    return out


if __name__ == "__main__":
    main()
