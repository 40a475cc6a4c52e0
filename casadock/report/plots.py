"""Figures. Called by the command line and scripts, never by the physics modules."""

from __future__ import annotations

import textwrap
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # files only: no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from ..model import max_offset  # noqa: E402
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


#: The paper's Fig. 7 (Section 4.2): the long probe's tug angular acceleration stays below
#: 50 deg/s^2 ("less than"), the short probe's reaches 520 deg/s^2.
PAPER_FIG7_DEG_S2 = {"long": ("below", 50.0), "short": ("peak", 520.0)}


def tug_angular_acceleration(results: dict, path: Path) -> Path:
    """Fig. 7: the tug's angular acceleration [deg/s^2] against time, one panel per probe (each
    on its own scale), raw and low-pass filtered, with the paper's value as reference lines."""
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
        kind, value = PAPER_FIG7_DEG_S2.get(name, (None, None))
        if kind == "below":
            ax.axhspan(-value, value, color="tab:green", alpha=0.12, lw=0,
                       label=f"paper Fig. 7: |α| < {value:g} deg/s$^2$")
            for v in (-value, value):
                ax.axhline(v, color="tab:green", lw=1.0, ls="--")
        elif kind == "peak":
            for k, v in enumerate((-value, value)):
                ax.axhline(v, color="k", lw=1.0, ls="--", label=f"paper Fig. 7: {value:g} deg/s$^2$" if k else None)
        ax.set_ylabel("α$_{tug}$ [deg/s$^2$]")
        _title(ax, f"{name} probe: l = {sc.probe.length:g} m, {labels.bending_stiffness(sc)}, "
                   f"n = {sc.probe.links}; {s.outcome}" + (f" at {s.t_dock_s:.3f} s" if s.docked else ""),
               fontsize=10)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="best", framealpha=0.85)
    axes[-1, 0].set_xlabel("time [s]")
    fig.suptitle("Docking: the tug's angular acceleration (paper Fig. 7), each probe on its own scale", fontsize=11)
    return _save(fig, path)


def success_probability_map(results: dict, path: Path, bins: tuple[int, int] = (10, 8)) -> Path:
    """Docking success probability over (initial offset [m], debris angular velocity [deg/s]),
    one panel per probe: the fraction of the Monte Carlo samples in each cell that docked
    (the other sampled quantities marginalised), with the cell's sample count. Cells without
    samples are hatched grey; the nozzle's exit radius (+-R_e) and the largest offset that
    starts the tip inside the nozzle are drawn as vertical lines."""
    from matplotlib.patches import Rectangle

    names = list(results)
    fig, axes = plt.subplots(1, len(names), figsize=(5.4 * len(names) + 1.4, 5.0), squeeze=False)
    axes = axes[0]
    rows = {n: np.array([(r.values[0], r.values[5], r.outcome == "docked") for r in results[n].runs], dtype=float)
            for n in names}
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
        ax.set_title(f"{name}: l = {sc.probe.length:g} m, {labels.bending_stiffness(sc)}\n"
                     f"P(docked) = {s.success_probability:.3f} [{lo:.3f}, {hi:.3f}], n = {s.samples}",
                     fontsize=9)
        ax.set_xlabel("initial offset of the tip from the nozzle axis [m]")
        ax.set_ylabel("debris angular velocity [deg/s]")
        ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.13), framealpha=0.9)
    cbar = fig.colorbar(image, ax=list(axes), label="fraction docked (numbers: samples per cell; hatched: none)")
    cbar.ax.tick_params(labelsize=8)
    fig.savefig(path, dpi=130, bbox_inches="tight")
    plt.close(fig)
    return path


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
    first elastic mode's period [s], marked on the time axis."""
    fig, ax = plt.subplots(figsize=(7, 4.2))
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
    fig, axes = plt.subplots(4, 1, figsize=(8, 9), sharex=True)
    for label, r, style in runs:
        axes[0].plot(r.t, r.length, label=label, **style)
        axes[1].plot(r.t, r.rate, **style)
        axes[2].plot(r.t, r.vibration_energy, label=f"{label}: {r.vibration_energy[-1]:.3g} J at the end", **style)
        axes[3].plot(r.t, r.mid_acceleration, lw=0.7, **style)
    # the latch leaves the link modes ringing at first: a linear scale would hide the rest
    axes[3].set_yscale("symlog", linthresh=1.0)
    for ax, ylabel in zip(axes, ("deployed length [m]", "rate dl/dt [m/s]", "vibration energy [J]",
                                 "mid-probe transverse\nacceleration [m/s$^2$]")):
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3)
    axes[0].legend()
    axes[2].legend()
    axes[-1].set_xlabel("time [s]")
    m = study.manoeuvre
    axes[0].set_title(f"Retraction {m.initial_length:g} -> {m.final_length:g} m in {m.duration:g} s "
                      f"({study.start} start)")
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
