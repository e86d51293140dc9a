import copy
import json

import numpy as np
import pytest
import torch
from conftest import analytic_dataset

from kinocatch.manifold import geometry
from kinocatch.manifold.dataset import Dataset, grid_params, time_grid
from kinocatch.manifold.fit import fit, split_indices
from kinocatch.manifold.limits import limit_violations, project_limits, project_limits_time_major
from kinocatch.manifold.losses import loss_dyn, loss_palm, loss_tan, segment_length, w_sqnorm
from kinocatch.manifold.model import (
    CondAutoencoder,
    Limits,
    ManifoldModel,
    channel_weights,
    mlp,
    time_steps,
)
from kinocatch.manifold.synthesis import Synthesizer
from kinocatch.params import REPO_ROOT, load_params

H_PRE, H_POST = 8, 4
GRID = grid_params(H_PRE, H_POST, 0.3)
LIM = Limits(np.full(7, -3.0), np.full(7, 3.0), 3.14, 40.0)


def synthetic_dataset(n=120, seed=0) -> Dataset:
    """Trajectories that depend smoothly on a 6-D condition (analytic q and qdot)."""
    rng = np.random.default_rng(seed)
    cond = rng.normal(size=(n, 6)) * 0.3 + np.array([2.5, 0, 1.1, -4, 0, 1.5])
    w = np.linspace(1.0, 2.0, 7)

    def trajectory(c, t):
        amp = 0.3 + 0.1 * np.tanh(c[:6].sum() - 1.1)
        return amp * np.sin(w * t[:, None] + c[1]), amp * w * np.cos(w * t[:, None] + c[1])

    return analytic_dataset(cond, GRID, lambda c: 0.7 + 0.05 * (c[0] - 2.5), trajectory)


@pytest.fixture(scope="module")
def cfg():
    return load_params(
        profile="ci",
        overrides={
            "manifold.epochs": 40,
            "manifold.batch_size": 32,
            "manifold.latent_dim": 3,
            "manifold.w_palm": 0.0,  # the synthetic trajectories have no arm (see the palm tests)
        },
    ).manifold


@pytest.fixture(scope="module")
def fitted(cfg):
    ds = synthetic_dataset()
    tr, va, te = split_indices(len(ds), 0.15, 0.15, 0)
    model, hist = fit(ds, cfg, LIM, tr, va, use_geo=True, seed=0, progress=False)
    return ds, model, hist, (tr, va, te)


def test_jvp_term_equals_full_jacobian_product():
    torch.manual_seed(0)
    net = CondAutoencoder(dim=20, latent=3, enc=[16], dec=[16], cmap=[8])
    w = channel_weights(horizon=1, w_q=1.0, w_qd=0.5)[:14].repeat(2)[:20]
    xi_i, xi_j = torch.randn(5, 20, dtype=torch.float64), torch.randn(5, 20, dtype=torch.float64)
    c_i, c_j = torch.randn(5, 6, dtype=torch.float64), torch.randn(5, 6, dtype=torch.float64)
    got = loss_tan(net, xi_i, c_i, xi_j, c_j, w)
    z_i, z_j = net.encode(xi_i, c_i), net.encode(xi_j, c_j)
    res = []
    for k in range(5):
        J = torch.autograd.functional.jacobian(
            lambda z, k=k: net.decode(z[None], c_i[k : k + 1])[0][0], z_i[k]
        )
        res.append((xi_j[k] - xi_i[k]) - J @ (z_j[k] - z_i[k]))
    expect = w_sqnorm(torch.stack(res), w).mean()
    torch.testing.assert_close(got, expect)


