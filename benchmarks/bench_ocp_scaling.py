"""Benchmark: the retraction OCP's solve against the number of intervals, in one run.

    python benchmarks/bench_ocp_scaling.py [--links 10] [--intervals 100 200 400]

n = 10, 10 -> 5 m in 60 s, rate only, exact Hessian, compiled interval functions, from a pure
first mode of 1 J (the damped retraction model), each grid warm-started from its own simulated
constant-rate profile. Prints per grid the IPOPT wall time, iterations and time per iteration,
each as a ratio to the first grid's, E_vib(T) of the optimum re-simulated (CVODES 1e-8), and
the fitted exponents of the solve and per-iteration times in N, with the load beside.
"""

from __future__ import annotations

import argparse
import math
import os

import numpy as np

from casadock import presets
from casadock.model import mode_state, retraction_model, retraction_parameters
from casadock.ocp import ControlProblem, optimise, output_fractions
from casadock.drive import Manoeuvre, constant_rate_profile
from casadock.simulate import simulate_retraction


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--links", type=int, default=10)
    ap.add_argument("--intervals", type=int, nargs="+", default=[100, 200, 400])
    args = ap.parse_args()
    sc = presets.paper_long().with_values({"probe.links": args.links})
    model = retraction_model(args.links)
    p = retraction_parameters(model, sc)
    problem = ControlProblem()
    x0 = mode_state(model, p, 10.0, 1.0)
    fr = output_fractions(problem.degree, problem.scheme)
    simulate = lambda profile, at: simulate_retraction(model, p, x0, profile, fractions=at)  # noqa: E731
    rows = []
    print(f"n = {args.links}, 10 -> 5 m in 60 s, rate only, first mode 1 J; load {os.getloadavg()[0]:.2f} at the start")
    for N in args.intervals:
        man = Manoeuvre(intervals=N)
        base = constant_rate_profile(man)
        run = simulate_retraction(model, p, x0, base, fractions=fr)
        sol = optimise(model, p, x0, man, base, simulate, problem, baseline_run=run)
        E = (simulate_retraction(model, p, x0, sol.profile, reltol=1e-8, abstol=1e-8).summary.final_vibration_energy_J
             if sol.profile is not None else math.nan)
        rows.append((N, sol.solve_s, sol.iterations, sol.status, E, run.summary.final_vibration_energy_J))
        print(f"  N = {N}: {sol.status}, {sol.iterations} iterations, {sol.solve_s:.2f} s "
              f"({sol.solve_s / max(sol.iterations, 1) * 1e3:.1f} ms each); E_vib(T) {E:.4g} J "
              f"(constant rate {run.summary.final_vibration_energy_J:.4g} J); load {os.getloadavg()[0]:.2f}", flush=True)
    first = rows[0]
    print("\n| intervals | IPOPT [s] | iterations | per iteration [ms] | solve / first | per iteration / first | E_vib(T) optimal / constant |")
    print("|---|---|---|---|---|---|---|")
    for N, t, it, _, E, E0 in rows:
        per, per0 = t / max(it, 1), first[1] / max(first[2], 1)
        print(f"| {N} | {t:.2f} | {it} | {per * 1e3:.1f} | {t / first[1]:.2f} | {per / per0:.2f} | {E / E0:.3f} |")
    if len(rows) > 1:
        logN = np.log([r[0] for r in rows])
        slope = lambda y: float(np.polyfit(logN, np.log(y), 1)[0])  # noqa: E731
        print(f"fitted exponents in N: solve {slope([r[1] for r in rows]):.2f}, per iteration "
              f"{slope([r[1] / max(r[2], 1) for r in rows]):.2f}; load {os.getloadavg()[0]:.2f} at the end")


if __name__ == "__main__":
    main()
