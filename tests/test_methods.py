"""Every method through the common interface, on tiny artifacts built here (ci profile)."""

import json

import mujoco
import numpy as np
import pandas as pd
import pytest
from conftest import analytic_dataset

from kinocatch.evaluation.sensitivity import PerturbedPerception
from kinocatch.evaluation.statistics import (
    bootstrap_ci,
    check_same_throws,
    contact_forces,
    method_summary,
    paired_difference,
)
from kinocatch.learn import training
from kinocatch.manifold import dataset as kd
from kinocatch.manifold.fit import fit, split_indices
from kinocatch.manifold.fk_torch import ArmFK
from kinocatch.manifold.interception import interception_target, velocity_frame, velocity_frames
from kinocatch.manifold.limits import limit_violations
from kinocatch.manifold.model import Limits
from kinocatch.manifold.synthesis import Reference
from kinocatch.methods.policy import PolicyMethod
from kinocatch.methods.reference import ReferenceMethod
from kinocatch.methods.registry import build_methods
from kinocatch.params import METHODS, MethodSpec, ParamsError, load_params, policy_params
from kinocatch.report.tables import table1, to_latex, to_markdown
from kinocatch.runtime.episodes import episode_seeds, run_episodes
from kinocatch.world.env import CatchEnv
from kinocatch.world.throws import ballistic_state, ballistic_states

ALL = list(METHODS)


def _dataset(params, n=60, seed=0):
    rng = np.random.default_rng(seed)
    home = np.asarray(params.env.arm.home_q)
    D = params.dataset
    cond = np.column_stack(
        [
            rng.uniform(2, 3, n),
            rng.uniform(-0.5, 0.5, n),
            rng.uniform(0.8, 1.4, n),
            rng.uniform(-5, -3, n),
            rng.uniform(-0.5, 0.5, n),
            rng.uniform(1, 3, n),
        ]
    )

    def trajectory(c, t):
        a = 0.2 * (c[1] + 1)
        ones = np.ones(7)
        return home + a * np.sin(2 * t)[:, None] * ones, a * 2 * np.cos(2 * t)[:, None] * ones

    return analytic_dataset(cond, D, lambda c: 0.6 + 0.05 * (c[0] - 2.5), trajectory)


@pytest.fixture(scope="module")
def artifacts(tmp_path_factory):
    root = tmp_path_factory.mktemp("root")
    # the few episodes of these tests fan out over Ray too (the one- against two-worker tests)
    p = load_params(profile="ci", overrides={"compute.min_episodes": 2})
    training.train(
        p,
        root / "ckpt",
        root / "models" / "direct_policy",
        progress=False,
        verbose=0,
        policy_method=PolicyMethod,
    )
    res = policy_params(p, "residual")
    training.train(
        res,
        root / "ckpt_res",
        root / "models" / "residual_policy",
        progress=False,
        verbose=0,
        policy_method=PolicyMethod,
    )
    ds = _dataset(p)
    m = p.manifold
    tr, va, _ = split_indices(len(ds), m.val_fraction, m.test_fraction, m.split_seed)
    lim = Limits(np.full(7, -6.3), np.full(7, 6.3), 3.14, 40.0)
    ix = CatchEnv(p, variants=None).scene.ix
    fk = ArmFK.palm(ix)  # the palm term, as in the stage
    for name, geo in (("ours", True), ("no_geo", False)):
        model, _ = fit(ds, m, lim, tr, va, use_geo=geo, seed=0, progress=False, fk=fk)
        model.save(root / "models" / "manifold" / name)
    return p, root, ds


def test_every_method_runs_one_episode_with_valid_metrics(artifacts):
    p, root, ds = artifacts
    methods = build_methods(p, root, ds, ALL)
    assert list(methods) == ALL
    seeds = episode_seeds(1, 3)
    rows = []
    for name, meth in methods.items():
        df = run_episodes(p, meth, seeds, progress=False)
        assert df["method"].tolist() == [name]
        r = df.iloc[0]
        assert isinstance(bool(r["success"]), bool)
        assert r["peak_contact_force_n"] >= 0 and r["duration_s"] > 0
        assert not r["unstable"]
        # latency = the method's own planning query; the policy plans nothing
        if name in ("baseline", "residual_rl"):
            assert np.isnan(r["plan_latency_ms"])
        else:
            assert np.isfinite(r["plan_latency_ms"]) and r["plan_latency_ms"] > 0
        if name == "ours":
            assert r["plan_latency_ms"] == meth.plan_ms[-1]
        rows.append(df)
    assert len(methods["online_opt"].planner.solve_times_ms) == 1
    assert len(methods["ours"].plan_ms) == 1 and len(methods["ours_replan"].replan_ms) > 0
    with pytest.raises(ValueError, match="unknown method"):
        build_methods(p, root, ds, ["teleport"])


