"""Generated kernels: say they are generated and from what, import only numpy and numba,
and are never stale (their recorded input hash matches the current inputs)."""

import ast
import dataclasses
import hashlib
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import pytest

from vbi.derivation.codegen import generate, input_hash, variants
from vbi.derivation.models import MODELS
from vbi.derivation.stale import stale_files, write_manifest

ROOT = Path(__file__).resolve().parent.parent
GENERATED = ROOT / "generated"
EQUATIONS = ROOT / "docs" / "equations"
VARIANTS = variants(MODELS)


@pytest.mark.parametrize("stem, model, option", VARIANTS, ids=[v[0] for v in VARIANTS])
def test_header_names_model_sympy_and_current_input_hash(stem, model, option):
    text = (GENERATED / f"{stem}.py").read_text()
    head = "\n".join(text.splitlines()[:6])
    digest = input_hash(model, option)
    assert head.startswith(f"# vbi-generated: sha256={digest}"), "stale: run `make generate`"
    assert "DO NOT EDIT" in head and f"models/{model.name}.py" in head
    assert f"surface_velocity = {option}" in head and "SymPy 1.14.0" in head
    assert all(name in head for name in _templates_of("kernel.py.j2"))


def _templates_of(template: str) -> list[str]:
    """The template and every template it includes or imports, at any depth."""
    import re

    from vbi.derivation.provenance import TEMPLATES

    found, queue = [], [template]
    while queue:
        name = queue.pop(0)
        if name not in found:
            found.append(name)
            text = (TEMPLATES / name).read_text()
            queue += re.findall(r'{%\s*(?:include|from|import)\s+"([^"]+)"', text)
    return found


def test_traffic_header_names_its_templates():
    head = "\n".join((GENERATED / "traffic.py").read_text().splitlines()[:5])
    assert all(name in head for name in _templates_of("traffic.py.j2")), head


@pytest.mark.parametrize("stem", [v[0] for v in VARIANTS])
def test_generated_module_imports_only_numpy_and_numba(stem):
    tree = ast.parse((GENERATED / f"{stem}.py").read_text())
    imported = {alias.name.split(".")[0] for node in ast.walk(tree)
                if isinstance(node, ast.Import)
                for alias in getattr(node, "names", [])}
    modules = {node.module.split(".")[0] for node in ast.walk(tree)
               if isinstance(node, ast.ImportFrom) and node.module}
    # numba's own llvmlite and the standard library's operator: the fused loop's vector type
    assert imported | modules <= {"numpy", "numba", "llvmlite", "operator"}


@pytest.mark.parametrize("stem", [v[0] for v in VARIANTS] + ["traffic"])
def test_kernels_use_no_fast_math_flag(stem):
    """Contraction ("contract") or reciprocals ("arcp") let LLVM fuse what it sees at once:
    a kernel compiled fresh and the same kernel loaded from numba's cache then differ in the
    last bits (seen: a cold `vbi sweep` against a warm one, Dask workers against the local
    run). Every numba.njit of a generated module takes FASTMATH, and FASTMATH is empty."""
    tree = ast.parse((GENERATED / f"{stem}.py").read_text())
    [value] = [node.value for node in tree.body if isinstance(node, ast.Assign)
               and [getattr(t, "id", None) for t in node.targets] == ["FASTMATH"]]
    assert ast.unparse(value) == "set()"
    for call in ast.walk(tree):
        for keyword in getattr(call, "keywords", []):
            if keyword.arg == "fastmath":
                assert ast.unparse(keyword.value) == "FASTMATH", ast.unparse(call)


#: cheap to derive (under a second each): a fresh generation of these runs in the suite; of
#: every model in `python -m vbi.derivation check --full` (make check-generated-full)
CHEAP = ("moving_force", "moving_mass", "sprung_mass")


def test_a_fresh_generation_of_the_small_models_equals_the_committed_files():
    with tempfile.TemporaryDirectory() as tmp:
        models = [m for m in MODELS if m.name in CHEAP]
        generate(models, Path(tmp), quiet=True)
        written = sorted(Path(tmp).glob("*.py"))
        assert {p.stem for p in written} >= set(CHEAP)
        for path in written:
            if path.name != "traffic.py":  # traffic.py of all models, not of these three
                assert path.read_text() == (GENERATED / path.name).read_text(), path.name


def test_the_committed_tree_is_current():
    assert stale_files(MODELS, ROOT, GENERATED, EQUATIONS) == []


@pytest.fixture
def tree(tmp_path):
    """A copy of generated/ and docs/equations/ (with its manifest) to damage."""
    shutil.copytree(GENERATED, tmp_path / "generated",
                    ignore=shutil.ignore_patterns("__pycache__"))
    shutil.copytree(EQUATIONS, tmp_path / "docs" / "equations")
    return tmp_path


def _stale(root):
    return stale_files(MODELS, root, root / "generated", root / "docs" / "equations")


def test_stale_check_names_a_model_changed_since_generation(tree, tmp_path):
    [model] = [m for m in MODELS if m.name == "sprung_mass"]
    edited = tmp_path / "sprung_mass.py"
    edited.write_text(Path(model.source).read_text() + "\n# a new comment is a new input\n")
    changed = [dataclasses.replace(m, source=str(edited)) if m is model else m for m in MODELS]
    found = stale_files(changed, tree, tree / "generated", tree / "docs" / "equations")
    assert found == ["generated/sprung_mass.py: stale, its inputs changed (run `make generate`)",
                     "generated/sprung_mass_partial.py: stale, its inputs changed "
                     "(run `make generate`)",
                     "docs/equations/sprung_mass.md: stale, its inputs changed "
                     "(run `make equations`)",
                     "generated/traffic.py: stale, its inputs changed (run `make generate`)"]


def test_stale_check_names_a_hand_edit_a_missing_file_and_a_file_of_no_model(tree):
    kernel = tree / "generated" / "quarter_car.py"
    kernel.write_text(kernel.read_text().replace("N_CONTACTS = 1", "N_CONTACTS = 2"))
    (tree / "docs" / "equations" / "moving_mass.md").unlink()
    (tree / "generated" / "unicycle.py").write_text("# vbi-generated: sha256=0\n")
    assert _stale(tree) == [  # in the library's order: moving_mass before quarter_car
        "docs/equations/moving_mass.md: missing (run `make equations`)",
        "generated/quarter_car.py: not the bytes `make generate` wrote (SHA256SUMS); "
        "edited by hand? (run `make generate`)",
        "generated/unicycle.py: no model makes it"]


def test_manifest_is_sha256sum_format_and_rewritten_with_the_tree(tree):
    write_manifest(tree, tree / "generated", tree / "docs" / "equations")
    lines = (tree / "generated" / "SHA256SUMS").read_text().splitlines()
    assert len(lines) == len(VARIANTS) + 1 + len(MODELS)  # kernels, traffic, equations
    for line in lines:
        digest, name = line.split("  ")
        assert hashlib.sha256((tree / name).read_bytes()).hexdigest() == digest
    assert _stale(tree) == []


def test_runtime_and_kernels_never_import_sympy():
    code = ("import sys, vbi, vbi.generated.half_car, vbi.generated.moving_force;"
            "vbi.simulate(vbi.Scenario().replace(**{'road.class': 'smooth'}));"
            "print(sorted(m for m in sys.modules if m.split('.')[0] in ('sympy', 'jinja2')))")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=300)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "[]"
