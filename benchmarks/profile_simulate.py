"""Where one simulate_docking(paper_long()) spends its time, part by part.

    python benchmarks/profile_simulate.py [TIME_LIMIT_S]   # default 0.5 s of simulated time

The CasADi calls of one run are timed as they happen (one per chunk: the integrator and the
outputs on its points; one per contact re-integration or Hermite sampling), and the chunks'
integrator alone is re-timed on the same initial states to split a chunk call. Shares are of the
whole simulate_docking call; the load is printed.
"""
import os
import sys
import time
from collections import defaultdict

import numpy as np

import casadock
from casadock.model import chain_model
from casadock.model.compiled import compile_functions
from casadock.simulate import docking

T = float(sys.argv[1]) if len(sys.argv) > 1 else 0.5
sc = casadock.presets.paper_long()
opts = casadock.SimulationOptions(time_limit=T)
docking.simulate_docking(sc, opts)  # builds (and compiles) the model

spent, calls, starts, inside = defaultdict(float), defaultdict(int), [], []
call = docking._Evaluation.__call__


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
            starts.append(np.array(args[0]))


result = docking._result


def timed_result(*args):
    t = time.perf_counter()
    inside.append(True)
    try:
        return result(*args)
    finally:
        inside.clear()
        spent["_result"] += time.perf_counter() - t


docking._Evaluation.__call__, docking._result = timed, timed_result
t = time.perf_counter()
r = docking.simulate_docking(sc, opts)
total = time.perf_counter() - t
docking._Evaluation.__call__, docking._result = call, result

model = chain_model("docking", sc.probe.links)
p = model.parameter_vector(sc)
pc = np.r_[p, np.zeros(model.damping.size1_in(1))]
F = docking._integrator(model, opts, docking._grid(opts))
if docking.docking_functions(sc.probe.links, opts).compiled:  # as the run's chunk function is
    [F] = compile_functions([F], "-O2")
t = time.perf_counter()
for x in starts:
    F(x0=x, p=pc)
integrator_only = time.perf_counter() - t

print(f"load {os.getloadavg()[0]:.2f}; simulate_docking(paper_long(), time_limit={T}): {total:.3f} s, "
      f"{r.t.size} points, {r.summary.contacts} contacts, outcome {r.outcome}")
chunk = spent["docking_chunk"]
parts = [(f"chunk calls ({calls['docking_chunk']}): integrator + outputs on its points", chunk),
         ("  of which the integrator alone (re-timed)", integrator_only),
         ("  of which the outputs on every output point", chunk - integrator_only),
         (f"contact re-integrations ({calls['docking_refine_contact']})", spent["docking_refine_contact"]),
         (f"contact Hermite samples ({calls['docking_interpolate_contact']})", spent["docking_interpolate_contact"]),
         ("  (of these two, in the peak zooms of _result)", spent["in _result"]),
         ("_result without its zooms: energy, momenta, filter", spent["_result"] - spent["in _result"]),
         ("rest: Python loop, suspects, start-up", total - chunk - spent["docking_refine_contact"]
          - spent["docking_interpolate_contact"] - (spent["_result"] - spent["in _result"]))]
for name, v in parts:
    print(f"  {name:<66} {v:6.3f} s  {100 * v / total:5.1f} %")
