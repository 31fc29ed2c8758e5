"""Exposure: the scale between a probe file's radiance and the coefficients a course uses.

Galleries publish probes at whatever exposure the photographer chose, and the course's
table (Ramamoorthi and Hanrahan's published coefficients, shcoeff.json) is at another:
Debevec's St. Peter's, Uffizi and Eucalyptus Grove files project to about 10 × the
table (the table is the file's × 0.0999), his grace_probe.hdr to 3.2 × (× 0.3116); see
docs/accuracy.md for the measurements.  Nothing in a file says which exposure it has,
so it is the instructor's choice, one of

    2.5                 multiply the coefficients (the light) by 2.5
    l00=0.8             scale so that the luminance of L00 is 0.8
    course=NAME         scale so that L00's luminance is that of the course's set NAME

and whatever was applied is reported beside the coefficients.  Luminance is Rec. 709's
(0.2126 R + 0.7152 G + 0.0722 B), the primaries of Radiance's and OpenEXR's defaults.
Scaling the coefficients scales every pixel the same, since the projection is linear.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from grader.errors import EnvMapError
from grader.scenes.coefficient_files import environment_sets
from grader.sh.basis import FloatArray
from grader.text import Text

LUMINANCE = np.array([0.2126, 0.7152, 0.0722])
EXPOSURE_HELP = "a scale (0.0999), l00=LUMINANCE (e.g. l00=0.8), or course=NAME (a course set's L00)"


@dataclass(frozen=True)
class Exposure:
    """One of: a plain `scale`, a target `l00` luminance, or a `course` set's L00 luminance."""

    scale: float | None = None
    l00: float | None = None
    course: str | None = None


def parse_exposure(text: str) -> Exposure:
    key, eq, value = text.partition("=")
    try:
        if not eq:
            exposure = Exposure(scale=float(text))
        elif key.strip().lower() == "l00":
            exposure = Exposure(l00=float(value))
        elif key.strip().lower() == "course" and value.strip():
            return Exposure(course=value.strip())
        else:
            raise ValueError(text)
    except ValueError:
        raise EnvMapError(f"exposure {text!r}: {EXPOSURE_HELP}") from None
    number = exposure.scale if exposure.scale is not None else exposure.l00
    if number is None or not math.isfinite(number) or number <= 0.0:
        raise EnvMapError(f"exposure {text!r}: the number must be finite and above 0")
    return exposure


def luminance(rgb: FloatArray) -> float:
    return float(np.asarray(rgb, dtype=np.float64) @ LUMINANCE)


def _course_luminance(name: str) -> float:
    sets = dict(environment_sets())
    if name not in sets:
        raise EnvMapError(f"exposure course={name!r}: no such course set; the sets are {sorted(sets)}")
    return luminance(np.asarray(sets[name])[0])


def apply_exposure(coefficients: FloatArray, exposure: Exposure) -> tuple[FloatArray, float, Text]:
    """(scaled coefficients, the factor applied, the note saying so)."""
    if exposure.scale is not None:
        factor = exposure.scale
        why = Text("a scale", "倍率の指定")
    else:
        target = exposure.l00 if exposure.l00 is not None else _course_luminance(exposure.course or "")
        own = luminance(coefficients[0])
        if not own > 0.0:
            raise EnvMapError(f"the map's L00 has luminance {own:g}: it cannot be scaled to a luminance")
        factor = target / own
        if exposure.l00 is not None:
            why = Text(f"L00's luminance set to {target:g}", f"L00 の輝度を {target:g} に合わせました")
        else:
            why = Text(
                f"L00's luminance set to the course's {exposure.course!r} ({target:.6g})",
                f"L00 の輝度を授業のセット {exposure.course!r} の値（{target:.6g}）に合わせました",
            )
    note = Text(
        f"exposure: coefficients multiplied by {factor:.6g} ({why.en})",
        f"露出: 係数を {factor:.6g} 倍しました（{why.ja}）",
    )
    return coefficients * factor, factor, note
