"""One docking simulation: the outcome and the peak angular acceleration of the tug.

    python examples/dock.py                                  # the paper's long probe, n = 10
    python examples/dock.py --scenario examples/paper_short.toml
    python examples/dock.py --scenario examples/zenit2_stage2.toml
    python examples/dock.py --quick                          # a few seconds: n = 3, coarse output

``--quick`` (or the environment variable CASADOCK_EXAMPLES_QUICK=1) runs a 3-link probe on a
coarse output grid: the same code path, for tests, not the paper's numbers.
"""

from __future__ import annotations

import argparse
import os

# The public API used here (one place, so that a renamed module means one edit).
from casadock import SimulationOptions, presets, simulate_docking
from casadock.params import load_scenario


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenario", metavar="FILE.toml", help="scenario file over the long-probe preset")
    ap.add_argument("--quick", action="store_true", default=bool(os.environ.get("CASADOCK_EXAMPLES_QUICK")),
                    help="run in a few seconds (3 links, coarse output grid)")
    args = ap.parse_args(argv)

    scenario = presets.paper_long()
    if args.scenario:
        scenario = load_scenario(args.scenario, scenario)
    options = SimulationOptions()
    if args.quick:
        scenario = scenario.with_values({"probe.links": 3})
        options = SimulationOptions(output_step=1e-4, reltol=1e-8, abstol=1e-8, compiled=False)

    result = simulate_docking(scenario, options)
    s = result.summary
    print(f"probe: l = {scenario.probe.length:g} m, EJ = {scenario.probe.bending_stiffness:g} N m^2, "
          f"n = {scenario.probe.links} links")
    print(f"outcome: {result.outcome} at t = {result.t_event:.3f} s")
    print(f"peak tug angular acceleration: {s.peak_tug_angular_acceleration_deg_s2:.1f} deg/s^2 "
          f"(20 Hz low-pass: {s.peak_tug_angular_acceleration_filtered_deg_s2:.1f} deg/s^2)")
    print(f"peak contact force: {s.peak_contact_force_N:.0f} N")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