def test_segment_length_converges_and_is_bounded():
    torch.manual_seed(1)
    net = CondAutoencoder(dim=14, latent=2, enc=[8], dec=[32, 32], cmap=[8])
    w = torch.ones(14, dtype=torch.float64)
    za, zb = (
        torch.tensor([[-2.0, 0.5]], dtype=torch.float64),
        torch.tensor([[2.0, -1.0]], dtype=torch.float64),
    )
    c = torch.zeros(1, 6, dtype=torch.float64)
    with torch.no_grad():
        lens = [float(segment_length(net, za, zb, c, w, K)) for K in (1, 2, 4, 8, 32, 256)]
        xa, _ = net.decode(za, c)
        xb, _ = net.decode(zb, c)
        chord = float(torch.sqrt(w_sqnorm(xb - xa, w)))
        # a longer curve: detour through a far point
        zm = torch.tensor([[0.0, 4.0]], dtype=torch.float64)
        detour = float(
            segment_length(net, za, zm, c, w, 128) + segment_length(net, zm, zb, c, w, 128)
        )
    assert lens[0] == pytest.approx(chord)
    assert all(b >= a - 1e-12 for a, b in zip(lens, lens[1:], strict=False))  # refinement grows
    assert abs(lens[-1] - lens[-2]) < 0.01 * lens[-1]  # converged
    assert chord <= lens[-1] <= detour


def _feasible(B=3, T=12):
    dt = torch.full((B, T - 1), 0.02, dtype=torch.float64)
    qd = 0.5 * torch.sin(torch.linspace(0, 1, T, dtype=torch.float64))[None, :, None].expand(
        B, T, 7
    )
    q = torch.zeros(B, T, 7, dtype=torch.float64)
    for k in range(1, T):  # trapezoid integration: exactly consistent
        q[:, k] = q[:, k - 1] + dt[:, k - 1, None] * 0.5 * (qd[:, k] + qd[:, k - 1])
    return q, qd.clone(), dt


def test_loss_dyn_zero_when_feasible_positive_for_each_violation():
    q, qd, dt = _feasible()
    assert float(loss_dyn(q, qd, dt, LIM)) == pytest.approx(0.0, abs=1e-20)
    bad = q.clone()
    bad[:, 5, 0] += 0.05  # inconsistent with qd
    assert float(loss_dyn(bad, qd, dt, LIM)) > 0
    lim = Limits(np.full(7, -3.0), np.full(7, 0.001), 3.14, 40.0)  # position limit
    assert float(loss_dyn(q, qd, dt, lim)) > 0
    assert float(loss_dyn(q, qd, dt, Limits(LIM.q_lo, LIM.q_hi, 0.1, 40.0))) > 0  # velocity
    assert float(loss_dyn(q, qd, dt, Limits(LIM.q_lo, LIM.q_hi, 3.14, 0.1))) > 0  # acceleration


def test_time_steps_match_the_dataset_grid():
    t_c = torch.tensor([0.63], dtype=torch.float64)
    dt = time_steps(t_c, H_PRE, H_POST, 0.3)
    np.testing.assert_allclose(dt[0].numpy(), np.diff(time_grid(0.63, GRID)))


def test_tiny_fit_drives_loss_down(fitted):
    _, _, hist, _ = fitted
    first, last = hist[0], hist[-1]
    assert last["train_rec"] < 0.5 * first["train_rec"]
    assert last["val_gen"] < first["val_gen"]
    assert "train_geo" in last and "train_tan" in last


def test_save_load_round_trip_and_numpy_export(fitted, tmp_path):
    ds, model, _, _ = fitted
    model.save(tmp_path / "m")
    m2 = ManifoldModel.load(tmp_path / "m")
    a = model.generate(ds.cond[:5])
    b = m2.generate(ds.cond[:5])
    np.testing.assert_array_equal(a[0], b[0])
    np.testing.assert_array_equal(a[1], b[1])
    assert m2.grid == model.grid and m2.grid.interpolation == ds.interpolation
    linear = ManifoldModel(m2.net, m2.norm, m2.lim, {**m2.config, "interpolation": "linear"})
    assert linear.grid.interpolation == "linear"  # the grid follows the training data's
    H = H_PRE + H_POST
    for dtype, tol in ((np.float32, 1e-4), (np.float64, 1e-10)):
        syn = Synthesizer(m2, ood_threshold=4.5, dtype=dtype)
        xi, tc, _ = syn.decode_raw(ds.cond[:5])  # the exported network, before projection
        np.testing.assert_allclose(xi, a[0], atol=tol)
        np.testing.assert_allclose(tc, a[1], atol=tol)
    ref = syn.synthesize(ds.cond[:5])
    assert ref.times.shape == (5, H) and ref.q.shape == (5, H, 7)
    assert not limit_violations(ref.q, ref.qd, ref.times, m2.lim)["any"].any()


