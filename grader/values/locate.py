"""Run the instrumented program and move a failing grade's main line to where its
values go wrong (`grader.values.rule`).

One compile and link of the program `grader.values.probes` makes, then one instanced
transform-feedback draw per coefficient set over every 4th probe vertex, under the
matrices of the graded frame that fails most.  The sets are `SETS` drawn at random
(seeded: the same for every grade), so that each of the 27 coefficient values varies
independently and the fit of `grader.values.library` is well posed; kdiff is read from
the grade's own reference on that frame (the scene must be the formula times a
per-channel constant there, or nothing is said).  The main diagnosis's line moves only
when the finding is decisive, its code is one the repair may move, the repair has not
moved it, and its line is not the one found; its code, message and the verdict never
change."""

from __future__ import annotations

import re
from dataclasses import replace
from typing import Any

import moderngl
import numpy as np
from numpy.typing import NDArray

from grader.diagnosis.program_signs import NEGATED_AXES
from grader.errors import LinkFailed
from grader.gpu.context import link_program
from grader.gpu.renderer import SceneRenderer
from grader.meter import count
from grader.repair.locate import REPAIRED_CODES
from grader.report import Diagnosis
from grader.scenes.frames import Frame
from grader.sh.slide import unit_normals
from grader.values.library import WEIGHTS, Basis, Verdict, explain, polynomials
from grader.values.probes import Probed, Statement, probe
from grader.values.rule import Finding, error_start

Array = NDArray[np.float64]
SETS = 12  # random coefficient sets: 12 rows per channel for the 10 unknowns of a scalar's fit
SAMPLE_EVERY = 4
OUTPUT_TOLERANCE = 1e-4  # the output statement is explained within this of the expected output
_MONOMIALS = {"x": "x", "y": "y", "z": "z", "xy": "xy", "yx": "xy", "xz": "xz", "zx": "xz", "yz": "yz",
              "zy": "yz", "xx": "x²", "x2": "x²", "yy": "y²", "y2": "y²", "zz": "z²", "z2": "z²"}  # fmt: skip
_NORMALS = {"n", "nn", "normal", "nrm", "norm"}


def formula(sh: Array, polys: Array) -> Array:
    """(F, V, 3): E(n) of the lecture for each set (F, 9, 3) at each vertex's polynomials."""
    weighted = polys * np.asarray(WEIGHTS)[None, :]  # (V, 9)
    return np.asarray(np.einsum("vi,fic->fvc", weighted, sh[:, :9]), dtype=np.float64)


def _kdiff(frame: Frame, polys: Array, reference: Array) -> float | None:
    """The per-channel factor of the grade's reference over E(n), one for all channels."""
    expected = formula(frame.sh[None, :9], polys)[0]
    scale = float(np.sum(expected * expected))
    if scale <= 0:
        return None
    k = float(np.sum(expected * reference) / scale)
    if np.max(np.abs(reference - k * expected)) > 1e-6 * max(1.0, float(np.max(np.abs(reference)))):
        return None
    return k


def synthetic_sets(frame: Frame) -> list[Frame]:
    rng = np.random.default_rng(20261225)
    return [replace(frame, sh=rng.uniform(-1.0, 1.0, size=frame.sh.shape)) for _ in range(SETS)]


def run_probed(
    renderer: SceneRenderer, probed: Probed, frames: list[Frame], vertices: NDArray[np.int64]
) -> NDArray[np.float32] | None:
    """(instances, frames, vertices, 7): every instance's output and gl_Position."""
    scene = renderer.scene
    shaders = {name: scene.read_shader(path) for name, path in scene.fixed_shaders.items()}
    shaders[scene.student_stage] = probed.text
    try:
        program = link_program(renderer.ctx, shaders, (scene.output, "gl_Position"))
    except LinkFailed:
        return None
    ctx, m = renderer.ctx, len(vertices)
    index = ctx.buffer(vertices.astype("u4").tobytes())
    content = [
        (b, "3f", n) for b, n in ((renderer.positions, "pv"), (renderer.normals, "nv")) if n in program
    ]
    array = ctx.vertex_array(program, content, index_buffer=index)
    out = ctx.buffer(reserve=probed.instances * m * 7 * 4)
    try:
        made = []
        for frame in frames:
            renderer.set_uniforms(program, frame)
            array.transform(out, mode=moderngl.POINTS, vertices=m, instances=probed.instances)
            made.append(np.frombuffer(out.read(), dtype=np.float32).reshape(probed.instances, m, 7).copy())
        return np.stack(made, axis=1)
    finally:
        for resource in (array, out, index, program):
            resource.release()


