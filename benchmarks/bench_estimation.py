"""Benchmark: what the state estimator costs the closed loop (casadock.studies.mpc, --estimator).

    python benchmarks/bench_estimation.py [--links N] [--plants K] [--seed S]

Flies the same plants twice in one process, from the same nominal open-loop plan: with the
plant's own state (--estimator none, the baseline) and with the EKF on the sensors
(--estimator ekf). Prints each run's wall time and their ratio (the growth of
``casadock reproduce``'s closed loop at --links 5 --plants 2, its main job), the closed-loop
ratio E_vib(T) / constant rate of both, and the estimation error, with the machine's load.
"""

from __future__ import annotations

import argparse
import os
import time

from casadock import ControlProblem, Manoeuvre, presets
from casadock.studies.mpc import Estimation, study_mpc


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--links", type=int, default=5)
    ap.add_argument("--plants", type=int, default=1)
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args()
    sc = presets.paper_long().with_values({"probe.links": args.links})
    man = Manoeuvre()
    problem = ControlProblem(torque=True)
    load0 = os.getloadavg()[0]
    first = study_mpc(sc, man, problem, plants=1, seed=args.seed)  # builds and compiles what both use
    nominal = first.nominal
    rows = []
    for estimator in ("none", "ekf"):
        t0 = time.perf_counter()
        s = study_mpc(sc, man, problem, plants=args.plants, seed=args.seed, nominal=nominal,
                      estimation=Estimation(estimator)).summary()
        rows.append((estimator, time.perf_counter() - t0, s))
    print(f"n = {args.links}, {args.plants} plant(s) of seed {args.seed}; load {load0:.2f} -> {os.getloadavg()[0]:.2f}")
    print("| estimator | wall [s] | / none | closed loop / constant rate | E_vib RMS error [J] (relative) |")
    print("|---|---|---|---|---|")
    base = rows[0][1]
    for estimator, wall, s in rows:
        e = s.estimation_error
        err = "-" if e is None else f"{e.rms_J_mean:.3g} ({e.relative_rms_mean:.1%})"
        print(f"| {estimator} | {wall:.1f} | {wall / base:.2f} | {s.mpc_ratio_mean:.4f} ± {s.mpc_ratio_std:.4f} | {err} |")


if __name__ == "__main__":
    main()
