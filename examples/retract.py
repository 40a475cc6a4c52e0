"""Retraction with the tip latched, constant rate against the IPOPT-optimal rate profile,
from a pure first elastic mode (1 J): the final vibration energy of each.

    python examples/retract.py               # n = 10, 10 -> 5 m in 60 s, 200 intervals (minutes)
    python examples/retract.py --quick       # n = 3, 100 intervals, loose tolerance, interpreted

``--quick`` (or CASADOCK_EXAMPLES_QUICK=1) solves a coarse problem on a 3-link probe without
compiling the OCP's functions to C: the same code path, not docs/retraction.md's numbers.
``casadock retract --start mode`` is the full tool.
"""

from __future__ import annotations

import argparse
import os

# The public API used here (one place, so that a renamed module means one edit).
from casadock import Manoeuvre, SolverOptions, presets, retract
from casadock.params import load_scenario


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenario", metavar="FILE.toml", help="scenario file over the long-probe preset")
    ap.add_argument("--duration", type=float, default=60.0, help="retraction time [s] [%(default)s]")
    ap.add_argument("--quick", action="store_true", default=bool(os.environ.get("CASADOCK_EXAMPLES_QUICK")),
                    help="run in a few seconds (3 links, 100 intervals, tolerance 1e-8, interpreted)")
    args = ap.parse_args(argv)

    scenario = presets.paper_long()
    if args.scenario:
        scenario = load_scenario(args.scenario, scenario)
    manoeuvre = Manoeuvre(initial_length=10.0, final_length=5.0, duration=args.duration)
    solver, extra = SolverOptions(), {}
    if args.quick:
        scenario = scenario.with_values({"probe.links": 3})
        manoeuvre = Manoeuvre(initial_length=10.0, final_length=5.0, duration=args.duration, intervals=100)
        solver = SolverOptions(compiled=False)
        extra = dict(tolerance=1e-8, samples=2)

    study = retract(scenario, manoeuvre, strategy="optimal", start="mode", solver=solver, **extra)
    s = study.summary()
    print(f"n = {scenario.probe.links} links, {manoeuvre.initial_length:g} -> {manoeuvre.final_length:g} m "
          f"in {manoeuvre.duration:g} s, {manoeuvre.intervals} intervals; IPOPT: {s.status}, "
          f"{s.ipopt_iterations} iterations")
    print(f"vibration energy at the start: {s.initial_vibration_energy_J:.4f} J")
    print(f"at the end, constant rate:     {s.constant_rate_final_vibration_energy_J:.4f} J")
    if s.final_vibration_energy_J is None:
        print("no optimal profile (IPOPT did not succeed)")
        return 1
    print(f"at the end, optimal profile:   {s.final_vibration_energy_J:.4f} J "
          f"(ratio {s.optimisation.ratio_to_constant_rate:.3f})")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
