"""Run a job under a CPU-time limit, in a forked child process.

Exact computations can be long (an elimination, a plan near a critical
friction); a command that only *cross-checks* a proven result with such a
computation gives it a CPU budget instead of waiting.  The job runs in a
forked child under ``RLIMIT_CPU``; its (JSON-serialisable) result comes
back through a pipe.  A child that runs out of CPU time is killed by the
kernel, whatever it was doing (also inside a C extension), and the caller
learns that the budget ran out -- never a made-up answer.

Used by ``dual`` (construction and verification of duals with algebraic
breakpoints) and by ``critical`` (the planner's ladder below mu*).
"""
from __future__ import annotations

import json
import math
import os
import signal

__all__ = ["ChildError", "call_with_cpu_limit"]


class ChildError(RuntimeError):
    """The job raised an exception in the child (its type and message)."""


def call_with_cpu_limit(job, seconds: float):
    """``job()`` computed in a forked child under RLIMIT_CPU = ceil(seconds).

    Returns the job's result (sent back as JSON, so plain data: dicts,
    lists, strings, numbers), or None when the child ran out of CPU time.
    An exception in the child is raised here as :class:`ChildError`.
    Where fork is not available the job runs in process, without a limit.

    >>> call_with_cpu_limit(lambda: {"n": 6 * 7}, 5)
    {'n': 42}
    """
    try:
        import resource
        fork = os.fork
    except (ImportError, AttributeError):  # pragma: no cover - not POSIX
        return json.loads(json.dumps(job()))
    r, w = os.pipe()
    pid = fork()
    if pid == 0:  # the child: one JSON message, then exit without cleanup
        try:
            os.close(r)
            lim = max(1, int(math.ceil(seconds)))
            hard = resource.getrlimit(resource.RLIMIT_CPU)[1]
            if hard != resource.RLIM_INFINITY:
                lim = min(lim, hard)
            resource.setrlimit(resource.RLIMIT_CPU, (lim, hard))
            msg = json.dumps(["ok", job()]).encode()
        except BaseException as e:  # noqa: BLE001 - reported to the parent
            msg = json.dumps(["error", f"{type(e).__name__}: {e}"]).encode()
        try:
            view = memoryview(msg)
            while view:
                n = os.write(w, view)
                view = view[n:]
        finally:
            os._exit(0)
    os.close(w)
    chunks = []
    try:
        while True:
            chunk = os.read(r, 1 << 16)
            if not chunk:
                break
            chunks.append(chunk)
    finally:
        os.close(r)
        try:
            os.kill(pid, signal.SIGKILL)
        except ProcessLookupError:  # pragma: no cover - already gone
            pass
        os.waitpid(pid, 0)
    data = b"".join(chunks)
    if not data:
        return None  # killed by the CPU limit
    try:
        kind, value = json.loads(data)
    except ValueError:  # pragma: no cover - cut short by the limit mid-message
        return None
    if kind == "error":
        raise ChildError(value)
    return value
