"""How fast nearby starts separate: the latched state against the first-mode start.

    python docs/retraction_chaos.py [--tolerance 1e-12] [--seconds 6] [--damping D]

For each start (n = 10): two starts a relative 1e-9 apart in their speeds
(casadock.analyse.nearby_states), simulated with CVODES at ``--tolerance`` for
``--seconds``, at the fixed length of 10 m and over the first seconds of the default
constant-rate retraction. Prints their separation d(t) = sqrt(dq'^T M dq') [sqrt(J)] at a few
times, its growth rate lambda (the slope of ln d until d reaches 1e-2 sqrt(J)) and the time
it takes round-off (1e-16 of the state) to grow to that size, ln(1e-2 / (1e-16 sqrt(2 E))) /
lambda. ``--damping`` sets probe.joint_damping [N m^2 s] (default 0, the paper's). About a
minute at 1e-12.
"""

from __future__ import annotations

import argparse
import math

import numpy as np

from casadock.analyse import growth_rate, nearby_states, separation
from casadock.model import retraction_model
from casadock.drive import Manoeuvre, Profile, constant_rate_profile
from casadock.simulate import simulate_retraction
from casadock.studies import initial_state
from casadock import presets

CEILING = 1e-2  # sqrt(J): well below the size of the motion (sqrt(2 E_vib) ~ 17 sqrt(J) latched)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--tolerance", type=float, default=1e-12)
    ap.add_argument("--seconds", type=float, default=6.0)
    ap.add_argument("--damping", type=float, default=0.0)
    args = ap.parse_args()
    sc = presets.paper_long().with_values({"probe.joint_damping": args.damping})
    m = retraction_model(sc.probe.links)
    p = m.chain.parameter_vector(sc)
    man = Manoeuvre()
    k = round(args.seconds / man.dt)
    constant = constant_rate_profile(man)
    drives = {"fixed length": Profile(k * man.dt, np.zeros(k), np.zeros(k)),
              "constant-rate retraction": Profile(k * man.dt, constant.jerk[:k], constant.torque[:k])}
    print(f"n = {sc.probe.links}, joint damping {args.damping:g} N m^2 s, CVODES {args.tolerance:g}, "
          f"starts a relative 1e-9 apart, {k * man.dt:g} s")
    print("| start | drive | E_vib(0) [J] | d(0) | d(1 s) | d(2 s) | d(end) [sqrt(J)] | lambda [1/s] "
          "| d reaches 1e-2 at [s] | round-off reaches 1e-2 in [s] |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for start in ("latched", "mode"):
        x0 = initial_state(sc, m, man, start)
        E0 = float(m.vibration_energy(x0[:m.nq], x0[m.nq:2 * m.nq], p))
        for name, drive in drives.items():
            a, b = (simulate_retraction(m, p, x, drive, reltol=args.tolerance, abstol=args.tolerance)
                    for x in nearby_states(m, x0, 2, 1e-9))
            d = separation(m, p, a, b)
            lam, t_c = growth_rate(a.t, d, CEILING)
            at = lambda s: d[min(np.searchsorted(a.t, s), len(d) - 1)]  # noqa: E731
            # a growth rate only where the separation did grow to the ceiling; below it, the
            # fitted slope is the integrator's noise on a separation that stays put
            grew = d.max() >= CEILING
            horizon = f"{math.log(CEILING / (1e-16 * math.sqrt(2 * E0))) / lam:.1f}" if grew else "never"
            reached = f"{t_c:.2f}" if grew else "never"
            print(f"| {start} | {name} | {E0:.4g} | {d[0]:.2e} | {at(1.0):.2e} | {at(2.0):.2e} | {d[-1]:.2e} "
                  f"| {lam:.2f} | {reached} | {horizon} |", flush=True)


if __name__ == "__main__":
    main()
