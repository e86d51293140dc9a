"""Benchmark: synthesis latency on one CPU thread, against kNN lookup and a ProMP mean.

    python benchmarks/synthesis.py [--n 20000]

Uses the committed artifacts (models/manifold/ours, data/dataset.npz).  Single queries are timed
one call at a time over held-out conditions (p50 / p99), the batch as one call over 1024 states:
the API's torch batch path in float32 (the default) and in bfloat16, and the numpy path that
single queries take.  The bfloat16 path's distance from float32 is measured on the held-out
conditions.  The CasADi/IPOPT planner of `online_opt` is timed on the first ``--n-opt`` of the
same conditions in the same run (its solve dominates; it is not cache-bound like the network).
Prints a table and writes benchmarks/results/synthesis.json.
"""

from __future__ import annotations

import os

for _v in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[_v] = "1"  # one thread, set before numpy loads its BLAS

import argparse  # noqa: E402
import platform  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402
import torch  # noqa: E402

from kinocatch.io import write_json  # noqa: E402
from kinocatch.manifold import dataset as kd  # noqa: E402
from kinocatch.manifold.fit import stage_split  # noqa: E402
from kinocatch.manifold.model import ManifoldModel  # noqa: E402
from kinocatch.manifold.synthesis import Synthesizer  # noqa: E402
from kinocatch.methods.baselines import ConditionalProMP, NearestTrajectory  # noqa: E402
from kinocatch.methods.registry import build_methods  # noqa: E402
from kinocatch.params import REPO_ROOT, load_params  # noqa: E402
from kinocatch.world.env import CatchEnv  # noqa: E402


def _time_single(fn, queries: np.ndarray, n: int, warmup: int = 200, warmup_s: float = 1.0):
    """p50 / p99 / mean of ``n`` one-at-a-time calls, after ``warmup`` calls and ``warmup_s``."""
    t_end = time.perf_counter() + warmup_s  # caches, branch predictors and the clock ramp up
    k = 0
    while k < warmup or time.perf_counter() < t_end:
        fn(queries[k % len(queries)])
        k += 1
    ts = np.empty(n)
    for k in range(n):
        q = queries[k % len(queries)]
        t0 = time.perf_counter()
        fn(q)
        ts[k] = time.perf_counter() - t0
    ms = ts * 1e3
    return {
        "single_p50_ms": float(np.median(ms)),
        "single_p99_ms": float(np.percentile(ms, 99)),
        "single_mean_ms": float(ms.mean()),
    }


def _time_batch(fn, batch: np.ndarray, reps: int = 30) -> float:
    fn(batch)
    ts = []
    for _ in range(reps):
        t0 = time.perf_counter()
        fn(batch)
        ts.append(time.perf_counter() - t0)
    return float(np.median(ts) * 1e3)


def _precision_gap(exact: Synthesizer, low: Synthesizer, cond: np.ndarray, xi) -> dict:
    """How far the bfloat16 batch path is from float32, and what it does to generation RMSE."""
    a, b = exact.synthesize(cond), low.synthesize(cond)
    out = {
        "max_abs_q_rad": float(np.abs(b.q - a.q).max()),
        "rms_q_rad": float(np.sqrt(np.mean((b.q - a.q) ** 2))),
        "max_abs_qd_rad_s": float(np.abs(b.qd - a.qd).max()),
        "rms_qd_rad_s": float(np.sqrt(np.mean((b.qd - a.qd) ** 2))),
        "max_abs_t_c_s": float(np.abs(b.t_c - a.t_c).max()),
        "n": int(len(cond)),
    }
    if xi is not None:  # against the held-out data, after projection
        q_data = xi[:, : a.q[0].size].reshape(a.q.shape)
        for name, r in (("float32", a), ("bf16", b)):
            out[f"gen_rmse_q_rad_{name}"] = float(np.sqrt(np.mean((r.q - q_data) ** 2)))
    return out


