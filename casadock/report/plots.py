"""Figures. Called by the command line and scripts, never by the physics modules."""

from __future__ import annotations

import textwrap
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # files only: no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from ..model import max_offset  # noqa: E402
from ..params.uncertainty import QUANTITIES  # noqa: E402
from ..params.presets import CASES, paper_case, probe_name  # noqa: E402
from ..studies.design import better  # noqa: E402
from . import labels  # noqa: E402


_STYLE = {"long": dict(color="tab:blue", ls="--"), "short": dict(color="tab:red", ls="-")}


def _save(fig, path: Path) -> Path:
    """Lay out, write (PNG, 130 dpi) and close a figure."""
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)
    return path


def _title(ax, text: str, fontsize: float = 9) -> None:
    """A title wrapped to the axes' width, so that it never runs off the image."""
    fig = ax.figure
    inches = fig.get_figwidth() * ax.get_position().width
    per_line = max(30, int(inches * 72 / (0.55 * fontsize)))  # ~0.55 em per character
    ax.set_title("\n".join(textwrap.wrap(text, per_line, break_on_hyphens=False)), fontsize=fontsize)


def _probe_word(sc) -> str:
    """"long probe" or "short probe" for the paper's probes, else "custom probe" (its length and
    EJ follow in the titles)."""
    name = probe_name(sc)
    return f"{name} probe" if name in CASES else "custom probe"


#: The paper's Fig. 7 (Section 4.2): the long probe's tug angular acceleration stays below
#: 50 deg/s^2 ("less than"), the short probe's reaches 520 deg/s^2.
PAPER_FIG7_DEG_S2 = {"long": ("below", 50.0), "short": ("peak", 520.0)}


def tug_angular_acceleration(results: dict, path: Path) -> Path:
    """Fig. 7: the tug's angular acceleration [deg/s^2] against time, one panel per run (each
    on its own scale), raw and low-pass filtered; the paper's value as reference lines on the
    paper's scenarios only (casadock.params.presets.paper_case)."""
    names = list(results)
    fig, axes = plt.subplots(len(names), 1, figsize=(8, 3.3 * len(names) + 0.4), squeeze=False, sharex=True)
    for ax, name in zip(axes[:, 0], names):
        r = results[name]
        sc, s = r.scenario, r.summary
        style = _STYLE.get(name, {})
        colour = style.get("color", "k")
        ax.plot(r.t, np.degrees(r.tug_angular_acceleration), lw=0.6, alpha=0.55, color=colour,
                label=f"casadock, raw: peak {s.peak_tug_angular_acceleration_deg_s2:.0f} deg/s$^2$")
        ax.plot(r.t, np.degrees(r.tug_angular_acceleration_filtered), lw=1.8, color=colour,
                label=f"casadock, {s.filter_hz:g} Hz low-pass: peak "
                      f"{s.peak_tug_angular_acceleration_filtered_deg_s2:.0f} deg/s$^2$")
        kind, value = PAPER_FIG7_DEG_S2.get(paper_case(sc), (None, None))
        if kind == "below":
            ax.axhspan(-value, value, color="tab:green", alpha=0.12, lw=0,
                       label=f"paper Fig. 7: |α| < {value:g} deg/s$^2$")
            for v in (-value, value):
                ax.axhline(v, color="tab:green", lw=1.0, ls="--")
        elif kind == "peak":
            for k, v in enumerate((-value, value)):
                ax.axhline(v, color="k", lw=1.0, ls="--", label=f"paper Fig. 7: {value:g} deg/s$^2$" if k else None)
        ax.set_ylabel("α$_{tug}$ [deg/s$^2$]")
        where = "" if paper_case(sc) else " (not the paper's scenario)"
        _title(ax, f"{_probe_word(sc)}{where}: l = {sc.probe.length:g} m, {labels.bending_stiffness(sc)}, "
                   f"n = {sc.probe.links}; {s.outcome}" + (f" at {s.t_dock_s:.3f} s" if s.docked else ""),
               fontsize=10)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="best", framealpha=0.85)
    axes[-1, 0].set_xlabel("time [s]")
    paper = all(paper_case(r.scenario) for r in results.values())
    fig.suptitle("Docking: the tug's angular acceleration" + (" (paper Fig. 7)" if paper else "")
                 + ", each run on its own scale", fontsize=11)
    return _save(fig, path)


