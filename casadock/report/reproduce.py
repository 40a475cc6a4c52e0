"""Regenerate every result of the paper that casadock covers, with a report beside the paper.

``reproduce(out)`` writes into ``out``: the docking histories and Fig. 7, and ``report.md``,
which shows each figure and table next to the paper's values and says where and why they
differ. Each section is a function that returns its markdown, so a section can be added
without touching the others.
"""

from __future__ import annotations

import csv
import io
import json
import time
from pathlib import Path

import numpy as np

from ..analyse import modes
from ..atomic import write_text
from ..params import Scenario, presets
from .. import progress
from ..progress import Progress
from ..drive import Manoeuvre
from ..simulate import SimulationOptions, simulate_docking
from ..model.damping import RETRACTION_DAMPING_RATIO
from ..ocp import ControlProblem
from ..studies import TOLERANCE, retract
from ..studies.mpc import Estimation, study_mpc
from . import plots, sketch
from .histories import write_docking_history, write_retraction_history

#: The paper's Fig. 7 values (Section 4.2).
PAPER_FIG7 = {"long": "< 50", "short": "520"}

#: The paper's Table 2: natural frequencies [rad/s] of modes 1-3 at l = 5..10 m.
PAPER_TABLE2_LENGTHS = (5.0, 6.0, 7.0, 8.0, 9.0, 10.0)
PAPER_TABLE2 = (
    (0.321, 0.395, 0.412, 0.411, 0.403, 0.392),
    (27.15, 18.80, 13.79, 10.55, 8.34, 6.75),
    (89.21, 61.45, 44.95, 34.33, 27.08, 21.92),
)


def docking_section(out: Path, options: SimulationOptions = SimulationOptions(), full: bool = False) -> str:
    """Fig. 7 of both probes, the system sketch and the probe-shape snapshots; the histories at
    full resolution with ``full``, else every 20th point and every point in contact."""
    results = {}
    for case in presets.CASES:
        bar = Progress(f"reproduce: docking, {case} probe")
        try:
            results[case] = simulate_docking(presets.case(case), options, progress=bar)
        finally:
            bar.close()
        # every 20th point (0.2 ms) and every point in contact: results/ stays a few MB
        write_docking_history(results[case], out / f"docking_{case}.csv", stride=1 if full else 20)
    with progress.stage("reproduce: docking figures"):
        plots.tug_angular_acceleration(results, out / "fig7_tug_angular_acceleration.png")
        plots.docking_loads(results, out / "docking_loads.png")
        sketch.system_sketch(presets.paper_long(), out / "system_sketch.png")
        for case, r in results.items():
            sketch.docking_snapshots(r, out / f"docking_snapshots_{case}.png")
    write_text(out / "docking_summary.json",
               json.dumps({c: r.summary.to_json() for c, r in results.items()}, indent=2))
    spin = spin_sense_section(out, results, options)
    s = {c: r.summary for c, r in results.items()}
    ratio = s["short"].peak_tug_angular_acceleration_deg_s2 / s["long"].peak_tug_angular_acceleration_deg_s2
    ratio_first = s["short"].peak_first_phase_filtered_deg_s2 / s["long"].peak_first_phase_filtered_deg_s2
    rows = "\n".join(
        f"| {c} (l = {results[c].scenario.probe.length:g} m, EJ = {results[c].scenario.probe.bending_stiffness:g} N m²) "
        f"| {PAPER_FIG7[c]} | {s[c].peak_tug_angular_acceleration_deg_s2:.0f} "
        f"| {s[c].peak_first_phase_filtered_deg_s2:.0f} | {s[c].outcome} at {s[c].t_dock_s:.3f} s "
        f"| {s[c].peak_contact_force_N:.0f} | {s[c].contacts} | {s[c].peak_root_bending_moment_N_m:.0f} |"
        for c in presets.CASES)
    return f"""## Docking stage (Section 4.2, Fig. 7)

The system and its coordinates (lengths of the long-probe case to scale, angles exaggerated):

![system sketch](system_sketch.png)

![Fig. 7](fig7_tug_angular_acceleration.png)

| probe | paper peak [deg/s²] | casadock peak [deg/s²] | first-phase 20 Hz peak [deg/s²] | outcome | peak contact force [N] | contacts | peak root bending moment [N m] |
|---|---|---|---|---|---|---|---|
{rows}

The loads on the probe (beyond the paper): the nozzle wall's force on the tip and the bending
moment at the probe's root, against time:

![docking loads](docking_loads.png)

Peak ratio short/long: **{ratio:.1f}** (paper: about 10); on the first contact phase, filtered:
{ratio_first:.1f}. n = {results['long'].scenario.probe.links} links; histories in `docking_long.csv`,
`docking_short.csv`; summaries in `docking_summary.json`.

{spin}

The docking itself, in the debris frame (probe shapes, the tip's path in the cone, contacts;
`casadock dock --animate --out DIR` writes it as a GIF):

![docking, long probe](docking_snapshots_long.png)
![docking, short probe](docking_snapshots_short.png)

Where and why this differs from the paper: the long probe agrees (the paper's curve stays below
50 deg/s²). The short probe's peak is higher than the paper's 520 deg/s² and comes at the end,
when the tip rattles in the narrow part of the cone just before the throat. The paper does not
give the nozzle's geometry (exit and throat radii and distances are chosen here: docs/design.md) nor
the sense of the debris' spin, and that late phase depends on both; it is also a chaotic
sequence of bounces whose peak moves by about ±10 % under micrometre changes of the initial
offset, and it grows with the number of links (docs/docking.md). The filtered first-phase
peak, which converges with n, gives the more robust comparison.
"""


