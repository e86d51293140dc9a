"""Does a smaller decoder buy the synthesis latency goal (p50 <= 0.05 ms) without losing catches?

Refits the ``ours`` manifold of the paper profile with other decoder widths (same data, split,
seed and every other hyper-parameter), then for each fit, next to the committed one:

* times the synthesis API and the bare network on one thread, one query at a time over the
  held-out conditions (the same code as ``benchmarks/synthesis.py``, all fits in one run), and
* runs ``ours`` and ``ours_replan`` on validation throws with their own seed (never the test
  throws).

Usage: ``python benchmarks/decoder_size.py [n_throws]``; writes
``benchmarks/results/decoder_size.json``.  The models are fitted into a temporary directory.
"""

from __future__ import annotations

import os

for _v in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[_v] = "1"  # numpy's BLAS on one thread, as in the latency benchmark

import sys  # noqa: E402
import tempfile  # noqa: E402
from pathlib import Path  # noqa: E402

import torch  # noqa: E402
from manifold_seed_spread import METHODS, evaluate  # noqa: E402
from synthesis import _time_single  # noqa: E402
from validation import VALIDATION_SEED  # noqa: E402

from kinocatch.io import write_json  # noqa: E402
from kinocatch.manifold import dataset as kd  # noqa: E402
from kinocatch.manifold.fit import fit, heldout_metrics, split_indices  # noqa: E402
from kinocatch.manifold.fk_torch import ArmFK  # noqa: E402
from kinocatch.manifold.model import ManifoldModel  # noqa: E402
from kinocatch.manifold.synthesis import Synthesizer  # noqa: E402
from kinocatch.params import REPO_ROOT, load_params  # noqa: E402
from kinocatch.runtime.episodes import episode_seeds  # noqa: E402
from kinocatch.world.env import CatchEnv  # noqa: E402

WIDTHS = [[128, 128, 128], [256, 256, 128], [256, 256]]


def latency(model: ManifoldModel, threshold: float, queries, n: int = 20000) -> dict:
    syn = Synthesizer(model, threshold)
    torch.set_num_threads(1)
    api = _time_single(syn.synthesize, queries, n)
    core = _time_single(syn.fast_xi, queries, n)
    return {"api_p50_ms": api["single_p50_ms"], "core_p50_ms": core["single_p50_ms"]}


def main(n: int = 100) -> dict:
    p = load_params(profile="paper")
    M = p.manifold
    ds = kd.load(REPO_ROOT / "data" / "dataset.npz")
    committed = ManifoldModel.load(REPO_ROOT / "models" / "manifold" / "ours")
    ix = CatchEnv(p, variants=None).scene.ix
    fk = ArmFK.palm(ix)  # the fit's palm term
    tr, va, te = split_indices(len(ds), M.val_fraction, M.test_fraction, M.split_seed)
    seeds = episode_seeds(n, VALIDATION_SEED)
    queries = ds.cond[te]
    r = heldout_metrics(committed, ds, te)
    fits = [(f"{M.dec_hidden} (committed)", committed, r, REPO_ROOT)]
    with tempfile.TemporaryDirectory() as tmp:
        for widths in WIDTHS:
            root = Path(tmp) / "x".join(map(str, widths))
            (root / "models" / "manifold").mkdir(parents=True)
            os.symlink(REPO_ROOT / "models" / "policy", root / "models" / "policy")
            torch.set_num_threads(M.torch_threads)
            model, _ = fit(
                ds, M.model_copy(update={"dec_hidden": widths}), committed.lim, tr, va,
                use_geo=True, seed=p.seed, fk=fk,
            )  # fmt: skip
            model.save(root / "models" / "manifold" / "ours")
            fits.append((str(widths), model, heldout_metrics(model, ds, te), root))
        rows = []
        for name, model, r, root in fits:
            row = {"dec_hidden": name, "gen_rmse_q_rad": r["gen_rmse_q_rad"]}
            row["rec_rmse_q_rad"] = r["rec_rmse_q_rad"]
            row.update(latency(model, M.ood_threshold, queries))
            torch.set_num_threads(1)
            row.update(evaluate(p, root, ds, seeds))
            rows.append(row)
    out = {"n_throws": n, "seed": VALIDATION_SEED, "runs": rows}
    head = f"{'decoder':<24} {'gen RMSE':>9} {'API p50':>9} {'net p50':>9} "
    print(head + " ".join(f"{m:>12}" for m in METHODS))
    for r in rows:
        print(
            f"{r['dec_hidden']:<24} {r['gen_rmse_q_rad']:9.4f} {r['api_p50_ms']:9.4f} "
            f"{r['core_p50_ms']:9.4f} " + " ".join(f"{100 * r[m]:11.1f}%" for m in METHODS)
        )
    write_json(REPO_ROOT / "benchmarks" / "results" / "decoder_size.json", out)
    return out


if __name__ == "__main__":
    main(*(int(x) for x in sys.argv[1:]))
