"""Benchmark: the retraction OCP for n = 10 links on 200 intervals, IPOPT with the exact
Hessian (casadock's block-structured second derivatives), its interval functions interpreted
by CasADi and compiled to C (casadock.model.compiled), against the limited-memory (L-BFGS) Hessian,
in the same run, from the same warm start.

All three solve the problem of :func:`casadock.ocp.optimise` for the default manoeuvre
(10 -> 5 m in 60 s) from the pure first-mode start (the latched start adds two minutes of
CVODES simulation of the docking-excited high link modes, not OCP time). Reported: IPOPT's
wall time (``solve_s``: the IPOPT call, function evaluations included, problem construction
excluded and printed separately), iterations, status, and the final vibration energy
re-measured by simulating each optimal profile.

With ``--orderings`` it instead solves the exact, compiled problem with each of MUMPS'
fill-reducing orderings (casadock uses AMD) and prints IPOPT and MUMPS' share of the time per
iteration.
It prints the operation count of the interval Hessian as built (control.py) against CasADi's
Hessian of the composed Lagrangian.

    python benchmarks/bench_control.py [--links 10] [--intervals 200] [--start mode] [--print-level 5] [--orderings]
"""

from __future__ import annotations

import argparse
import json
import time

import casadi as ca

from casadock.model import retraction_model
from casadock.ocp import ControlProblem, SolverOptions, optimise, output_fractions
from casadock.drive import Manoeuvre, constant_rate_profile
from casadock.simulate import simulate_retraction
from casadock.ocp.transcription import interval_functions
from casadock.studies import STARTS, initial_state
from casadock import presets


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--links", type=int, default=10)
    ap.add_argument("--intervals", type=int, default=200)
    ap.add_argument("--duration", type=float, default=60.0)
    ap.add_argument("--start", default="mode", choices=STARTS)
    ap.add_argument("--lbfgs-max-iter", type=int, default=3000)
    ap.add_argument("--print-level", type=int, default=0, help="IPOPT's (5: the iteration log)")
    ap.add_argument("--orderings", action="store_true", help="compare MUMPS' orderings instead")
    args = ap.parse_args()

    sc = presets.paper_long().with_values({"probe.links": args.links})
    man = Manoeuvre(duration=args.duration, intervals=args.intervals)
    model = retraction_model(args.links)
    p = model.chain.parameter_vector(sc)
    t0 = time.perf_counter()
    x0 = initial_state(sc, model, man, args.start)
    base = constant_rate_profile(man)
    fr = output_fractions(ControlProblem().degree, ControlProblem().scheme)
    run = simulate_retraction(model, p, x0, base, fractions=fr)
    simulate = lambda profile, at: simulate_retraction(model, p, x0, profile, fractions=at)  # noqa: E731
    print(f"n = {args.links}, {args.intervals} intervals, {args.start} start; warm start simulated in "
          f"{time.perf_counter() - t0:.1f} s; constant rate ends with {run.summary.final_vibration_energy_J:.4g} J")
    t0 = time.perf_counter()
    interval_functions(model, 1, "legendre", False, True, print)  # compiled now, or found in the cache
    print(f"interval functions built and compiled (or loaded from the cache) in {time.perf_counter() - t0:.1f} s")
    if args.orderings:
        print("MUMPS orderings, exact Hessian, compiled:")
        # mumps_pivot_order: 0 AMD (casadock's), 2 AMF, 5 METIS, 6 QAMD
        for order, name in ((0, "AMD"), (2, "AMF"), (5, "METIS"), (6, "QAMD")):
            opts = SolverOptions(continuation=False, max_iter=1000, ipopt={"mumps_pivot_order": order})
            sol = optimise(model, p, x0, man, base, simulate, solver=opts, baseline_run=run)
            ev = sum(sol.evaluation_s.values())
            print(json.dumps({"ordering": name, "status": sol.status, "iterations": sol.iterations,
                              "solve_s": round(sol.solve_s, 2),
                              "ipopt_per_iteration_s": round((sol.solve_s - ev) / max(sol.iterations, 1), 3),
                              "predicted_final_vibration_energy_J": sol.predicted_final_vibration_energy_J}), flush=True)
        return
    fn = interval_functions(model, 1, "legendre", False, False)
    nv, ng = fn.nv, fn.ng
    v, last, sigma = ca.SX.sym("v", nv), ca.SX.sym("last"), ca.SX.sym("sigma")
    lam, c = ca.SX.sym("lam", ng), ca.SX.sym("c", fn.hess.size1_in(4))
    f, g = fn.fg(v, last, c)
    composed = ca.Function("composed", [v, last, sigma, lam, c], [ca.triu(ca.hessian(sigma * f + ca.dot(lam, g), v)[0])])
    print(f"interval Hessian: {fn.hess.n_instructions()} operations; CasADi's Hessian of the composed "
          f"Lagrangian: {composed.n_instructions()} (ratio {fn.hess.n_instructions() / composed.n_instructions():.2f})")
    rows = []
    for hessian, compiled, max_iter in (("exact", False, 1000), ("exact", True, 1000),
                                        ("limited-memory", True, args.lbfgs_max_iter)):
        opts = SolverOptions(hessian=hessian, compiled=compiled, max_iter=max_iter, continuation=False,
                             print_level=args.print_level)
        sol = optimise(model, p, x0, man, base, simulate, solver=opts, baseline_run=run)
        E = simulate_retraction(model, p, x0, sol.profile, fractions=fr).summary.final_vibration_energy_J \
            if sol.success else float("nan")
        ev = sum(sol.evaluation_s.values())
        rows.append({"hessian": hessian, "compiled": compiled, "status": sol.status, "iterations": sol.iterations,
                     "build_s": round(sol.build_s, 2), "solve_s": round(sol.solve_s, 2),
                     # per iteration: CasADi's evaluations (the Hessian's apart), and the rest:
                     # IPOPT's linear algebra (MUMPS) and bookkeeping
                     "per_iteration_s": round(sol.solve_s / max(sol.iterations, 1), 3),
                     "hessian_per_iteration_s": round(sol.evaluation_s.get("hess_l", 0.0) / max(sol.iterations, 1), 3),
                     "other_evaluations_per_iteration_s":
                         round((ev - sol.evaluation_s.get("hess_l", 0.0)) / max(sol.iterations, 1), 3),
                     "ipopt_per_iteration_s": round((sol.solve_s - ev) / max(sol.iterations, 1), 3),
                     "final_vibration_energy_J": E,
                     "ratio_to_constant_rate": E / run.summary.final_vibration_energy_J})
        if len(rows) == 1:
            print(f"NLP: {sol.size[0]} variables, {sol.size[1]} constraints", flush=True)
        print(json.dumps(rows[-1]), flush=True)
    interpreted, exact, lbfgs = rows
    print(f"\nexact Hessian, interpreted: {interpreted['solve_s']:.1f} s; compiled: {exact['solve_s']:.1f} s "
          f"({exact['iterations']} iterations; time ratio compiled / interpreted = "
          f"{exact['solve_s'] / interpreted['solve_s']:.2f}); limited-memory, compiled: {lbfgs['solve_s']:.1f} s, "
          f"{lbfgs['iterations']} iterations ({lbfgs['status']}); time ratio limited-memory / exact = "
          f"{lbfgs['solve_s'] / exact['solve_s']:.2f}")


if __name__ == "__main__":
    main()
