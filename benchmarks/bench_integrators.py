"""Which CasADi integrator for docking: the three plugins on the same full docking run.

    python benchmarks/bench_integrators.py [--case long|short] [--links N]

Times ``simulate_docking`` to its outcome with each integrator at two tolerances and prints
the outcome, docking time, peaks and conservation, with each wall time as a ratio to the
default (erk, 1e-10) measured in the same process.
"""

from __future__ import annotations

import argparse
import time

from casadock import presets
from casadock.simulate import INTEGRATORS, SimulationOptions, simulate_docking
from casadock.model import chain_model


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--case", default="long", choices=presets.CASES)
    ap.add_argument("--links", type=int, default=10)
    args = ap.parse_args(argv)
    sc = presets.case(args.case).with_values({"probe.links": args.links})
    chain_model("docking", args.links)  # build once, outside the timings
    rows = []
    for integrator in INTEGRATORS:
        for tol in (1e-8, 1e-10):
            opts = SimulationOptions(integrator=integrator, reltol=tol, abstol=tol)
            t0 = time.perf_counter()
            s = simulate_docking(sc, opts).summary
            rows.append((integrator, tol, time.perf_counter() - t0, s))
    base = next(w for i, tol, w, _ in rows if i == "erk" and tol == 1e-10)
    print(f"{args.case} probe, n = {args.links}: full docking run per integrator")
    print(f"{'integrator':>10} {'tol':>6} {'wall [s]':>9} {'/default':>8} {'outcome':>8} {'t_dock [s]':>10} "
          f"{'peak [deg/s2]':>13} {'momentum':>9} {'energy':>9}")
    for integrator, tol, wall, s in rows:
        print(f"{integrator:>10} {tol:6.0e} {wall:9.2f} {wall / base:8.2f} {s.outcome:>8} "
              f"{s.t_dock_s or float('nan'):10.5f} {s.peak_tug_angular_acceleration_deg_s2:13.2f} "
              f"{s.momentum_drift_rel:9.1e} {s.energy_drift_rel:9.1e}")


if __name__ == "__main__":
    main()
