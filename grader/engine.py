"""Grade one submission: decode, compile, then run the scene's pipeline.

An `Engine` owns one OpenGL context and the GL resources of each scene and mesh it
has seen, so a warm engine grades the next submission without setting anything up
again.  Whatever goes wrong inside, `grade` returns a report.
"""

from __future__ import annotations

import hashlib
import time
import traceback
from collections import Counter
from collections.abc import Callable

import moderngl
import numpy as np
from numpy.typing import NDArray

from grader.config import GradeConfig
from grader.errors import RejectedSource, UniformError
from grader.gpu.context import create_gl_context, gl_info
from grader.gpu.renderer import ProgramArrays, SceneRenderer
from grader.meter import metering
from grader.output.images import encode_animation, to_display
from grader.pipelines.base import GradeRun, Pipeline, Timer
from grader.pipelines.hidden_sets import grades_sh
from grader.pipelines.loop_limit import LoopCheck
from grader.pipelines.per_vertex import VertexPipeline
from grader.pipelines.sets import coefficient_sets
from grader.reference.catalog import load_scene
from grader.report import Diagnosis, GradeOutcome, GradeReport
from grader.scenes.coefficients import load_coefficient_sets
from grader.scenes.frames import Frame, frame_at
from grader.scenes.mesh import Mesh, scene_mesh
from grader.scenes.model import Scene
from grader.source.compile import StrictCheck, compile_shader
from grader.source.decode import ShaderSource, decode_shader
from grader.source.endless import unproven_loops
from grader.source.loops import find_loops
from grader.text import Text

_PREVIEW_CHUNK = 20  # preview frames drawn per atlas
PREVIEW_FPS = 5.0  # the sets change every second: five frames each, yours beside the reference


def template_source(scene_name: str) -> bytes:
    """The scene's starting-point shader (or its reference, if it has no template)."""
    scene = load_scene(scene_name)
    return scene.read_shader(scene.template_shader or scene.reference_shader).encode("utf-8")


