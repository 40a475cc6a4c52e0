"""The ``casadock`` command line: one module per subcommand, each with ``register(ap)`` (its
options on the subcommand's parser) and ``run(args)``.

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
import sys

from .. import interrupt, progress
from ..errors import CacheError, NumericalError, Terminated
from ..params import ParameterError
from . import regenerate

#: the subcommands, in the order of the usage: name -> (module, the line of ``casadock --help``).
#: A subcommand's module, and the floors it stands on (CasADi, the simulation, matplotlib for
#: the figures), is imported only when that subcommand is parsed (_Subcommand): ``casadock
#: --help`` imports none of them, ``casadock params`` only the vocabulary.
COMMANDS = {
    "dock": ("dock", "simulate docking of the probe into the tumbling nozzle (Fig. 7)"),
    "params": ("params_cmd", "list every parameter with value, unit and source"),
    "regenerate": ("regenerate", "write or --check the generated CasADi modules (needs SymPy; see --help)"),
    "montecarlo": ("montecarlo", "docking success probability over initial-condition uncertainty"),
    "reproduce": ("reproduce", "regenerate the paper's results into DIR with a report.md"),
    "modes": ("modes", "natural frequencies and mode shapes of the probe with the tug and debris at its ends "
              "(Table 2, Figs. 8-12)"),
    "retract": ("retract", "retraction stage: reel the latched probe in at constant rate or by the optimal "
                "rate profile that damps its vibration (CasADi + IPOPT)"),
    "sweep": ("sweep", "a trade study: dock, modes or retract over every combination of swept --set values "
              "(e.g. --set probe.length=5:10:1), one row per point (CSV, JSON, figure)"),
    "design": ("design", "the design study: profiles of one probe mass and length (tapers, steps) against the "
               "uniform probe at docking and in frequency; the Pareto front and the best of each"),
}


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # argparse's own errors: one line, status 2
        progress.say(f"{self.prog}: error: {message}")
        raise SystemExit(2)


class _Subcommand(_Parser):
    """A subcommand's parser whose options its module declares (``register``) when the
    subcommand is parsed, and not before."""

    def __init__(self, *args, module: str, **kwargs):
        super().__init__(*args, **kwargs)
        self._module = module

    def parse_known_args(self, args=None, namespace=None):
        if self._module:
            importlib.import_module(f"{__name__}.{self._module}").register(self)
            self._module = None
        return super().parse_known_args(args, namespace)


class _Version(argparse._VersionAction):
    """``--version``: the installed version, read from the package's metadata only when asked."""

    def __call__(self, parser, namespace, values, option_string=None):
        from .. import __version__

        self.version = f"casadock {__version__}"
        super().__call__(parser, namespace, values, option_string)


def parser() -> argparse.ArgumentParser:
    ap = _Parser(prog="casadock", description="Docking a space tug to a tumbling upper stage "
                 "with a long flexible probe (Aslanov & Yudintsev), in SymPy + CasADi.")
    ap.add_argument("--version", action=_Version)
    sub = ap.add_subparsers(dest="command", required=True, parser_class=_Subcommand)
    for name, (module, help_line) in COMMANDS.items():
        # regenerate hands its arguments, --help included, to the derivation's own parser
        sub.add_parser(name, help=help_line, module=module, add_help=name != "regenerate")
    return ap


def _one_line(exc: BaseException) -> str:
    lines = [ln.strip() for ln in str(exc).strip().splitlines() if ln.strip()]
    return " ".join(lines) if lines else type(exc).__name__


def _interrupted(error: BaseException | None = None) -> int:
    """130 after Ctrl-C, 143 after SIGTERM: the signal recorded (casadock.interrupt), whatever
    error it became on its way out of a solver."""
    status = interrupt.exit_status(error)
    progress.say(f"casadock: {'terminated' if status == 143 else 'interrupted'}")
    return status


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    with interrupt.handling():
        return _main(argv)


def _float_errors_quiet():
    """numpy's floating-point warnings off (an overflow is reported once, as a failure, not
    as warnings), once the subcommand's module is imported: one that has not imported numpy
    by then (``params``, ``regenerate``) computes nothing with it."""
    if "numpy" not in sys.modules:
        return contextlib.nullcontext()
    import numpy as np

    return np.errstate(all="ignore")


def _main(argv: list[str]) -> int:
    command = argv[0] if argv else "casadock"
    if sys.stdout is None:  # started with stdout closed (`>&-`): every command prints its answer there
        progress.say(f"casadock {command}: error: standard output is closed: nowhere to print the result")
        return 2
    try:
        if argv[:1] == ["regenerate"]:
            return regenerate.run(argv[1:])
        args = parser().parse_args(argv)
        progress.enable()  # stage lines on stderr, terminal or not (a log file is not left silent)
        command = args.command
        from .common import outputs  # the --out folders staged by the run, moved into place at its end

        with _float_errors_quiet(), outputs():
            return int(args.func(args) or 0)
    except ParameterError as exc:
        progress.say(f"casadock {command}: error: {_one_line(exc)}")
        return 2
    except CacheError as exc:
        progress.say(f"casadock {command}: error: {_one_line(exc)}")
        return 2
    except NumericalError as exc:
        if interrupt.received():  # a signal that a solver turned into its failure
            return _interrupted()
        progress.say(f"casadock {command}: numerical failure: {_one_line(exc)}")
        return 3
    except RecursionError:
        progress.say(f"casadock {command}: numerical failure: recursion too deep (an input nested too deeply?)")
        return 3
    except RuntimeError as exc:  # a solver's own error that no layer below put into words
        if interrupt.received():
            return _interrupted()
        progress.say(f"casadock {command}: numerical failure: {_one_line(exc)}; try parameters "
              "nearer the presets (casadock params) or a tighter tolerance")
        return 3
    except (KeyboardInterrupt, Terminated) as exc:
        return _interrupted(exc)
    except BrokenPipeError:  # e.g. `casadock params | head`: the reader left, not an error
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0
    except OSError as exc:  # e.g. an output that could not be written after all
        where = f" {exc.filename!r}" if getattr(exc, "filename", None) else ""
        progress.say(f"casadock {command}: error:{where} {exc.strerror or _one_line(exc)}")
        return 2
    except Exception:  # a signal's exception raised inside a C extension comes out as anything
        if interrupt.received():  # (CasADi's DM.__array__: a SystemError)
            return _interrupted()
        raise


if __name__ == "__main__":
    sys.exit(main())
