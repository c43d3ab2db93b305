"""Finding SUMO and running it through libsumo, one simulation per process.

SUMO comes from the eclipse-sumo wheel, which knows its own home (`sumo.SUMO_HOME`): nobody has to
set SUMO_HOME. libsumo is SUMO linked into this Python process; it is 10-45x faster than TraCI but
runs only one simulation per process, and a second `start` silently replaces the first. So every
start goes through :func:`start`, which remembers who owns the running simulation; a run checks
:func:`owns` before touching it, and an env in this process (``isolated=False``) raises
:class:`SimulationTakenOver` otherwise. The kit's envs run each episode in a process of its own
(:mod:`tsc_kit.sim.worker`); :func:`current` is the simulation started last, in this process or in
such a worker, which :class:`StepHook` recorders and ``capture_frame()`` reach. Introduced in notebook 00.
"""

from __future__ import annotations

import contextlib
import os
import weakref
from pathlib import Path

_owner: object | None = None  # whoever started the simulation that is running now in this process
_current = None  # a weak reference to the simulation started last (here or in a worker process)


class SimulationGone(RuntimeError):
    """Raised by an environment whose simulation is no longer there (its process ended, or replaced)."""


class SimulationTakenOver(SimulationGone):
    """Raised by an object whose libsumo simulation (in this process) was replaced by a newer one."""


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
    track(owner)


def track(run) -> None:
    """`run` (a :class:`~tsc_kit.sim.run.SumoRun` or a worker's) is the simulation started last."""
    global _current
    _current = weakref.ref(run) if hasattr(run, "owns") else None  # a plain start (a benchmark's) is no run


def current():
    """The simulation started last, if it still runs (None otherwise): what a StepHook attaches to."""
    run = _current() if _current is not None else None
    return run if run is not None and run.owns() else None


def owns(owner: object) -> bool:
    """True while `owner` started the simulation that is running now."""
    return _owner is not None and _owner is owner


def close(owner: object | None = None) -> None:
    """Close the running simulation of this process (only if `owner` owns it, when an owner is given);
    without an owner, no simulation is the current one any more."""
    global _owner, _current
    if owner is None:
        _current = None
    if _owner is None or (owner is not None and _owner is not owner):
        return
    _owner = None
    try:
        libsumo().close()
    except Exception:  # already closed by SUMO itself (an error inside the simulation)
        pass


class StepHook:
    """Base of the recorders that run after every simulation second, used as a context manager.

    A subclass writes ``on_step()`` (and, if it needs to, ``on_attach()``, run once when it starts);
    both run where SUMO runs, inside SUMO's own step (a libsumo StepListener), so the hook sees every
    second inside ``env.step`` without changing the environment. It attaches to the simulation started
    last (:func:`current`); the kit's envs run theirs in a process of their own, so the hook travels there
    (pickled: keep its state plain data) and comes back with what it recorded when the ``with`` block
    ends. An exception inside it is kept and raised then: it must not cross into SUMO's C++ step.
    """

    def on_step(self) -> None:
        raise NotImplementedError

    def on_attach(self) -> None:
        """Runs once where SUMO runs, when the hook starts (e.g. to record the current second)."""

    def __enter__(self):
        run = current()
        if run is None:
            raise RuntimeError("no SUMO simulation is running; call env.reset() before recording.")
        self._error, self._listener, self._run = None, None, None
        self._key = run.attach(self)
        self._run = run
        return self

    def __exit__(self, *exc) -> None:
        run, self._run = self._run, None
        there = self
        with contextlib.suppress(SimulationGone, KeyError):  # the simulation may be gone already
            there = run.detach(self._key)
        if there is not self:  # it ran in a worker process: what it recorded there
            self.__dict__.update({k: v for k, v in vars(there).items() if k != "_run"})
        if self._error is not None and exc[0] is None:
            raise RuntimeError(f"{type(self).__name__} failed during a simulation step: {self._error}") \
                from self._error

    # where SUMO runs (tsc_kit.sim.run.SumoRun.attach / detach)
    def _install(self) -> None:
        ls = libsumo()
        hook = self

        class _Listener(ls.StepListener):
            def step(self, t):
                try:
                    hook.on_step()
                except BaseException as error:
                    hook._error = hook._error or error
                return True

        try:
            self.on_attach()
        except BaseException as error:
            self._error = error
        self._listener = _Listener()
        self._listener_id = ls.addStepListener(self._listener)

    def _uninstall(self) -> None:
        with contextlib.suppress(Exception):  # the simulation may be gone already
            libsumo().removeStepListener(self._listener_id)
        self._listener = None

    def __getstate__(self):
        return {k: v for k, v in vars(self).items() if k not in ("_run", "_listener")}
