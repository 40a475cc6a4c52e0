"""Benchmark: the spatial docking against the planar one in the same process, and the spatial
model's derivation and assembly against the number of links.

    python benchmarks/bench_spatial.py                 # n = 10: the docking, both models; derivation
    python benchmarks/bench_spatial.py --links 5 10 20 --repeat 3

Docking (paper's long probe, the default settings, whole run to docking): each model's first
call builds its functions (and compiles them, once per machine and set of settings: printed
apart, not timed); then the median of ``--repeat`` calls, planar and spatial alternated, and
their ratio. Three starts: the planar one (the spatial motion stays in the plane), the tip
0.5 m out of the plane, and a nutating debris (debris.axial_inertia = 600 kg m^2, spin 20 deg/s).

Derivation: SymPy deriving the spatial pieces and printing the generated module (independent of
n: the pieces are a joint's, a body's, the wall's), then building the SX model of n links from
it (the articulated-body assembly, O(n)), with its operation count, beside the planar model's.
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

import casadock
from casadock.model import chain_model
from casadock.model.spatial import spatial_model
from casadock.simulate import SimulationOptions, simulate_docking
from casadock.simulate.spatial_docking import simulate_spatial_docking

STARTS = {"planar start": {}, "offset_z = 0.5 m": {"initial.offset_z": 0.5},
          "nutating debris": {"debris.axial_inertia": 600.0, "debris.spin_deg_s": 20.0}}


def _timed(f, *args) -> float:
    t0 = time.perf_counter()
    f(*args)
    return time.perf_counter() - t0


def docking(links: int, repeat: int) -> None:
    options = SimulationOptions()
    print(f"docking, long probe, n = {links}, erk at {options.reltol:g}, to docking (load {os.getloadavg()[0]:.2f})")
    for name, values in STARTS.items():
        scenario = casadock.presets.paper_long().with_values({"probe.links": links, **values})
        first = _timed(simulate_spatial_docking, scenario, options)
        planar_first = _timed(simulate_docking, scenario, options) if not values else None
        spatial, planar = [], []
        for _ in range(repeat):
            spatial.append(_timed(simulate_spatial_docking, scenario, options))
            if not values:
                planar.append(_timed(simulate_docking, scenario, options))
        s = statistics.median(spatial)
        line = f"  {name:18s} spatial {s:.3f} s (first call, building: {first:.2f} s)"
        if planar:
            p = statistics.median(planar)
            line += f"; planar {p:.3f} s (first {planar_first:.2f} s); ratio spatial/planar {s / p:.2f}"
        print(line)
    print(f"  (load {os.getloadavg()[0]:.2f})")


def derivation(counts: list[int]) -> None:
    from casadock.derivation import spatial_module  # SymPy: only here

    t = _timed(spatial_module.render)
    print(f"spatial derivation and generation (any n): {t:.2f} s (load {os.getloadavg()[0]:.2f})")
    for n in counts:
        t = _timed(spatial_model, n)  # the first call in this process builds it
        planar = chain_model("docking", n)
        print(f"  n = {n:3d}: spatial model assembled in {t:.2f} s, ODE {spatial_model(n).ode.n_instructions()} "
              f"operations (planar: {planar.ode.n_instructions()})")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--links", type=int, nargs="+", default=[10])
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    derivation(args.links)
    for n in args.links:
        docking(n, args.repeat)


if __name__ == "__main__":
    main()
