import json

from kinocatch.params import REPO_ROOT

NOTEBOOKS = sorted((REPO_ROOT / "notebooks").glob("*.ipynb"))


def test_notebooks_exist():
    assert NOTEBOOKS


def test_notebooks_stored_clean_with_parameters_cell():
    for path in NOTEBOOKS:
        nb = json.loads(path.read_text())
        code = [c for c in nb["cells"] if c["cell_type"] == "code"]
        assert all(not c.get("outputs") and c.get("execution_count") is None for c in code), (
            path.name
        )
        assert any("parameters" in c.get("metadata", {}).get("tags", []) for c in code), path.name
        assert nb["metadata"]["kernelspec"]["name"] == "python3", path.name