def docking_loads(results: dict, path: Path) -> Path:
    """The loads of each docking run against time: the nozzle wall's normal force on the tip [N]
    (upper and lower wall) and the bending moment at the probe's root [N m], one column per run,
    each on its own scale."""
    names = list(results)
    fig, axes = plt.subplots(2, len(names), figsize=(5.2 * len(names) + 1.0, 6.2), squeeze=False, sharex="col")
    for k, name in enumerate(names):
        r = results[name]
        sc, s = r.scenario, r.summary
        colour = _STYLE.get(name, {}).get("color", "k")
        force, moment = axes[0, k], axes[1, k]
        for j, (wall, ls) in enumerate((("upper wall", "-"), ("lower wall", ":"))):
            force.plot(r.t, np.asarray(r.contact_force)[:, j], ls, lw=0.8, color=colour, label=wall)
        force.set_ylabel("contact force [N]")
        force.legend(fontsize=8, loc="upper left")
        _title(force, f"{_probe_word(sc)}: l = {sc.probe.length:g} m, {labels.bending_stiffness(sc)}, "
                      f"n = {sc.probe.links}; peak {s.peak_contact_force_N:.0f} N over {s.contacts} contacts")
        moment.plot(r.t, r.root_bending_moment, lw=0.8, color=colour)
        moment.set_ylabel("root bending moment [N m]")
        moment.set_xlabel("time [s]")
        _title(moment, f"root bending moment: peak {s.peak_root_bending_moment_N_m:.0f} N m")
        for ax in (force, moment):
            ax.grid(alpha=0.3)
    fig.suptitle("Docking: the loads on the probe", fontsize=11)
    return _save(fig, path)


def success_probability_map(results: dict, path: Path, bins: tuple[int, int] = (10, 8)) -> Path:
    """Docking success probability over (initial offset [m], debris angular velocity [deg/s]),
    one panel per probe: the fraction of the Monte Carlo samples in each cell that docked
    (the other sampled quantities marginalised), with the cell's sample count. Cells without
    samples are hatched grey; the nozzle's exit radius (+-R_e) and the largest offset that
    starts the tip inside the nozzle are drawn as vertical lines. A spatial batch's offset is the
    radial one, sqrt(offset^2 + offset_z^2): the one that puts a start inside the nozzle."""
    from matplotlib.patches import Rectangle

    names = list(results)
    fig, axes = plt.subplots(1, len(names), figsize=(5.4 * len(names) + 1.4, 5.0), squeeze=False)
    axes = axes[0]
    spatial = any(r.model == "spatial" for r in results.values())
    z = len(QUANTITIES)  # a spatial row's offset_z, after the planar quantities

    def offset(values) -> float:
        return float(np.hypot(values[0], values[z])) if spatial else values[0]

    rows = {n: np.array([(offset(r.values), r.values[5], r.outcome == "docked") for r in results[n].runs],
                        dtype=float) for n in names}
    allrows = np.concatenate(list(rows.values()))
    x_edges = np.linspace(allrows[:, 0].min(), allrows[:, 0].max() + 1e-12, bins[0] + 1)
    y_edges = np.linspace(allrows[:, 1].min(), allrows[:, 1].max() + 1e-12, bins[1] + 1)
    cmap = plt.get_cmap("RdYlGn")
    image = None
    for ax, name in zip(axes, names):
        v = rows[name]
        total, _, _ = np.histogram2d(v[:, 0], v[:, 1], bins=(x_edges, y_edges))
        docked, _, _ = np.histogram2d(v[:, 0], v[:, 1], bins=(x_edges, y_edges), weights=v[:, 2])
        with np.errstate(invalid="ignore", divide="ignore"):
            prob = np.where(total > 0, docked / total, np.nan)
        # empty cells: a hatched grey background shows through the masked (NaN) cells
        ax.add_patch(Rectangle((x_edges[0], y_edges[0]), x_edges[-1] - x_edges[0], y_edges[-1] - y_edges[0],
                               facecolor="0.93", edgecolor="0.6", hatch="///", lw=0, zorder=0))
        image = ax.pcolormesh(x_edges, y_edges, np.ma.masked_invalid(prob.T), vmin=0, vmax=1, cmap=cmap,
                              shading="flat", edgecolors="0.85", linewidth=0.3, zorder=1)
        xc, yc = 0.5 * (x_edges[1:] + x_edges[:-1]), 0.5 * (y_edges[1:] + y_edges[:-1])
        for i, x in enumerate(xc):
            for j, y in enumerate(yc):
                if total[i, j]:
                    r_, g_, b_, _ = cmap(prob[i, j])
                    light = 0.299 * r_ + 0.587 * g_ + 0.114 * b_ > 0.55
                    ax.text(x, y, f"{int(total[i, j])}", ha="center", va="center", fontsize=7, zorder=3,
                            color="black" if light else "white", fontweight="bold")
        sc, s = results[name].scenario, results[name].summary()
        re_ = sc.nozzle.exit_radius
        for sign in (-1, 1):
            ax.axvline(sign * re_, color="k", lw=1.4, ls="--", zorder=2,
                       label=f"nozzle exit radius ±R$_e$ = ±{re_:g} m" if sign > 0 else None)
        clear = max_offset(sc)
        if abs(clear - re_) > 1e-9:
            for sign in (-1, 1):
                ax.axvline(sign * clear, color="k", lw=0.9, ls=":", zorder=2,
                           label=f"largest start offset clear of the wall ±{clear:.3g} m" if sign > 0 else None)
        ax.set_xlim(x_edges[0], x_edges[-1])
        ax.set_ylim(y_edges[0], y_edges[-1])
        lo, hi = s.ci95
        ax.set_title(f"{_probe_word(sc)}: l = {sc.probe.length:g} m, {labels.bending_stiffness(sc)}\n"
                     f"P(docked) = {s.success_probability:.3f} [{lo:.3f}, {hi:.3f}], n = {s.samples}",
                     fontsize=9)
        ax.set_xlabel("initial radial offset of the tip from the nozzle axis, $\\sqrt{y^2 + z^2}$ [m]" if spatial
                      else "initial offset of the tip from the nozzle axis [m]")
        ax.set_ylabel("debris angular velocity [deg/s]")
        ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.13), framealpha=0.9)
    cbar = fig.colorbar(image, ax=list(axes), label="fraction docked (numbers: samples per cell; hatched: none)")
    cbar.ax.tick_params(labelsize=8)
    fig.savefig(path, dpi=130, bbox_inches="tight")
    plt.close(fig)
    return path


