import json
import tempfile

import gymnasium as gym
import numpy as np
import pandas as pd
import pytest
import torch
from stable_baselines3 import PPO
from stable_baselines3.common.logger import Logger

from kinocatch.learn import training
from kinocatch.methods.policy import PolicyMethod
from kinocatch.methods.scripted import ScriptedMethod
from kinocatch.params import load_params
from kinocatch.runtime.episodes import episode_seeds, run_episodes


@pytest.fixture(scope="module")
def tiny():
    return load_params(
        profile="ci",
        overrides={"train.total_timesteps": 1024, "train.checkpoint_every": 512},
    )


class _Interrupt(Exception):
    pass


def test_training_leaves_no_log_folder_behind(tiny, tmp_path, monkeypatch):
    # SB3's default logger makes a /tmp/SB3-<time> folder per learn(); the history is ours
    scratch = tmp_path / "tmp"
    scratch.mkdir()
    monkeypatch.setattr(tempfile, "tempdir", str(scratch))
    monkeypatch.delenv("SB3_LOGDIR", raising=False)
    training.train(
        tiny,
        tmp_path / "ckpt",
        tmp_path / "policy",
        total_timesteps=512,
        progress=False,
        verbose=0,
        policy_method=PolicyMethod,
    )
    assert not list(scratch.glob("SB3-*"))


def test_resume_after_interruption_continues_from_checkpoint(tiny, tmp_path, monkeypatch):
    ckpt, out = tmp_path / "ckpt", tmp_path / "policy"
    orig = training.save_checkpoint

    def save_then_die(model, *a, **k):
        path = orig(model, *a, **k)
        raise _Interrupt(path)

    monkeypatch.setattr(training, "save_checkpoint", save_then_die)
    with pytest.raises(_Interrupt):
        training.train(tiny, ckpt, out, progress=False, verbose=0, policy_method=PolicyMethod)
    monkeypatch.setattr(training, "save_checkpoint", orig)
    saved = training.latest_checkpoint(ckpt, training.train_config_hash(tiny) + "-1024")
    assert saved is not None and saved.name == "step_000000512"
    saved_params = training.PPO.load(saved / training.POLICY_FILE).policy.state_dict()

    # the resumed run starts from exactly the saved policy and step counter ...
    loaded = []
    orig_load = training.PPO.load

    def spy_load(*a, **k):
        m = orig_load(*a, **k)
        loaded.append((m.num_timesteps, {n: t.clone() for n, t in m.policy.state_dict().items()}))
        return m

    monkeypatch.setattr(training.PPO, "load", spy_load)
    hist, summary = training.train(
        tiny, ckpt, out, progress=False, verbose=0, policy_method=PolicyMethod
    )
    assert loaded[0][0] == 512
    for name, t in saved_params.items():
        torch.testing.assert_close(loaded[0][1][name], t)
    # ... and ends where an uninterrupted run ends, with one continuous learning curve
    assert summary["total_timesteps"] == 1024
    steps = [r["step"] for r in hist.train]
    assert steps == sorted(set(steps)) and steps[-1] == 1024
    assert (out / training.POLICY_FILE).is_file() and (out / training.VECNORM_FILE).is_file()
    saved_cfg = json.loads((out / training.CONFIG_FILE).read_text())
    assert saved_cfg["action_mode"] == tiny.train.action_mode


def test_checkpoint_of_a_differently_behaving_env_is_not_resumed(tiny, tmp_path, monkeypatch):
    ckpt, out = tmp_path / "ckpt", tmp_path / "policy"
    training.train(tiny, ckpt, out, progress=False, verbose=0, policy_method=PolicyMethod)
    final = training.latest_checkpoint(ckpt, training.train_config_hash(tiny) + "-1024")
    cfg = json.loads((final / training.CONFIG_FILE).read_text())
    assert cfg["behaviour_fingerprint"] == training.behaviour_fingerprint(tiny)  # deterministic
    loads = []
    orig_load = training.PPO.load

    def counting_load(path, *a, **k):  # resumes load a checkpoint; validation loads candidates
        if "step_" in str(path):
            loads.append(1)
        return orig_load(path, *a, **k)

    monkeypatch.setattr(training.PPO, "load", counting_load)
    training.train(
        tiny, ckpt, out, progress=False, verbose=0, policy_method=PolicyMethod
    )  # same behaviour: resumes
    assert loads == [1]
    # the env now behaves differently (another fingerprint): trained anew, not resumed
    monkeypatch.setattr(training, "behaviour_fingerprint", lambda params: "changed")
    _, summary = training.train(
        tiny, ckpt, out, progress=False, verbose=0, policy_method=PolicyMethod
    )
    assert loads == [1] and summary["total_timesteps"] == 1024
    cfg = json.loads((final / training.CONFIG_FILE).read_text())
    assert cfg["behaviour_fingerprint"] == "changed"