def spin_sense_section(out: Path, results: dict, options: SimulationOptions) -> str:
    """The paper leaves the debris's spin sense open (Table 1: omega0 = 10 deg/s, Fig. 6): both
    probes docked again with the opposite sense, the table of both, and what the paper's
    figures say about it. ``results``: the presets' runs {case: DockingResult}."""
    runs = {}
    for case, r in results.items():
        omega = r.scenario.debris.angular_velocity_deg_s
        bar = Progress(f"reproduce: docking, {case} probe, omega0 = {-omega:g} deg/s")
        try:
            runs[case] = simulate_docking(r.scenario.with_values({"debris.angular_velocity_deg_s": -omega}), options,
                                          progress=bar)
        finally:
            bar.close()
    both = {"+": {c: r.summary for c, r in results.items()}, "-": {c: r.summary for c, r in runs.items()}}
    write_text(out / "docking_spin_sense.json", json.dumps(
        {f"omega0_{sign}{abs(results['long'].scenario.debris.angular_velocity_deg_s):g}_deg_s":
         {c: v.to_json() for c, v in sums.items()} for sign, sums in both.items()}, indent=2))
    omega = results["long"].scenario.debris.angular_velocity_deg_s
    lines = ["| ω0 [deg/s] | first contact [s] | long: peak α [deg/s²] | short: peak α [deg/s²] | ratio short/long "
             "| first-phase 20 Hz peaks, long / short [deg/s²] | their ratio |", "|---|---|---|---|---|---|---|"]
    for sign, sums in both.items():
        lo, sh = sums["long"], sums["short"]
        lines.append(f"| {omega if sign == '+' else -omega:+g} | {lo.t_first_contact_s:.3f} "
                     f"| {lo.peak_tug_angular_acceleration_deg_s2:.1f} | {sh.peak_tug_angular_acceleration_deg_s2:.1f} "
                     f"| {sh.peak_tug_angular_acceleration_deg_s2 / lo.peak_tug_angular_acceleration_deg_s2:.1f} "
                     f"| {lo.peak_first_phase_filtered_deg_s2:.1f} / {sh.peak_first_phase_filtered_deg_s2:.1f} "
                     f"| {sh.peak_first_phase_filtered_deg_s2 / lo.peak_first_phase_filtered_deg_s2:.1f} |")
    name = {"+": f"the default sense ({omega:+g} deg/s)", "-": f"the opposite sense ({-omega:+g} deg/s)"}
    peak = {k: {c: v.peak_tug_angular_acceleration_deg_s2 for c, v in sums.items()} for k, sums in both.items()}
    ratio = {k: p["short"] / p["long"] for k, p in peak.items()}
    first = {k: sums["short"].peak_first_phase_filtered_deg_s2 / sums["long"].peak_first_phase_filtered_deg_s2
             for k, sums in both.items()}
    below = [k for k in both if peak[k]["long"] < 50.0]
    nearer = min(both, key=lambda k: abs(ratio[k] - 10.0))
    shorts = sorted(p["short"] for p in peak.values())
    between = "between" if shorts[0] < 520.0 < shorts[1] else "outside"
    below_text = (f"only in {name[below[0]]}" if len(below) == 1 else "in both senses" if below else "in neither sense")
    return f"""**The debris's spin sense.** The paper gives ω0 = {omega:g} deg/s (Table 1, Fig. 6) but not its
sense, and it changes the comparison more than any other choice here; casadock's default is
counter-clockwise positive (`debris.angular_velocity_deg_s = {omega:g}`). Both senses
(`casadock dock --compare --set debris.angular_velocity_deg_s={-omega:g}` for the second row; summaries in
`docking_spin_sense.json`):

{chr(10).join(lines)}

What the paper's figures say: its long probe stays below 50 deg/s², and its short one reaches
520 deg/s², about 10 times as much. Over the whole docking the long probe stays below 50 deg/s²
{below_text}, and the ratio is nearer 10 in {name[nearer]}: {ratio[nearer]:.1f}, against
{ratio['-' if nearer == '+' else '+']:.1f}; the paper's 520 deg/s² lies {between} the two senses' short-probe peaks. Its Fig. 7 is "during the first contact", and there the
filtered first-phase ratios are {first['+']:.1f} and {first['-']:.1f}: both about 10. The figures
lean to {name[nearer]} without settling it; the first contact, at {both['+']['long'].t_first_contact_s:.3f} s
against {both['-']['long'].t_first_contact_s:.3f} s, is what a reading of Fig. 7's time axis would decide.
"""


