"""grader.run_bounded: one function in a child process, its answer, its exception, or
the bound it hit (time, memory, a crash), and never a child left running."""

from __future__ import annotations

import os
import signal

import pytest

from grader import BoundExceeded, ChildLimits, run_bounded

LIMITS = ChildLimits(timeout_s=120, memory_limit_mb=1024)


class NeedsTwo(Exception):
    """Pickles but does not unpickle (its __init__ takes other arguments than its args)."""

    def __init__(self, what: str, where: int) -> None:
        super().__init__(f"{what} at {where}")


def _square(x: int) -> tuple[int, int]:
    return x * x, os.getpid()


def _fail(message: str) -> None:
    raise ValueError(message)


def _fail_oddly() -> None:
    raise NeedsTwo("odd", 3)


def _spin() -> None:
    while True:
        pass


def _eat_memory() -> bytes:
    return bytes(2 * 1024 * 1024 * 1024)  # 2 GiB, over the 1 GiB limit


def _die() -> None:
    os.kill(os.getpid(), signal.SIGKILL)


def test_the_answer_comes_from_a_child() -> None:
    value, pid = run_bounded(_square, 7, limits=LIMITS)
    assert value == 49 and pid != os.getpid()


def test_the_targets_exception_is_raised_here() -> None:
    with pytest.raises(ValueError, match="no such line"):
        run_bounded(_fail, "no such line", limits=LIMITS)
    with pytest.raises(RuntimeError, match="NeedsTwo: odd at 3"):
        run_bounded(_fail_oddly, limits=LIMITS)


def test_each_bound_is_reported_by_kind() -> None:
    with pytest.raises(BoundExceeded) as slow:
        run_bounded(_spin, limits=ChildLimits(timeout_s=0.5, memory_limit_mb=1024))
    assert slow.value.kind == "timeout" and "0.5 s" in str(slow.value)
    with pytest.raises(BoundExceeded) as big:
        run_bounded(_eat_memory, limits=LIMITS)
    assert big.value.kind == "too_large" and "1024 MiB" in str(big.value)
    with pytest.raises(BoundExceeded) as dead:
        run_bounded(_die, limits=LIMITS)
    assert dead.value.kind == "crashed" and "-9" in str(dead.value)


def test_no_child_is_left_running() -> None:
    import multiprocessing

    before = set(multiprocessing.active_children())  # other tests' pools, in this process
    with pytest.raises(BoundExceeded):
        run_bounded(_spin, limits=ChildLimits(timeout_s=0.2, memory_limit_mb=None))
    assert set(multiprocessing.active_children()) <= before