def test_stale_checkpoint_of_other_config_is_not_resumed(tiny, tmp_path):
    ckpt = tmp_path / "ckpt"
    (ckpt / "step_000000512").mkdir(parents=True)
    (ckpt / "step_000000512" / training.CONFIG_FILE).write_text('{"config_hash": "other"}')
    assert training.latest_checkpoint(ckpt, training.train_config_hash(tiny)) is None


def test_policy_evaluation_is_deterministic_and_loads(tiny, tmp_path):
    training.train(
        tiny,
        tmp_path / "ckpt",
        tmp_path / "policy",
        progress=False,
        verbose=0,
        policy_method=PolicyMethod,
    )
    method = PolicyMethod.load(tmp_path / "policy", tiny)
    seeds = episode_seeds(3, 99)
    a = run_episodes(tiny, method, seeds, progress=False)
    b = run_episodes(tiny, PolicyMethod.load(tmp_path / "policy", tiny), seeds, progress=False)
    pd.testing.assert_frame_equal(
        a.drop(columns="plan_latency_ms"), b.drop(columns="plan_latency_ms")
    )
    assert set(a["seed"]) == set(int(s) for s in seeds)


def test_policy_load_errors(tiny, tmp_path):
    with pytest.raises(FileNotFoundError, match="train_rl"):
        PolicyMethod.load(tmp_path, tiny)
    training.train(
        tiny,
        tmp_path / "ckpt",
        tmp_path / "p",
        progress=False,
        verbose=0,
        policy_method=PolicyMethod,
    )
    (tmp_path / "p" / training.POLICY_FILE).write_bytes(b"truncated")
    with pytest.raises(ValueError, match="cannot load"):
        PolicyMethod.load(tmp_path / "p", tiny)


def test_run_episodes_given_states_and_variants(params):
    seeds = episode_seeds(2, 5)
    x0s = np.array([[2.5, 0.0, 1.1, -3.5, 0.0, 1.8], [2.2, 0.2, 1.0, -3.0, -0.3, 2.0]])
    df, trajs = run_episodes(
        params,
        ScriptedMethod(params),
        seeds,
        x0s=x0s,
        variants=["sphere_larger", "box_smaller"],
        record=True,
        progress=False,
    )
    assert df["variant"].tolist() == ["sphere_larger", "box_smaller"]
    np.testing.assert_allclose(df[[f"x0_{i}" for i in range(6)]].to_numpy(), x0s)
    assert trajs[0]["q"].shape[1] == 7 and trajs[0]["t"][0] == 0.0
    with pytest.raises(ValueError, match="x0s"):
        run_episodes(params, ScriptedMethod(params), seeds, x0s=x0s[:1], progress=False)


def test_run_episodes_calls_on_step_after_reset_and_every_step(params):
    calls = []
    df, trajs = run_episodes(
        params,
        ScriptedMethod(params),
        episode_seeds(2, 8),
        record=True,
        progress=False,
        on_step=lambda k, env: calls.append((k, env.unwrapped.steps)),
    )
    for k in range(2):
        steps = [s for kk, s in calls if kk == k]
        assert steps == list(range(len(steps))) and len(steps) == len(trajs[k]["t"])


def test_action_modes_step(params):
    from kinocatch.learn.actions import wrap_action_mode
    from kinocatch.world.env import CatchEnv

    no_give = params.train.model_copy(update={"residual_give_m_s": 0.0})
    no_joint = params.train.model_copy(update={"residual_scale_rad": 0.0})
    no_joint_no_give = no_give.model_copy(update={"residual_scale_rad": 0.0})
    for mode, dim, cfg in (
        ("joint", 8, params.train),
        ("cartesian", 7, params.train),
        ("residual", 9, params.train),  # with the give action
        ("residual", 8, no_give),
        ("residual", 2, no_joint),  # grasp and give only
        ("residual", 1, no_joint_no_give),
    ):
        env = wrap_action_mode(CatchEnv(params, variants=["sphere_larger"]), mode, cfg)
        obs, _ = env.reset(seed=1)
        assert env.action_space.shape == (dim,)
        obs, r, *_ = env.step(np.zeros(dim, dtype=np.float32))
        assert np.all(np.isfinite(obs)) and np.isfinite(r)
        if mode == "residual":
            assert env.layout.size == dim
        for bad in (np.inf, np.nan):  # clipping must not turn a bad action into a real one
            a = np.zeros(dim, dtype=np.float32)
            a[0] = bad
            with pytest.raises(ValueError, match="NaN/inf"):
                env.step(a)
        with pytest.raises(ValueError, match="shape"):
            env.step(np.zeros(dim + 1, dtype=np.float32))


