"""Every shipped scene end to end: its reference passes against itself and fails against
the others, and the engine computed, loaded, sampled and drew only what the scene lists."""

from __future__ import annotations

import json
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import pytest

from grader.config import GradeConfig
from grader.engine import Engine
from grader.reference.catalog import load_scene
from grader.scenes.catalog import scene_files

ROOT = Path(__file__).resolve().parents[2]
SCENES = sorted(scene_files())
FAST = GradeConfig(images=False, strict_compiler=False)
PIXEL = "irradiance-reflection"


def source(scene_name: str, which: str = "reference_shader") -> bytes:
    scene = load_scene(scene_name)
    return scene.read_shader(getattr(scene, which)).encode("utf-8")


def reference_edit(scene_name: str, old: str, new: str) -> bytes:
    text = source(scene_name).decode()
    assert old in text
    return text.replace(old, new).encode()


def test_the_five_scenes_ship() -> None:
    assert set(SCENES) >= {
        "ggsample10", "ggsample10-template", "ambient-point",
        "irradiance-reflection", "irradiance-reflection-cube",
    }  # fmt: skip


@pytest.mark.parametrize("scene_name", SCENES)
def test_reference_passes_its_own_scene_and_fails_every_other(engine: Engine, scene_name: str) -> None:
    for shader_scene in SCENES:
        report = engine.grade(source(shader_scene), shader_scene, replace(FAST, scene=scene_name)).report
        own = shader_scene == scene_name
        assert report.passed is own, (shader_scene, report.status, report.codes)
        if own:
            assert report.score == 100.0 and report.status == "graded"
        else:
            # A shader of the other stage cannot even compile; one of the same stage is graded.
            assert report.score < 100.0


def test_template_shaders_fail_where_the_template_is_not_the_answer(engine: Engine) -> None:
    for name in ("ambient-point", PIXEL, "irradiance-reflection-cube"):
        report = engine.grade(source(name, "template_shader"), "template", replace(FAST, scene=name)).report
        assert report.status == "graded" and not report.passed


def test_homework_scene_pays_only_for_sh_irradiance(engine: Engine) -> None:
    engine.forget_references()  # count the reference's own work, not a cache hit
    engine.grade(source("ggsample10"), "answer.vert", FAST)
    touched = dict(engine.touched)
    assert touched["effect:sh_irradiance"] == 14  # ten course sets and four hidden ones
    assert {k for k in touched if k.startswith("effect:")} == {"effect:sh_irradiance"}
    for never in ("eye_positions", "view_vectors", "reflection_vectors", "model_normals",
                  "map_load", "map_samples", "irradiance_map_samples", "gbuffer:frames",
                  "capture:pixel_frames", "images:frames"):  # fmt: skip
        assert never not in touched, never
    assert not any(k.startswith("texture_") for k in touched)
    assert touched["capture:vertex_frames"] == 14  # graded frames over every vertex
    assert touched["capture:probe_frames"] == 28  # zero and 27 per-channel probes (no sh[9]: unused)


def test_reference_is_computed_once_per_scene_mesh_and_sets(engine: Engine) -> None:
    engine.forget_references()
    first = engine.grade(source("ggsample10"), "a.vert", replace(FAST, images=True))
    assert engine.touched["effect:sh_irradiance"] == 14 and "reference:cached" not in engine.touched
    again = engine.grade(source("ggsample10"), "b.vert", replace(FAST, images=True))
    # the course frames' reference is kept; the four hidden frames' are the submission's
    assert engine.touched["effect:sh_irradiance"] == 4 and engine.touched["reference:cached"] == 1
    assert again.report.passed and again.images["reference-3"] == first.images["reference-3"]
    other_seed = engine.grade(source("ggsample10"), "c.vert", replace(FAST, hidden_seed=FAST.hidden_seed + 1))
    assert engine.touched["effect:sh_irradiance"] == 4 and "reference:course" not in engine.touched
    assert other_seed.report.passed


def test_images_and_extra_angles_only_when_asked(engine: Engine) -> None:
    config = replace(FAST, images=True, extra_angles=(0.3,))
    outcome = engine.grade(source("ggsample10"), "answer.vert", config)
    # The course frames are pictured at both angles (10 + 10); the 4 hidden frames never.
    assert engine.touched["images:frames"] == 20 and "student-0" in outcome.images
    frames = outcome.report.frames
    assert [f.image_max_abs_error is None for f in frames] == [f.hidden for f in frames]
    assert len(outcome.images) == 3 * 20 and set(outcome.report.images) == set(outcome.images)
    engine.grade(source("ggsample10"), "answer.vert", replace(FAST, diagnose=False))
    assert engine.touched["capture:vertex_frames"] == 14  # no probes, no extra angles


