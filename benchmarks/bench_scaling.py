"""Benchmark: docking wall time against the number of links, n = 5, 10, 20, 40, with fitted exponents.

    python benchmarks/bench_scaling.py                  # long probe, 0..0.2 s (first contacts at 0.13 s)
    python benchmarks/bench_scaling.py --links 5 10 --window 0.3 --no-baseline

For each n: ``simulate_docking`` (default options) over the window, timed on its second call
(the first builds the model: the generated functions of that n come from casadock's cache, or
are derived and, where a compiler exists, compiled once; that time is printed apart), and the
baseline of bench_simulate.py: a numpy right-hand side of the same generated mass_matrix and
forces integrated by solve_ivp DOP853 at rtol = atol = 1e-10 over the same window, with no
post-processing. The exponent b of wall ~ n^b is the least-squares slope in log-log, for each.
"""

from __future__ import annotations

import argparse
import os
import sys
import time

import numpy as np


def load() -> str:
    return f"load {os.getloadavg()[0]:.2f}"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--links", type=int, nargs="+", default=[5, 10, 20, 40])
    ap.add_argument("--window", type=float, default=0.2, help="s of simulated time [%(default)s]")
    ap.add_argument("--no-baseline", action="store_true", help="skip the numpy + DOP853 baseline")
    args = ap.parse_args(argv)
    import casadock
    from scipy.integrate import solve_ivp

    from casadock.model import chain_model
    from casadock.simulate import initial_state
    from casadock.simulate.functions import docking_functions
    sys.path.insert(0, os.path.dirname(__file__))
    from bench_simulate import numpy_rhs

    print(f"bench_scaling: {os.cpu_count()} CPUs, {load()} at start; long probe, 0..{args.window:g} s")
    print(f"{'n':>3} {'build [s]':>10} {'simulate_docking [s]':>21} {'numpy+DOP853 [s]':>17} {'ratio':>7} "
          f"{'contacts':>8}  load")
    rows = []
    for n in args.links:
        sc = casadock.presets.paper_long().with_values({"probe.links": n})
        opts = casadock.SimulationOptions(time_limit=args.window)
        t = time.perf_counter()
        docking_functions(n, opts)
        casadock.simulate_docking(sc, opts)
        build = time.perf_counter() - t
        t = time.perf_counter()
        r = casadock.simulate_docking(sc, opts)
        ours = time.perf_counter() - t
        base = None
        if not args.no_baseline:
            model = chain_model("docking", n)
            p, x0 = model.parameter_vector(sc), initial_state(model, sc)
            t = time.perf_counter()
            sol = solve_ivp(numpy_rhs(model, p), (0.0, args.window), x0, method="DOP853", rtol=1e-10, atol=1e-10)
            base = time.perf_counter() - t
            if sol.status != 0:
                base = None
        rows.append((n, ours, base))
        ratio = f"x{base / ours:.1f}" if base else "-"
        print(f"{n:>3} {build:>10.1f} {ours:>21.3f} {base if base else float('nan'):>17.3f} {ratio:>7} "
              f"{r.summary.contacts:>8}  {load()}", flush=True)
    if len(rows) > 1:
        n = np.log([row[0] for row in rows])
        for label, k in (("simulate_docking", 1), ("numpy + DOP853", 2)):
            w = [row[k] for row in rows]
            if all(w):
                print(f"fitted exponent, {label}: wall ~ n^{np.polyfit(n, np.log(w), 1)[0]:.2f}")
    print(f"{load()} at the end")
    return 0


if __name__ == "__main__":
    sys.exit(main())