def montecarlo_loads(results: dict, path: Path) -> Path:
    """What differs between the probes of a Monte Carlo batch beyond the success map: the
    distribution of each docked run's peak tug angular acceleration [deg/s^2] and peak contact
    force [N], one step histogram per probe on a logarithmic axis."""
    quantities = (("peak_tug_angular_acceleration_deg_s2", "peak tug angular acceleration [deg/s$^2$]"),
                  ("peak_contact_force_N", "peak contact force [N]"))
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    for ax, (key, xlabel) in zip(axes, quantities):
        columns = {name: np.array([getattr(r, key) for r in result.runs if r.outcome == "docked"], dtype=float)
                   for name, result in results.items()}
        positive = np.concatenate([v[v > 0] for v in columns.values()])
        lo, hi = (positive.min(), positive.max()) if positive.size else (1.0, 1.0)
        edges = np.geomspace(lo, hi * (1 + 1e-9), 31) if hi > lo else np.array([0.9 * lo, 1.1 * lo])
        for name, v in columns.items():
            style = _STYLE.get(name, {})
            sc = results[name].scenario
            ax.hist(v[v > 0], bins=edges, histtype="step", lw=1.5, color=style.get("color"),
                    label=f"{_probe_word(sc)} (l = {sc.probe.length:g} m): {len(v)} docked, median "
                          f"{np.median(v) if len(v) else float('nan'):.3g}")
        ax.set_xscale("log")
        ax.set_xlabel(xlabel)
        ax.set_ylabel("docked runs")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle("Monte Carlo: the peak loads of the docked runs", fontsize=11)
    return _save(fig, path)


# --- Modes of the probe with tip bodies (Section 3.2, Figs. 8-12) -----------------------------

