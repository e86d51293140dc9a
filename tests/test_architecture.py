"""The package's layout holds: imports go down the layers, no cycles, short functions, and
dvc.yaml lists exactly the source files each stage runs."""

import ast

import yaml
from architecture import LAYERS, ROOT, graph, layer, modules, stage_deps

MAX_FUNCTION_LINES = 80


def test_every_module_is_in_a_layer_and_imports_only_downward():
    g = graph()
    bad = [
        f"{m} (layer {layer(m)}) imports {d} (layer {layer(d)})"
        for m, deps in g.items()
        for d in deps
        if layer(d) > layer(m)
    ]
    assert not bad, "\n".join(bad)
    assert len(LAYERS) == len({layer(m) for m in g})  # every layer holds a module


def test_no_import_cycles():
    g = graph()
    state: dict[str, int] = {}
    cycles = []

    def visit(m, path):
        state[m] = 1
        for d in sorted(g[m]):
            if state.get(d) == 1:
                cycles.append(" -> ".join(path[path.index(d) :] + [d]) if d in path else d)
            elif d not in state:
                visit(d, path + [d])
        state[m] = 2

    for m in sorted(g):
        if m not in state:
            visit(m, [m])
    assert not cycles, "\n".join(cycles)


def test_functions_are_short():
    long = []
    for m, p in modules().items():
        for node in ast.walk(ast.parse(p.read_text())):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                n = node.end_lineno - node.lineno + 1
                if n > MAX_FUNCTION_LINES:
                    long.append(f"{m}.{node.name}: {n} lines")
    assert not long, "\n".join(long)


def test_dvc_deps_are_the_files_each_stage_runs():
    stages = yaml.safe_load((ROOT / "dvc.yaml").read_text())["stages"]
    for name, st in stages.items():
        st = st.get("do", st)  # a foreach stage: its template
        listed = sorted(d for d in st.get("deps", []) if d.startswith("src/kinocatch/"))
        want = stage_deps(st["cmd"])
        assert listed == want, (
            f"{name}: dvc.yaml deps differ from the imports it runs; "
            "run python tests/architecture.py --write-dvc-deps\n"
            f"missing {sorted(set(want) - set(listed))}, extra {sorted(set(listed) - set(want))}"
        )


def test_each_stage_depends_on_the_models_it_reads():
    """Model deps follow artifacts.STAGE_INPUTS: build_dataset's is the teacher's policy only
    (templated on ``dataset.teacher``), so retraining the other policy leaves the dataset be."""
    from typing import get_args

    from kinocatch.artifacts import ARTIFACTS, STAGE_INPUTS, TEACHER_ARTIFACTS
    from kinocatch.params.stages import DatasetParams

    stages = yaml.safe_load((ROOT / "dvc.yaml").read_text())["stages"]
    teachers = get_args(DatasetParams.model_fields["teacher"].annotation)
    assert sorted(teachers) == sorted(TEACHER_ARTIFACTS)
    for name, reads in STAGE_INPUTS.items():
        models = {d for d in stages[name]["deps"] if d.startswith("models/")}
        if reads == ("teacher",):
            assert models == {"models/${dataset.teacher}_policy"}, name
            for t in teachers:
                assert ARTIFACTS[TEACHER_ARTIFACTS[t]].path == f"models/{t}_policy"
        else:
            want = {ARTIFACTS[r].path for r in reads if ARTIFACTS[r].path.startswith("models/")}
            # a stage reading both manifolds lists their folder
            want = {"models/manifold" if w.startswith("models/manifold/") else w for w in want}
            assert models == want, name