def write_modes_outputs(out: Path, sc: Scenario, spectra, count: int, convention: str) -> list[str]:
    """The modes table (CSV) and Figs. 8-12 into ``out``, and their names; ``convention`` is one of
    ``modes.VARIANTS`` (applied to ``sc`` here); the initial condition of Figs. 10-12 is
    ``modes.InitialBow()``, a half-sine bow with its rigid-body part removed, at rest."""
    buf = io.StringIO()
    w = csv.writer(buf)
    w.writerow(["length_m"] + [f"omega_{i + 1}_rad_s" for i in range(count)])
    for s in spectra:
        w.writerow([f"{s.length:g}"] + [f"{v:.10g}" for v in s.omega])
    write_text(out / "modes_frequencies.csv", buf.getvalue())
    name = convention
    vsc, conv = modes.variant(sc, name)
    printed = name == "paper-printed"  # the variant Table 2 was computed in: its values apply
    for L, fig in ((10.0, 8), (5.0, 9)):
        m = modes.mode_shapes(vsc, L, max(count, 3) if fig == 8 else max(count, 4), conv)
        paper = [row[PAPER_TABLE2_LENGTHS.index(L)] for row in PAPER_TABLE2] if printed else None
        plots.mode_shapes_figure(m, out / f"fig{fig}_mode_shapes_l{L:g}.png",
                                 f"Fig. {fig}: mode shapes, l = {L:g} m ({name} convention)", paper_omega=paper)
    initial = modes.InitialBow()
    for L, fig in ((10.0, 10), (5.0, 11)):
        period = 2 * np.pi / modes.mode_shapes(vsc, L, 8, conv).omega[0]
        t = np.linspace(0.0, 3 * period, 3000)
        deflection, _ = modes.mid_probe_history(vsc, L, t, 8, conv, initial)
        plots.mid_probe_history_figure(t, deflection, out / f"fig{fig}_mid_probe_l{L:g}.png",
                                       f"Fig. {fig}: mid-probe deflection, l = {L:g} m ({name} convention); "
                                       f"initial half-sine bow {initial.amplitude:g} m, rigid part removed, at rest",
                                       period=period)
    lo, hi = min(s.length for s in spectra), max(s.length for s in spectra)
    fine = np.linspace(lo, hi, 21) if hi > lo else np.array([lo])
    peaks = modes.mid_probe_peak_acceleration(vsc, fine, 8, conv, initial)
    plots.mid_acceleration_vs_length_figure(fine, peaks, out / "fig12_mid_probe_acceleration.png",
                                            f"Fig. 12: peak mid-probe acceleration ({name} convention); "
                                            f"initial half-sine bow {initial.amplitude:g} m")
    return ["modes_frequencies.csv", "fig8_mode_shapes_l10.png", "fig9_mode_shapes_l5.png", "fig10_mid_probe_l10.png",
            "fig11_mid_probe_l5.png", "fig12_mid_probe_acceleration.png"]


