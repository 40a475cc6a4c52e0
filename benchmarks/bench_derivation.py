"""Benchmark: derive + generate the docking module for n = 4 .. 64, against the derivation
of an earlier revision measured in the same run.

    python benchmarks/bench_derivation.py                    # n = 4, 8, 16, 32, 64 (a few minutes)
    python benchmarks/bench_derivation.py --links 4 8 16     # quicker
    python benchmarks/bench_derivation.py --baseline-rev REV # another baseline revision

The baseline is ``derivation/`` as committed at ``--baseline-rev`` (default: the last commit
before the derivation's speed-ups of docs/performance.md), extracted with ``git show`` into a temporary
package. Each measurement runs in a fresh interpreter (cold SymPy cache, imports excluded),
current and baseline alternating per n so that both see the same machine load; the ratio
baseline / current is the figure to read, the seconds carry ``uptime``'s load beside them.
The two module texts are compared too (the inputs-hash lines aside, which name the source).
"""

from __future__ import annotations

import argparse
import hashlib
import json
import math
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
BASELINE_REV = "310037c"  # main before the derivation's speed-ups (docs/performance.md)
LINKS = (4, 8, 16, 32, 64)
BASELINE_CAP = 180.0  # s per baseline measurement


def _worker(package_root: str, configuration: str, n: int) -> dict:
    """Time render(configuration, n) of the ``derivation`` package under ``package_root``,
    split into derive() and emission; in this fresh interpreter."""
    import sympy  # noqa: F401  (import cost excluded)

    sys.path.insert(0, package_root)
    from derivation import chain, chain_module

    original, box = chain.derive, {}

    def timed(*args):
        t = time.perf_counter()
        out = original(*args)
        box["derive"] = time.perf_counter() - t
        return out

    chain.derive = timed
    t = time.perf_counter()
    text = chain_module.render(configuration, n)
    total = time.perf_counter() - t
    body = "\n".join(line for line in text.splitlines() if "sha256" not in line.lower())
    return {"derive": box["derive"], "emit": total - box["derive"], "total": total,
            "text_sha256": hashlib.sha256(body.encode()).hexdigest()}


def run_worker(package_root: Path, configuration: str, n: int, timeout: float | None = None) -> dict | None:
    cmd = [sys.executable, __file__, "--worker", str(package_root), configuration, str(n)]
    try:
        out = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, check=True, cwd=package_root)
    except subprocess.TimeoutExpired:
        return None
    return json.loads(out.stdout.strip().splitlines()[-1])


def extract_baseline(rev: str, into: Path) -> Path:
    """derivation/ at ``rev`` written under ``into``; returns the folder holding it."""
    pkg = into / "derivation"
    pkg.mkdir(parents=True)
    names = subprocess.run(["git", "ls-tree", "--name-only", f"{rev}:derivation"], cwd=ROOT,
                           capture_output=True, text=True, check=True).stdout.split()
    for name in names:
        if name.endswith(".py"):
            blob = subprocess.run(["git", "show", f"{rev}:derivation/{name}"], cwd=ROOT,
                                  capture_output=True, check=True).stdout
            (pkg / name).write_bytes(blob)
    return into


def load() -> str:
    """The 1-minute load average, as ``uptime`` prints it."""
    return f"load {os.getloadavg()[0]:.2f}"


def slope(ns, ts) -> float:
    """Least-squares slope of log t against log n (None entries skipped)."""
    pts = [(math.log(n), math.log(t)) for n, t in zip(ns, ts) if t]
    if len(pts) < 2:
        return float("nan")
    x, y = np.array(pts).T
    return float(np.polyfit(x, y, 1)[0])


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--links", type=int, nargs="+", default=list(LINKS))
    ap.add_argument("--configuration", default="docking")
    ap.add_argument("--baseline-rev", default=BASELINE_REV)
    ap.add_argument("--worker", nargs=3, help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.worker:
        print(json.dumps(_worker(args.worker[0], args.worker[1], int(args.worker[2]))))
        return 0

    print(f"derivation benchmark, {args.configuration}: current derivation/ against {args.baseline_rev}'s; "
          f"{os.cpu_count()} CPUs, {load()} at start")
    rows, cur, base = [], [], []
    with tempfile.TemporaryDirectory() as tmp:
        old_root = extract_baseline(args.baseline_rev, Path(tmp))
        for n in args.links:
            c = run_worker(ROOT, args.configuration, n)
            b = run_worker(old_root, args.configuration, n, timeout=BASELINE_CAP)
            cur.append(c["total"])
            base.append(b["total"] if b else None)
            same = "-" if not b else ("same" if b["text_sha256"] == c["text_sha256"] else "DIFFERENT")
            ratio = f"x{b['total'] / c['total']:.1f}" if b else f"> x{BASELINE_CAP / c['total']:.0f}"
            rows.append((n, f"{c['derive']:.2f}", f"{c['emit']:.2f}", f"{c['total']:.2f}",
                         f"{b['derive']:.2f}" if b else "-", f"{b['emit']:.2f}" if b else "-",
                         f"{b['total']:.2f}" if b else f"> {BASELINE_CAP:.0f}", ratio, same, load()))
            print("  ".join(map(str, rows[-1])), flush=True)
    head = ("n", "derive s", "emit s", "total s", "base derive", "base emit", "base total", "base/current",
            "text", "load")
    widths = [max(len(str(r[i])) for r in [head, *rows]) for i in range(len(head))]
    print()
    for r in [head, *rows]:
        print("  ".join(str(v).rjust(w) for v, w in zip(r, widths)))
    print(f"\ngrowth exponent (d log t / d log n, least squares over n = {args.links}): "
          f"current {slope(args.links, cur):.2f}, baseline {slope(args.links, base):.2f}")
    print(f"{load()} at the end")
    return 0


if __name__ == "__main__":
    sys.exit(main())
