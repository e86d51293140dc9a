"""How should the compliant controller shape and close the hand?

The controller of every reference method (``ours`` and the other planners) holds the fingers at
``control.preshape_synergy`` during the approach and closes them fully once the perceived object
is within ``control.close_distance_m`` of the palm (or ``close_lead_s`` before the reference's
t_c, or on sensed contact). ``distillation_gap.py`` found that this rule, with the teacher's own
arm commands, loses about one catch in six that the teacher's hand makes: the direct policy
approaches with its fingers already half closed.

This runs, on validation throws (never the test throws), for each setting of the pre-shape and
the closing distance: ``ours`` on every throw (the method the setting is chosen for), and the
teacher's recorded arm commands with the controller's hand (``replay_exact_hand`` of
``distillation_gap.py``) on the throws the teacher caught. :func:`best_setting` keeps the
setting under which ``ours`` catches most (the lower peak force on ties); ``params.yaml`` holds
it (a test checks). Usage: ``python studies/hand_closure.py [n_throws [preshapes [distances]]]``
(comma-separated lists); writes ``studies/results/hand_closure.json``.
"""

from __future__ import annotations

import sys

import harness
import torch
from harness import PRESHAPES, VALIDATION_SEED, ExactReplay, StepRecorder, stored_references

from kinocatch.manifold import dataset as kd
from kinocatch.methods.registry import build_methods
from kinocatch.params import REPO_ROOT, load_params
from kinocatch.runtime.episodes import run_episodes

DISTANCES = [0.12]


def best_setting(out: dict) -> dict:
    """The rule (:func:`harness.best_row`): the setting whose ``ours`` catches most."""
    r = harness.best_row(
        out["settings"],
        score=lambda row: row["ours"]["success_rate"],
        force=lambda row: row["ours"]["peak_contact_force_n"],
    )
    return {"preshape_synergy": r["preshape_synergy"], "close_distance_m": r["close_distance_m"]}


def main(n: int, preshapes: list[float], distances: list[float]) -> dict:
    torch.set_num_threads(1)
    p = load_params(profile="paper")
    seeds = harness.validation_seeds(n)
    ds_committed = kd.load(REPO_ROOT / "data" / "dataset.npz")
    rec = StepRecorder(build_methods(p, REPO_ROOT, ds_committed, ["baseline"])["baseline"])
    df_t = run_episodes(p, rec, seeds, desc="teacher")
    ds = kd.build(df_t, rec.arrays(), p.dataset, sorted(df_t["variant"].unique()))
    q, qd = kd.unpack(ds.xi, ds.horizon)
    refs = stored_references(ds, q, qd, ds.t_c)
    caught = df_t.loc[df_t["success"].astype(bool), "seed"].to_numpy()
    out = {
        "n_throws": n,
        "seed": VALIDATION_SEED,
        "committed": {
            "preshape_synergy": p.control.preshape_synergy,
            "close_distance_m": p.control.close_distance_m,
        },
        "teacher": harness.table1_metrics(df_t),
        "n_teacher_caught": int(len(caught)),
        "settings": [],
    }
    for dist in distances:
        for pre in preshapes:
            ov = {"control.preshape_synergy": pre, "control.close_distance_m": dist}
            pp = load_params(profile="paper", overrides=ov)
            ours = build_methods(pp, REPO_ROOT, ds_committed, ["ours"])["ours"]
            hand = ExactReplay("replay_exact_hand", pp, rec.steps, refs, gains=False)
            row = {
                "preshape_synergy": pre,
                "close_distance_m": dist,
                "ours": harness.run(pp, ours, seeds, desc=f"ours {ov}"),
                "replay_exact_hand": harness.run(pp, hand, caught, desc=f"hand {ov}"),
            }
            out["settings"].append(row)
            o, h = row["ours"], row["replay_exact_hand"]
            print(
                f"preshape {pre:g}, close at {dist:g} m: ours {o['success_rate']:.1%} at "
                f"{o['peak_contact_force_n']:.1f} N; teacher's arm, controller's hand "
                f"{h['success_rate']:.1%} of the teacher's catches"
            )
    out["best"] = best_setting(out)
    print("best (ours catches most):", out["best"])
    harness.write_results("hand_closure", out, {f"control.{k}": v for k, v in out["best"].items()})
    return out


if __name__ == "__main__":
    a = sys.argv[1:]
    main(
        int(a[0]) if a else 300,
        harness.floats(a[1]) if len(a) > 1 else PRESHAPES,
        harness.floats(a[2]) if len(a) > 2 else DISTANCES,
    )
