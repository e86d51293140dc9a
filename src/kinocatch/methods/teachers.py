"""The teachers of the teacher frontier, as catching methods, and where their artifacts live.

A teacher is a policy whose catches a manifold is distilled from; executed directly, it is the
method the distilled ``ours`` is compared with on the same throws.  Each teacher has a folder
``teachers/<name>/`` under the artifact root: its dataset (``data/dataset.npz``), its manifold
(``models/manifold/ours``) and its paired test rows.  The policies of the snapshot teachers
and of ``direct_give`` are in ``models/teachers/<name>/`` (the teacher_policies stage);
``direct_final`` and ``residual`` are the committed ``models/direct_policy`` and
``models/residual_policy``.  ``union`` is no policy: its
manifold is distilled from the other teachers' kept catches and compared with ``direct_final``.
"""

from __future__ import annotations

from pathlib import Path

from kinocatch.methods.policy import PolicyMethod
from kinocatch.params import Params, policy_params
from kinocatch.params.stages import UNION_TEACHER

TEACHERS_DIR = "teachers"
UNION_REFERENCE = "direct_final"  # the teacher that union's ours is compared with


def teacher_root(root: Path, name: str) -> Path:
    """``<root>/teachers/<name>``: a teacher's folder, laid out as an artifact root."""
    return Path(root) / TEACHERS_DIR / name


def teacher_policy(params: Params, root: Path, name: str) -> tuple[Path, Params]:
    """The folder of teacher ``name``'s policy and the params it runs with."""
    T = params.teachers
    if name == "direct_final":
        return Path(root) / "models" / "direct_policy", policy_params(params, "direct")
    if name == "residual":
        return Path(root) / "models" / "residual_policy", policy_params(params, "residual")
    if name in T.checkpoints or name == "direct_give":
        return Path(root) / "models" / TEACHERS_DIR / name, policy_params(params, "direct")
    if name == UNION_TEACHER:
        raise ValueError(
            f"teacher {UNION_TEACHER!r} is no policy; it is compared with {UNION_REFERENCE!r}"
        )
    raise ValueError(f"unknown teacher {name!r}; known: {T.all_names}")


def load_teacher(params: Params, root: Path, name: str) -> PolicyMethod:
    """Teacher ``name`` executed directly (a :class:`PolicyMethod`); a missing policy is an
    error naming it and the stage that makes it."""
    folder, pp = teacher_policy(params, root, name)
    if not folder.exists():
        stage = {"direct_final": "train_rl", "residual": "train_residual"}.get(
            name, "teacher_policies"
        )
        raise FileNotFoundError(f"teacher {name}: no policy at {folder}; run the {stage} stage")
    return PolicyMethod.load(folder, pp)
