"""The project-env and accuracy commands, run in-process through their parsers."""

from __future__ import annotations

import argparse
import json
import math
import re
from pathlib import Path

import numpy as np
import pytest

from grader.commands.accuracy import add_accuracy_parser, run_accuracy
from grader.commands.project_env import add_project_env_parser, main, run_project_env
from grader.probes.mapfiles import write_envmap
from grader.sh.envmap import EnvMap


def parse(argv: list[str]) -> argparse.Namespace:
    """A parser set up as grader/cli.py will: subcommands registered by the modules."""
    parser = argparse.ArgumentParser(prog="grader")
    sub = parser.add_subparsers(dest="command", required=True)
    add_project_env_parser(sub)
    add_accuracy_parser(sub)
    return parser.parse_args(argv)


def test_project_env_json(capsys: pytest.CaptureFixture[str]) -> None:
    args = parse(["project-env", "constant:value=2", "--order", "3", "--json", "--height", "32"])
    assert args.handler is run_project_env
    assert run_project_env(args) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["order"] == 3 and len(data["coefficients"]) == 16
    c = np.array(data["coefficients"])
    np.testing.assert_allclose(c[0], 4 * math.sqrt(math.pi), rtol=1e-14)
    assert np.abs(c[1:]).max() < 1e-2  # O(h²) at 32 rows (test_sh_project)


def test_project_env_c_table(capsys: pytest.CaptureFixture[str]) -> None:
    spec = "sun:theta=0.3,phi=1.0,radius=0.05,power=10"
    assert main([spec, "--height", "64"]) == 0
    text = capsys.readouterr().out
    assert text.startswith("static const GLfloat shcoeff[][9][3] =")
    rows = re.findall(r"\{ *(-?\d+\.\d+)f, *(-?\d+\.\d+)f, *(-?\d+\.\d+)f \}.*// (L\S+)", text)
    assert [r[3] for r in rows] == [
        "L00",
        "L1-1",
        "L10",
        "L11",
        "L2-2",
        "L2-1",
        "L20",
        "L21",
        "L22",
    ]
    # L00 of a sun of power 10 is 10·Y00, whatever its direction.
    assert float(rows[0][0]) == pytest.approx(10 * 0.282095, abs=2e-6)
    # theta = 0.3 from +y: the sun is near the top, so L1-1 (the y band) dominates.
    band1 = [float(r[0]) for r in rows[1:4]]
    assert band1[0] == max(band1) > 4.0


def test_project_env_reads_files_and_reports_bad_ones(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    pixels = np.full((16, 32, 3), 0.25, dtype=np.float32)
    write_envmap(tmp_path / "grey.exr", EnvMap(pixels))
    assert main([str(tmp_path / "grey.exr"), "--json", "--order", "0"]) == 0
    value = json.loads(capsys.readouterr().out)["coefficients"][0][0]
    assert value == pytest.approx(0.25 * 2 * math.sqrt(math.pi), rel=1e-6)  # float32 map
    pixels[5, 6, 1] = np.nan
    write_envmap(tmp_path / "nan.exr", EnvMap(pixels))
    assert main([str(tmp_path / "nan.exr")]) == 1
    err = capsys.readouterr().err
    assert "1 NaN" in err and "row 5, column 6, channel 1" in err
    assert main(["no-such-file.hdr"]) == 1
    assert main(["constant:value=1", "--order", "65"]) == 2


def test_accuracy_quick_writes_report_and_plots(tmp_path: Path) -> None:
    sky = np.ones((16, 32, 3), dtype=np.float32)
    sky[:8] = 2.0  # brighter above the horizon
    write_envmap(tmp_path / "sky.exr", EnvMap(sky))
    args = parse(["accuracy", "--quick", "--out", str(tmp_path), "--env", str(tmp_path / "sky.exr")])
    assert args.handler is run_accuracy
    assert run_accuracy(args) == 0
    report = (tmp_path / "accuracy.md").read_text(encoding="utf-8")
    assert "python -m grader accuracy" in report
    for name in ("error_vs_order.png", "ringing.png", "kernel_energy.png"):
        data = (tmp_path / "accuracy" / name).read_bytes()
        assert data.startswith(b"\x89PNG") and len(data) > 5000
        assert f"accuracy/{name}" in report
    # One row per environment in each table, nine orders per row.
    table = report.split("## Mean relative error (%)")[1].split("##")[0]
    rows = [line for line in table.splitlines() if line.startswith("| ") and "L=0" not in line]
    assert len(rows) == 6 and all(line.count("|") == 11 for line in rows)
    assert any(line.startswith("| sky.exr |") for line in rows)
    constant = next(line for line in rows if line.startswith("| constant"))
    # Constant light: every order is exact up to the quadrature floor (16-row maps).
    assert all(float(v) < 1.0 for v in constant.split("|")[2:-1])


def test_accuracy_measures_real_probes_of_a_folder(tmp_path: Path) -> None:
    from tests.utils.probes import angular_probe, face_image, grace_cathedral

    probes = tmp_path / "probes"
    (probes / "lab_faces").mkdir(parents=True)
    write_envmap(probes / "grace_probe.hdr", EnvMap(angular_probe(grace_cathedral(), 32, 0.3)))
    faces = {"px": "+X", "nx": "-X", "py": "+Y", "ny": "-Y", "pz": "+Z", "nz": "-Z"}
    for name, face in faces.items():
        image = face_image(grace_cathedral(), face, 8, 0.3)
        write_envmap(probes / "lab_faces" / f"{name}.hdr", EnvMap(image))
    (probes / "README.md").write_text("not a probe")
    args = parse(["accuracy", "--quick", "--out", str(tmp_path / "out"), "--probes", str(probes)])
    assert run_accuracy(args) == 0
    report = (tmp_path / "out" / "accuracy.md").read_text(encoding="utf-8")
    assert f"--probes {probes}" in report and "Measured on 2 real light probes" in report
    table = report.split("## Mean relative error (%)")[1].split("##")[0]
    assert "| grace_probe.hdr (real) |" in table and "| lab_faces (real) |" in table
    assert "README" not in table
