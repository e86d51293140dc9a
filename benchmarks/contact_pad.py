"""What a softer palm pad would do: the first impact's force against holding the object.

In MuJoCo's soft contact the constraint's reference acceleration is ``-b v - k r`` with damping
``b = 2 / (d_max * timeconst)`` and stiffness ``k = d / (d_max^2 timeconst^2 dampratio^2)``
(``solref = (timeconst, dampratio)``, ``d`` the impedance of ``solimp``).  At first touch the
penetration ``r`` is zero, so the first peak is set by the damping term alone: about
``2 m v / (d timeconst)`` for an object of mass ``m`` meeting the palm at relative speed ``v``,
whatever the dampratio; the stiffness, which sets how far a held object sinks, scales with
``1 / (timeconst dampratio)^2``.  A longer time constant lowers every method's force, and SPEC
3.4's bound on sinking (under 2 mm in a closed hand) then needs a smaller dampratio, an
underdamped contact that lets the object bounce.

For each pad in :data:`PADS` (the hand's and the object's ``solref``; the committed one
first) this measures, without a throw, the deepest sinking of four objects held in a closed
hand and the peak force of a sphere dropped on the open palm from 15 cm (``kinocatch.world
.probes``, as in the unit tests), and with throws, the zero-action base and the committed
policy (trained on the committed pad) on ``n_throws`` validation throws (never the test throws).
A pad is a change of the world, not of a method: it would apply to every method and need a
retrain.  Usage: ``python benchmarks/contact_pad.py [n_throws]``; writes
``benchmarks/results/contact_pad.json``.
"""

from __future__ import annotations

import json
import sys

import numpy as np
import torch
from validation import VALIDATION_SEED

from kinocatch.evaluation.statistics import contact_forces
from kinocatch.io import write_json
from kinocatch.methods.policy import PolicyMethod, ZeroActionMethod
from kinocatch.params import REPO_ROOT, Params, load_params
from kinocatch.runtime.episodes import episode_seeds, run_episodes
from kinocatch.world.objects import make_variants
from kinocatch.world.probes import settle_in_palm

# (timeconst s, dampratio): the committed pad, then longer time constants with the dampratio
# that keeps the stiffness (timeconst x dampratio about 0.01 s), and one at the committed ratio
PADS = [(0.01, 1.0), (0.015, 0.7), (0.02, 0.5), (0.015, 1.0)]
HELD = ("box_larger", "sphere_smaller", "capsule_smaller", "ellipsoid_larger")
SINK_LIMIT_M = 0.002  # SPEC 3.4


def with_pad(timeconst: float, dampratio: float) -> Params:
    """The paper profile with the hand's and the object's ``solref`` set to this pad."""
    pad = [timeconst, dampratio]
    return load_params(
        profile="paper",
        overrides={"env.contact.hand_solref": pad, "env.contact.object_solref": pad},
    )


def probe(params: Params, variants: dict) -> dict:
    sink = {
        n: float(settle_in_palm(params, variants[n], closed=True).penetration[-300:].max())
        for n in HELD
    }
    drop = settle_in_palm(
        params, variants["sphere_smaller"], closed=False, steps=400, drop_height=0.15
    )
    return {
        "sink_m": sink,
        "max_sink_m": max(sink.values()),
        "holds_within_spec": max(sink.values()) < SINK_LIMIT_M,
        "drop_peak_force_n": float(np.linalg.norm(drop.force, axis=1).max()),
    }


def damping_law_n(df, params: Params) -> np.ndarray:
    """Per episode with contact, the first peak the contact damping predicts:
    ``2 m v_n / (d_max timeconst)``, with ``v_n`` the speed into the palm at first contact."""
    tc = params.env.contact.hand_solref[0]
    d_max = params.env.contact.hand_solimp[1]
    v_n = df["rel_contact_normal_speed_m_s"].to_numpy(dtype=float)
    return 2.0 * df["mass_kg"].to_numpy(dtype=float) * v_n / (d_max * tc)


def throws(params: Params, seeds: np.ndarray) -> dict:
    out = {}
    for name, method in (
        ("zero_action", ZeroActionMethod(params)),
        ("policy", PolicyMethod.load(REPO_ROOT / "models" / "policy", params)),
    ):
        df = run_episodes(params, method, seeds, desc=name)
        out[name] = {
            "success_rate": float(df["success"].mean()),
            "peak_contact_force_n": float(np.nanmean(contact_forces(df))),
            "rel_contact_speed_m_s_median": float(np.nanmedian(df["rel_contact_speed_m_s"])),
            # measured first-impact peak over the damping law's, episodes with contact
            "peak_over_damping_law_quartiles": np.nanquantile(
                contact_forces(df) / damping_law_n(df, params), [0.25, 0.5, 0.75]
            ).tolist(),
        }
    return out


def main(n_throws: int = 200) -> dict:
    torch.set_num_threads(1)
    p0 = load_params(profile="paper")
    variants = make_variants(p0.objects)
    seeds = episode_seeds(n_throws, VALIDATION_SEED)
    rows = []
    for tc, dr in PADS:
        p = with_pad(tc, dr)
        row = {"timeconst_s": tc, "dampratio": dr, **probe(p, variants)}
        if row["holds_within_spec"] or (tc, dr) == PADS[0]:
            row["throws"] = throws(p, seeds)
        rows.append(row)
        print(json.dumps(row), flush=True)
    ref = rows[0]
    for r in rows:
        r["drop_force_over_committed"] = r["drop_peak_force_n"] / ref["drop_peak_force_n"]
    res = {
        "n_throws": n_throws,
        "seed": VALIDATION_SEED,
        "sink_limit_m": SINK_LIMIT_M,
        "committed": list(p0.env.contact.hand_solref),
        "pads": rows,
    }
    write_json(REPO_ROOT / "benchmarks" / "results" / "contact_pad.json", res)
    return res


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 200)
