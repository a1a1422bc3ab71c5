"""One sweep task: a CLI command's ``--json`` document for one part at one mu,
computed in a forked child under a time limit (docs/sweep.md).

The document is produced by the command line itself (:func:`exactgrasp.cli.main`
called in process with ``--json``), so a sweep's ``result`` column is exactly
what ``exactgrasp TASK PART ... --json`` prints: the same functions, the same
fields, the same exact strings.  Which command a task runs:

===========  ======================================  ==========================================
task         mu = 0                                  mu > 0
===========  ======================================  ==========================================
grasp        ``grasp P --json`` (zero friction)      ``grasp P --model deterministic --mu MU``
frictional   ``frictional P --mu 0``                 ``frictional P --mu MU``
bounds       ``bounds P`` (independent of mu: computed once, one row per mu)
plan         ``plan P --json`` (zero friction)       ``plan P --model deterministic --mu MU``
dual         ``dual P --mu 0``                       ``dual P --mu MU`` (reading "path")
===========  ======================================  ==========================================

The deterministic model is read "path" (the default reading,
docs/conventions.md).  Each task runs in a child forked from the worker
process (which has imported the library once: no interpreter start per task);
a child that overruns its time limit is killed (SIGKILL) and gives a
``timeout`` row; a user error (a bad part file: one line, exit 2) and an
internal error give an ``error`` row with the one-line message.
"""
from __future__ import annotations

import hashlib
import io
import os
import pickle
import select
import shutil
import signal
import sys
import tempfile
import time
from enum import Enum
from fractions import Fraction

__all__ = ["TASKS", "MU_INDEPENDENT", "Status", "task_argv", "task_key", "run_forked", "run_unit", "Unit",
           "ROW_FIELDS"]

#: the tasks a sweep knows, in their documented order
TASKS = ("grasp", "frictional", "bounds", "plan", "dual")
#: tasks whose result does not depend on mu (computed once per part)
MU_INDEPENDENT = frozenset({"bounds"})
#: the columns of a sweep's result table, in order
ROW_FIELDS = ("part", "mu", "task", "status", "error", "seconds", "result", "key")


class Status(str, Enum):
    """How a task ended."""

    OK = "ok"
    ERROR = "error"
    TIMEOUT = "timeout"


def task_argv(task: str, path: str, mu: Fraction) -> list:
    """The command line (without the program name) that computes ``task``.

    >>> task_argv("plan", "a.json", Fraction(0))
    ['plan', 'a.json', '--json']
    >>> task_argv("grasp", "a.json", Fraction(1, 4))
    ['grasp', 'a.json', '--model', 'deterministic', '--mu', '1/4', '--json']
    """
    m = str(mu)
    if task in ("grasp", "plan"):
        if mu == 0:
            return [task, path, "--json"]
        return [task, path, "--model", "deterministic", "--mu", m, "--json"]
    if task in ("frictional", "dual"):
        return [task, path, "--mu", m, "--json"]
    if task == "bounds":
        return ["bounds", path, "--json"]
    raise ValueError(f"unknown task {task!r}")


def task_key(filename: str, data: bytes, mu, task: str, version: str) -> str:
    """The idempotent key of one row: a hash of the part's file name and bytes,
    mu (exact string), the task and the library version.

    >>> task_key("a.json", b"{}", "1/4", "grasp", "0.1.0") == task_key("a.json", b"{}", "1/4", "grasp", "0.1.0")
    True
    """
    h = hashlib.sha256()
    for chunk in (os.path.basename(filename).encode(), data, str(mu).encode(), task.encode(), version.encode()):
        h.update(len(chunk).to_bytes(8, "big"))
        h.update(chunk)
    return h.hexdigest()[:40]


def _one_line(text) -> str:
    return " ".join(str(text).split())


def _cli_json(argv) -> dict:
    """Run the CLI in this process on ``argv``: {status, error, result}."""
    from ..cli import main

    out, err = io.StringIO(), io.StringIO()
    old = sys.stdout, sys.stderr
    sys.stdout, sys.stderr = out, err
    try:
        code = main(list(argv))
    finally:
        sys.stdout, sys.stderr = old
    if code == 0:
        return {"status": Status.OK.value, "error": "", "result": out.getvalue()}
    lines = [ln for ln in err.getvalue().splitlines() if ln.strip()]
    msg = lines[-1] if lines else f"exit status {code}"
    prefix = "exactgrasp: "
    if msg.startswith(prefix):
        msg = msg[len(prefix):]
    if msg.startswith("error: "):
        msg = msg[len("error: "):]
    return {"status": Status.ERROR.value, "error": _one_line(msg), "result": ""}


def _own_group_dying_with_parent(parent):
    """In a task's child: lead a process group of its own (so that a timeout
    kills whatever the task started, too) and, on Linux, die with the worker
    that forked it (a killed worker leaves no task running)."""
    try:
        os.setpgid(0, 0)
    except OSError:
        pass
    try:
        import ctypes

        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(1, signal.SIGKILL, 0, 0, 0)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass
    if os.getppid() != parent:  # the worker died before the line above
        os._exit(1)


