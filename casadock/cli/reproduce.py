"""``casadock reproduce``: every result of the paper that casadock covers, with a report."""

from __future__ import annotations

from pathlib import Path

from ..params import presets
from ..report.provenance import provenance, write_metadata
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
    out = output_dir(args.out)
    report = reproduce(out, full=args.full)
    links = 10 if args.full else 5  # the retraction's and the spatial section's (report.reproduce)
    models = ["boundary", "docking_n10", f"docking_n{links}", f"retraction_n{links}", "spatial_docking"]
    prov = provenance("reproduce", args, {c: presets.case(c) for c in presets.CASES}, models=sorted(set(models)))
    write_metadata(out, prov, [p.name for p in out.iterdir() if p.is_file() and p.name != "metadata.json"])
    print(f"wrote {args.out / report.name}")
    return 0
