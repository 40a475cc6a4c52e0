"""Benchmark: the spatial retraction against the planar one in the same process.

    python benchmarks/bench_spatial_retraction.py               # n = 10, 10 -> 5 m in 60 s
    python benchmarks/bench_spatial_retraction.py --links 3 --repeat 3

Both models retract the paper's long probe at the constant rate from the same start, the
planar latched state (the planar docking run to the docking instant and latched), the
spatial model's as casadock.model.spatial_retraction.planar_state_in_space maps it: the whole
simulation (integration, the peaks from the dense output, the histories; the spatial one with
E_vib by family), CVODES at 1e-8 as `casadock retract` runs it. Each model's first call builds
(and the spatial ODE compiles, once per machine) its functions: printed apart, not timed. Then
the median of ``--repeat`` calls, alternated, and their ratio; and the two runs' E_vib(T), whose
relative difference is the planar restriction's (the issue's bound: 1e-6). Then the integration
alone (no peaks, no histories), the spatial ODE interpreted and compiled, against the planar
model's (its MX ODE, interpreted).
"""

from __future__ import annotations

import argparse
import dataclasses
import os
import statistics
import time

import numpy as np

from casadock.drive import Manoeuvre, constant_rate_profile
from casadock.model import retraction_model, retraction_parameters
from casadock.model.spatial_retraction import compiled_model, planar_state_in_space, spatial_retraction_model
from casadock.params import presets
from casadock.simulate import simulate_retraction
from casadock.simulate.retraction import integrate
from casadock.simulate.spatial_retraction import simulate_spatial_retraction
from casadock.studies.latched import initial_state


def _timed(f, *args):
    t0 = time.perf_counter()
    out = f(*args)
    return time.perf_counter() - t0, out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--links", type=int, default=10)
    ap.add_argument("--repeat", type=int, default=1)
    args = ap.parse_args()
    n = args.links
    print(f"load before: {os.getloadavg()[0]:.2f}")
    sc = presets.paper_long()
    sc = dataclasses.replace(sc, probe=dataclasses.replace(sc.probe, links=n))
    manoeuvre = Manoeuvre()
    profile = constant_rate_profile(manoeuvre)
    planar = retraction_model(n)
    pp = retraction_parameters(planar, sc)
    xp = initial_state(sc, planar, manoeuvre, "latched")
    t_build, spatial = _timed(spatial_retraction_model, n)
    ps = spatial.parameter_vector(sc)
    xs = planar_state_in_space(spatial, planar, xp)
    t_compile, _ = _timed(compiled_model, n)
    print(f"n = {n}: spatial model built in {t_build:.1f} s, its ODE compiled (or loaded) in {t_compile:.1f} s")

    runs = {"planar": lambda: simulate_retraction(planar, pp, xp, profile),
            "spatial": lambda: simulate_spatial_retraction(spatial, ps, xs, profile.in_space())}
    for run in runs.values():  # first calls: integrators built, signals compiled
        run()
    times = {name: [] for name in runs}
    results = {}
    for _ in range(args.repeat):
        for name, run in runs.items():
            t, results[name] = _timed(run)
            times[name].append(t)
    med = {name: statistics.median(v) for name, v in times.items()}
    print(f"60 s constant-rate retraction, median of {args.repeat}: planar {med['planar']:.2f} s, "
          f"spatial {med['spatial']:.2f} s, ratio spatial / planar {med['spatial'] / med['planar']:.2f}")
    e_p, e_s = (results[k].summary.final_vibration_energy_J for k in ("planar", "spatial"))
    print(f"E_vib(T): planar {e_p!r} J, spatial {e_s!r} J, relative difference {e_s / e_p - 1:.2e}")

    # the integration alone (no peaks, no histories): the planar model, the spatial one interpreted and compiled
    controls = np.column_stack([profile.jerk, profile.torque])
    spatial_controls = np.column_stack([profile.jerk, profile.in_space().torque])
    fr = np.arange(1, 11) / 10
    h = manoeuvre.dt
    bound = 1e7  # the integrator's step bound's basis (casadock.simulate.retraction.integrate): not binding here
    t_p, _ = _timed(integrate, planar, pp, xp, controls, h, fr, 1e-8, 1e-8, "cvodes", bound)
    t_i, _ = _timed(integrate, spatial, ps, xs, spatial_controls, h, fr, 1e-8, 1e-8, "cvodes", bound)
    t_c, _ = _timed(integrate, compiled_model(n), ps, xs, spatial_controls, h, fr, 1e-8, 1e-8, "cvodes", bound)
    print(f"the integration alone: planar {t_p:.2f} s, spatial interpreted {t_i:.2f} s ({t_i / t_p:.2f}x), "
          f"spatial compiled {t_c:.2f} s ({t_c / t_p:.2f}x)")
    print(f"load after: {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
