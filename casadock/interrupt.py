"""Ctrl-C and SIGTERM recorded as a flag, so that neither has to be recognised in an error's text.

While :func:`handling` is active (the command line's ``main``, a local process pool), the
handlers record the first signal and raise :class:`~casadock.errors.Interrupted` (SIGINT) or
:class:`~casadock.errors.Terminated` (SIGTERM) at once, so that Python code and solvers that
check for interrupts (CasADi's CVODES, IPOPT) stop promptly. A CasADi call turns that
exception into a RuntimeError, which a layer below may tolerate (a Monte Carlo run that
fails is counted, not raised): the loops that call integrators again and again therefore
:func:`check` between calls, and the command line reads :func:`received`, never the text.
Inside :func:`deferred` (the retraction's CVODES calls, short ones) a signal is only recorded,
and the caller polls it after the call: raised there, CVODES would write its own line first.
"""

from __future__ import annotations

import contextlib
import signal
import threading

from .errors import Interrupted, Terminated

#: the process's exit status after each signal (128 + its number, the shells' convention)
EXIT_STATUS = {signal.SIGINT: 130, signal.SIGTERM: 143}
_ERRORS = {signal.SIGINT: Interrupted, signal.SIGTERM: Terminated}

_received: list[int] = []  # the signals recorded in the outermost handling() block
_deferring: list[int] = [0]  # the depth of deferred() blocks


def _record(signum, frame) -> None:
    _received.append(signum)
    # a second signal must not break the first one's clean-up
    if len(_received) == 1 and not _deferring[0]:
        raise _ERRORS[signum]()


@contextlib.contextmanager
def deferred():
    """A signal inside the block is recorded, not raised: around a solver call that a raise
    would fail noisily (CVODES writes "rhs failed: KeyboardInterrupt" of its right-hand side to
    stderr, a second line before the command's own); the caller :func:`check` s after it."""
    _deferring[0] += 1
    try:
        yield
    finally:
        _deferring[0] -= 1


def received() -> int | None:
    """The first signal recorded in the present :func:`handling` block, or None."""
    return _received[0] if _received else None


def exit_status(error: BaseException | None = None) -> int:
    """The exit status of the signal recorded; with none recorded (a caller outside the main
    thread, an error raised by hand), that of ``error``: Terminated 143, else 130."""
    signum = received() or (signal.SIGTERM if isinstance(error, Terminated) else signal.SIGINT)
    return EXIT_STATUS[signum]


def check() -> None:
    """Raise Interrupted or Terminated if a signal was recorded: polled between integrator calls."""
    if _received:
        raise _ERRORS[_received[0]]()


@contextlib.contextmanager
def handling():
    """SIGINT and SIGTERM recorded (and raised, see the module) inside the block; in the main
    thread only (signals go there), and only at the outermost level: a nested block changes
    nothing and keeps the record."""
    if threading.current_thread() is not threading.main_thread() or signal.getsignal(signal.SIGTERM) is _record:
        yield
        return
    _received.clear()
    previous = {s: signal.signal(s, _record) for s in EXIT_STATUS}
    try:
        yield
    finally:
        for s, handler in previous.items():
            signal.signal(s, handler)
        _received.clear()  # a signal outlives its block only as the exception it raised


def restore_defaults() -> None:
    """The default handlers (a forked worker process: it inherits the parent's, and must die on
    SIGTERM and leave Ctrl-C to its parent's clean-up)."""
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    signal.signal(signal.SIGINT, signal.default_int_handler)
