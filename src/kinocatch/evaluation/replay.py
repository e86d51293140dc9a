"""Replays of chosen test throws for the 3D replay page (:mod:`kinocatch.report.replay_page`).

A replay is one episode re-run in this process with the method's own env: after the reset and
after every control step it keeps every body's world pose (``data.xpos``, ``data.xquat``), the
control period's peak hand-object force and the time; once per episode it keeps the scene's
visible geoms (primitives as primitives: type, size, pose in their body, colour) and the phase
of each step (approach before first contact, contact during the env's contact buffer
``env.drag_buffer_s``, hold after it).  The throws are chosen from the evaluation's rows by
outcome, and a replay must end as its evaluation row did (same success, same peak force), or
:func:`record_replays` raises: the page shows the episodes Table I counted.
"""

from __future__ import annotations

import base64

import mujoco
import numpy as np
import pandas as pd

from kinocatch.params import Params
from kinocatch.runtime.episodes import run_episodes

GEOM_TYPES = {
    mujoco.mjtGeom.mjGEOM_PLANE: "plane",
    mujoco.mjtGeom.mjGEOM_SPHERE: "sphere",
    mujoco.mjtGeom.mjGEOM_CAPSULE: "capsule",
    mujoco.mjtGeom.mjGEOM_ELLIPSOID: "ellipsoid",
    mujoco.mjtGeom.mjGEOM_CYLINDER: "cylinder",
    mujoco.mjtGeom.mjGEOM_BOX: "box",
}
VISIBLE_GROUPS = (0, 1, 2)  # the groups MuJoCo's own viewer shows by default
PHASES = ("approach", "contact", "hold")


def outcome_names(first: str, second: str) -> tuple[str, str, str, str]:
    """The four outcomes of a throw for two methods, in the page's order."""
    return ("both catch", f"only {first} catches", f"only {second} catches", "neither catches")


def choose_throws(
    episodes: pd.DataFrame, first: str, second: str, per_outcome: int
) -> list[tuple[int, str]]:
    """``(seed, outcome)`` of the first ``per_outcome`` test throws of each outcome of
    ``first`` and ``second`` (rows of :func:`~kinocatch.runtime.episodes.run_episodes`, in
    test order); an outcome no throw has is left out."""
    for m in (first, second):
        if m not in set(episodes["method"]):
            raise ValueError(f"choose_throws: no evaluation rows of method {m!r}")
    a = episodes[episodes["method"] == first].set_index("seed")["success"].astype(bool)
    b = episodes[episodes["method"] == second].set_index("seed")["success"].astype(bool)
    seeds = [s for s in a.index if s in b.index]
    names = outcome_names(first, second)
    kinds = {
        names[0]: [s for s in seeds if a[s] and b[s]],
        names[1]: [s for s in seeds if a[s] and not b[s]],
        names[2]: [s for s in seeds if b[s] and not a[s]],
        names[3]: [s for s in seeds if not a[s] and not b[s]],
    }
    return [(int(s), name) for name in names for s in kinds[name][:per_outcome]]


def _f32(a: np.ndarray) -> str:
    """A float array as base64 of its little-endian float32 bytes (what the page decodes)."""
    return base64.b64encode(np.ascontiguousarray(a, dtype="<f4").tobytes()).decode("ascii")


def scene_geoms(model: mujoco.MjModel, bodies: list[int]) -> list[dict]:
    """The visible geoms: type, size, pose in their body, colour, and the index of their body
    in ``bodies`` (-1: the world)."""
    index = {b: i for i, b in enumerate(bodies)}
    out = []
    for g in range(model.ngeom):
        kind = GEOM_TYPES.get(mujoco.mjtGeom(model.geom_type[g]))
        if kind is None or model.geom_group[g] not in VISIBLE_GROUPS:
            continue
        mat = model.geom_matid[g]
        rgba = model.mat_rgba[mat] if mat >= 0 else model.geom_rgba[g]
        if rgba[3] <= 0:
            continue
        body = int(model.geom_bodyid[g])
        out.append(
            {
                "name": mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, g) or f"geom{g}",
                "type": kind,
                "body": index.get(body, -1),
                "size": [round(float(v), 5) for v in model.geom_size[g]],
                "pos": [round(float(v), 5) for v in model.geom_pos[g]],
                "quat": [round(float(v), 6) for v in model.geom_quat[g]],
                "rgba": [round(float(v), 3) for v in rgba],
            }
        )
    return out


