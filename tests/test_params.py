import difflib
import re

import pytest
import yaml

from kinocatch.params import REPO_ROOT, ParamsError, load_params, load_raw, validate_params


def test_paper_and_ci_profiles_load():
    paper = load_params(profile="paper")
    ci = load_params(profile="ci")
    assert paper.profile == "paper" and ci.profile == "ci"
    assert ci.env_check.n_scripted_throws < paper.env_check.n_scripted_throws
    assert paper.env.timestep_s == 0.002 and paper.env.frame_skip == 10


def test_env_variable_selects_profile(monkeypatch):
    monkeypatch.setenv("KINOCATCH_PROFILE", "ci")
    assert load_params().profile == "ci"


@pytest.mark.parametrize(
    "key,value,fragment",
    [
        ("env.timestep_s", -0.001, "env.timestep_s"),
        ("env.frame_skip", "ten", "env.frame_skip"),
        ("randomization.observation.vision_dropout_prob", [0.02, 0.01], "vision_dropout_prob"),
        ("objects.mass_range_kg", [0.06, 0.05], "mass_range_kg"),
        ("env.integrator", "leapfrog", "env.integrator"),
        ("evaluate.plan_steps_per_method", {"ours": [-1]}, "plan_steps_per_method"),
        ("evaluate.plan_steps_per_method", {"ours": [8, 4]}, "plan_steps_per_method.ours"),
        ("evaluate.plan_steps", [], "evaluate.plan_steps"),
        ("evaluate.plan_steps", [0, 8, 8], "evaluate.plan_steps"),
        ("train.select_by", "force", "train.select_by"),
        ("train.vec_local_envs", 8, "vec_local_envs 8 must be below n_envs 8"),
        ("train.vec_local_envs", -1, "train.vec_local_envs"),
        ("reward.gentle_force_n", [50.0, 25.0], "reward.gentle_force_n"),
        ("reward.success_impact_share", 1.5, "reward.success_impact_share"),
        ("reward.weights.contact_speed", -1.0, "reward.weights.contact_speed"),
        ("dataset.filter.max_rel_contact_ratio", 0.0, "dataset.filter.max_rel_contact_ratio"),
        ("dataset.filter.max_peak_force_n", -5.0, "dataset.filter.max_peak_force_n"),
        ("dataset.filter.local_ratio_quantile", 1.5, "dataset.filter.local_ratio_quantile"),
        ("dataset.filter.local_ratio_quantile", 0.0, "dataset.filter.local_ratio_quantile"),
        ("dataset.filter.local_neighbours", 0, "dataset.filter.local_neighbours"),
        ("dataset.filter.local_force_quantile", 1.5, "dataset.filter.local_force_quantile"),
        ("control.preshape_per_method", {"promp": -1.0}, "control.preshape_per_method"),
        ("scripted.contact_palm_speed_m_s", -1.0, "scripted.contact_palm_speed_m_s"),
        ("scripted.give_lead_s", 0.5, "scripted.give_lead_s"),
        ("scripted.servo_lead_s", -0.01, "scripted.servo_lead_s"),
        ("manifold.palm_window", [1, 3], "manifold.palm_window"),
        ("manifold.w_palm", -0.1, "manifold.w_palm"),
        ("manifold.palm_scale_m", 0.0, "manifold.palm_scale_m"),
        ("manifold.refine_impact_weight", -1e-3, "manifold.refine_impact_weight"),
    ],
)
def test_bad_values_name_the_key(key, value, fragment):
    with pytest.raises(ParamsError, match=fragment):
        load_params(profile="paper", overrides={key: value})


def test_unknown_key_is_rejected(tmp_path):
    raw = load_raw(profile="paper")
    raw["env"]["time_step"] = 0.002
    with pytest.raises(ParamsError, match="env.time_step"):
        validate_params(raw)
    with pytest.raises(ParamsError, match="unknown key 'env.nope'"):
        load_params(profile="paper", overrides={"env.nope": 1})


def test_unknown_profile_and_missing_file(tmp_path):
    with pytest.raises(ParamsError, match="unknown profile 'nope'"):
        load_params(profile="nope")
    with pytest.raises(ParamsError, match="not found"):
        load_params(tmp_path / "params.yaml")


