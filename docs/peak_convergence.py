"""The reported peaks converge: docs/retraction.md ("The peaks") and docs/docking.md.

    python docs/peak_convergence.py [--links N]

(1) The docking (the paper's long probe): its peaks read on the integrator's dense output at
    the default output step of 10 us, and at 5 and 2.5 us.
(2) The 60 s constant-rate retraction from the damped latched start (n = 10, 10 -> 5 m): its
    peaks from the sweep at the default 1 ms and at 0.5 and 0.25 ms (casadock.simulate.peaks),
    against the largest value on the output grid (10 points per interval) alone.
Wall times carry the load beside them.
"""

from __future__ import annotations

import argparse
import os
import time
from dataclasses import replace

import numpy as np

from casadock import presets
from casadock.drive import Manoeuvre, constant_rate_profile
from casadock.model import retraction_model, retraction_parameters
from casadock.simulate import simulate_docking, simulate_retraction
from casadock.simulate.options import SimulationOptions
from casadock.simulate.peaks import PEAK_STEP
from casadock.studies.latched import damped_from, initial_state


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--links", type=int, default=10)
    links = ap.parse_args().links
    sc = presets.paper_long().with_values({"probe.links": links})
    print(f"load (uptime): {os.getloadavg()[0]:.2f}")
    print("(1) docking, the long probe: output step -> raw peak tug angular acceleration [deg/s^2], "
          "filtered (20 Hz), first phase, peak contact force [N], peak root bending moment [N m]")
    for step in (1e-5, 5e-6, 2.5e-6):
        t0 = time.perf_counter()
        s = simulate_docking(sc, replace(SimulationOptions(), output_step=step)).summary
        print(f"  {step * 1e6:4.1f} us: {s.peak_tug_angular_acceleration_deg_s2:.10g}, "
              f"{s.peak_tug_angular_acceleration_filtered_deg_s2:.10g}, {s.peak_first_phase_filtered_deg_s2:.10g}, "
              f"{s.peak_contact_force_N:.10g}, {s.peak_root_bending_moment_N_m:.10g} ({time.perf_counter() - t0:.1f} s)")
    man = Manoeuvre()
    model = retraction_model(links)
    p = retraction_parameters(model, sc, damped_from(sc, man))
    x0 = initial_state(sc, model, man, "latched", 1.0)
    profile = constant_rate_profile(man)
    print("(2) constant-rate retraction, latched start: sweep step -> peak |a_mid| [m/s^2] at t [s], "
          "peak |actuator force| [N], peak E_vib [J]")
    for step in (PEAK_STEP, PEAK_STEP / 2, PEAK_STEP / 4):
        t0 = time.perf_counter()
        r = simulate_retraction(model, p, x0, profile, peak_step=step)
        s = r.summary
        print(f"  {step * 1e3:5.3f} ms: {s.peak_mid_acceleration_m_s2:.10g} at {s.peak_mid_acceleration_time_s:.6f}, "
              f"{s.peak_actuator_force_N:.10g}, {s.peak_vibration_energy_J:.10g} ({time.perf_counter() - t0:.1f} s)")
    a = np.abs(r.mid_acceleration)
    print(f"  the output grid alone (10 points per interval): {a.max():.6g} m/s^2 at t = {r.t[a.argmax()]:.3f} s")


if __name__ == "__main__":
    main()
