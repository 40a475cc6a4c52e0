"""Benchmark: the receding-horizon controller's re-plan methods, on the same plant and windows
(n = 10, 10 -> 5 m in 60 s, 200 intervals, rate and torque, damped latched start).

    python benchmarks/bench_mpc.py [--links N] [--seed S] [--replan-every S] [--horizon S]
                                   [--delay S] [--budgets 500,50,10]

Solves the nominal open-loop plan once (its IPOPT wall time is the baseline), then flies the
same plant with each re-plan method: IPOPT warm-started from the shifted plan with a budget
of K iterations (500: to convergence, the re-plan as it was before budgets). Prints the
table: method, the per-step wall time (from the measurement to the plan: the prediction over
the delay, the state's slow part, the start, IPOPT) median and max, its ratio to the
open-loop solve, whether the max fits the delay, the IPOPT iterations, the re-plans that kept
the previous plan, and the closed-loop ratio E_vib(T) / the plant's own constant-rate
E_vib(T), with the machine's load beside the times.
"""

from __future__ import annotations

import argparse
import os
import statistics

from casadock import Manoeuvre, presets
from casadock.studies.mpc import HORIZON, PlantUncertainty, draw_plants, study_mpc


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--links", type=int, default=10)
    ap.add_argument("--seed", type=int, default=0, help="the plant flown: plant 0 of this seed")
    ap.add_argument("--intervals", type=int, default=200)
    ap.add_argument("--replan-every", type=float, default=3.0)
    ap.add_argument("--horizon", type=float, default=HORIZON, help="the re-plans' window [s]; 0: to the end")
    ap.add_argument("--delay", type=float, default=None, help="[s] (default: one interval)")
    ap.add_argument("--budgets", default="500,50,10", help="IPOPT iterations per re-plan, one row each")
    args = ap.parse_args()
    sc = presets.paper_long().with_values({"probe.links": args.links})
    man = Manoeuvre(intervals=args.intervals)
    _, EJ, J2, offset = draw_plants(sc, PlantUncertainty(), 1, args.seed)[0]
    load0 = os.getloadavg()[0]
    nominal = None
    for budget in (int(b) for b in args.budgets.split(",")):
        st = study_mpc(sc, man, replan_every=args.replan_every, plants=1, horizon=args.horizon or None,
                       delay=args.delay, iterations=budget, nominal=nominal, seed=args.seed)
        p, s = st.plants[0], st.summary()
        if nominal is None:
            nominal = st.nominal
            print(f"n = {args.links}, {args.intervals} intervals, re-plans every {args.replan_every:g} s over "
                  f"{s.horizon_s:g} s, delay {s.delay_s:g} s; plant 0 of seed {args.seed} (EJ {EJ:.0f} N m^2, "
                  f"J2 {J2:.0f} kg m^2, y0 {offset:.3f} m); load (uptime) {load0:.2f} at the start")
            print(f"full open-loop solve: {nominal.solve_s:.2f} s, {nominal.iterations} IPOPT iterations")
            print("| method | step median [ms] | step max [ms] | median / open-loop solve | max within the delay | "
                  "IPOPT iterations per re-plan (median, max) | previous plan kept | E_vib(T) / constant rate |")
            print("|---|---|---|---|---|---|---|---|")
        med, top, its = statistics.median(p.solve_s), max(p.solve_s), p.iterations
        print(f"| IPOPT, at most {budget} iterations | {med * 1e3:.0f} | {top * 1e3:.0f} | {med / nominal.solve_s:.3f} | "
              f"{'yes' if top <= s.delay_s else 'no'} | {statistics.median(its):g}, {max(its)} | "
              f"{p.kept_plans} of {len(its)} | {p.mpc_ratio:.4f} |", flush=True)
    print(f"load (uptime) {os.getloadavg()[0]:.2f} at the end")


if __name__ == "__main__":
    main()