def mode_shapes_figure(modes, path: Path, title: str, paper_omega=None) -> Path:
    """Figs. 8-9: elastic mode shapes along the probe, each scaled to a largest |Phi| of 1;
    ``paper_omega``: the paper's Table 2 frequencies at this length, shown in the legend."""
    L = modes.length
    xi = np.linspace(0.0, L, 201)
    shapes = modes.shape(xi)
    fig, ax = plt.subplots(figsize=(7, 4.2))
    for i, (phi, w) in enumerate(zip(shapes, modes.omega), start=1):
        ref = (f" (paper, Table 2: {paper_omega[i - 1]:g})"
               if paper_omega is not None and i <= len(paper_omega) else "")
        ax.plot(xi, phi / np.abs(phi).max(), label=f"mode {i}: $\\omega$ = {w:.4g} rad/s{ref}")
    ax.axhline(0, color="k", lw=0.5)
    ax.set_xlabel("position along the probe $\\xi$ [m] (tug at 0, debris at l)")
    ax.set_ylabel("$\\Phi_i / \\max|\\Phi_i|$ [1]")
    _title(ax, title, fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return _save(fig, path)


def mid_probe_history_figure(t, deflection, path: Path, title: str, period=None) -> Path:
    """Figs. 10-11: deflection of the probe's middle [m] against time [s]; ``period``: the
    first elastic mode's period [s], marked on the time axis. A response of more cycles than
    the panel can show (the 5 m probe's: about 150) is drawn as its envelope (the least and
    largest deflection in each of 300 bins), with a second panel showing the first tenth of
    the span as it is."""
    t, deflection = np.asarray(t), np.asarray(deflection)
    crossings = int(np.count_nonzero(np.diff(np.signbit(deflection - deflection.mean()))))
    dense = crossings > 80  # 40 cycles: more is a solid block at this width
    fig, axes = plt.subplots(2 if dense else 1, 1, figsize=(7, 6.6 if dense else 4.2), squeeze=False)
    ax = axes[0, 0]
    if dense:
        bins = np.array_split(np.arange(len(t)), 300)
        tb = [t[b].mean() for b in bins]
        ax.fill_between(tb, [deflection[b].min() for b in bins], [deflection[b].max() for b in bins],
                        color="C0", alpha=0.45, lw=0, label=f"envelope ({crossings // 2} cycles)")
        ax.legend(fontsize=8, loc="upper right")
        window = t <= t[0] + 0.1 * (t[-1] - t[0])
        zoom = axes[1, 0]
        zoom.plot(t[window], deflection[window], lw=0.9)
        zoom.set_xlabel("time [s] (the first tenth of the span above)")
        zoom.set_ylabel("$\\eta(l/2, t)$ [m]")
        zoom.grid(alpha=0.3)
    else:
        ax.plot(t, deflection, lw=0.9)
    ax.set_xlabel("time [s]")
    if period:
        for k in range(1, int(t[-1] / period + 1e-9) + 1):
            ax.axvline(k * period, color="0.5", lw=0.7, ls=":")
        ax.set_xlabel(f"time [s] (dotted: multiples of the first elastic mode's period 2π/ω$_1$ = {period:.3g} s)")
    ax.set_ylabel("mid-probe deflection $\\eta(l/2, t)$ [m]")
    _title(ax, title, fontsize=9)
    ax.grid(alpha=0.3)
    return _save(fig, path)


def mid_acceleration_vs_length_figure(lengths, peaks, path: Path, title: str) -> Path:
    """Fig. 12: peak acceleration of the probe's middle [m/s^2] against the probe length [m]
    (the paper prints no values for it)."""
    fig, ax = plt.subplots(figsize=(7, 4.2))
    ax.plot(lengths, peaks, "o-", ms=3)
    ax.set_xlabel("probe length l [m]")
    ax.set_ylabel("peak $|\\partial^2\\eta/\\partial t^2|$ at l/2 [m/s$^2$]")
    _title(ax, title, fontsize=9)
    ax.grid(alpha=0.3)
    return _save(fig, path)


def table2_figure(lengths, runs: dict, paper, path: Path) -> Path:
    """Table 2 as a figure: the natural frequencies [rad/s] of modes 1-3 against the probe
    length, the paper's printed values as points, each convention's (``runs``: {name:
    spectra}) as lines; log scale, so that the 0.3-90 rad/s range is legible."""
    fig, ax = plt.subplots(figsize=(7.5, 4.8))
    styles = ("-", "--", ":", "-.")
    for k, (name, spectra) in enumerate(runs.items()):
        L = [s.length for s in spectra]
        for i in range(len(paper)):
            ax.plot(L, [s.omega[i] for s in spectra], styles[k % len(styles)], color=f"C{i}", lw=1.2,
                    label=f"casadock, {name}" if i == 0 else None)
    for i, row in enumerate(paper):
        ax.plot(lengths, row, "o", color=f"C{i}", mfc="white", ms=6, mew=1.4, label=f"paper, Table 2, mode {i + 1}")
    ax.set_yscale("log")
    ax.set_xlabel("probe length l [m]")
    ax.set_ylabel("natural frequency ω [rad/s]")
    _title(ax, "Table 2: natural frequencies of the probe with the tug and debris at its ends "
               "(colour: mode 1, 2, 3; line style: convention)", fontsize=9)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7, loc="center left", bbox_to_anchor=(1.0, 0.5))
    return _save(fig, path)