def test_residual_without_joint_corrections_is_the_base_with_its_grasp_and_give(params):
    """With residual_scale_rad 0 the action is [synergy, give]; it steers the same episode as
    the 9-D action with the same synergy and give and zero joint corrections."""
    from kinocatch.learn.actions import wrap_action_mode
    from kinocatch.world.env import CatchEnv

    no_joint = params.train.model_copy(update={"residual_scale_rad": 0.0})
    rng = np.random.default_rng(0)
    acts = rng.uniform(-1, 1, (15, 2)).astype(np.float32)
    seqs = []
    for cfg, widen in ((no_joint, lambda a: a), (params.train, lambda a: np.r_[np.zeros(7), a])):
        env = wrap_action_mode(CatchEnv(params, variants=["sphere_larger"]), "residual", cfg)
        obs, _ = env.reset(seed=5)
        seq = [obs]
        for a in acts:
            obs, *_ = env.step(widen(a).astype(np.float32))
            seq.append(obs)
        seqs.append(np.array(seq))
    assert np.array_equal(seqs[0], seqs[1])


def test_fit_features_extend_the_observation_and_leave_the_catch_alone(params):
    """The fit features are appended; the episode (the base's plan and the readings) is the same."""
    from kinocatch.learn.actions import N_FIT_FEATURES, wrap_action_mode
    from kinocatch.world.env import CatchEnv
    from kinocatch.world.throws import ballistic_state, fit_launch_state

    runs = {}
    for fit_obs in (False, True):
        cfg = params.train.model_copy(update={"residual_fit_obs": fit_obs})
        env = wrap_action_mode(CatchEnv(params, variants=["sphere_larger"]), "residual", cfg)
        obs, _ = env.reset(seed=3)
        seq, times = [obs], [0.0]
        for _ in range(12):
            obs, *_ = env.step(np.zeros(env.action_space.shape, dtype=np.float32))
            seq.append(obs)
            times.append(env.unwrapped.data.time)
        runs[fit_obs] = (env, np.array(seq))
    plain, (fit_env, fit) = runs[False][1], runs[True]
    n = plain.shape[1]
    assert fit_env.observation_space.shape == (n + N_FIT_FEATURES,)
    assert fit_env.observation_space.contains(fit[-1])
    assert np.array_equal(fit[:, :n], plain)
    # the appended state is the fit of every reading so far, carried to now, minus the reading
    base = fit_env.unwrapped
    x0 = fit_launch_state(np.array(times), fit[:, :6].astype(float), base.g)
    now = ballistic_state(x0, base.data.time, base.g)
    assert np.allclose(fit[-1, n : n + 6], now - fit[-1, :6], atol=1e-5)
    assert fit[-1, -1] > 0  # time to go before the closest approach


def test_give_action_sets_the_base_palm_speed(params):
    from kinocatch.learn.actions import wrap_action_mode
    from kinocatch.world.env import CatchEnv

    env = wrap_action_mode(CatchEnv(params, variants=["sphere_larger"]), "residual", params.train)
    env.reset(seed=1)
    default, scale = params.scripted.contact_palm_speed_m_s, params.train.residual_give_m_s
    a = np.zeros(9, dtype=np.float32)
    assert env.layout.give == 8
    a[8] = -0.5
    env.step(a)
    assert env.catcher.speed == pytest.approx(default - 0.5 * scale)
    a[8] = -1.0
    env.step(a)
    assert env.catcher.speed == pytest.approx(max(0.0, default - scale))
    assert np.allclose(env.catcher.give_velocity(), env.catcher.plan["qd_unit"] * env.catcher.speed)
    with pytest.raises(ValueError, match="unknown action mode"):
        wrap_action_mode(CatchEnv(params, variants=["sphere_larger"]), "torque", params.train)


def test_checkpoint_selection_by_success_breaks_ties_by_score():
    # success first: more catches win even when they are harder (lower score)
    assert training.improves("success", 0.90, 0.60, 0.88, 0.70)
    assert not training.improves("success", 0.88, 0.80, 0.90, 0.60)
    # equal success: the higher score wins; a full tie keeps the earlier checkpoint
    assert training.improves("success", 0.90, 0.71, 0.90, 0.70)
    assert not training.improves("success", 0.90, 0.70, 0.90, 0.70)
    # by score, success does not enter
    assert not training.improves("score", 0.95, 0.60, 0.80, 0.70)
    assert training.improves("score", 0.80, 0.71, 0.95, 0.70)
    with pytest.raises(ValueError, match="select_by"):
        training.improves("force", 0.9, 0.7, 0.8, 0.6)