def _value(outputs: Array, s: Statement, column: int) -> Array:
    """(F, V, size): a statement's column as captured (three output floats, then gl_Position.x)."""
    captured = outputs[s.first + column]
    return np.concatenate([captured[:, :, :3], captured[:, :, 3:4]], axis=2)[:, :, : s.size]


_BASIS = {
    "00": "",
    "1m1": "y",
    "10": "z",
    "11": "x",
    "2m2": "xy",
    "2m1": "yz",
    "20": "3z²-1",
    "21": "xz",
    "22": "x²-y²",
}
_BASIS_NAME = re.compile(r"^[yl]_?(\d)(_?m|_?n|_)?(\d)$")


def named_as(key: str) -> str | None:
    """What a name says its value is, as a pattern of its verdict's label: `nxy` the
    normal's xy (exactly), `Y21` L21's polynomial (times a factor), `L21` the coefficient
    sh[7] (times a factor), `n` the normal; None for any other name."""
    name = key.lower().replace("_", "") if not key.lower().startswith(("y", "l")) else key.lower()
    if name in _NORMALS:
        return r"\(1 x, 1 y, 1 z(, [^,]*)?\)"  # a vec4's w may be anything
    if name.startswith("n") and name[1:] in _MONOMIALS:
        name = name[1:]
    if name in _MONOMIALS:
        return re.escape(f"1 {_MONOMIALS[name]}")
    basis = _BASIS_NAME.match(name)
    if basis is None or basis.group(2) == "_":  # `Y1_1`: m = 1 or m = -1
        return None
    slot = f"{basis.group(1)}{'m' if basis.group(2) else ''}{basis.group(3)}"
    if slot not in _BASIS:
        return None
    if name.startswith("l"):
        return rf"L{list(_BASIS).index(slot)}(-coefficient)? \(.*"
    return rf".* {re.escape(_BASIS[slot])}" if _BASIS[slot] else None


def _named_right(s: Statement, verdict: Verdict) -> Verdict:
    """A value named after the normal, a monomial of it, a basis function or a
    coefficient must be that."""
    wanted = named_as(s.key)
    if not verdict.explained or wanted is None or re.fullmatch(wanted, verdict.label):
        return verdict
    return Verdict(
        False, f"{s.key} is {verdict.label}", "placed" if s.key.lower().startswith("l") else "shape"
    )


def _output_verdict(value: Array, basis: Basis, expected: Array) -> Verdict:
    """The output is explained only when it is the expected output.  Otherwise, a part of
    the formula (terms missing: kind "missing") says only that a term never reached it,
    wherever that is; all nine terms with a wrong factor are "scale"."""
    limit = OUTPUT_TOLERANCE * max(1.0, float(np.max(np.abs(expected))))
    if np.max(np.abs(value - expected)) <= limit:
        return Verdict(True, "the expected output")
    found = explain(basis, value)
    if not found.explained:
        return found
    return Verdict(False, f"the output is {found.label}", "scale" if found.whole else "missing")


def verdicts(probed: Probed, outputs: Array, basis: Basis, expected: Array) -> dict[int, Verdict]:
    made: dict[int, Verdict] = {}
    for s in probed.statements:
        values = [_value(outputs, s, c) for c in range(s.columns)]
        if not all(np.isfinite(v).all() for v in values):
            made[s.number] = Verdict(False, "not finite", "unfit")
        elif s.number == probed.output:
            made[s.number] = _output_verdict(values[0], basis, expected)
        else:
            parts = [explain(basis, v) for v in values]
            wrong = next((p for p in parts if not p.explained), None)
            made[s.number] = _named_right(s, wrong or parts[0])
    return made