def test_interception_correction_puts_the_palm_on_the_target(artifacts):
    p, root, ds = artifacts
    meth = build_methods(p, root, ds, ["ours_corrected"])["ours_corrected"]
    corr = meth.planner.correction
    m, ix = corr.mj_model, corr.site
    H, k_c = ds.horizon, corr.k_c
    x0 = np.array([2.5, 0.1, 1.1, -4.0, -0.1, 2.0])
    t_c = 0.6
    times = kd.time_grid(t_c, ds.grid)
    home = np.asarray(p.env.arm.home_q)
    q = np.tile(home, (H, 1))
    ref = Reference(q[None], np.zeros((1, H, 7)), np.array([t_c]), times[None], np.zeros(1),
                    np.zeros(1, bool))  # fmt: skip
    data = mujoco.MjData(m)

    def palm(qa):
        data.qpos[corr.qpos_adr] = qa
        mujoco.mj_kinematics(m, data)
        return data.site_xpos[ix].copy()

    # a reachable target 2-3 cm from the catch pose: the palm of a nearby pose
    target = palm(home + np.array([0.05, -0.04, 0.03, 0.05, 0.0, 0.04, 0.0]))
    xs = ballistic_state(x0, t_c, corr.g)
    corr.offset = velocity_frame(xs[3:]).T @ (target - xs[:3])
    np.testing.assert_allclose(interception_target(x0, t_c, corr.g, corr.offset), target)
    assert np.linalg.norm(palm(home) - target) > 0.02
    out = corr(ref, x0)
    assert np.linalg.norm(palm(out.q[0, k_c]) - target) < 2e-3  # on target at t_c
    np.testing.assert_allclose(out.q[0, 0], home)  # unchanged at launch (blend weight 0)
    np.testing.assert_allclose(out.qd[0, 0], 0.0, atol=1e-12)
    np.testing.assert_allclose(out.q[0, k_c:], np.tile(out.q[0, k_c], (H - k_c, 1)))  # held
    dq = out.q[0, k_c] - home
    assert 0.01 < np.abs(dq).max() < 0.3
    # velocities are the blend's derivative: they integrate to the offset over [0, t_c]
    np.testing.assert_allclose(np.trapezoid(out.qd[0, : k_c + 1], times[: k_c + 1], axis=0), dq,
                               atol=0.1 * np.abs(dq).max())  # fmt: skip
    assert not limit_violations(out.q, out.qd, out.times, corr.lim)["any"].any()
    np.testing.assert_array_equal(ref.q[0], q)  # the input is left alone
    with pytest.raises(ValueError, match="initial states"):
        corr(ref, np.stack([x0, x0]))


def test_same_throws_and_draws_for_every_method(artifacts):
    p, root, ds = artifacts
    methods = build_methods(p, root, ds, ["ours", "nearest"])
    seeds = episode_seeds(2, 11)
    a = run_episodes(p, methods["ours"], seeds, progress=False)
    b = run_episodes(p, methods["nearest"], seeds, progress=False)
    cols = ["seed", "variant", "mass_kg"] + [f"x0_{i}" for i in range(6)]
    pd.testing.assert_frame_equal(a[cols], b[cols])


def test_perturbed_perception_shifts_the_estimate(artifacts):
    p, root, ds = artifacts
    meth = build_methods(p, root, ds, ["ours"])["ours"]
    env0 = meth.make_env(p)
    obs0, _ = env0.reset(seed=5)
    env = PerturbedPerception(meth.make_env(p), 1.0, 0.05, 0.3, salt=1)
    obs1, _ = env.reset(seed=5)
    np.testing.assert_allclose(obs1[:6] - obs0[:6], env.delta, atol=1e-5)  # t = 0
    assert np.all(np.abs(env.delta[:3]) <= 0.05) and np.all(np.abs(env.delta[3:]) <= 0.3)
    env.level = 0.0
    obs2, _ = env.reset(seed=5)
    np.testing.assert_allclose(obs2, obs0)


