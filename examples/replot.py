"""Re-plot a run folder written by ``casadock dock|retract|sweep ... --out DIR``, from its files
alone (numpy and matplotlib; casadock itself is not imported): what a tool of your own reads.

    python examples/replot.py DIR [--out FIGURE.png]
    python examples/replot.py --quick      # writes a small run folder first (a sweep of modes)

It reads DIR/metadata.json (the command, the version, the scenario with units and sources, the
files) and draws, one panel per history: the tug's angular acceleration [deg/s^2] of each
docking history (docking_*.csv or .npz), the vibration energy [J] of each retraction history,
or the sweep's first result column against its first swept input (sweep.csv).
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def load_history(path: Path) -> dict[str, np.ndarray]:
    """{column: values} of a history, CSV (header line of names) or .npz (an array per name)."""
    if path.suffix == ".npz":
        with np.load(path) as data:
            return {name: data[name] for name in data.files}
    names = path.read_text().split("\n", 1)[0].split(",")
    values = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {name: values[:, j] for j, name in enumerate(names)}


def load_sweep(path: Path) -> tuple[list[str], list[list[str]]]:
    with open(path, newline="") as fh:
        header, *rows = list(csv.reader(fh))
    return header, rows


def panels(folder: Path, files: list[str]):
    """(title, x label, y label, x, y) of each history in ``files``."""
    for name in files:
        path = folder / name
        if name.startswith("docking_") and path.suffix in (".csv", ".npz"):
            h = load_history(path)
            yield name, "t [s]", "tug angular acceleration [deg/s^2]", h["t_s"], h["tug_angular_acceleration_deg_s2"]
        elif name.startswith("retraction_") and path.suffix in (".csv", ".npz"):
            h = load_history(path)
            yield name, "t [s]", "vibration energy [J]", h["t_s"], h["vibration_energy_J"]
        elif name == "sweep.csv":
            header, rows = load_sweep(path)
            meta = json.loads((folder / "sweep.json").read_text())
            x = header.index(f"{meta['axes'][0]['name']} [{meta['axes'][0]['unit']}]")
            y = len(meta["axes"]) + 1 + next(i for i, h in enumerate(header[len(meta["axes"]) + 1:])
                                            if h.split(" [")[0] == meta["provenance"]["options"]["plot"])
            pairs = [(float(r[x]), float(r[y])) for r in rows if r[y]]
            yield name, header[x], header[y], *map(np.array, zip(*pairs))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("folder", type=Path, nargs="?", help="a folder written by casadock ... --out")
    ap.add_argument("--out", type=Path, help="the figure to write [FOLDER/replot.png]")
    ap.add_argument("--quick", action="store_true",
                    help="first write a small run folder (casadock sweep modes over five lengths) and re-plot it")
    args = ap.parse_args(argv)
    if args.quick or os.environ.get("CASADOCK_EXAMPLES_QUICK") == "1":
        args.folder = args.folder or Path(tempfile.mkdtemp(prefix="casadock-replot-"))
        args.folder = args.folder.resolve()
        # run from the folder, not from a checkout, whose casadock/ (without its derivation/ and
        # generated/) would shadow the installed package on `python -m`'s path
        args.folder.mkdir(parents=True, exist_ok=True)
        subprocess.run([sys.executable, "-m", "casadock", "sweep", "modes", "--count", "2", "--set",
                        "probe.length=5:10:1.25", "--out", str(args.folder)], check=True, stdout=subprocess.DEVNULL,
                       cwd=args.folder)
    if args.folder is None:
        ap.error("give the run FOLDER (or --quick)")
    try:
        meta = json.loads((args.folder / "metadata.json").read_text())
    except (OSError, ValueError) as exc:
        print(f"replot.py: error: {args.folder}/metadata.json cannot be read: {exc}", file=sys.stderr)
        return 2
    found = list(panels(args.folder, meta["files"]))
    if not found:
        print(f"replot.py: error: no history or sweep table among {', '.join(meta['files'])}", file=sys.stderr)
        return 2
    fig, axes = plt.subplots(len(found), 1, figsize=(8, 3 * len(found) + 0.5), squeeze=False)
    for ax, (title, xlabel, ylabel, x, y) in zip(axes[:, 0], found):
        ax.plot(x, y, "o-" if title == "sweep.csv" else "-", lw=0.8, ms=3)
        ax.set(title=title, xlabel=xlabel, ylabel=ylabel)
        ax.grid(alpha=0.3)
    fig.suptitle(f"casadock {meta['command']} (casadock {meta['casadock_version']})", fontsize=10)
    fig.tight_layout()
    out = args.out or args.folder / "replot.png"
    fig.savefig(out, dpi=110)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
