"""The figures of docs/retraction.md "State estimation" on what the filter's directions leave out
of the sensors' readings (casadock.ocp.ekf.UNRESOLVED, UNRESOLVED_DECAY), n = 10:

    python docs/estimation_unresolved.py [--seed 3]

Simulates plant 0 of the seed (casadock.studies.mpc.draw_plants) from its own latched state at
the constant rate (CVODES 1e-8) and prints, over successive 6 s, the RMS of h(x) - h(x_slow)
per channel: the readings of the whole state minus those of its first two elastic modes
(casadock.model.slow_part), the sensors free of their errors (casadock.ocp.ekf.measurement_function).
"""

from __future__ import annotations

import argparse

import numpy as np

from casadock import Manoeuvre, presets
from casadock.drive import constant_rate_profile
from casadock.model import retraction_model, retraction_parameters, slow_part
from casadock.ocp.ekf import measurement_function
from casadock.params.sensors import CHANNELS
from casadock.simulate import simulate_retraction
from casadock.studies.latched import damped_from, initial_state
from casadock.studies.mpc import PlantUncertainty, draw_plants


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seed", type=int, default=3)
    args = ap.parse_args()
    sc = presets.paper_long()
    man = Manoeuvre()
    model = retraction_model(sc.probe.links)
    _, EJ, J2, offset = draw_plants(sc, PlantUncertainty(), 1, args.seed)[0]
    plant = sc.with_values({"probe.bending_stiffness": EJ, "debris.inertia": J2, "initial.offset": offset})
    p_nominal = retraction_parameters(model, sc, damped_from(sc, man))
    p = retraction_parameters(model, plant, damped_from(plant, man))
    run = simulate_retraction(model, p, initial_state(plant, model, man, "latched"), constant_rate_profile(man),
                              substeps=1)
    h = measurement_function(model)
    d = np.array([np.asarray(h(x, p_nominal)).ravel() - np.asarray(h(slow_part(model, p, x, 2), p_nominal)).ravel()
                  for x in run.x])
    print(f"plant 0 of seed {args.seed}: RMS of h(x) - h(x_slow) per 6 s ({', '.join(CHANNELS)})")
    per = round(6.0 / man.dt)
    for k in range(0, man.intervals, per):
        rms = np.sqrt(np.mean(d[k:k + per] ** 2, axis=0))
        print(f"  t = {k * man.dt:4.0f}-{(k + per) * man.dt:2.0f} s: " + "  ".join(f"{v:.3g}" for v in rms))


if __name__ == "__main__":
    main()
