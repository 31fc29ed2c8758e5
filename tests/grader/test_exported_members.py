"""`grader.__all__` is the service's contract with the engine: exactly the names the app
imports, and the error tree.  The face lists its names once, in `__init__.pyi`, which
mypy reads and lazy_loader loads the names from; each name is the engine's own object,
importable by that name.  It is the engine's one face: the SH mathematics (grader.sh)
and the probe readers (grader.probes) are rooms, imported as such."""

from __future__ import annotations

import ast
import importlib
import subprocess
import sys
from pathlib import Path
from types import ModuleType

import pytest

import grader

ROOT = Path(__file__).resolve().parents[2]
FACES = [grader]


def _stub_names(face: ModuleType) -> dict[str, str]:
    """name -> the module it lives in, read off the face's `__init__.pyi`."""
    stub = Path(face.__file__ or "").with_suffix(".pyi")
    homes = {}
    for node in ast.parse(stub.read_text(encoding="utf-8")).body:
        assert isinstance(node, ast.ImportFrom) and node.level == 1 and node.module, ast.unparse(node)
        for alias in node.names:
            # `X as X`: a stub's import is re-exported (mypy) only in this form
            assert alias.asname == alias.name, ast.unparse(node)
            homes[alias.name] = f"{face.__name__}.{node.module}"
    return homes


def _names_the_app_imports(face: str) -> set[str]:
    """Every name app/ takes from a face: `from grader import X` or `grader.X`, at any depth."""
    names: set[str] = set()
    for path in (ROOT / "app").rglob("*.py"):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.ImportFrom) and node.module == face and not node.level:
                names.update(alias.name for alias in node.names)
            elif isinstance(node, ast.Attribute) and ast.unparse(node.value) == face:
                names.add(node.attr)
    return names


@pytest.mark.parametrize("face", FACES, ids=lambda f: f.__name__)
def test_all_is_the_stubs_list(face: ModuleType) -> None:
    assert len(set(face.__all__)) == len(face.__all__)
    assert set(face.__all__) == set(_stub_names(face))
    assert set(face.__all__) <= set(dir(face))


@pytest.mark.parametrize("face", FACES, ids=lambda f: f.__name__)
def test_every_export_loads_from_its_home(face: ModuleType) -> None:
    for name, home in _stub_names(face).items():
        assert getattr(face, name) is getattr(importlib.import_module(home), name)
    with pytest.raises(AttributeError):
        face.NotAnExport  # noqa: B018


def test_importing_the_face_loads_no_room() -> None:
    probe = "import sys, grader; print(sorted(m for m in sys.modules if m.startswith('grader.')))"
    done = subprocess.run(
        [sys.executable, "-c", probe],
        capture_output=True, text=True, timeout=120, check=True,
    )  # fmt: skip
    assert done.stdout.strip() == "[]"


def test_the_slide_formula_loads_none_of_the_rest_of_the_toolkit() -> None:
    """Every grade imports grader.sh.slide; the rest of the mathematics, the map readers
    and the projection's child process are for project-env and the service's probe
    uploads, not for a grade's start."""
    probe = "import sys, grader.sh.slide; print(sorted(m for m in sys.modules if m.startswith('grader.')))"
    done = subprocess.run(
        [sys.executable, "-c", probe],
        capture_output=True, text=True, timeout=120, check=True,
    )  # fmt: skip
    assert done.stdout.strip() == "['grader.sh', 'grader.sh.slide']"


def test_every_export_is_defined_inside_the_engine() -> None:
    for name in grader.__all__:
        value = getattr(grader, name)
        if not callable(value):
            continue  # constants: tuples, floats, paths
        assert value.__module__.startswith("grader."), f"{name} comes from {value.__module__}"


def test_the_face_is_what_the_app_uses_and_the_error_tree() -> None:
    """No name waits on the face for a user who left, and none the app needs is missing;
    the errors stay whole (a caller catches GraderError; tests/grader/test_errors.py
    holds them to the tree grader/errors.py draws)."""
    needed = _names_the_app_imports("grader")
    assert {"WorkerPool", "GradeReport", "Text"} <= needed  # the reading sees the app's imports
    values = {n: getattr(grader, n) for n in grader.__all__}
    errors = {n for n, v in values.items() if isinstance(v, type) and issubclass(v, Exception)}
    assert set(grader.__all__) == needed | errors