def test_profile_overriding_unknown_key_fails(tmp_path):
    (tmp_path / "profiles").mkdir()
    (tmp_path / "params.yaml").write_text((REPO_ROOT / "params.yaml").read_text())
    (tmp_path / "profiles" / "bad.yaml").write_text(yaml.safe_dump({"env": {"warp": 9}}))
    with pytest.raises(ParamsError, match="env.warp"):
        load_params(tmp_path / "params.yaml", profile="bad")


# ---- params.yaml as DVC writes it, with the provenance of every entry ------------------------
PROVENANCE = re.compile(r"#\s*\[(fixed: paper|fixed: robot|choice|tuned: (studies/[\w.]+))\]")


def _entries(text: str):
    """(dotted key, line) of every leaf entry of params.yaml (a scalar, a list, a flow map)."""
    lines = text.splitlines()
    stack: list[tuple[int, str]] = []
    for i, line in enumerate(lines):
        m = re.match(r"^(\s*)([A-Za-z_0-9]+):(.*)$", line)
        if not m:
            continue
        ind, key, rest = len(m.group(1)), m.group(2), m.group(3)
        while stack and stack[-1][0] >= ind:
            stack.pop()
        nxt = next((x for x in lines[i + 1 :] if x.strip() and not x.lstrip().startswith("#")), "")
        nxt_ind = len(nxt) - len(nxt.lstrip())
        is_list = nxt.lstrip().startswith("- ")
        if rest.split("#")[0].strip() == "" and not is_list and nxt_ind > ind:
            stack.append((ind, key))
            continue
        yield ".".join([k for _, k in stack] + [key]), line


def test_every_params_entry_says_where_its_value_comes_from():
    text = (REPO_ROOT / "params.yaml").read_text()
    missing, studies = [], set()
    for key, line in _entries(text):
        if key == "profile":
            continue
        m = PROVENANCE.search(line)
        if m is None:
            missing.append(key)
        elif m.group(2):
            studies.add(m.group(2))
    assert not missing, f"entries without [fixed: ...], [tuned: ...] or [choice]: {missing}"
    assert studies and all((REPO_ROOT / s).is_file() for s in studies), studies


@pytest.mark.parametrize(
    "override",
    [
        "train.total_timesteps=200000",
        "teachers.give.weight=4.0",
        "seed=3",
        "dataset.filter.max_peak_force_n=50.0",
        "objects.scales.smaller=0.8",
    ],
)
def test_a_dvc_exp_run_override_changes_one_line(tmp_path, override):
    """DVC's own writer of ``dvc exp run -S`` (hydra overrides) on a copy of params.yaml."""
    from dvc.utils.hydra import apply_overrides

    copy = tmp_path / "params.yaml"
    before = (REPO_ROOT / "params.yaml").read_text()
    copy.write_text(before)
    apply_overrides(str(copy), [override])
    diff = [
        x
        for x in difflib.unified_diff(before.splitlines(), copy.read_text().splitlines(), n=0)
        if x[:1] in "+-" and x[:3] not in ("+++", "---")
    ]
    assert len(diff) == 2, diff  # one line out, one line in; comments kept
    assert PROVENANCE.search(diff[1]) or override.startswith("seed"), diff


@pytest.mark.parametrize(
    "key, value",
    [
        ("evaluate.methods", ["ours", "nope"]),
        ("sensitivity.methods", ["nope"]),
        ("teachers.names", ["nope"]),
    ],
)
def test_unknown_names_stop_at_load_naming_the_key(key, value):
    with pytest.raises(ParamsError, match=key.replace(".", r"\.")):
        load_params(overrides={key: value})


def test_params_yaml_has_no_flow_collections():
    """``dvc exp run -S`` writes every list back in block style; a flow list or map would turn
    a one-key sweep into a diff of many lines."""
    flow = [
        line
        for line in (REPO_ROOT / "params.yaml").read_text().splitlines()
        if re.search(r":\s*[\[{]", line.split("#")[0])
    ]
    assert not flow, flow
