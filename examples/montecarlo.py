"""A small Monte Carlo of docking success over uncertain initial conditions (offset, speeds,
attitudes, tumbling rate: the distributions of casadock.params.uncertainty.Uncertainty).

    python examples/montecarlo.py --samples 20 --workers 2
    python examples/montecarlo.py --quick        # 3 samples of a 3-link probe, interpreted

``--quick`` (or CASADOCK_EXAMPLES_QUICK=1) runs a handful of samples without compiling the
model to C. A success probability from a few samples is only an illustration: the Wilson
interval printed with it says how little it knows. ``casadock montecarlo`` is the full tool.
"""

from __future__ import annotations

import argparse
import dataclasses
import os

# The public API used here (one place, so that a renamed module means one edit).
from casadock import presets
from casadock.studies.montecarlo import MC_OPTIONS, run_montecarlo
from casadock.params import load_scenario


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenario", metavar="FILE.toml", help="scenario file over the long-probe preset")
    ap.add_argument("--samples", type=int, default=20, help="number of sampled initial conditions [%(default)s]")
    ap.add_argument("--seed", type=int, default=1, help="random seed: sample i depends only on (seed, i) [%(default)s]")
    ap.add_argument("--workers", type=int, default=1, help="processes [%(default)s]")
    ap.add_argument("--quick", action="store_true", default=bool(os.environ.get("CASADOCK_EXAMPLES_QUICK")),
                    help="run in a few seconds (3 samples, 3 links, no C compilation)")
    args = ap.parse_args(argv)

    scenario = presets.paper_long()
    if args.scenario:
        scenario = load_scenario(args.scenario, scenario)
    options, samples = MC_OPTIONS, args.samples
    if args.quick:
        scenario = scenario.with_values({"probe.links": 3})
        options, samples = dataclasses.replace(MC_OPTIONS, compiled=False), 3

    result = run_montecarlo(scenario, samples, args.seed, options=options, workers=args.workers)
    s = result.summary()
    lo, hi = s.ci95
    print(f"{s.samples} samples, seed {s.seed}, n = {s.links} links: "
          f"success {s.success_probability:.0%} (95 % interval {lo:.0%} to {hi:.0%})")
    print("outcomes: " + ", ".join(f"{k} {v}" for k, v in s.outcomes.items()))
    for run in result.runs:
        print(f"  sample {run.index}: {run.outcome}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
