"""The block vec env: the same training data as one DummyVecEnv, errors that name the env."""

import numpy as np
import pytest
from stable_baselines3.common.vec_env import DummyVecEnv

from kinocatch.learn.envs import make_vec_env
from kinocatch.learn.vec import BlockVecEnv, blocks


def _run(venv, n_steps: int, seed: int = 0):
    rng = np.random.default_rng(seed)
    out = [venv.reset()]
    ends = []
    for k in range(n_steps):
        a = rng.uniform(-1, 1, (venv.num_envs, *venv.action_space.shape)).astype(np.float32)
        obs, rew, done, infos = venv.step(a)
        out += [obs, rew, done]
        for i in np.flatnonzero(done):
            info = infos[i]
            ends.append(
                (k, int(i), info["is_success"], info["TimeLimit.truncated"], info["episode"]["r"])
            )
            out.append(info["terminal_observation"])
    return out, ends


def test_blocks_split_evenly():
    assert blocks(8, 2) == [range(0, 4), range(4, 8)]
    for n, w in ((5, 2), (7, 3), (16, 6)):
        bl = blocks(n, w)
        assert [i for b in bl for i in b] == list(range(n))  # contiguous, in order, all envs
        assert len(bl) == w and max(map(len, bl)) - min(map(len, bl)) <= 1
    assert blocks(2, 8) == [range(0, 1), range(1, 2)]
    with pytest.raises(ValueError, match="n_workers"):
        blocks(4, 0)


@pytest.mark.parametrize("local_envs", [0, 1])
def test_block_vec_env_equals_dummy_vec_env(params, local_envs):
    cfg = params.train.model_copy(update={"n_envs": 3})
    p_dummy = params.model_copy(update={"train": cfg.model_copy(update={"vec_env": "dummy"})})
    dummy = make_vec_env(p_dummy, seed=11)
    from kinocatch.learn.envs import _env_factory  # noqa: PLC0415

    fns = [_env_factory(params, i) for i in range(3)]
    block = BlockVecEnv(fns, n_workers=2 - (local_envs > 0), local_envs=local_envs)
    assert [len(b) for b in block.blocks] == ([1, 2] if local_envs else [2, 1])
    block.seed(11)
    assert isinstance(dummy, DummyVecEnv)
    try:
        a, ends_a = _run(dummy, 120)
        b, ends_b = _run(block, 120)
    finally:
        dummy.close()
        block.close()
    assert ends_a, "no episode ended: the test would not check auto-reset"
    assert ends_a == ends_b
    assert len(a) == len(b) and all(np.array_equal(x, y) for x, y in zip(a, b, strict=True))


@pytest.mark.parametrize("local_envs", [0, 1])
def test_block_vec_env_attrs_and_env_errors(params, local_envs):
    from kinocatch.learn.envs import _env_factory  # noqa: PLC0415

    fns = [_env_factory(params, i) for i in range(3)]
    block = BlockVecEnv(fns, n_workers=2 - (local_envs > 0), local_envs=local_envs)
    try:
        assert block.get_attr("max_steps") == [80, 80, 80]
        assert block.get_attr("max_steps", indices=[2]) == [80]
        assert block.env_is_wrapped(DummyVecEnv) == [False] * 3
        block.seed(0)
        block.reset()
        bad = np.zeros((3, *block.action_space.shape), dtype=np.float32)
        bad[2, 0] = np.nan
        with pytest.raises(RuntimeError, match=r"envs \[(1, )?2\]\).*NaN"):
            block.step(bad)
        bad = np.zeros((3, *block.action_space.shape), dtype=np.float32)
        bad[0, 0] = np.inf  # the first block: stepped here when local_envs > 0
        where = "local block" if local_envs else "env worker 0"
        with pytest.raises(RuntimeError, match=rf"{where} \(envs \[0.*NaN/inf"):
            block.step(bad)
        assert block.get_attr("max_steps", indices=[0, 2]) == [80, 80]  # no answer left behind
    finally:
        block.close()


def test_block_vec_env_rejects_a_local_block_of_every_env(params):
    from kinocatch.learn.envs import _env_factory  # noqa: PLC0415

    with pytest.raises(ValueError, match="local_envs must be in"):
        BlockVecEnv([_env_factory(params, i) for i in range(2)], n_workers=1, local_envs=2)
