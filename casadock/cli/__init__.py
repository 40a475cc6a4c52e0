"""The ``casadock`` command line: one module per subcommand, each with ``register(subparsers)``.

Exit status is a contract (README, Command line): 0 success; 2 bad input, one line on stderr
naming the flag or parameter, its unit and valid range; 3 a numerical failure, one line
naming the solver, where, the likely cause and a suggestion; 130 (SIGINT) and 143 (SIGTERM)
interrupted. No traceback reaches the user for any of these.
"""

from __future__ import annotations

import argparse
import contextlib
import importlib
import os
import signal
import sys
import threading

from .. import progress
from ..errors import CacheError, NumericalError, Terminated
from ..params import ParameterError
from . import regenerate

#: the subcommand modules, imported when the parser is built: `casadock regenerate` is
#: dispatched before it and needs neither matplotlib nor the simulation floors
COMMANDS = ("dock", "params_cmd", "regenerate", "montecarlo", "reproduce", "modes", "retract")


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # argparse's own errors: one line, status 2
        print(f"{self.prog}: error: {message}", file=sys.stderr)
        raise SystemExit(2)


def parser() -> argparse.ArgumentParser:
    from .. import __version__

    ap = _Parser(prog="casadock", description="Docking a space tug to a tumbling upper stage "
                 "with a long flexible probe (Aslanov & Yudintsev), in SymPy + CasADi.")
    ap.add_argument("--version", action="version", version=f"casadock {__version__}")
    sub = ap.add_subparsers(dest="command", required=True, parser_class=_Parser)
    for name in COMMANDS:
        importlib.import_module(f"{__name__}.{name}").register(sub)
    return ap


def _one_line(exc: BaseException) -> str:
    lines = [ln.strip() for ln in str(exc).strip().splitlines() if ln.strip()]
    return " ".join(lines) if lines else type(exc).__name__


_signals: list[int] = []  # SIGTERMs received during this main()


def _on_sigterm(signum, frame):
    _signals.append(signum)
    raise Terminated()


def _interrupted(terminated: bool = False) -> int:
    """130 after Ctrl-C, 143 after SIGTERM (CasADi turns either, inside a solver, into an error
    that says KeyboardInterrupt)."""
    if terminated or _signals:
        print("casadock: terminated", file=sys.stderr)
        return 143
    print("casadock: interrupted", file=sys.stderr)
    return 130


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    in_main_thread = threading.current_thread() is threading.main_thread()
    previous = signal.signal(signal.SIGTERM, _on_sigterm) if in_main_thread else None
    _signals.clear()
    try:
        with _float_errors_quiet(argv):
            return _main(argv)
    finally:
        if in_main_thread:
            signal.signal(signal.SIGTERM, previous)


def _float_errors_quiet(argv: list[str]):
    """numpy's floating-point warnings off (an overflow is reported once, as a failure, not
    as warnings); ``regenerate`` (SymPy only) does not import numpy."""
    if argv[:1] == ["regenerate"]:
        return contextlib.nullcontext()
    import numpy as np

    return np.errstate(all="ignore")


def _main(argv: list[str]) -> int:
    command = argv[0] if argv else "casadock"
    try:
        if argv[:1] == ["regenerate"]:
            return regenerate.run(argv[1:])
        args = parser().parse_args(argv)
        progress.enable()  # stage lines on stderr, terminal or not (a log file is not left silent)
        command = args.command
        return int(args.func(args) or 0)
    except ParameterError as exc:
        print(f"casadock {command}: error: {_one_line(exc)}", file=sys.stderr)
        return 2
    except CacheError as exc:
        print(f"casadock {command}: error: {_one_line(exc)}", file=sys.stderr)
        return 2
    except NumericalError as exc:
        if "KeyboardInterrupt" in str(exc):
            return _interrupted()
        print(f"casadock {command}: numerical failure: {_one_line(exc)}", file=sys.stderr)
        return 3
    except RecursionError:
        print(f"casadock {command}: numerical failure: recursion too deep (an input nested too deeply?)",
              file=sys.stderr)
        return 3
    except RuntimeError as exc:  # a solver's own error that no layer below put into words
        if "KeyboardInterrupt" in str(exc):
            return _interrupted()
        print(f"casadock {command}: numerical failure: {_one_line(exc)}; try parameters "
              "nearer the presets (casadock params) or a tighter tolerance", file=sys.stderr)
        return 3
    except (KeyboardInterrupt, Terminated) as exc:
        return _interrupted(isinstance(exc, Terminated))
    except BrokenPipeError:  # e.g. `casadock params | head`: the reader left, not an error
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0
    except OSError as exc:  # e.g. an output that could not be written after all
        where = f" {exc.filename!r}" if getattr(exc, "filename", None) else ""
        print(f"casadock {command}: error:{where} {exc.strerror or _one_line(exc)}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
