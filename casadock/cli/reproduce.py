"""``casadock reproduce``: every result of the paper that casadock covers, with a report."""

from __future__ import annotations

from pathlib import Path

from ..report.reproduce import reproduce
from .common import path_arg, output_dir


def register(ap) -> None:
    ap.add_argument("--out", type=path_arg, default=Path("results"), metavar="DIR",
                    help="output folder [%(default)s]")
    ap.add_argument("--full", action="store_true",
                    help="the long studies too: the retraction at 10 links with 20 perturbed plants (about 20 min), "
                    "and the docking histories at full resolution (tens of MB)")
    ap.set_defaults(func=run)


def run(args) -> int:
    report = reproduce(output_dir(args.out), full=args.full)
    print(f"wrote {args.out / report.name}")
    return 0