def _kill_group(pid, reaped=False):
    """SIGKILL the task's process group; before the child is reaped (its pid
    cannot be reused yet) the child itself when it has no group of its own."""
    try:
        os.killpg(pid, signal.SIGKILL)
        return
    except OSError:
        pass
    if not reaped:
        try:
            os.kill(pid, signal.SIGKILL)
        except OSError:
            pass


def run_forked(fn, timeout=None) -> dict:
    """``fn()`` (returning a picklable dict) in a forked child; its dict plus
    ``seconds``.  Past ``timeout`` seconds the child is killed and the status is
    ``timeout``; a child that dies without an answer gives an ``error``."""
    r, w = os.pipe()
    t0 = time.monotonic()
    parent = os.getpid()
    pid = os.fork()
    if pid == 0:  # the child
        status = 0
        try:
            os.close(r)
            _own_group_dying_with_parent(parent)
            signal.signal(signal.SIGINT, signal.SIG_DFL)
            signal.signal(signal.SIGTERM, signal.SIG_DFL)
            try:
                payload = fn()
            except BaseException as e:  # noqa: BLE001 - every failure becomes an error row
                payload = {"status": Status.ERROR.value, "result": "",
                           "error": _one_line(f"internal error: {type(e).__name__}: {e}")}
            try:
                data = pickle.dumps(payload)
            except Exception as e:  # noqa: BLE001 - an answer that cannot be sent back is an error
                data = pickle.dumps({"status": Status.ERROR.value, "result": "",
                                     "error": _one_line(f"internal error: the answer cannot be sent: {e}")})
            view = memoryview(data)
            while view:
                n = os.write(w, view)
                view = view[n:]
        except BaseException:  # pragma: no cover - nothing may escape a forked child
            status = 1
        finally:
            os._exit(status)
    os.close(w)
    chunks, killed = [], False
    try:
        while True:
            remaining = None if timeout is None else timeout - (time.monotonic() - t0)
            if remaining is not None and remaining <= 0:
                killed = True
                _kill_group(pid)
                break
            ready, _, _ = select.select([r], [], [], remaining)
            if not ready:
                continue
            data = os.read(r, 1 << 16)
            if not data:
                break
            chunks.append(data)
    finally:
        os.close(r)
        _, st = os.waitpid(pid, 0)
        _kill_group(pid, reaped=True)  # anything the task started and left behind
    seconds = time.monotonic() - t0
    if killed:
        return {"status": Status.TIMEOUT.value, "result": "", "seconds": seconds,
                "error": f"over the time limit of {timeout:g} s (the task's process was killed)"}
    try:
        payload = pickle.loads(b"".join(chunks))
    except Exception:  # noqa: BLE001 - nothing (or half an answer) came back
        why = (f"killed by signal {os.WTERMSIG(st)}" if os.WIFSIGNALED(st) else f"exit status {os.WEXITSTATUS(st)}")
        payload = {"status": Status.ERROR.value, "result": "",
                   "error": f"the task's process died without an answer ({why})"}
    payload["seconds"] = seconds
    return payload


class Unit:
    """One piece of work sent to a worker: one part, one task, the mu values
    it answers (one, or all of them for a mu-independent task), the row keys."""

    __slots__ = ("label", "filename", "data", "task", "mus", "keys", "timeout")

    def __init__(self, label, filename, data, task, mus, keys, timeout):
        self.label, self.filename, self.data, self.task = label, filename, data, task
        self.mus, self.keys, self.timeout = tuple(mus), tuple(keys), timeout

    @property
    def key(self) -> str:
        return self.keys[0] if len(self.keys) == 1 else hashlib.sha256("".join(self.keys).encode()).hexdigest()[:40]

    def __getstate__(self):
        return {s: getattr(self, s) for s in self.__slots__}

    def __setstate__(self, state):
        for k, v in state.items():
            setattr(self, k, v)


_WARM = False


def warm_up():
    """Import everything a task may need, once per worker process, so that
    forked children start with the library loaded."""
    global _WARM
    if _WARM:
        return
    os.environ["EXACTGRASP_PROGRESS"] = "off"
    import importlib

    for mod in ("exactgrasp.cli", "exactgrasp.mechanics", "exactgrasp.planning", "exactgrasp.duality",
                "exactgrasp.parts.loader", "exactgrasp.parts.builtin", "exactgrasp.mechanics.bounds"):
        importlib.import_module(mod)
    from ..cli import build_parser

    build_parser()
    _WARM = True


def run_unit(unit: Unit) -> list:
    """Compute one unit (in a forked child) and return its rows (dicts with
    :data:`ROW_FIELDS`)."""
    warm_up()
    tmp = tempfile.mkdtemp(prefix="exactgrasp-sweep-")
    try:
        name = os.path.basename(unit.filename) or "part.json"
        with open(os.path.join(tmp, name), "wb") as f:
            f.write(unit.data)

        def child():
            os.chdir(tmp)
            return _cli_json(task_argv(unit.task, name, Fraction(unit.mus[0])))

        got = run_forked(child, unit.timeout)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    rows = []
    for mu, key in zip(unit.mus, unit.keys):
        rows.append({"part": unit.label, "mu": str(mu), "task": unit.task, "status": got["status"],
                     "error": got.get("error", ""), "seconds": float(got["seconds"]), "result": got.get("result", ""),
                     "key": key})
    return rows
