"""Monte Carlo throughput: runs per second, long probe, n = 10 links, default uncertainty.

    python benchmarks/bench_montecarlo.py              # 40 samples, workers 1 and 2
    python benchmarks/bench_montecarlo.py --samples 400   # the pool's start-up amortised
    python benchmarks/bench_montecarlo.py --samples 20 --workers 2
    python benchmarks/bench_montecarlo.py --samples 400 --repeat 5   # median and range of 5 batches each
    python benchmarks/bench_montecarlo.py --model spatial --samples 40   # the spatial batch

Prints runs/s for each worker count (the pool's start-up included), where one run's time
goes (integration vs post-processing inside simulate_docking, measured serially on a few
samples), and checks that every worker count gave identical results; the load beside each figure.
"""

from __future__ import annotations

import argparse
import math
import os
from dataclasses import replace
import time

import numpy as np

from casadock import presets
from casadock.simulate import docking, spatial_docking
from casadock.params.uncertainty import QUANTITIES, Uncertainty, draw_samples, sample_scenario
from casadock.studies.montecarlo import MC_OPTIONS, run_montecarlo
from casadock.model import max_offset

#: each model's simulation and the module whose _result post-processes a run
MODELS = {"planar": (docking, docking.simulate_docking),
          "spatial": (spatial_docking, spatial_docking.simulate_spatial_docking)}


def load() -> str:
    return f"load {os.getloadavg()[0]:.2f}"


def where_time_goes(scenario, samples: int, seed: int, options=MC_OPTIONS, model: str = "planar") -> dict:
    """Serial: total per run, and the part spent in the model's _result (energy/momentum
    diagnostics, the filter, the peak zooms; the accelerations, contact forces and tip at every
    output point come with the integration, one call per chunk)."""
    module, simulate = MODELS[model]
    spatial = model == "spatial"
    rows = [r for r in draw_samples(Uncertainty(), samples * 3, seed, spatial=spatial)
            if (math.hypot(r[0], r[len(QUANTITIES)]) if spatial else abs(r[0])) < max_offset(scenario)][:samples]
    simulate(sample_scenario(scenario, rows[0]), options)  # warm the model cache
    post, total = [], []
    original = module._result

    def timed(*args):
        t0 = time.perf_counter()
        out = original(*args)
        post.append(time.perf_counter() - t0)
        return out

    module._result = timed
    try:
        for row in rows:
            t0 = time.perf_counter()
            simulate(sample_scenario(scenario, row), options)
            total.append(time.perf_counter() - t0)
    finally:
        module._result = original
    return {"per_run_s": float(np.mean(total)), "post_processing_s": float(np.mean(post)),
            "integration_s": float(np.mean(total) - np.mean(post))}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--samples", type=int, default=40)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--workers", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--repeat", type=int, default=1,
                    help="batches per worker count (the median and range are printed: a shared machine's "
                         "second core comes and goes) [%(default)s]")
    ap.add_argument("--model", choices=tuple(MODELS), default="planar")
    args = ap.parse_args()
    scenario = presets.case("long")
    print(f"long probe, {args.model} model, n = {scenario.probe.links} links, {args.samples} samples, seed "
          f"{args.seed}, options: output_step {MC_OPTIONS.output_step:g} s, tol {MC_OPTIONS.reltol:g}, "
          f"{MC_OPTIONS.integrator}")
    base = where_time_goes(scenario, 5, args.seed, replace(MC_OPTIONS, compiled=False), args.model)
    split = where_time_goes(scenario, 5, args.seed, model=args.model)
    for name, sp in (("interpreted (baseline)", base), ("compiled (MC_OPTIONS)", split)):
        print(f"one run, {name}, serial mean of 5: {sp['per_run_s']:.3f} s = integration "
              f"{sp['integration_s']:.3f} s + post-processing {sp['post_processing_s']:.3f} s  ({load()})")
    print(f"compiled / interpreted speed-up: x{base['per_run_s'] / split['per_run_s']:.2f}")
    reference = None
    for k in args.workers:
        rates = []
        for _ in range(args.repeat):
            r = run_montecarlo(scenario, args.samples, args.seed, workers=k, model=args.model)
            s = r.summary()
            rates.append(s.runs_per_second)
            print(f"workers {k}: {s.runs_per_second:.2f} runs/s ({s.simulated_runs_per_second:.2f} simulated/s; "
                  f"{s.simulated_runs} of {s.samples} simulated, {r.wall_s:.1f} s wall); outcomes {s.outcomes}  "
                  f"({load()})", flush=True)
            if reference is None:
                reference = r.runs
            elif r.runs != reference:
                raise SystemExit(f"workers {k} gave different results from workers {args.workers[0]}")
        if args.repeat > 1:
            print(f"workers {k}: median {np.median(rates):.2f} runs/s over {args.repeat} batches "
                  f"(range {min(rates):.2f} to {max(rates):.2f})")
    print("identical results for every worker count")


if __name__ == "__main__":
    main()
