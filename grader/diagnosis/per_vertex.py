"""Say what is wrong with a shader, not only that it is wrong.

Whole-output checks first (NaN, gl_Position, sh[9], the template handed in, the
coefficients ignored, the point-light cosine), then the shader is measured (see
docs/grading.md, "Measured diagnosis"): superposition on the graded frame at the
probes' angle decides linear or not; a nonlinear output is matched against output
functions (`grader.nonlinear`); a linear one is fitted into the 27 × 27 transfer map
(`grader.transfer`) and read as the slide would (`grader.linear_mistakes`), or, when
its responses are not polynomials of the true normal, the vector it used is
reconstructed (`grader.normal_vector`).  Every semantic diagnosis points at the
student's lines (`grader.pointers`).
"""

from __future__ import annotations

import numpy as np

from grader.diagnosis.observed import Evidence, located
from grader.report import Diagnosis
from grader.text import Text


def diagnose(ev: Evidence) -> list[Diagnosis]:
    found: list[Diagnosis] = []
    # Frames that fail on their colours, not only on gl_Position.
    failing = [r for r in ev.results if not r.passed and r.max_abs_error > ev.tolerance]
    found += _non_finite(ev)
    found += _position(ev)
    found += _uses_sh9(ev)
    if not failing:
        return found
    # The fits and their messages load when a grade first fails: a passing grade (and
    # a new process's first verdict) never pays for them.
    from grader.diagnosis.explain import explain, output_function_of_nan
    from grader.diagnosis.program import read_into

    if any(d.code == "non_finite" for d in found):
        # NaN where a function of the irradiance is undefined (pow or sqrt of a negative
        # value): the function is the cause, and the NaN, which follows from it, is folded in.
        function = output_function_of_nan(ev)
        if not function:
            return found
        return read_into(function + [d for d in found if d.code != "non_finite"], ev.pointers)

    # Measured, then read: the program names the expressions and decides between causes.
    return read_into(found + explain(ev, failing), ev.pointers)


def _non_finite(ev: Evidence) -> list[Diagnosis]:
    if not any(r.non_finite for r in ev.results):  # scoring counted every NaN and infinity
        return []
    bad = ~np.isfinite(ev.outputs).all(axis=2)
    if not bad.any():
        return []
    frame, vertex = (int(i) for i in np.argwhere(bad)[0])
    count = int(bad.sum())
    return [
        located(
            "non_finite",
            Text(
                f"{count} vertex outputs are NaN or infinite (first: vertex {vertex} in set "
                f"{ev.results[frame].set}). Look for a division by zero, normalize() of a zero "
                "vector, or sqrt/pow of a negative number.",
                f"{count} 個の頂点の出力が NaN または無限大です（最初は {ev.results[frame].set} の頂点 "
                f"{vertex}）。0 による除算、零ベクトルの normalize()、負の数の sqrt/pow を"
                "確認してください。",
            ),
            ev.pointers.calls("sqrt", "pow", "log", "log2", "inversesqrt", "normalize"),
            {"count": count, "frame": frame, "vertex": vertex},
        )
    ]


def _position(ev: Evidence) -> list[Diagnosis]:
    worst = max((r.position_error for r in ev.results), default=0.0)
    if worst <= ev.position_tolerance:
        return []
    return [
        located(
            "position_changed",
            Text(
                f"gl_Position differs from mc * pv (relative error {worst:.3g}). Keep "
                "'gl_Position = mc * pv;' from the template.",
                f"gl_Position が mc * pv と異なります（相対誤差 {worst:.3g}）。テンプレートの "
                "'gl_Position = mc * pv;' をそのまま残してください。",
            ),
            ev.pointers.writes("gl_Position"),
            {"position_error": worst},
        )
    ]


def _uses_sh9(ev: Evidence) -> list[Diagnosis]:
    if ev.probes is None or ev.probes.sh9 is None:
        return []
    change = float(np.nanmax(np.abs(ev.probes.sh9 - ev.probes.zero[None])))
    if not change > 1e-6:
        return []
    return [
        located(
            "uses_sh9",
            Text(
                "The output changes when only sh[9] changes. sh[9] is not a coefficient: the "
                "program uploads ten vec3, but only sh[0] to sh[8] are L00 to L22.",
                "sh[9] だけを変えても出力が変わります。sh[9] は係数ではありません。"
                "プログラムは vec3 を 10 個送りますが、L00〜L22 は sh[0]〜sh[8] だけです。",
            ),
            ev.pointers.coefficient(9),
            {"change": change},
        )
    ]
