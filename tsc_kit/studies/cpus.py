"""One CPU per cell: a study cell's process and its SUMO processes kept together on a CPU of their own.

An env and its SUMO process (:mod:`tsc_kit.sim.worker`) hand every decision back and forth. On two CPUs the
answer often wakes the other, idle, CPU, which is slow on a virtual machine; on one CPU it is a switch. On
the development machine (2 virtual CPUs, quiet) an isolated episode of the kit's intersection cost 0.38 s
pinned against 0.58-0.62 s free, interleaved (isolation's cost per decision 0.41-0.47 ms against 1.5-1.6 ms).
A cell claims a CPU with a lock file per CPU in the temp folder, so the cells of several studies on one
machine take different CPUs; when none is free the cell runs unpinned. Linux only (elsewhere: unpinned).
"""

from __future__ import annotations

import contextlib
import os
import tempfile
from collections.abc import Iterator


@contextlib.contextmanager
def one_cpu() -> Iterator[int | None]:
    """Run the block on one free CPU (its number), or unpinned (None); the affinity is restored after."""
    try:
        import fcntl  # (POSIX)
    except ImportError:
        fcntl = None
    if fcntl is None or not hasattr(os, "sched_setaffinity"):
        yield None
        return
    before = os.sched_getaffinity(0)
    for cpu in sorted(before) if len(before) > 1 else ():
        lock = open(os.path.join(tempfile.gettempdir(), f"tsc_kit_cpu{cpu}.lock"), "w")
        try:
            fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)  # held by another cell: the next CPU
        except OSError:
            lock.close()
            continue
        try:
            os.sched_setaffinity(0, {cpu})
            yield cpu
        finally:
            os.sched_setaffinity(0, before)
            lock.close()  # (closing releases the lock; so does the process's end)
        return
    yield None
