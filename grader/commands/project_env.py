"""`python -m grader project-env FILE... [--order L] [--json]`: a map's SH coefficients.

FILE is a .hdr/.exr/.pfm light probe (lat-long, angular, mirrorball, cross or strip; the
layout is read from an EXR's envmap tag, or from the map's aspect and content, or named
with --layout), a cube map as six face files (px nx py ny pz nz, or their folder), or a
procedural spec (see grader/probes/spec.py), e.g. ``sun:theta=0.3,phi=1.0,radius=0.05,power=10``.
--yaw and --axes turn a map made in another frame into the course's, --exposure scales
it (grader/probes/orientation.py, exposure.py).  The text output is a C table in the style
of the course program's coefficient table; --json prints
``{"order": L, "coefficients": [[r, g, b], ...]}`` in index order l(l+1)+m (and, for a
file, how it was read: layout, exposure, notes), which ``sh:file=...`` reads back.
What was decided about a file (its layout, a hint, the exposure) goes to stderr as notes.
grader/commands/cli.py adds it to `python -m grader`; the module also runs on its own:
``python -m grader.commands.project_env FILE``.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence

import numpy as np

from grader.probes.exposure import EXPOSURE_HELP, parse_exposure
from grader.probes.orientation import AXES_HELP
from grader.probes.probe_reading import ProbeOptions, read_and_project
from grader.probes.spec import is_spec, load_environment
from grader.sh.basis import FloatArray, coefficient_name, sh_count
from grader.sh.envmap import EnvMapError, NonFiniteMapError, replace_posinf, require_finite
from grader.sh.layouts import LAYOUT_CHOICES, LAYOUT_HELP
from grader.sh.project import project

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
    parser.add_argument(
        "file",
        nargs="+",
        help=".hdr/.exr/.pfm light probe, six cube faces (px nx py ny pz nz) or their folder, "
        "or a spec like sun:theta=0.3,...",
    )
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
    parser.add_argument(
        "--yaw", type=float, default=0.0, metavar="DEGREES",
        help="turn the map about +y (+z towards +x) into the course's frame; Probulator's files: -90",
    )  # fmt: skip
    parser.add_argument("--axes", default=None, metavar="X,Y,Z", help=AXES_HELP + " (before --yaw)")
    parser.add_argument("--exposure", default=None, metavar="SPEC", help=EXPOSURE_HELP)
    parser.add_argument("--name", default=None, help="name written into the output")
    parser.set_defaults(handler=run_project_env)


def format_json(
    coefficients: FloatArray, order: int, name: str, read: dict[str, object] | None = None
) -> str:
    data = {
        "name": name,
        "order": order,
        "coefficients": [[float(v) for v in row] for row in coefficients],
        **(read or {}),
    }
    return json.dumps(data, indent=1, ensure_ascii=False)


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


def _usage_problem(args: argparse.Namespace) -> str | None:
    if not 0 <= args.order <= 64:
        return f"--order must be in 0..64, got {args.order}"
    if args.layout is not None and args.layout not in LAYOUT_CHOICES:
        return f"unknown --layout {args.layout!r}; the layouts are {LAYOUT_HELP}"
    if args.height < 1:
        return f"--height must be >= 1, got {args.height}"
    if len(args.file) not in (1, 6):
        return f"give one map file, a spec, a folder of six faces or six face files, not {len(args.file)}"
    return None


def _note(text: str) -> None:
    print(f"project-env: note: {text}", file=sys.stderr)


def _project_spec(args: argparse.Namespace) -> tuple[FloatArray, str]:
    env = load_environment(args.file[0], args.height, mirror=args.mirror, layout=args.layout)
    if args.inf_as is not None:
        env, replaced = replace_posinf(env, args.inf_as)
        if replaced:
            _note(f"{replaced} +inf values replaced by {args.inf_as:g}")
    require_finite(env)
    return project(env, args.order), env.name


def _project_file(args: argparse.Namespace) -> tuple[FloatArray, str, dict[str, object]]:
    # --mirror is the old spelling of --axes -x,y,z for an untagged lat-long map.
    if args.mirror and (args.axes or args.layout not in (None, "latlong")):
        raise EnvMapError("--mirror is for plain lat-long maps; use --axes -x,y,z for other layouts")
    options = ProbeOptions(
        layout=args.layout,
        order=args.order,
        yaw_degrees=args.yaw,
        axes="-x,y,z" if args.mirror else args.axes,
        exposure=parse_exposure(args.exposure) if args.exposure else None,
        inf_as=args.inf_as,
    )
    reading = read_and_project(args.file, options)
    env = reading.envmap
    if args.mirror and env.layout != "latlong":
        raise EnvMapError(
            f"{env.name}: --mirror is for plain lat-long maps; this map is read as {env.layout}"
        )
    print(f"project-env: {env.name}: {env.width}x{env.height}, read as {env.layout}", file=sys.stderr)
    for note in reading.notes:
        _note(note.en)
    read: dict[str, object] = {
        "layout": env.layout,
        "exposure": reading.exposure,
        "notes": [n.by_language() for n in reading.notes],
    }
    return reading.coefficients, env.name, read


def run_project_env(args: argparse.Namespace) -> int:
    problem = _usage_problem(args)
    if problem is not None:
        print(f"project-env: {problem}", file=sys.stderr)
        return EXIT_USAGE
    read: dict[str, object] | None = None
    try:
        if len(args.file) == 1 and is_spec(args.file[0]):
            if args.exposure or args.axes or args.yaw:
                raise EnvMapError("--yaw, --axes and --exposure are for map files; a spec says its own light")
            coefficients, name = _project_spec(args)
        else:
            coefficients, name, read = _project_file(args)
    except NonFiniteMapError as exc:
        hint = "; a half-float overflow? --inf-as 65504 projects a lower bound" if exc.report.posinf else ""
        print(f"project-env: {exc}{hint}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except EnvMapError as exc:
        print(f"project-env: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    name = args.name or name
    if args.json:
        text = format_json(coefficients, args.order, name, read)
    else:
        text = format_c_table(coefficients, args.order, name)
    print(text)
    return EXIT_OK if np.isfinite(coefficients).all() else EXIT_BAD_INPUT


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m grader.commands.project_env",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    _configure(parser)
    args = parser.parse_args(argv)
    return run_project_env(args)


if __name__ == "__main__":
    raise SystemExit(main())