def retraction_figure(study, path: Path) -> Path:
    """Retraction, constant rate against optimal: length, rate, vibration energy and the
    mid-probe transverse acceleration against time."""
    runs = [("constant rate", study.baseline, dict(color="tab:gray", ls="--"))]
    if study.optimal is not None:
        runs.append(("optimal", study.optimal, dict(color="tab:blue", ls="-")))
    torque = any(np.any(np.asarray(r.torque) != 0) for _, r, _ in runs)
    labels = ["deployed length [m]", "rate dl/dt [m/s]", "vibration energy [J]",
              "mid-probe transverse\nacceleration [m/s$^2$]"] + (["tug torque [N m]"] if torque else [])
    fig, axes = plt.subplots(len(labels), 1, figsize=(8, 2.25 * len(labels)), sharex=True)
    for label, r, style in runs:
        axes[0].plot(r.t, r.length, label=label, **style)
        axes[1].plot(r.t, r.rate, **style)
        axes[2].plot(r.t, r.vibration_energy, label=f"{label}: {r.vibration_energy[-1]:.3g} J at the end", **style)
        axes[3].plot(r.t, r.mid_acceleration, lw=0.7, **style)
        if torque:  # held over each interval: a step
            axes[4].step(r.t, r.torque, where="pre", lw=0.9, **style)
    # the latch leaves the link modes ringing at first: a linear scale would hide the rest
    axes[3].set_yscale("symlog", linthresh=1.0)
    for ax, ylabel in zip(axes, labels):
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3)
    axes[0].legend()
    axes[2].legend()
    axes[-1].set_xlabel("time [s]")
    m = study.manoeuvre
    axes[0].set_title(f"Retraction {m.initial_length:g} -> {m.final_length:g} m in {m.duration:g} s "
                      f"({study.start} start)")
    return _save(fig, path)


def spatial_retraction_figure(study, path: Path) -> Path:
    """A spatial retraction study (casadock.studies.spatial_retraction): the deployed length,
    the vibration energy with its split by family (log scale: torsion and the bend out of the
    plane can be orders below the planar bend), the mid-probe transverse acceleration, and for
    the optimal strategy the constant rate's E_vib beside it and the tug's torque per axis."""
    result = study.result if study.result is not None else study.baseline
    optimal = study.optimal is not None
    fig, axes = plt.subplots(4 if optimal else 3, 1, figsize=(8, 10 if optimal else 7.5), sharex=True)
    axes[0].plot(result.t, result.length, color="tab:gray")
    axes[0].set_ylabel("deployed length [m]")
    axes[1].plot(result.t, result.vibration_energy, color="k", label=f"E_vib: {result.vibration_energy[-1]:.3g} J at the end")
    if optimal:
        base = study.baseline
        axes[1].plot(base.t, base.vibration_energy, color="k", ls="--", lw=0.8,
                     label=f"E_vib at the constant rate: {base.vibration_energy[-1]:.3g} J at the end")
    for k, (name, color) in enumerate((("bending about y", "tab:orange"), ("bending about z", "tab:blue"),
                                       ("torsion", "tab:green"))):
        e = result.family_energy[:, k]
        if np.any(e > 0):  # a family at rest has nothing to draw on a log scale
            axes[1].plot(result.family_t, e, color=color, label=f"{name}: {e[-1]:.3g} J")
    axes[1].set_yscale("log")
    axes[1].set_ylabel("vibration energy [J]")
    axes[1].legend(fontsize=8)
    axes[2].plot(result.t, result.mid_acceleration, lw=0.7, color="tab:blue")
    axes[2].set_yscale("symlog", linthresh=1.0)
    axes[2].set_ylabel("mid-probe transverse\nacceleration [m/s$^2$]")
    if optimal:
        for k, (axis, color) in enumerate((("x (roll)", "tab:green"), ("y", "tab:orange"), ("z", "tab:blue"))):
            axes[3].step(result.t, result.torque[:, k], where="pre", color=color, label=f"about {axis}")
        axes[3].set_ylabel("tug torque [N m]")
        axes[3].legend(fontsize=8)
    for ax in axes:
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("time [s]")
    what = "constant rate" if not optimal else "optimal" + (" rate and torque" if np.any(result.torque) else " rate")
    _title(axes[0], f"Spatial retraction {result.length[0]:g} -> {result.length[-1]:.3g} m in {result.t[-1]:g} s, "
           f"{what}, latched start")
    return _save(fig, path)


