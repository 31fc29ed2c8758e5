"""Processes as /proc shows them: what a test started, and what is left of it."""

from __future__ import annotations

import multiprocessing
import os
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path


def descendants(pid: int) -> list[int]:
    """Every process below `pid`, read from /proc (children of children included)."""
    parents: dict[int, list[int]] = {}
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            fields = (entry / "stat").read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        parents.setdefault(int(fields[1]), []).append(int(entry.name))
    found, stack = [], [pid]
    while stack:
        for child in parents.get(stack.pop(), []):
            found.append(child)
            stack.append(child)
    return found


def _stat(pid: int) -> list[str] | None:
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    except OSError:
        return None


def running(pid: int) -> bool:
    """Alive and not a zombie (a container's init may never reap what it inherits)."""
    fields = _stat(pid)
    return fields is not None and fields[0] != "Z"


def group_members(group: int) -> list[int]:
    """Live processes of a process group (what `killpg` would reach), zombies aside."""
    pids = [int(e.name) for e in Path("/proc").iterdir() if e.name.isdigit()]
    return [pid for pid in pids if (f := _stat(pid)) is not None and f[0] != "Z" and int(f[3]) == group]


def _spin() -> None:
    while True:
        pass


@contextmanager
def busy_cores() -> Iterator[int]:
    """One busy process per core while the block runs: crash and fairness tests must hold
    with every core taken.  Entered once the test's servers and workers are up, so the
    cores are taken for what the test checks, not for starting them.  Yields how many run."""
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
