"""The failures casadock names, beside :class:`casadock.params.ParameterError` (bad input).

The command line maps them to its exit codes (README, Command line): ``ParameterError`` and
``CacheError`` 2, ``NumericalError`` 3, ``Interrupted`` 130 (SIGINT, Ctrl-C) and ``Terminated``
143 (SIGTERM), raised by :mod:`casadock.interrupt`.
"""

from __future__ import annotations


class NumericalError(RuntimeError):
    """A solver failed or a result is not finite. The message says which solver, where, the
    likely cause and what to try. A RuntimeError, so callers that tolerate failed runs (Monte
    Carlo counts them as ``failed``) keep doing so."""


class CacheError(OSError):
    """casadock's user cache cannot be used (not a directory, not writable, owned by someone else)."""


class Interrupted(KeyboardInterrupt):
    """SIGINT (Ctrl-C) arrived; a KeyboardInterrupt, as Python's own, so that pools and temporary
    files are cleaned up on the way out."""


class Terminated(BaseException):
    """SIGTERM arrived; raised in the main thread so that pools and temporary files are cleaned up."""
