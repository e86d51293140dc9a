"""The teacher frontier's pieces: the give term, snapshot picking, the keep rule, pooling,
compact storage, the paired row, the params and the foreach expansion."""

import math

import numpy as np
import pandas as pd
import pytest
import torch

from kinocatch.evaluation.frontier import teacher_only_row, teacher_row
from kinocatch.learn.give import give_reward, time_to_palm
from kinocatch.learn.snapshots import pick_best, pick_nearest
from kinocatch.manifold import teacher_data as td
from kinocatch.manifold.impact_filter import LAUNCH_COLUMNS
from kinocatch.methods.teachers import load_teacher, teacher_policy
from kinocatch.notebook import expand_stages
from kinocatch.params import ParamsError, TeacherGiveParams, load_params

GIVE = TeacherGiveParams(weight=3.0, window_s=0.15, speed_m_s=1.0, max_ratio=0.8, val_every=1)
Z = np.zeros(3)


def test_time_to_palm_is_distance_over_closing_speed():
    assert time_to_palm(np.array([1.0, 0, 0]), np.array([-5.0, 0, 0])) == pytest.approx(0.2)
    assert math.isinf(time_to_palm(np.array([1.0, 0, 0]), np.array([5.0, 0, 0])))
    assert time_to_palm(np.array([0.6, 0.8, 0]), np.array([-3.0, -4.0, 0])) == pytest.approx(0.2)


def test_give_term_pays_palm_speed_along_the_flight_in_the_window_only():
    obj_v = np.array([-5.0, 0, 0])
    near = np.array([0.3, 0, 0])  # 0.06-0.1 s from the palm at these closing speeds
    along = np.array([-0.5, 0, 0])  # the palm moving with the object at 0.5 m/s
    assert give_reward(Z, along, near, obj_v, False, GIVE) == pytest.approx(1.5)
    assert give_reward(Z, 4 * along, near, obj_v, False, GIVE) == pytest.approx(3.0)  # capped
    assert give_reward(Z, -along, near, obj_v, False, GIVE) == 0.0  # towards the object
    assert give_reward(Z, along, near, obj_v, True, GIVE) == 0.0  # after contact
    far = np.array([2.0, 0, 0])  # 0.36 s away at the closing speed
    assert give_reward(Z, along, far, obj_v, False, GIVE) == 0.0
    assert give_reward(Z, along, near, Z, False, GIVE) == 0.0  # object at rest


def _rows(succ):
    return [
        {"step": 10 * i, "val_success_rate": s, "val_rel_contact_ratio": r}
        for i, (s, r) in enumerate(succ)
    ]


def test_pick_nearest_takes_the_earlier_snapshot_on_a_tie():
    rows = _rows([(0.30, 1.0), (0.40, 1.0), (0.60, 1.0), (0.50, 1.0)])
    assert pick_nearest(rows, 0.35)["step"] == 0  # 0.30 and 0.40 tie: the earlier
    assert pick_nearest(rows, 0.55)["step"] == 20  # 0.60 and 0.50 tie: the earlier
    assert pick_nearest(rows, 0.9)["step"] == 20
    with pytest.raises(ValueError):
        pick_nearest([], 0.5)


def test_pick_best_prefers_giving_snapshots_and_falls_back_to_all():
    rows = _rows([(0.9, 0.95), (0.8, 0.78), (0.85, 0.79), (0.85, 0.7)])
    assert pick_best(rows, 0.8)["step"] == 20  # most successful giving one, earlier on a tie
    assert pick_best(rows, 0.5)["step"] == 0  # nobody gives that much: the best of all
    assert pick_best(rows)["step"] == 0


def _episodes(n=40, seed=0):
    rng = np.random.default_rng(seed)
    df = pd.DataFrame(rng.normal(size=(n, 6)), columns=LAUNCH_COLUMNS)
    df["success"] = rng.random(n) < 0.6
    df["incoming_speed_m_s"] = 5.0
    df["rel_contact_speed_m_s"] = rng.uniform(3.0, 5.5, n)
    df["peak_contact_force_n"] = rng.uniform(20, 60, n)
    return df


@pytest.mark.parametrize("by", ["contact_ratio", "peak_force"])
def test_keep_gentlest_keeps_n_successes_gentlest_for_their_throw(by):
    df = _episodes()
    keep = td.keep_gentlest(df, 10, by, neighbours=5)
    assert keep.sum() == 10 and df["success"][keep].all()
    allk = td.keep_gentlest(df, 1000, by, neighbours=5)
    assert (allk == df["success"].to_numpy()).all()  # fewer successes than asked: all of them
    # with every throw alike, local = global: the kept ones are the gentlest successes
    same = df.copy()
    same[LAUNCH_COLUMNS] = 0.0
    k = td.keep_gentlest(same, 5, by, neighbours=1000)
    col = "rel_contact_speed_m_s" if by == "contact_ratio" else "peak_contact_force_n"
    succ = same[same["success"]]
    assert set(same.index[k]) == set(succ[col].nsmallest(5).index)
    with pytest.raises(ValueError, match="unknown keep measure"):
        td.keep_gentlest(df, 5, "nope", 5)