#: The rows of the report's Table 2: label -> the ``casadock modes --convention`` variant.
TABLE2_VARIANTS = {
    "physical": "physical",
    "paper (eqs. 5-6 as printed)": "paper",
    "paper, with eq. 13's J1/EJ (paper-printed)": "paper-printed",
}


def table2_base() -> Scenario:
    """The scenario of Table 2: the paper's long probe, tip bodies' centres at the probe's ends
    (what ``casadock modes`` starts from)."""
    return modes.classic(presets.paper_long())


def table2_spectra(base: Scenario | None = None) -> dict:
    """{report row label: spectra at PAPER_TABLE2_LENGTHS, 3 modes}, each computed as
    ``casadock modes --convention <variant>`` computes it."""
    base = base or table2_base()
    out = {}
    for label, name in TABLE2_VARIANTS.items():
        vsc, conv = modes.variant(base, name)
        out[label] = modes.spectra(vsc, PAPER_TABLE2_LENGTHS, 3, conv)
    return out


def table2_markdown(runs: dict) -> tuple[str, float]:
    """The markdown table of ``table2_spectra()`` against the paper, and the largest relative
    deviation of the paper-printed rows from the paper's."""
    header = "| mode | source | " + " | ".join(f"l = {L:g} m" for L in PAPER_TABLE2_LENGTHS) + " |"
    lines = [header, "|" + "---|" * (2 + len(PAPER_TABLE2_LENGTHS))]
    worst = 0.0
    for i in range(3):
        lines.append(f"| {i + 1} | paper, Table 2 | " + " | ".join(f"{v:g}" for v in PAPER_TABLE2[i]) + " |")
        for label, spectra in runs.items():
            vals = [s.omega[i] for s in spectra]
            lines.append(f"| {i + 1} | {label} | " + " | ".join(f"{v:.4g}" for v in vals) + " |")
            if TABLE2_VARIANTS.get(label) == "paper-printed":
                worst = max(worst, max(abs(v / ref - 1) for v, ref in zip(vals, PAPER_TABLE2[i])))
    return "\n".join(lines), worst


