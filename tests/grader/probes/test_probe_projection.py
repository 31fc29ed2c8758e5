"""Projection of an uploaded probe in a child process under time and memory limits."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from grader.bounded import ChildLimits
from grader.errors import ProjectionError
from grader.probes.mapfiles import write_envmap
from grader.probes.projection import project_probe_file
from grader.sh.envmap import EnvMap
from tests.utils.probes import angular_probe, grace_cathedral, with_offset

LIMITS = ChildLimits(timeout_s=120, memory_limit_mb=2048)


def test_a_probe_is_projected_in_a_child(tmp_path: Path) -> None:
    path = tmp_path / "grace_probe.hdr"
    write_envmap(path, EnvMap(angular_probe(grace_cathedral(), 64, 0.2)))
    probe = project_probe_file(path, limits=LIMITS)
    assert (probe.layout, probe.width, probe.height, probe.order) == ("angular", 64, 64, 2)
    assert np.abs(np.array(probe.coefficients) - with_offset(grace_cathedral(), 0.2)).max() < 3e-3


def test_bad_maps_memory_and_time_are_reported_by_kind(tmp_path: Path) -> None:
    junk = tmp_path / "junk.hdr"
    junk.write_bytes(b"#?RADIANCE\n\n-Y 4 +X 7\n" + bytes(10))
    with pytest.raises(ProjectionError) as bad:
        project_probe_file(junk, limits=LIMITS)
    assert bad.value.kind == "bad_map" and "junk.hdr" in str(bad.value)
    # A run-length header for 16000 × 16000 pixels in a file just long enough to hold them
    # (2 bytes per run of 127): 1 GB to decode from 16 MB, over a 768 MiB limit that a
    # small probe fits.
    tight = ChildLimits(timeout_s=120, memory_limit_mb=768)
    small = tmp_path / "small_probe.hdr"
    write_envmap(small, EnvMap(angular_probe(grace_cathedral(), 32, 0.2)))
    assert project_probe_file(small, limits=tight).layout == "angular"
    huge = tmp_path / "huge.hdr"
    huge.write_bytes(b"#?RADIANCE\n\n-Y 16000 +X 16000\n" + bytes([2, 2, 62, 128]) + bytes(16000 * 1012))
    with pytest.raises(ProjectionError) as memory:
        project_probe_file(huge, limits=tight)
    assert memory.value.kind == "too_large"
    square = tmp_path / "square.pfm"
    write_envmap(square, EnvMap(np.ones((32, 32, 3))))
    with pytest.raises(ProjectionError, match="--layout") as unknown:
        project_probe_file(square, limits=LIMITS)
    assert unknown.value.kind == "bad_layout" and unknown.value.text is not None
    assert "mirrorball" in unknown.value.text.en and "レイアウト" in unknown.value.text.ja
    with pytest.raises(ProjectionError) as slow:
        project_probe_file(junk, limits=ChildLimits(timeout_s=0.001))
    assert slow.value.kind == "timeout"