def test_residual_base_says_when_it_replanned(params):
    from kinocatch.learn.actions import wrap_action_mode
    from kinocatch.world.env import CatchEnv

    env = wrap_action_mode(CatchEnv(params, variants=["sphere_larger"]), "residual", params.train)
    env.reset(seed=3)
    assert env.replanned is False
    steps = []
    for k in range(1, max(params.train.replan_steps) + 3):
        env.step(np.zeros(env.action_space.shape, dtype=np.float32))
        assert env.unwrapped.rec.first_contact_t is None  # contact comes later in the throw
        if env.replanned:
            steps.append(k)
    assert steps == list(params.train.replan_steps)


def test_validation_leaves_the_training_random_streams_alone(tiny, tmp_path):
    """Validation runs between rollouts; drawing from torch's or numpy's global generator there
    (e.g. by building a PPO model to load the candidate) would change the training itself."""
    from kinocatch.learn.envs import make_vec_env

    dummy = tiny.model_copy(update={"train": tiny.train.model_copy(update={"vec_env": "dummy"})})
    venv = training.normalized(dummy, make_vec_env(dummy, seed=1))
    model = training.build_model(tiny, venv, seed=1)
    cb = training.TrainingCallback(
        tiny, tmp_path / "ckpt", training.History(), "hash", policy_method=PolicyMethod
    )
    cb.init_callback(model)
    cb.verbose = 0
    # as after some training: away from the state right after the model was built (loading a
    # PPO model re-seeds torch with the stored seed and draws initial weights, which from
    # there would give the same state again)
    torch.rand(3), np.random.rand(3)
    torch_state, np_state = torch.get_rng_state(), np.random.get_state()
    cb._validate()
    assert torch.equal(torch.get_rng_state(), torch_state)
    assert all(np.array_equal(a, b) for a, b in zip(np.random.get_state(), np_state, strict=True))
    assert (tmp_path / "ckpt" / "best" / training.POLICY_FILE).is_file()  # the first is kept
    assert not list((tmp_path / "ckpt").glob("val_*"))  # candidates do not pile up
    venv.close()


def test_direct_modes_see_the_launch_fit_only_when_asked(params):
    from kinocatch.learn.actions import N_FIT_FEATURES, fit_features, wrap_action_mode
    from kinocatch.world.env import CatchEnv
    from kinocatch.world.throws import fit_launch_state

    for fit in (False, True):
        cfg = params.train.model_copy(update={"fit_obs": fit})
        for mode in ("joint", "cartesian"):
            env = wrap_action_mode(CatchEnv(params, variants=["sphere_larger"]), mode, cfg)
            obs, _ = env.reset(seed=2)
            assert obs.shape == (50 + N_FIT_FEATURES * fit,) == env.observation_space.shape
    env = wrap_action_mode(CatchEnv(params, variants=["sphere_larger"]), "joint", cfg)
    obs, _ = env.reset(seed=2)
    t, readings = [0.0], [obs[:6].astype(float)]
    for _ in range(3):
        obs, *_ = env.step(np.zeros(8, dtype=np.float32))
        t.append(env.unwrapped.data.time)
        readings.append(obs[:6].astype(float))
    base = env.unwrapped
    x0 = fit_launch_state(np.asarray(t), np.asarray(readings), base.g)
    np.testing.assert_allclose(obs[50:], fit_features(base, x0, readings[-1]), rtol=1e-6)


def test_progress_bar_leaves_training_alone():
    def weights(with_bar: bool) -> list[np.ndarray]:
        env = gym.make("CartPole-v1")
        model = PPO("MlpPolicy", env, n_steps=64, batch_size=32, n_epochs=2, seed=3, device="cpu")
        model.set_logger(Logger(folder=None, output_formats=[]))  # no /tmp/SB3-* folder
        bar = training.ProgressCallback(mininterval_s=0.0)
        model.learn(total_timesteps=128, callback=[bar] if with_bar else None)
        if with_bar:
            assert bar.bar.n == 128
        return [v.detach().numpy().copy() for v in model.policy.state_dict().values()]

    for a, b in zip(weights(True), weights(False), strict=True):
        np.testing.assert_array_equal(a, b)
