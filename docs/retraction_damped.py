"""The figures of docs/retraction.md on the structure's damping (probe.damping_ratio) and the
damped latched start, n = 10:

    python docs/retraction_damped.py

Prints: (1) the damping ratio of modes 1-3 measured from free-vibration simulations at 10,
7.5 and 5 m (the slope of log E_vib over three periods) against the prescribed 1 %; (2) the
separation of two latched starts 1e-9 apart over 6 s, undamped and damped (growth rate);
(3) the 60 s constant-rate retraction from the latched start at CVODES 1e-8, 1e-10 and 1e-12:
E_vib(T), the dissipated energy, the energy balance and the wall time (with the load); (4)
when the peak mid-probe acceleration occurs and what it is after 1, 5 and 10 s.
"""

from __future__ import annotations

import argparse
import math
import os
import time

import numpy as np

from casadock import presets
from casadock.analyse import growth_rate, nearby_states, separation
from casadock.model import chain_modes, mode_state, retraction_model, retraction_parameters
from casadock.drive import Manoeuvre, Profile, constant_rate_profile
from casadock.simulate import simulate_retraction
from casadock.simulate.peaks import find_peaks
from casadock.studies import initial_state


def _hold(duration: float, intervals: int = 60) -> Profile:
    return Profile(duration, np.zeros(intervals), np.zeros(intervals))


def main() -> None:
    argparse.ArgumentParser(description=__doc__.splitlines()[0]).parse_args()
    sc = presets.paper_long()
    m = retraction_model(sc.probe.links)
    p = retraction_parameters(m, sc, shortest=2.5)
    print("(1) measured damping ratio, prescribed 0.01")
    print("length [m]  mode 1   mode 2   mode 3")
    for length in (10.0, 7.5, 5.0):
        omega, _ = chain_modes(m, p, length)
        ratios = []
        for k in (1, 2, 3):
            run = simulate_retraction(m, p, mode_state(m, p, length, 1e-3, mode=k),
                                      _hold(3 * 2 * np.pi / omega[k - 1]), substeps=4, reltol=1e-10, abstol=1e-12)
            ratios.append(-np.polyfit(run.t, np.log(run.vibration_energy), 1)[0] / (2 * omega[k - 1]))
        print(f"{length:10.1f}  " + "  ".join(f"{r:.5f}" for r in ratios))
    man = Manoeuvre()
    x0 = initial_state(sc, m, man, "latched")
    print("(2) separation of two latched starts 1e-9 apart, 6 s at full length (CVODES 1e-10)")
    for ratio in (0.0, 0.01):
        pr = retraction_parameters(m, sc, shortest=2.5, ratio=ratio)
        a, b = (simulate_retraction(m, pr, x, _hold(6.0, 30), substeps=2, reltol=1e-10, abstol=1e-10)
                for x in nearby_states(m, x0, 2, 1e-9, seed=1))
        d = separation(m, pr, a, b)
        lam, _ = growth_rate(a.t, d, ceiling=1e-2)
        print(f"  damping ratio {ratio:g}: d(0) = {d[0]:.3g}, d(6 s) = {d[-1]:.3g} sqrt(J), growth rate {lam:.2f} /s")
    print("(3) the 60 s constant-rate retraction from the latched start, damped")
    print(f"  load (uptime): {os.getloadavg()[0]:.2f}")
    runs = {}
    for tol in (1e-8, 1e-10, 1e-12):
        t0 = time.perf_counter()
        runs[tol] = r = simulate_retraction(m, p, x0, constant_rate_profile(man), reltol=tol, abstol=tol)
        s = r.summary
        print(f"  CVODES {tol:g}: E_vib(0) {s.initial_vibration_energy_J:.4f} J, E_vib(T) "
              f"{s.final_vibration_energy_J:.7g} J, dissipated {s.dissipated_energy_J:.5g} J, energy balance "
              f"{s.energy_balance_error_J:.2g} J, wall {time.perf_counter() - t0:.1f} s")
    rel = abs(runs[1e-8].summary.final_vibration_energy_J / runs[1e-12].summary.final_vibration_energy_J - 1)
    print(f"  E_vib(T) at 1e-8 against 1e-12: {rel:.2g} relative")
    r, prof = runs[1e-8], constant_rate_profile(man)
    starts = r.x[::(len(r.t) - 1) // man.intervals][:-1]  # the states at the intervals' starts

    def after(t: float) -> float:  # the peak over the intervals from t on, from the dense output
        k = math.ceil(t / man.dt)
        return find_peaks(m, p, starts[k:], prof.jerk[k:], prof.torque[k:], man.dt, 1e-8, 1e-8).mid_acceleration

    s = r.summary
    print(f"(4) peak mid-probe acceleration (the integrator's dense output) {s.peak_mid_acceleration_m_s2:.4g} m/s^2 "
          f"at t = {s.peak_mid_acceleration_time_s:.3f} s; after 1 s {after(1):.3g}, after 5 s {after(5):.3g}, "
          f"after 10 s {after(10):.3g} m/s^2 (on the output grid alone: "
          f"{np.abs(r.mid_acceleration).max():.4g} m/s^2)")


if __name__ == "__main__":
    main()
