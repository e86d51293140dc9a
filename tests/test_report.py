import json
import math

import pytest

from kinocatch.params import REPO_ROOT, load_params
from kinocatch.report import document as report
from kinocatch.report.claims import ci_above as _ci_above
from kinocatch.report.claims import matches, refined_claim
from kinocatch.report.document import TABLE1_END, TABLE1_START, sync_readme_table


def test_sync_readme_table_replaces_only_the_marked_block():
    doc = f"intro\n{TABLE1_START}\nold\n{TABLE1_END}\noutro\n"
    out = sync_readme_table(doc, "| a |\n|---|\n| 1 |\n")
    assert out == f"intro\n{TABLE1_START}\n| a |\n|---|\n| 1 |\n{TABLE1_END}\noutro\n"
    with pytest.raises(ValueError, match="markers"):
        sync_readme_table("no markers", "x")


def test_readme_table1_is_the_committed_table():
    """The README's copy of Table I is the pipeline's tables/table1.md, not a stale paste."""
    readme = (REPO_ROOT / "README.md").read_text()
    table = (REPO_ROOT / "tables" / "table1.md").read_text()
    assert sync_readme_table(readme, table) == readme, (
        "README Table I differs from tables/table1.md; run python -m kinocatch.report --sync-readme"
    )


def test_interval_above_needs_the_whole_interval_above():
    base = {"success_rate_ci95": [0.57, 0.68]}
    assert _ci_above({"success_rate_ci95": [0.69, 0.79]}, base, "success_rate") is True
    assert _ci_above({"success_rate_ci95": [0.62, 0.72]}, base, "success_rate") is False
    assert _ci_above({"success_rate_ci95": [None, None]}, base, "success_rate") is None
    assert _ci_above({}, base, "success_rate") is None


def test_a_reference_number_far_off_either_way_is_not_reproduced():
    r = {"success_rate_ci95": [0.81, 0.89]}
    assert matches(r, "success_rate", 0.85) == "reproduced"
    assert matches(r, "success_rate", 0.547).startswith("**not reproduced**")
    assert "higher" in matches(r, "success_rate", 0.547)
    assert "lower" in matches(r, "success_rate", 0.95)


def test_the_refined_comparison_needs_the_force_apart_and_the_success_held():
    base = {"peak_contact_force_n_ci95": [35.8, 37.2], "success_rate_ci95": [0.857, 0.927]}

    def row(force_ci, success):
        return {
            "peak_contact_force_n": 34.5,
            "peak_contact_force_n_ci95": force_ci,
            "success_rate": success,
            "success_rate_ci95": [success - 0.04, success + 0.04],
        }

    assert refined_claim(row([33.8, 35.1], 0.86), base)[3] == "reproduced"
    assert refined_claim(row([33.8, 35.9], 0.86), base)[3] == "**not reproduced**"
    assert refined_claim(row([33.8, 35.1], 0.85), base)[3] == "**not reproduced**"
    assert refined_claim({}, base)[3] == "n/a"


def test_design_claims_on_the_impact_aware_search():
    """docs/design.md's "Impact-aware latent search": on the test throws ours_refined's force
    interval lies below the baseline's with its success inside the baseline's interval, its
    mean force stays above the paper's 32.1 N, a query costs more than ours', and the bare
    synthesis ours does not meet the comparison."""
    m = json.loads((REPO_ROOT / "metrics/eval.json").read_text())["methods"]
    r, b, o = m["ours_refined"], m["baseline"], m["ours"]
    assert r["peak_contact_force_n_ci95"][1] < b["peak_contact_force_n_ci95"][0]
    lo, hi = b["success_rate_ci95"]
    assert lo <= r["success_rate"] <= hi
    assert r["peak_contact_force_n"] > 32.1
    assert r["plan_latency_ms"] > o["plan_latency_ms"]
    assert o["peak_contact_force_n_ci95"][1] >= b["peak_contact_force_n_ci95"][0]


def test_diagnostics_page_is_generated_from_the_results():
    from kinocatch.report.diagnostics import build_diagnostics

    page = (REPO_ROOT / "docs" / "diagnostics.md").read_text()
    assert page == build_diagnostics(REPO_ROOT), (
        "docs/diagnostics.md is out of date; run python -m kinocatch.report --diagnostics"
    )


def test_readme_and_docs_numbers_are_the_committed_ones():
    """Every generated block and marked number of README.md and docs/ matches its source."""
    for page, text in report.synced_docs(REPO_ROOT).items():
        assert page.read_text() == text, (
            f"{page.name} differs from its sources; run python -m kinocatch.report --sync-readme"
        )


