"""``casadock regenerate``: write or check generated/ (needs SymPy).

Its options are those of ``python -m derivation``; :func:`casadock.cli.main` hands the
arguments over, after checking them here (one line and exit 2 for a usage error, a link
count beyond the runtime's maximum, an ``--into`` that is empty, a file or not writable)
so that SymPy is not started for input that cannot be served.
"""

from __future__ import annotations

import argparse
import os
from pathlib import Path

from .. import progress
from ..params import ParameterError, spec


class _Usage(ParameterError):
    pass


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        raise _Usage(message)


def register(ap) -> None:
    """Nothing to declare: the options are the derivation's, and :func:`casadock.cli.main` hands
    them to :func:`run` before its own parser sees them."""


def _check(argv: list[str]) -> None:
    ap = _Parser(prog="casadock regenerate", add_help=False)
    ap.add_argument("--links", type=int, action="append")
    ap.add_argument("--configuration", action="append")
    ap.add_argument("--into", type=str)
    ap.add_argument("--check", action="store_true")
    args = ap.parse_args(argv)
    if args.configuration:
        from ..derivation.generate import CONFIGURATIONS  # SymPy: regenerating needs it anyway

        bad = [c for c in args.configuration if c not in CONFIGURATIONS]
        if bad:
            raise ParameterError(f"--configuration {bad[0]!r} is not one of {', '.join(CONFIGURATIONS)}")
    hi = spec("probe.links")["high"]
    for n in args.links or ():
        if not 1 <= n <= hi:
            raise ParameterError(f"--links (number of probe links) = {n} is out of range: must be >= 1 and <= {hi}")
    if args.into is not None:
        if not args.into.strip():
            raise ParameterError("--into '': the path is empty (give a folder)")
        into = Path(args.into)
        if into.exists() and not into.is_dir():
            raise ParameterError(f"--into {args.into!r} is not a folder")
        if not args.check:
            probe = into if into.exists() else next((p for p in into.parents if p.exists()), Path("."))
            if not os.access(probe, os.W_OK | os.X_OK) or not probe.is_dir():
                raise ParameterError(f"--into {args.into!r} is not writable")


def run(argv: list[str]) -> int:
    if not any(a in ("-h", "--help") for a in argv):
        _check(argv)
    from ..derivation.__main__ import main  # imports SymPy: only here

    try:
        return main(argv)
    except OSError as exc:
        progress.say(f"casadock regenerate: error: cannot write {exc.filename or ''}: {exc.strerror or exc}")
        return 2