def test_transient_perturbation_lasts_for_the_estimation_window(artifacts):
    p, root, ds = artifacts
    meth = build_methods(p, root, ds, ["ours"])["ours"]
    env0 = meth.make_env(p)
    env = PerturbedPerception(meth.make_env(p), 1.0, 0.05, 0.3, salt=1, bias_steps=2)
    o0, _ = env0.reset(seed=5)
    o1, _ = env.reset(seed=5)
    gaps = [np.abs(o1[:6] - o0[:6]).max()]
    for _ in range(4):  # the same open-loop actions on the unwrapped envs, as methods step them
        o0, *_ = env0.unwrapped.step(np.zeros(8))
        o1, *_ = env.unwrapped.step(np.zeros(8))
        gaps.append(np.abs(o1[:6] - o0[:6]).max())
    assert min(gaps[:3]) > 1e-3 and max(gaps[3:]) < 1e-6  # reset obs + 2 steps, then none
    o1, _ = env.reset(seed=5)  # the next episode is biased again
    assert np.abs(o1[:6] - env0.reset(seed=5)[0][:6]).max() > 1e-3
    with pytest.raises(ValueError, match="bias_steps"):
        PerturbedPerception(meth.make_env(p), 1.0, 0.05, 0.3, salt=1, bias_steps=-1)


def test_bootstrap_interval_covers_the_true_mean_at_nominal_rate():
    rng = np.random.default_rng(0)
    hits = 0
    n_rep = 200
    for k in range(n_rep):
        x = rng.binomial(1, 0.6, size=120).astype(float)
        _, lo, hi = bootstrap_ci(x, 400, seed=k)
        hits += lo <= 0.6 <= hi
    assert 0.88 <= hits / n_rep <= 0.99


def test_paired_difference_is_narrower_than_unpaired_when_the_methods_share_throws():
    rng = np.random.default_rng(1)
    easy = rng.random(400) < 0.8  # a throw both methods catch or both miss, mostly
    a = (easy | (rng.random(400) < 0.3)).astype(float)  # the better method catches a few more
    b = easy.astype(float)
    d, lo, hi = paired_difference(a, b, 1000, seed=0)
    assert d == pytest.approx(a.mean() - b.mean()) and lo <= d <= hi
    _, lo_a, hi_a = bootstrap_ci(a, 1000, seed=0)
    _, lo_b, hi_b = bootstrap_ci(b, 1000, seed=0)
    assert (hi - lo) < 0.5 * ((hi_a - lo_a) + (hi_b - lo_b))  # pairing removes the shared noise
    assert lo > 0  # the better method is separated although the two intervals overlap
    f_a, f_b = np.array([30.0, np.nan, 36.0]), np.array([27.0, 30.0, 33.0])
    r, *_ = paired_difference(f_a, f_b, 200, seed=0, relative=True)
    assert r == pytest.approx(33.0 / 30.0 - 1.0)  # a NaN leaves only its own mean
    with pytest.raises(ValueError, match="paired rows"):
        paired_difference(np.ones(3), np.ones(4), 10, seed=0)


def test_contact_forces_and_same_throws():
    df = pd.DataFrame(
        {
            "seed": [1, 2, 3],
            "first_contact_time_s": [0.5, np.nan, 0.6],
            "peak_contact_force_n": [30.0, 0.0, 0.0],
        }
    )
    f = contact_forces(df)
    assert f[0] == 30.0 and np.isnan(f[1]) and f[2] == 0.0  # a touch without force still counts
    check_same_throws(df, df.copy())
    with pytest.raises(ValueError, match="same throws"):
        check_same_throws(df, df.iloc[::-1])
    with pytest.raises(ValueError, match="same throws"):
        check_same_throws(df, df.iloc[:2])


