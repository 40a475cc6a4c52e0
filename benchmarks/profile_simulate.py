"""Where simulate_docking spends its time, part by part: one paper_long() run at the defaults,
or a batch of Monte Carlo samples at MC_OPTIONS.

    python benchmarks/profile_simulate.py [TIME_LIMIT_S]        # one run, default 0.8 s: the whole docking
    python benchmarks/profile_simulate.py --montecarlo 40       # the first 40 samples of seed 1

The CasADi calls are timed as they happen (one per chunk: the integrator and the outputs on its
points; one per contact re-integration or Hermite sampling), and the chunks' integrator alone is
re-timed on the same initial states to split a chunk call. Shares are of the whole
simulate_docking calls (per run for the batch); the model and its functions are built (and
compiled) before the timing, and their time printed apart (the process's first run pays it);
the load is printed.
"""
import argparse
import os
import time
from collections import defaultdict

import casadi as ca
import numpy as np

import casadock
from casadock.model import chain_model, max_offset
from casadock.model.compiled import compile_functions
from casadock.simulate import docking
from casadock.simulate.contact_log import ContactLog
from casadock.simulate.evaluation import Evaluation
from casadock.simulate.functions import chunk_integrator, docking_functions
from casadock.simulate.options import chunk_grid
from casadock.params.uncertainty import Uncertainty, draw_samples, sample_scenario
from casadock.studies.montecarlo import MC_OPTIONS


def profile(scenarios, opts) -> None:
    links = scenarios[0].probe.links
    t = time.perf_counter()
    model = chain_model("docking", links)
    t_model = time.perf_counter() - t
    t = time.perf_counter()
    compiled = docking_functions(links, opts).compiled
    t_functions = time.perf_counter() - t
    for sc in scenarios[:1]:
        docking.simulate_docking(sc, opts)  # warms every other lookup
    spent, calls, starts, inside = defaultdict(float), defaultdict(int), [], []
    call, result, episodes, check = Evaluation.__call__, docking._result, ContactLog.episodes, docking.conservation

    def timed(self, *args):
        t = time.perf_counter()
        try:
            return call(self, *args)
        finally:
            spent[self.f.name()] += time.perf_counter() - t
            calls[self.f.name()] += 1
            if inside:
                spent["in episodes"] += time.perf_counter() - t
            if self.f.name() == "docking_chunk":
                starts.append((np.array(args[0]), np.array(args[1])))

    def timed_as(name, f, flag=False):
        def timed_f(*args):
            t = time.perf_counter()
            if flag:
                inside.append(True)
            try:
                return f(*args)
            finally:
                inside.clear()
                spent[name] += time.perf_counter() - t
        return timed_f

    Evaluation.__call__, docking._result = timed, timed_as("_result", result)
    ContactLog.episodes, docking.conservation = timed_as("episodes", episodes, True), timed_as("conservation", check)
    try:
        t = time.perf_counter()
        runs = [docking.simulate_docking(sc, opts) for sc in scenarios]
        total = time.perf_counter() - t
    finally:
        Evaluation.__call__, docking._result, ContactLog.episodes, docking.conservation = call, result, episodes, check

    # the chunk's integrator alone, called as the chunk is (compiled alike, through a buffer)
    x0, pc = ca.MX.sym("x0", 2 * model.nq), ca.MX.sym("pc", starts[0][1].size)
    F = chunk_integrator(model, opts, chunk_grid(opts))
    F = ca.Function("integrator_only", [x0, pc], [F(x0=x0, p=pc)["xf"]])
    if compiled:
        [F] = compile_functions([F], "-O1")
    F = Evaluation(F)
    t = time.perf_counter()
    for x, pc in starts:
        F(x, pc)
    integrator_only = time.perf_counter() - t

    n = len(runs)
    print(f"load {os.getloadavg()[0]:.2f}; the process's first run also built the model ({t_model:.3f} s) and "
          f"its run functions ({t_functions:.3f} s, {'compiled: loaded from the cache' if compiled else 'interpreted'})")
    print(f"{n} run(s): {total / n:.4f} s a run, {sum(r.t[-1] for r in runs) / n:.3f} s simulated a run, "
          f"{sum(r.t.size for r in runs) / n:.0f} output points, {sum(r.summary.contacts for r in runs) / n:.1f} "
          f"contacts a run; outcomes {sorted({r.outcome for r in runs})}")
    chunk, refine, hermite = (spent[k] for k in ("docking_chunk", "docking_refine_contact",
                                                  "docking_interpolate_contact"))
    parts = [(f"chunk calls ({calls['docking_chunk'] / n:.1f}): integrator + outputs on its points", chunk),
             ("  of which the integrator alone (re-timed)", integrator_only),
             ("  of which the outputs on every output point", chunk - integrator_only),
             (f"contact re-integrations ({calls['docking_refine_contact'] / n:.1f})", refine),
             (f"contact Hermite samples ({calls['docking_interpolate_contact'] / n:.1f})", hermite),
             ("  (of these two, in the episodes: the peaks' sampling and zooms)", spent["in episodes"]),
             ("contact episodes (search, merge, zooms) without those calls", spent["episodes"] - spent["in episodes"]),
             (f"energy and momenta ({calls['docking_conservation'] / n:.1f} blocks)", spent["conservation"]),
             ("_result's rest: filter, root moment, summary", spent["_result"] - spent["episodes"]
              - spent["conservation"]),
             ("rest: Python loop, suspects, start-up", total - chunk - refine - hermite
              - (spent["_result"] - spent["in episodes"]))]
    print(f"  {'part (calls a run)':<68} {'a run':>8}  share")
    for name, v in parts:
        print(f"  {name:<68} {v / n:8.4f} s  {100 * v / total:5.1f} %")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("time_limit", nargs="?", type=float, default=0.8, help="s, the single run's [%(default)s]: the default docking's whole 0.79 s")
    ap.add_argument("--montecarlo", type=int, metavar="N", help="profile N Monte Carlo samples (seed 1) instead")
    args = ap.parse_args()
    if args.montecarlo:
        sc = casadock.presets.case("long")
        rows = [r for r in draw_samples(Uncertainty(), 3 * args.montecarlo, 1) if abs(r[0]) < max_offset(sc)]
        print(f"Monte Carlo: {args.montecarlo} samples of seed 1 (long probe, n = {sc.probe.links}, MC_OPTIONS)")
        profile([sample_scenario(sc, r) for r in rows[:args.montecarlo]], MC_OPTIONS)
    else:
        print(f"simulate_docking(paper_long(), time_limit={args.time_limit})")
        profile([casadock.presets.paper_long()], casadock.SimulationOptions(time_limit=args.time_limit))


if __name__ == "__main__":
    main()