def modes_section(out: Path) -> str:
    """Table 2 in both conventions, and the paper's printed equations, against the paper."""
    base = table2_base()
    runs = table2_spectra(base)
    write_modes_outputs(out, base, runs["physical"], 3, "physical")
    plots.table2_figure(PAPER_TABLE2_LENGTHS, runs, PAPER_TABLE2, out / "table2_frequencies.png")
    table, worst = table2_markdown(runs)
    return f"""## Natural frequencies of the probe with the tug and debris at its ends (Section 3.2, Table 2)

{table}

![Table 2](table2_frequencies.png)

Frequencies in rad/s, rigid-body modes excluded, ω = λ² √(EJ/(μ l⁴)) (eq. 22 as printed,
ω = (EJ/(μ l⁴)) λ², is not dimensionally right). **Table 2 is reproduced** (all 18 entries
within {100 * worst:.2f} %) by the boundary conditions as printed (eqs. 5-6) together with
eq. 13's extra 1/EJ on the tug's inertia; the remaining uniform offset of about 0.4 % is not
explained by anything in the paper. The same rows come from `casadock modes --convention
paper-printed` (and `paper`, `physical` for the other two). Derived from Hamilton's principle,
the tug-end conditions (eq. 5) have the opposite signs: the physical spectrum has two slow
modes in which the tug and debris rock on the probe (`physical` modes 1 and 2), and the
paper's first row (0.32-0.41 rad/s) is an artefact of the sign error. Full derivation, the
FEM and chain validations and the row-by-row discussion: docs/modes.md.

Physical convention, l = 10 m and 5 m: ![Fig. 8](fig8_mode_shapes_l10.png) ![Fig. 9](fig9_mode_shapes_l5.png)

Mid-probe deflection after a 0.1 m half-sine bow released at rest (the paper does not give
its initial condition): ![Fig. 10](fig10_mid_probe_l10.png) ![Fig. 11](fig11_mid_probe_l5.png)

Peak mid-probe acceleration against length (Fig. 12): ![Fig. 12](fig12_mid_probe_acceleration.png)
"""


def _retraction_note(msg: str) -> None:
    """The retraction section's progress line (module-level: the closed loop's workers log through it)."""
    progress.note(f"reproduce: retraction: {msg}")