def test_marked_values_format_and_fail_loudly(tmp_path):
    from kinocatch.report.docsync import sync_values

    (tmp_path / "m.json").write_text('{"a": {"b": [0.5, 0.8512]}}')
    text = "x <!--v m.json:a.b.1:.1%-->?<!--/v--> y <!--v m.json:a.b.0:x1000:.0f-->?<!--/v-->"
    out = sync_values(text, tmp_path)
    assert "-->85.1 %<!--/v-->" in out and "-->500<!--/v-->" in out
    with pytest.raises(KeyError, match="a.c"):
        sync_values("<!--v m.json:a.c:.1f-->1<!--/v-->", tmp_path)


def test_design_claim_ours_and_the_policy_hit_alike_over_their_catches():
    """docs/design.md: over successful catches, ours hits no harder than the policy, and by
    less than two newtons softer."""
    import pandas as pd

    df = pd.read_csv(REPO_ROOT / "results" / "eval_episodes.csv")
    caught = df[df["success"].astype(bool)].groupby("method")["peak_contact_force_n"].mean()
    assert 0.0 <= caught["baseline"] - caught["ours"] < 2.0


def test_design_claim_ours_and_the_policy_swap_places_between_throw_sets():
    """docs/design.md: on the estimate benchmark's validation throws ours catches more than the
    policy, on the test throws fewer, with overlapping 95 % intervals."""
    val = json.loads((REPO_ROOT / "benchmarks/results/estimate_vs_true_state.json").read_text())[
        "success_rate"
    ]
    test = json.loads((REPO_ROOT / "metrics/eval.json").read_text())["methods"]
    assert val["ours"] > val["baseline"]
    assert test["ours"]["success_rate"] < test["baseline"]["success_rate"]
    assert test["ours"]["success_rate_ci95"][1] >= test["baseline"]["success_rate_ci95"][0]


def test_design_claim_softer_rewards_give_back_the_gain_and_hit_harder_than_the_base():
    """docs/design.md: the softer reward trials catch less than the committed reward and still
    hit harder than the zero-action base."""
    res = json.loads((REPO_ROOT / "benchmarks/results/reward_trials.json").read_text())
    base, committed = res["zero_action"], res["variants"]["committed"]
    for name, v in res["variants"].items():
        if name != "committed":
            assert v["success_rate"] < committed["success_rate"], name
            assert v["peak_contact_force_n"] > base["peak_contact_force_n"], name


def test_design_claim_the_score_barely_prefers_the_kept_checkpoint_to_the_first():
    """docs/design.md: by the validation score the kept checkpoint is barely ahead of the first
    one, which it beats in validation success while hitting harder."""
    import pandas as pd

    val = pd.read_csv(REPO_ROOT / "plots" / "train" / "validation.csv").drop_duplicates("step")
    train = json.loads((REPO_ROOT / "metrics/train.json").read_text())
    kept = val.loc[val["val_score"].idxmax()]
    first = val.sort_values("step").iloc[0]
    assert int(kept["step"]) == train["best_step"] and int(first["step"]) < 100_000
    assert 0.0 < kept["val_score"] - first["val_score"] < 0.01
    assert kept["val_success_rate"] >= first["val_success_rate"] + 0.03
    assert kept["val_peak_force_n"] > first["val_peak_force_n"]


def test_design_claim_the_block_env_bound_is_below_three_times_the_old_speed():
    """docs/design.md: an env of pure physics would train below 3 x 913 env steps/s with the
    training settings (SB3's side of each step, the block env's ceiling), and the local block
    trains faster than every block in a worker, with more cores busy."""
    res = json.loads((REPO_ROOT / "benchmarks/results/batched_env.json").read_text())
    goal = res["targets"]["ppo_env_steps_per_s"]
    assert goal == 3 * 913.0
    assert res["ppo_bound_physics_only_env_steps_per_s"] < goal
    assert res["vec_local_envs"] > 0
    assert res["ppo_env_steps_per_s"] > res["ppo_env_steps_per_s_workers_only"]
    assert res["cpu_over_wall"] > res["cpu_over_wall_workers_only"]


