import numpy as np
import pandas as pd
import pytest

from kinocatch.manifold import dataset as kd
from kinocatch.manifold import impact_filter as kf
from kinocatch.params import DatasetFilterParams, DatasetParams

CFG = DatasetParams(
    n_throws=10,
    seed=0,
    horizon_pre=35,
    horizon_post=15,
    post_window_s=0.3,
    filter=DatasetFilterParams(
        max_rel_contact_ratio=1.0, max_peak_force_n=100.0, min_trajectories=0
    ),
)


def _synthetic(t_c=0.62, dt=0.02, T=1.6, seed=0):
    """Smooth joint trajectory on the 50 Hz grid (analytic q and qdot)."""
    rng = np.random.default_rng(seed)
    a, w, ph = rng.uniform(0.2, 0.6, 7), rng.uniform(1.0, 4.0, 7), rng.uniform(0, 6, 7)
    t = np.arange(0.0, T + 1e-9, dt)
    q = a * np.sin(w * t[:, None] + ph)
    qd = a * w * np.cos(w * t[:, None] + ph)
    return t, q, qd, (a, w, ph)


def test_time_grid_aligned_at_tc():
    g = kd.time_grid(0.62, CFG)
    assert g.size == 50 and g[0] == 0.0
    assert g[CFG.horizon_pre - 1] == pytest.approx(0.62)  # t_c is sample H_pre
    assert g[-1] == pytest.approx(0.92) and np.all(np.diff(g) > 0)


def test_resample_hits_known_values_at_tc():
    t, q, qd, (a, w, ph) = _synthetic(t_c=0.617)
    q_h, qd_h = kd.resample(t, q, qd, 0.617, CFG)
    exact = a * np.sin(w * 0.617 + ph)
    np.testing.assert_allclose(q_h[CFG.horizon_pre - 1], exact, atol=2e-4)
    np.testing.assert_allclose(qd_h[0], qd[0], atol=1e-12)


def test_retime_round_trip_within_tolerance():
    for seed, t_c in [(0, 0.55), (1, 0.71), (2, 0.84)]:
        t, q, qd, _ = _synthetic(t_c=t_c, seed=seed)
        q_h, qd_h = kd.resample(t, q, qd, t_c, CFG)
        sel = t <= t_c + CFG.post_window_s
        q_back, qd_back = kd.retime(q_h, qd_h, t_c, CFG, t[sel])
        assert np.abs(q_back - q[sel]).max() < 1e-3


def test_resample_rejects_short_record():
    t, q, qd, _ = _synthetic(T=0.8)
    with pytest.raises(ValueError, match="spans"):
        kd.resample(t, q, qd, 0.7, CFG)


def test_pack_unpack_round_trip():
    rng = np.random.default_rng(0)
    q, qd = rng.normal(size=(50, 7)), rng.normal(size=(50, 7))
    q2, qd2 = kd.unpack(kd.pack(q, qd), 50)
    np.testing.assert_array_equal(q, q2)
    np.testing.assert_array_equal(qd, qd2)
    with pytest.raises(ValueError, match="14\\*H"):
        kd.unpack(np.zeros(10), 50)


def _episodes(n=6):
    rows, trajs = [], []
    for k in range(n):
        t, q, qd, _ = _synthetic(seed=k)
        rows.append(
            {
                "success": k % 2 == 0,
                "first_contact_time_s": 0.6 + 0.01 * k,
                "variant": ["sphere_larger", "box_smaller"][k % 2],
                "mass_kg": 0.05,
                "seed": 100 + k,
                **{f"x0_{i}": float(k + i) for i in range(6)},
            }
        )
        trajs.append({"t": t, "q": q, "qd": qd})
    return pd.DataFrame(rows), trajs


