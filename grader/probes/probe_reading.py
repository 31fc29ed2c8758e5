"""A light probe as an instructor brings it: read, turned into the course's frame,
projected, exposed, with every note a reader should see.  The one path of both the
command line (grader/commands/project_env.py) and the service's child process (projection.py).

Notes (bilingual `Text`s) say what was decided or found that changes the answer or
could: the layout hint (a disc on black is read as angular; `--layout mirrorball` for a
mirror-ball photograph), a caption that was ignored, a frame turned, the exposure
applied, negative pixels, and pixels that share the map's largest value (a clipped
highlight: the light there was brighter than the file holds).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from grader.probes.exposure import Exposure, apply_exposure
from grader.probes.mapfiles import read_probe
from grader.probes.orientation import orientation
from grader.sh.basis import FloatArray
from grader.sh.envmap import EnvMap, PixelReport, replace_posinf, require_finite
from grader.sh.project import project
from grader.text import Text

# A highlight is "clipped" when at least this many pixels share the map's largest value:
# RGBE's 8-bit mantissas make a few bright pixels equal by chance (grace_probe.hdr: 2 at
# its peak), a saturated sun or lamp makes a plateau of hundreds.
CLIPPED_PIXELS = 16


@dataclass(frozen=True)
class ProbeOptions:
    layout: str | None = None  # one of layouts.LAYOUT_CHOICES, or None: tagged or detected
    order: int = 2
    yaw_degrees: float = 0.0
    axes: str | None = None  # orientation.py's remap, e.g. "x,-z,y"
    exposure: Exposure | None = None
    inf_as: float | None = None  # replace +inf by this (a half-float overflow)


@dataclass(frozen=True)
class ProbeReading:
    envmap: EnvMap
    coefficients: FloatArray  # ((order+1)², 3), exposure applied
    exposure: float  # the factor applied (1.0: none)
    notes: tuple[Text, ...]
    report: PixelReport


def _peak(pixels: NDArray[np.floating]) -> tuple[float, int, bool]:
    """(the largest channel value, how many pixels reach it, whether the map is uniform)."""
    peak, low, count = -np.inf, np.inf, 0
    step = max(1, (1 << 20) // max(1, pixels[0].size))
    for r0 in range(0, pixels.shape[0], step):
        largest = np.asarray(pixels[r0 : r0 + step]).max(axis=2)
        top = float(largest.max())
        low = min(low, float(largest.min()))
        if top > peak:
            peak, count = top, 0
        if top == peak:
            count += int(np.count_nonzero(largest == peak))
    return peak, count, low == peak


def pixel_notes(
    envmap: EnvMap, report: PixelReport, replaced_inf: int, inf_as: float | None = None
) -> tuple[Text, ...]:
    notes = []
    if replaced_inf:
        notes.append(
            Text(
                f"{replaced_inf} +inf values replaced by {inf_as:g}: the light there is a lower bound",
                f"+inf の値 {replaced_inf} 個を {inf_as:g} に置き換えました。その部分の光は下限値です",
            )
        )
    peak, count, uniform = _peak(envmap.pixels)
    if count >= CLIPPED_PIXELS and not uniform:
        notes.append(
            Text(
                f"{count} pixels share the map's largest value {peak:g}: a clipped highlight? The light "
                "there may be brighter than the file holds, and the coefficients too dim",
                f"{count} 個の画素がマップの最大値 {peak:g} で揃っています（ハイライトの飽和？）。"
                "実際の光はもっと明るく、係数は暗すぎるかもしれません",
            )
        )
    if report.negative:
        notes.append(
            Text(
                f"{report.negative} negative pixel values, projected as they are (a filtered or "
                "band-limited map?)",
                f"負の画素値が {report.negative} 個あり、そのまま射影しました"
                "（フィルタ済みか帯域制限されたマップ？）",
            )
        )
    return tuple(notes)


def read_and_project(paths: Sequence[str | Path], options: ProbeOptions) -> ProbeReading:
    """Read a probe (one file, six faces or their folder) and project it with `options`."""
    env = read_probe(paths, options.layout)
    matrix, turned = orientation(options.yaw_degrees, options.axes)
    env = replace(env, orientation=matrix, notes=env.notes + turned)
    replaced = 0
    if options.inf_as is not None:
        env, replaced = replace_posinf(env, options.inf_as)
    report = require_finite(env)
    coefficients = project(env, options.order)
    notes = env.notes + pixel_notes(env, report, replaced, options.inf_as)
    factor = 1.0
    if options.exposure is not None:
        coefficients, factor, said = apply_exposure(coefficients, options.exposure)
        notes += (said,)
    return ProbeReading(env, coefficients, factor, notes, report)
