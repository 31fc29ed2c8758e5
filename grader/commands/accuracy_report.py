"""The accuracy study's plots and its markdown report (docs/accuracy.md)."""

from __future__ import annotations

import math
import platform
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np

from grader.commands.accuracy_study import SUN_PHI, SUN_THETA, EnvResult, OrderResult
from grader.sh.basis import kernel_energy_fraction
from grader.sh.envmap import (
    EnvMap,
    map_directions,
)
from grader.sh.irradiance import (
    direct_irradiance,
    sh_irradiance,
)
from grader.sh.project import project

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
        "Generated by `grader/commands/accuracy.py`; regenerate from the repository root with",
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
    lines += _time_section(results, large)
    lines += _study_sections(share_rows, radius_rows)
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


def _time_section(
    results: Sequence[EnvResult], large: tuple[int, int, float, float, float] | None
) -> list[str]:
    first = results[0]
    h, w = first.shape
    lines: list[str] = []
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
    return lines


def _study_sections(
    share_rows: Sequence[tuple[float, float, float, float]],
    radius_rows: Sequence[tuple[float, float, float]],
) -> list[str]:
    lines: list[str] = []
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
    return lines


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
        "environment is within about 1% on average." + _real_text(results) + "  The "
        "stand-ins show what real files cannot isolate: (a) a procedural sky gradient over "
        "a ground plane with a soft glow and (b) the course's ten coefficient sets "
        "(Debevec's probes as Ramamoorthi & Hanrahan projected them) turned back into maps."
        + measured
        + course_text,
        "* **It breaks for a small bright sun.**  A sun's irradiance has a kink at the "
        "terminator that no finite order represents: at L = 2 the band-limited irradiance "
        "of a delta light is 3/32 (9.4%) of the peak too high at the terminator, 1/16 "
        "(6.25%) too high at the peak, and dips to −19/480 (−3.96%) of the peak at "
        "cos γ = −8/15; the maximum error falls only slowly with L (the kink), and the "
        "relative error on the dark side is unbounded." + share_text,
    ]


def _real_text(results: Sequence[EnvResult]) -> str:
    """What the real light probes of this run (`--probes`) measure at L = 2."""
    real = [(r, o) for r in results if r.label.endswith(" (real)") and (o := _order(r, 2))]
    if not real:
        return "  No real light probes in this run (`--probes DIR` adds them)."

    def span(pick: Callable[[OrderResult], float]) -> str:
        values = sorted(pick(o) for _, o in real)
        return f"{_pct(values[0])}–{_pct(values[-1])}%"

    softest = min(real, key=lambda ro: ro[1].mean_rel)[0].label.removesuffix(" (real)")
    return (
        f"  Measured on {len(real)} real light probes (`--probes`, each read by itself; the "
        "rows marked real), order 2: the error relative to the peak is "
        f"{span(lambda o: o.mean_peak)} on average and at most {span(lambda o: o.max_peak)}; "
        f"the mean relative error, which counts the dim side down to 1% of the peak, is "
        f"{span(lambda o: o.mean_rel)} (lowest: {softest}).  So about 1% holds relative to "
        "the peak, on average; point by point it holds where the light is soft, not in the "
        "dim parts of a scene lit by a few bright windows or lamps, where the truncated "
        "bands are a large share of little light."
    )


def _floor(results: Sequence[EnvResult]) -> str:
    constant = [r for r in results if r.source.startswith("constant:")]
    if not constant:
        return "not measured: no constant map in this run"
    worst = max(o.max_rel for o in constant[0].orders)
    return f"max relative error {worst:.1e}"


def _cores() -> int:
    import os

    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count() or 1