class Engine:
    def __init__(self, ctx: moderngl.Context | None = None) -> None:
        self._owns_context = ctx is None
        self.ctx = ctx or create_gl_context()
        # Told the name of each stage that ends ("decode", "compile", ...): a worker shares
        # it with the pool, so a timeout can say where the time went.
        self.stage_listener: Callable[[str], None] | None = None
        self._renderers: dict[tuple[str, str, tuple[int, int]], SceneRenderer] = {}
        self._meshes: dict[tuple[str, str], Mesh] = {}
        # What the last grade or preview computed, loaded, sampled and drawn: the proof
        # that a scene pays only for the effects it lists.
        self.touched: Counter[str] = Counter()
        # The per-pixel pipeline (G-buffer, scoring, diagnosis) is made, and imported, for
        # the first per-pixel scene: the course's homework is per-vertex (_pipeline).
        self._pipelines: dict[str, Pipeline] = {"per_vertex": VertexPipeline()}
        self._staged = False
        self._pending: Callable[[], dict[str, bytes]] | None = None
        self._reference_animations: dict[tuple[object, ...], list[NDArray[np.uint8]] | None] = {}

    @property
    def info(self) -> dict[str, str]:
        return gl_info(self.ctx)

    def renderer(self, scene: Scene, config: GradeConfig) -> SceneRenderer:
        mesh_key = (scene.name, str(config.mesh or ""))
        if mesh_key not in self._meshes:
            self._meshes[mesh_key] = scene_mesh(scene, config.mesh)
        key = (*mesh_key, config.image_size)
        if key not in self._renderers:
            kind = SceneRenderer
            if scene.grading == "per_pixel":
                from grader.gpu.gbuffer import PixelRenderer

                kind = PixelRenderer
            self._renderers[key] = kind(self.ctx, scene, self._meshes[mesh_key], config.image_size)
        return self._renderers[key]

    def _pipeline(self, grading: str) -> Pipeline:
        if grading == "per_pixel" and grading not in self._pipelines:
            from grader.pipelines.per_pixel import PixelPipeline

            self._pipelines[grading] = PixelPipeline()
        return self._pipelines[grading]

    def close(self) -> None:
        """Release every GL object the engine made (and its context, if it made that)."""
        self.forget_references()
        self._make_current()
        for renderer in self._renderers.values():
            renderer.release()
        self._renderers.clear()
        for pipeline in self._pipelines.values():
            pipeline.close()
        if self._owns_context:
            self.ctx.release()

    def _make_current(self) -> None:
        """Make the engine's context current on this thread: another engine or context in
        the process (tests, benchmarks) may have been made current since.  Only entered,
        never left: leaving moderngl's `with ctx` makes no context current at all (EGL),
        and the caller may go on using `engine.ctx`."""
        self.ctx.__enter__()  # type: ignore[no-untyped-call]

    def __enter__(self) -> Engine:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def forget_references(self) -> None:
        """Drop every cached reference (the next grade computes and counts them anew)."""
        for pipeline in self._pipelines.values():
            pipeline.forget()

    def grade(self, data: bytes, filename: str, config: GradeConfig) -> GradeOutcome:
        self.touched.clear()
        report = GradeReport(file=filename, status="internal_error", scene=config.scene)
        report.source_sha256 = hashlib.sha256(data).hexdigest()
        report.engine = {**self.info, "config": config.to_dict()}
        timer = Timer(report.timings_ms, listener=self.stage_listener)
        total_start = timer.start
        try:
            self._make_current()
            with metering(self.touched):
                outcome = self._grade(data, report, config, timer)
        except Exception as exc:
            report.status = "internal_error"
            report.diagnoses.append(_internal_error(exc))
            outcome = GradeOutcome(report)
        report.timings_ms["total"] = (time.perf_counter() - total_start) * 1000.0
        return outcome

    def preview(self, data: bytes, config: GradeConfig, fps: float = PREVIEW_FPS) -> tuple[bytes, str] | None:
        """The course program's animation of this shader over one period, beside the
        reference's, or None when the shader does not compile or link.  Only the course
        sets are shown, never hidden ones."""
        self.touched.clear()
        self._make_current()
        with metering(self.touched):
            return self._preview(data, config, fps)

    def _preview(self, data: bytes, config: GradeConfig, fps: float) -> tuple[bytes, str] | None:
        try:
            source = decode_shader(data, max_bytes=config.max_source_bytes)
        except RejectedSource:
            return None
        scene = load_scene(config.scene)
        self._stage("decode")
        compiled = compile_shader(self.ctx, source, scene)
        if compiled.program is None:
            return None
        self._stage("compile")
        program = compiled.program
        renderer = self.renderer(scene, config)
        arrays = renderer.vertex_arrays(program)
        try:
            return self._animation(scene, config, renderer, program, arrays, fps)
        except UniformError:
            return None
        finally:
            arrays.release()
            program.release()

    def _stage(self, name: str) -> None:
        if self.stage_listener is not None:
            self.stage_listener(name)

    def grade_staged(self, data: bytes, filename: str, config: GradeConfig) -> GradeOutcome:
        """`grade`, verdict first: with `config.images` the report comes back without its
        pictures, and the captured values wait here with the cached reference until
        `draw_pending` draws the frames' pictures from them (no second capture)."""
        self._pending = None
        self._staged = True
        try:
            return self.grade(data, filename, config)
        finally:
            self._staged = False

    def draw_pending(self) -> dict[str, bytes]:
        """The last staged grade's frame pictures (PNG by name), from the values its
        capture kept; {} when it kept none (it did not compile, or drew them already)."""
        draw, self._pending = self._pending, None
        if draw is None:
            return {}
        self._make_current()
        with metering(self.touched):
            return draw()

    def _animation(
        self,
        scene: Scene,
        config: GradeConfig,
        renderer: SceneRenderer,
        program: moderngl.Program,
        arrays: ProgramArrays,
        fps: float,
    ) -> tuple[bytes, str]:
        """The student's animation, each frame beside the reference's (one image)."""
        sets = load_coefficient_sets(scene.folder / scene.coefficients)
        count = round(scene.animation.period_s * fps)
        frames = [frame_at(scene, i / fps, sets, config.image_size) for i in range(count)]
        pictures: list[NDArray[np.uint8]] = []
        for start in range(0, count, _PREVIEW_CHUNK):
            images = renderer.draw_images(program, arrays, frames[start : start + _PREVIEW_CHUNK])
            pictures += [to_display(image) for image in images]
        reference = self._reference_animation(scene, renderer, frames, fps)
        if reference is not None:
            pictures = [np.hstack([own, ref]) for own, ref in zip(pictures, reference, strict=True)]
        return encode_animation(pictures, round(1000 / fps))

    def _reference_animation(
        self, scene: Scene, renderer: SceneRenderer, frames: list[Frame], fps: float
    ) -> list[NDArray[np.uint8]] | None:
        """The scene's reference shader over the same frames, drawn once per renderer."""
        key = (id(renderer), fps, len(frames))
        if key in self._reference_animations:
            return self._reference_animations[key]
        made: list[NDArray[np.uint8]] | None = None
        text = scene.read_shader(scene.reference_shader).encode("utf-8")
        source = decode_shader(text, max_bytes=len(text) + 1)
        compiled = compile_shader(self.ctx, source, scene)
        if compiled.program is not None:
            arrays = renderer.vertex_arrays(compiled.program)
            try:
                made = []
                for start in range(0, len(frames), _PREVIEW_CHUNK):
                    chunk = frames[start : start + _PREVIEW_CHUNK]
                    made += [to_display(i) for i in renderer.draw_images(compiled.program, arrays, chunk)]
            except UniformError:
                made = None
            finally:
                arrays.release()
                compiled.program.release()
        self._reference_animations[key] = made
        return made

    def _grade(self, data: bytes, report: GradeReport, config: GradeConfig, timer: Timer) -> GradeOutcome:
        try:
            source = decode_shader(data, max_bytes=config.max_source_bytes)
        except RejectedSource as rejected:
            report.status = "rejected"
            report.diagnoses.append(Diagnosis.of("rejected", "error", rejected.message))
            return GradeOutcome(report)
        report.diagnoses += [Diagnosis.of("source_warning", "warning", w) for w in source.warnings]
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
            if compiled.status == "timeout":  # a loop before the output never ends
                report.status = "timeout"
            if compiled.status in (
                "output_not_written",
                "timeout",
            ):  # it runs: the error names its expression
                from grader.diagnosis.pointers import Pointers
                from grader.diagnosis.program import name_expressions

                report.diagnoses = name_expressions(
                    report.diagnoses, Pointers(source.text, output=scene.output)
                )
            return GradeOutcome(report)
        program = compiled.program
        renderer = self.renderer(scene, config)
        probing = config.diagnose and grades_sh(scene) and scene.grading == "per_vertex"
        arrays = renderer.vertex_arrays(program, probes=probing)
        try:
            sets = coefficient_sets(scene, config, report.source_sha256)
            loops = _loop_check(source) if compiled.loop_sentinel else None
            run = GradeRun(
                program, arrays, renderer, scene, sets, report, config, timer, source.text,
                loops, output_skip=compiled.output_skip, defer_pictures=self._staged,
                compiler_text=source.compiler_text(),
            )  # fmt: skip
            outcome = self._pipeline(scene.grading).run(run)
            if strict:
                report.diagnoses += strict.warnings()
                timer("strict_compiler")
            if self._staged and report.status == "graded":
                self._pending = run.pending
            return outcome
        except UniformError as exc:
            report.status = "link_error"
            report.diagnoses.append(_uniform_mismatch(exc, source.text))
            return GradeOutcome(report)
        finally:
            if strict:
                strict.cancel()
            arrays.release()
            program.release()


