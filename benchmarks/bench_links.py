"""Benchmark: what a docking of n links costs before and during its run, against n: the model
of that n generated (SymPy, then loaded), its run functions compiled to C (gcc), and a short
docking run compiled and interpreted.

    nice python benchmarks/bench_links.py                      # n = 20, 40, 60; a 0.01 s run
    nice python benchmarks/bench_links.py --links 80 100 --no-compile --window 0.005

Each n is timed in a fresh cache folder (CASADOCK_CACHE set to a temporary folder before
casadock is imported), so the generation and the compilation are the first ones on the machine.
The fitted exponent b of time ~ n^b is the least-squares slope in log-log. These figures set
casadock.simulate.functions.COMPILE_LINKS, the largest n whose run functions are compiled.
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time


def load() -> str:
    return f"load {os.getloadavg()[0]:.2f}"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--links", type=int, nargs="+", default=[20, 40, 60])
    ap.add_argument("--window", type=float, default=0.01, help="s of simulated time [%(default)s]")
    ap.add_argument("--no-compile", action="store_true", help="skip the C compilation and the compiled run")
    args = ap.parse_args(argv)
    os.environ["CASADOCK_CACHE"] = tempfile.mkdtemp(prefix="bench-links-")
    import numpy as np

    import casadock
    from casadock.model import chain_model
    from casadock.simulate.functions import docking_functions

    print(f"bench_links: {os.cpu_count()} CPUs, {load()} at start; long probe, 0..{args.window:g} s; "
          f"cache {os.environ['CASADOCK_CACHE']}")
    print(f"{'n':>4} {'generate [s]':>13} {'gcc [s]':>9} {'run compiled [s]':>17} {'run interpreted [s]':>20}  load")
    rows = []
    for n in args.links:
        sc = casadock.presets.paper_long().with_values({"probe.links": n})
        t = time.perf_counter()
        chain_model("docking", n)
        generate = time.perf_counter() - t
        gcc = compiled = None
        if not args.no_compile:
            opts = casadock.SimulationOptions(time_limit=args.window, compiled=True)
            t = time.perf_counter()
            docking_functions(n, opts)
            gcc = time.perf_counter() - t
            t = time.perf_counter()
            casadock.simulate_docking(sc, opts)
            compiled = time.perf_counter() - t
        opts = casadock.SimulationOptions(time_limit=args.window, compiled=False)
        t = time.perf_counter()
        casadock.simulate_docking(sc, opts)
        interpreted = time.perf_counter() - t
        rows.append((n, generate, gcc, interpreted))
        fmt = lambda v, w: f"{v:>{w}.1f}" if v is not None else f"{'-':>{w}}"  # noqa: E731
        print(f"{n:>4} {generate:>13.1f} {fmt(gcc, 9)} {fmt(compiled, 17)} {interpreted:>20.1f}  {load()}", flush=True)
    if len(rows) > 1:
        logn = np.log([r[0] for r in rows])
        for label, k in (("generate", 1), ("gcc", 2), ("run interpreted", 3)):
            w = [r[k] for r in rows]
            if all(w):
                print(f"fitted exponent, {label}: time ~ n^{np.polyfit(logn, np.log(w), 1)[0]:.2f}")
    print(f"{load()} at the end")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
