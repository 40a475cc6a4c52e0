"""The retraction's integrator steps against their estimate (casadock.simulate.retraction.planned_steps).

    python benchmarks/bench_retraction_steps.py            # 2-10 links, tolerances 1e-4 to 1e-14

CVODES' Adams (functional iteration) is held by its stability at the chain's top elastic mode,
so a retraction takes about omega_max T steps whatever the tolerance. Each row simulates a
constant-rate retraction from the first mode (1 J) and prints the integrator's own count of
its steps (RetractionResult.steps) over omega_max T, omega_max at the shortest deployed length,
beside the wall time and the load.
"""

from __future__ import annotations

import os
import time

from casadock import Manoeuvre, presets
from casadock.drive import constant_rate_profile
from casadock.model import mode_state, retraction_model, retraction_parameters
from casadock.simulate import simulate_retraction
from casadock.simulate.retraction import planned_steps

#: (links, probe.bending_stiffness [N m^2], tolerance, manoeuvre)
ROWS = [(2, 1e6, 1e-8, Manoeuvre()), (2, 1e8, 1e-8, Manoeuvre()), (2, 1e8, 1e-4, Manoeuvre()),
        (2, 1e8, 1e-14, Manoeuvre()), (2, 1e8, 1e-8, Manoeuvre(10.0, 9.0, 12.0, intervals=24)),
        (3, 1e6, 1e-8, Manoeuvre()), (5, 1900.0, 1e-8, Manoeuvre()), (10, 1900.0, 1e-8, Manoeuvre())]


def main() -> None:
    print("links  EJ [N m^2]  tol    T [s]  l [m]  omega_max [rad/s]  steps    steps / (omega_max T)  wall")
    for links, stiffness, tol, man in ROWS:
        sc = presets.paper_long().with_values({"probe.links": links, "probe.bending_stiffness": stiffness})
        model = retraction_model(links)
        p = retraction_parameters(model, sc)
        x0 = mode_state(model, p, man.initial_length, 1.0)
        t0 = time.perf_counter()
        run = simulate_retraction(model, p, x0, constant_rate_profile(man), substeps=1, reltol=tol, abstol=tol)
        wall = time.perf_counter() - t0
        shortest = min(man.initial_length, man.final_length)
        planned, omega = planned_steps(model, p, shortest, man.duration)
        print(f"{links:5d}  {stiffness:10.3g}  {tol:5.0e}  {man.duration:5g}  {shortest:5g}  {omega:17.4g}  "
              f"{run.steps:7d}  {run.steps / planned:21.2f}  {wall:.1f} s (load {os.getloadavg()[0]:.1f})",
              flush=True)


if __name__ == "__main__":
    main()
