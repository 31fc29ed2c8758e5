"""`python -m grader accuracy [--env FILE ...] [--out DIR]`: how good is order-L SH irradiance?

For each environment and L = 0..8 it measures the time to project the map, the time to
evaluate E(n) per million normals, and the error of the order-L irradiance against the
ground truth (direct cosine-weighted integration over the same pixels), and writes
DIR/accuracy.md with its plots in DIR/accuracy/.  Until grader/cli.py wires it in, the
module runs on its own: ``python -m grader.sh.accuracy``.

Error measures, per channel, over a Fibonacci lattice of test normals:
* relative: |E_L - E| / E, on the normals where E is at least 1% of its maximum (a
  sun alone leaves half the sphere dark, where a ratio means nothing);
* relative to the peak: |E_L - E| / max E, over all normals;
* the minimum of E_L over the whole sphere divided by max E (negative = ringing).
"""

from __future__ import annotations

import argparse
import math
import platform
import sys
import time
import tracemalloc
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from grader.sh.basis import FloatArray, kernel_energy_fraction
from grader.sh.envmap import (
    EnvMap,
    EnvMapError,
    map_directions,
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
from grader.sh.spec import load_environment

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


def course_environments() -> list[tuple[str, str]]:
    from grader.sh.coefficient_files import load_coefficient_sets

    return [(name, f"course:set={i}") for i, (name, _) in enumerate(load_coefficient_sets())]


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


# --- plots -----------------------------------------------------------------------------


def plot_error_vs_order(results: Sequence[EnvResult], path: Path) -> None:
    from matplotlib.figure import Figure

    fig = Figure(figsize=(11.0, 4.2), dpi=100, layout="constrained")
    ax_mean, ax_max = fig.subplots(1, 2, sharey=True)
    for r in results:
        orders = [o.order for o in r.orders]
        style = "--" if r.source.startswith("course:") else "-"
        ax_mean.semilogy(orders, [max(o.mean_rel, 1e-9) for o in r.orders], style, label=r.label)
        ax_max.semilogy(orders, [max(o.max_rel, 1e-9) for o in r.orders], style, label=r.label)
    for ax, title in ((ax_mean, "mean relative error"), (ax_max, "max relative error")):
        title += " (fraction; dotted: 1%)"
        ax.axhline(0.01, color="grey", lw=0.8, ls=":")
        ax.set_xlabel("SH order L")
        ax.set_title(title)
        ax.grid(True, which="major", alpha=0.3)
    ax_max.legend(fontsize=7, loc="center left", bbox_to_anchor=(1.02, 0.5))
    fig.savefig(path)


def plot_ringing(env: EnvMap, coefficient_orders: Sequence[int], path: Path) -> None:
    """E along the great circle through the sun and the zenith: truth and order L."""
    from matplotlib.figure import Figure

    angles = np.linspace(-np.pi, np.pi, 721)
    # The circle of longitude SUN_PHI (and its opposite): θ from the zenith.
    normals = map_directions(np.abs(angles), np.where(angles >= 0, SUN_PHI, SUN_PHI + np.pi))
    truth = direct_irradiance(env, normals)[:, 0]
    fig = Figure(figsize=(6.4, 4.0), dpi=100, layout="constrained")
    ax = fig.subplots()
    ax.plot(np.degrees(angles), truth, "k", lw=2, label="ground truth")
    full = project(env, max(coefficient_orders))
    for order in coefficient_orders:
        e = sh_irradiance(full, normals, lmax=order)[:, 0]
        ax.plot(np.degrees(angles), e, label=f"L = {order}")
    ax.axhline(0.0, color="grey", lw=0.8)
    ax.axvline(np.degrees(SUN_THETA), color="orange", lw=0.8, ls=":")
    ax.set_xlabel("angle from the zenith along the sun's meridian (degrees)")
    ax.set_ylabel("irradiance E (sun power 1)")
    ax.set_title("A small sun: band-limited irradiance overshoots and rings negative")
    ax.legend(fontsize=8)
    fig.savefig(path)


def plot_sun_share(rows: Sequence[tuple[float, float, float, float]], path: Path) -> None:
    from matplotlib.figure import Figure

    fig = Figure(figsize=(6.4, 4.0), dpi=100, layout="constrained")
    ax = fig.subplots()
    share = [100 * r[0] for r in rows]
    ax.semilogy(share, [100 * r[1] for r in rows], "o-", label="mean relative error")
    ax.semilogy(share, [100 * r[2] for r in rows], "s-", label="max relative error")
    ax.axhline(1.0, color="grey", lw=0.8, ls=":")
    ax.set_xlabel("share of the sun in the total radiant power (%)")
    ax.set_ylabel("error at L = 2 (%)")
    ax.set_title("Sky + sun (radius 0.02 rad): order-2 error grows with the sun")
    ax.legend()
    ax.grid(True, alpha=0.3)
    fig.savefig(path)


def plot_kernel(path: Path) -> None:
    from matplotlib.figure import Figure

    fig = Figure(figsize=(6.4, 3.6), dpi=100, layout="constrained")
    ax = fig.subplots()
    orders = list(range(11))
    ax.plot(orders, [100 * kernel_energy_fraction(o) for o in orders], "o-")
    ax.set_xlabel("SH order L")
    ax.set_ylabel("share of the clamped cosine's energy (%)")
    ax.set_ylim(35, 101)
    ax.grid(True, alpha=0.3)
    ax.set_title("Energy of max(cos, 0) in degrees 0..L (L = 2: 99.22%)")
    fig.savefig(path)


# --- the report ------------------------------------------------------------------------


def _pct(v: float) -> str:
    if math.isnan(v):
        return "-"
    p = 100.0 * v
    if abs(p) >= 0.1:
        return f"{p:.2f}"
    return f"{p:.1e}"


def _table(results: Sequence[EnvResult], pick: Callable[[OrderResult], str]) -> list[str]:
    orders = [o.order for o in results[0].orders]
    head = "| environment | " + " | ".join(f"L={o}" for o in orders) + " |"
    rule = "|---|" + "---:|" * len(orders)
    lines = [head, rule]
    for r in results:
        lines.append(f"| {r.label} | " + " | ".join(pick(o) for o in r.orders) + " |")
    return lines


def write_report(
    out: Path,
    command: str,
    results: Sequence[EnvResult],
    share_rows: Sequence[tuple[float, float, float, float]],
    radius_rows: Sequence[tuple[float, float, float]],
    large: tuple[int, int, float, float, float] | None,
    elapsed_s: float,
    plots: Sequence[str],
) -> Path:
    lines: list[str] = []
    first = results[0]
    h, w = first.shape
    lines += [
        "# Accuracy of SH irradiance against direct integration",
        "",
        "Generated by `grader/sh/accuracy.py`; regenerate from the repository root with",
        "",
        f"    {command}",
        "",
        f"Machine: {platform.machine()}, {_cores()} cores, no GPU; Python "
        f"{platform.python_version()}, numpy {np.__version__}.  The whole run took "
        f"{elapsed_s:.0f} s.  Maps are {w}×{h} lat-long (procedural, float64); "
        f"{first.normals} test normals (a Fibonacci lattice); timings are wall-clock, one "
        "run each, on a machine shared with other work, so read them to about ±30%.",
        "",
        "Ground truth: E(n) = Σ L(ω) max(n·ω, 0) dω over the same pixels (centre "
        "directions, exact row solid angles).  Order-L irradiance: Σ A_l L_lm Y_lm(n) "
        "from the map projected to order L.  Both are quadratures of the same pixels, so "
        "the errors below are the SH truncation plus a quadrature floor; the constant "
        "map, whose SH irradiance is π at every order, shows that floor "
        f"({_floor(results)} at this size; it falls as 1/H²).",
        "",
        "Relative error: |E_L − E| / E per normal and channel, where E ≥ 1% of its "
        "maximum, which leaves out only dark regions ("
        + ", ".join(
            f"{r.label}: {100 * r.relative_share:.1f}% covered" for r in results if r.relative_share < 1.0
        )
        + ").  Relative to the peak: |E_L − E| / max E over all normals.",
        "",
        "## What holds and what breaks",
        "",
        *_findings(results, share_rows),
        "",
        "## Mean relative error (%)",
        "",
    ]
    lines += _table(results, lambda o: _pct(o.mean_rel))
    lines += ["", "## Max relative error (%)", ""]
    lines += _table(results, lambda o: _pct(o.max_rel))
    lines += ["", "## Max error relative to the peak irradiance (%)", ""]
    lines += _table(results, lambda o: _pct(o.max_peak))
    lines += [
        "",
        "## Lowest order-L irradiance over the sphere, over the peak (%)",
        "",
        "Negative: the band-limited irradiance rings below zero "
        "(`irradiance.irradiance_minimum`, located to about 1e-6 rad).",
        "",
    ]
    lines += _table(results, lambda o: _pct(o.min_over_peak))
    lines += [
        "",
        "## Time",
        "",
        f"Projection of a {w}×{h} map (ms), evaluation of E (ms per million normals, "
        "measured on 131072) and the ground truth for "
        f"{first.normals} normals (ms); medians over the environments above.",
        "",
        "| L | projection ms | evaluation ms / M normals |",
        "|---:|---:|---:|",
    ]
    for i, order in enumerate(o.order for o in first.orders):
        proj = np.median([r.orders[i].projection_s for r in results]) * 1e3
        ev = np.median([r.orders[i].eval_s_per_million for r in results]) * 1e3
        lines.append(f"| {order} | {proj:.1f} | {ev:.0f} |")
    gt = [r.ground_truth_s * 1e3 for r in results]
    lines += [
        "",
        f"Ground truth ({first.normals} normals × {w * h} pixels): median "
        f"{np.median(gt):.0f} ms (min {min(gt):.0f}, max {max(gt):.0f}); it costs "
        "O(normals × pixels), the SH evaluation O(normals × (L+1)²).",
    ]
    if large is not None:
        lh, lo, made, proj_s, mib = large
        lines += [
            "",
            f"A {2 * lh}×{lh} map (made in {made:.1f} s, {2 * lh * lh * 3 * 8 / 2**20:.0f} MiB "
            f"of float64 pixels) projects to order {lo} in {proj_s:.1f} s; the projection's "
            f"own allocations peak at {mib:.0f} MiB (rows are processed in chunks).",
        ]
    lines += [
        "",
        "## Order 2 against the sun's share of the power",
        "",
        "Sky gradient over ground plus a sun of radius 0.02 rad at 52° from the zenith.",
        "",
        "| sun share of ∫L dω | mean rel. error (%) | max rel. error (%) | min E₂ / peak (%) |",
        "|---:|---:|---:|---:|",
    ]
    for share, mean_rel, max_rel, low in share_rows:
        lines.append(f"| {100 * share:.0f}% | {_pct(mean_rel)} | {_pct(max_rel)} | {_pct(low)} |")
    lines += [
        "",
        "## Order 2 against the size of a sun alone",
        "",
        "The delta-light limits: max error 3/32 = 9.375% (at the terminator), minimum "
        "−19/480 = −3.96% (ringing at cos γ = −8/15).",
        "",
        "| sun radius (rad) | max error / peak (%) | min E₂ / peak (%) |",
        "|---:|---:|---:|",
    ]
    for radius, max_peak, low in radius_rows:
        lines.append(f"| {radius:g} | {_pct(max_peak)} | {_pct(low)} |")
    lines += ["", "## Plots", ""]
    lines += [f"![{name}](accuracy/{name})" for name in plots]
    lines += [
        "",
        "## Environments",
        "",
        "| label | spec |",
        "|---|---|",
    ]
    lines += [f"| {r.label} | `{r.source}` |" for r in results]
    lines.append("")
    path = out / "accuracy.md"
    path.write_text("\n".join(lines), encoding="utf-8")
    return path


def _order(r: EnvResult, order: int) -> OrderResult | None:
    return next((o for o in r.orders if o.order == order), None)


def _findings(
    results: Sequence[EnvResult], share_rows: Sequence[tuple[float, float, float, float]]
) -> list[str]:
    """The two bullets of the report's summary, with this run's own numbers."""
    soft = [r for r in results if r.source.startswith("sky:") and "sun_power" not in r.source]
    course = [r for r in results if r.source.startswith("course:")]
    measured = ""
    if soft:
        o2, o1 = _order(soft[0], 2), _order(soft[0], 1)
        if o2 and o1:
            measured = (
                f"  Measured here for the soft sky: mean {_pct(o2.mean_rel)}%, max "
                f"{_pct(o2.max_rel)}% at L = 2 (L = 1: mean {_pct(o1.mean_rel)}%)."
            )
    course_text = ""
    if course:
        high = [o for r in course for o in r.orders if o.order >= 2]
        low1 = [o.mean_rel for r in course for o in r.orders if o.order == 1]
        negative = [
            f"{r.label} ({_pct(o.min_over_peak)}%)"
            for r in course
            if (o := _order(r, 2)) and o.min_over_peak < 0
        ]
        course_text = (
            "  The course's sets are band-limited to order 2 by construction, so for them "
            "L ≥ 2 leaves only the quadrature floor (mean ≤ "
            f"{_pct(max(o.mean_rel for o in high))}%, "
            f"max ≤ {_pct(max(o.max_rel for o in high))}%), "
            f"and L = 1 shows what dropping band 2 costs on real probes' low frequencies "
            f"(mean {_pct(min(low1))}–{_pct(max(low1))}%)."
            if high and low1
            else ""
        )
        if negative:
            course_text += (
                "  Even so, the order-2 irradiance of some course sets dips below zero "
                "somewhere on the sphere (minimum over the peak): " + ", ".join(negative) + "."
            )
    share_text = ""
    if share_rows:
        over = next((100 * r[0] for r in share_rows if r[1] > 0.01), None)
        below = next((100 * r[0] for r in share_rows if r[3] < 0), None)
        parts = []
        if over is not None:
            parts.append(f"from a {over:.0f}% share the mean error is over 1%")
        if below is not None:
            parts.append(f"from {below:.0f}% the order-2 irradiance goes negative")
        share_text = "  Adding a sun to a sky raises the order-2 error with its share of the "
        share_text += "power (table below" + (": " + ", ".join(parts) if parts else "") + ")."
    return [
        "* **The classic claim holds for soft light.**  The clamped cosine keeps 99.22% "
        "(127/128) of its energy in degrees 0..2, so the order-2 irradiance of a smooth "
        "environment is within about 1% on average.  There are no natural HDR light "
        "probes in this repository, so the stand-ins for natural light are (a) a "
        "procedural sky gradient over a ground plane with a soft glow and (b) the course's "
        "ten coefficient sets (Debevec's probes as Ramamoorthi & Hanrahan projected them) "
        "turned back into maps." + measured + course_text,
        "* **It breaks for a small bright sun.**  A sun's irradiance has a kink at the "
        "terminator that no finite order represents: at L = 2 the band-limited irradiance "
        "of a delta light is 3/32 (9.4%) of the peak too high at the terminator, 1/16 "
        "(6.25%) too high at the peak, and dips to −19/480 (−3.96%) of the peak at "
        "cos γ = −8/15; the maximum error falls only slowly with L (the kink), and the "
        "relative error on the dark side is unbounded." + share_text,
    ]


def _floor(results: Sequence[EnvResult]) -> str:
    constant = [r for r in results if r.source.startswith("constant:")]
    if not constant:
        return "not measured: no constant map in this run"
    worst = max(o.max_rel for o in constant[0].orders)
    return f"max relative error {worst:.1e}"


def _cores() -> int:
    import os

    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count() or 1


# --- command line ----------------------------------------------------------------------


def add_accuracy_parser(
    subparsers: argparse._SubParsersAction[argparse.ArgumentParser],
) -> argparse.ArgumentParser:
    """Register `accuracy` on a subparsers object; sets `handler=run_accuracy`."""
    parser = subparsers.add_parser(
        "accuracy",
        help="measure SH irradiance error and speed for L = 0..8 and write a markdown report",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    _configure(parser)
    return parser


def _configure(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--env",
        action="append",
        default=[],
        metavar="FILE",
        help=".hdr/.exr map or procedural spec to add (repeatable)",
    )
    parser.add_argument("--out", default="docs", help="folder for accuracy.md and accuracy/")
    parser.add_argument("--height", type=int, default=256, help="rows of procedural maps")
    parser.add_argument("--normals", type=int, default=3000, help="test normals")
    parser.add_argument("--large", type=int, default=2048, help="rows of the big-map timing (0: skip)")
    parser.add_argument(
        "--quick", action="store_true", help="small maps, few normals, no studies (for tests)"
    )
    parser.add_argument("--mesh", help="also time the grading side on this OBJ (e.g. the bunny)")
    parser.add_argument(
        "--no-grading", action="store_true", help="skip the grading-side study (needs OpenGL)"
    )
    parser.set_defaults(handler=run_accuracy)


def run_accuracy(args: argparse.Namespace) -> int:
    start = time.perf_counter()
    out = Path(args.out)
    plots_dir = out / "accuracy"
    plots_dir.mkdir(parents=True, exist_ok=True)
    height = 16 if args.quick else args.height
    normals = fibonacci_directions(64 if args.quick else args.normals)
    sources = default_environments(height) + course_environments()
    if args.quick:
        sources = sources[:4] + sources[5:6]
    sources += [(Path(e).name if not e.count(":") else e, e) for e in args.env]
    results: list[EnvResult] = []
    for label, source in sources:
        try:
            env = load_environment(source, height)
            results.append(evaluate_environment(label, source, env, normals))
        except EnvMapError as exc:
            print(f"accuracy: {exc}", file=sys.stderr)
            return 1
        print(f"accuracy: {label} done", file=sys.stderr)
    share_rows: list[tuple[float, float, float, float]] = []
    radius_rows: list[tuple[float, float, float]] = []
    large = None
    plots = ["error_vs_order.png", "ringing.png", "kernel_energy.png"]
    plot_error_vs_order(results, plots_dir / plots[0])
    sun_env = load_environment(default_environments(height)[3][1], height)
    plot_ringing(sun_env, (1, 2, 4, 8), plots_dir / plots[1])
    plot_kernel(plots_dir / plots[2])
    if not args.quick:
        share_rows = sun_share_study(height, normals, (0.0, 0.1, 0.25, 0.5, 0.75, 0.9, 0.99))
        plot_sun_share(share_rows, plots_dir / "sun_share.png")
        plots.append("sun_share.png")
        radius_rows = sun_radius_study(height, normals, (0.5, 0.2, 0.1, 0.05, 0.02, 0.005))
        if args.large > 0:
            made, proj_s, mib = large_map_cost(args.large, 8)
            large = (args.large, 8, made, proj_s, mib)
    command = "python -m grader accuracy " + " ".join(
        [f"--env {e}" for e in args.env]
        + [f"--out {args.out}"]
        + ([] if args.height == 256 else [f"--height {args.height}"])
        + ([] if args.normals == 3000 else [f"--normals {args.normals}"])
        + ([] if args.large == 2048 else [f"--large {args.large}"])
        + (["--quick"] if args.quick else [])
        + ([f"--mesh {args.mesh}"] if args.mesh else [])
        + (["--no-grading"] if args.no_grading else [])
    )
    grading_side = ""
    if not args.quick and not args.no_grading:
        from grader.grading_cost import timed_study

        grading_side, _seconds = timed_study(Path(args.mesh).resolve() if args.mesh else None)
    elapsed = time.perf_counter() - start
    path = write_report(out, command, results, share_rows, radius_rows, large, elapsed, plots)
    if grading_side:
        with path.open("a", encoding="utf-8") as report:
            report.write("\n" + grading_side)
    print(f"accuracy: wrote {path} in {elapsed:.0f} s", file=sys.stderr)
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m grader.sh.accuracy",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    _configure(parser)
    return run_accuracy(parser.parse_args(argv))


if __name__ == "__main__":
    raise SystemExit(main())