def retraction_section(out: Path, full: bool = False, log=None, links: int | None = None, plants: int | None = None,
                       intervals: int = 200) -> str:
    """Retraction 10 -> 5 m in 60 s from the damped latched state the long-probe docking ends in
    (beyond the paper): constant rate, the open-loop optimum of rate and torque, and the
    receding-horizon controller on perturbed plants. The main job runs a 5-link probe and 2
    plants; ``full``: 10 links, the rate-only optimum too, and 20 plants on two workers.
    ``links``, ``plants`` and ``intervals`` override these (the controller re-plans every 10
    intervals)."""
    links = links or (10 if full else 5)
    plants = plants or (20 if full else 2)
    sc = presets.paper_long().with_values({"probe.links": links})
    man = Manoeuvre(intervals=intervals)
    torque = ControlProblem(torque=True)
    rows = []
    strategies = [("rate", ControlProblem())] if full else []
    for label, problem in strategies + [("rate and torque", torque)]:
        with progress.stage(f"reproduce: retraction, open-loop optimum of the {label}"):
            study = retract(sc, man, "optimal", "latched", problem, log=log)
        rows.append((label, study.summary()))
    write_retraction_history(study.baseline, out / "retraction_constant.csv", study.frequencies)
    if study.optimal is not None:
        write_retraction_history(study.optimal, out / "retraction_optimal.csv", study.frequencies)
    plots.retraction_figure(study, out / "retraction_latched.png")
    bar = Progress(f"reproduce: retraction, receding-horizon control on {plants} plants")
    try:
        # the controller starts from the open-loop optimum of rate and torque just solved
        # the controller sees the sensors' readings only, through the EKF
        mpc = study_mpc(sc, man, torque, replan_every=10 * man.dt, plants=plants, workers=min(2, plants), log=log, progress=bar,
                        nominal=study.solution if study.optimal is not None else None,
                        estimation=Estimation("ekf"))
    finally:
        bar.close()
    plots.mpc_figure(mpc, out / "retraction_mpc.png")
    plots.estimation_figure(mpc.plants[0].track, out / "retraction_estimation.png")
    m = mpc.summary()
    e = m.estimation_error
    write_text(out / "retraction_summary.json", json.dumps({"open_loop": {label: r.to_json() for label, r in rows}, "mpc": m.to_json()},
                                                            indent=2))
    base = rows[-1][1]
    lines = ["| strategy | E_vib(T) [J] | / constant rate | peak mid-probe acceleration [m/s²] | dissipated [J] |",
             "|---|---|---|---|---|",
             f"| constant rate | {base.constant_rate_final_vibration_energy_J:.3g} | 1 | "
             f"{base.constant_rate_peak_mid_acceleration_m_s2:.3g} | {base.constant_rate_dissipated_energy_J:.3g} |"]
    for label, r in rows:
        if r.final_vibration_energy_J is None:
            lines.append(f"| optimal ({label}) | IPOPT: {r.status} | - | - | - |")
            continue
        lines.append(f"| optimal ({label}), open loop | {r.final_vibration_energy_J:.3g} | "
                     f"{r.optimisation.ratio_to_constant_rate:.3f} | {r.peak_mid_acceleration_m_s2:.3g} | "
                     f"{r.dissipated_energy_J:.3g} |")
    lines.append(f"| receding horizon, {m.plants} perturbed plants | {m.final_vibration_energy_J:.3g} (mean) | "
                 f"{m.mpc_ratio_mean:.3f} ± {m.mpc_ratio_std:.3f} | {m.peak_mid_acceleration_m_s2:.3g} (constant rate on "
                 f"the same plants: {m.constant_rate_peak_mid_acceleration_m_s2:.3g}) | "
                 f"{m.dissipated_energy_J:.3g} |")
    lines.append(f"| the open-loop optimum flown blind on the same plants | | {m.blind_ratio_mean:.3f} ± "
                 f"{m.blind_ratio_std:.3f} | | |")
    table = "\n".join(lines)
    scope = ("" if full else " This is the main job's quick version (5 links, 2 plants); `casadock reproduce "
             "--full` runs 10 links, the rate-only optimum and 20 plants.")
    return f"""## Retraction: reeling the latched probe in without it vibrating (beyond the paper)

The paper stops at "the oscillations of the probe should be damped" (Section 4.3). The probe
is reeled in from {man.initial_length:g} m to {man.final_length:g} m in {man.duration:g} s ({links} links;
|dl/dt| <= {man.bounds.rate:g} m/s, |d²l/dt²| <= {man.bounds.acceleration:g} m/s², |d³l/dt³| <= {man.bounds.jerk:g} m/s³;
the tug's attitude torque |τ| <= {man.bounds.torque:g} N m, slewing <= {man.bounds.torque_rate:g} N m/s), from
the state the long-probe docking latches in, with the structure's damping of
{RETRACTION_DAMPING_RATIO:.0%} of critical in every elastic mode (docs/retraction.md). Every energy is
measured by simulating the profile (CVODES, tolerance {TOLERANCE:g}).{scope}

{table}

The receding-horizon controller re-plans every {m.replan_every_s:g} s from the plant's state on
the nominal model, predicted over the {m.delay_s:g} s computation delay after which its plan takes over, over a {m.horizon_s:g} s window that ends on the nominal plan's drive state; each
plant has its own EJ (±10 %), debris inertia (±20 %) and docking (initial offset σ = 5 cm).
Each re-plan runs at most {m.replan_iterations} IPOPT iterations, so the result does not depend on
the host; a re-plan that fails, or stops infeasible, keeps the previous plan: {m.kept_plans} of
{m.replans}. Wall time on this host: median {m.solve_s_median:.2f} s, longest {m.solve_s_max:.2f} s
(real-time factor {m.real_time_factor:.2f}).

The controller does not read the plant's state: an extended Kalman filter on its own model
estimates it from the tug's star tracker and gyro, the reel's encoder and the strain gauges at
the probe's root, every {man.dt:g} s, each with its noise and bias ([sensors], docs/retraction.md
"State estimation"). Its estimate of the resolved modes' E_vib is off by {e.rms_J_mean:.3g} J RMS
over the manoeuvre ({e.relative_rms_mean:.1%} of that energy's RMS; worst plant {e.rms_J_max:.3g} J).

Each run's peak mid-probe acceleration is the first instant after its latch: the docking
impact leaves the probe's link modes (10²–10³ rad/s) ringing, and no slow profile reaches
them; the structure's damping removes them within seconds (docs/retraction.md). The plants
dock differently, so their peaks are their own.

Latched start, constant rate and the open-loop optimum: ![retraction, latched](retraction_latched.png)
Closed loop against the blind open-loop optimum, per plant: ![receding horizon](retraction_mpc.png)
Plant 0's E_vib, true and estimated: ![estimation](retraction_estimation.png)
"""


