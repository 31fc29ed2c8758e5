"""`grader.__all__` is the engine's one public face: it lists exactly what the package
exports, and each name is the engine's own object, importable by that name."""

from __future__ import annotations

import types

import grader
import grader.sh


def _public(module: types.ModuleType) -> list[str]:
    return sorted(
        name
        for name, value in vars(module).items()
        if not name.startswith("_") and not isinstance(value, types.ModuleType)
    )


def test_all_lists_every_public_member_once() -> None:
    assert len(set(grader.__all__)) == len(grader.__all__)
    assert sorted(grader.__all__) == _public(grader)


def test_sh_toolkit_all_lists_every_public_member_once() -> None:
    assert len(set(grader.sh.__all__)) == len(grader.sh.__all__)
    assert sorted(grader.sh.__all__) == _public(grader.sh)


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
