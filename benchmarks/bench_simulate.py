"""Benchmark: ``casadock.simulate_docking`` against a plain numpy right-hand side of the same
generated CasADi functions integrated by ``scipy.integrate.solve_ivp`` (DOP853, LSODA),
at equal accuracy, long and short probe, n = 10.

    python benchmarks/bench_simulate.py               # long 0..0.3 s, short 0..0.16 s (a few minutes)
    python benchmarks/bench_simulate.py --case long --window 0.1

The windows hold the first contacts; the short probe's ends soon after its tip starts to rattle
in the cone (~0.13 s), where trajectories part whatever the tolerance (see benchmarks/README.md).

Each side sweeps rtol = atol by decades from loose to tight and is timed at the loosest
tolerance whose states agree with a tight reference (casadock's erk at 1e-14 on the same
grid) to ``--agreement`` (max abs over all states at the grid points outside contact, as in
bench_docking.py). The baseline evaluates M(q) and F(q, qd) with the generated
``mass_matrix`` and ``forces`` functions and solves with ``numpy.linalg.solve``: the same
equations, none of casadock's integration machinery. ``simulate_docking``'s time includes its
post-processing (accelerations, contact, energy, momenta on its output grid) but not the first
call at each tolerance, which builds its functions (and compiles them to C, once per machine
and set of numerical settings: printed apart), and is the median of three calls (the baseline's,
of seconds, one call); the ratio is baseline / simulate_docking, both measured in this process,
with the load beside them.
"""

from __future__ import annotations

import argparse
import os
import sys
import time

import numpy as np

LINKS = 10
TOLERANCES = (1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12)
OUTPUT_STEP = 1e-4  # s: both sides' output grid
WINDOWS = {"long": 0.3, "short": 0.16}  # s
# Required agreement with the reference, per case: from ~0.13 s the short probe's contacts
# rattle and no side reaches 1e-6 over 0.16 s (measured: 6e-6 at best for simulate_docking).
AGREEMENTS = {"long": 1e-6, "short": 1e-5}


def load() -> str:
    return f"load {os.getloadavg()[0]:.2f}"


def reference(model, x0, p, grid):
    """States on ``grid`` from casadock's erk at rtol = atol = 1e-14, and the contact-free mask."""
    from casadock.simulate import SimulationOptions
    from casadock.simulate.functions import chunk_integrator

    F = chunk_integrator(model, SimulationOptions(reltol=1e-14, abstol=1e-14), grid)
    X = F(x0=x0, p=np.r_[p, np.zeros(model.damping.size1_in(1))])["xf"].full().T
    normal = model["contact"](X[:, :model.nq].T, X[:, model.nq:].T, p)[2].full().max(axis=0)
    return X, normal <= 0


def error(X, ref, free) -> float:
    return float(np.abs(X - ref).max(axis=1)[free].max())


def numpy_rhs(model, p):
    """x' = (qd, M^-1 F) from the generated mass_matrix and forces, solved by numpy."""
    fM, fF, nq = model["mass_matrix"], model["forces"], model.nq

    def f(t, x):
        q, qd = x[:nq], x[nq:]
        return np.concatenate((qd, np.linalg.solve(fM(q, p).full(), fF(q, qd, p).full().ravel())))
    return f


def sweep(name, run, ref, free, agreement, warm=False):
    """Time ``run(tol)`` -> states from loose to tight; the loosest that agrees is returned.
    ``warm``: run once untimed first (simulate_docking builds, and compiles to C once per machine,
    the functions of each new set of numerical settings; that time is printed apart), then time
    the median of three calls (the baseline's calls take seconds and are timed once)."""
    for tol in TOLERANCES:
        if warm:
            t = time.perf_counter()
            run(tol)
            print(f"  {name:<16} tol {tol:.0e}: first call (build / compile / load the functions) "
                  f"{time.perf_counter() - t:.3f} s")
        walls = []
        for _ in range(3 if warm else 1):  # a call of ~0.1 s: the median of three, past the odd hiccup
            t = time.perf_counter()
            X = run(tol)
            walls.append(time.perf_counter() - t)
        wall = float(np.median(walls))
        if X is None:
            print(f"  {name:<16} tol {tol:.0e}: failed  ({load()})")
            continue
        err = error(X, ref, free)
        print(f"  {name:<16} tol {tol:.0e}: {wall:7.3f} s, err {err:.1e}  ({load()})", flush=True)
        if err <= agreement:
            return tol, wall, err
    return None


def case(label, scenario, window, agreement):
    import casadock
    from casadock.simulate.docking import initial_state
    from casadock.model import chain_model
    from scipy.integrate import solve_ivp

    model = chain_model("docking", LINKS)
    p = np.asarray(model.parameter_vector(scenario), dtype=float).ravel()
    x0 = np.asarray(initial_state(model, scenario), dtype=float).ravel()
    grid = OUTPUT_STEP * np.arange(1, round(window / OUTPUT_STEP) + 1)
    ref, free = reference(model, x0, p, grid)
    print(f"\n=== {label} probe, n = {LINKS}, 0..{window:g} s, output every {OUTPUT_STEP:g} s; "
          f"{100 * (1 - free.mean()):.1f}% of the grid in contact (excluded from the error) ===")

    def sim(tol):
        opts = casadock.SimulationOptions(time_limit=window, output_step=OUTPUT_STEP, reltol=tol, abstol=tol)
        r = casadock.simulate_docking(scenario, opts)
        keep = np.isin(np.round(r.t / OUTPUT_STEP).astype(int), np.round(grid / OUTPUT_STEP).astype(int))
        X = r.x[keep]
        return X if X.shape == ref.shape else None

    def scipy_run(method):
        f = numpy_rhs(model, p)

        def run(tol):
            try:  # a loose step can leave the state space (NaN, singular M): a failure, not an error
                sol = solve_ivp(f, (0.0, grid[-1]), x0, method=method, t_eval=grid, rtol=tol, atol=tol)
            except np.linalg.LinAlgError:
                return None
            return sol.y.T if sol.status == 0 else None
        return run

    results = {"simulate_docking": sweep("simulate_docking", sim, ref, free, agreement, warm=True)}
    for method in ("DOP853", "LSODA"):
        results[method] = sweep(f"numpy + {method}", scipy_run(method), ref, free, agreement)
    ours = results["simulate_docking"]
    print(f"\n  at equal accuracy (err <= {agreement:g} outside contact):")
    for name, res in results.items():
        if res is None:
            print(f"    {name:<16} no tolerance reached it")
            continue
        tol, wall, err = res
        ratio = f"x{wall / ours[1]:.1f} of simulate_docking" if ours else ""
        print(f"    {name:<16} tol {tol:.0e}  {wall:7.3f} s  err {err:.1e}  {ratio}")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--window", type=float, help="s (default: long 0.3, short 0.16)")
    ap.add_argument("--agreement", type=float, help="default: long 1e-6, short 1e-5")
    ap.add_argument("--case", choices=("long", "short", "both"), default="both")
    args = ap.parse_args(argv)
    import casadock

    print(f"bench_simulate: {os.cpu_count()} CPUs, {load()} at start")
    cases = {"long": casadock.presets.paper_long, "short": casadock.presets.paper_short}
    for label in (("long", "short") if args.case == "both" else (args.case,)):
        case(label, cases[label](), args.window or WINDOWS[label], args.agreement or AGREEMENTS[label])
    print(f"\n{load()} at the end")
    return 0


if __name__ == "__main__":
    sys.exit(main())