def test_design_claim_the_policy_margin_is_below_six_points_and_selection_by_success_is_behind():
    """docs/design.md: on the margin benchmark's throws the kept policy's success margin over
    its zero-action base lies below six points, and the checkpoint kept by plain validation
    success does worse than the kept one on both success and force."""
    res = REPO_ROOT / "benchmarks" / "results"
    kept = json.loads((res / "policy_margin.json").read_text())
    alt = json.loads((res / "policy_margin_select_by_success.json").read_text())
    assert kept["n_throws"] == alt["n_throws"] and kept["seed"] == alt["seed"]
    # the same throws and base: the other run's base row is from an earlier run of the same
    # code, whose mean force this machine reproduces only to 0.04 N (the same success)
    assert kept["zero_action"]["success_rate"] == alt["zero_action"]["success_rate"]
    f_kept, f_alt = (r["zero_action"]["peak_contact_force_n"] for r in (kept, alt))
    assert abs(f_kept - f_alt) < 0.1
    lo, hi = kept["margin"]["success_points_ci95"]
    assert hi < kept["goal"]["success_points"]
    from kinocatch.report.claims import MARGIN_FORCE_FRACTION, MARGIN_SUCCESS_POINTS

    assert kept["goal"] == {
        "success_points": MARGIN_SUCCESS_POINTS,
        "force_fraction": -MARGIN_FORCE_FRACTION,
    }
    train = json.loads((REPO_ROOT / "metrics/train.json").read_text())
    test_margin = train["margin_success_points"]
    assert (lo + hi) / 2 < test_margin < kept["goal"]["success_points"]
    assert alt["margin"]["success_points"] < kept["margin"]["success_points"]
    assert alt["margin"]["force_fraction"] > kept["margin"]["force_fraction"] > 0


def test_design_claim_ours_is_softer_than_the_baseline_and_catches_as_often_on_many_throws():
    """docs/design.md: on the paired validation throws `ours` hits softer than the baseline (the
    interval excludes zero) and catches about as often (it holds zero), worse on the flattest
    quarter of the throws and not worse on the steepest; the force intervals would need more
    throws than the test has to come apart."""
    res = json.loads((REPO_ROOT / "benchmarks/results/ours_vs_baseline.json").read_text())
    d = res["ours_minus_baseline"]
    assert d["force_n_ci95"][1] < 0
    assert d["success_points_ci95"][0] < 0 < d["success_points_ci95"][1]
    by = res["success_by_launch_vz"]
    assert by["ours"][0]["success_rate"] < by["baseline"][0]["success_rate"]
    assert by["ours"][3]["success_rate"] >= by["baseline"][3]["success_rate"]
    assert d["throws_for_force_intervals_apart"] > res["n_test_throws"]


def test_design_claim_the_local_filter_catches_more_and_keeps_the_flat_throws():
    """docs/design.md (impact-aware filter): against the one-bound filter on the same rollouts
    and validation throws, the chosen local rule keeps more of the flattest quarter's
    successes, keeps the data about as gentle (median ratio within 0.01), and `ours` catches
    more on the flattest and the steepest quarter, misses less and hits slightly harder, as its
    data do; the stricter local quantile is below the ratio limit and catches less."""
    res = json.loads((REPO_ROOT / "benchmarks/results/filter_sweep.json").read_text())
    one, strict, chosen = (res["settings"][i] for i in (8, 9, 10))
    assert one["local_quantile"] is None and one["ratio_quantile"] == 0.6
    assert strict["local_quantile"] == 0.5 and chosen["local_quantile"] == 0.6
    assert {k: chosen[k] for k in res["best"]} == res["best"]
    assert all(r["n_val_throws"] == 1000 for r in (one, strict, chosen))
    flat = lambda r: r["kept_by_launch_vz"][0]["n_kept"]  # noqa: E731
    assert flat(chosen) > flat(one)
    assert abs(chosen["dataset_rel_over_incoming"] - one["dataset_rel_over_incoming"]) < 0.01
    for q in (0, 3):
        rates = [r["success_by_launch_vz"][q]["success_rate"] for r in (chosen, one)]
        assert rates[0] > rates[1]
    assert (
        chosen["success_rate"] > one["success_rate"] and chosen["missed_rate"] < one["missed_rate"]
    )
    assert chosen["peak_contact_force_n"] > one["peak_contact_force_n"]
    assert chosen["dataset_median_peak_force_n"] > one["dataset_median_peak_force_n"]
    assert strict["dataset_rel_over_incoming"] < res["max_dataset_rel_over_incoming"]
    assert strict["success_rate"] < chosen["success_rate"]


