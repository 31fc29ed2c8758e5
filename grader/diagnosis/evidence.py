"""Gather what the per-vertex diagnosis looks at: probe frames and mistake models.

The probes redraw the first graded frame's angle with chosen coefficients; the
mistake models are what a shader with one known mistake would output.  Both cost
work no grade of a correct shader needs, so models are computed only for a failing
shader.
"""

from __future__ import annotations

from collections import Counter

import moderngl
import numpy as np
from numpy.typing import NDArray

from grader.config import GradeConfig
from grader.diagnosis.per_vertex import Evidence
from grader.reference.effects import VertexInputs, lambert_point
from grader.report import FrameResult
from grader.scenes.coefficients import CoefficientSet
from grader.scenes.frames import Frame, make_frame
from grader.scenes.model import Effect, Scene
from grader.sh.slide import slide_irradiance

Array = NDArray[np.float64]


def probe_frames(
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


def mistake_models(scene: Scene, reference: Array, inputs: list[VertexInputs]) -> dict[str, Array]:
    """What each known mistake would output, (frames, vertices, 3) each."""
    if not any(e.kind == "sh_irradiance" for e in scene.effects):
        return {}
    kdiff = np.asarray(scene.material.kdiff, dtype=np.float64)
    lambert = np.stack([lambert_point(scene, Effect(kind="lambert_point"), i) for i in inputs])
    return {
        "template_unchanged": lambert,
        "point_light_term": reference * (lambert / kdiff),  # times max(n·l, 0)·ldiff
        "clamped": np.maximum(reference, 0.0),
        "normal_space": np.stack(
            [kdiff * slide_irradiance(i.model_normals, i.frame.coefficients) for i in inputs]
        ),
    }


def vertex_evidence(
    scene: Scene,
    sets: tuple[CoefficientSet, ...],
    probes: list[Frame],
    outputs: NDArray[np.float32],
    reference: Array,
    inputs: list[VertexInputs],
    results: list[FrameResult],
    config: GradeConfig,
    touched: Counter[str],
) -> Evidence:
    """`outputs` holds the graded frames' captured colours, then the probes'."""
    graded = len(inputs)
    probe_out = outputs[graded:].astype(np.float64)
    kdiff = np.asarray(scene.material.kdiff, dtype=np.float64)
    # Mistake models cost inputs no listed effect reads: only a failing shader pays.
    failing = any(not r.passed and r.max_abs_error > config.tolerance for r in results)
    alternatives = mistake_models(scene, reference, inputs) if failing else {}
    probe_normals = None
    if failing and probes:
        probe_normals = VertexInputs(inputs[0].mesh, probes[0], touched).eye_normals
    pasted = {}
    if probe_normals is not None:
        pasted = {
            s.name: kdiff * slide_irradiance(probe_normals, s.coefficients) for s in sets if not s.hidden
        }
    return Evidence(
        results=results,
        outputs=outputs[:graded].astype(np.float64),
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
