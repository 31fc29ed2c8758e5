"""Gather what the per-vertex diagnosis looks at: probe frames and mistake models.

The probes redraw the first graded frame's angle with chosen coefficients; the
mistake models are what a shader with one known mistake would output.  Both cost
work no grade of a correct shader needs, so models are computed only for a failing
shader.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace
from typing import TYPE_CHECKING

import moderngl
import numpy as np
from numpy.typing import NDArray

from grader.config import GradeConfig
from grader.diagnosis.observed import Evidence, Probes
from grader.diagnosis.transfer import probe_sh
from grader.gpu.renderer import Captured
from grader.reference.effects import VertexInputs, lambert_point
from grader.report import FrameResult
from grader.scenes.coefficients import CoefficientSet
from grader.scenes.frames import Frame, make_frame
from grader.scenes.model import Effect, Scene
from grader.sh.slide import slide_irradiance

if TYPE_CHECKING:
    from grader.diagnosis.normal_vector import Candidate

Array = NDArray[np.float64]


def probe_frames(
    scene: Scene,
    sets: tuple[CoefficientSet, ...],
    angle: float,
    config: GradeConfig,
    program: moderngl.Program,
) -> list[Frame]:
    """Frames for the diagnosis, at the first graded frame's angle: all coefficients 0,
    each coefficient's each channel alone (27), then sh[9]'s each channel alone (if the
    program still has sh[9]: it is no coefficient, but a shader that reads it is wrong)."""
    length = max(scene.sh_uniform_length, 9)
    shs = list(probe_sh(length))
    uniform = program.get("sh", None)
    active = uniform.array_length if isinstance(uniform, moderngl.Uniform) else 0
    if length > 9 and active > 9:
        for c in range(3):
            sh = np.zeros((length, 3))
            sh[9, c] = 1.0
            shs.append(sh)
    # One frame's matrices for all: only the coefficients differ.
    first = make_frame(scene, sets, 0, angle, config.image_size, sh_override=shs[0])
    return [first] + [replace(first, sh=sh) for sh in shs[1:]]


def mistake_models(scene: Scene, reference: Array, inputs: list[VertexInputs]) -> dict[str, Array]:
    """What each whole-output mistake would output, (frames, vertices, 3) each; the rest
    is measured from the probes."""
    if not any(e.kind == "sh_irradiance" for e in scene.effects):
        return {}
    from grader.diagnosis.models import ModelInputs, predictions  # only a failing grade loads it

    kdiff = np.asarray(scene.material.kdiff, dtype=np.float64)
    lambert = np.stack([lambert_point(scene, Effect(kind="lambert_point"), i) for i in inputs])
    return predictions(ModelInputs(reference=reference, lambert=lambert, kdiff=kdiff))


def vertex_evidence(
    scene: Scene,
    sets: tuple[CoefficientSet, ...],
    vertices: NDArray[np.int64] | None,
    probes: list[Frame],
    captured: Captured,
    reference_of: Callable[[], Array],
    inputs: list[VertexInputs],
    results: list[FrameResult],
    config: GradeConfig,
) -> Evidence:
    """The graded frames' outputs and, where probed, the probes' on `vertices`;
    `reference_of` makes the graded frames' reference, for a failing shader only."""
    kdiff = np.asarray(scene.material.kdiff, dtype=np.float64)
    # Mistake models and the probes' comparisons cost inputs no listed effect reads:
    # only a failing shader pays.
    failing = any(not r.passed and r.max_abs_error > config.tolerance for r in results)
    alternatives = mistake_models(scene, reference_of(), inputs) if failing else {}
    measured = None
    pasted: dict[str, Array] = {}
    if probes and vertices is not None and captured.probe_outputs is not None:
        measured = _probes(scene, vertices, probes, captured, inputs[0], failing)
        if failing:
            pasted = {
                s.name: kdiff * slide_irradiance(measured.normals, s.coefficients)
                for s in sets
                if not s.hidden
            }
    return Evidence(
        results=results,
        captured_outputs=captured.outputs,
        reference_of=reference_of,
        alternatives=alternatives,
        probes=measured,
        kdiff=kdiff,
        tolerance=config.tolerance,
        position_tolerance=config.position_tolerance,
        pasted_candidates=pasted,
    )


def _probes(
    scene: Scene,
    vertices: NDArray[np.int64],
    probes: list[Frame],
    captured: Captured,
    first: VertexInputs,
    failing: bool,
) -> Probes:
    """The probe outputs, and for a failing shader what the fits compare them with."""
    assert captured.probe_outputs is not None
    out = captured.probe_outputs.astype(np.float64)
    frame = probes[0]
    normals = np.zeros((len(vertices), 3))
    candidates: list[Candidate] = []
    lambert = None
    if failing:
        from grader.diagnosis.normal_vector import known_vectors  # only a failing grade loads it

        at_probe = VertexInputs(first.mesh, frame)
        normals = at_probe.eye_normals[vertices]
        candidates = known_vectors(
            at_probe.model_normals[vertices], at_probe.eye_positions[vertices], frame.model_view,
            frame.normal_matrix, frame.mvp, np.asarray(scene.material.light_position),
        )  # fmt: skip
        lambert = lambert_point(scene, Effect(kind="lambert_point"), at_probe)[vertices]
    probed_sh9 = len(out) > 28
    return Probes(
        normals=normals,
        zero=out[0],
        units=out[1:28],
        sh9=out[28:31] if probed_sh9 else None,
        graded=captured.outputs[0][vertices].astype(np.float64),
        coefficients=first.frame.sh[: 10 if probed_sh9 else 9],
        set_name=first.frame.label,
        vertices=vertices,
        candidates=candidates,
        lambert=lambert,
    )