def _time_online_opt(p, ds, queries: np.ndarray, n: int) -> dict:
    """IPOPT interception plans from the home pose, one state after another (warm-started from
    the previous solution, as in the evaluation), on the same held-out conditions."""
    planner = build_methods(p, REPO_ROOT, ds, ["online_opt"])["online_opt"].planner
    env = CatchEnv(p, variants=[next(iter(ds.variants))])
    radius, home = env.scene.variant.bounding_radius, env.home_q.copy()
    env.close()
    plan = lambda q: planner.plan(q, home, radius, 0.0)  # noqa: E731
    out = _time_single(plan, queries[:n], n, warmup=5, warmup_s=0.0)
    out["n"] = int(n)
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--n", type=int, default=20000)
    ap.add_argument("--n-opt", type=int, default=100, help="online_opt plans to time")
    ap.add_argument("--profile", default=None)
    args = ap.parse_args()
    torch.set_num_threads(1)
    p = load_params(profile=args.profile)
    ds = kd.load(REPO_ROOT / "data" / "dataset.npz")
    tr, _, te = stage_split(len(ds), p.manifold)
    model = ManifoldModel.load(REPO_ROOT / "models" / "manifold" / "ours")
    syn = Synthesizer(model, p.manifold.ood_threshold)
    queries = ds.cond[te] if len(te) else ds.cond
    rng = np.random.default_rng(0)
    batch = queries[rng.integers(len(queries), size=1024)]
    knn = NearestTrajectory(ds, tr)
    promp = ConditionalProMP(ds, p.evaluate.promp_basis, p.evaluate.promp_ridge, tr)

    def torch_eager(q):
        with torch.no_grad():
            model.generate(q)

    out = {
        "machine": f"{platform.processor() or platform.machine()}, {os.cpu_count()} cores",
        "threads": 1,
        "n_queries": args.n,
        "latent_dim": model.config["latent_dim"],
        "dec_hidden": model.config["dec_hidden"],
        "dim": model.config["dim"],
    }
    out.update(_time_single(syn.synthesize, queries, args.n))
    out["batch1024_ms"] = _time_batch(syn.synthesize, batch)  # torch batch path, float32
    numpy_path = Synthesizer(model, p.manifold.ood_threshold, batch_min=10**9)
    out["batch1024_numpy_ms"] = _time_batch(numpy_path.synthesize, batch)
    bf16 = Synthesizer(model, p.manifold.ood_threshold, batch_precision="bfloat16")
    out["batch1024_bf16_ms"] = _time_batch(bf16.synthesize, batch)
    xi_te = ds.xi[te] if len(te) else None
    out["bf16_vs_float32"] = _precision_gap(numpy_path, bf16, queries, xi_te)
    out["core"] = _time_single(syn.fast_xi, queries, args.n)
    out["torch_eager"] = _time_single(torch_eager, queries, min(args.n, 5000))
    out["knn"] = _time_single(knn.synthesize, queries, args.n)
    out["knn"]["batch1024_ms"] = _time_batch(knn.synthesize, batch)
    out["knn"]["n_library"] = int(len(tr))
    out["promp"] = _time_single(promp.synthesize, queries, args.n)
    out["promp"]["batch1024_ms"] = _time_batch(promp.synthesize, batch)
    out["online_opt"] = _time_online_opt(p, ds, queries, args.n_opt)
    out["online_opt_over_api_p50"] = out["online_opt"]["single_p50_ms"] / out["single_p50_ms"]
    out["goals"] = {"single_p50_ms": 0.05, "single_p99_ms": 0.2, "batch1024_ms": 5.0}
    print(f"{'method':<22} {'p50 ms':>9} {'p99 ms':>9} {'batch1024 ms':>13}")
    print(
        f"{'manifold (API)':<22} {out['single_p50_ms']:9.4f} {out['single_p99_ms']:9.4f} "
        f"{out['batch1024_ms']:13.2f}"
    )
    print(f"{'  batch, numpy path':<22} {'':>9} {'':>9} {out['batch1024_numpy_ms']:13.2f}")
    print(f"{'  batch, bfloat16':<22} {'':>9} {'':>9} {out['batch1024_bf16_ms']:13.2f}")
    print(
        f"{'manifold (core xi)':<22} {out['core']['single_p50_ms']:9.4f} "
        f"{out['core']['single_p99_ms']:9.4f}"
    )
    print(
        f"{'manifold (torch eager)':<22} {out['torch_eager']['single_p50_ms']:9.4f} "
        f"{out['torch_eager']['single_p99_ms']:9.4f}"
    )
    print(
        f"{'online_opt (IPOPT)':<22} {out['online_opt']['single_p50_ms']:9.4f} "
        f"{out['online_opt']['single_p99_ms']:9.4f}   "
        f"({out['online_opt_over_api_p50']:.0f}x the API's p50)"
    )
    for k in ("knn", "promp"):
        print(
            f"{k:<22} {out[k]['single_p50_ms']:9.4f} {out[k]['single_p99_ms']:9.4f} "
            f"{out[k]['batch1024_ms']:13.2f}"
        )
    gap = out["bf16_vs_float32"]
    print(
        f"bfloat16 vs float32: q max {gap['max_abs_q_rad']:.4f} rad, rms {gap['rms_q_rad']:.5f}"
        f" rad; generation RMSE {gap.get('gen_rmse_q_rad_bf16', float('nan')):.4f} rad"
        f" (float32 {gap.get('gen_rmse_q_rad_float32', float('nan')):.4f})"
    )
    write_json(REPO_ROOT / "benchmarks" / "results" / "synthesis.json", out)


if __name__ == "__main__":
    main()
