"""The tables of docs/retraction.md: the optimal retraction against constant rate, by duration,
bounds, direction and the tug's torque, from both starts (n = 10, intervals of 0.3 s: 200 at
T = 60 s).

    python docs/retraction_study.py [--start latched|mode|both] [--only TEXT] [--json FILE]

Each row is one `casadock.retract` call (what `casadock retract ... --json` prints);
energies are measured by simulating the profiles with CVODES. About 1 min per mode-start row
and 3-4 min per latched-start row on this machine.
"""

from __future__ import annotations

import argparse
import json
import sys
import time

from casadock.ocp import ControlProblem
from casadock.drive import Bounds, Manoeuvre
from casadock.studies import STARTS, retract
from casadock import presets

CASES = [  # label, duration, bounds, problem, scenario values
    ("T = 30 s", 30.0, {}, {}, {}),
    ("T = 60 s", 60.0, {}, {}, {}),
    ("T = 120 s", 120.0, {}, {}, {}),
    # the jerk penalty's earlier weight (1e-3): more iterations, rougher profiles
    ("T = 30 s, jerk weight 1e-3", 30.0, {}, {"jerk_weight": 1e-3}, {}),
    ("T = 120 s, jerk weight 1e-3", 120.0, {}, {"jerk_weight": 1e-3}, {}),
    ("T = 60 s, |d2l/dt2| <= 0.1 m/s2", 60.0, {"acceleration": 0.1}, {}, {}),
    ("T = 60 s, jerk steps unbounded", 60.0, {}, {"limit_jerk_steps": False}, {}),
    ("T = 60 s, extension allowed", 60.0, {}, {"extension": True}, {}),
    # the torque's slew rate: the default 1 N m/s, and either side of it
    ("T = 60 s, tug torque |tau| <= 50 N m, slew <= 1 N m/s", 60.0, {"torque": 50.0}, {"torque": True}, {}),
    ("T = 60 s, tug torque, slew <= 0.5 N m/s", 60.0, {"torque": 50.0, "torque_rate": 0.5}, {"torque": True}, {}),
    ("T = 60 s, tug torque, slew <= 2 N m/s", 60.0, {"torque": 50.0, "torque_rate": 2.0}, {"torque": True}, {}),
    ("T = 60 s, tug torque, slew <= 1000 N m/s (steps free)", 60.0, {"torque": 50.0, "torque_rate": 1000.0},
     {"torque": True}, {}),
    # Kelvin-Voigt damping D/EJ = 1e-3 s: the high link modes decay in seconds, the first two
    # modes hardly at all (damping ratio omega D / (2 EJ) < 0.002)
    ("T = 60 s, joint damping 1.9 N m2 s", 60.0, {}, {}, {"probe.joint_damping": 1.9}),
]


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--start", default="both", choices=["both", *STARTS])
    ap.add_argument("--json", default=None)
    ap.add_argument("--only", default=None, help="run only the cases whose label contains this")
    args = ap.parse_args()
    starts = STARTS if args.start == "both" else (args.start,)
    sc = presets.paper_long()
    rows = []
    for start in starts:
        for label, T, bounds, opts, values in CASES:
            if args.only and args.only not in label:
                continue
            t0 = time.perf_counter()
            # h = 0.3 s whatever the duration: the midpoint rule's phase error on the first
            # mode stays ~0.5 % (at T = 120 s on 200 intervals the prediction was 11 % off)
            man = Manoeuvre(duration=T, intervals=round(T / 0.3), bounds=Bounds(**bounds))
            study = retract(sc.with_values(values) if values else sc, man, "optimal", start,
                            ControlProblem(**opts))
            s = study.summary().to_json()
            s.update(label=label, wall_s=time.perf_counter() - t0)
            rows.append(s)
            print(json.dumps(s), file=sys.stderr, flush=True)
    print("| start | case | E_vib(0) [J] | constant rate E_vib(T) [J] | optimal E_vib(T) [J] | ratio | "
          "peak mid-probe acc. constant / optimal [m/s²] | IPOPT |")
    print("|---|---|---|---|---|---|---|---|")
    for s in rows:
        opt = s["final_vibration_energy_J"]
        cells = ([f"{opt:.4g}", f"{s['ratio_to_constant_rate']:.3g}",
                  f"{s['constant_rate_peak_mid_acceleration_m_s2']:.3g} / {s['peak_mid_acceleration_m_s2']:.3g}"]
                 if opt is not None else ["failed", "-", "-"])
        label = s['label'].replace('|', '\\|')
        print(f"| {s['start']} | {label} | {s['initial_vibration_energy_J']:.4g} | "
              f"{s['constant_rate_final_vibration_energy_J']:.4g} | " + " | ".join(cells)
              + f" | {s['status']}, {s['ipopt_iterations']} it., {s['solve_s']:.0f} s |")
    if args.json:
        with open(args.json, "w") as fh:
            json.dump(rows, fh, indent=1)


if __name__ == "__main__":
    main()