def mpc_figure(study, path: Path) -> Path:
    """E_vib(T) / constant rate per plant: the nominal open-loop optimum flown blind against the
    receding-horizon controller, and each plant's longest re-plan against the budget."""
    plants = study.plants
    x = np.arange(len(plants))
    fig, (ax, bx) = plt.subplots(2, 1, figsize=(8, 6.5), sharex=True, gridspec_kw={"height_ratios": (2, 1)})
    ax.bar(x - 0.2, [p.blind_ratio for p in plants], 0.4, color="tab:gray", label="open-loop optimum, blind")
    ax.bar(x + 0.2, [p.mpc_ratio for p in plants], 0.4, color="tab:blue", label="receding horizon")
    ax.axhline(1.0, color="k", lw=0.8, ls=":")
    ax.set_yscale("log")
    ax.set_ylabel("E_vib(T) / constant rate")
    ax.legend(loc="upper right")
    ax.grid(alpha=0.3, axis="y")
    window = study.manoeuvre.duration if study.horizon is None else study.horizon
    ax.set_title(f"Retraction under model error: {len(plants)} plants, re-planning every {study.replan_every:g} s "
                 f"over a {window:g} s window", fontsize=10)
    bx.bar(x, [max(p.solve_s) if p.solve_s else 0.0 for p in plants], 0.5, color="tab:orange",
           label="longest re-plan")
    bx.axhline(study.replan_every, color="tab:red", ls="--", label="re-plan period")
    bx.set_ylabel("re-plan [s]")
    bx.set_xlabel("plant")
    bx.set_xticks(x)
    bx.legend(loc="lower right", fontsize=8)
    bx.grid(alpha=0.3, axis="y")
    return _save(fig, path)


def estimation_figure(track, path: Path, plant: int = 0) -> Path:
    """One plant's E_vib against time: the plant's whole state, its resolved modes (what the
    controller plans from) and the EKF's estimate of them (casadock.studies.mpc.Track)."""
    fig, ax = plt.subplots(figsize=(8, 4.2))
    ax.plot(track.t, track.true_J, color="tab:gray", lw=0.8, label="true, whole state (link modes too)")
    ax.plot(track.t, track.true_slow_J, color="k", lw=1.4, label="true, resolved modes")
    ax.plot(track.t, track.estimated_J, color="tab:orange", lw=1.2, ls="--", label="estimated (EKF)")
    ax.set_yscale("log")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("E_vib [J]")
    ax.set_title(f"Plant {plant} under the receding-horizon controller: E_vib estimated from the sensors",
                 fontsize=10)
    ax.legend(loc="upper right", fontsize=8)
    ax.grid(alpha=0.3)
    return _save(fig, path)