def test_fused_single_query_path_matches_the_layer_by_layer_export(fitted):
    """The single-query forward (M folded into the decoder's first layer) is the same network."""
    ds, model, _, _ = fitted
    lin = copy.deepcopy(model.net)
    lin.cmap = mlp([6, model.config["latent_dim"]]).double()  # a linear M: folded entirely
    for net in (model.net, lin):
        m = ManifoldModel(net, model.norm, model.lim, model.config)
        for dtype, tol in ((np.float32, 1e-5), (np.float64, 1e-12)):
            syn = Synthesizer(m, ood_threshold=4.5, dtype=dtype)
            xi, tc, _ = syn.decode_raw(ds.cond[:6])
            out = syn._decode_fused(ds.cond[:6])
            np.testing.assert_allclose(out[:, :-1], xi, atol=tol)
            np.testing.assert_allclose(out[:, -1], tc, atol=tol)
            np.testing.assert_allclose(syn._decode_fused(ds.cond[2]), out[2], atol=tol)  # 1-D
            np.testing.assert_allclose(syn.fast_xi(ds.cond[2]), xi[2], atol=tol)


def test_project_limits_enforces_every_limit_and_keeps_feasible_trajectories():
    rng = np.random.default_rng(0)
    for B in (3, 32):  # both code paths: np.cumsum (small batches) and the slab-wise sum
        times = np.stack([time_grid(t, GRID) for t in rng.uniform(0.55, 0.85, B)])
        q = rng.uniform(-3, 3, (B, H_PRE + H_POST, 7))
        qd = rng.normal(0, 3, (B, H_PRE + H_POST, 7))  # breaks velocity and acceleration limits
        assert limit_violations(q, qd, times, LIM)["any"].all()
        qp, qdp = project_limits(q.copy(), qd.copy(), times, LIM)
        v = limit_violations(qp, qdp, times, LIM)
        assert not any(a.any() for a in v.values())
    # a feasible trajectory passes unchanged
    tt = times[:1]
    qd_ok = 0.5 * np.sin(2 * tt)[..., None] * np.ones(7)
    q_ok = 0.25 * (1 - np.cos(2 * tt))[..., None] * np.ones(7)
    q2, qd2 = project_limits(q_ok.copy(), qd_ok.copy(), tt, LIM)
    np.testing.assert_allclose(qd2, qd_ok, atol=1e-12)
    np.testing.assert_allclose(q2, q_ok, atol=1e-12)


def _project_reference(q, qd, times, lim):
    """The projection written out sample by sample, float64 bounds (what the fast paths match)."""
    q = np.minimum(np.maximum(q, lim.q_lo), lim.q_hi).astype(q.dtype)
    out = qd.copy()
    for b in range(qd.shape[0]):
        acc = np.zeros(7, qd.dtype)
        for k in range(1, qd.shape[1]):
            amax = qd.dtype.type((times[b, k] - times[b, k - 1]) * lim.qdd_max)
            acc = acc + np.minimum(np.maximum(qd[b, k] - qd[b, k - 1], -amax), amax)
            out[b, k] = qd[b, 0] + acc
    return q, np.minimum(np.maximum(out, -lim.qd_max), lim.qd_max)


def test_project_limits_paths_are_bit_identical():
    """Small batches, large batches and the time-major layout: the same bits, both dtypes."""
    rng = np.random.default_rng(3)
    H = H_PRE + H_POST
    for dtype in (np.float32, np.float64):
        B = 24
        times = np.stack([time_grid(t, GRID) for t in rng.uniform(0.55, 0.85, B)])
        q = rng.uniform(-4, 4, (B, H, 7)).astype(dtype)
        q[:, :, 2] = dtype(LIM.q_hi[2])  # exactly on a bound
        qd = rng.normal(0, 3, (B, H, 7)).astype(dtype)
        want = _project_reference(q, qd, times, LIM)
        big = project_limits(q.copy(), qd.copy(), times, LIM)  # B >= 16: the time-major path
        small = [
            project_limits(q[i : i + 3].copy(), qd[i : i + 3].copy(), times[i : i + 3], LIM)
            for i in range(0, B, 3)
        ]
        qt = np.ascontiguousarray(q.transpose(1, 2, 0))
        vt = np.ascontiguousarray(qd.transpose(1, 2, 0))
        project_limits_time_major(qt, vt, times, LIM)
        for got_q, got_qd in (
            big,
            (np.concatenate([s[0] for s in small]), np.concatenate([s[1] for s in small])),
            (qt.transpose(2, 0, 1), vt.transpose(2, 0, 1)),
        ):
            assert got_q.tobytes() == want[0].tobytes()
            assert got_qd.tobytes() == want[1].tobytes()


