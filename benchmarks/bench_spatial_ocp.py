"""Benchmark: the spatial retraction OCP against the planar one in the same process.

    python benchmarks/bench_spatial_ocp.py                     # n = 3, N = 200, the rate only
    python benchmarks/bench_spatial_ocp.py --torque            # rate + torque (from this start it
                                                               # damps the mode to ~1e-12 J)

Both OCPs (casadock.ocp: the same transcription, one on the planar model, one on the tug-frame
model of casadock.model.tug_frame) start from the planar first-mode state (1 J) at 10 m and
retract 10 -> 5 m in 60 s on N intervals, so that they solve the same problem. Printed: the size
of each model's interval functions (CasADi instructions of f and g, of g's Jacobian and of the
Lagrangian's Hessian block), the first call's build and compile time (once per machine, then
from the cache; not part of the ratio), then each OCP's IPOPT solve (wall time, iterations,
CasADi's evaluation share) and the ratio spatial / planar, and their predicted E_vib(T) (the
planar restriction: they agree to the grid's coordinate effect, ~1e-6).
"""

from __future__ import annotations

import argparse
import dataclasses
import os
import time

from casadock.drive import Manoeuvre, constant_rate_profile
from casadock.model import retraction_model, retraction_parameters
from casadock.model.spatial_retraction import planar_state_in_space
from casadock.model.tug_frame import tug_frame_model
from casadock.ocp import ControlProblem, SolverOptions, optimise
from casadock.ocp.transcription import interval_functions
from casadock.params import presets
from casadock.simulate import simulate_retraction
from casadock.simulate.spatial_retraction import simulate_spatial_retraction
from casadock.studies.latched import initial_state
from casadock.studies.spatial_retraction import _Run


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--links", type=int, default=3)
    ap.add_argument("--intervals", type=int, default=200)
    ap.add_argument("--torque", action="store_true")
    ap.add_argument("--hessian", default="exact", choices=("exact", "limited-memory"))
    args = ap.parse_args()
    n = args.links
    print(f"load before: {os.getloadavg()[0]:.2f}")
    sc = presets.paper_long()
    sc = dataclasses.replace(sc, probe=dataclasses.replace(sc.probe, links=n))
    man = Manoeuvre(intervals=args.intervals)
    problem, solver = ControlProblem(torque=args.torque), SolverOptions(hessian=args.hessian)
    planar = retraction_model(n)
    pp = retraction_parameters(planar, sc)
    xp = initial_state(sc, planar, man, "mode", 1.0)
    t0 = time.perf_counter()
    tf = tug_frame_model(n)
    print(f"tug-frame model built in {time.perf_counter() - t0:.1f} s")
    ps = tf.spatial.parameter_vector(sc)
    xs = planar_state_in_space(tf.spatial, planar, xp)
    base = constant_rate_profile(man)
    for name, model in (("planar", planar), ("spatial", tf)):
        fn = interval_functions(model, problem.degree, problem.scheme, problem.torque, compiled=False)
        print(f"{name:8s} interval functions (instructions): f, g {fn.fg.n_instructions()}, "
              f"dg/dv {fn.jac.n_instructions()}, Hessian {fn.hess.n_instructions()}")
        t0 = time.perf_counter()
        interval_functions(model, problem.degree, problem.scheme, problem.torque, compiled=True, log=print)
        print(f"{name:8s} compiled (or loaded) in {time.perf_counter() - t0:.1f} s")

    def spatial_run(profile, output):
        run = simulate_spatial_retraction(tf.spatial, ps, xs, profile.in_space(), fractions=output)
        return _Run(run.t, tf.reduced(run.x), run.mid_acceleration)

    out = {}
    for name in ("planar", "spatial"):
        t0 = time.perf_counter()
        if name == "planar":
            sol = optimise(planar, pp, xp, man, base,
                           lambda profile, output: simulate_retraction(planar, pp, xp, profile, fractions=output),
                           problem, solver)
        else:
            sol = optimise(tf, ps, tf.reduced(xs)[0], man, base.in_space(), spatial_run, problem, solver)
        wall = time.perf_counter() - t0
        out[name] = sol
        evaluation = sum(sol.evaluation_s.values())
        print(f"{name:8s} {sol.status}: {sol.iterations} iterations, IPOPT {sol.solve_s:.1f} s (evaluations "
              f"{evaluation:.1f} s), with the warm start's simulation {wall:.1f} s; predicted E_vib(T) "
              f"{sol.predicted_final_vibration_energy_J:.10g} J, ratio to the constant rate "
              f"{sol.predicted_final_vibration_energy_J / sol.reference_final_vibration_energy_J:.4f}")
    a, b = out["planar"], out["spatial"]
    print(f"spatial / planar IPOPT time: {b.solve_s / a.solve_s:.2f}; predicted E_vib(T) differ by "
          f"{abs(b.predicted_final_vibration_energy_J / a.predicted_final_vibration_energy_J - 1):.2e} relative")
    print(f"load after: {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
