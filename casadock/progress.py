"""Progress of long work: a bar on a terminal, plain stage lines in a log, a closing summary.

A :class:`Progress` is the ``progress(done, total)`` callback the simulations and studies
take; the work's own units (simulated seconds, runs) are its ``done`` and ``total``::

    bar = Progress("docking, long probe")
    try:
        result = simulate_docking(scenario, progress=bar)
    finally:
        bar.close()          # 100 % and the stage's wall time, or "failed" if it raised

or, the same, ``with stage("docking, long probe") as bar: ...``. What it shows depends on
where it writes:

* a terminal: one line redrawn in place, ``label [#####     ] 52.0 %  3.1 s``;
* anything else (a log file, a pipe, a notebook): plain lines, at most one per 10 % of the
  work or per 10 s, whichever comes first, e.g. ``casadock: docking, long probe ... 40 %
  (2.1 s)``, and ``casadock: docking, long probe ... 100 %, done in 3.2 s`` at the end.

A stage closed without an error is complete: its bar is drawn at 100 % even if the work
stopped early (a docking run stops at the throat long before its time limit).

Where it writes (the logging-style opt-in):

* by default, nothing unless stderr is a terminal (a library should not write into a
  caller's stderr unasked);
* :func:`enable` (``casadock.progress.enable()``, or ``enable(stream)``) turns it on for
  every later ``Progress`` that was not given ``enabled=`` explicitly, on a terminal or
  not; the command line calls it, so ``casadock ... 2> log`` logs its stages. :func:`disable`
  turns it off again.

:func:`summary` gives (and with ``write=True`` prints) one closing line, the stages closed
since :func:`enable` (or :func:`reset`) and their wall times: the outermost stages only (a
stage that ran within another is part of that one's time, not added to it), so that their
times add up to at most the total.

Python API, for a run of your own: pass ``progress=Progress("my run", enabled=True)`` (or
any ``callable(done, total)``) to ``simulate_docking``, ``run_montecarlo``, the ensemble
functions and ``study_mpc`` (which also takes ``log(message)``, a line per plan of every
plant); or call ``casadock.progress.enable()`` once and use the library's own stages.
"""

from __future__ import annotations

import sys
import time
from contextlib import contextmanager, suppress
from typing import TextIO

#: A plain-line display writes at most once per this fraction of the work...
LINE_FRACTION = 0.1
#: ...or once per this many seconds of wall time, whichever comes first.
LINE_INTERVAL = 10.0
#: Prefix of the plain lines.
PREFIX = "casadock: "

_state: dict = {"enabled": None, "stream": None, "stages": [], "t0": None, "open": None}


def end_line() -> None:
    """End the line a bar left open (drawn in place, ``\r`` and no newline), so that what is
    written next starts a line of its own."""
    stream, _state["open"] = _state["open"], None
    if stream is not None:
        with _quiet():
            stream.write("\n")
            stream.flush()


def say(line: str) -> None:
    """``line`` on stderr, on a line of its own (after a bar drawn in place, a newline
    first); nothing where stderr is closed (``2>&-``), never stdout, where a ``--json``
    reader is: the exit status still says what happened."""
    stream = sys.stderr
    if stream is None:
        return
    end_line()
    with _quiet():
        stream.write(line + "\n")
        stream.flush()


def _quiet():
    """What writing to a closed or broken stream raises, suppressed: a message is not worth an
    error of its own."""
    return suppress(OSError, ValueError, AttributeError)


def enable(stream: TextIO | None = None) -> None:
    """Show progress from now on, on ``stream`` (default: ``sys.stderr`` at the time of
    writing), terminal or not; starts a fresh :func:`summary`."""
    _state.update(enabled=True, stream=stream, stages=[], t0=time.perf_counter())


def disable() -> None:
    """Back to the default: progress only on a terminal stderr, none elsewhere."""
    _state.update(enabled=None, stream=None)


def reset() -> None:
    """Forget the stages :func:`summary` would list."""
    _state.update(stages=[], t0=time.perf_counter())


def _stream(stream: TextIO | None) -> TextIO:
    return stream or _state["stream"] or sys.stderr


def _isatty(stream: TextIO) -> bool:
    try:
        return bool(stream.isatty())
    except (AttributeError, ValueError):
        return False


