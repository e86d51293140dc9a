"""A vectorized env that steps blocks of envs in worker processes, one block per core.

SB3's ``SubprocVecEnv`` runs one env per process and pays a pipe round trip per env and step;
with a sub-millisecond catching env that costs more than it saves on two cores. Here each worker
process holds a :class:`~stable_baselines3.common.vec_env.DummyVecEnv` over a contiguous block of
the envs, so one round trip carries a whole block, and the blocks step at the same time on
different cores. The first block may instead be stepped by the calling process itself
(``local_envs``), while the workers step theirs: the trainer's own process then works during the
vec step instead of waiting, and waits less between vec steps, when the policy and PPO run and
the workers have nothing to do. Every env sees exactly what it would see in one ``DummyVecEnv``
over all of them (same seeds, same auto-reset, same ``terminal_observation`` and
``TimeLimit.truncated`` infos), so training is the same whichever of them runs it.
"""

from __future__ import annotations

import multiprocessing as mp
from collections.abc import Callable, Sequence
from typing import Any

import gymnasium as gym
import numpy as np
from stable_baselines3.common.vec_env import DummyVecEnv, VecEnv
from stable_baselines3.common.vec_env.base_vec_env import CloudpickleWrapper, VecEnvIndices

from kinocatch.runtime.fanout import single_threaded


def _worker(remote, parent_remote, fns_wrapper: CloudpickleWrapper) -> None:
    """Serve one block of envs (a DummyVecEnv) over ``remote`` until ``close``."""
    parent_remote.close()
    with single_threaded():  # one BLAS and one torch thread: the blocks share the cores
        _serve(remote, DummyVecEnv(fns_wrapper.var))


def _handle(venv: DummyVecEnv, cmd: str, data) -> Any:
    """Carry out one command on a block's ``DummyVecEnv``; its answer's payload."""
    if cmd == "step":
        venv.step_async(data)
        return (*venv.step_wait(), venv.reset_infos)
    if cmd == "reset":
        venv._seeds, venv._options = list(data[0]), list(data[1])
        obs = venv.reset()
        return obs, venv.reset_infos
    if cmd == "spaces":
        return venv.observation_space, venv.action_space
    if cmd == "get_attr":
        return venv.get_attr(data[0], data[1])
    if cmd == "set_attr":
        return venv.set_attr(data[0], data[1], data[2])
    if cmd == "env_method":
        name, idx, args, kwargs = data
        return venv.env_method(name, *args, indices=idx, **kwargs)
    if cmd == "is_wrapped":
        return venv.env_is_wrapped(data[0], data[1])
    if cmd == "render":
        return venv.get_images()
    if cmd == "close":
        return venv.close()
    raise NotImplementedError(f"unknown command '{cmd}'")


def _answer(venv: DummyVecEnv, cmd: str, data) -> tuple[str, Any]:
    """``("ok", payload)``, or ``("error", message)`` that the parent re-raises."""
    try:
        return "ok", _handle(venv, cmd, data)
    except Exception as e:  # noqa: BLE001  (the parent re-raises it with the env's message)
        import traceback  # noqa: PLC0415

        return "error", f"{type(e).__name__}: {e}\n{traceback.format_exc()}"


def _serve(remote, venv: DummyVecEnv) -> None:
    while True:
        try:
            cmd, data = remote.recv()
        except (EOFError, KeyboardInterrupt):
            break
        remote.send(_answer(venv, cmd, data))
        if cmd == "close":
            remote.close()
            break


class _LocalBlock:
    """A block stepped by the calling process, behind a worker's pipe protocol.

    ``send`` only keeps the command; ``recv`` carries it out. The vec env sends to every block
    before it reads any answer, so this block steps while the workers step theirs.
    """

    def __init__(self, env_fns: Sequence[Callable[[], gym.Env]]):
        self.venv = DummyVecEnv(list(env_fns))
        self._pending: tuple[str, Any] | None = None

    def send(self, message: tuple[str, Any]) -> None:
        self._pending = message

    def recv(self) -> tuple[str, Any]:
        if self._pending is None:
            raise RuntimeError("the local block was read before it was sent a command")
        (cmd, data), self._pending = self._pending, None
        return _answer(self.venv, cmd, data)


def blocks(n_envs: int, n_workers: int) -> list[range]:
    """Contiguous, near-even blocks of env indices (at most ``n_envs`` blocks)."""
    if n_envs < 1 or n_workers < 1:
        raise ValueError(f"need n_envs >= 1 and n_workers >= 1, got {n_envs} and {n_workers}")
    k = min(n_workers, n_envs)
    edges = np.linspace(0, n_envs, k + 1).round().astype(int)
    return [range(int(a), int(b)) for a, b in zip(edges[:-1], edges[1:], strict=True)]


