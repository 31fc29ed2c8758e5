"""Run the mutant schema and move a failing grade's main line to where an edit repairs it.

One compile and link of the schema (`grader.repair.schema`), then, for each of a few
graded frames (distinct coefficient sets), one instanced transform-feedback draw over a
subset of the probe vertices: instance 0 is the student's program, instance K mutant K.
Each mutant's output is compared with the float64 reference the grade already holds.  A
mutant repairs when it passes the grading tolerance on the sample, or leaves at most
`REPAIRED` of the original's RMS error.  The main diagnosis's line moves only when no
repairing mutant is on it; its code and message, and the verdict, never change."""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any

import moderngl
import numpy as np
from numpy.typing import NDArray

from grader.diagnosis.program_signs import NEGATED_AXES
from grader.errors import LinkFailed
from grader.gpu.context import link_program
from grader.gpu.renderer import SceneRenderer
from grader.meter import count
from grader.repair.flow import Flow, flow_of, same_chain
from grader.repair.schema import Mutant, Schema, build_schema
from grader.repair.sites import mutation_sites, testable_lines
from grader.report import Diagnosis
from grader.scenes.frames import Frame

Array = NDArray[np.float64]
REPAIRED = 0.1  # a mutant leaving at most this share of the RMS error repairs
MAX_MUTANTS = 1500  # a program with more edits than this is not tried
SAMPLE_EVERY = 4  # every 4th probe vertex (64 of the default mesh's 256)
SAMPLE_SETS = 3  # at most this many coefficient sets
WORST = 32  # and the vertices where the student's output is furthest from the reference
RESCALED = 1e-4  # an output within this (relative) of the student's times a constant is rescaled
FAITHFUL = 1e-5  # instance 0 must give the graded values within this (absolute, plus relative)


@dataclass(frozen=True)
class Tried:
    mutant: Mutant
    residual: float  # RMS error left, as a share of the original's
    passes: bool  # within the grading tolerance on every sampled value
    written: str  # the expression the edit is in
    rescales: bool = False  # its output is the student's times a constant: proves no line


@dataclass(frozen=True)
class Sample:
    """What the schema's outputs are compared with: graded frames and vertices."""

    frames: list[Frame]
    vertices: NDArray[np.int64]  # mesh indices
    reference: Array  # (frames, vertices, 3)
    graded: NDArray[np.floating]  # (frames, vertices, 3): the student's captured output


def choose_sample(
    frames: list[Frame], probe_indices: NDArray[np.int64], reference: Array, graded: NDArray[np.floating]
) -> Sample:
    """Up to `SAMPLE_SETS` frames of distinct coefficient sets, those that fail most
    first, on every `SAMPLE_EVERY`-th probe vertex and the `WORST` vertices that fail
    most there (a mistake seen on part of the sphere only is in the sample)."""
    error = np.abs(graded.astype(np.float64) - reference)
    error = np.where(np.isfinite(error), error, np.inf).max(axis=2)  # (frames, vertices)
    picked: list[int] = []
    for k in np.argsort(-error.max(axis=1), kind="stable"):
        if frames[int(k)].set_index not in {frames[j].set_index for j in picked}:
            picked.append(int(k))
    picked = picked[:SAMPLE_SETS]
    worst = np.argsort(-error[picked].max(axis=0), kind="stable")[:WORST]
    vertices = np.unique(np.concatenate([np.asarray(probe_indices[::SAMPLE_EVERY]), worst])).astype(np.int64)
    return Sample(
        [frames[k] for k in picked],
        vertices,
        np.stack([reference[k][vertices] for k in picked]),
        np.stack([graded[k][vertices] for k in picked]),
    )


