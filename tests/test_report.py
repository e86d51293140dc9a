import pytest

from kinocatch.params import REPO_ROOT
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


def test_docs_keep_their_shape():
    """The README stays a five-minute read; design.md is the design, not a lab notebook."""
    import re

    words = len((REPO_ROOT / "README.md").read_text().split())
    assert words <= 1500, f"README.md has {words} words (at most 1500)"
    design = (REPO_ROOT / "docs" / "design.md").read_text()
    assert len(design.splitlines()) <= 300, "docs/design.md has more than 300 lines"
    hashes = re.findall(r"(?<![0-9a-zA-Z_./-])[0-9a-f]{7,40}(?![0-9a-zA-Z_])", design)
    hashes = [h for h in hashes if re.search("[a-f]", h)]
    assert not hashes, f"commit hashes in docs/design.md: {hashes}"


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


def test_report_cli_names_a_bad_argument(capsys):
    assert report.main(["--help"]) == 0
    assert "writes REPORT.md" in capsys.readouterr().out
    with pytest.raises(SystemExit, match="unexpected argument.*--bogus"):
        report.main(["--bogus"])
