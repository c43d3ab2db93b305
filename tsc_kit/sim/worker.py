"""Every episode's SUMO in a clean process of its own: the same seed gives the same episode, envs live side by side.

libsumo keeps state between simulations of one process: on RESCO's cologne1 the same seed gave another
hour after earlier ones (38.54 s or 39.04 s of time loss, ``benchmarks/check_repeat.py``), while the
first simulation of a fresh process always repeats. And it runs one simulation per process. So each
episode's :class:`~tsc_kit.sim.run.SumoRun` runs in a process of its own, forked from a *zygote*: a
process started once (per process that uses the kit) with the kit and libsumo imported and SUMO never
started, and ``PYTHONHASHSEED=0``. Every fork starts from the same memory, whatever ran before, in
this process or the zygote's other children. Only decisions and their results cross the pipe (the
Snapshots, the clocks' counters; the per-second work stays beside SUMO); :class:`SimulationProcess` has
SumoRun's methods; its child runs on the CPUs this process may use (a study cell pins both to one:
:mod:`tsc_kit.studies.cpus`; elsewhere both ends poll a little before sleeping on the pipe). A child
ends with its episode's process (at the next ``reset()`` or ``close()``), and exits by itself when
this process ends. An interrupt while it works (or a crash inside SUMO) ends the child, never this
process: the env then says so, and ``env.resume()`` replays the episode.

The zygote is ``python -c "from tsc_kit.sim.worker import zygote_main; zygote_main(FD)"``, serving
fork requests on socket FD.
"""

from __future__ import annotations

import gc
import os
import pickle
import signal
import socket
import subprocess
import sys
import time
import traceback
from multiprocessing.connection import Connection

import cloudpickle  # (stable-baselines3 needs it too) functions and hooks defined in a notebook

from . import sumo

_FAST = {"decide"}  # calls whose messages are plain data: pickle, not cloudpickle (the hot path)
# How long a waiting end polls before it sleeps: on a VM a sleeping vCPU is slow to wake (an answer cost
# ~0.2 ms more, a decision ~0.5 ms: benchmarks/bench_isolation.py), so the parent polls while SUMO steps,
# and the child while the agent chooses. Not when pinned to one CPU (a study cell): both ends share it.
# (Module settings: 0 turns polling off for envs made after.)
PARENT_SPIN_S, CHILD_SPIN_S = 0.003, 0.001


def _spin_s(seconds: float) -> float:
    """`seconds` if this process may run on more than one CPU, else 0."""
    try:
        return seconds if len(os.sched_getaffinity(0)) > 1 else 0.0
    except AttributeError:  # (no affinity on this platform)
        return seconds


def _receive(conn: Connection, spin_s: float) -> bytes:
    """The next message, polled for up to `spin_s` before sleeping on it."""
    if spin_s:
        end = time.perf_counter() + spin_s
        while not conn.poll(0) and time.perf_counter() < end:
            os.sched_yield()  # whatever else waits for this CPU runs first
    return conn.recv_bytes()


class SimulationProcess:
    """A :class:`~tsc_kit.sim.run.SumoRun` in a forked clean process; the same methods, through a pipe."""

    def __init__(self, run) -> None:
        self._conn, self._pid = _zygote().fork()
        _same_cpus(self._pid)
        self._spin_s = _spin_s(PARENT_SPIN_S)
        self._call("adopt", run, _spin_s(CHILD_SPIN_S))  # (the child runs on our CPUs)

    def start(self, args, episode_seed):
        snapshots = self._call("start", args, episode_seed)
        sumo.track(self)  # StepHooks and capture_frame() reach the simulation started last
        return snapshots

    def decide(self, greens):
        return self._call("decide", greens)

    def recorded(self, running: bool):
        return self._call("recorded", running)

    def call(self, function, *args):
        return self._call("call", function, *args)

    def attach(self, hook) -> int:
        return self._call("attach", hook)

    def detach(self, key: int):
        return self._call("detach", key)

    def owns(self) -> bool:
        """True while the process lives (it runs nothing but this simulation)."""
        return self._conn is not None

    def close(self) -> None:
        if self._conn is None:
            return
        try:
            self._conn.send_bytes(b"p" + pickle.dumps(("close", ())))
            self._conn.recv_bytes()
        except (OSError, EOFError):
            pass
        self._end()

    def _call(self, name: str, *args):
        if self._conn is None:
            raise sumo.SimulationGone("this environment's SUMO process has ended (interrupted, or SUMO failed): "
                                      "call env.resume() to replay the episode to where it was, or env.reset().")
        fast = name in _FAST
        try:
            self._conn.send_bytes((b"p" + pickle.dumps((name, args))) if fast else
                                  (b"c" + cloudpickle.dumps((name, args))))
            ok, value = pickle.loads(_receive(self._conn, self._spin_s if fast else 0.0))
        except BaseException as error:  # an interrupt or a dead child: never leave the pipe half-read
            self._end(kill=True)
            if isinstance(error, (EOFError, OSError)):
                raise sumo.SimulationGone(f"SUMO's process ended during {name}() (see SUMO's message above, on "
                                          "the terminal); call env.reset() to start again.") from None
            raise
        if not ok:
            raise value
        return value

    def _end(self, kill: bool = False) -> None:
        conn, self._conn = self._conn, None
        if kill:
            try:
                os.kill(self._pid, signal.SIGKILL)
            except OSError:
                pass
        if conn is not None:
            conn.close()

    def __del__(self):
        self._end(kill=True)