#: the spatial section's starts beside the paper's planar one (docs/design.md, The spatial model)
SPATIAL_STARTS = {"out of the plane (initial.offset_z = 0.5 m)": {"initial.offset_z": 0.5},
                  "nutating debris (axial inertia 600 kg m², spin 20 deg/s)": {"debris.axial_inertia": 600.0,
                                                                              "debris.spin_deg_s": 20.0}}


def spatial_section(out: Path, full: bool = False, links: int | None = None) -> str:
    """The long probe's docking in the spatial model (n = 5, or 10 with ``full``, or ``links``):
    from the paper's start against the planar model, and from two starts out of the plane, with
    the 3-D scene of the first of them; then the retraction from each."""
    from ..simulate.spatial_docking import simulate_spatial_docking
    from . import scene3d

    links = links or (10 if full else 5)
    base = presets.paper_long().with_values({"probe.links": links})
    runs = {}
    for name, values in {"the paper's (planar)": {}, **SPATIAL_STARTS}.items():
        bar = Progress(f"reproduce: spatial docking, {name.split(' (')[0]}")
        try:
            runs[name] = simulate_spatial_docking(base.with_values(values) if values else base, progress=bar)
        finally:
            bar.close()
    planar = simulate_docking(base).summary
    first_3d = next(iter(SPATIAL_STARTS))
    with progress.stage("reproduce: the 3-D scene"):
        scene3d.spatial_scene(runs[first_3d], out / "scene_3d.png")
    write_text(out / "spatial_docking_summary.json",
               json.dumps({n: r.summary.to_json() for n, r in runs.items()}, indent=2))
    def row(name, r):
        t = f" at {r.t_dock_s:.4f} s" if r.t_dock_s is not None else ""
        return (f"| {name} | {r.outcome}{t} | {r.contacts} | {r.peak_tug_angular_acceleration_deg_s2:.2f} "
                f"| {r.peak_tug_roll_acceleration_deg_s2:.3g} | {r.peak_root_torsion_N_m:.3g} |")

    rows = "\n".join(row(n, r.summary) for n, r in runs.items())
    retraction = _spatial_retraction(out, base, runs)
    paper = runs["the paper's (planar)"].summary
    differences = {k: abs(getattr(paper, k) / getattr(planar, k) - 1) for k in
                   ("t_dock_s", "peak_tug_angular_acceleration_deg_s2", "peak_contact_force_N") if getattr(planar, k)}
    contacts = (f"{planar.contacts} contacts in both" if paper.contacts == planar.contacts else
                f"{paper.contacts} contacts against the planar model's {planar.contacts}")
    return f"""## Beyond the paper: docking in three dimensions

The spatial model (`casadock dock --model spatial`; docs/design.md, "The spatial model"): the tug
and the debris free in space with quaternion attitudes, the probe bending in two planes and
twisting at every joint, the nozzle a cone of revolution. The long probe, n = {links}:

| start | outcome | contacts | peak tug angular acceleration [deg/s²] | its roll component [deg/s²] | peak root torsion [N m] |
|---|---|---|---|---|---|
{rows}

From the paper's planar start the motion stays in the plane and the planar model's docking is
reproduced: {contacts}; relative differences {', '.join(f'{k} {v:.1e}' for k, v in differences.items())}
at the default tolerance (1e-10): integration error, which shrinks with the tolerance (at n = 10
and a tolerance of 1e-12, to 2e-9 on the docking time and 2e-8 on the peak:
tests/test_spatial_docking.py). Summaries in `spatial_docking_summary.json`.

The start out of the plane, at its first contact and docked (the tip's path in red):

![the 3-D scene](scene_3d.png)

{retraction}"""


