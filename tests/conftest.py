"""Shared fixtures: the one place that creates GL contexts and engines.

Every GL-using test goes through `engine` (one warm context for the session) and
the `gl_clean` check, so a test that leaves a GL error behind fails where it happened.
"""

from __future__ import annotations

import multiprocessing
import os
from collections.abc import Iterator
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
COURSE_DATA = ROOT.parent / "shared" / "ggsample10"  # the course's files, never committed


@pytest.fixture(scope="session")
def engine():  # type: ignore[no-untyped-def]
    from grader import Engine

    return Engine()


@pytest.fixture()
def gl_clean(engine) -> Iterator[None]:  # type: ignore[no-untyped-def]
    assert engine.ctx.error == "GL_NO_ERROR"
    yield
    assert engine.ctx.error == "GL_NO_ERROR"


@pytest.fixture(scope="session")
def bunny_path() -> Path:
    path = COURSE_DATA / "bunny.obj"
    if not path.exists():
        pytest.skip("the course's bunny.obj is not beside the checkout (../shared/ggsample10)")
    return path


def gpu_available() -> bool:
    """True when the engine's context runs on real hardware rather than llvmpipe."""
    from grader import create_gl_context, gl_info

    ctx = create_gl_context()
    try:
        renderer = gl_info(ctx)["gl_renderer"].lower()
    finally:
        ctx.release()
    return not any(soft in renderer for soft in ("llvmpipe", "softpipe", "swrast", "lavapipe"))


def _spin() -> None:
    while True:
        pass


@pytest.fixture()
def cpu_hogs() -> Iterator[int]:
    """One busy process per core for the test's duration: crash and fairness tests must
    hold with every core taken.  Yields how many run."""
    count = os.cpu_count() or 1
    hogs = [multiprocessing.get_context("fork").Process(target=_spin, daemon=True) for _ in range(count)]
    for hog in hogs:
        hog.start()
    try:
        yield count
    finally:
        for hog in hogs:
            hog.kill()
        for hog in hogs:
            hog.join(timeout=5)