def test_design_claim_the_contact_damping_sets_the_first_peak():
    """docs/design.md (what the contact model sets): the damping law's peak for 50 g at 3.6 m/s
    on the committed pad is about 36 N, and the measured peaks follow the law; the softer pads
    lower the drop peak, only the underdamped ones hold the object within SPEC 3.4, and on them
    the base catches less and the committed policy falls further."""
    import pytest

    from kinocatch.params import load_params

    c = load_params(profile="paper").env.contact
    assert 2 * 0.05 * 3.6 / (c.hand_solimp[1] * c.hand_solref[0]) == pytest.approx(36, abs=0.5)
    res = json.loads((REPO_ROOT / "benchmarks/results/contact_pad.json").read_text())
    ref, soft15, soft20, stiff15 = res["pads"]
    assert [ref["timeconst_s"], ref["dampratio"]] == list(c.hand_solref) == res["committed"]
    assert (soft15["timeconst_s"], soft20["timeconst_s"], stiff15["timeconst_s"]) == (
        0.015,
        0.02,
        0.015,
    )
    assert stiff15["dampratio"] == ref["dampratio"]
    for pad in (ref, soft15, soft20):
        assert 0.85 < pad["throws"]["zero_action"]["peak_over_damping_law_quartiles"][1] < 1.15
    assert 1 > soft15["drop_force_over_committed"] > soft20["drop_force_over_committed"]
    assert ref["holds_within_spec"] and soft15["holds_within_spec"] and soft20["holds_within_spec"]
    assert not stiff15["holds_within_spec"]
    assert all(len(pad["sink_m"]) == 4 for pad in res["pads"])  # "four held objects"
    assert res["sink_limit_m"] == 0.002
    for soft in (soft15, soft20):
        base, pol = soft["throws"]["zero_action"], soft["throws"]["policy"]
        assert base["success_rate"] < ref["throws"]["zero_action"]["success_rate"]
        assert base["peak_contact_force_n"] < ref["throws"]["zero_action"]["peak_contact_force_n"]
        pol_drop = ref["throws"]["policy"]["success_rate"] - pol["success_rate"]
        assert pol_drop > ref["throws"]["zero_action"]["success_rate"] - base["success_rate"]


def test_design_claim_asking_the_policy_for_more_give_does_not_buy_it_back():
    """docs/design.md: the policy meets the object faster than its zero-action base; asking it
    for 0.25 or 0.5 m/s more give moves the ratio by less than 0.01 and the force by less than
    a newton and costs catches, and asking for 0.25 m/s less hits harder."""
    res = json.loads((REPO_ROOT / "benchmarks/results/policy_give.json").read_text())
    base, rows = res["zero_action"], {r["offset_m_s"]: r for r in res["offsets"]}
    ref = rows[0.0]
    assert base["rel_over_incoming_median"] < min(
        r["rel_over_incoming_median"] for r in rows.values()
    )
    assert base["peak_contact_force_n"] < ref["peak_contact_force_n"]
    for more in (0.25, 0.5):
        r = rows[more]
        assert 0 < ref["rel_over_incoming_median"] - r["rel_over_incoming_median"] < 0.01
        assert 0 < ref["peak_contact_force_n"] - r["peak_contact_force_n"] < 1.0
        assert r["success_rate"] < ref["success_rate"]
    assert rows[-0.25]["peak_contact_force_n"] > ref["peak_contact_force_n"]
    assert rows[-0.25]["success_rate"] == ref["success_rate"]


def test_other_train_runs_are_quoted_beside_the_policy_margin():
    from kinocatch.report.claims import other_runs as _other_runs  # noqa: PLC0415

    assert _other_runs({}) == ""
    text = _other_runs(
        {"seed_1": {"margin_success_points": 2.345}, "x": {"margin_success_points": -1}}
    )
    assert text.endswith("seed 1 +2.3, x -1.0 points")
    assert "train_rerun.json" in text
    runs = {
        "a": {"margin_success_points": 1.0, "residual_scale_rad": 0.1},
        "b": {"margin_success_points": 2.0, "residual_scale_rad": 0.03},
    }
    assert _other_runs(runs, 0.1).endswith("a +1.0; with 0.03 rad joint corrections: b +2.0 points")


