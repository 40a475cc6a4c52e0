"""The trade-off of docs/retraction.md: the open-loop optimum from the damped latched start
(n = 10, 10 -> 5 m) against the acceleration bound and the duration (rate only), and against
the torque's slew rate (rate and torque, T = 60 s), each as E_vib(T) / constant rate with the
peak mid-probe accelerations; a table on stdout and a figure.

    python docs/retraction_tradeoff.py [--out DIR] [--json FILE] [--links N]
    python docs/retraction_tradeoff.py --from-json FILE [--out DIR]   # table and figure again

Each cell is one `casadock.retract` call (what `casadock retract ... --json` prints), the
constant-rate profile meeting the same bounds; the grid keeps h = 0.3 s whatever the duration.
About 2-4 min per cell on this machine.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from casadock import presets  # noqa: E402
from casadock.ocp import ControlProblem  # noqa: E402
from casadock.drive import Bounds, Manoeuvre  # noqa: E402
from casadock.studies import retract  # noqa: E402

ACCELERATIONS = (0.05, 0.1, 0.2)  # m/s^2, |d2l/dt2|
DURATIONS = (30.0, 60.0, 120.0)  # s
SLEW_RATES = (1.0, 5.0, 20.0)  # N m/s, with |tau| <= 50 N m


def _row(sc, T: float, bounds: Bounds, problem: ControlProblem, label: str) -> dict:
    t0 = time.perf_counter()
    study = retract(sc, Manoeuvre(duration=T, intervals=round(T / 0.3), bounds=bounds), "optimal", "latched", problem)
    s = study.summary().to_json()
    s.update(label=label, wall_s=time.perf_counter() - t0)
    print(json.dumps(s), file=sys.stderr, flush=True)
    return s


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=Path("."), help="folder of the figure [%(default)s]")
    ap.add_argument("--json", default=None, help="also write every row's summary here")
    ap.add_argument("--links", type=int, default=10)
    ap.add_argument("--from-json", type=Path, default=None,
                    help="the rows of an earlier --json: print the table and draw the figure without solving")
    args = ap.parse_args()
    if args.from_json:
        rows = json.loads(args.from_json.read_text())
        rate, torque = rows[:len(ACCELERATIONS) * len(DURATIONS)], rows[len(ACCELERATIONS) * len(DURATIONS):]
    else:
        sc = presets.paper_long().with_values({"probe.links": args.links})
        rate = [_row(sc, T, Bounds(acceleration=a), ControlProblem(), f"rate, |l''| <= {a:g}, T = {T:g} s")
                for a in ACCELERATIONS for T in DURATIONS]
        torque = [_row(sc, 60.0, Bounds(torque_rate=r), ControlProblem(torque=True),
                       f"rate and torque, slew {r:g} N m/s") for r in SLEW_RATES]
    print("| case | constant rate E_vib(T) [J] | optimal E_vib(T) [J] | ratio | "
          "peak mid-probe acc. constant / optimal [m/s²] | IPOPT |")
    print("|---|---|---|---|---|---|")
    for s in rate + torque:
        opt = s["final_vibration_energy_J"]
        cells = ([f"{opt:.4g}", f"{s['ratio_to_constant_rate']:.3g}",
                  f"{s['constant_rate_peak_mid_acceleration_m_s2']:.3g} / {s['peak_mid_acceleration_m_s2']:.3g}"]
                 if opt is not None else ["failed", "-", "-"])
        label = s['label'].replace('|', '\\|')
        print(f"| {label} | {s['constant_rate_final_vibration_energy_J']:.4g} | " + " | ".join(cells)
              + f" | {s['status']}, {s['ipopt_iterations']} it., {s['solve_s']:.0f} s |")
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for i, a in enumerate(ACCELERATIONS):
        rows = rate[i * len(DURATIONS):(i + 1) * len(DURATIONS)]
        ax.plot(DURATIONS, [r["ratio_to_constant_rate"] or float("nan") for r in rows], "o-",
                label=f"rate only, |d²l/dt²| <= {a:g} m/s²")
    ax.plot([60.0] * len(torque), [r["ratio_to_constant_rate"] or float("nan") for r in torque], "s",
            color="tab:red", label="rate and torque (|τ| ≤ 50 N m), T = 60 s, by slew rate")
    for i, (r, row) in enumerate(zip(SLEW_RATES, torque)):  # each marker names its slew rate (two nearly coincide)
        if row["ratio_to_constant_rate"]:
            ax.annotate(f"slew {r:g} N m/s", (60.0, row["ratio_to_constant_rate"]), xytext=(8, 9 * (i - 1)),
                        textcoords="offset points", fontsize=7, va="center", color="tab:red")
    ax.set_yscale("log")
    ax.set_xlabel("duration T [s]")
    ax.set_ylabel("E_vib(T) / constant rate")
    ax.set_title(f"Open-loop optimum from the damped latched start ({args.links} links)", fontsize=10)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.out / "retraction_tradeoff.png", dpi=120)
    if args.json:
        with open(args.json, "w") as fh:
            json.dump(rate + torque, fh, indent=1)


if __name__ == "__main__":
    main()