def test_batched_synthesis_matches_single_queries(fitted):
    ds, model, _, _ = fitted
    cond = np.concatenate([ds.cond, ds.cond[:8] + 0.01])  # 128 states
    one = Synthesizer(model, ood_threshold=4.5, batch_min=10**9)  # the numpy path for all
    ref = one.synthesize(cond)
    for precision, atol in (("float32", 1e-4), ("bfloat16", 0.05)):
        syn = Synthesizer(model, ood_threshold=4.5, batch_precision=precision, batch_min=64)
        got = syn.synthesize(cond)  # the torch batch path
        assert got.q.shape == ref.q.shape == (len(cond), H_PRE + H_POST, 7)
        np.testing.assert_allclose(got.q, ref.q, atol=atol)
        np.testing.assert_allclose(got.qd, ref.qd, atol=2 * atol)
        np.testing.assert_allclose(got.t_c, ref.t_c, atol=atol)
        np.testing.assert_array_equal(got.out_of_distribution, ref.out_of_distribution)
        assert not limit_violations(got.q, got.qd, got.times, model.lim)["any"].any()
        if precision == "bfloat16":  # coarser, but not by much
            assert 0 < np.abs(got.q - ref.q).max()
            assert np.sqrt(np.mean((got.q - ref.q) ** 2)) < 0.01
        # small batches take the numpy path: the same bits as the numpy path on the same rows
        # (not as rows of a larger numpy batch: BLAS may round a 3-row product differently)
        np.testing.assert_array_equal(syn.synthesize(cond[:3]).q, one.synthesize(cond[:3]).q)
    with pytest.raises(ValueError, match="batch_precision"):
        Synthesizer(model, ood_threshold=4.5, batch_precision="float16")


def test_load_errors(tmp_path, fitted):
    with pytest.raises(FileNotFoundError, match="fit_manifold"):
        ManifoldModel.load(tmp_path / "none")
    _, model, _, _ = fitted
    model.save(tmp_path / "m")
    (tmp_path / "m" / "model.pt").write_bytes(b"junk")
    with pytest.raises(ValueError, match="cannot load"):
        ManifoldModel.load(tmp_path / "m")


def test_synthesis_rejects_bad_input_and_flags_ood(fitted):
    ds, model, _, _ = fitted
    syn = Synthesizer(model, ood_threshold=4.5)
    with pytest.raises(ValueError, match="NaN"):
        syn.synthesize([np.nan, 0, 0, 0, 0, 0])
    with pytest.raises(ValueError, match="shape"):
        syn.synthesize(np.zeros(5))
    far = ds.cond[0] + np.array([5.0, 0, 0, 0, 0, 0])
    ref = syn.synthesize(np.stack([ds.cond[0], far]))
    assert ref.out_of_distribution.tolist() == [False, True]


def test_geodesic_no_longer_than_straight_line(fitted):
    ds, model, _, _ = fitted
    c = model.norm_c(torch.as_tensor((ds.cond[0] + ds.cond[1]) / 2))
    za = torch.as_tensor(model.encode(ds.xi[0], ds.cond[0])[0])
    zb = torch.as_tensor(model.encode(ds.xi[1], ds.cond[1])[0])
    g = geometry.geodesic(model, za, zb, c, n_points=10, iters=30)
    assert g["chord"] - 1e-9 <= g["length"] <= g["straight_length"] + 1e-9
    G = geometry.pullback_metric(model, za[None], c[None])
    assert G.shape == (1, 3, 3)
    assert torch.all(torch.linalg.eigvalsh(G[0]) > -1e-10)  # positive semi-definite