def test_design_claim_other_train_runs_keep_early_checkpoints_that_do_not_beat_the_base():
    """docs/design.md: the other train_rl runs keep a checkpoint below 300k steps whose success
    margin over the base has a paired interval around zero, below the committed run's margin."""
    res = json.loads((REPO_ROOT / "benchmarks/results/train_rerun.json").read_text())
    committed, reruns = res["committed"], res["reruns"]
    scale = load_params(profile="paper").train.residual_scale_rad
    assert committed["residual_scale_rad"] == scale
    same = {k: r for k, r in reruns.items() if r["residual_scale_rad"] == scale}
    assert set(same) == {"other_machine", "seed_1", "seed_2"}
    for r in same.values():
        assert r["best_step"] < 300_000 < committed["best_step"]
        lo, hi = r["margin_success_points_ci95"]
        assert lo < 0 < hi
        assert r["margin_success_points"] < committed["margin_success_points"]


def test_design_claim_smaller_joint_corrections_give_a_gentler_policy_and_a_worse_manifold():
    """docs/design.md: zeroing the committed policy's joint corrections removes most of its extra
    force over the base and few of its extra catches; on the short budget no joint corrections
    catch little more than the base and 0.03 rad catch more than 0.1 rad at less force; the full
    0.03 rad run catches as often as the committed policy on the same validation throws and
    softer, its data are gentler, and its pipeline's `ours` and `ours_replan` catch less on the
    validation sweep's throws, so the committed scale stays."""
    res = json.loads((REPO_ROOT / "benchmarks/results/residual_trials.json").read_text())
    f, s = "peak_contact_force_n", "success_rate"
    base = res["zero_action"]
    committed = res["policies"]["joint_100_mrad_step_950272"]["masked"]
    whole, joint_off = committed["whole"], committed["joint_off"]
    assert whole[f] - joint_off[f] > 0.5 * (whole[f] - base[f]) > 0
    assert whole[s] - joint_off[s] < 0.5 * (whole[s] - base[s])
    trials = {t["residual_scale_rad"]: t for t in res["trials"]}
    assert set(trials) == {0.0, 0.03, 0.1}
    assert abs(trials[0.0][s] - base[s]) < 0.02
    assert trials[0.03][s] > trials[0.1][s] and trials[0.03][f] < trials[0.1][f]
    small = res["policies"]["joint_30_mrad_step_901120"]["masked"]["whole"]
    assert abs(small[s] - whole[s]) < 0.01 and small[f] < whole[f] - 2
    var = json.loads((REPO_ROOT / "benchmarks/results/pipeline_variants.json").read_text())
    ref, v = var["committed"], var["variants"]["joint_30_mrad"]
    assert v["train"]["best_step"] == 901120
    key = "median_rel_contact_speed_m_s"
    assert v["dataset"][key] < ref["dataset"][key]
    for m in ("ours", "ours_replan"):
        assert v["validation_best_success"][m] < ref["validation_best_success"][m] - 0.05
    assert (
        ref["train"]["best_step"]
        == json.loads((REPO_ROOT / "metrics/train.json").read_text())["best_step"]
    )
    assert load_params(profile="paper").train.residual_scale_rad == 0.1


def test_design_claims_on_the_ppo_ceiling():
    """docs/design.md ("What a batched world could reach here"): with the training settings
    PPO on a world that costs only its physics stays below the issue's PPO target and
    train_rl's 2000, the free world is faster, more worlds lift the ceiling, and the
    physics-only ceiling is under three times the training vec env's PPO speed in the same run,
    with fewer cores busy than the vec env of worker processes keeps."""
    res = json.loads((REPO_ROOT / "benchmarks/results/ppo_ceiling.json").read_text())
    sps, cpu = res["ppo_env_steps_per_s"], res["cpu_over_wall"]
    phys, null, n = sps["physics"], sps["null"], str(res["n_envs"])
    assert phys[n] < 2000 < res["target_ppo_env_steps_per_s"]
    assert phys[n] < null[n] and phys["128"] < res["target_ppo_env_steps_per_s"]
    assert phys[n] < phys["32"] < phys["128"]
    assert res["ceiling_over_block"] == phys[n] / sps["block"][n] < 3
    assert max(cpu["physics"].values()) < 1.6 and cpu["physics"][n] < cpu["block"][n]


def test_design_claim_the_impact_aware_search_is_softer_than_the_baseline_on_many_throws():
    """docs/design.md: on the paired validation throws ours_refined hits softer than the
    baseline (interval below zero), catches about as often (the interval holds zero), and the
    force intervals come apart within the test's throws."""
    res = json.loads((REPO_ROOT / "benchmarks/results/ours_vs_baseline.json").read_text())
    d = res["ours_refined_minus_baseline"]
    assert d["force_n_ci95"][1] < 0
    assert d["success_points_ci95"][0] < 0 < d["success_points_ci95"][1]
    assert d["throws_for_force_intervals_apart"] < res["n_test_throws"]
    assert d["force_n"] < res["ours_minus_baseline"]["force_n"]


