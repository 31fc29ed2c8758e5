"""`python -m grader accuracy [--env FILE ...] [--out DIR]`: how good is order-L SH irradiance?

For each environment and L = 0..8 it measures the time to project the map, the time to
evaluate E(n) per million normals, and the error of the order-L irradiance against the
ground truth (direct cosine-weighted integration over the same pixels), and writes
DIR/accuracy.md with its plots in DIR/accuracy/.  Until grader/cli.py wires it in, the
module runs on its own: ``python -m grader.commands.accuracy``.

Error measures, per channel, over a Fibonacci lattice of test normals:
* relative: |E_L - E| / E, on the normals where E is at least 1% of its maximum (a
  sun alone leaves half the sphere dark, where a ratio means nothing);
* relative to the peak: |E_L - E| / max E, over all normals;
* the minimum of E_L over the whole sphere divided by max E (negative = ringing).
"""

from __future__ import annotations

import argparse
import sys
import time
from collections.abc import Sequence
from pathlib import Path

from grader.commands.accuracy_report import (
    plot_error_vs_order,
    plot_kernel,
    plot_ringing,
    plot_sun_share,
    write_report,
)
from grader.commands.accuracy_study import (
    EnvResult,
    course_environments,
    default_environments,
    evaluate_environment,
    large_map_cost,
    real_probes,
    sun_radius_study,
    sun_share_study,
)
from grader.probes.mapfiles import read_probe
from grader.probes.spec import load_environment
from grader.sh.envmap import (
    EnvMap,
    EnvMapError,
)
from grader.sh.irradiance import (
    fibonacci_directions,
)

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
    parser.add_argument(
        "--probes",
        default=None,
        metavar="DIR",
        help="also every real light probe in DIR (e.g. ../shared/probes), its layout found by itself",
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


def _load(source: str, height: int) -> EnvMap:
    """A spec or a map file, or a folder of six cube faces."""
    return read_probe([source]) if Path(source).is_dir() else load_environment(source, height)


def run_accuracy(args: argparse.Namespace) -> int:
    start = time.perf_counter()
    out = Path(args.out)
    plots_dir = out / "accuracy"
    plots_dir.mkdir(parents=True, exist_ok=True)
    height = 16 if args.quick else args.height
    normals = fibonacci_directions(64 if args.quick else args.normals)
    # The per-order evaluation timing runs over 2^17 normals (the figure docs/accuracy.md
    # reports); a quick run reports no figure, and those evaluations were 2/3 of its time.
    timing_normals = 1 << 12 if args.quick else 1 << 17
    sources = default_environments(height) + course_environments()
    if args.quick:
        sources = sources[:4] + sources[5:6]
    sources += [(Path(e).name if not e.count(":") else e, e) for e in args.env]
    if args.probes:
        sources += real_probes(Path(args.probes))
    results: list[EnvResult] = []
    for label, source in sources:
        try:
            env = _load(source, height)
            results.append(evaluate_environment(label, source, env, normals, timing_normals=timing_normals))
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
        + ([f"--probes {args.probes}"] if args.probes else [])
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
        from grader.commands.grading_cost import timed_study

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
        prog="python -m grader.commands.accuracy",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    _configure(parser)
    return run_accuracy(parser.parse_args(argv))


if __name__ == "__main__":
    raise SystemExit(main())
