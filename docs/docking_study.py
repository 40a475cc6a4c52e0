"""The docking studies of docs/docking.md: every table there is printed by this script.

    python docs/docking_study.py            # all tables (about 15 min on 2 cores)
    python docs/docking_study.py --quick    # n <= 10 only, a couple of minutes

Runs are independent simulations spread over a process pool (one per core).
"""

from __future__ import annotations

import argparse
import os
import sys
from concurrent.futures import ProcessPoolExecutor

from casadock import presets
from casadock.simulate import simulate_docking


def run(job):
    case, values = job
    sc = presets.case(case).with_values(values)
    s = simulate_docking(sc).summary
    return case, values, s


COLUMNS = [
    ("outcome", "outcome", "{}"),
    ("t_dock_s", "t_dock [s]", "{:.3f}"),
    ("peak_tug_angular_acceleration_deg_s2", "peak [deg/s²]", "{:.1f}"),
    ("peak_tug_angular_acceleration_filtered_deg_s2", "peak 20 Hz [deg/s²]", "{:.1f}"),
    ("peak_first_phase_filtered_deg_s2", "first-phase 20 Hz [deg/s²]", "{:.1f}"),
    ("peak_contact_force_N", "peak contact [N]", "{:.0f}"),
    ("contacts", "contacts", "{}"),
    ("wall_s", "wall [s]", "{:.1f}"),
]


def table(title, rows, keys):
    print(f"\n### {title}\n")
    head = [k for k in keys] + [c[1] for c in COLUMNS]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for case, values, s in rows:
        cells = [case] + [f"{values[k]:g}" for k in keys[1:]]
        cells += [("-" if getattr(s, key) is None else fmt.format(getattr(s, key))) for key, _, fmt in COLUMNS]
        print("| " + " | ".join(cells) + " |")
    sys.stdout.flush()


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args(argv)
    links = (5, 10) if args.quick else (5, 10, 20, 40)
    studies = {
        "links": (["case", "probe.links"], [(c, {"probe.links": n}) for n in links for c in presets.CASES]),
        "contact damping (n = 10)": (["case", "contact.damping"],
                                     [(c, {"contact.damping": k}) for k in (0.0, 1e3, 1e4) for c in presets.CASES]),
        "Kelvin-Voigt probe damping D = beta EJ (long probe)": (
            ["case", "probe.links", "probe.joint_damping"],
            [("long", {"probe.links": n, "probe.joint_damping": d}) for n in links for d in (0.19, 1.9)]),
        "nozzle exit radius (n = 10)": (["case", "nozzle.exit_radius"],
                                        [(c, {"nozzle.exit_radius": r}) for r in (1.1, 1.25, 1.5) for c in presets.CASES]),
        "nozzle length: exit plane distance (n = 10)": (
            ["case", "nozzle.exit_distance"],
            [(c, {"nozzle.exit_distance": d}) for d in (2.0, 2.5, 3.5) for c in presets.CASES]),
        "sensitivity: initial offset moved by micrometres (n = 10)": (
            ["case", "initial.offset"],
            [(c, {"initial.offset": 1.0 + e}) for e in (-2e-6, -1e-6, 1e-6, 2e-6) for c in presets.CASES]),
    }
    jobs = [(name, job) for name, (_, js) in studies.items() for job in js]
    with ProcessPoolExecutor(max_workers=os.cpu_count() or 1) as pool:
        results = list(pool.map(run, [j for _, j in jobs]))
    by_study: dict[str, list] = {}
    for (name, _), res in zip(jobs, results):
        by_study.setdefault(name, []).append(res)
    for name, (keys, _) in studies.items():
        table(name, by_study[name], keys)


if __name__ == "__main__":
    main()
