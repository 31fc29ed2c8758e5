"""Checks a held-out set's verdict labels without the engine: each shader against the reference.

    python benchmarks/heldout_labels.py [--dir benchmarks/heldout2]

A held-out set measures the engine, so its labels must not come from the engine. This
runs every shader of the set and the course's reference answer by transform feedback
(moderngl only, none of grader/) over random unit normals, a rigid model-view at three
angles and the course's ten coefficient sets plus six random ones, and compares the
outputs:

* a file labelled `pass` must stay within 1e-5 of the reference (correct forms differ
  by the rounding of k1..k5, about 1e-6) with `gl_Position` unchanged;
* a file labelled `fail` must differ by more than 3 times the grader's tolerance (1e-3),
  in the colour or the position, unless its label is one decided by what the program
  means (a compile error, a loop that cannot end, an output not written on every path,
  an uninitialised read), which the numbers of one driver cannot show;
* a file labelled `compile_error` or `link_error` must not build (Mesa's compiler and
  linker through moderngl).

Prints one row per file and ends with the number of labels the numbers contradict.
"""

from __future__ import annotations

import argparse
import json
import re
from pathlib import Path

import moderngl
import numpy as np

ROOT = Path(__file__).resolve().parent.parent
CORPUS = ROOT / "benchmarks" / "heldout"
REFERENCE = ROOT / "shaders" / "ggsample10" / "reference.vert"
FRAGMENT = ROOT / "shaders" / "ggsample10" / "ggsample10.frag"
BY_MEANING = {"compile_error", "non_ascii", "loop_limit", "output_not_written", "uninitialized_read"}
# labels that say the program does not build: contradicted by one that builds
NOT_BUILDING = {"compile_error", "link_error"}
VERTICES = 600


def rotation_y(angle: float) -> np.ndarray:
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, 0, s, 0], [0, 1, 0, 0], [-s, 0, c, 0], [0, 0, 0, 1]], "f4")


def scenes() -> list[dict[str, np.ndarray]]:
    """The uniforms of each run: three angles of a rigid model-view, 16 coefficient sets."""
    sets_file = ROOT / "shaders" / "ggsample10" / "shcoeff.json"
    course = [np.array(s["coefficients"], "f4") for s in json.loads(sets_file.read_text())["sets"]]
    rng = np.random.default_rng(19)
    sets = course + [rng.normal(0.0, 0.4, (9, 3)).astype("f4") for _ in range(6)]
    view = np.eye(4, dtype="f4")
    view[:3, 3] = [0.0, -0.4, -2.3]
    projection = np.array([[2.2, 0, 0, 0], [0, 2.9, 0, 0], [0, 0, -1.1, -2.1], [0, 0, -1, 0]], "f4")
    runs = []
    for angle in (0.3, 2.1, 4.4):
        mw = view @ rotation_y(angle)
        mg = np.eye(4, dtype="f4")
        mg[:3, :3] = mw[:3, :3]  # the cofactor of a rotation is the rotation
        for sh in sets:
            runs.append({"mw": mw, "mc": projection @ mw, "mg": mg, "sh": sh})
    return runs


class Runner:
    def __init__(self) -> None:
        self.ctx = moderngl.create_context(standalone=True, backend="egl")
        self.ctx.simple_framebuffer((4, 4)).use()  # transform feedback needs a framebuffer on Mesa
        rng = np.random.default_rng(7)
        normals = rng.normal(size=(VERTICES, 3))
        normals /= np.linalg.norm(normals, axis=1, keepdims=True)
        positions = rng.normal(size=(VERTICES, 3)) * 0.1
        ones = np.ones((VERTICES, 1))
        data = np.hstack([positions, ones, normals, ones]).astype("f4")
        self.vertices = self.ctx.buffer(data.tobytes())
        self.runs = scenes()
        self.fragment = FRAGMENT.read_text(encoding="utf-8")

    def outputs(self, source: str) -> np.ndarray:
        """idiff and gl_Position of every vertex in every run: shape (runs, vertices, 7)."""
        program = self.ctx.program(
            vertex_shader=source, fragment_shader=self.fragment, varyings=["idiff", "gl_Position"]
        )
        # the driver may drop either attribute (nv once the normal is unused, both when a
        # loop it proved endless takes everything after it), so bind only those still active
        present = [name for name in ("pv", "nv") if name in program]
        layout = " ".join("4f" if name in present else "16x" for name in ("pv", "nv"))
        array = self.ctx.vertex_array(program, [(self.vertices, layout, *present)] if present else [])
        captured = []
        for run in self.runs:
            for name in ("mw", "mc", "mg"):
                if name in program:
                    program[name].write(run[name].T.copy().tobytes())
            if "sh" in program:
                uniform = program["sh"]
                values = np.zeros((uniform.array_length, 3), "f4")
                used = min(uniform.array_length, 9)
                values[:used] = run["sh"][:used]
                values[used:] = [0.3, -0.2, 0.5]  # what follows the nine coefficients
                uniform.write(values.tobytes())
            target = self.ctx.buffer(reserve=VERTICES * 7 * 4)
            array.transform(target, moderngl.POINTS, vertices=VERTICES)
            captured.append(np.frombuffer(target.read(), "f4").reshape(VERTICES, 7))
            target.release()
        array.release()
        program.release()
        return np.array(captured)


def contradiction(label: str, colour: float, position: float) -> bool:
    """Whether a program that built, with these largest differences, contradicts `label`."""
    verdict, _, code = label.partition(" ")
    if code.strip() in NOT_BUILDING:
        return True
    if verdict == "pass":
        return not (colour <= 1e-5 and position <= 1e-5)
    if code.strip() in BY_MEANING:
        return False
    return not (colour > 3e-3 or position > 1e-3 or np.isnan(colour))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--dir", type=Path, default=CORPUS, help="the held-out set to check")
    args = parser.parse_args(argv)
    runner = Runner()
    reference = runner.outputs(REFERENCE.read_text(encoding="utf-8"))
    contradicted = 0
    for path in sorted(args.dir.glob("*.vert")):
        text = path.read_text(encoding="utf-8")
        found = re.search(r"^// heldout: (.*)$", text, re.MULTILINE)
        label = found.group(1).strip() if found else "?"
        try:
            got = runner.outputs(text)
        except moderngl.Error as error:
            row, bad = f"does not build ({str(error).splitlines()[0]})", label.startswith("pass")
            bad = bad or label.partition(" ")[2].strip() not in BY_MEANING | NOT_BUILDING
        else:
            colour = float(np.abs(got[..., :3] - reference[..., :3]).max())
            position = float(np.abs(got[..., 3:] - reference[..., 3:]).max())
            row, bad = f"colour {colour:.2e}  position {position:.1e}", contradiction(label, colour, position)
        contradicted += bad
        print(f"{path.name:40s} {label:28s} {row}{'  CONTRADICTS THE LABEL' if bad else ''}")
    print(f"\n{contradicted} label(s) contradicted by the numbers")
    return 1 if contradicted else 0


if __name__ == "__main__":
    raise SystemExit(main())
