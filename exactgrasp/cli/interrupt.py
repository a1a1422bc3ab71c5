"""Running a command so that Ctrl-C is honoured at once, even inside flint."""
from __future__ import annotations

import os
import sys

__all__ = ["run_interruptible"]


def run_interruptible(fn):
    """Run ``fn()`` (returning an exit status) so that Ctrl-C is honoured at
    once, even while the work is inside a long flint call (a C call that
    holds the GIL: no Python signal handler can run until it returns).

    On POSIX the work runs in a forked child with the default SIGINT action
    (the terminal's Ctrl-C, or a SIGINT sent to the parent, which passes it
    on, kills the child wherever it is); the parent only waits, so its
    KeyboardInterrupt arrives at once.  Then the child is killed and the
    status is 130 with no message and no traceback.  Output files are
    written by the child through :func:`atomic_write` (a temporary file
    renamed into place), so an interrupted run leaves no output file.
    Elsewhere ``fn`` runs in-process."""
    import signal

    if not hasattr(os, "fork") or os.environ.get("EXACTGRASP_NO_FORK"):
        return fn()
    sys.stdout.flush()
    sys.stderr.flush()
    pid = os.fork()
    if pid == 0:  # the child: do the work, die at once on SIGINT
        status = 1
        try:
            signal.signal(signal.SIGINT, signal.SIG_DFL)
            status = fn()
        except SystemExit as e:
            status = e.code if isinstance(e.code, int) else (0 if e.code is None else 1)
        except BaseException:  # EXACTGRASP_DEBUG re-raises: show the traceback
            import traceback
            traceback.print_exc()
            status = 1
        finally:
            try:
                sys.stdout.flush()
                sys.stderr.flush()
            except BaseException:
                pass
            os._exit(status if isinstance(status, int) else 1)
    try:
        while True:
            try:
                _, st = os.waitpid(pid, 0)
                break
            except ChildProcessError:  # pragma: no cover
                return 1
    except KeyboardInterrupt:
        try:
            os.kill(pid, signal.SIGKILL)
            os.waitpid(pid, 0)
        except OSError:
            pass
        return 130
    if os.WIFSIGNALED(st):
        sig = os.WTERMSIG(st)
        return 130 if sig == signal.SIGINT else 128 + sig
    return os.WEXITSTATUS(st)