def test_tables_from_episode_frame():
    df = pd.DataFrame(
        {
            "method": ["ours"] * 4 + ["baseline"] * 4,
            "success": [1, 1, 0, 1, 0, 1, 0, 0],
            "peak_contact_force_n": [30.0, 31, 29, 32, 100, 120, 110, 0],
            "net_force_n": [4.0, 4, 5, 4, 9, 10, 9, np.nan],
            "peak_velocity_mm_s": [80.0, 90, 85, 70, 180, 200, 190, np.nan],
            "first_contact_time_s": [0.6, 0.6, 0.6, 0.6, 0.6, 0.6, 0.6, np.nan],
            "plan_latency_ms": [0.05] * 4 + [np.nan] * 4,
            "variant": ["a", "b"] * 4,
        }
    )
    s = method_summary(df, 100, 0)
    assert s["ours"]["success_rate"] == pytest.approx(0.75)
    assert s["baseline"]["peak_contact_force_n"] == pytest.approx(110.0)  # contact episodes only
    t = table1(s)
    assert "paper Succ. (%)" in t.columns and "85.1" in t.to_string()
    assert to_markdown(t).startswith("| method")
    assert "\\begin{tabular}" in to_latex(t, "x")
    json.dumps(s)


def test_plan_steps_per_method():
    p = load_params(
        profile="ci",
        overrides={
            "evaluate.plan_steps": [0, 3],
            "evaluate.plan_steps_per_method": {"promp": [8]},
        },
    )
    assert ReferenceMethod("promp", p, planner=None).plan_steps == [8]
    assert ReferenceMethod("ours", p, planner=None).plan_steps == [0, 3]
    assert ReferenceMethod("ours", p, planner=None, plan_steps=[2]).plan_steps == [2]
    with pytest.raises(ValueError, match="strictly increasing"):
        ReferenceMethod("ours", p, planner=None, plan_steps=[4, 2])


def test_reference_method_queries_at_its_plan_steps(params):
    """The planner is asked at each listed step, on the launch fit of every observation so far,
    the arm holds its start pose before the first, and nothing is asked after the last."""

    calls = []

    class Recording:
        def synthesize(self, x0):
            calls.append(meth.fit.n - 1)
            t = np.linspace(0.0, 1.0, 20)
            q = np.tile(env.unwrapped.home_q, (20, 1))
            z = np.zeros(1)
            return Reference(q[None], np.zeros_like(q)[None], z + 0.6, t[None], z, z.astype(bool))

    env = CatchEnv(params, variants=["sphere_smaller"])
    meth = ReferenceMethod("ours", params, Recording(), plan_steps=[2, 5, 9])
    obs, info = env.reset(seed=3)
    meth.reset(env, obs, info)
    q_start = env.data.qpos[env.scene.ix.arm_qpos].copy()
    for k in range(12):
        if k < 2:
            assert not meth.planned
        obs, *_ = meth.step(env, obs)
        if k == 1:
            np.testing.assert_allclose(env.q_target, q_start)  # held until the first query
    assert calls == [2, 5, 9] and len(meth.plan_ms) == 1 and len(meth.replan_ms) == 2
    env.close()


class _Stay:
    """A toy method: the arm holds its start pose and the hand stays open."""

    def make_env(self, params, randomize=True, render_mode=None):
        return CatchEnv(params, randomize=randomize, render_mode=render_mode)

    def reset(self, env, obs, info):
        self.q = env.unwrapped.q_target.copy()

    def step(self, env, obs):
        return env.unwrapped.step_command(self.q, 0.0, np.zeros(7))


def test_a_method_added_in_the_registry_alone_runs_from_the_params(artifacts, monkeypatch):
    """The README's recipe: one registry entry, then its name in the params."""
    p, root, ds = artifacts
    monkeypatch.setitem(METHODS, "stay", MethodSpec(lambda ctx, name: _Stay(), plans=False))
    q = load_params(profile="ci", overrides={"evaluate.methods": ["baseline", "ours", "stay"]})
    with pytest.raises(ParamsError, match="control.preshape_per_method.*planning method"):
        load_params(profile="ci", overrides={"control.preshape_per_method": {"stay": 1.0}})
    meth = build_methods(q, root, ds, ["stay"])["stay"]
    row = run_episodes(q, meth, [5], progress=False, workers=1).iloc[0]
    assert row["method"] == "stay" and not row["success"]


@pytest.mark.parametrize(
    "key,value,fragment",
    [
        ("evaluate.methods", ["baseline", "ours", "teleport"], "evaluate.methods: unknown method"),
        ("sensitivity.methods", ["teleport"], "sensitivity.methods: unknown method"),
        ("evaluate.plan_steps_per_method", {"baseline": [3]}, "unknown planning method"),
        ("control.preshape_per_method", {"baseline": 1.0}, "control.preshape_per_method"),
    ],
)
def test_method_names_in_the_params_are_checked_against_the_registry(key, value, fragment):
    with pytest.raises(ParamsError, match=fragment):
        load_params(profile="paper", overrides={key: value})