def test_lambert_scenes_draw_no_hidden_sets_and_no_sh_probes(engine: Engine) -> None:
    engine.forget_references()
    report = engine.grade(source("ambient-point"), "a.vert", replace(FAST, scene="ambient-point")).report
    assert len(report.frames) == 10 and not any(f.hidden for f in report.frames)
    assert engine.touched["capture:vertex_frames"] == 10
    assert "sh_coefficients" not in engine.touched and "map_load" not in engine.touched
    assert engine.touched["effect:ambient"] == engine.touched["effect:lambert_point"] == 10


def test_pixel_scene_captures_pixels_only_and_samples_its_map(engine: Engine) -> None:
    engine.forget_references()
    config = replace(FAST, scene=PIXEL)
    report = engine.grade(source(PIXEL), "answer.frag", config).report
    touched = engine.touched
    assert report.passed and "capture:vertex_frames" not in touched
    assert touched["gbuffer:frames"] == 14 and touched["capture:pixel_frames"] == 14 + 2
    assert touched["map_samples"] > 100_000  # every covered pixel of every frame
    assert "irradiance_map_samples" not in touched and "model_normals" not in touched
    engine.grade(source(PIXEL), "answer.frag", replace(config, diagnose=False))
    assert touched["capture:pixel_frames"] == 14
    # the G-buffer and the reference are the student's no more than before: kept
    assert touched["reference:cached"] == 1 and "gbuffer:frames" not in touched


@pytest.mark.parametrize(
    ("edit", "codes"),
    [
        (("+ kspec * s", "+ 0.0 * s"), {"ignores_reflection"}),
        (("kdiff * (1.0 - kspec) * e", "kdiff * (1.0 - kspec) * vec3(0.9)"), {"ignores_sh"}),
        (("vec3 nn = normalize(n);", "vec3 nn = n;"), {"wrong_output"}),
        (("vec3 nn = normalize(n);", "vec3 nn = normalize(n) * sqrt(-1.0 - abs(n.x));"), {"non_finite"}),
    ],
)
def test_pixel_diagnoses(engine: Engine, edit: tuple[str, str], codes: set[str]) -> None:
    report = engine.grade(reference_edit(PIXEL, *edit), "s.frag", replace(FAST, scene=PIXEL)).report
    assert report.status == "graded" and not report.passed
    assert codes <= set(report.codes), report.codes
    assert all(d.message and d.message_ja for d in report.diagnoses)


def test_pixel_compile_and_link_errors(engine: Engine) -> None:
    broken = engine.grade(
        reference_edit(PIXEL, "float x = nn.x", "float x = nn.x^2"), "s.frag", replace(FAST, scene=PIXEL)
    )
    assert broken.report.status == "compile_error"
    renamed = engine.grade(
        reference_edit(PIXEL, "in vec3 n;", "in vec3 normal;"), "s.frag", replace(FAST, scene=PIXEL)
    )
    assert renamed.report.status in ("compile_error", "link_error") and not renamed.report.passed


def test_pixel_images_and_preview(engine: Engine) -> None:
    config = replace(FAST, scene="irradiance-reflection-cube", images=True, image_size=(160, 120))
    outcome = engine.grade(source(config.scene), "answer.frag", config)
    assert {"student-0", "reference-0", "difference-0"} <= set(outcome.images)
    assert all(f.image_max_abs_error is not None for f in outcome.report.frames)
    preview = engine.preview(source(config.scene), config, fps=2.0)
    assert preview is not None and preview[1] == "image/webp"


def test_command_line_lists_and_grades_every_scene(tmp_path: Path) -> None:
    listed = subprocess.run(
        [sys.executable, "-m", "grader", "scenes", "--json"],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=60,
    )
    rows = {row["name"]: row for row in json.loads(listed.stdout)}
    assert set(rows) == set(SCENES)
    assert [e["kind"] for e in rows[PIXEL]["effects"]] == ["blend"]
    answer = tmp_path / "answer.frag"
    answer.write_bytes(source(PIXEL))
    # A limit for a machine with every core busy: a per-pixel scene's first grade in a new
    # process ran past the default 10 s at a load of 15.
    command = ["grade", str(answer), "--scene", PIXEL, "--timeout", "100", "--json"]
    done = subprocess.run(
        [sys.executable, "-m", "grader", *command], cwd=ROOT, capture_output=True, text=True, timeout=120
    )
    assert done.returncode == 0, done.stderr
    assert json.loads(done.stdout)["passed"] is True