def run_schema(renderer: SceneRenderer, schema: Schema, sample: Sample) -> NDArray[np.float32] | None:
    """(1 + mutants, frames, vertices, 3): every instance's output; None when the schema
    does not link (an edit the sites could not type)."""
    scene = renderer.scene
    shaders = {name: scene.read_shader(path) for name, path in scene.fixed_shaders.items()}
    shaders[scene.student_stage] = schema.text
    try:
        program = link_program(renderer.ctx, shaders, (scene.output, "gl_Position"))
    except LinkFailed:
        return None
    ctx = renderer.ctx
    instances, m = len(schema.mutants) + 1, len(sample.vertices)
    index = ctx.buffer(sample.vertices.astype("u4").tobytes())
    content = [
        (b, "3f", n) for b, n in ((renderer.positions, "pv"), (renderer.normals, "nv")) if n in program
    ]
    array = ctx.vertex_array(program, content, index_buffer=index)
    out = ctx.buffer(reserve=instances * m * 7 * 4)
    try:
        made = []
        for frame in sample.frames:
            renderer.set_uniforms(program, frame)
            array.transform(out, mode=moderngl.POINTS, vertices=m, instances=instances)
            data = np.frombuffer(out.read(), dtype=np.float32).reshape(instances, m, 7)
            made.append(data[:, :, :3].copy())
        return np.stack(made, axis=1)
    finally:
        for resource in (array, out, index, program):
            resource.release()


def judge(
    outputs: NDArray[np.float32], sample: Sample, schema: Schema, tolerance: float
) -> list[Tried] | None:
    """The mutants that repair, best first; None when instance 0 is not the graded program."""
    values = outputs.astype(np.float64)
    graded = sample.graded.astype(np.float64)
    if not np.allclose(values[0], graded, atol=FAITHFUL, rtol=FAITHFUL, equal_nan=True):
        return None
    error = values - sample.reference[None]
    finite: NDArray[np.bool_] = np.asarray(np.isfinite(error).all(axis=(1, 2, 3)))
    rms = np.sqrt(np.mean(np.where(np.isfinite(error), error, 0.0) ** 2, axis=(1, 2, 3)))
    worst = np.max(np.abs(np.where(np.isfinite(error), error, np.inf)), axis=(1, 2, 3))
    if not finite[0] or worst[0] <= tolerance:
        return None  # the sample does not show the failure: nothing to repair on it
    sites = {m.number: m for m in schema.mutants}
    scaled = _rescaled(values)
    tried = [
        Tried(sites[k], float(rms[k] / rms[0]), bool(worst[k] <= tolerance), sites[k].written)
        for k in range(1, len(rms))
        if finite[k] and (worst[k] <= tolerance or rms[k] <= REPAIRED * rms[0])
    ]
    tried = [replace(t, rescales=bool(scaled[t.mutant.number])) for t in tried]
    return sorted(tried, key=lambda t: (not t.passes, t.residual, t.mutant.line))


def _rescaled(values: Array) -> NDArray[np.bool_]:
    """Per instance: whether its output is instance 0's times one constant other than 1
    (kdiff doubled where the sum lacks a 2: any factor of the product could be edited so,
    and the reader's code already says the scale is wrong)."""
    flat = np.where(np.isfinite(values), values, 0.0).reshape(len(values), -1)
    base = flat[0]
    norm = float(base @ base)
    if norm <= 0.0:
        return np.zeros(len(values), dtype=bool)
    factor = flat @ base / norm
    left = np.sqrt(np.sum((flat - factor[:, None] * base[None]) ** 2, axis=1) / norm)
    return np.asarray((left <= RESCALED) & (np.abs(factor - 1.0) > RESCALED))


def _along(flow: Flow, reader: int, tried: Tried) -> bool:
    edit = tried.mutant.edit
    return same_chain(flow, reader, tried.mutant.line, edit.replaced, edit.text if edit.replaced else "")


def _read_once(flow: Flow, tried: Tried) -> bool:
    """Whether the edit gives a new value to a definition that is one literal (`k2 =
    0.511664` made 1.023328), or exchanges two such values, whose names are each read
    on one line only: an edit there is the same as one where they are read
    (`band1(n, k2)` lacking `2.0 *`, `k5 * sh[0] - k4 * sh[6]`), and says no more."""
    defined = [n for n in tried.mutant.edit.defines.split(",") if n]
    return bool(defined) and all(sum(1 for names in flow.read.values() if n in names) <= 2 for n in defined)


