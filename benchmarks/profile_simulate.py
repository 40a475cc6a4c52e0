"""Where simulate_docking spends its time, part by part: one paper_long() run at the defaults,
or a batch of Monte Carlo samples at MC_OPTIONS.

    python benchmarks/profile_simulate.py [TIME_LIMIT_S]        # one run, default 0.5 s simulated
    python benchmarks/profile_simulate.py --montecarlo 40       # the first 40 samples of seed 1

The CasADi calls are timed as they happen (one per chunk: the integrator and the outputs on its
points; one per contact re-integration or Hermite sampling), and the chunks' integrator alone is
re-timed on the same initial states to split a chunk call. Shares are of the whole
simulate_docking calls (per run for the batch); the functions are built (and compiled) before
the timing; the load is printed.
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
from casadock.studies.montecarlo import MC_OPTIONS, Uncertainty, draw_samples, sample_scenario


def profile(scenarios, opts) -> None:
    for sc in scenarios[:1]:
        docking.simulate_docking(sc, opts)  # builds (and compiles) the functions
    spent, calls, starts, inside = defaultdict(float), defaultdict(int), [], []
    call, result = docking._Evaluation.__call__, docking._result

    def timed(self, *args):
        t = time.perf_counter()
        try:
            return call(self, *args)
        finally:
            spent[self.f.name()] += time.perf_counter() - t
            calls[self.f.name()] += 1
            if inside:
                spent["in _result"] += time.perf_counter() - t
            if self.f.name() == "docking_chunk":
                starts.append((np.array(args[0]), np.array(args[1])))

    def timed_result(*args):
        t = time.perf_counter()
        inside.append(True)
        try:
            return result(*args)
        finally:
            inside.clear()
            spent["_result"] += time.perf_counter() - t

    episodes = docking._ContactLog.episodes

    def timed_episodes(*args):
        t = time.perf_counter()
        try:
            return episodes(*args)
        finally:
            spent["episodes"] += time.perf_counter() - t

    docking._Evaluation.__call__, docking._result, docking._ContactLog.episodes = timed, timed_result, timed_episodes
    try:
        t = time.perf_counter()
        runs = [docking.simulate_docking(sc, opts) for sc in scenarios]
        total = time.perf_counter() - t
    finally:
        docking._Evaluation.__call__, docking._result, docking._ContactLog.episodes = call, result, episodes

    # the chunk's integrator alone, called as the chunk is (compiled alike, through a buffer)
    links = scenarios[0].probe.links
    model = chain_model("docking", links)
    x0, pc = ca.MX.sym("x0", 2 * model.nq), ca.MX.sym("pc", starts[0][1].size)
    F = docking._integrator(model, opts, docking._grid(opts))
    F = ca.Function("integrator_only", [x0, pc], [F(x0=x0, p=pc)["xf"]])
    if docking.docking_functions(links, opts).compiled:
        [F] = compile_functions([F], "-O1")
    F = docking._Evaluation(F)
    t = time.perf_counter()
    for x, pc in starts:
        F(x, pc)
    integrator_only = time.perf_counter() - t

    n = len(runs)
    print(f"load {os.getloadavg()[0]:.2f}; {n} run(s): {total / n:.4f} s a run, "
          f"{sum(r.t[-1] for r in runs) / n:.3f} s simulated a run, {sum(r.summary.contacts for r in runs) / n:.1f} "
          f"contacts a run; outcomes {sorted({r.outcome for r in runs})}")
    chunk = spent["docking_chunk"]
    parts = [(f"chunk calls ({calls['docking_chunk'] / n:.1f}): integrator + outputs on its points", chunk),
             ("  of which the integrator alone (re-timed)", integrator_only),
             ("  of which the outputs on every output point", chunk - integrator_only),
             (f"contact re-integrations ({calls['docking_refine_contact'] / n:.1f})", spent["docking_refine_contact"]),
             (f"contact Hermite samples ({calls['docking_interpolate_contact'] / n:.1f})",
              spent["docking_interpolate_contact"]),
             ("  (of these two, in _result: the peaks' sampling and zooms)", spent["in _result"]),
             ("_result's contact episodes (search, merge, zooms) without those calls",
              spent["episodes"] - spent["in _result"]),
             ("_result's rest: energy, momenta, filter, summary", spent["_result"] - spent["episodes"]),
             ("rest: Python loop, suspects, start-up", total - chunk - spent["docking_refine_contact"]
              - spent["docking_interpolate_contact"] - (spent["_result"] - spent["in _result"]))]
    print(f"  {'part (calls a run)':<66} {'a run':>8}  share")
    for name, v in parts:
        print(f"  {name:<66} {v / n:8.4f} s  {100 * v / total:5.1f} %")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("time_limit", nargs="?", type=float, default=0.5, help="s, the single run's [%(default)s]")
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
