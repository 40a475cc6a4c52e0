"""Benchmark: the receding-horizon controller's re-plan against the full open-loop solve, in
the same run (n = 10, 10 -> 5 m in 60 s, 200 intervals, rate and torque, damped latched start).

    python benchmarks/bench_mpc.py [--links N] [--plants K] [--replan-every S] [--horizon S]

Prints the full open-loop solve (IPOPT wall time, iterations), then each plant's re-plans:
median and maximum solve time against the budget Δt, their ratio to the open-loop solve, the
real-time factor (re-plans' solve time over the time they covered) and how many re-plans ran
over budget (the previous plan kept), with the machine's load beside the times.
"""

from __future__ import annotations

import argparse
import os
import statistics

from casadock import Manoeuvre, presets
from casadock.studies.mpc import HORIZON, study_mpc


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--links", type=int, default=10)
    ap.add_argument("--plants", type=int, default=1)
    ap.add_argument("--replan-every", type=float, default=3.0)
    ap.add_argument("--horizon", type=float, default=HORIZON, help="the re-plans' window [s]; 0: to the end")
    args = ap.parse_args()
    sc = presets.paper_long().with_values({"probe.links": args.links})
    load0 = os.getloadavg()[0]
    st = study_mpc(sc, Manoeuvre(), replan_every=args.replan_every, plants=args.plants, horizon=args.horizon or None)
    load1 = os.getloadavg()[0]
    full = st.nominal.solve_s
    print(f"n = {args.links}, 200 intervals, re-plans over {st.summary().horizon_s:g} s; load (uptime) {load0:.2f} at the start, {load1:.2f} at the end")
    print(f"full open-loop solve: {full:.2f} s, {st.nominal.iterations} IPOPT iterations")
    for p in st.plants:
        med, top = statistics.median(p.solve_s), max(p.solve_s)
        print(f"plant {p.index}: {p.replans} re-plans, median {med:.2f} s ({med / full:.2f} of the open-loop solve, "
              f"{med / args.replan_every:.2f} of the budget {args.replan_every:g} s), max {top:.2f} s; "
              f"previous plan kept {p.kept_plans} (failed or over budget); E_vib(T) / constant rate {p.mpc_ratio:.3f} (blind {p.blind_ratio:.3f})")
    s = st.summary()
    print(f"real-time factor {s.real_time_factor:.2f}")


if __name__ == "__main__":
    main()