# --------------------------------------------------------------------------------------------
# episodes fanned out over Ray workers (runtime.fanout): the same rows for any worker count
# --------------------------------------------------------------------------------------------
def test_every_method_is_a_catch_method(artifacts):
    from kinocatch.methods.policy import ZeroActionMethod
    from kinocatch.methods.scripted import ScriptedMethod
    from kinocatch.runtime.method import CatchMethod

    p, root, ds = artifacts
    methods = [*build_methods(p, root, ds, ALL).values(), ScriptedMethod(p), ZeroActionMethod(p)]
    bad = [getattr(m, "name", m) for m in methods if not isinstance(m, CatchMethod)]
    assert not bad, f"not CatchMethods: {bad}"
    assert all(isinstance(m.log_attrs, tuple) for m in methods)


@pytest.fixture(scope="module")
def from_disk(artifacts):
    """The artifacts with the dataset read back from disk, so every method has a recipe."""
    p, root, ds = artifacts
    kd.save(ds, root / "data" / "dataset.npz")
    return p, root, kd.load(root / "data" / "dataset.npz")


def test_episode_rows_and_logs_are_the_same_for_one_and_two_workers(from_disk):
    p, root, ds = from_disk
    names = ["baseline", "ours_replan", "promp", "online_opt"]
    seeds = episode_seeds(4, 21)
    runs = {}
    for w in (1, 2):
        methods = build_methods(p, root, ds, names)
        assert all(m.recipe is not None for m in methods.values())
        runs[w] = {
            n: run_episodes(p, m, seeds, progress=False, workers=w) for n, m in methods.items()
        }
        runs[w]["logs"] = (
            len(methods["ours_replan"].replan_ms),
            methods["ours_replan"].ood_flags,
            len(methods["online_opt"].planner.solve_times_ms),
        )
    for n in names:
        pd.testing.assert_frame_equal(
            runs[1][n].drop(columns="plan_latency_ms"), runs[2][n].drop(columns="plan_latency_ms")
        )
        assert runs[2][n]["seed"].tolist() == [int(s) for s in seeds]
    assert runs[1]["logs"] == runs[2]["logs"]
    assert runs[2]["logs"][2] == len(seeds)  # one IPOPT solve per episode came back


def test_sensitivity_rows_are_the_same_for_one_and_two_workers(from_disk):
    from kinocatch.evaluation.sensitivity import run_sensitivity
    from kinocatch.params import ComputeParams

    p, root, ds = from_disk
    methods = build_methods(p, root, ds, ["ours"])
    out = [
        run_sensitivity(
            p.model_copy(update={"compute": ComputeParams(workers=w)}), methods, r, False
        )
        for w in (1, 2)
        for r in ("launch", "per_reading")
    ]
    pd.testing.assert_frame_equal(out[0], out[2])
    pd.testing.assert_frame_equal(out[1], out[3])


def test_recorded_commands_come_back_from_the_workers(params):
    from kinocatch.methods.scripted import ScriptedMethod

    seeds = episode_seeds(5, 8)
    recs = [kd.CommandRecorder(ScriptedMethod(params)) for _ in range(2)]
    dfs = [
        run_episodes(params, r, seeds, progress=False, workers=w)
        for r, w in zip(recs, (1, 2), strict=True)
    ]
    pd.testing.assert_frame_equal(
        dfs[0].drop(columns="plan_latency_ms"), dfs[1].drop(columns="plan_latency_ms")
    )
    a, b = recs[0].arrays(), recs[1].arrays()
    assert len(a) == len(b) == len(seeds)
    for x, y in zip(a, b, strict=True):
        for k in x:
            np.testing.assert_array_equal(x[k], y[k])


def test_a_failing_worker_stops_the_call_with_its_error(params):
    from kinocatch.methods.scripted import ScriptedMethod

    seeds = episode_seeds(4, 8)
    with pytest.raises(KeyError, match="unknown or unloaded object variant 'nope'"):
        run_episodes(params, ScriptedMethod(params), seeds, variants=["nope"] * 4, workers=2,
                     progress=False)  # fmt: skip


def test_an_in_memory_dataset_keeps_the_methods_in_process(artifacts):
    p, root, ds = artifacts  # built in memory: no file a worker could read
    assert build_methods(p, root, ds, ["ours"])["ours"].recipe is None


