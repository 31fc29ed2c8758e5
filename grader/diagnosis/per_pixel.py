"""What is wrong with a fragment shader graded per pixel.

The checks need no mistake models of their own: the probes redraw the first frame
with every SH coefficient 0, and with every map black.  An output that does not move
under a probe ignores that input.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from grader.diagnosis.observed import wrong_output
from grader.report import Diagnosis, FrameResult
from grader.text import Text

Array = NDArray[np.float64]


@dataclass
class PixelEvidence:
    results: list[FrameResult]
    outputs: list[NDArray[np.float32]]  # per frame: (covered, 3)
    masks: list[NDArray[np.bool_]]  # per frame: (h, w)
    tolerance: float
    sh_zero: NDArray[np.float32] | None  # frame 0 redrawn with sh = 0; None: not probed
    dark_maps: NDArray[np.float32] | None  # frame 0 redrawn with black maps


def _unmoved(probe: NDArray[np.float32] | None, output: NDArray[np.float32], tolerance: float) -> bool:
    """Whether a probe left the output where it was, to within the grading tolerance.

    Not to float32 noise: the probe is drawn in another tile of the atlas, and the
    rasterizer's fixed-point window coordinates shift the interpolated normal a little
    with the tile's offset (up to 1e-4 in colour near the sun, measured), while an
    input the shader really reads moves the output by 0.1 and more.
    """
    if probe is None:
        return False
    change = np.abs(probe.astype(np.float64) - output)
    return bool(np.isfinite(change).all() and float(change.max(initial=0.0)) <= tolerance)


def diagnose_pixels(ev: PixelEvidence) -> list[Diagnosis]:
    found = _non_finite(ev)
    failing = [r for r in ev.results if not r.passed]
    if not failing or found:
        return found
    if _unmoved(ev.sh_zero, ev.outputs[0], ev.tolerance):
        found.append(_IGNORES_SH)
    if _unmoved(ev.dark_maps, ev.outputs[0], ev.tolerance):
        found.append(_IGNORES_REFLECTION)
    return found or [wrong_output(failing, irradiance=False)]


def _non_finite(ev: PixelEvidence) -> list[Diagnosis]:
    for k, output in enumerate(ev.outputs):
        bad = ~np.isfinite(output).all(axis=1)
        if bad.any():
            y, x = (int(v) for v in np.argwhere(ev.masks[k])[int(np.argmax(bad))])
            count = int(sum(int((~np.isfinite(o).all(axis=1)).sum()) for o in ev.outputs))
            return [
                Diagnosis.of(
                    "non_finite",
                    "error",
                    Text(
                        f"{count} pixels are NaN or infinite (first: pixel ({x}, {y}) in set "
                        f"{ev.results[k].set}). Look for a division by zero, normalize() of a zero "
                        "vector, or sqrt/pow of a negative number.",
                        f"{count} 個の画素が NaN または無限大です（最初は {ev.results[k].set} の画素 "
                        f"({x}, {y})）。0 による除算、零ベクトルの normalize()、負の数の sqrt/pow を"
                        "確認してください。",
                    ),
                    detail={"count": count, "frame": k, "pixel": [x, y]},
                )
            ]
    return []


_IGNORES_SH = Diagnosis.of(
    "ignores_sh",
    "error",
    Text(
        "The output does not follow the coefficients in 'sh': it stays the same when they all "
        "become 0. Compute the diffuse irradiance E(n) from the uniform array sh[0..8].",
        "出力が 'sh' の係数に従っていません。係数をすべて 0 にしても変化しません。"
        "拡散反射の放射照度 E(n) は uniform 配列 sh[0..8] から計算してください。",
    ),
)
_IGNORES_REFLECTION = Diagnosis.of(
    "ignores_reflection",
    "error",
    Text(
        "The output does not change when the environment map turns black: the mirror reflection "
        "is missing. Sample the map 'env' in the reflection direction r = 2(n·v)n − v and blend "
        "it in with kspec.",
        "環境マップを黒にしても出力が変わりません。鏡面反射が抜けています。反射方向 "
        "r = 2(n·v)n − v で環境マップ 'env' を参照し、kspec で合成してください。",
    ),
)
