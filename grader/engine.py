"""Grade one submission: decode, compile, capture, compare, diagnose, draw.

An `Engine` owns one OpenGL context and the GL resources of each scene and mesh it
has seen, so a warm engine grades the next submission without setting anything up
again.  Whatever goes wrong inside, `grade` returns a report.
"""

from __future__ import annotations

import hashlib
import time
import traceback
from collections import Counter, OrderedDict
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field, replace
from pathlib import Path

import moderngl
import numpy as np
from numpy.typing import NDArray

from grader.capture import Captured, ProgramArrays, SceneRenderer, UniformError
from grader.coefficients import CoefficientSet, hidden_sets, load_coefficient_sets
from grader.compile import StrictCheck, compile_shader
from grader.config import GradeConfig
from grader.diagnosis import Evidence, diagnose
from grader.effects import VertexInputs, lambert_point, reference_colours, scene_needs
from grader.errors import GraderError
from grader.frames import Frame, frame_at, graded_frames, make_frame
from grader.gl import create_gl_context, gl_info
from grader.images import channel_max, difference_map, encode_animation, encode_png, to_display
from grader.loop_limit import busiest_loop_line, cut_vertices, find_loops, loop_limit_diagnosis
from grader.mesh import Mesh, blob, icosphere, load_obj
from grader.pixel_capture import PixelRenderer
from grader.pixel_grading import PixelExpected, grade_pixels
from grader.reference import slide_irradiance
from grader.report import Diagnosis, FrameResult, GradeOutcome, GradeReport
from grader.scene import Effect, Scene, load_scene
from grader.scoring import rubric_score, score_frames, submission_passed
from grader.source import RejectedSource, ShaderSource, decode_shader

Array = NDArray[np.float64]
_PREVIEW_CHUNK = 20  # preview frames drawn per atlas


def template_source(scene_name: str) -> bytes:
    """The scene's starting-point shader (or its reference, if it has no template)."""
    scene = load_scene(scene_name)
    return scene.read_shader(scene.template_shader or scene.reference_shader).encode("utf-8")


_EXPECTED_CACHE = 8  # reference entries kept per engine (about 15 MB each with images)


@dataclass(eq=False)
class ExpectedFrames:
    """What a correct shader produces for one scene, mesh and list of sets."""

    frames: list[Frame]
    inputs: list[VertexInputs]
    colours: Array  # (frames, vertices, 3)
    clip: Array  # (frames, vertices, 4)
    images: list[NDArray[np.float32]] | None = None  # drawn on first use
    pngs: dict[int, bytes] = field(default_factory=dict)


@dataclass
class _Timer:
    timings: dict[str, float]
    start: float = 0.0

    def __call__(self, stage: str) -> None:
        now = time.perf_counter()
        self.timings[stage] = self.timings.get(stage, 0.0) + (now - self.start) * 1000.0
        self.start = now


def scene_mesh(scene: Scene, override: Path | None = None) -> Mesh:
    if override is not None:
        return load_obj(override)
    spec = scene.mesh
    if spec.kind == "sphere":
        return icosphere(spec.subdivisions, spec.radius)
    if spec.kind == "blob":
        return blob(spec.subdivisions, spec.radius, spec.bumpiness)
    if spec.path is None:
        raise GraderError(f"scene {scene.name}: an obj mesh needs a path")
    return load_obj(scene.folder / spec.path)


def grades_sh(scene: Scene) -> bool:
    """Whether any effect reads the SH coefficients: only then do hidden sets and the
    coefficient probes tell anything, so only then are they drawn."""
    return "sh_coefficients" in scene_needs(scene)


def coefficient_sets(scene: Scene, config: GradeConfig) -> tuple[CoefficientSet, ...]:
    """The sets a grade uses: the course's, the instructor's extra ones, then hidden ones."""
    course = load_coefficient_sets(scene.folder / scene.coefficients)
    extra = tuple(
        CoefficientSet(name, np.array(values, dtype=np.float64)) for name, values in config.extra_sets
    )
    hidden = hidden_sets(config.hidden_sets, config.hidden_seed) if grades_sh(scene) else ()
    return course + extra + hidden