def test_a_method_with_its_own_preshape_gets_its_own_controller(artifacts):
    p, root, ds = artifacts
    own = p.model_copy(
        update={"control": p.control.model_copy(update={"preshape_per_method": {"promp": 0.7}})}
    )
    meths = build_methods(own, root, ds, ["promp", "ours"])
    assert meths["promp"].params.control.preshape_synergy == 0.7
    assert meths["promp"].ctrl.cfg.preshape_synergy == 0.7
    assert meths["ours"].params.control.preshape_synergy == p.control.preshape_synergy
    assert meths["ours"].ctrl.cfg.preshape_synergy == p.control.preshape_synergy


JOINT = "online_opt"  # its window and pre-shape come from studies/online_opt_joint.py


def test_preshapes_per_method_are_the_validation_choice():
    """params.yaml's control.preshape_per_method is studies/hand_per_method.py's choice (but for
    the method searched jointly), and each entry follows the study's rule on its rows (most
    catches, then the lower force)."""
    from kinocatch.params import REPO_ROOT

    res = json.loads((REPO_ROOT / "studies/results/hand_per_method.json").read_text())
    p = load_params(profile="paper")
    for name, m in res["methods"].items():
        best = min(m["settings"], key=lambda r: (-r["success_rate"], r["peak_contact_force_n"]))
        assert m["best"] == best["preshape_synergy"]
        if name != JOINT:
            assert p.control.preshape_per_method[name] == m["best"], name


def test_plan_schedules_are_the_validation_sweeps_choice():
    """params.yaml's query schedules equal studies/validation_sweep.py's best per method (but
    for the method searched jointly)."""
    from kinocatch.params import REPO_ROOT

    best = json.loads((REPO_ROOT / "studies/results/validation_sweep.json").read_text())
    p = load_params(profile="paper")
    for method, steps in best["best_plan_steps"].items():
        if method != JOINT:
            assert p.evaluate.plan_steps_of(method) == steps, method


def test_online_opt_window_and_preshape_are_the_joint_searchs_choice():
    """online_opt's window and pre-shape are studies/online_opt_joint.py's best pair by its
    rule (most catches, then the lower force, then the first listed)."""
    from kinocatch.params import REPO_ROOT

    res = json.loads((REPO_ROOT / "studies/results/online_opt_joint.json").read_text())
    rows = res["settings"]
    best = min(rows, key=lambda r: (-r["success_rate"], r["peak_contact_force_n"]))
    assert res["best"] == {k: best[k] for k in ("plan_steps", "preshape_synergy")}
    p = load_params(profile="paper")
    assert p.evaluate.plan_steps_of(JOINT) == best["plan_steps"]
    assert p.control.preshape_per_method[JOINT] == best["preshape_synergy"]


def test_batched_interception_geometry_gives_the_single_state_bits():
    """The latent search evaluates the ballistic states and velocity frames of a whole batch at
    once; row for row they are the bits of the single-state functions the other methods use."""
    rng = np.random.default_rng(3)
    g = np.array([0.0, 0.0, -9.81])
    x0 = rng.normal(0.0, 2.0, 6)
    t = rng.uniform(0.0, 1.0, 200)
    pos, vel = ballistic_states(x0, t, g)
    single = np.stack([ballistic_state(x0, float(tk), g) for tk in t])
    assert np.array_equal(pos, single[:, :3]) and np.array_equal(vel, single[:, 3:])
    v = rng.normal(0.0, 3.0, (200, 3))
    frames = velocity_frames(v)
    assert np.array_equal(frames, np.stack([velocity_frame(vk) for vk in v]))
    assert np.allclose(frames.transpose(0, 2, 1) @ frames, np.eye(3))  # orthonormal columns
    assert np.allclose(frames[:, :, 0] * np.linalg.norm(v, axis=1)[:, None], v)
    off = rng.normal(0.0, 0.05, 3)
    targets = pos + velocity_frames(vel) @ off
    for k in (0, 57, 199):
        assert np.array_equal(targets[k], interception_target(x0, float(t[k]), g, off))


