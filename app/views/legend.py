"""The difference heat map's legend as inline SVG: the grader's own colour ramp sampled on
its log scale, a tick per decade, and the tolerance marked and named.  SVG attributes
carry the geometry, so the page needs no inline style (strict CSP)."""

from __future__ import annotations

import math

import numpy as np
from markupsafe import Markup, escape

from grader import HEAT_RANGE, heat_colours

_WIDTH, _LEFT, _RIGHT, _TOP, _BAR = 640, 28, 612, 26, 22


def _x(value: float) -> float:
    lo, hi = (math.log10(v) for v in HEAT_RANGE)
    return _LEFT + (math.log10(value) - lo) / (hi - lo) * (_RIGHT - _LEFT)


def legend_svg(tolerance: float, tolerance_word: str) -> Markup:
    lo, hi = (math.log10(v) for v in HEAT_RANGE)
    samples = np.logspace(lo, hi, 17)
    colours = heat_colours(samples)
    stops = "".join(
        f'<stop offset="{k / (len(samples) - 1):.4f}" stop-color="#{r:02x}{g:02x}{b:02x}"/>'
        for k, (r, g, b) in enumerate(colours.tolist())
    )
    ticks = []
    for exponent in range(math.ceil(lo), math.floor(hi) + 1):
        x = _x(10.0**exponent)
        label = "1" if exponent == 0 else f'10<tspan dy="-7" font-size="11">{exponent}</tspan>'
        ticks.append(
            f'<line x1="{x:.1f}" y1="{_TOP + _BAR}" x2="{x:.1f}" y2="{_TOP + _BAR + 6}" stroke="#1d232b"/>'
            f'<text x="{x:.1f}" y="{_TOP + _BAR + 24}" text-anchor="middle" font-size="15">{label}</text>'
        )
    clipped = min(max(tolerance, HEAT_RANGE[0]), HEAT_RANGE[1])
    xt = _x(clipped)
    mark = (
        f'<line x1="{xt:.1f}" y1="{_TOP - 4}" x2="{xt:.1f}" y2="{_TOP + _BAR + 2}" '
        'stroke="#00a000" stroke-width="3"/>'
        f'<text x="{xt:.1f}" y="{_TOP - 9}" text-anchor="middle" font-size="15" fill="#006400">'
        f"{escape(tolerance_word)} {tolerance:g}</text>"
    )
    return Markup(
        f'<svg class="legend-bar" viewBox="0 0 {_WIDTH} 76" role="img" aria-labelledby="legend-title">'
        f'<title id="legend-title">{escape(tolerance_word)} {tolerance:g}</title>'
        f'<defs><linearGradient id="heat">{stops}</linearGradient></defs>'
        f'<rect x="{_LEFT}" y="{_TOP}" width="{_RIGHT - _LEFT}" height="{_BAR}" '
        'fill="url(#heat)" stroke="#1d232b"/>'
        f"{''.join(ticks)}{mark}</svg>"
    )