class Engine:
    def __init__(self, ctx: moderngl.Context | None = None) -> None:
        self.ctx = ctx or create_gl_context()
        self._renderers: dict[tuple[str, str, tuple[int, int]], SceneRenderer] = {}
        self._meshes: dict[tuple[str, str], Mesh] = {}
        # What the last grade or preview computed, loaded, sampled and drawn: the proof
        # that a scene pays only for the effects it lists.
        self.touched: Counter[str] = Counter()
        self._expected: OrderedDict[tuple[object, ...], ExpectedFrames] = OrderedDict()
        self._pixels: OrderedDict[tuple[object, ...], PixelExpected] = OrderedDict()
        self._threads = ThreadPoolExecutor(max_workers=2, thread_name_prefix="grader-images")
        self._captured_extra: tuple[NDArray[np.float32] | None, list[Frame]] = (None, [])

    @property
    def info(self) -> dict[str, str]:
        return gl_info(self.ctx)

    def renderer(self, scene: Scene, config: GradeConfig) -> SceneRenderer:
        mesh_key = (scene.name, str(config.mesh or ""))
        if mesh_key not in self._meshes:
            self._meshes[mesh_key] = scene_mesh(scene, config.mesh)
        key = (*mesh_key, config.image_size)
        if key not in self._renderers:
            kind = PixelRenderer if scene.grading == "per_pixel" else SceneRenderer
            self._renderers[key] = kind(
                self.ctx, scene, self._meshes[mesh_key], config.image_size, self.touched
            )
        return self._renderers[key]

    def grade(self, data: bytes, filename: str, config: GradeConfig) -> GradeOutcome:
        self.touched.clear()
        report = GradeReport(file=filename, status="internal_error", scene=config.scene)
        report.source_sha256 = hashlib.sha256(data).hexdigest()
        report.engine = {**self.info, "config": config.to_dict()}
        timer = _Timer(report.timings_ms, time.perf_counter())
        total_start = timer.start
        try:
            outcome = self._grade(data, report, config, timer)
        except Exception as exc:
            report.status = "internal_error"
            report.diagnoses.append(
                Diagnosis(
                    "internal_error", "error",
                    "The grader failed on this submission. This is not your mistake: tell "
                    f"your instructor. ({type(exc).__name__}: {exc})",
                    "採点プログラムがこの提出で失敗しました。あなたの誤りではありません。"
                    f"教員に知らせてください。({type(exc).__name__}: {exc})",
                    detail={"traceback": traceback.format_exc(limit=8)},
                )
            )  # fmt: skip
            outcome = GradeOutcome(report)
        report.timings_ms["total"] = (time.perf_counter() - total_start) * 1000.0
        return outcome

    def preview(self, data: bytes, config: GradeConfig, fps: float = 10.0) -> tuple[bytes, str] | None:
        """The course program's animation of this shader over one period, or None when the
        shader does not compile or link.  Only the course sets are shown, never hidden ones."""
        self.touched.clear()
        try:
            source = decode_shader(data, max_bytes=config.max_source_bytes)
        except RejectedSource:
            return None
        scene = load_scene(config.scene)
        compiled = compile_shader(self.ctx, source, scene)
        if compiled.program is None:
            return None
        program = compiled.program
        renderer = self.renderer(scene, config)
        arrays = renderer.vertex_arrays(program)
        try:
            sets = load_coefficient_sets(scene.folder / scene.coefficients)
            count = round(scene.animation.period_s * fps)
            frames = [frame_at(scene, i / fps, sets, config.image_size) for i in range(count)]
            pictures: list[NDArray[np.uint8]] = []
            for start in range(0, count, _PREVIEW_CHUNK):
                images = renderer.draw_images(program, arrays, frames[start : start + _PREVIEW_CHUNK])
                pictures += [to_display(image) for image in images]
            return encode_animation(pictures, round(1000 / fps))
        except UniformError:
            return None
        finally:
            arrays.release()
            program.release()

    def _grade(self, data: bytes, report: GradeReport, config: GradeConfig, timer: _Timer) -> GradeOutcome:
        try:
            source = decode_shader(data, max_bytes=config.max_source_bytes)
        except RejectedSource as rejected:
            report.status = "rejected"
            m = rejected.message
            report.diagnoses.append(Diagnosis("rejected", "error", m.en, m.ja, line=m.line))
            return GradeOutcome(report)
        report.diagnoses += [
            Diagnosis("source_warning", "warning", w.en, w.ja, line=w.line) for w in source.warnings
        ]
        scene = load_scene(config.scene)
        timer("decode")
        strict = StrictCheck(source, scene.student_stage) if config.strict_compiler else None
        compiled = compile_shader(self.ctx, source, scene)
        report.compiler_log = compiled.log
        report.diagnoses += compiled.diagnoses
        timer("compile")
        if compiled.status != "ok" or compiled.program is None:
            if strict:
                strict.cancel()
            report.status = "compile_error" if compiled.status == "compile_error" else "link_error"
            if compiled.status == "output_not_written":  # the program runs: a graded failure
                report.status = "graded"
            return GradeOutcome(report)
        program = compiled.program
        renderer = self.renderer(scene, config)
        arrays = renderer.vertex_arrays(program)
        try:
            outcome = self._run(
                program, arrays, renderer, scene, report, config, timer, compiled.loop_sentinel
            )
            if compiled.loop_sentinel:
                self._check_loops(source, renderer, scene, outcome, config)
            if strict:
                report.diagnoses += strict.warnings()
                timer("strict_compiler")
            return outcome
        except UniformError as exc:
            report.status = "link_error"
            report.diagnoses.append(
                Diagnosis(
                    "link_error", "error",
                    f"A uniform does not have the type the program feeds ({exc}). Keep the "
                    "template's declarations: mat4 mw, mc, mg and vec3 sh[10].",
                    f"uniform の型がプログラムの与えるものと違います ({exc})。テンプレートの宣言 "
                    "(mat4 mw, mc, mg と vec3 sh[10]) のままにしてください。",
                )
            )  # fmt: skip
            return GradeOutcome(report)
        finally:
            if strict:
                strict.cancel()
            arrays.release()
            program.release()

    def _run(
        self,
        program: moderngl.Program,
        arrays: ProgramArrays,
        renderer: SceneRenderer,
        scene: Scene,
        report: GradeReport,
        config: GradeConfig,
        timer: _Timer,
        loop_sentinel: bool = False,
    ) -> GradeOutcome:
        sets = coefficient_sets(scene, config)
        if isinstance(renderer, PixelRenderer):
            return grade_pixels(
                program, arrays, renderer, scene, sets, report, config, timer, self.touched, self._pixels
            )
        expected = self._reference(renderer, scene, sets, config)
        frames, inputs, reference, clip = expected.frames, expected.inputs, expected.colours, expected.clip
        probes = (
            _probe_frames(scene, sets, frames[0].angle, config, program)
            if config.diagnose and grades_sh(scene)
            else []
        )
        timer("reference")
        captured = renderer.capture(program, frames + probes, arrays, extra=1 if loop_sentinel else 0)
        self.touched["capture:vertex_frames"] += len(frames) + len(probes)
        self._captured_extra = (captured.extra, frames)
        timer("capture")
        results = score_frames(frames, captured.outputs, captured.positions, reference, clip, config)
        report.frames = results
        report.passed = submission_passed(results, config.position_tolerance)
        report.score = rubric_score(results, config.rubric, config.position_tolerance)
        report.status = "graded"
        timer("scoring")
        if config.diagnose:
            evidence = self._evidence(scene, sets, probes, captured, reference, inputs, results, config)
            report.diagnoses += diagnose(evidence)
            timer("diagnosis")
        images: dict[str, bytes] = {}
        if config.images:
            images = self._images(renderer, expected, captured, report, config)
            self.touched["images:frames"] += len(frames)
            timer("images")
        return GradeOutcome(report, images)

    def _check_loops(
        self,
        source: ShaderSource,
        renderer: SceneRenderer,
        scene: Scene,
        outcome: GradeOutcome,
        config: GradeConfig,
    ) -> None:
        """A graded shader whose loops ran into the driver's cap fails with `loop_limit`:
        its result is not what it computes, and on a GPU it may hang (grader.loop_limit)."""
        extra, frames = self._captured_extra
        vertices, cut_frames, first = cut_vertices(extra, len(frames))
        if first is None:
            return
        loops = find_loops(source.text)
        line = busiest_loop_line(self.ctx, renderer, scene, source.compiler_text(), loops, frames[first])
        report = outcome.report
        report.status, report.passed, report.score = "timeout", False, 0.0
        report.diagnoses.insert(0, loop_limit_diagnosis(loops, line, vertices, cut_frames))

    def _reference(
        self, renderer: SceneRenderer, scene: Scene, sets: tuple[CoefficientSet, ...], config: GradeConfig
    ) -> ExpectedFrames:
        """The graded frames and their reference, computed once per scene, mesh and sets.

        None of it depends on the student: each later grade with the same settings
        reuses the frames, the float64 reference, and (once drawn) its images.
        """
        # A renderer is one scene, mesh and image size, and lives as long as the engine.
        key = (id(renderer), config.extra_angles, tuple((s.name, s.coefficients.tobytes()) for s in sets))
        cached = self._expected.get(key)
        if cached is not None:
            self._expected.move_to_end(key)
            self.touched["reference:cached"] += 1
            return cached
        frames = graded_frames(scene, sets, config.extra_angles, config.image_size)
        inputs = [VertexInputs(renderer.mesh, f, self.touched) for f in frames]
        made = ExpectedFrames(
            frames=frames,
            inputs=inputs,
            colours=np.stack([reference_colours(scene, i) for i in inputs]),
            clip=np.stack([i.clip_positions for i in inputs]),
        )
        self._expected[key] = made
        while len(self._expected) > _EXPECTED_CACHE:
            self._expected.popitem(last=False)
        return made

    def forget_references(self) -> None:
        """Drop every cached reference (the next grade computes and counts them anew)."""
        self._expected.clear()
        self._pixels.clear()

    def _evidence(
        self,
        scene: Scene,
        sets: tuple[CoefficientSet, ...],
        probes: list[Frame],
        captured: Captured,
        reference: Array,
        inputs: list[VertexInputs],
        results: list[FrameResult],
        config: GradeConfig,
    ) -> Evidence:
        graded = len(inputs)
        outputs = captured.outputs[:graded].astype(np.float64)
        probe_out = captured.outputs[graded:].astype(np.float64)
        kdiff = np.asarray(scene.material.kdiff, dtype=np.float64)
        alternatives: dict[str, Array] = {}
        # Mistake models cost inputs no listed effect reads: only a failing shader pays.
        failing = any(not r.passed and r.max_abs_error > config.tolerance for r in results)
        if failing and any(e.kind == "sh_irradiance" for e in scene.effects):
            template = Effect(kind="lambert_point")
            lambert = np.stack([lambert_point(scene, template, i) for i in inputs])
            alternatives["template_unchanged"] = lambert
            alternatives["point_light_term"] = reference * (lambert / kdiff)  # times max(n·l, 0)·ldiff
            alternatives["clamped"] = np.maximum(reference, 0.0)
            alternatives["normal_space"] = np.stack(
                [kdiff * slide_irradiance(i.model_normals, i.frame.coefficients) for i in inputs]
            )
        probe_normals = None
        if failing and probes:
            probe_normals = VertexInputs(inputs[0].mesh, probes[0], self.touched).eye_normals
        pasted = {}
        if probe_normals is not None:
            pasted = {
                s.name: kdiff * slide_irradiance(probe_normals, s.coefficients) for s in sets if not s.hidden
            }
        return Evidence(
            results=results,
            outputs=outputs,
            reference=reference,
            alternatives=alternatives,
            probe_normals=probe_normals,
            probe_zero=probe_out[0] if probes else None,
            probe_units=probe_out[1:10] if probes else None,
            probe_sh9=probe_out[10] if len(probes) > 10 else None,
            kdiff=kdiff,
            tolerance=config.tolerance,
            position_tolerance=config.position_tolerance,
            pasted_candidates=pasted,
        )

    def _images(
        self,
        renderer: SceneRenderer,
        expected: ExpectedFrames,
        captured: Captured,
        report: GradeReport,
        config: GradeConfig,
    ) -> dict[str, bytes]:
        """Images of every frame, scored; only the course frames' images are shown."""
        frames = expected.frames
        count = len(frames)
        if expected.images is None:
            tiles = renderer.draw_vertex_colours(
                np.concatenate([captured.positions[:count], expected.clip]),
                np.concatenate([captured.outputs[:count], expected.colours]),
            )
            expected.images = [np.ascontiguousarray(t) for t in tiles[count:]]
            students = tiles[:count]
        else:
            students = renderer.draw_vertex_colours(captured.positions[:count], captured.outputs[:count])
        references = expected.images

        def pictures(k: int) -> tuple[float | None, dict[str, bytes]]:
            error = channel_max(np.abs(students[k] - references[k]))
            finite = error[np.isfinite(error)]
            largest = float(finite.max()) if finite.size else None
            if frames[k].hidden:
                return largest, {}
            if k not in expected.pngs:
                expected.pngs[k] = encode_png(to_display(references[k]))
            return largest, {
                f"student-{k}": encode_png(to_display(students[k])),
                f"reference-{k}": expected.pngs[k],
                f"difference-{k}": encode_png(difference_map(error, config.tolerance)),
            }

        # numpy and zlib release the GIL: the frames' pictures are made on two threads.
        images: dict[str, bytes] = {}
        for k, (largest, made) in enumerate(self._threads.map(pictures, range(count))):
            report.frames[k] = replace(report.frames[k], image_max_abs_error=largest)
            images.update(made)
        report.images = sorted(images)
        return images


def _probe_frames(
    scene: Scene,
    sets: tuple[CoefficientSet, ...],
    angle: float,
    config: GradeConfig,
    program: moderngl.Program,
) -> list[Frame]:
    """Frames for the diagnosis, at the first graded frame's angle: all coefficients 0,
    each sh[j] = 1 alone, then sh[9] alone."""
    length = max(scene.sh_uniform_length, 9)
    shs = [np.zeros((length, 3))]
    for j in range(9):
        sh = np.zeros((length, 3))
        sh[j] = 1.0
        shs.append(sh)
    uniform = program.get("sh", None)
    active = uniform.array_length if isinstance(uniform, moderngl.Uniform) else 0
    if length > 9 and active > 9:
        sh = np.zeros((length, 3))
        sh[9] = (0.7, -0.4, 0.9)
        shs.append(sh)
    return [make_frame(scene, sets, 0, angle, config.image_size, sh_override=sh) for sh in shs]
