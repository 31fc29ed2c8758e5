"""The accuracy study: order-L SH irradiance against direct integration, per environment.

See `grader.commands.accuracy` for the command and the error measures.
"""

from __future__ import annotations

import math
import time
import tracemalloc
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from grader.probes.spec import load_environment
from grader.sh.basis import FloatArray
from grader.sh.envmap import (
    EnvMap,
    require_finite,
    sky_map,
    sun_direction,
)
from grader.sh.irradiance import (
    direct_irradiance,
    fibonacci_directions,
    irradiance_minimum,
    sh_irradiance,
)
from grader.sh.project import project

ORDERS = tuple(range(9))
RELATIVE_FLOOR = 0.01  # relative errors only where E >= 1% of max E
SUN_THETA, SUN_PHI = 0.9, 0.8  # the default sun: 52° from the zenith


@dataclass(frozen=True)
class OrderResult:
    order: int
    projection_s: float
    eval_s_per_million: float
    mean_rel: float
    max_rel: float
    mean_peak: float
    max_peak: float
    min_over_peak: float  # min over the sphere of E_L, over max E


@dataclass(frozen=True)
class EnvResult:
    label: str
    source: str
    shape: tuple[int, int]  # (H, W)
    normals: int
    ground_truth_s: float
    relative_share: float  # share of (normal, channel) values the relative error covers
    orders: tuple[OrderResult, ...]


def evaluate_environment(
    label: str,
    source: str,
    env: EnvMap,
    normals: FloatArray,
    orders: Sequence[int] = ORDERS,
    timing_normals: int = 1 << 17,
) -> EnvResult:
    """Project, evaluate and compare one environment at every order in `orders`."""
    require_finite(env)
    t0 = time.perf_counter()
    truth = direct_irradiance(env, normals)
    gt_s = time.perf_counter() - t0
    peak = truth.max(axis=0)
    peak = np.where(peak > 0, peak, 1.0)
    mask = truth >= RELATIVE_FLOOR * peak
    timing_dirs = fibonacci_directions(timing_normals)
    results = []
    for order in orders:
        t0 = time.perf_counter()
        coefficients = project(env, order)
        t1 = time.perf_counter()
        sh_irradiance(coefficients, timing_dirs)
        t2 = time.perf_counter()
        proj_s, eval_s = t1 - t0, t2 - t1
        approx = sh_irradiance(coefficients, normals)
        err = np.abs(approx - truth)
        rel = err[mask] / truth[mask]
        minimum = irradiance_minimum(coefficients, samples=8000)
        lowest = min(
            float(np.min(approx / peak)),
            minimum.value / float(peak[minimum.channel]),
        )
        results.append(
            OrderResult(
                order,
                proj_s,
                eval_s * 1e6 / timing_normals,
                float(rel.mean()) if rel.size else math.nan,
                float(rel.max()) if rel.size else math.nan,
                float((err / peak).mean()),
                float((err / peak).max()),
                lowest,
            )
        )
    return EnvResult(
        label,
        source,
        (env.height, env.width),
        int(normals.shape[0]),
        gt_s,
        float(mask.mean()),
        tuple(results),
    )


def default_environments(height: int) -> list[tuple[str, str]]:
    """(label, spec): the procedural set.  The course's ten sets come separately."""
    sun = f"sun_theta={SUN_THETA},sun_phi={SUN_PHI}"
    return [
        ("constant", "constant:value=1"),
        ("sky + soft glow", "sky:glow=2,glow_exponent=4"),
        ("sky + glow + sun (20x)", f"sky:glow=1,sun_power=20,sun_radius=0.02,{sun}"),
        ("sun alone (r=0.02)", f"sun:theta={SUN_THETA},phi={SUN_PHI},radius=0.02,power=1"),
    ]


REAL = " (real)"  # the label's mark of a real light probe


def real_probes(folder: Path) -> list[tuple[str, str]]:
    """(label, path) of every light probe in `folder`, as an instructor would bring it: map
    files (.hdr/.exr/.pfm) and folders of six face files, each read by itself later."""
    from grader.probes.cubefaces import face_of
    from grader.probes.mapfiles import MAP_SUFFIXES

    found = []
    for path in sorted(folder.iterdir()):
        faces = path.is_dir() and sum(1 for p in path.iterdir() if face_of(p.name)) == 6
        if faces or (path.is_file() and path.suffix.lower() in MAP_SUFFIXES):
            found.append((path.name + REAL, str(path)))
    return found


def course_environments() -> list[tuple[str, str]]:
    from grader.scenes.coefficient_files import environment_sets

    return [(name, f"course:set={i}") for i, (name, _) in enumerate(environment_sets())]


# --- studies beyond the main table -----------------------------------------------------


def sun_share_study(
    height: int, normals: FloatArray, shares: Sequence[float]
) -> list[tuple[float, float, float, float]]:
    """(share, mean rel, max rel, min/peak) at L = 2 for a sky whose sun carries `share`
    of the total ∫ L dω."""
    sky = sky_map(height, glow_power=(0.0, 0.0, 0.0))
    sky_power = float(np.mean(_power(sky)))
    rows = []
    for share in shares:
        sun_power = sky_power * share / (1.0 - share) if share > 0 else 0.0
        env = sky_map(
            height,
            sun_direction=sun_direction(SUN_THETA, SUN_PHI),
            sun_radius=0.02,
            sun_power=sun_power,
        )
        r = evaluate_environment(f"share {share}", "", env, normals, orders=(2,), timing_normals=16)
        o = r.orders[0]
        rows.append((share, o.mean_rel, o.max_rel, o.min_over_peak))
    return rows


def _power(env: EnvMap) -> FloatArray:
    from grader.sh.envmap import row_solid_angles

    omega = row_solid_angles(env.height, env.width)
    result: FloatArray = np.einsum("hwc,h->c", env.pixels.astype(np.float64), omega)
    return result


def sun_radius_study(
    height: int, normals: FloatArray, radii: Sequence[float]
) -> list[tuple[float, float, float]]:
    """(radius, max error / peak, min / peak) at L = 2 for a sun alone."""
    rows = []
    for radius in radii:
        spec = f"sun:theta={SUN_THETA},phi={SUN_PHI},radius={radius},power=1"
        env = load_environment(spec, height)
        r = evaluate_environment(spec, spec, env, normals, orders=(2,), timing_normals=16)
        rows.append((radius, r.orders[0].max_peak, r.orders[0].min_over_peak))
    return rows


def large_map_cost(height: int, order: int) -> tuple[float, float, float]:
    """(seconds to make the map, seconds to project it, peak traced MiB while projecting)."""
    start = time.perf_counter()
    env = sky_map(height, glow_power=2.0, glow_exponent=4.0)
    made = time.perf_counter() - start
    tracemalloc.start()
    start = time.perf_counter()
    project(env, order)
    elapsed = time.perf_counter() - start
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    return made, elapsed, peak / 2**20