def test_build_keeps_exactly_the_successes_and_round_trips(tmp_path):
    df, trajs = _episodes()
    ds = kd.build(df, trajs, CFG, ["sphere_larger", "box_smaller"])
    assert len(ds) == int(df["success"].sum())
    assert ds.seed.tolist() == df.loc[df["success"], "seed"].tolist()
    np.testing.assert_allclose(ds.t_c, df.loc[df["success"], "first_contact_time_s"])
    path = kd.save(ds, tmp_path / "d.npz")
    ds2 = kd.load(path)
    assert ds2.content_hash() == ds.content_hash() and ds2.variants == ds.variants
    assert ds2.xi.shape == (3, 700) and np.all(np.isfinite(ds2.xi))


def test_load_rejects_nan_truncated_and_missing(tmp_path):
    df, trajs = _episodes()
    ds = kd.build(df, trajs, CFG, ["sphere_larger", "box_smaller"])
    ds.xi[0, 3] = np.nan
    kd.save(ds, tmp_path / "nan.npz")
    with pytest.raises(ValueError, match="NaN"):
        kd.load(tmp_path / "nan.npz")
    ds.xi[0, 3] = 0.0
    p = kd.save(ds, tmp_path / "ok.npz")
    (tmp_path / "trunc.npz").write_bytes(p.read_bytes()[: p.stat().st_size // 2])
    with pytest.raises(ValueError, match="cannot read"):
        kd.load(tmp_path / "trunc.npz")
    with pytest.raises(FileNotFoundError, match="build_dataset"):
        kd.load(tmp_path / "missing.npz")


def test_validate_checks_limits():
    df, trajs = _episodes()
    ds = kd.build(df, trajs, CFG, ["sphere_larger", "box_smaller"])
    rng = np.tile([[-0.1, 0.1]], (7, 1))
    with pytest.raises(ValueError, match="joint range"):
        kd.validate(ds, q_range=rng)
    with pytest.raises(ValueError, match="joint speed"):
        kd.validate(ds, qd_limit=0.01)
    kd.validate(ds, q_range=np.tile([[-3.0, 3.0]], (7, 1)), qd_limit=10.0)


def test_linear_resampling_keeps_velocity_and_acceleration_bounds():
    """A reference that obeys |qd| <= 3.14 and |dqd| <= 0.4 per 20 ms step stays inside."""
    cfg = CFG.model_copy(update={"interpolation": "linear"})
    rng = np.random.default_rng(4)
    dt = 0.02
    t = np.arange(0, 1.6 + 1e-9, dt)
    qd = np.zeros((t.size, 7))
    for k in range(1, t.size):
        qd[k] = np.clip(qd[k - 1] + rng.uniform(-0.4, 0.4, 7), -3.14, 3.14)
    q = np.cumsum(qd * dt, axis=0)
    q_h, qd_h = kd.resample(t, q, qd, 0.66, cfg)
    g = kd.time_grid(0.66, cfg)
    assert np.abs(qd_h).max() <= 3.14 + 1e-9
    assert np.abs(np.diff(qd_h, axis=0) / np.diff(g)[:, None]).max() <= 20.0 + 1e-6
    q_back, _ = kd.retime(q_h, qd_h, 0.66, cfg, t[t <= 0.96])
    assert np.abs(q_back - q[t <= 0.96]).max() < 0.01


def test_contact_time_is_mapped_onto_the_control_clock():
    """With physics step times recorded, t_c is converted to the control clock of ``t``."""
    df, trajs = _episodes()
    shifted = []
    for tr in trajs:
        tr = dict(tr)
        tr["t_phys"] = np.asarray(tr["t"]) * 1.05  # physics ran 5 % slower than the clock
        shifted.append(tr)
    ds = kd.build(df, shifted, CFG, ["sphere_larger", "box_smaller"])
    np.testing.assert_allclose(ds.t_c, df.loc[df["success"], "first_contact_time_s"] / 1.05)


def test_dataset_grid_keeps_the_interpolation_it_was_built_with():
    df, trajs = _episodes()
    for method in ("linear", "hermite"):
        cfg = CFG.model_copy(update={"interpolation": method})
        ds = kd.build(df, trajs, cfg, ["sphere_larger", "box_smaller"])
        assert ds.grid.interpolation == method
        # resampling a record with ds.grid gives what the build stored
        k = int(np.flatnonzero(df["success"])[0])
        q_h, qd_h = kd.resample(trajs[k]["t"], trajs[k]["q"], trajs[k]["qd"], ds.t_c[0], ds.grid)
        np.testing.assert_allclose(kd.pack(q_h, qd_h), ds.xi[0], atol=1e-6)


def _impact_rows():
    return pd.DataFrame(
        {
            "success": [True, True, True, False, True],
            "rel_contact_speed_m_s": [3.0, 4.5, 3.0, 2.0, np.nan],
            "incoming_speed_m_s": [5.0, 5.0, 5.0, 5.0, np.nan],
            "peak_contact_force_n": [30.0, 44.0, 60.0, 20.0, 0.0],
        }
    )


def test_impact_filter_counts_each_criterion():
    cfg = DatasetFilterParams(max_rel_contact_ratio=0.7, max_peak_force_n=50.0, min_trajectories=1)
    r = kf.impact_filter(_impact_rows(), cfg)
    # row 0 passes; row 1 too fast (0.9); row 2 too hard; row 3 failed; row 4 no contact (NaN)
    assert r.keep.tolist() == [True, False, False, False, False]
    assert r.n_success == 4 and r.n_kept == 1 and r.n_removed == 3
    assert r.removed == {"rel_contact_ratio": 2, "peak_force": 1}
    kf.check_enough(r, cfg)
    with pytest.raises(ValueError, match="min_trajectories = 2"):
        kf.check_enough(r, cfg.model_copy(update={"min_trajectories": 2}))
    with pytest.raises(KeyError, match="rel_contact_speed_m_s"):
        kf.impact_filter(_impact_rows().drop(columns="rel_contact_speed_m_s"), cfg)


def test_local_rank_counts_smaller_neighbours():
    # two clusters far apart: each point is ranked only against its own cluster
    pts = np.array([[0.0, 0.0], [0.1, 0.0], [0.0, 0.1], [10.0, 10.0], [10.1, 10.0], [10.0, 10.1]])
    vals = np.array([1.0, 2.0, 3.0, 30.0, 20.0, 10.0])
    r = kf.local_rank(pts, vals, k=2)
    assert r.tolist() == [0.0, 0.5, 1.0, 1.0, 0.5, 0.0]
    assert kf.local_rank(pts, vals, k=50).tolist() == [0.0, 0.2, 0.4, 1.0, 0.8, 0.6]  # all others
    assert kf.local_rank(pts, np.full(6, 2.0), k=3).tolist() == [0.0] * 6  # ties are not smaller
    assert kf.local_rank(pts[:1], vals[:1], k=3).tolist() == [0.0]
    with pytest.raises(ValueError, match="values"):
        kf.local_rank(pts, vals[:3], k=2)


def test_local_criterion_keeps_the_gentler_catches_of_every_kind_of_throw():
    """One global ratio threshold keeps only the easy throws; the local rule keeps some of each."""
    rng = np.random.default_rng(0)
    n = 400
    vz = rng.uniform(1.0, 4.0, n)
    # flat throws (small v_z) give less: their ratios sit higher
    ratio = 0.9 - 0.06 * vz + rng.normal(0, 0.02, n)
    rows = pd.DataFrame(
        {
            "success": True,
            "rel_contact_speed_m_s": 5.0 * ratio,
            "incoming_speed_m_s": 5.0,
            "peak_contact_force_n": 30.0,
            **{f"x0_{i}": 0.0 for i in range(5)},
            "x0_5": vz,
        }
    )
    flat = vz < 1.6
    off = {"max_rel_contact_ratio": None, "max_peak_force_n": None, "min_trajectories": 0}
    glob = kf.impact_filter(rows, DatasetFilterParams(**{**off, "max_rel_contact_ratio": 0.7}))
    local = kf.impact_filter(
        rows, DatasetFilterParams(**off, local_ratio_quantile=0.5, local_neighbours=20)
    )
    assert glob.keep[flat].mean() < 0.05 < 0.3 < local.keep[flat].mean() < 0.7
    assert 0.4 < local.keep.mean() < 0.6
    assert local.removed == {"local_rel_contact_ratio": n - local.n_kept}
    # among similar throws the kept ones are the gentler ones
    assert ratio[flat & local.keep].mean() < ratio[flat & ~local.keep].mean()
    none = kf.impact_filter(rows, DatasetFilterParams(**off))
    assert none.n_kept == n and none.removed == {}
    with pytest.raises(KeyError, match="x0_3"):
        kf.impact_filter(
            rows.drop(columns="x0_3"),
            DatasetFilterParams(**off, local_ratio_quantile=0.5),
        )


def test_local_force_filter_keeps_the_gentler_catches_of_similar_throws():
    """The force judged among neighbours: steep throws hit harder, and a global bound would
    drop them wholesale; the local one keeps the gentler half of both kinds of throw."""
    rng = np.random.default_rng(1)
    n = 400
    vz = rng.uniform(1.0, 4.0, n)
    force = 20.0 + 8.0 * vz + rng.normal(0.0, 3.0, n)
    rows = pd.DataFrame(
        {
            "success": True,
            "rel_contact_speed_m_s": 4.8,
            "incoming_speed_m_s": 5.0,
            "peak_contact_force_n": force,
            **{f"x0_{i}": 0.0 for i in range(5)},
            "x0_5": vz,
        }
    )
    steep = vz > 3.0
    off = {"max_rel_contact_ratio": None, "max_peak_force_n": None, "min_trajectories": 0}
    glob = kf.impact_filter(rows, DatasetFilterParams(**{**off, "max_peak_force_n": 40.0}))
    local = kf.impact_filter(
        rows, DatasetFilterParams(**off, local_force_quantile=0.5, local_neighbours=20)
    )
    assert glob.keep[steep].mean() < 0.05 < 0.3 < local.keep[steep].mean() < 0.7
    assert local.removed == {"local_peak_force": n - local.n_kept}
    assert force[steep & local.keep].mean() < force[steep & ~local.keep].mean()
    both = kf.impact_filter(
        rows,
        DatasetFilterParams(**off, local_ratio_quantile=1.0, local_force_quantile=0.5),
    )
    assert set(both.removed) == {"local_rel_contact_ratio", "local_peak_force"}
    assert both.removed["local_rel_contact_ratio"] == 0


def test_kept_by_quantile_bin_counts_each_bin():
    rows = pd.DataFrame({"success": [True] * 8 + [False], "x0_5": [1, 2, 3, 4, 5, 6, 7, 8, 9.0]})
    keep = np.array([True, False, False, False, True, True, True, True, False])
    res = kf.FilterResult(keep=keep, n_success=8, removed={}, n_removed=3)
    bins = kf.kept_by_quantile_bin(rows, res, "x0_5", n_bins=2)
    assert [(b["n_success"], b["n_kept"]) for b in bins] == [(4, 1), (4, 4)]
    assert bins[0]["lo"] == 1.0 and bins[-1]["hi"] == 8.0  # the successes' range
    with pytest.raises(ValueError, match="n_bins"):
        kf.kept_by_quantile_bin(rows, res, "x0_5", n_bins=0)


def test_build_keeps_only_the_filtered_successes():
    df, trajs = _episodes()
    keep = df["success"].to_numpy().copy()
    keep[0] = False
    ds = kd.build(df, trajs, CFG, ["sphere_larger", "box_smaller"], keep=keep)
    assert ds.seed.tolist() == df.loc[keep, "seed"].tolist()
    with pytest.raises(ValueError, match="not successes"):
        kd.build(df, trajs, CFG, ["sphere_larger", "box_smaller"], keep=np.ones(len(df), bool))


def test_filter_thresholds_are_the_ones_chosen_on_validation_throws():
    """params.yaml's dataset.filter: the global thresholds are studies/dataset_filter.py's
    choice, the local criteria studies/force_filter.py's."""
    import json

    from kinocatch.params import REPO_ROOT, load_params

    res = REPO_ROOT / "studies" / "results"
    chosen = json.loads((res / "dataset_filter.json").read_text())["chosen"]
    f = load_params(profile="paper").dataset.filter
    assert f.max_rel_contact_ratio == chosen["max_rel_contact_ratio"]
    assert f.max_peak_force_n == chosen["max_peak_force_n"]
    local = json.loads((res / "force_filter.json").read_text())["chose"]
    assert local, "studies/force_filter.py chose nothing"
    for key, value in local.items():
        assert getattr(f, key.removeprefix("dataset.filter.")) == value, key


def test_force_filter_choice_follows_its_rule():
    """studies/force_filter.py's best setting is, on its own rows, the lowest `ours` force
    among the settings that keep enough and catch within its slack of the params' setting."""
    import json

    from kinocatch.params import REPO_ROOT, load_params

    res = json.loads((REPO_ROOT / "studies/results/force_filter.json").read_text())
    rows = res["settings"]
    need = load_params(profile="paper").dataset.filter.min_trajectories
    floor = rows[0]["ours"]["success_rate"] - res["success_slack"]
    ok = [
        r
        for r in rows
        if "ours" in r and r["n_trajectories"] >= need and r["ours"]["success_rate"] >= floor
    ]
    best = min(ok, key=lambda r: r["ours"]["peak_contact_force_n"])
    assert best["setting"] == res["best"]
    assert all(r["n_trajectories"] < need for r in rows if "ours" not in r)


def test_filter_quantiles_are_the_ones_the_filter_sweep_chose():
    """studies/dataset_filter.py used the quantiles studies/filter_sweep.py chose, and the
    sweep's choice is its best allowed setting on the stage's rollout count."""
    import json

    from kinocatch.params import REPO_ROOT, load_params

    res = REPO_ROOT / "studies" / "results"
    used = json.loads((res / "dataset_filter.json").read_text())
    sweep = json.loads((res / "filter_sweep.json").read_text())
    keys = ("ratio_quantile", "force_quantile", "local_quantile")
    assert {k: used.get(k) for k in keys} == sweep["best"]
    n_rollouts = load_params(profile="paper").dataset.n_throws
    rivals = [
        r
        for r in sweep["settings"]
        if r["n_rollouts"] == n_rollouts
        and r["n_val_throws"] == sweep["n_throws"]
        and r["enough"]
        and r["dataset_rel_over_incoming"] <= sweep["max_dataset_rel_over_incoming"]
    ]
    best = max(rivals, key=lambda r: r["success_rate"])
    assert {k: best[k] for k in keys} == sweep["best"]


def test_kept_speeds_are_the_medians_over_the_kept_episodes():
    df = pd.DataFrame(
        {
            "rel_contact_speed_m_s": [1.0, 2.0, 9.0, np.nan],
            "incoming_speed_m_s": [4.0, 6.0, 1.0, 5.0],
        }
    )
    keep = np.array([True, True, False, True])
    res = kf.FilterResult(keep=keep, n_success=4, removed={}, n_removed=1)
    assert kf.kept_speeds(df, res) == (1.5, 5.0)  # NaN ignored, the unkept row left out
    none = kf.FilterResult(keep=np.zeros(4, dtype=bool), n_success=0, removed={}, n_removed=0)
    assert kf.kept_speeds(df, none) is None