def test_design_claims_on_where_every_catcher_stands():
    """docs/design.md ("Where every catcher stands"): frontier.json is what benchmarks/frontier.py
    makes of the results files today; no catcher with the perceived states reaches the paper's
    point, the base comes closest and every learned catcher that catches as often hits harder,
    and only the true-state scripted catcher enters the region."""
    import sys  # noqa: PLC0415

    sys.path.insert(0, str(REPO_ROOT / "benchmarks"))
    try:
        import frontier  # noqa: PLC0415
    finally:
        sys.path.pop(0)
    res = json.loads((REPO_ROOT / "benchmarks/results/frontier.json").read_text())
    series = frontier.series()
    assert json.loads(json.dumps(series)) == res["series"]  # not stale
    assert res["n_in_target_perceived"] == 0
    assert set(res["in_target"]) <= {n for n, s in series.items() if s["condition"] == "true state"}
    assert res["in_target"]
    base = json.loads((REPO_ROOT / "benchmarks/results/policy_margin.json").read_text())
    b = base["zero_action"]
    learned = [
        p
        for name, s in series.items()
        if s["condition"] == "perceived" and name != "zero-action base"
        for p in s["points"]
    ]
    assert all(
        p["force_n"] > b["peak_contact_force_n"]
        for p in learned
        if p["success_rate"] >= b["success_rate"]
    )
    soft = res["softest_perceived_at_target_success"]
    assert soft["force_n"] > frontier.TARGET_FORCE_N and "0.03 rad" in soft["series"]

    def gap(p):  # newtons and points of success from the paper's point
        return math.hypot(
            p["force_n"] - frontier.TARGET_FORCE_N,
            100 * (p["success_rate"] - frontier.TARGET_SUCCESS),
        )

    nearest = min(
        (p for s in series.values() if s["condition"] == "perceived" for p in s["points"]), key=gap
    )
    assert nearest["success_rate"] == b["success_rate"]  # the base on policy_margin's throws


def test_design_claim_the_policy_catches_the_same_throws_harder():
    """docs/design.md: on the margin benchmark's throws that both catch, the policy's peak force
    and relative contact speed lie above its base's (paired intervals above zero)."""
    res = json.loads((REPO_ROOT / "benchmarks/results/policy_margin.json").read_text())
    both = res["both_caught"]
    assert 0 < both["n_throws"] <= res["n_throws"] * res["zero_action"]["success_rate"]
    for key in ("peak_contact_force_n", "rel_contact_speed_m_s"):
        row = both[key]
        assert row["ci95"][0] > 0 and row["diff"] == pytest.approx(row["policy"] - row["base"])


def test_design_claim_a_rerun_from_scratch_trains_the_other_machine_policy_slower():
    """docs/design.md: the fresh clone's rerun trained the other-machine row's policy bit for
    bit, more slowly than both earlier runs; train_rl took over 40 min and the stages over an
    hour; its data are gentler and its `ours` catches less often and softer than the committed
    one, below the paper's 85.1 %."""
    res = json.loads((REPO_ROOT / "benchmarks/results/scratch_rerun.json").read_text())
    other = json.loads((REPO_ROOT / "benchmarks/results/train_rerun.json").read_text())
    other = other["reruns"]["other_machine"]
    train = res["rerun"]["train"]
    for k in train.keys() - {"env_steps_per_s", "train_wall_s"}:
        assert train[k] == other[k], k
    committed = json.loads((REPO_ROOT / "metrics/train.json").read_text())
    assert train["env_steps_per_s"] < other["env_steps_per_s"] < committed["env_steps_per_s"]
    assert res["stage_wall_s"]["train_rl"] > 40 * 60 and res["stages_total_s"] > 60 * 60
    data = json.loads((REPO_ROOT / "metrics/dataset.json").read_text())
    key = "median_rel_contact_speed_m_s"
    assert res["rerun"]["dataset"][key] < data[key]
    ev = json.loads((REPO_ROOT / "metrics/eval.json").read_text())["methods"]["ours"]
    ours = res["rerun"]["table1"]["ours"]
    assert ours["success_rate"] < min(0.851, ev["success_rate"])
    assert ours["peak_contact_force_n"] < ev["peak_contact_force_n"]
