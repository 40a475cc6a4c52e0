"""The retraction of a profiled probe in docs/retraction.md: the constant-rate retraction (10 -> 5 m
in 60 s from the latched state, n = 10, the defaults of ``casadock retract --strategy constant``)
of the uniform probe, of the same probe given as a profile, and of the two example profiles.

    python docs/retraction_profiled.py

Prints per probe: its model (the uniform chain or the profiled one), E_vib at the latch and at
the end, the energy the structural damping took out, and the energy balance's error. Then a
step's crossing with and without the table's ramp (casadock.model.profile_links.STEP_RAMP), of
two steps: undamped, n = 2 and 3, a first mode at 9 m reeled in to 5 m in 30 s, tolerance 1e-10, the energy
balance's error over the actuator's work and the largest drift of the linear momentum. Last,
the uniform chain against the uniform probe given as a profile from the same first mode (n = 3,
9 -> 5 m in 30 s, 1 % damping) at the tolerances 1e-8 and 1e-11. ``--quick`` prints these two
parts alone.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

from casadock import presets
from casadock.drive import Manoeuvre, constant_rate_profile
from casadock.model import mode_state, retraction_parameters, scenario_retraction_model
from casadock.model.profile_links import STEP_RAMP, PIECE, profile_table
from casadock.params import load_scenario
from casadock.simulate import simulate_retraction
from casadock.studies import retract

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"
#: a step at 6.3 m from the tip between two uniform sections (the probe's mass, three times
#: stiffer at the root), and one between sloped sections (tests/test_profiled_retraction.py's)
STEPS = {"uniform sections": {"distance_from_tip": [0.0, 6.3, 6.3, 10.0], "bending_stiffness": [950.0, 950.0, 2850.0, 2850.0],
                              "mass_per_length": [0.8, 0.8, 1.33, 1.33]},
         "sloped sections": {"distance_from_tip": [0.0, 3.0, 6.3, 6.3, 10.0],
                             "bending_stiffness": [950.0, 1100.0, 1300.0, 2850.0, 2500.0],
                             "mass_per_length": [0.8, 0.85, 0.9, 1.33, 1.2]}}
#: the paper's long probe (EJ = 1900 N m^2, mu = 1 kg/m over 10 m) as a profile
UNIFORM = {"distance_from_tip": [0.0, 10.0], "bending_stiffness": [1900.0, 1900.0], "mass_per_length": [1.0, 1.0]}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="only the step's crossing and the uniform reproduction")
    args = ap.parse_args()
    base = presets.paper_long()
    if not args.quick:
        retractions(base)
    crossing(base)
    reproduction(base)


def retractions(base) -> None:
    probes = [("uniform", base), ("uniform, as a profile", base.with_values({"probe.profile": UNIFORM})),
              ("examples/tapered.toml", load_scenario(EXAMPLES / "tapered.toml")),
              ("examples/stepped.toml", load_scenario(EXAMPLES / "stepped.toml"))]
    print(f"{'probe':<24} {'chain':<9} {'E_vib(0) [J]':>14} {'E_vib(T) [J]':>20} {'dissipated [J]':>15} "
          f"{'balance error [J]':>18} {'wall [s]':>9}")
    for name, sc in probes:
        t0 = time.perf_counter()
        s = retract(sc, strategy="constant").summary()
        chain = "uniform" if sc.probe.profile is None else "profiled"
        print(f"{name:<24} {chain:<9} {s.initial_vibration_energy_J:>14.10g} "
              f"{s.constant_rate_final_vibration_energy_J:>20.17g} {s.constant_rate_dissipated_energy_J:>15.6g} "
              f"{s.constant_rate_energy_balance_error_J:>18.3g} {time.perf_counter() - t0:>9.1f}")


def crossing(base) -> None:
    drive = constant_rate_profile(Manoeuvre(9.0, 5.0, 30.0, 100))
    print("a step at 6.3 m, undamped, 9 -> 5 m in 30 s, tolerance 1e-10:")
    for (kind, step), links in ((k, n) for k in STEPS.items() for n in (2, 3)):
        sc = base.with_values({"probe.links": links, "probe.profile": step, "probe.damping_ratio": 0.0})
        model = scenario_retraction_model(sc)
        p = retraction_parameters(model, sc)
        x0 = mode_state(model, p, 9.0, 1.0)
        n_table = model.chain.pieces * len(PIECE)
        end = len(model.chain.parameter_names)
        for ramp in (STEP_RAMP, 0.01, 0.0):
            q = np.array(p)
            q[end - n_table:end] = profile_table(sc, model.chain.pieces, ramp)
            r = simulate_retraction(model, q, x0, drive, reltol=1e-10, abstol=1e-10)
            drift = np.abs(r.momentum[:, :2] - r.momentum[0, :2]).max()
            print(f"  {kind}, n = {links}, ramp {ramp:g} m: energy balance error / work "
                  f"{r.summary.energy_balance_error_J / r.summary.actuator_work_J:.2g}, linear momentum drift "
                  f"{drift:.2g} kg m/s")



def reproduction(base) -> None:
    man = Manoeuvre(9.0, 5.0, 30.0, 60)
    print("the uniform probe and the same as a profile, n = 3, a first mode at 9 m -> 5 m in 30 s:")
    final = {}
    for tol in (1e-8, 1e-11):
        for name, profile in (("uniform", None), ("as a profile", UNIFORM)):
            sc = base.with_values({"probe.links": 3, "probe.profile": profile})
            final[tol, name] = retract(sc, man, "constant", "mode", tolerance=tol).summary(
            ).constant_rate_final_vibration_energy_J
        a, b = final[tol, "uniform"], final[tol, "as a profile"]
        print(f"  tolerance {tol:g}: E_vib(T) {a:.17g} J and {b:.17g} J, relative difference {abs(b - a) / a:.2g}")
    a, b = final[1e-8, "uniform"], final[1e-11, "uniform"]
    print(f"  the uniform chain between the two tolerances: relative difference {abs(b - a) / b:.2g}")


if __name__ == "__main__":
    main()
