"""Benchmark: ``casadock dock --case long --json`` as the user runs it, a whole process, against a
plain numpy + SciPy model of the same scenario, also a whole process, in the same run.

    python benchmarks/bench_process.py                  # best of 3 each (a few minutes: the baseline's are ~30 s)
    python benchmarks/bench_process.py --max-step 1e-3  # the baseline's steps bounded 10x looser
    python benchmarks/bench_process.py --breakdown      # where casadock's process spends its time

The baseline process imports casadock's model floor for the generated ``mass_matrix`` and
``forces`` (the numpy right-hand side of bench_simulate.py, M q'' = F solved by
``numpy.linalg.solve``) and integrates the paper's long probe, n = 10, from the same initial
state with ``scipy.integrate.solve_ivp`` DOP853 at rtol = 1e-8, atol = 1e-10 and casadock's
step bound (``SimulationOptions.max_step``, 0.1 ms: without it DOP853's steps grow in the free
flight and a trial step lands deep in the nozzle's wall, where M(q) is singular), to the
throat or exit plane (terminal events on the tip's axial coordinate) or the time limit:
start-up, model construction and integration, as casadock's process does them (the docking
stage is undamped, as the right-hand side). Both are timed from outside (wall time of the
process), alternating, the best of ``--repeat`` each, after one untimed ``casadock`` run (its
compiled code is built once per machine); the ratio is baseline / casadock, the load
(``uptime``) printed before and after.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

RTOL, ATOL = 1e-8, 1e-10
HERE = Path(__file__).resolve().parent


def load() -> str:
    return f"load {os.getloadavg()[0]:.2f}"


def baseline(max_step: float | None) -> dict:
    """The numpy + DOP853 docking of the long probe to its outcome, in this process, its steps
    bounded by ``max_step`` [s] (None: casadock's)."""
    import numpy as np
    from scipy.integrate import solve_ivp

    from casadock import SimulationOptions, presets
    from casadock.model import chain_model
    from casadock.simulate.docking import initial_state

    sys.path.insert(0, str(HERE))
    from bench_simulate import LINKS, numpy_rhs

    scenario = presets.paper_long()
    assert scenario.probe.links == LINKS
    model = chain_model("docking", LINKS)
    p, x0 = model.parameter_vector(scenario), initial_state(model, scenario)
    tip, nq = model["tip"], model.nq

    def plane(distance, direction):
        def event(t, x):
            return float(tip(x[:nq], x[nq:], p)[0][0]) - distance
        event.terminal, event.direction = True, direction
        return event

    events = [plane(scenario.nozzle.throat_distance, -1), plane(scenario.nozzle.exit_distance, 1)]
    options = SimulationOptions()
    sol = solve_ivp(numpy_rhs(model, p), (0.0, options.time_limit), np.asarray(x0, float), method="DOP853",
                    rtol=RTOL, atol=ATOL, max_step=max_step or options.max_step, events=events)
    outcome = "docked" if sol.t_events[0].size else "exited" if sol.t_events[1].size else "timeout"
    return {"outcome": outcome, "t_event_s": float(sol.t[-1]), "status": int(sol.status)}


def breakdown() -> dict:
    """The stages of ``casadock dock --case long --json`` in this (fresh) process, each its wall
    time [s] after the previous: what the command's process does before, in and after the
    simulation proper."""
    marks = [("", time.perf_counter())]

    def mark(label):
        marks.append((label, time.perf_counter()))

    from casadock import cli  # noqa: F401
    mark("import casadock.cli (argparse, the vocabulary)")
    from casadock.cli import dock  # noqa: F401
    mark("import the dock subcommand (numpy, CasADi, the simulation floors)")
    from casadock import SimulationOptions, presets, simulate_docking
    from casadock.model import chain_model
    from casadock.simulate.docking import docking_functions
    chain_model("docking", 10)
    mark("chain_model: the generated module's SX functions and the ODE")
    docking_functions(10, SimulationOptions())
    mark("docking_functions: the integrator built, its C generated, the library loaded from the cache")
    result = simulate_docking(presets.paper_long())
    mark("simulate_docking (the model and functions cached above)")
    json.dumps(result.summary.to_json())
    mark("the summary as JSON")
    return {label: t - marks[i][1] for i, (label, t) in enumerate(marks[1:])}


def timed(cmd: list[str]) -> tuple[float, dict]:
    """The wall time [s] of the process ``cmd`` and the JSON object it prints."""
    t = time.perf_counter()
    out = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
    return time.perf_counter() - t, json.loads(out)


def _breakdown(repeat: int) -> int:
    """The stages of the fastest of ``repeat`` fresh processes; the process's wall time less
    its stages is the interpreter's start-up and exit."""
    print(f"bench_process --breakdown: {load()} at start")
    total, stages = min((timed([sys.executable, __file__, "--stages"]) for _ in range(repeat)), key=lambda r: r[0])
    rows = {"interpreter start-up and exit": total - sum(stages.values()), **stages}
    for label, t in rows.items():
        print(f"  {label:<92} {t:6.3f} s  {100 * t / total:3.0f} %")
    print(f"  {'the process':<92} {total:6.3f} s\n{load()} at the end")
    return 0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3, help="runs of each process; the best is kept [%(default)s]")
    ap.add_argument("--baseline", action="store_true", help="run the baseline model here (the timed process)")
    ap.add_argument("--max-step", type=float, metavar="S",
                    help="the baseline's step bound [s] (default: casadock's, SimulationOptions.max_step)")
    ap.add_argument("--stages", action="store_true", help="run the breakdown's stages here (the timed process)")
    ap.add_argument("--breakdown", action="store_true",
                    help="print where casadock's process spends its time instead (best of --repeat fresh processes)")
    args = ap.parse_args(argv)
    if args.baseline or args.stages:
        print(json.dumps(baseline(args.max_step) if args.baseline else breakdown()))
        return 0
    if args.breakdown:
        return _breakdown(args.repeat)
    casadock = shutil.which("casadock", path=os.path.dirname(sys.executable)) or shutil.which("casadock")
    commands = {"casadock dock --case long --json": [casadock, "dock", "--case", "long", "--json"],
                f"numpy + DOP853 (rtol {RTOL:g}, atol {ATOL:g})":
                    [sys.executable, __file__, "--baseline", *(["--max-step", str(args.max_step)] if args.max_step else [])]}
    print(f"bench_process: {os.cpu_count()} CPUs, {load()} at start")
    timed(commands["casadock dock --case long --json"])
    walls: dict[str, list[float]] = {label: [] for label in commands}
    results: dict[str, dict] = {}
    for _ in range(args.repeat):
        for label, cmd in commands.items():
            t, results[label] = timed(cmd)
            walls[label].append(t)
    for label, ts in walls.items():
        r = results[label]
        print(f"  {label:<42} best {min(ts):6.3f} s  (all {' '.join(f'{t:.2f}' for t in ts)}); {r['outcome']} at "
              f"t = {r.get('t_dock_s', r.get('t_event_s')):.4f} s")
    ours, base = (min(ts) for ts in walls.values())
    print(f"  ratio baseline / casadock: x{base / ours:.1f}")
    print(f"{load()} at the end")
    return 0


if __name__ == "__main__":
    sys.exit(main())