def test_synthesis_from_a_given_latent(fitted):
    ds, model, _, _ = fitted
    syn = Synthesizer(model, ood_threshold=4.5, dtype=np.float64)
    c = ds.cond[:3]
    zm = model.net.condition_map(model.norm_c(torch.as_tensor(c))).detach().numpy()
    np.testing.assert_allclose(syn.synthesize(c, z=zm).q, syn.synthesize(c).q, atol=1e-10)
    # an encoding of a stored trajectory decodes to the torch reconstruction (before projection)
    z = model.encode(ds.xi[0], c[0])
    rec, _ = model.reconstruct(ds.xi[0], c[0])
    xi, _, _ = syn.decode_raw(c[:1], z)
    np.testing.assert_allclose(xi, rec, atol=1e-8)
    assert syn.synthesize(c[0], z=z[0]).q.shape == (1, H_PRE + H_POST, 7)
    with pytest.raises(ValueError, match="latent must have shape"):
        syn.synthesize(c, z=zm[:2])
    with pytest.raises(ValueError, match="latent contains NaN"):
        syn.synthesize(c[0], z=np.full(zm.shape[1], np.nan))


class _ToyFK:
    """A stand-in for the arm kinematics (:class:`ArmFK`'s two paths): the 'palm' is a nonlinear
    map of q, differentiable in torch for the fit, in numpy for the latent search."""

    def __call__(self, q):
        return torch.stack(
            [q[..., 0] + torch.sin(q[..., 1]), q[..., 2] * q[..., 3], q[..., 4]], -1
        ), None

    def positions(self, q):
        q = np.asarray(q, dtype=float)
        return np.stack([q[..., 0] + np.sin(q[..., 1]), q[..., 2] * q[..., 3], q[..., 4]], -1)


toy_fk = _ToyFK()


def test_loss_palm_is_zero_on_the_data_and_counts_metres_in_its_scale():
    q = torch.randn(5, 12, 7, dtype=torch.float64)
    ks = torch.arange(6, 9)
    palm, _ = toy_fk(q[:, ks])
    assert float(loss_palm(toy_fk, q, palm, ks, 0.01)) == 0.0
    shifted = palm + torch.tensor([0.02, 0.0, 0.0], dtype=torch.float64)
    assert float(loss_palm(toy_fk, q, shifted, ks, 0.01)) == pytest.approx(4.0)


def test_palm_term_trains_and_its_bad_settings_are_named(cfg):
    ds = synthetic_dataset()
    tr, va, _ = split_indices(len(ds), 0.15, 0.15, 0)
    on = cfg.model_copy(update={"w_palm": 0.1, "palm_window": (-2, 1), "epochs": 15})
    _, hist = fit(ds, on, LIM, tr, va, use_geo=False, seed=0, progress=False, fk=toy_fk)
    assert hist[-1]["train_palm"] < hist[0]["train_palm"]
    with pytest.raises(ValueError, match="needs the arm kinematics"):
        fit(ds, on, LIM, tr, va, use_geo=False, seed=0, progress=False)
    wide = on.model_copy(update={"palm_window": (-2, H_POST + 1)})
    with pytest.raises(ValueError, match="palm_window"):
        fit(ds, wide, LIM, tr, va, use_geo=False, seed=0, progress=False, fk=toy_fk)
    off = cfg.model_copy(update={"epochs": 2})
    _, hist = fit(ds, off, LIM, tr, va, use_geo=False, seed=0, progress=False)
    assert "train_palm" not in hist[-1]


def test_limits_of_the_arm_come_from_its_range_and_the_params():
    from kinocatch.world.env import CatchEnv  # noqa: PLC0415

    p = load_params(profile="paper")
    ix = CatchEnv(p, variants=["sphere_smaller"]).scene.ix
    lim = Limits.of_arm(ix, p)
    assert np.array_equal(lim.q_lo, ix.arm_range[:, 0])
    assert np.array_equal(lim.q_hi, ix.arm_range[:, 1])
    assert (lim.qd_max, lim.qdd_max) == (p.env.arm.vel_limit_rad_s, p.manifold.acc_limit_rad_s2)
    lim.q_lo[0] = 99.0  # a copy: the scene's range is untouched
    assert ix.arm_range[0, 0] != 99.0


