"""`python -m grader project-env FILE [--order L] [--json]`: a map's SH coefficients.

FILE is a .hdr/.exr/.pfm light probe (lat-long, angular, cross or strip; the layout is
read from an EXR's envmap tag, or from the map's aspect and content, or named with
--layout) or a procedural spec (see grader/sh/spec.py), e.g.
``sun:theta=0.3,phi=1.0,radius=0.05,power=10``.  The text output is a C table in the
style of the course program's coefficient table; --json prints
``{"order": L, "coefficients": [[r, g, b], ...]}`` in index order l(l+1)+m, which
``sh:file=...`` reads back.  grader/commands/cli.py adds it to `python -m grader`; the
module also runs on its own: ``python -m grader.sh.project_env FILE``.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence

import numpy as np

from grader.sh.basis import FloatArray, coefficient_name, sh_count
from grader.sh.envmap import EnvMapError, NonFiniteMapError, replace_posinf, require_finite
from grader.sh.layouts import LAYOUT_CHOICES, LAYOUT_HELP
from grader.sh.project import project
from grader.sh.spec import load_environment

EXIT_OK, EXIT_BAD_INPUT, EXIT_USAGE = 0, 1, 2


def add_project_env_parser(
    subparsers: argparse._SubParsersAction[argparse.ArgumentParser],
) -> argparse.ArgumentParser:
    """Register `project-env` on a subparsers object; sets `handler=run_project_env`."""
    parser = subparsers.add_parser(
        "project-env",
        help="project an environment map (or a procedural spec) onto SH and print the coefficients",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    _configure(parser)
    return parser


def _configure(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("file", help=".hdr/.exr/.pfm light probe, or a spec like sun:theta=0.3,...")
    parser.add_argument(
        "--layout",
        default=None,
        metavar="|".join(LAYOUT_CHOICES),
        help=f"the map's layout when its shape and content do not say it: {LAYOUT_HELP}",
    )
    parser.add_argument("--order", type=int, default=2, help="SH order L (default 2)")
    parser.add_argument("--json", action="store_true", help="print JSON instead of a C table")
    parser.add_argument(
        "--height", type=int, default=512, help="rows of a procedural map (width 2H; default 512)"
    )
    parser.add_argument(
        "--mirror",
        action="store_true",
        help="flip a lat-long map left-right first (for maps made in OpenEXR's lat-long frame "
        "without its envmap tag; a tagged EXR is converted anyway)",
    )
    parser.add_argument(
        "--inf-as",
        type=float,
        default=None,
        metavar="VALUE",
        help="replace +inf pixel values by VALUE (e.g. 65504 for a half-float EXR whose sun "
        "overflowed): the coefficients then give that light a lower bound",
    )
    parser.add_argument("--name", default=None, help="name written into the output")
    parser.set_defaults(handler=run_project_env)


def format_json(coefficients: FloatArray, order: int, name: str) -> str:
    data = {
        "name": name,
        "order": order,
        "coefficients": [[float(v) for v in row] for row in coefficients],
    }
    return json.dumps(data, indent=1)


def format_c_table(coefficients: FloatArray, order: int, name: str) -> str:
    """One set as `static const GLfloat shcoeff[][K][3]`, a comment naming each entry."""
    k = sh_count(order)
    comment = name.replace("*/", "* /")
    lines = [f"static const GLfloat shcoeff[][{k}][3] =", "{", f"  /* {comment} */", "  {"]
    for i, (r, g, b) in enumerate(coefficients):
        sep = "," if i < k - 1 else " "
        lines.append(f"    {{ {r: .6f}f, {g: .6f}f, {b: .6f}f }}{sep} // {coefficient_name(i)}")
    lines += ["  },", "};"]
    return "\n".join(lines)


def run_project_env(args: argparse.Namespace) -> int:
    if not 0 <= args.order <= 64:
        print(f"project-env: --order must be in 0..64, got {args.order}", file=sys.stderr)
        return EXIT_USAGE
    if args.layout is not None and args.layout not in LAYOUT_CHOICES:
        print(
            f"project-env: unknown --layout {args.layout!r}; the layouts are {LAYOUT_HELP}", file=sys.stderr
        )
        return EXIT_USAGE
    if args.height < 1:
        print(f"project-env: --height must be >= 1, got {args.height}", file=sys.stderr)
        return EXIT_USAGE
    try:
        env = load_environment(args.file, args.height, mirror=args.mirror, layout=args.layout)
        if args.inf_as is not None:
            env, replaced = replace_posinf(env, args.inf_as)
            if replaced:
                print(
                    f"project-env: note: {replaced} +inf values replaced by {args.inf_as:g}", file=sys.stderr
                )
        report = require_finite(env)
        coefficients = project(env, args.order)
    except NonFiniteMapError as exc:
        hint = "; a half-float overflow? --inf-as 65504 projects a lower bound" if exc.report.posinf else ""
        print(f"project-env: {exc}{hint}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except EnvMapError as exc:
        print(f"project-env: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    name = args.name or env.name
    if "layout" in env.meta:  # a file: say how it was read, so a wrong guess cannot hide
        print(f"project-env: {env.name}: {env.width}x{env.height}, read as {env.layout}", file=sys.stderr)
    if report.negative:
        print(
            f"project-env: note: {report.negative} negative pixel values in {env.name}",
            file=sys.stderr,
        )
    text = (format_json if args.json else format_c_table)(coefficients, args.order, name)
    print(text)
    return EXIT_OK if np.isfinite(coefficients).all() else EXIT_BAD_INPUT


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m grader.sh.project_env",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    _configure(parser)
    args = parser.parse_args(argv)
    return run_project_env(args)


if __name__ == "__main__":
    raise SystemExit(main())