class Progress:
    """The progress of one stage; call it as ``progress(done, total)``.

    ``enabled``: None (default) follows :func:`enable` / a terminal stderr; True or False
    force it. ``stream``: where to write (default: the enabled stream, else stderr).
    """

    def __init__(self, label: str, enabled: bool | None = None, stream: TextIO | None = None):
        self.label = label
        self.stream = _stream(stream)
        if enabled is None:
            enabled = bool(_state["enabled"]) or _isatty(self.stream)
        self.enabled = enabled
        self.tty = _isatty(self.stream)
        self.t0 = time.perf_counter()
        self.fraction = 0.0
        self.closed = False
        self.wall = None
        self._line_fraction = 0.0  # fraction and time of the last plain line
        self._line_time = self.t0
        if self.enabled and not self.tty:
            self._write(f"{PREFIX}{self.label} ...\n")

    def _write(self, text: str) -> None:
        try:
            self.stream.write(text)
            self.stream.flush()
        except (OSError, ValueError, AttributeError):  # a closed or broken stream (None: 2>&-):
            self.enabled = False  # progress is not worth an error
            return
        _state["open"] = None if text.endswith("\n") else self.stream

    def elapsed(self) -> float:
        return time.perf_counter() - self.t0

    def __call__(self, done: float, total: float) -> None:
        frac = min(1.0, max(0.0, done / total)) if total else 1.0
        self.fraction = max(self.fraction, frac)
        if not self.enabled or self.closed:
            return
        now = time.perf_counter()
        if self.tty:
            self._draw()
        elif (self.fraction - self._line_fraction >= LINE_FRACTION - 1e-12
              or now - self._line_time >= LINE_INTERVAL) and self.fraction < 1.0:
            self._line_fraction, self._line_time = self.fraction, now
            self._write(f"{PREFIX}{self.label} ... {100 * self.fraction:3.0f} % ({now - self.t0:.1f} s)\n")

    def _draw(self, tail: str = "") -> None:
        bar = "#" * int(30 * self.fraction)
        self._write(f"\r{self.label} [{bar:<30}] {100 * self.fraction:5.1f}%  {self.elapsed():6.1f} s{tail}")

    def close(self, ok: bool | None = None) -> None:
        """End the stage: complete (100 %, its wall time) when ``ok``, else failed. ``ok`` None
        (default): failed if an exception is on its way out (``close`` in a ``finally``)."""
        if self.closed:
            return
        self.closed = True
        if ok is None:
            ok = sys.exc_info()[0] is None
        self.wall = self.elapsed()
        if ok:
            self.fraction = 1.0
        _state["stages"].append((self.label, self.wall, ok, self.t0))
        if not self.enabled:
            return
        if self.tty:
            self._draw("" if ok else "  failed")
            self._write("\n")
        else:
            end = (f"100 %, done in {self.wall:.1f} s" if ok else
                   f"failed after {self.wall:.1f} s at {100 * self.fraction:.0f} %")
            self._write(f"{PREFIX}{self.label} ... {end}\n")

    def __enter__(self) -> "Progress":
        return self

    def __exit__(self, exc_type, exc, tb) -> None:
        self.close(ok=exc_type is None)


@contextmanager
def stage(label: str, enabled: bool | None = None, stream: TextIO | None = None):
    """``with stage("label") as bar: work(progress=bar)``: a :class:`Progress` closed at the
    end, complete unless the block raised. Also for work without a callback: the stage
    line and its wall time are still written."""
    bar = Progress(label, enabled, stream)
    try:
        yield bar
    except BaseException:
        bar.close(ok=False)
        raise
    bar.close(ok=True)


def _outermost(stages: list) -> list[tuple[str, float, bool]]:
    """(label, wall, ok) of the stages (closed in order, with their start times) that did not
    run within another: a stage closed after this one that started before it contains it."""
    out = []
    for i, (label, wall, ok, start) in enumerate(stages):
        if not any(s2 <= start and s2 + w2 >= start + wall for _, w2, _, s2 in stages[i + 1:]):
            out.append((label, wall, ok))
    return out


def note(message: str, stream: TextIO | None = None) -> None:
    """One plain line, ``casadock: message``, where progress is shown (:func:`enable`, or a
    terminal stderr): for work whose steps are events rather than a fraction done (an IPOPT
    solve's stages)."""
    out = _stream(stream)
    if stream is None and not _state["enabled"] and not _isatty(out):
        return
    try:
        out.write(f"{PREFIX}{message}\n")
        out.flush()
    except (OSError, ValueError):
        pass


def summary(write: bool = False, stream: TextIO | None = None, extra: str = "") -> str:
    """One line: the stages closed since :func:`enable` / :func:`reset`, each with its wall
    time, and the total; ``extra`` is appended (the key numbers of the run). Written to the
    progress stream when ``write`` and progress is enabled (or ``stream`` is given)."""
    stages = _outermost(_state["stages"])
    t0 = _state["t0"]
    total = (time.perf_counter() - t0) if t0 is not None else sum(w for _, w, _ in stages)
    parts = ", ".join(f"{label} {w:.1f} s" + ("" if ok else " (failed)") for label, w, ok in stages)
    line = f"{PREFIX}{len(stages)} stage{'s' if len(stages) != 1 else ''} in {total:.1f} s" + (
        f": {parts}" if parts else "") + (f"; {extra}" if extra else "")
    if write:
        out = _stream(stream)
        if stream is not None or _state["enabled"] or _isatty(out):
            end_line()
            with _quiet():  # None where stderr is closed (2>&-)
                out.write(line + "\n")
                out.flush()
    return line