def test_refinement_impact_term_measures_and_lowers_the_contact_speed(fitted):
    """The impact term is the predicted object's speed relative to the reference's palm at t_c
    (the palm velocity from the FK along the decoded joint velocity); weighting it moves the
    refined latent towards a smaller one."""
    ds, model, _, _ = fitted
    syn = Synthesizer(model, ood_threshold=4.5, dtype=np.float64)
    g = np.array([0.0, 0.0, -9.81])
    x0 = ds.cond[0]
    xi, tc, _ = syn.decode_raw(x0[None])
    d = syn.H * 7
    q = xi[:, :d].reshape(1, syn.H, 7)
    qd = xi[:, d:].reshape(1, syn.H, 7)
    k = model.h_pre - 1
    got = syn._contact_speed_sq(q[:, k], qd, tc, x0, toy_fk, g)
    qc, qdc = q[0, k], qd[0, k]  # toy palm velocity by hand: its Jacobian times qdot
    v_palm = np.array([qdc[0] + np.cos(qc[1]) * qdc[1], qdc[2] * qc[3] + qc[2] * qdc[3], qdc[4]])
    v_obj = x0[3:] + g * tc[0]
    np.testing.assert_allclose(got, [np.sum((v_obj - v_palm) ** 2)], rtol=1e-5)

    def refined_speed(w):
        ref = syn.refine(x0, toy_fk, g, np.zeros(3), 4, 0.5, 1e-2, 0.1, 1e-3, impact_weight=w)
        return syn._contact_speed_sq(ref.q[:, k], ref.qd, ref.t_c, x0, toy_fk, g)[0]

    assert refined_speed(1.0) < refined_speed(0.0)


def test_refinement_line_search_never_raises_the_cost(fitted):
    """With step halvings the refined latent costs no more than M(c)'s, even at a step size
    that makes the fixed-step natural gradient climb."""
    ds, model, _, _ = fitted
    syn = Synthesizer(model, ood_threshold=4.5, dtype=np.float64)
    g = np.array([0.0, 0.0, -9.81])
    x0 = ds.cond[0]
    qd_max = model.lim.qd_max
    decode, last = syn.decode_raw, {}

    def spy(x, z=None):
        out = decode(x, z)
        last["xi"], last["tc"] = out[0], out[1]
        return out

    syn.decode_raw = spy

    def final_cost(halvings):
        syn.refine(x0, toy_fk, g, np.zeros(3), 4, 1e3, 1e-2, 0.1, 1e-3, 0.0, halvings)
        return syn._cost(last["xi"], last["tc"], x0, toy_fk, g, np.zeros(3), 0.1, qd_max)[0]

    xi, tc, _ = decode(x0[None])
    start = syn._cost(xi, tc, x0, toy_fk, g, np.zeros(3), 0.1, qd_max)[0]
    assert final_cost(0) > start  # the fixed step overshoots
    assert final_cost(4) <= start


def test_refinement_impact_setting_is_the_validation_choice():
    """params.yaml's impact-aware refinement equals studies/refine_impact.py's choice."""
    res = json.loads((REPO_ROOT / "studies/results/refine_impact.json").read_text())
    m = load_params(profile="paper").manifold
    best = res["best"]
    assert (m.refine_impact_weight, m.refine_steps) == (
        best["refine_impact_weight"],
        best["refine_steps"],
    )
    # the kept setting catches at least as often as ours on the same throws, and no setting
    # that does so is softer (the study's rule, checked on its own rows)
    row = next(
        r
        for r in res["settings"]
        if (r["refine_impact_weight"], r["refine_steps"])
        == (m.refine_impact_weight, m.refine_steps)
    )
    eligible = [r for r in res["settings"] if r["success_rate"] >= res["ours"]["success_rate"]]
    assert row in eligible
    assert row["peak_contact_force_n"] == min(r["peak_contact_force_n"] for r in eligible)


def test_interpolation_figure_has_its_labels_and_a_colorbar(fitted):
    import matplotlib

    matplotlib.use("Agg")
    from kinocatch.report.manifold_plots import interpolation_figure

    ds, model, _, _ = fitted
    fig, _ = interpolation_figure(model, ds, 0, 1, n_points=6, iters=3)
    curves, summary, bar = fig.axes[0], fig.axes[3], fig.axes[-1]
    assert curves.get_ylabel() == "q (rad)" and summary.get_ylabel().endswith("at t_c (rad)")
    assert bar.get_ylabel() == "interpolation parameter"
