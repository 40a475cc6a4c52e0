"""Benchmark: the variable-profile boundary problem, 6 deployed lengths x 4 elastic modes, warm,
against the uniform probe's determinant solve (casadock.analyse.modes.spectra, the same sweep)
in the same run; and the chain's convergence to the profiled continuum (docs/design.md).

Profiled: :func:`casadock.analyse.profile_modes.natural_frequencies` at each length
(spectral elements assembled, one eigen-solve each) for the linear taper and the two-step
profile of examples/; the uniform probe through the same solver too. Timings: medians of
``--repeat`` calls after one warm-up call (the generated functions built once); ``uptime``'s
load is printed beside them.

    python benchmarks/bench_profile.py [--repeat 20] [--convergence] [--fem]

``--convergence`` prints the relative error of the first three bending and torsional
frequencies of the linearised chain of n links (tests/linear_chain.py, built from
casadock.model.links) against the continuum, n = 10 .. 160, for the joint-spring rule in use
(series) and, for comparison, the stiffness at the joint. ``--fem`` prints the first four
bending frequencies at l = 10 m of the uniform probe, the linear taper and the two-step profile
(the tip bodies with their offsets a = 0.4 m, d = 1 m: tests/test_profile_modes.py's case)
against the Hermite finite-element model of tests/fem_beam.py (80 and 160 elements,
Richardson at order 4).
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time
from pathlib import Path

import numpy as np

from casadock.analyse import modes, profile_modes
from casadock.params import load_scenario, presets

ROOT = Path(__file__).resolve().parents[1]
LENGTHS = (5.0, 6.0, 7.0, 8.0, 9.0, 10.0)
COUNT = 4


def timed(fn, repeat: int) -> float:
    fn()  # warm: the generated functions are built on first use
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def convergence() -> None:
    sys.path.insert(0, str(ROOT / "tests"))
    from linear_chain import chain_bending, chain_torsion  # tests only: an independent small chain

    import casadock.model.links as links

    series = links._springs

    def at_joint(profile, name, l, h, n):  # the alternative rule: the stiffness at the joint
        return np.array([profile.at(name, l - j * h, "root" if j == 0 else "tip") / h for j in range(n)])

    for rule, springs in (("series (casadock)", series), ("at the joint", at_joint)):
        links._springs = springs
        for name in ("tapered", "stepped"):
            sc = modes.classic(load_scenario(ROOT / "examples" / f"{name}.toml"))
            for family, chain, exact in (
                    ("bending", chain_bending, profile_modes.natural_frequencies(sc, 10.0, 3)),
                    ("torsion", chain_torsion, profile_modes.torsional_frequencies(sc, 10.0, 3))):
                if family == "torsion" and rule != "series (casadock)":
                    continue
                print(f"\n{rule}, {name}, {family}: relative error of omega_1..3 [%], observed order")
                previous = None
                for n in (10, 20, 40, 80, 160):
                    err = chain(sc, 10.0, n)[:3] / exact - 1
                    order = "" if previous is None else "  " + " ".join(
                        f"{np.log2(abs(a / b)):5.2f}" for a, b in zip(previous, err))
                    print(f"  n = {n:3d}  " + " ".join(f"{100 * e:+8.4f}" for e in err) + order)
                    previous = err
    links._springs = series


def fem_table() -> None:
    sys.path.insert(0, str(ROOT / "tests"))
    import fem_beam  # tests only: the independent finite-element model
    from test_profile_modes import STEPS, TAPER, _scenario, _stations_from_root

    flat = {"distance_from_tip": [0.0, 10.0], "bending_stiffness": [1900.0, 1900.0], "mass_per_length": [1.0, 1.0]}
    print("\nl = 10 m, a = 0.4 m, d = 1 m: omega_1..4 [rad/s], profiled continuum / FEM (Richardson 80, 160) / relative difference")
    for name, table in (("uniform", flat), ("linear taper", TAPER), ("two-step", STEPS)):
        sc = _scenario(table)
        got = profile_modes.natural_frequencies(sc, 10.0, 4)
        xi, (EJ, mu) = _stations_from_root(sc, 10.0, ("bending_stiffness", "mass_per_length"))
        kw = dict(stations=xi, EJ=EJ, mu=mu, m1=150.0, J1=100.0, m2=1500.0, J2=3000.0, a=0.4, d=1.0)
        ref = fem_beam.richardson(*(fem_beam.profile_frequencies(**kw, elements=e) for e in (160, 80)), 4)
        print(f"  {name}")
        for g, r in zip(got, ref):
            print(f"    {g:.10g}  {r:.10g}  {g / r - 1:+.1e}")
        if name == "uniform":
            det = modes.natural_frequencies(_scenario(), 10.0, 4)
            print("    against the determinant (casadock.analyse.modes): largest relative difference "
                  f"{np.abs(got / det - 1).max():.1e}")
        xi, (GJ, iota) = _stations_from_root(sc, 10.0, ("torsional_stiffness", "polar_inertia_per_length"))
        tkw = dict(stations=xi, GJ=GJ, iota=iota, I1=60.0, I2=1000.0)
        tref = fem_beam.richardson(*(fem_beam.torsion_frequencies(**tkw, elements=e) for e in (400, 200)), 2)
        tgot = profile_modes.torsional_frequencies(sc, 10.0, 4)
        print(f"    torsion against linear shaft elements (Richardson 200, 400): largest relative difference "
              f"{np.abs(tgot / tref - 1).max():.1e}")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=20)
    ap.add_argument("--convergence", action="store_true")
    ap.add_argument("--fem", action="store_true")
    args = ap.parse_args()
    uniform = modes.classic(presets.paper_long())
    cases = {name: modes.classic(load_scenario(ROOT / "examples" / f"{name}.toml")) for name in ("tapered", "stepped")}
    base = timed(lambda: modes.spectra(uniform, LENGTHS, COUNT), args.repeat)
    print(f"load average: {os.getloadavg()[0]:.2f} (1 min)")
    print(f"{len(LENGTHS)} lengths x {COUNT} modes, warm, median of {args.repeat}")
    print(f"  uniform, determinant (modes.spectra):        {1e3 * base:8.2f} ms   1.00")
    for name, sc in [("uniform", uniform), *cases.items()]:
        t = timed(lambda sc=sc: [profile_modes.natural_frequencies(sc, L, COUNT) for L in LENGTHS], args.repeat)
        print(f"  {name + ', profiled continuum:':<44s} {1e3 * t:8.2f} ms   {t / base:.2f}")
    if args.convergence:
        convergence()
    if args.fem:
        fem_table()
    return 0


if __name__ == "__main__":
    sys.exit(main())
