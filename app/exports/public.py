"""What a report looks like outside: hidden sets' secrets removed, the names of its images."""

from __future__ import annotations

import copy
from typing import Any

_SECRET_CONFIG_KEYS = ("hidden_seed", "extra_sets")


def public_report(report: dict[str, Any]) -> dict[str, Any]:
    """The report without what would let a student compute the hidden sets."""
    out = copy.deepcopy(report)
    config = out.get("engine", {}).get("config")
    if isinstance(config, dict):
        for key in _SECRET_CONFIG_KEYS:
            config.pop(key, None)
        if config.get("mesh"):
            config["mesh"] = str(config["mesh"]).replace("\\", "/").rsplit("/", 1)[-1]
    for diagnosis in out.get("diagnoses", []):
        detail = diagnosis.get("detail")
        if isinstance(detail, dict):
            detail.pop("traceback", None)
    # Hidden frames: pass or fail only.  Their errors, over repeated uploads, would let a
    # student estimate the hidden coefficients; instructors see them in batch results.
    out["frames"] = [
        {k: v for k, v in frame.items() if k in _HIDDEN_FRAME_KEYS} if frame.get("hidden") else frame
        for frame in out.get("frames", [])
    ]
    return out


_HIDDEN_FRAME_KEYS = ("set", "set_index", "hidden", "angle", "passed")


def image_names(report: dict[str, Any]) -> list[str]:
    """The images a grade has (drawn already or on demand): three per course frame."""
    if report.get("images"):
        return list(report["images"])
    if report.get("status") != "graded":
        return []
    names = []
    for k, frame in enumerate(report.get("frames", [])):
        if not frame.get("hidden"):
            names += [f"student-{k}", f"reference-{k}", f"difference-{k}"]
    return sorted(names)
