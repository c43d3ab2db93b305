"""Finding SUMO and running it through libsumo, one simulation per process.

SUMO comes from the eclipse-sumo wheel, which knows its own home (`sumo.SUMO_HOME`): nobody has to
set SUMO_HOME. libsumo is SUMO linked into this Python process; it is 10-45x faster than TraCI but
runs only one simulation per process, and a second `start` silently replaces the first. So every
start goes through :func:`start`, which remembers who owns the running simulation; an environment
checks :func:`owns` before touching it and raises :class:`SimulationTakenOver` otherwise.
Introduced in notebook 00.
"""

from __future__ import annotations

import contextlib
import os
from pathlib import Path

_owner: object | None = None  # whoever started the simulation that is running now


class SimulationTakenOver(RuntimeError):
    """Raised by an object whose libsumo simulation was replaced by a newer one."""


def sumo_home() -> Path:
    """SUMO's installation folder, as the eclipse-sumo wheel reports it."""
    import sumo  # the eclipse-sumo wheel; lazy: it sets SUMO_HOME on import, and libsumo adds ~0.2 s

    return Path(sumo.SUMO_HOME)


def binary(name: str) -> Path:
    """Path of a SUMO command-line tool (``sumo``, ``netconvert``...) from the wheel."""
    path = sumo_home() / "bin" / name
    if not path.exists():
        raise FileNotFoundError(f"SUMO tool {name!r} not found at {path}; reinstall eclipse-sumo.")
    return path


def libsumo():
    """The libsumo module, with SUMO_HOME set from the wheel first (nobody has to set it)."""
    os.environ.setdefault("SUMO_HOME", str(sumo_home()))
    import libsumo

    return libsumo


class _Flat:
    """``vehicle_getSpeed(id)`` and friends through libsumo's public API (the slow path)."""

    def __init__(self, module):
        self._module = module

    def __getattr__(self, name: str):
        domain, _, function = name.partition("_")
        return getattr(getattr(self._module, domain), function)


def fast():
    """libsumo's flat functions, ``vehicle_getSpeed(id)``, ``lane_getLastStepHaltingNumber(id)``...

    They are the C++ calls behind libsumo's Python wrappers (its private module ``_libsumo``), at
    half the cost per call; the kit's hot loops use them. This is the one place that touches the
    private module; should a libsumo release drop it, the same names go through the public API
    (a test says so loudly).
    """
    module = libsumo()
    raw = getattr(module, "_libsumo", None)
    return raw if hasattr(raw, "vehicle_getSpeed") else _Flat(module)


def start(args: list[str], owner: object) -> None:
    """Start a libsumo simulation with SUMO command-line `args` on behalf of `owner`.

    A simulation that is already running (someone else's or the owner's own) is closed first.
    """
    global _owner
    ls = libsumo()
    close()
    ls.start(["sumo", *args])
    _owner = owner


def owns(owner: object) -> bool:
    """True while `owner` started the simulation that is running now."""
    return _owner is not None and _owner is owner


def close(owner: object | None = None) -> None:
    """Close the running simulation (only if `owner` owns it, when an owner is given)."""
    global _owner
    if _owner is None or (owner is not None and _owner is not owner):
        return
    _owner = None
    try:
        libsumo().close()
    except Exception:  # already closed by SUMO itself (an error inside the simulation)
        pass


class StepHook:
    """Base of the recorders that run after every simulation second, used as a context manager.

    A subclass writes ``on_step()``; it runs inside SUMO's own step (a libsumo StepListener), so it
    sees every second inside ``env.step`` without changing the environment. An exception there is
    kept and raised when the ``with`` block ends: it must not cross into SUMO's C++ step.
    """

    def on_step(self) -> None:
        raise NotImplementedError

    def __enter__(self):
        ls = libsumo()
        if not ls.simulation.isLoaded():
            raise RuntimeError("no SUMO simulation is running; call env.reset() before recording.")
        hook, self._error = self, None

        class _Listener(ls.StepListener):
            def step(self, t):
                try:
                    hook.on_step()
                except BaseException as error:
                    hook._error = hook._error or error
                return True

        self._listener = _Listener()
        self._listener_id = ls.addStepListener(self._listener)
        return self

    def __exit__(self, *exc) -> None:
        with contextlib.suppress(Exception):  # the simulation may be gone already
            libsumo().removeStepListener(self._listener_id)
        self._listener = None
        if self._error is not None and exc[0] is None:
            raise RuntimeError(f"{type(self).__name__} failed during a simulation step: {self._error}") \
                from self._error
