"""Figures. Called by the command line and scripts, never by the physics modules."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # files only: no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .signals import low_pass  # noqa: E402

_STYLE = {"long": dict(color="tab:blue", ls="--"), "short": dict(color="tab:red", ls="-")}


def tug_angular_acceleration(results: dict, path: Path) -> Path:
    """Fig. 7: the tug's angular acceleration [deg/s^2] against time, one line per probe."""
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for name, r in results.items():
        sc, s = r.scenario, r.summary
        style = _STYLE.get(name, {})
        label = (f"{name}: l = {sc.probe.length:g} m, EJ = {sc.probe.bending_stiffness:g} N m$^2$, "
                 f"peak {s['peak_tug_angular_acceleration_deg_s2']:.0f} deg/s$^2$")
        ax.plot(r.t, np.degrees(r.tug_angular_acceleration), lw=0.6, alpha=0.55, label=label, **style)
        dt = r.t[1] - r.t[0]
        ax.plot(r.t, np.degrees(low_pass(r.tug_angular_acceleration, dt, s["filter_hz"])), lw=1.8,
                color=style.get("color"),
                label=f"{name}, {s['filter_hz']:g} Hz low-pass: peak {s['peak_tug_angular_acceleration_filtered_deg_s2']:.0f}")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("tug angular acceleration [deg/s$^2$]")
    ax.set_title("Docking: tug angular acceleration (paper Fig. 7)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)
    return path
