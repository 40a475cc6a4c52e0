"""Benchmark: docking with a probe profile against the uniform probe, in the same process.

    python benchmarks/bench_profiled_docking.py             # planar, n = 10, 5 repeats (about a minute)
    python benchmarks/bench_profiled_docking.py --spatial   # the spatial model too (a few minutes)
    python benchmarks/bench_profiled_docking.py --quick     # n = 3, 2 repeats (seconds)

Three planar dockings of the long case, to their outcome, with the docking's default settings
(compiled erk), each timed as the median of ``--repeats`` calls after one untimed call (the
compilation and the cache's load excluded), the runs in turn within each round so that a change
of the machine's load falls on all of them alike:

* ``uniform``: today's chain (the scenario without a profile);
* ``profiled, uniform links``: the profiled chain (derivation/profiled.py) fed the uniform
  probe's links. Its trajectory is the uniform one (to the integration's tolerance), so the
  ratio of the two is the profiled model's own cost per step;
* ``3-station profile``: :data:`THREE_STATIONS` (EJ and mu linear between three stations, the
  uniform probe's length and mass, four times stiffer at the root than at the tip). Its
  trajectory is another one (other contacts), so its ratio also holds what the profile does
  to the docking.

The acceptance figure is the third ratio, of the fastest repeats (on a shared machine the slower
ones carry other work's load; the medians' ratios are printed beside): within 10 % of the
uniform docking (issue 22). With
``--spatial`` the spatial model's uniform and 3-station dockings too (one path for both: the
links' values are parameters either way). Ratios only: absolute times depend on the machine
and its load (printed with ``os.getloadavg``).
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import time

from casadock import presets
from casadock.model.links import link_properties
from casadock.simulate import SimulationOptions, simulate_docking
from casadock.simulate.docking import planar_docking
from casadock.simulate.spatial_docking import simulate_spatial_docking

#: stations from the tip [m]; EJ [N m^2] and mu [kg/m] there: 10 kg in all, the uniform probe's
THREE_STATIONS = {"distance_from_tip": [0.0, 5.0, 10.0], "bending_stiffness": [800.0, 1600.0, 3300.0],
                  "mass_per_length": [0.6, 1.0, 1.4]}
TOLERANCE = 0.10  # the profiled docking's allowed extra time over the uniform one


def _timed(runs: dict, repeats: int) -> dict:
    """{name: (fastest and median seconds, last result)}: each run once untimed (its compiled
    functions built or loaded), then ``repeats`` rounds of every run in turn."""
    results = {name: run() for name, run in runs.items()}
    times: dict[str, list[float]] = {name: [] for name in runs}
    for _ in range(repeats):
        for name, run in runs.items():
            t = time.perf_counter()
            results[name] = run()
            times[name].append(time.perf_counter() - t)
    return {name: ((min(times[name]), statistics.median(times[name])), results[name]) for name in runs}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--links", type=int, default=10)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--quick", action="store_true", help="n = 3, 2 repeats")
    ap.add_argument("--spatial", action="store_true", help="the spatial model's dockings too")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    links, repeats = (3, 2) if args.quick else (args.links, args.repeats)
    options = SimulationOptions()
    uniform = presets.paper_long().with_values({"probe.links": links})
    tapered = uniform.with_values({"probe.profile": THREE_STATIONS})
    uniform_links = link_properties(uniform, uniform.probe.length, links)
    runs = {
        "uniform": lambda: simulate_docking(uniform, options),
        "profiled, uniform links": lambda: planar_docking(uniform, options, None, profiled=True, links=uniform_links),
        "3-station profile": lambda: simulate_docking(tapered, options),
    }
    if args.spatial:
        runs["spatial uniform"] = lambda: simulate_spatial_docking(uniform, options)
        runs["spatial 3-station profile"] = lambda: simulate_spatial_docking(tapered, options)
    load_before = os.getloadavg()
    timed = _timed(runs, repeats)
    load_after = os.getloadavg()
    out = {"links": links, "repeats": repeats, "loadavg_1min": [load_before[0], load_after[0]], "runs": {}}
    for name, ((fastest, median), result) in timed.items():
        (base_fastest, base_median), _ = timed["spatial uniform" if name.startswith("spatial") else "uniform"]
        s = result.summary
        out["runs"][name] = {"fastest_s": fastest, "median_s": median, "ratio_fastest": fastest / base_fastest,
                             "ratio_median": median / base_median, "outcome": s.outcome, "t_dock_s": s.t_dock_s,
                             "contacts": s.contacts,
                             "peak_tug_angular_acceleration_deg_s2": s.peak_tug_angular_acceleration_deg_s2}
    ratio = out["runs"]["3-station profile"]["ratio_fastest"]
    out["within_tolerance"] = ratio <= 1 + TOLERANCE
    if args.json:
        print(json.dumps(out, indent=2))
    else:
        print(f"docking, long case, n = {links}, {repeats} repeats (load average {load_before[0]:.2f} -> "
              f"{load_after[0]:.2f}); ratios to the uniform docking, of the fastest and of the median")
        for name, r in out["runs"].items():
            print(f"  {name:28s} {r['fastest_s']:7.3f} s  x{r['ratio_fastest']:.3f}  (median x{r['ratio_median']:.3f})  "
                  f"{r['outcome']}" + (f" at {r['t_dock_s']:.4f} s" if r["t_dock_s"] else "") + f", {r['contacts']} contacts")
        print(f"3-station profile / uniform = {ratio:.3f}, fastest of each ({'within' if out['within_tolerance'] else 'beyond'} "
              f"{TOLERANCE:.0%})")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