class BlockVecEnv(VecEnv):
    """``n_workers`` processes, each stepping a contiguous block of the envs in a DummyVecEnv.

    With ``local_envs`` > 0 the first ``local_envs`` envs form one more block, stepped by this
    process while the workers step the rest (split evenly among them).
    """

    def __init__(
        self,
        env_fns: Sequence[Callable[[], gym.Env]],
        n_workers: int,
        start_method: str = "fork",
        local_envs: int = 0,
    ):
        n = len(env_fns)
        if not 0 <= local_envs < n:
            raise ValueError(f"local_envs must be in [0, {n - 1}] for {n} envs, got {local_envs}")
        rest = [
            range(b.start + local_envs, b.stop + local_envs)
            for b in blocks(n - local_envs, n_workers)
        ]
        self.blocks = ([range(0, local_envs)] if local_envs else []) + rest
        ctx = mp.get_context(start_method)
        self.remotes = [_LocalBlock(env_fns[:local_envs])] if local_envs else []
        self.processes = []
        for blk in rest:
            remote, work_remote = ctx.Pipe()
            fns = CloudpickleWrapper([env_fns[i] for i in blk])
            proc = ctx.Process(target=_worker, args=(work_remote, remote, fns), daemon=True)
            proc.start()
            work_remote.close()
            self.remotes.append(remote)
            self.processes.append(proc)
        self.closed = False
        self.waiting = False
        obs_space, act_space = self._call(0, "spaces", None)
        super().__init__(len(env_fns), obs_space, act_space)

    # ---- plumbing ------------------------------------------------------------------------
    def _gather(self, workers) -> list:
        """Every worker's answer (all are read, so none is left in a pipe), then any error."""
        answers = [(w, *self.remotes[w].recv()) for w in workers]
        for w, status, payload in answers:
            if status == "error":
                where = "local block" if self._is_local(w) else f"env worker {w}"
                raise RuntimeError(f"{where} (envs {list(self.blocks[w])}) failed: {payload}")
        return [payload for _, _, payload in answers]

    def _is_local(self, w: int) -> bool:
        return isinstance(self.remotes[w], _LocalBlock)

    def _call(self, w: int, cmd: str, data):
        self.remotes[w].send((cmd, data))
        return self._gather([w])[0]

    def _by_worker(self, indices: VecEnvIndices) -> dict[int, list[int]]:
        """Local indices per worker for the global ``indices``."""
        out: dict[int, list[int]] = {}
        for i in self._get_indices(indices):
            for w, blk in enumerate(self.blocks):
                if i in blk:
                    out.setdefault(w, []).append(i - blk.start)
        return out

    # ---- VecEnv API ------------------------------------------------------------------------
    def step_async(self, actions: np.ndarray) -> None:
        for w, blk in enumerate(self.blocks):
            self.remotes[w].send(("step", actions[blk.start : blk.stop]))
        self.waiting = True

    def step_wait(self):
        self.waiting = False
        results = self._gather(range(len(self.blocks)))
        obs = np.concatenate([r[0] for r in results])
        rews = np.concatenate([r[1] for r in results])
        dones = np.concatenate([r[2] for r in results])
        infos = [info for r in results for info in r[3]]
        self.reset_infos = [info for r in results for info in r[4]]
        return obs, rews, dones, infos

    def reset(self):
        for w, blk in enumerate(self.blocks):
            seeds = [self._seeds[i] for i in blk]
            options = [self._options[i] for i in blk]
            self.remotes[w].send(("reset", (seeds, options)))
        results = self._gather(range(len(self.blocks)))
        self.reset_infos = [info for r in results for info in r[1]]
        self._reset_seeds()
        self._reset_options()
        return np.concatenate([r[0] for r in results])

    def close(self) -> None:
        if self.closed:
            return
        if self.waiting:
            for w in range(len(self.blocks)):
                self.remotes[w].recv()
        for w in range(len(self.blocks)):
            try:
                self._call(w, "close", None)
            except (EOFError, BrokenPipeError, RuntimeError):
                pass
        for p in self.processes:
            p.join(timeout=10)
        self.closed = True

    def get_images(self) -> Sequence[np.ndarray | None]:
        return [img for w in range(len(self.blocks)) for img in self._call(w, "render", None)]

    def get_attr(self, attr_name: str, indices: VecEnvIndices = None) -> list[Any]:
        return [
            v
            for w, idx in self._by_worker(indices).items()
            for v in self._call(w, "get_attr", (attr_name, idx))
        ]

    def set_attr(self, attr_name: str, value: Any, indices: VecEnvIndices = None) -> None:
        for w, idx in self._by_worker(indices).items():
            self._call(w, "set_attr", (attr_name, value, idx))

    def env_method(
        self, method_name: str, *method_args, indices: VecEnvIndices = None, **method_kwargs
    ) -> list[Any]:
        return [
            v
            for w, idx in self._by_worker(indices).items()
            for v in self._call(w, "env_method", (method_name, idx, method_args, method_kwargs))
        ]

    def env_is_wrapped(self, wrapper_class, indices: VecEnvIndices = None) -> list[bool]:
        return [
            v
            for w, idx in self._by_worker(indices).items()
            for v in self._call(w, "is_wrapped", (wrapper_class, idx))
        ]