def sweep_figure(axes, rows: list[dict], result: str, unit: str, path: Path) -> Path:
    """A trade study's figure: ``result`` [unit] against the first swept input, one line per
    combination of the others (``axes``: casadock.studies.sweep.Axis; ``rows``: the points'
    flat {"inputs": {...}, "results": {...}}); a point whose run failed is left out."""
    x_axis, others = axes[0], axes[1:]
    groups: dict[tuple, list] = {}
    for row in rows:
        key = tuple(row["inputs"][a.name] for a in others)
        value = row["results"].get(result)
        if isinstance(value, (int, float)) and not isinstance(value, bool):
            groups.setdefault(key, []).append((row["inputs"][x_axis.name], float(value)))
    fig, ax = plt.subplots(figsize=(7.5, 4.6))
    for key, points in groups.items():
        xs, ys = zip(*sorted(points))
        label = ", ".join(f"{a.name} = {v:g}{'' if a.unit == '1' else ' ' + a.unit}" for a, v in zip(others, key))
        ax.plot(xs, ys, "o-", ms=4, label=label or None)
    values = [y for points in groups.values() for _, y in points]
    if values and min(values) > 0 and max(values) > 30 * min(values):
        ax.set_yscale("log")  # results over decades: each line legible
    x_unit = "" if x_axis.unit == "1" else f" [{x_axis.unit}]"
    ax.set_xlabel(f"{x_axis.name}{x_unit}")
    ax.set_ylabel(f"{result}" + ("" if unit == "1" else f" [{unit}]"))
    _title(ax, f"{result} against {x_axis.name} ({len(rows)} points)", fontsize=10)
    ax.grid(alpha=0.3)
    if others:
        ax.legend(fontsize=8)
    return _save(fig, path)


def design_figure(rows: list[dict], best: list[dict], path: Path) -> Path:
    """The design study's figure (casadock design): each member's peak bending stress along the
    probe (as the moment on the uniform probe's section) against its filtered peak tug angular
    acceleration of the first contact phase, coloured by its first elastic frequency
    at half the length, the Pareto front joined, the uniform probe ringed, and the best member
    of each objective with its gain over the uniform probe in the caption. ``rows``: the
    members' {"name", "kind", "pareto", "results"}; a member that failed or did not dock is left out."""
    x_key, y_key, c_key = ("peak_first_phase_filtered_deg_s2", "peak_stress_as_uniform_moment_N_m",
                           "first_frequency_half_length_Hz")
    shown = [r for r in rows if "failure" not in r["results"] and r["results"]["docked"]]
    fig, ax = plt.subplots(figsize=(8.5, 7.2))
    if shown:
        xs = np.array([r["results"][x_key] for r in shown])
        ys = np.array([r["results"][y_key] for r in shown])
        cs = np.array([r["results"][c_key] for r in shown])
        markers = {"uniform": "*", "taper": "o", "step": "s"}
        for kind, marker in markers.items():
            pick = [i for i, r in enumerate(shown) if r["kind"] == kind]
            if pick:
                sc = ax.scatter(xs[pick], ys[pick], c=cs[pick], cmap="viridis", vmin=cs.min(), vmax=cs.max(),
                                marker=marker, s=160 if kind == "uniform" else 60, edgecolors="k", linewidths=0.6,
                                label={"uniform": "uniform (reference)", "taper": "linear taper of EJ",
                                       "step": "two sections (a step)"}[kind], zorder=3)
        fig.colorbar(sc, ax=ax, label="first elastic frequency at half the length [Hz]")
        front = sorted((r["results"][x_key], r["results"][y_key]) for r in shown if r["pareto"])
        if front:
            fx, fy = zip(*front)
            ax.plot(fx, fy, "-", color="tab:red", lw=1.2, zorder=2, label="Pareto front")
        for r, x, y in zip(shown, xs, ys):
            ax.annotate(r["name"], (x, y), textcoords="offset points", xytext=(5, 4), fontsize=7)
        ax.legend(fontsize=8, loc="best")
        ax.margins(0.12)  # room for the names
    hz = shown[0]["results"]["docking"]["filter_hz"] if shown else None
    ax.set_xlabel("peak tug angular acceleration of the first contact phase"
                  + (f", {hz:g} Hz low-pass" if hz else ", low-pass") + " [deg/s^2]")
    ax.set_ylabel("peak bending stress along the probe,\nas the moment on the uniform probe's section [N m]")
    ax.grid(alpha=0.3)
    lines = [f"best {b['words']}: {b['best']}" + ("" if b["gain_over_uniform_percent"] is None
                                                   else f", {better(b['gain_over_uniform_percent'])} than uniform")
             for b in best]
    _title(ax, f"Profiles of one mass and length ({len(rows)} members): stress against tug acceleration "
           "at docking", fontsize=10)
    fig.text(0.01, 0.01, "\n".join(lines), fontsize=7.5, va="bottom")
    fig.tight_layout(rect=(0, 0.025 * len(lines) + 0.01, 1, 1))
    fig.savefig(path, dpi=130)
    plt.close(fig)
    return path
