"""Warn where `normalize` met a zero vector, a division a zero divisor or `pow` a
negative base, on the graded frames' vertices (grader.source.zeros picks the sites and builds the variant).

The variant is linked and run only for a shader with such a site; the usual shader
(`normalize` of the normal through the uniform matrices, constant divisors) has none.
A warning, not a failure: where the result reaches the output as NaN or infinity the
`non_finite` diagnosis and the verdict already say so; where a `clamp`, `max` or `?:`
hides it here, a GPU may not.
"""

from __future__ import annotations

import numpy as np

from grader.errors import LinkFailed
from grader.gpu.context import link_program
from grader.gpu.renderer import SceneRenderer
from grader.report import Diagnosis
from grader.scenes.frames import Frame
from grader.scenes.model import Scene
from grader.source.zeros import ZEROS_OUTPUT, ZeroSite, with_zero_checks
from grader.text import Text


def zero_warnings(renderer: SceneRenderer, scene: Scene, text: str, frames: list[Frame]) -> list[Diagnosis]:
    """One warning per site that met a zero on a vertex of a graded frame (one frame per
    angle: the hidden sets' frames share their geometry)."""
    made = with_zero_checks(text)
    if made is None or scene.student_stage != "vertex":
        return []
    variant, sites = made
    shaders = {name: scene.read_shader(path) for name, path in scene.fixed_shaders.items()}
    shaders["vertex"] = variant
    try:
        program = link_program(renderer.ctx, shaders, (ZEROS_OUTPUT,))
    except LinkFailed:
        return []
    arrays = renderer.vertex_arrays(program)
    hits = np.zeros(len(sites), dtype=int)
    seen: set[float] = set()
    try:
        for frame in frames:
            if frame.angle in seen:
                continue
            seen.add(frame.angle)
            bits = np.rint(renderer.capture_values(program, frame, arrays, 1)[:, 0]).astype(np.int64)
            hits += [int(((bits >> k) & 1).sum()) for k in range(len(sites))]
    finally:
        arrays.release()
        program.release()
    return [_warning(site, int(n), len(seen)) for site, n in zip(sites, hits, strict=True) if n]


def _warning(site: ZeroSite, vertices: int, frames: int) -> Diagnosis:
    line = site.line
    where = Text(
        f"{vertices} vertices (summed over {frames} frames)", f"{vertices} 個の頂点（{frames} 枚の合計）"
    )
    if site.kind == "normalize":
        said = Text(
            f"Line {line}: {site.expression} gets a zero vector at {where.en}. GLSL leaves "
            "normalize of a zero vector undefined: the grader's driver gives NaN, a GPU may give "
            "NaN (black), 0 or anything. Make sure the vector cannot be zero there (or test its "
            "length first).",
            f"{line} 行目: {site.expression} に {where.ja}で零ベクトルが渡されます。零ベクトルの"
            "normalize は GLSL では未定義です。採点のドライバは NaN を返し、GPU では NaN（黒）や 0 "
            "など何になるかわかりません。そこでベクトルが零にならないようにしてください（先に長さを"
            "確かめるなど）。",
            line,
        )
    elif site.kind == "pow":
        said = Text(
            f"Line {line}: {site.expression} gets a negative base at {where.en}. GLSL leaves "
            "pow(x, y) undefined for x < 0: the grader's driver may compute it as a product, but a "
            "GPU may compute exp2(y * log2(x)) and give NaN (black). Write the product instead, "
            "e.g. z * z for pow(z, 2.0).",
            f"{line} 行目: {site.expression} の底が {where.ja}で負になります。x < 0 の pow(x, y) は"
            "GLSL では未定義です。採点のドライバは積として計算したかもしれませんが、GPU では "
            "exp2(y * log2(x)) として NaN（黒）になることがあります。pow(z, 2.0) なら z * z の"
            "ように積で書いてください。",
            line,
        )
    else:
        said = Text(
            f"Line {line}: the divisor '{site.expression}' is zero at {where.en}. GLSL "
            "leaves a division by zero undefined: the grader's driver gives infinity or NaN, a GPU "
            "may give another value, and a clamp or max after it may hide it here but not there. "
            "Make sure the divisor cannot be zero.",
            f"{line} 行目: 除数 '{site.expression}' が {where.ja}で 0 になります。0 による割り算は"
            "GLSL では未定義です。採点のドライバは無限大か NaN を返し、GPU では別の値になることが"
            "あります。後の clamp や max でここでは隠れても、GPU では隠れないかもしれません。除数が 0 に"
            "ならないようにしてください。",
            line,
        )
    code = {"normalize": "zero_normalize", "pow": "undefined_pow"}.get(site.kind, "division_by_zero")
    return Diagnosis.of(
        code,
        "warning",
        said,
        detail={"expression": site.expression, "vertices": vertices, "frames": frames},
    )