def test_per_reading_noise_is_fresh_on_every_reading_and_bounded(artifacts):
    p, root, ds = artifacts
    meth = build_methods(p, root, ds, ["ours"])["ours"]
    env0 = meth.make_env(p)
    env = PerturbedPerception(meth.make_env(p), 1.0, 0.05, 0.3, salt=1, per_reading=True)
    o0, _ = env0.reset(seed=5)
    o1, _ = env.reset(seed=5)
    gaps = [o1[:6] - o0[:6]]
    for _ in range(5):
        o0, *_ = env0.unwrapped.step(np.zeros(8))
        o1, *_ = env.unwrapped.step(np.zeros(8))
        gaps.append(o1[:6] - o0[:6])
    gaps = np.asarray(gaps)
    bound = np.r_[[0.05] * 3, [0.3] * 3]
    assert np.all(np.abs(gaps) <= bound + 1e-6) and np.abs(gaps).max() > 1e-3
    assert np.abs(np.diff(gaps, axis=0)).min(axis=1).max() > 0  # a new draw each reading
    env_b = PerturbedPerception(meth.make_env(p), 1.0, 0.05, 0.3, salt=1, bias_steps=None)
    env_b.reset(seed=5)  # a bias reading after a noise reading: the noise is off again
    assert env_b.unwrapped.perception.noise_bound is None


def test_launch_fit_with_forgetting_follows_a_flight_and_sheds_a_wrong_start():
    """After ten readings off by a launch-state error, then clean ones: the fit converges to
    the analytic flight, and with forgetting 0.8 the error halves within 2 clean readings and
    is below 2 mm after 30, where the plain fit still carries 5 cm of it."""
    from kinocatch.world.throws import LaunchFit, ballistic_state

    g = np.array([0.0, 0.0, -9.81])
    x0 = np.array([2.5, 0.1, 1.1, -4.0, -0.2, 2.0])
    d = np.r_[[0.05] * 3, [0.3] * 3]
    errs = {}
    for lam in (1.0, 0.8):
        fit, e = LaunchFit(g, forgetting=lam), []
        for k in range(40):
            t = 0.02 * k
            off = np.r_[d[:3] + d[3:] * t, d[3:]] if k < 10 else 0.0
            fit.add(t, ballistic_state(x0, t, g) + off)
            e.append(np.abs(fit.estimate() - x0).max())
        errs[lam] = np.asarray(e)
    e = errs[0.8]
    assert e[9] == pytest.approx(0.3)  # the whole error, while every reading carries it
    assert e[11] <= 0.5 * e[9] and e[-1] < 2e-3
    assert errs[1.0][-1] > 0.04  # every reading alike: the wrong start stays in the fit
    clean = LaunchFit(g, forgetting=0.8)
    for k in range(5):
        clean.add(0.02 * k, ballistic_state(x0, 0.02 * k, g))
    np.testing.assert_allclose(clean.estimate(), x0, atol=1e-9)
    with pytest.raises(ValueError, match="forgetting"):
        LaunchFit(g, forgetting=0.0)


def test_readings_map_to_how_long_the_error_lasts(params):
    from kinocatch.params import ParamsError, load_params

    s = params.sensitivity
    assert s.bias_steps("launch") == 0 and s.bias_steps("window_24") == 24
    assert s.bias_steps("window_all") is None
    with pytest.raises(ValueError):
        s.bias_steps("per_reading")
    for bad in (["window_-1"], ["nope"], ["launch", "launch"]):
        with pytest.raises(ParamsError, match="sensitivity.readings"):
            load_params(overrides={"sensitivity.readings": bad})
    with pytest.raises(ParamsError, match="sensitivity.full_levels"):
        load_params(overrides={"sensitivity.full_levels": ["window_3"]})


def test_open_loop_bound_and_capture_tolerance():
    from kinocatch.evaluation.sensitivity import capture_tolerance, catch_point_error

    b = catch_point_error([0.0, 0.5, 1.0], [0.7], 0.05, 0.3, n=4000)
    assert b["catch_error_m"][0] == 0.0
    assert b["catch_error_m"][2] == pytest.approx(2 * b["catch_error_m"][1])  # linear in s
    assert 0.1 < b["catch_error_m"][2] < 0.25  # |dp + dv T| for 0.05 m, 0.3 m/s, 0.7 s
    tol = capture_tolerance([0.0, 0.5, 1.0], [0.9, 0.45, 0.1], b)
    assert tol == pytest.approx(b["catch_error_m"][1])
    assert capture_tolerance([0.0, 1.0], [0.9, 0.8], b) is None