def relocate(
    main: Diagnosis, repairs: list[Tried], tried_lines: set[int], flow: Flow | None = None
) -> Diagnosis | None:
    """The main diagnosis on the line a repair proves, or None where it stays: no
    mutant repairs, one repairs on its own line, or its line is not among `tried_lines`
    (a definition the schema never edits, a global or `const` one, a macro: the repair
    has not tested it), or every passing edit only moves along the reader's own
    definition-use chain (`grader.repair.flow`)."""
    unread = main.line is None  # the reader found no line: one proven line is said
    if not repairs or (main.line not in tried_lines and not unread):
        return None
    if any(t.mutant.line == main.line for t in repairs):
        return None
    # Only an edit that passes moves the line: one that leaves 10 % of the error proves
    # little where the error is dominated by a few vertices (kdiff made 0 "repairs" a
    # normal infinite along z), but it still confirms the reader's line above.
    best = [t for t in repairs if t.passes and not t.rescales]
    if flow is not None and not unread:
        reader = main.line or 0
        best = [t for t in best if not _along(flow, reader, t) and not _read_once(flow, t)]
    named = [t for t in best if t.mutant.line in main.lines]
    if not best or (unread and not named and len({t.mutant.line for t in best}) > 1):
        return None
    # Several lines proven: the one nearest the line the measurement pointed at.
    near = sorted(best, key=lambda t: (abs(t.mutant.line - (main.line or 0)), t.residual, t.mutant.line))
    chosen = (named or near)[0]
    line = chosen.mutant.line
    expressions: list[dict[str, Any]] = [{"line": line, "text": " ".join(chosen.written.split())}]
    expressions += [e for e in main.detail.get("expressions", []) if int(e["line"]) != line]
    repair = {
        "line": line,
        "edit": chosen.mutant.edit.said,
        "residual": round(chosen.residual, 6),
        "passes": chosen.passes,
        "moved_from": main.line,
    }
    lines = (line, *(n for n in main.lines if n != line))
    return replace(
        main, line=line, lines=lines, detail={**main.detail, "expressions": expressions, "repair": repair}
    )


# The codes whose line is about the colour the program computes (the ones a repair can prove).
# An output function (`clamped`, `nonlinear`) or an added term (`extra_term`) is repaired
# by deleting it, which no edit here does: an edit that "repairs" one (a light vector made
# zero) is degenerate, so those codes keep the reader's line.
REPAIRED_CODES = frozenset({
    "scale", "term_mismatch", "normal_space", "channel_mismatch", "normal_vector", "wrong_output",
})  # fmt: skip


def _sign_of_band1(main: Diagnosis) -> bool:
    """True for a finding the numbers cannot tell from the normal negated (band 1's sign)."""
    return main.detail.get("kind") == "band1_sign" or main.detail.get("axes") == NEGATED_AXES


def located_by_repair(
    diagnoses: list[Diagnosis], renderer: SceneRenderer, text: str, sample: Sample, tolerance: float
) -> list[Diagnosis]:
    """A failing grade's diagnoses, the main one on the line a repair proves where the
    reader's line holds none (see the module)."""
    main_at = next((i for i, d in enumerate(diagnoses) if d.severity == "error"), None)
    if main_at is None or diagnoses[main_at].code not in REPAIRED_CODES:
        return diagnoses
    outputs, schema = None, None
    for names in (True, False):  # a schema that does not link is tried once without names
        schema = build_schema(text, mutation_sites(text, names), MAX_MUTANTS)
        outputs = run_schema(renderer, schema, sample) if schema is not None else None
        if outputs is not None:
            break
    if outputs is None or schema is None:
        return diagnoses
    count("repair:mutants", len(schema.mutants))
    repairs = judge(outputs, sample, schema, tolerance) if outputs is not None else None
    if repairs and _sign_of_band1(diagnoses[main_at]):
        # Band 1 negated is the formula at -n: negating the normal "repairs" it as well as
        # the minus the reader found, so a negation proves nothing the reader did not decide.
        repairs = [t for t in repairs if not t.mutant.edit.said.endswith(" negated")]
    tried_lines = testable_lines(text)
    moved = relocate(diagnoses[main_at], repairs, tried_lines, flow_of(text)) if repairs else None
    if moved is None:
        return diagnoses
    count("repair:moved")
    return [moved if i == main_at else d for i, d in enumerate(diagnoses)]
