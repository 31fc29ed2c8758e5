"""`grader.__all__` is the engine's one public face: it lists exactly what the package
exports, and each name is the engine's own object, importable by that name."""

from __future__ import annotations

import ast
import importlib
import subprocess
import sys
from pathlib import Path

import pytest

import grader
import grader.sh


def test_all_lists_every_public_member_once() -> None:
    assert len(set(grader.__all__)) == len(grader.__all__)
    assert set(grader.__all__) == set(grader._HOMES)  # the names load lazily from there


def test_the_type_checkers_imports_are_the_lazy_table() -> None:
    """grader/__init__.py names each export twice (for type checkers, and for loading on
    first use): the two must agree."""
    tree = ast.parse(Path(grader.__file__).read_text(encoding="utf-8"))
    checking = next(n for n in tree.body if isinstance(n, ast.If))
    imported = {
        alias.name: node.module for node in checking.body if isinstance(node, ast.ImportFrom)
        for alias in node.names
    }  # fmt: skip
    assert imported == grader._HOMES


def test_every_export_loads_from_its_home() -> None:
    for name, home in grader._HOMES.items():
        assert getattr(grader, name) is getattr(importlib.import_module(home), name)
    assert name in dir(grader)
    with pytest.raises(AttributeError):
        grader.NotAnExport  # type: ignore[attr-defined]  # noqa: B018


def test_importing_the_face_loads_no_room() -> None:
    probe = "import sys, grader; print(sorted(m for m in sys.modules if m.startswith('grader.')))"
    done = subprocess.run(
        [sys.executable, "-c", probe],
        capture_output=True, text=True, timeout=120, check=True,
    )  # fmt: skip
    assert done.stdout.strip() == "[]"


def test_sh_toolkit_all_lists_every_public_member_once() -> None:
    assert len(set(grader.sh.__all__)) == len(grader.sh.__all__)
    assert set(grader.sh.__all__) == set(grader.sh._HOMES)  # loaded lazily from there
    tree = ast.parse(Path(grader.sh.__file__).read_text(encoding="utf-8"))
    checking = next(n for n in tree.body if isinstance(n, ast.If))
    imported = {
        alias.name: node.module for node in checking.body if isinstance(node, ast.ImportFrom)
        for alias in node.names
    }  # fmt: skip
    assert imported == grader.sh._HOMES
    for name, home in grader.sh._HOMES.items():
        assert getattr(grader.sh, name) is getattr(importlib.import_module(home), name)
    assert set(grader.sh.__all__) <= set(dir(grader.sh))


def test_a_submodule_named_like_an_export_does_not_hide_it() -> None:
    """Importing grader.sh.project binds the module to grader.sh's attribute `project`,
    the function's name, the first time it is imported (in a fresh interpreter here)."""
    probe = (
        "import grader.sh, grader.sh.project as m, importlib; "
        "print(grader.sh.project is importlib.import_module('grader.sh.project').project)"
    )
    done = subprocess.run(
        [sys.executable, "-c", probe], capture_output=True, text=True, timeout=120, check=True
    )
    assert done.stdout.strip() == "True"


def test_the_slide_formula_loads_none_of_the_rest_of_the_toolkit() -> None:
    """Every grade imports grader.sh.slide; the map readers and the projection's child
    process are for project-env and the tests, not for a grade's start."""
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


def test_the_names_the_app_and_benchmarks_need_are_exported() -> None:
    needed = {
        "Engine", "WorkerPool", "PoolConfig", "GradeConfig", "GradeReport", "GradeOutcome",
        "Diagnosis", "FrameResult", "GraderError", "SceneError", "failure_report",
        "decode_shader", "RejectedSource", "load_scene", "Scene", "scene_files",
        "graded_frames", "hidden_sets", "load_coefficient_sets", "read_coefficient_file",
        "COEFFICIENT_NAMES", "coefficient_sets", "compile_shader", "PixelRenderer",
        "PixelInputs", "reference_colours", "evaluate", "unit_normals", "Effect",
    }  # fmt: skip
    assert needed <= set(grader.__all__)
