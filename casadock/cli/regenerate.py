"""``casadock regenerate``: write or check generated/ (needs SymPy).

Its options are those of ``python -m derivation``; :func:`casadock.cli.main` hands the
arguments over unparsed.
"""

from __future__ import annotations


def register(sub) -> None:
    sub.add_parser("regenerate", add_help=False,
                   help="write or --check the generated CasADi modules (needs SymPy; see --help)")


def run(argv: list[str]) -> int:
    from ..derivation.__main__ import main  # imports SymPy: only here

    return main(argv)