def _loop_check(source: ShaderSource) -> LoopCheck:
    text = source.compiler_text()
    return LoopCheck(text, find_loops(source.text), tuple(unproven_loops(text)))


def _internal_error(exc: Exception) -> Diagnosis:
    said = Text(
        "The grader failed on this submission. This is not your mistake: tell "
        f"your instructor. ({type(exc).__name__}: {exc})",
        "採点プログラムがこの提出で失敗しました。あなたの誤りではありません。"
        f"教員に知らせてください。({type(exc).__name__}: {exc})",
    )
    return Diagnosis.of("internal_error", "error", said, detail={"traceback": traceback.format_exc(limit=8)})


def _uniform_mismatch(exc: UniformError, text: str) -> Diagnosis:
    from grader.source.declarations import uniform_error_at  # an upload that failed only

    placed = uniform_error_at(str(exc), text)
    if placed is not None:
        return placed
    said = Text(
        f"A uniform does not have the type the program feeds ({exc}). Keep the "
        "template's declarations: mat4 mw, mc, mg and vec3 sh[10].",
        f"uniform の型がプログラムの与えるものと違います ({exc})。テンプレートの宣言 "
        "(mat4 mw, mc, mg と vec3 sh[10]) のままにしてください。",
    )
    return Diagnosis.of("link_error", "error", said)