def own_steps(probed: Probed, outputs: Array, basis: Basis, found: dict[int, Verdict]) -> set[int]:
    """The steps `v += t` (or `-=`) after an unexplained `v` whose own term is unexplained
    too: each is a mistake of its own, not only the one before carried on."""
    wrong: set[int] = set()
    for s in probed.statements:
        if s.previous < 0 or s.columns != 1 or found[s.number].explained or found[s.previous].explained:
            continue
        step = s.sign * (_value(outputs, s, 0) - _value(outputs, probed.statements[s.previous], 0))
        judged = explain(basis, step) if np.isfinite(step).all() else None
        # A term whose factor is left for later (`k1 * sh[5] * y * z` for 2 k1's) added
        # to a sum that is wrong already is as wrong as the step before it.
        if judged is not None and (not judged.explained or judged.deferred):
            wrong.add(s.number)
    return wrong


def trace(
    renderer: SceneRenderer, text: str, frame: Frame, reference: Array, vertices: NDArray[np.int64]
) -> tuple[Probed, dict[int, Verdict], Finding] | None:
    """The statements' verdicts and where the error starts; None where nothing can be said
    (no program to instrument, no link, a scene that is not the formula, an output that
    is right on the random sets, the output statement not traced)."""
    probed = probe(text, renderer.scene.output)
    if probed is None or probed.output is None or len(probed.statements) < 2:
        return None
    n = unit_normals(renderer.mesh.normals[vertices].astype(np.float64) @ frame.normal_matrix[:3, :3].T)
    polys = polynomials(n)
    kdiff = _kdiff(frame, polys, reference)
    if kdiff is None:
        return None
    frames = synthetic_sets(frame)
    raw = run_probed(renderer, probed, frames, vertices)
    if raw is None:
        return None
    count("values:statements", len(probed.statements))
    outputs = raw.astype(np.float64)
    sh = np.stack([f.sh[:9] for f in frames])
    expected = kdiff * formula(sh, polys)
    basis = Basis(sh, polys, kdiff)
    found = verdicts(probed, outputs, basis, expected)
    if found[probed.output].explained:
        return None  # the random sets do not show the failure
    named = {s.number for s in probed.statements if named_as(s.key) is not None}
    steps = own_steps(probed, outputs, basis, found)
    return probed, found, error_start(probed.statements, found, probed.output, named, steps)


def _moved(main: Diagnosis, probed: Probed, found: dict[int, Verdict], finding: Finding) -> Diagnosis:
    s = probed.statements[finding.statements[-1]]
    record: dict[str, Any] = {
        "line": s.line,
        "statement": " ".join(s.text.split()),
        "value": found[s.number].label,
        "moved_from": main.line,
    }
    expressions: list[dict[str, Any]] = [{"line": s.line, "text": " ".join(s.text.split())}]
    expressions += [e for e in main.detail.get("expressions", []) if int(e["line"]) != s.line]
    lines = (s.line, *(n for n in main.lines if n != s.line))
    return replace(
        main, line=s.line, lines=lines, detail={**main.detail, "expressions": expressions, "values": record}
    )


def _movable(main: Diagnosis) -> bool:
    band1 = main.detail.get("kind") == "band1_sign" or main.detail.get("axes") == NEGATED_AXES
    return main.code in REPAIRED_CODES and "repair" not in main.detail and not band1


def located_by_values(
    diagnoses: list[Diagnosis],
    renderer: SceneRenderer,
    text: str,
    frame: Frame,
    reference: Array,
) -> list[Diagnosis]:
    """A failing grade's diagnoses, the main one on the line where the values go wrong
    when that is decisive (see the module); `reference` is the grade's on `frame`."""
    main_at = next((i for i, d in enumerate(diagnoses) if d.severity == "error"), None)
    if main_at is None or not _movable(diagnoses[main_at]):
        return diagnoses
    main = diagnoses[main_at]
    vertices = np.asarray(renderer.probe_indices[::SAMPLE_EVERY]).astype(np.int64)
    traced = trace(renderer, text, frame, reference[vertices], vertices)
    if traced is None:
        return diagnoses
    probed, found, finding = traced
    spans = {
        n for k in finding.statements for n in range(probed.statements[k].line, probed.statements[k].last + 1)
    }
    if not finding.lines or main.line in spans:
        return diagnoses  # the reader's line is (in) a statement found: it agrees
    if not finding.decisive:
        record = {"lines": list(finding.lines), "decided": False, "why": finding.why}
        moved = replace(main, detail={**main.detail, "values": record})
    else:
        count("values:moved")
        moved = _moved(main, probed, found, finding)
    return [moved if i == main_at else d for i, d in enumerate(diagnoses)]
