"""Which validation measure should keep the residual policy's checkpoint?

(``train_residual.select_by``.)

``train_rl`` and ``train_residual`` validate every ``eval_every`` steps on ``train.val_seed``'s
throws and keep one checkpoint by ``select_by``: the validation score (the success bonus of the
reward, which pays for softness between ``reward.gentle_force_n``) or plain success, ties
broken by the score.  This reads a run's validation curve (``plots/<stage>/validation.csv``,
both measures at every evaluation; the curve does not depend on the rule, which only picks a
row) and reports the checkpoint each rule keeps.  Usage:
``python studies/residual_selection.py [stage [name]]`` (default ``train_residual``, the
stage's curve as it is now); writes ``studies/results/<name>.json`` (default
``residual_selection``).  No episode is run.
"""

from __future__ import annotations

import sys

import harness
import pandas as pd

from kinocatch.learn.training import improves
from kinocatch.params import REPO_ROOT, load_params

RULES = ("score", "success")


def kept_row(curve: pd.DataFrame, select_by: str) -> dict:
    """The validation row the training would keep under ``select_by`` (as the training does:
    one evaluation after another, a row replaces the kept one when it ``improves`` on it)."""
    best, best_success, best_score = None, -1.0, -1.0
    for row in curve.to_dict("records"):
        if improves(select_by, row["val_success_rate"], row["val_score"], best_success, best_score):
            best, best_success, best_score = row, row["val_success_rate"], row["val_score"]
    return {k: (int(v) if k == "step" else float(v)) for k, v in best.items()}


def main(stage: str = "train_residual", name: str = "residual_selection") -> dict:
    p = load_params(profile="paper")
    curve = pd.read_csv(REPO_ROOT / "plots" / stage / "validation.csv")
    out = {
        "stage": stage,
        "n_val_throws": p.train.n_val_throws,
        "reward_success_impact_share": p.reward.success_impact_share,
        "reward_gentle_force_n": list(p.reward.gentle_force_n),
        "validation": curve.to_dict("records"),
        "kept": {rule: kept_row(curve, rule) for rule in RULES},
    }
    for rule, row in out["kept"].items():
        print(
            f"select_by={rule:<8} step {row['step']:>9,d}: validation success "
            f"{100 * row['val_success_rate']:.1f} %, score {row['val_score']:.3f}, "
            f"peak force {row['val_peak_force_n']:.1f} N"
        )
    harness.write_results(name, out, {f"{stage}.select_by": "success"})
    return out


if __name__ == "__main__":
    main(*sys.argv[1:3])
