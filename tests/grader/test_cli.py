"""`python -m grader`: its first tests run it as the tools that depend on it run it, a
real subprocess; the others call the same entry point (`grader.commands.cli.main`, what
`python -m grader` exits with) in this process, its output captured, since a new Python
process per call cost the file most of its CPU time (imports and a fork server each)."""

from __future__ import annotations

import contextlib
import io
import json
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

from PIL import Image

from grader.commands.cli import main

ROOT = Path(__file__).resolve().parents[2]
CORPUS = Path(__file__).parent / "corpus"
GOOD = CORPUS / "correct_helper_function.vert"
BAD = CORPUS / "scale_no_kdiff.vert"


def process(*args: str) -> subprocess.CompletedProcess[str]:
    """`python -m grader ARGS` in a process of its own."""
    return subprocess.run(
        [sys.executable, "-m", "grader", *args], cwd=ROOT, capture_output=True, text=True, timeout=120
    )


@dataclass(frozen=True)
class Done:
    returncode: int
    stdout: str
    stderr: str


def run(*args: str) -> Done:
    """`python -m grader ARGS` in this process: its exit status and what it printed."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = main(list(args))
    return Done(code, out.getvalue(), err.getvalue())


def test_grade_json_one_file_is_an_object_with_the_contract_fields() -> None:
    done = process("grade", str(GOOD), "--json")
    assert done.returncode == 0, done.stderr
    report = json.loads(done.stdout)
    assert isinstance(report, dict)
    for key in ("file", "status", "passed", "score", "diagnoses", "frames", "timings_ms"):
        assert key in report
    assert report["status"] == "graded" and report["passed"] is True and report["score"] == 100
    frame = report["frames"][0]
    for key in ("set", "hidden", "angle", "max_abs_error", "rms_error", "non_finite", "passed"):
        assert key in frame
    assert sum(f["hidden"] for f in report["frames"]) == 4


def test_grade_json_several_files_is_an_array_in_input_order_and_exit_1() -> None:
    done = process("grade", str(BAD), str(GOOD), "--json")
    assert done.returncode == 1
    reports = json.loads(done.stdout)
    assert [Path(r["file"]).name for r in reports] == [BAD.name, GOOD.name]
    assert [r["passed"] for r in reports] == [False, True]
    diagnosis = reports[0]["diagnoses"][0]
    assert set(diagnosis) >= {"code", "severity", "message", "message_ja", "line"}
    assert diagnosis["code"] == "scale"


def test_readable_report_by_default() -> None:
    done = run("grade", str(BAD))
    assert done.returncode == 1
    assert "FAILED" in done.stdout and "scale" in done.stdout and "1.25" in done.stdout


def test_usage_and_missing_file_exit_2() -> None:
    assert process("grade").returncode == 2
    assert run("nonsense").returncode == 2
    missing = run("grade", "does-not-exist.vert")
    assert missing.returncode == 2 and "cannot read" in missing.stderr
    assert run("grade", str(GOOD), "--scene", "no-such-scene").returncode == 2


def test_timeout_option(tmp_path: Path) -> None:
    done = run("grade", str(CORPUS / "slow_loop.vert"), "--timeout", "1", "--json")
    assert done.returncode == 1
    assert json.loads(done.stdout)["status"] == "timeout"


def test_mesh_option_grades_on_the_course_bunny(bunny_path: Path) -> None:
    # A limit for a machine with every core busy: the bunny's first grade in a new process
    # ran past the default 10 s at a load of 15; the default limit has tests of its own.
    done = run("grade", str(GOOD), "--mesh", str(bunny_path), "--timeout", "120", "--json")
    assert done.returncode == 0, done.stderr
    assert json.loads(done.stdout)["passed"] is True


def test_render_writes_pngs_and_an_animated_preview(tmp_path: Path) -> None:
    done = process("render", str(GOOD), "--out", str(tmp_path), "--size", "160", "120")
    assert done.returncode == 0, done.stderr
    names = {p.name for p in tmp_path.iterdir()}
    assert {"student-0.png", "reference-0.png", "difference-0.png", "preview.webp"} <= names
    assert not any(name.startswith(".") for name in names)  # no temporary files left
    student = Image.open(tmp_path / "student-0.png")
    assert student.size == (160, 120)
    difference = Image.open(tmp_path / "difference-0.png")
    assert difference.size[0] == 160 and difference.size[1] > 120  # with its legend strip
    preview = Image.open(io.BytesIO((tmp_path / "preview.webp").read_bytes()))
    # 100 frames (10 s at 10 per second); the encoder merges identical neighbours, and a
    # sphere turning under eye-space light looks the same until the set changes, so
    # at least the ten sets must show as distinct pictures.
    pictures = set()
    for index in range(preview.n_frames):
        preview.seek(index)
        pictures.add(preview.convert("RGB").tobytes())
    assert 10 <= preview.n_frames <= 100 and len(pictures) >= 10


def test_scenes_lists_effects() -> None:
    done = run("scenes", "--json")
    assert done.returncode == 0
    scenes = {s["name"]: s for s in json.loads(done.stdout)}
    assert [e["kind"] for e in scenes["ggsample10"]["effects"]] == ["sh_irradiance"]


def test_seed_hidden_count_angles_and_rubric_options() -> None:
    done = run(
        "grade", str(BAD), "--json", "--hidden", "2", "--seed", "5", "--angles", "0.3", "1.1",
        "--rubric", "course=50,hidden=50,positions=0",
    )  # fmt: skip
    report = json.loads(done.stdout)
    assert sum(f["hidden"] for f in report["frames"]) == 2
    assert len(report["frames"]) == 10 + 2 + 2 * 10  # course, hidden, course again per angle
    assert {round(f["angle"], 6) for f in report["frames"]} >= {0.3, 1.1}
    assert report["score"] == 0.0
    other_seed = json.loads(run("grade", str(BAD), "--json", "--hidden", "2", "--seed", "6").stdout)
    assert other_seed["frames"][10]["max_abs_error"] != report["frames"][10]["max_abs_error"]
    assert run("grade", str(BAD), "--rubric", "bogus=3").returncode == 2


def test_report_never_reveals_the_hidden_seed_or_coefficients() -> None:
    done = run("grade", str(GOOD), "--json", "--seed", "987654321")
    assert "987654321" not in done.stdout
    report = json.loads(done.stdout)
    assert "hidden_seed" not in report["engine"]["config"]
    hidden = [f for f in report["frames"] if f["hidden"]]
    assert [f["set"] for f in hidden] == ["hidden #1", "hidden #2", "hidden #3", "hidden #4"]


def test_instructor_set_from_project_env_is_graded(tmp_path: Path) -> None:
    projected = run("project-env", "sun:theta=0.3,phi=1.0,radius=0.05,power=10", "--json")
    assert projected.returncode == 0, projected.stderr
    sets = tmp_path / "sun.json"
    sets.write_text(projected.stdout)
    assert json.loads(projected.stdout)["order"] == 2
    done = run("grade", str(GOOD), "--json", "--sets", str(sets))
    report = json.loads(done.stdout)
    names = [f["set"] for f in report["frames"] if not f["hidden"]]
    assert len(names) == 11 and names[-1].startswith("sun:")
    assert report["passed"] is True
    wrong = json.loads(run("grade", str(BAD), "--json", "--sets", str(sets)).stdout)
    assert not wrong["frames"][10]["passed"]


def test_accuracy_and_project_env_are_subcommands() -> None:
    assert "accuracy" in run("--help").stdout and "project-env" in run("--help").stdout
    table = run("project-env", "constant:value=1")
    assert table.returncode == 0 and "shcoeff" in table.stdout.lower()