def record_replay(method, env, seed: int) -> dict:
    """Run ``method`` on throw ``seed`` in ``env`` (left open) and keep what the page draws."""
    base = env.unwrapped
    m = base.model
    bodies = list(range(1, m.nbody))  # every body but the world
    ts, pos, quat, force = [], [], [], []

    def keep(_k, e) -> None:
        d = e.unwrapped.data
        ts.append(d.time)
        pos.append(d.xpos[bodies].copy())
        quat.append(d.xquat[bodies].copy())
        force.append(float(e.unwrapped.prev_force))

    row = run_episodes(base.params, method, [seed], env=env, progress=False, on_step=keep)
    row = row.iloc[0].to_dict()
    t = np.asarray(ts)
    t_c = base.rec.first_contact_t
    phase = np.zeros(t.size, dtype=int)
    if t_c is not None:
        phase[t >= t_c] = 1
        phase[t > t_c + base.params.env.drag_buffer_s] = 2
    peak = float(row["peak_contact_force_n"])
    return {
        "success": bool(row["success"]),
        "peak_force_n": None if np.isnan(peak) else peak,  # None: no contact
        "variant": str(row["variant"]),
        "first_contact_s": None if t_c is None else float(t_c),
        "bodies": [mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_BODY, b) for b in bodies],
        "geoms": scene_geoms(m, bodies),
        "steps": int(t.size),
        "t": [round(float(v), 5) for v in t],
        "force_n": [round(v, 3) for v in force],
        "phase": phase.tolist(),
        "pos": _f32(np.asarray(pos)),  # (steps, bodies, 3)
        "quat": _f32(np.asarray(quat)),  # (steps, bodies, 4), w x y z
    }


def _same(a: float | None, b: float) -> bool:
    return np.isnan(b) if a is None else a == b


def record_replays(
    params: Params, methods: dict, episodes: pd.DataFrame, progress: bool = True
) -> dict:
    """The page's data: ``replay.methods`` on the throws :func:`choose_throws` picks from the
    evaluation rows ``episodes``, each checked against its row."""
    R = params.replay
    chosen = choose_throws(episodes, R.methods[0], R.methods[1], R.per_outcome)
    rows = episodes.set_index(["method", "seed"])
    throws = []
    for seed, outcome in chosen:
        runs = {}
        for name in R.methods:
            env = methods[name].make_env(params, randomize=True)
            try:
                rep = record_replay(methods[name], env, seed)
            finally:
                env.close()
            want = rows.loc[(name, seed)]
            if rep["success"] != bool(want["success"]) or not _same(
                rep["peak_force_n"], float(want["peak_contact_force_n"])
            ):
                raise RuntimeError(
                    f"replay of {name} on throw {seed} ended unlike its evaluation row "
                    f"(success {rep['success']} vs {bool(want['success'])}, peak force "
                    f"{rep['peak_force_n']} vs {want['peak_contact_force_n']} N)"
                )
            runs[name] = rep
        speed = float(rows.loc[(R.methods[0], seed)]["throw_speed_m_s"])
        throws.append({"seed": seed, "outcome": outcome, "speed_m_s": speed, "runs": runs})
        if progress:
            print(f"replay: throw {seed} ({outcome})", flush=True)
    return {
        "methods": list(R.methods),
        "outcomes": list(outcome_names(R.methods[0], R.methods[1])),
        "phases": list(PHASES),
        "speeds": list(R.speeds),
        "control_period_s": params.env.timestep_s * params.env.frame_skip,
        "throws": throws,
    }