def _same_cpus(pid: int) -> None:
    """Let process `pid` run on the CPUs this process may use (the zygote forked it with its own); Linux."""
    try:
        os.sched_setaffinity(pid, os.sched_getaffinity(0))
    except (AttributeError, OSError):
        pass


# ----------------------------------------------------------------------------- the zygote, seen from here
class _Zygote:
    """The process the episodes' processes fork from, started once per process (and after a fork).

    It keeps one child forked ahead: a reset takes it and asks for the next, which is forked while the
    episode runs."""

    def __init__(self) -> None:
        ours, theirs = socket.socketpair(socket.AF_UNIX, socket.SOCK_STREAM)
        environment = dict(os.environ, PYTHONHASHSEED="0")
        main = f"from tsc_kit.sim.worker import zygote_main; zygote_main({theirs.fileno()})"
        self.process = subprocess.Popen([sys.executable, "-c", main],
                                        pass_fds=[theirs.fileno()], env=environment, stdin=subprocess.DEVNULL)
        theirs.close()
        self.socket, self.owner = ours, os.getpid()
        self.socket.sendall(b"f")  # the first child, forked as soon as the zygote has imported the kit

    def fork(self) -> tuple[Connection, int]:
        """A new child (the one forked ahead): its connection and pid."""
        message, fds, _, _ = socket.recv_fds(self.socket, 32, 1)
        if not fds:
            raise RuntimeError("the kit's SUMO zygote process failed to start (see its message above); "
                               "check that `from tsc_kit.sim.worker import zygote_main` imports here.")
        self.socket.sendall(b"f")  # the next one
        return Connection(fds[0]), int(message)

    def alive(self) -> bool:
        return self.owner == os.getpid() and self.process.poll() is None


_the_zygote: _Zygote | None = None


def _zygote() -> _Zygote:
    """This process's zygote, started if needed (an env calls it when made, so the start overlaps)."""
    global _the_zygote
    if _the_zygote is None or not _the_zygote.alive():
        _the_zygote = _Zygote()
    return _the_zygote


def in_clean_process(function, *args):
    """``function(*args)`` in a fresh child of the zygote, where SUMO never ran before; its result."""
    process = SimulationProcess(_Caller())
    try:
        return process.call(function, *args)
    finally:
        process.close()


class _Caller:
    """What :func:`in_clean_process` runs: only calls."""

    def call(self, function, *args):
        return function(*args)

    def close(self) -> None:
        pass


def warm_up() -> None:
    """Start this process's zygote now, if it is not running (it imports the kit, ~1.5 s, meanwhile)."""
    _zygote()


# ----------------------------------------------------------------------------- the zygote and its children
def _serve(conn: Connection) -> None:
    """A child: run one SumoRun's calls until closed (or this process's parent is gone)."""
    run, spin_s = None, 0.0
    while True:
        try:
            data = _receive(conn, spin_s)
        except (EOFError, OSError):
            return
        name, args = (pickle if data[:1] == b"p" else cloudpickle).loads(data[1:])
        try:
            if name == "adopt":
                (run, spin_s), value = args, None
            else:
                value = getattr(run, name)(*args)
            reply = (True, value)
        except BaseException as error:
            reply = (False, _portable(error))
        try:
            payload = cloudpickle.dumps(reply) if name in ("call", "detach") else pickle.dumps(reply)
        except Exception as error:
            payload = pickle.dumps((False, RuntimeError(f"{name}() returned what cannot leave SUMO's process: "
                                                        f"{error}")))
        conn.send_bytes(payload)
        if name == "close":
            return


def _portable(error: BaseException) -> BaseException:
    """`error` as it can cross the pipe: itself if it pickles, else a RuntimeError with its traceback."""
    try:
        pickle.loads(pickle.dumps(error))
        return error
    except Exception:
        text = "".join(traceback.format_exception(error))
        return RuntimeError(f"{type(error).__name__} in SUMO's process: {error}\n{text}")


def _request(control: socket.socket) -> bool:
    """Wait for the next fork request (b"f"); False once the process that started the zygote is gone."""
    try:
        return bool(control.recv(1))
    except OSError:
        return False


def zygote_main(fd: int) -> None:
    """The zygote: serve fork requests on socket `fd` until the process that started it is gone."""
    import tsc_kit  # noqa: F401  everything a child unpickles, imported once here

    sumo.libsumo()  # SUMO loaded, never started
    gc.collect()
    gc.freeze()  # the children's collections skip what is here: fewer of its pages copied into each child
    signal.signal(signal.SIGCHLD, signal.SIG_IGN)  # the children reap themselves
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # an interrupt is the parent's: it ends the child it waits on
    control = socket.socket(fileno=fd)
    while _request(control):
        ours, theirs = socket.socketpair(socket.AF_UNIX, socket.SOCK_STREAM)
        pid = os.fork()
        if pid == 0:
            signal.signal(signal.SIGCHLD, signal.SIG_DFL)  # (SIGINT stays ignored)
            control.close()
            theirs.close()
            try:
                _serve(Connection(ours.detach()))
            finally:
                os._exit(0)
        ours.close()
        socket.send_fds(control, [str(pid).encode()], [theirs.fileno()])
        theirs.close()

