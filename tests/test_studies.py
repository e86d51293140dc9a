"""The studies keep their shape: one harness, one summary, a page each."""

import importlib
import re
import sys

import pytest

from kinocatch.methods.scripted import ScriptedMethod
from kinocatch.params import REPO_ROOT, load_params

STUDIES = REPO_ROOT / "studies"
SCRIPTS = sorted(p.stem for p in STUDIES.glob("*.py") if p.stem != "harness")


@pytest.fixture(scope="module")
def harness():
    sys.path.insert(0, str(STUDIES))
    try:
        yield importlib.import_module("harness")
    finally:
        sys.path.remove(str(STUDIES))


def test_every_study_has_a_page_in_the_index():
    index = (REPO_ROOT / "docs" / "experiments" / "README.md").read_text()
    pages = {p.name: p.read_text() for p in (REPO_ROOT / "docs" / "experiments").glob("*.md")}
    for name in SCRIPTS:
        assert f"`studies/{name}.py`" in index, f"studies/{name}.py is not in the index"
        assert any(f"studies/{name}.py" in t for n, t in pages.items() if n != "README.md"), (
            f"studies/{name}.py has no page"
        )


def test_no_study_imports_another_study():
    """Shared pieces live in the harness (or in src), so a study can be read and run alone."""
    for name in SCRIPTS:
        text = (STUDIES / f"{name}.py").read_text()
        for other in SCRIPTS:
            pattern = rf"^\s*(from {other} import|import {other}\b)"
            assert not re.search(pattern, text, re.M), f"studies/{name}.py imports {other}"


def test_every_study_chooses_by_the_one_rule(harness):
    """A study keeps a row only through harness.best_row: the highest score, then the lower
    mean peak force, then the first listed."""
    for name in SCRIPTS:
        text = (STUDIES / f"{name}.py").read_text()
        assert not re.search(r"\b(max|min)\([^)]*key=", text), f"studies/{name}.py picks its own"
    rows = [
        {"success_rate": 0.8, "peak_contact_force_n": 40.0, "id": 0},
        {"success_rate": 0.9, "peak_contact_force_n": 50.0, "id": 1},
        {"success_rate": 0.9, "peak_contact_force_n": 45.0, "id": 2},
        {"success_rate": 0.9, "peak_contact_force_n": 45.0, "id": 3},
        {"success_rate": 0.9, "peak_contact_force_n": float("nan"), "id": 4},
    ]
    assert harness.best_row(rows)["id"] == 2
    assert harness.best_row(rows, force=None)["id"] == 1
    gentlest = harness.best_row(
        rows, score=lambda r: -r["peak_contact_force_n"], allowed=lambda r: r["id"] < 4
    )
    assert gentlest["id"] == 0
    assert harness.best_row(rows, allowed=lambda r: False) is None


def test_no_script_defines_its_own_summary():
    for folder in ("studies", "benchmarks"):
        for p in (REPO_ROOT / folder).glob("*.py"):
            assert not re.search(r"^def summar", p.read_text(), re.M), f"{p} defines a summary"


@pytest.mark.parametrize("name", SCRIPTS)
def test_each_study_imports_on_the_harness(harness, name):
    mod = importlib.import_module(name)
    assert callable(getattr(mod, "main", None))
    assert "harness" in (STUDIES / f"{name}.py").read_text()


def test_harness_runs_methods_and_writes_what_it_chose(harness, tmp_path, monkeypatch):
    p = load_params(profile="ci")
    seeds = harness.validation_seeds(2)
    res = harness.run(p, ScriptedMethod(p), seeds, progress=False, workers=1)
    for key in ("success_rate", "peak_contact_force_n", "contact_rate", "n_episodes"):
        assert key in res
    assert res["n_episodes"] == 2
    monkeypatch.setattr(harness, "RESULTS", tmp_path)
    path = harness.write_results("probe", {"x": 1}, {"control.soft_scale": 1.0})
    text = path.read_text()
    assert '"chose"' in text and '"control.soft_scale"' in text and '"machine"' in text
    with pytest.raises(ValueError, match="no episode rows"):
        harness.table1_metrics([])


BENCHMARKS = REPO_ROOT / "benchmarks"


@pytest.mark.parametrize("name", sorted(p.stem for p in BENCHMARKS.glob("*.py")))
def test_each_benchmark_imports(name):
    """A benchmark script imports as it runs (``python benchmarks/<name>.py``: its own folder
    on the path, nothing from studies/)."""
    sys.path.insert(0, str(BENCHMARKS))
    try:
        mod = importlib.import_module(name)
    finally:
        sys.path.remove(str(BENCHMARKS))
    assert callable(getattr(mod, "main", None))


def test_relative_links_in_the_docs_resolve():
    pages = [REPO_ROOT / "README.md", REPO_ROOT / "REPORT.md", *(REPO_ROOT / "docs").rglob("*.md")]
    broken = []
    for page in pages:
        for target in re.findall(r"\]\(([^)\s#]+)(?:#[^)]*)?\)", page.read_text()):
            if "://" in target or target.startswith("mailto:"):
                continue
            if not (page.parent / target).exists():
                broken.append(f"{page.relative_to(REPO_ROOT)} -> {target}")
    assert not broken, "\n".join(broken)