def _spatial_retraction(out: Path, base, runs: dict) -> str:
    """The spatial retraction from each spatial docking of ``runs`` (latched), constant rate
    10 -> 5 m in 60 s: E_vib by family at the start and the end; the figure of the nutating one."""
    from ..studies.spatial_retraction import retract_spatial
    from .plots import spatial_retraction_figure

    studies = {}
    for name, docking in runs.items():
        values = SPATIAL_STARTS.get(name, {})
        with progress.stage(f"reproduce: spatial retraction, {name.split(' (')[0]}"):
            studies[name] = retract_spatial(base.with_values(values) if values else base, docking=docking)
    last = list(studies)[-1]
    spatial_retraction_figure(studies[last], out / "retraction_spatial.png")
    summaries = {n: s.summary() for n, s in studies.items()}
    write_text(out / "spatial_retraction_summary.json",
               json.dumps({n: s.to_json() for n, s in summaries.items()}, indent=2))

    def split(e):
        return f"{e.bending_y:.3g} / {e.bending_z:.3g} / {e.torsion:.3g}"

    rows = "\n".join(f"| {n} | {s.initial_vibration_energy_J:.4g} | {split(s.initial_vibration_energy_by_family_J)} "
                     f"| {s.final_vibration_energy_J:.4g} | {split(s.final_vibration_energy_by_family_J)} "
                     f"| {s.peak_mid_acceleration_m_s2:.4g} |" for n, s in summaries.items())
    shown = last.split(" (")[0]
    return f"""### The retraction in three dimensions

Each docking above latched and reeled in at the constant rate, 10 -> 5 m in 60 s
(`casadock retract --model spatial --strategy constant`; docs/spatial_retraction.md). E_vib by
family is bending about y / bending about z (the planar model's plane) / torsion [J], through the
frozen chain's modes (a linear split: the families sum close to E_vib, not exactly to it):

| start | E_vib(0) [J] | by family | E_vib(T) [J] | by family | peak mid-probe acceleration [m/s²] |
|---|---|---|---|---|---|
{rows}

Summaries in `spatial_retraction_summary.json`; the {shown}:

![spatial retraction](retraction_spatial.png)
"""


SECTIONS = (docking_section, modes_section, retraction_section, spatial_section)

#: the report's reading guide: the terms its tables use
HOW_TO_READ = """**How to read this report.** Each section puts casadock's figures beside the paper's where the
paper has them, then says where and why they differ. Terms:

- *peak α*: the largest tug angular acceleration over the whole docking; *first-phase 20 Hz
  peak*: its largest value after a 20 Hz low-pass filter within 0.2 s of the first contact, the
  figure that converges with the number of links (docs/docking.md).
- *paper-printed convention*: the boundary problem with the paper's equations as printed (eqs.
  5-6, and eq. 13's extra 1/EJ), which reproduces its Table 2; *physical*: as derived from
  Hamilton's principle (docs/modes.md).
- *E_vib(T) / constant rate*: the probe's vibration energy at the end of the retraction, over
  that of the constant-rate retraction of the same duration: below 1 is better.
- *latched start*: the retraction starts from the state the docking simulation ends in; *mode
  start*: from a pure first elastic mode of 1 J.
- *blind open-loop optimum*: the rate and torque profile optimised on the nominal model, flown
  unchanged on perturbed plants, against the receding-horizon controller that re-plans.

"""


def reproduce(out: Path, full: bool = False) -> Path:
    """Run every section into ``out`` and write ``out/report.md``; returns its path. ``full``
    runs the long studies (retraction_section)."""
    out.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    parts = []
    for section in SECTIONS:
        with progress.stage(f"reproduce: {section.__name__.removesuffix('_section')} section"):
            if section is retraction_section:  # IPOPT's stages: its longest work, a line each
                parts.append(section(out, full=full, log=_retraction_note))
            else:
                parts.append(section(out, full=full) if section is not modes_section else section(out))
    report = out / "report.md"
    write_text(report, "# casadock: the paper's results, reproduced\n\n"
                      "Aslanov & Yudintsev, *Docking of a space tug with upper stage debris object using "
                      "deployable flexible beam*. Regenerated by `casadock reproduce --out DIR"
                      f"{' --full' if full else ''}` "
                      f"in {time.perf_counter() - t0:.0f} s.\n\n" + HOW_TO_READ + "\n".join(parts))
    progress.summary(write=True)  # the command names the report where it lands (its --out, not the staging)
    return report
