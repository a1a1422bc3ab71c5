"""Progress of long work on stderr: the one progress mechanism of every command
(docs/cli.md).  :data:`PROGRESS` is the running command's :class:`Progress`
(set by :func:`exactgrasp.cli.main`); :func:`stage`, :func:`update` and
:func:`note` report to it and do nothing when no command is running."""
from __future__ import annotations

import os

from .options import PROG

__all__ = ["Progress", "OutputAfterProgress", "PROGRESS", "stage", "update", "note"]


class Progress:
    """Progress of long work, on stderr, only when it is long: the one
    progress mechanism of every command.

    ``stage(text)`` names what is being done next.  A watcher thread prints
    ``exactgrasp: <text> ...`` once a stage has run for ``delay`` seconds
    and ``exactgrasp: <text>: still working (N s)`` every ``every`` seconds
    after that, so fast runs stay silent and slow ones are never mute (even
    while the main thread is inside one long call).

    ``update(detail, fraction=None)`` reports how far the current stage has
    got (``"level 7, 1234 states"``, ``"120/1000 tasks"``) without restarting
    its clock.  On a terminal the stage is then one live line, redrawn in place
    with a bar when ``fraction`` is known and ended with a newline before
    anything else is printed; elsewhere (a log, a pipe) the detail is added to
    the periodic lines.  ``EXACTGRASP_PROGRESS`` overrides ``delay`` (``0``
    reports every stage at once, ``off`` turns all progress off).  Use as a
    context manager; ``close()`` stops the thread.
    """

    #: width of the bar drawn on a terminal
    BAR = 30

    def __init__(self, stream=None, delay=1.0, every=5.0):
        import sys
        import threading

        env = os.environ.get("EXACTGRASP_PROGRESS")
        self.enabled = env != "off"
        if env not in (None, "", "off"):
            try:
                delay = float(env)
            except ValueError:
                pass
        self.stream = stream if stream is not None else sys.stderr
        try:
            self.live = bool(self.stream.isatty())
        except (AttributeError, ValueError, OSError):
            self.live = False
        self.delay, self.every = delay, every
        self._lock = threading.Lock()
        self._stage, self._since, self._said = None, 0.0, None
        self._detail, self._fraction, self._drawn = None, None, False
        self._stop = threading.Event()
        self._thread = None
        if self.enabled:
            self._thread = threading.Thread(target=self._watch, name="exactgrasp-progress", daemon=True)
            self._thread.start()

    def stage(self, text):
        import time

        now = time.monotonic()
        at_once = self.enabled and self.delay <= 0
        with self._lock:
            self._end_line()
            self._stage, self._since, self._said = text, now, (now if at_once else None)
            self._detail, self._fraction = None, None
        if at_once:
            self._say(f"{text} ...")

    __call__ = stage

    def update(self, detail, fraction=None):
        """How far the current stage has got (see the class docstring)."""
        with self._lock:
            self._detail = str(detail)
            self._fraction = None if fraction is None else min(1.0, max(0.0, float(fraction)))

    def _say(self, line):
        try:
            self.stream.write(f"{PROG}: {line}\n")
            self.stream.flush()
        except (OSError, ValueError):
            pass

    def _end_line(self):
        """End a live line (call with the lock held)."""
        if self._drawn:
            self._drawn = False
            try:
                self.stream.write("\n")
                self.stream.flush()
            except (OSError, ValueError):
                pass

    def _draw(self, stage, detail, fraction, elapsed):
        bar = ""
        if fraction is not None:
            n = int(round(fraction * self.BAR))
            bar = f"[{'#' * n}{'.' * (self.BAR - n)}] "
        try:
            self.stream.write(f"\r{PROG}: {stage}: {bar}{detail} ({elapsed:.0f} s)\x1b[K")
            self.stream.flush()
        except (OSError, ValueError):
            pass

    def _watch(self):
        import time

        while not self._stop.wait(0.2):
            with self._lock:
                stage, since, said, detail, fraction = (self._stage, self._since, self._said, self._detail,
                                                        self._fraction)
            if stage is None:
                continue
            now = time.monotonic()
            if now - since < self.delay:
                continue
            if detail is not None and self.live:
                with self._lock:
                    if self._stage != stage or self._since != since:
                        continue
                    self._drawn = True
                    self._said = now
                    self._draw(stage, detail, fraction, now - since)
                continue
            if said is None:
                line = f"{stage} ..." if detail is None else f"{stage}: {detail}"
            elif now - said >= self.every:
                line = (f"{stage}: still working ({now - since:.0f} s)" if detail is None
                        else f"{stage}: {detail} ({now - since:.0f} s)")
            else:
                continue
            with self._lock:
                if self._stage != stage or self._since != since:
                    continue
                self._said = now
            self._say(line)

    def note(self, text):
        """Print one progress line now (a finished step worth reporting, such
        as one simulation run); ``EXACTGRASP_PROGRESS=off`` silences it too."""
        if not self.enabled:
            return
        with self._lock:
            self._end_line()
        self._say(text)

    def finish(self):
        """No stage is running any more: end a live line (output follows)."""
        with self._lock:
            self._end_line()
            self._stage = None

    def close(self):
        self._stop.set()
        if self._thread is not None:
            self._thread.join(1.0)
        with self._lock:
            self._end_line()
            self._stage = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False


class OutputAfterProgress:
    """A command's output stream: the first write ends the progress display
    (a live line on a terminal) so that output never runs into it."""

    def __init__(self, stream, progress):
        self.stream, self.progress = stream, progress

    def write(self, text):
        if self.progress is not None:
            self.progress.finish()
            self.progress = None
        return self.stream.write(text)

    def __getattr__(self, name):
        return getattr(self.stream, name)


#: the progress reporter of the running command (set by :func:`exactgrasp.cli.main`)
PROGRESS = None


def stage(text):
    """Name the next stage of the running command (see :class:`Progress`)."""
    if PROGRESS is not None:
        PROGRESS.stage(text)


def update(detail, fraction=None):
    """Say how far the running command's current stage has got (see :class:`Progress`)."""
    if PROGRESS is not None:
        PROGRESS.update(detail, fraction)


def note(text):
    """Print one progress line of the running command now (see :meth:`Progress.note`)."""
    if PROGRESS is not None:
        PROGRESS.note(text)