def test_keep_gentlest_without_successes_keeps_nothing():
    df = _episodes()
    df["success"] = False
    assert not td.keep_gentlest(df, 5, "contact_ratio", 5).any()


def test_union_pools_trajectories_and_refuses_other_grids():
    from test_manifold import synthetic_dataset

    a, b = synthetic_dataset(10, 0), synthetic_dataset(7, 1)
    u = td.union([a, b])
    assert len(u) == 17 and np.array_equal(u.xi[10:], b.xi) and u.source is None
    c = synthetic_dataset(5, 2)
    c.variants = ["other"]
    with pytest.raises(ValueError, match="cannot be pooled"):
        td.union([a, c])
    with pytest.raises(ValueError):
        td.union([])


def test_save_compact_stores_float32_and_loads_the_evaluated_model(tmp_path):
    from test_manifold import LIM, synthetic_dataset

    from kinocatch.manifold.fit import fit, split_indices
    from kinocatch.manifold.model import WEIGHTS_FILE, ManifoldModel

    cfg = load_params(profile="ci", overrides={"manifold.epochs": 2, "manifold.w_palm": 0.0})
    ds = synthetic_dataset(40)
    tr, va, _ = split_indices(len(ds), 0.15, 0.15, 0)
    model, _ = fit(ds, cfg.manifold, LIM, tr, va, use_geo=True, seed=0, progress=False)
    td.save_compact(model, tmp_path / "m")
    stored = torch.load(tmp_path / "m" / WEIGHTS_FILE, weights_only=True)
    assert all(v.dtype == torch.float32 for v in stored.values())
    back = ManifoldModel.load(tmp_path / "m")
    xa, ta = model.generate(ds.cond[:5])
    xb, tb = back.generate(ds.cond[:5])
    assert np.array_equal(xa, xb) and np.array_equal(ta, tb)


def _paired(succ_t, succ_o, f_t, f_o):
    n = len(succ_t)
    rows = []
    for m, s, f in (("T", succ_t, f_t), ("ours", succ_o, f_o)):
        rows.append(
            pd.DataFrame(
                {
                    "method": m,
                    "seed": np.arange(n),
                    "success": s,
                    "peak_contact_force_n": f,
                    "first_contact_time_s": 0.5,
                    "rel_contact_speed_m_s": 4.0,
                    "incoming_speed_m_s": 5.0,
                }
            )
        )
    return pd.concat(rows, ignore_index=True)


def test_teacher_row_is_the_paired_gain_and_force_ratio():
    rng = np.random.default_rng(0)
    st, so = rng.random(200) < 0.5, rng.random(200) < 0.8
    ft = rng.uniform(40, 60, 200)
    row = teacher_row(_paired(st, so, ft, 0.5 * ft), "T", "ours", 200, 0)
    assert row["success_gain_pts"] == pytest.approx(100 * (so.mean() - st.mean()))
    assert row["force_ratio"] == pytest.approx(0.5)
    assert row["success_gain_ci95"][0] < row["success_gain_pts"] < row["success_gain_ci95"][1]
    assert row["teacher_rel_contact_ratio"] == pytest.approx(0.8)
    only = teacher_only_row(_paired(st, so, ft, ft), "T", 50, 0)
    assert math.isnan(only["ours_success"]) and only["teacher_success"] == pytest.approx(st.mean())


def test_teachers_params_name_what_is_wrong():
    with pytest.raises(ParamsError, match="teachers.names"):
        load_params(overrides={"teachers.names": ["direct_final", "nope"]})
    with pytest.raises(ParamsError, match="twice"):
        load_params(overrides={"teachers.names": ["residual", "residual"]})
    with pytest.raises(ParamsError, match="teachers.checkpoints"):
        load_params(overrides={"teachers.checkpoints": {"residual": 0.5}})
    with pytest.raises(ParamsError, match="teachers.checkpoints"):
        load_params(overrides={"teachers.checkpoints": {"direct_55": 1.5}})


def test_a_missing_teacher_policy_names_the_teacher_and_its_stage(params, tmp_path):
    with pytest.raises(FileNotFoundError, match="direct_55.*teacher_policies"):
        load_teacher(params, tmp_path, "direct_55")
    with pytest.raises(FileNotFoundError, match="residual.*train_residual"):
        load_teacher(params, tmp_path, "residual")
    with pytest.raises(ValueError, match="no policy"):
        teacher_policy(params, tmp_path, "union")
    with pytest.raises(ValueError, match="unknown teacher"):
        teacher_policy(params, tmp_path, "nope")


def test_foreach_stages_expand_as_dvc_does(tmp_path):
    (tmp_path / "params.yaml").write_text("t:\n  names: [a, b]\n")
    stages = {
        "plain": {"cmd": "x"},
        "each": {"foreach": "${t.names}", "do": {"cmd": "run -p n ${item}", "outs": ["o/${item}"]}},
        "lit": {"foreach": [1], "do": {"cmd": "c ${item}"}},
    }
    out = expand_stages(stages, tmp_path)
    assert list(out) == ["plain", "each@a", "each@b", "lit@1"]
    assert out["each@b"] == {"cmd": "run -p n b", "outs": ["o/b"]}
