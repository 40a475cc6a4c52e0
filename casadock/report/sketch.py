"""Pictures of the mechanism: a labelled sketch of the system, probe-shape snapshots of a
docking run in the debris frame, and an animated GIF of the run.

Geometry (as the model's, casadock.model): the tug's centre at (x_tug, y_tug), its axis
along e(theta_tug); the probe root ``tug.probe_offset`` ahead of it on that axis, then n
links of h = l/n along e(phi_i); the debris centre at (x_debris, y_debris), its nozzle axis
e(theta_debris) pointing out of the nozzle. In the debris frame a point is (s, zeta): s along
the nozzle axis from the debris centre, zeta along e(theta_debris + 90 deg); the cone's wall
runs from the throat plane (s = d_t, radius R_t) to the exit plane (s = d_e, radius R_e).
The bodies' outlines (tug box, debris tank) are schematic: the model knows only their mass
and inertia.
"""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # files only: no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Arc, FancyArrowPatch, Polygon  # noqa: E402

from ..params import Scenario  # noqa: E402
from . import labels  # noqa: E402

_TUG = "tab:blue"
_PROBE = "tab:orange"
_DEBRIS = "0.35"
_NOZZLE = "tab:red"


def _e(angle):
    angle = np.asarray(angle, dtype=float)
    return np.stack([np.cos(angle), np.sin(angle)], axis=-1)


# ---------------------------------------------------------------------------------------
# Geometry from a docking result


def _q(result, rows=None) -> tuple[np.ndarray, dict]:
    nq = len(result.coordinates)
    q = result.x[:, :nq] if rows is None else result.x[rows, :nq]
    return q, {name: i for i, name in enumerate(result.coordinates)}


def probe_points(result, rows=None) -> np.ndarray:
    """(k, n+1, 2) inertial positions [m] of the probe's root and joints (the last: the tip)
    at the output points ``rows`` (default: all)."""
    q, ix = _q(result, rows)
    sc = result.scenario
    n = sc.probe.links
    h = sc.probe.length / n
    root = q[:, [ix["x_tug"], ix["y_tug"]]] + sc.tug.probe_offset * _e(q[:, ix["theta_tug"]])
    steps = h * _e(q[:, [ix[f"phi_{i}"] for i in range(1, n + 1)]])  # (k, n, 2)
    return np.concatenate([root[:, None, :], root[:, None, :] + np.cumsum(steps, axis=1)], axis=1)


def debris_frame(result, rows, points: np.ndarray) -> np.ndarray:
    """Inertial points (k, m, 2) at output points ``rows`` -> (s, zeta) in the debris frame."""
    q, ix = _q(result, rows)
    centre = q[:, [ix["x_debris"], ix["y_debris"]]][:, None, :]
    th = q[:, ix["theta_debris"]][:, None]
    d = points - centre
    axis, lateral = _e(th), _e(th + math.pi / 2)
    return np.stack([(d * axis).sum(-1), (d * lateral).sum(-1)], axis=-1)


def _rows(result, count: int) -> np.ndarray:
    """``count`` output points evenly spread in time over the run, the first and the last included."""
    times = np.linspace(result.t[0], result.t[-1], max(2, count))
    return np.unique(np.clip(np.searchsorted(result.t, times), 0, result.t.size - 1))


# ---------------------------------------------------------------------------------------
# Outlines in the debris frame (s, zeta)


def nozzle_outline(scenario: Scenario) -> tuple[np.ndarray, np.ndarray]:
    """The cone's two walls, each (2, 2): (s, zeta) at the throat and at the exit plane."""
    nz = scenario.nozzle
    upper = np.array([[nz.throat_distance, nz.throat_radius], [nz.exit_distance, nz.exit_radius]])
    return upper, upper * [1, -1]


def _tank(scenario: Scenario) -> np.ndarray:
    """A schematic outline of the debris body (s, zeta): a tank behind the throat."""
    nz = scenario.nozzle
    radius = max(1.4 * nz.exit_radius, 1.0)
    back = -max(2.0 * nz.exit_distance, 3.0)
    front = nz.throat_distance
    return np.array([[front, nz.throat_radius], [front, radius], [back, radius], [back, -radius],
                     [front, -radius], [front, -nz.throat_radius]])


def _tug_box(scenario: Scenario) -> np.ndarray:
    """A schematic tug outline in its own frame (along its axis, across): ahead of the root."""
    half = max(0.5, 0.06 * scenario.probe.length)
    a = scenario.tug.probe_offset
    return np.array([[-1.6 * half, -half], [max(a, 0.3 * half), -half], [max(a, 0.3 * half), half],
                     [-1.6 * half, half]])


def _place(local: np.ndarray, origin, angle: float) -> np.ndarray:
    """Local (along, across) outline -> inertial, for a body at ``origin`` turned by ``angle``."""
    ax, lat = _e(angle), _e(angle + math.pi / 2)
    return np.asarray(origin) + local[:, :1] * ax + local[:, 1:] * lat


def _debris_inertial(scenario: Scenario, centre, angle: float):
    """Tank polygon and the two nozzle walls in the inertial frame."""
    upper, lower = nozzle_outline(scenario)
    return (_place(_tank(scenario), centre, angle), _place(upper, centre, angle), _place(lower, centre, angle))


# ---------------------------------------------------------------------------------------
# The labelled sketch


def _dimension(ax, p0, p1, text, offset=(0, 0), color="k", fontsize=9, **kw):
    ax.annotate("", xy=p1, xytext=p0, arrowprops=dict(arrowstyle="<->", color=color, lw=0.9, shrinkA=0, shrinkB=0))
    mid = (np.asarray(p0) + np.asarray(p1)) / 2 + np.asarray(offset)
    ax.text(*mid, text, color=color, fontsize=fontsize, ha="center", va="center", **kw)


def _angle(ax, centre, start_deg, end_deg, radius, text, color, text_radius=None, fontsize=10, at_deg=None,
           va="center"):
    lo, hi = sorted((start_deg, end_deg))
    ax.add_patch(Arc(centre, 2 * radius, 2 * radius, theta1=lo, theta2=hi, color=color, lw=1.0))
    mid = math.radians((start_deg + end_deg) / 2 if at_deg is None else at_deg)
    r = text_radius or 1.25 * radius
    ax.text(centre[0] + r * math.cos(mid), centre[1] + r * math.sin(mid), text, color=color,
            fontsize=fontsize, ha="left", va=va)


def _spring(ax, centre, size, color):
    """A small torsion-spring symbol (a spiral) at a joint."""
    t = np.linspace(0, 3.2 * np.pi, 60)
    r = size * (0.25 + 0.75 * t / t[-1])
    ax.plot(centre[0] + r * np.cos(t), centre[1] + r * np.sin(t), color=color, lw=0.7)


def system_sketch(scenario: Scenario, path: Path, tilt_deg: float = -10.0, bend_deg: tuple = (5.0, 19.0)) -> Path:
    """The system at the start of docking, labelled: the tug with its axis and theta_tug, the
    n-link probe with its link angles phi_i and joint springs EJ/h, the debris with its
    nozzle cone between the throat (R_t) and exit (R_e) planes, the offset y0, V0 and omega0.

    Lengths are the scenario's, to scale; the angles are illustrative: the tug is drawn
    turned by ``tilt_deg`` (unless the scenario gives it an attitude) and the links at angles
    from ``bend_deg[0]`` (root) to ``bend_deg[1]`` (tip), so that theta_tug and phi_i can be
    seen, with the tip where the scenario starts it: on the exit plane at offset y0.
    """
    sc = scenario
    n, l, a = sc.probe.links, sc.probe.length, sc.tug.probe_offset
    h = l / n
    nz, ini = sc.nozzle, sc.initial
    theta_d = math.pi + math.radians(ini.debris_attitude_deg)
    theta_t = math.radians(ini.tug_attitude_deg if ini.tug_attitude_deg else tilt_deg)
    axis_d, lat_d = _e(theta_d), _e(theta_d + math.pi / 2)
    centre_d = np.zeros(2)
    tip = nz.exit_distance * axis_d - ini.offset * lat_d
    x = (np.arange(n) + 0.5) / n
    phi = np.radians(bend_deg[0] + (bend_deg[1] - bend_deg[0]) * x)
    joints_rel = np.concatenate([np.zeros((1, 2)), np.cumsum(h * _e(phi), axis=0)])
    root = tip - joints_rel[-1]
    joints = root + joints_rel
    tug_c = root - a * _e(theta_t)

    fig, ax = plt.subplots(figsize=(14, 6.0))
    # debris
    tank, upper, lower = _debris_inertial(sc, centre_d, theta_d)
    ax.add_patch(Polygon(tank, closed=False, fill=False, ec=_DEBRIS, lw=1.5))
    ax.add_patch(Polygon(np.vstack([upper, lower[::-1]]), closed=True, fc=_NOZZLE, alpha=0.08, ec="none"))
    for wall in (upper, lower):
        ax.plot(*wall.T, color=_NOZZLE, lw=2.2, solid_capstyle="round")
    for dist, radius, name in ((nz.exit_distance, nz.exit_radius, "exit plane"),
                               (nz.throat_distance, nz.throat_radius, "throat plane")):
        ends = np.array([dist * axis_d + 1.35 * radius * lat_d, dist * axis_d - 1.35 * radius * lat_d])
        ax.plot(*ends.T, color=_NOZZLE, lw=0.8, ls=":")
        top = ends[0] if ends[0][1] > ends[1][1] else ends[1]
        ax.text(top[0], top[1] + 0.08, name, color=_NOZZLE, fontsize=8,
                ha="right" if name == "exit plane" else "left", va="bottom")
    far = -0.5 * nz.exit_distance * axis_d
    ax.plot(*np.array([far, (nz.exit_distance + 1.0) * axis_d]).T, color=_DEBRIS, lw=0.7, ls="-.")
    # R_e, R_t
    _dimension(ax, nz.exit_distance * axis_d, nz.exit_distance * axis_d + nz.exit_radius * lat_d,
               "$R_e$", offset=(-0.25, 0), color=_NOZZLE)
    _dimension(ax, nz.throat_distance * axis_d, nz.throat_distance * axis_d + nz.throat_radius * lat_d,
               "$R_t$", offset=(0.22, 0.02), color=_NOZZLE)
    # d_e, d_t below the nozzle
    tank_r = max(1.4 * nz.exit_radius, 1.0)
    below = (tank_r + 0.35) * lat_d
    _dimension(ax, centre_d + below, nz.exit_distance * axis_d + below, "$d_e$", offset=0.2 * lat_d)
    _dimension(ax, centre_d + 0.6 * below, nz.throat_distance * axis_d + 0.6 * below, "$d_t$",
               offset=-0.15 * lat_d)
    ax.plot(*centre_d, "k+", ms=10)
    ax.text(centre_d[0] + 0.15, centre_d[1] + 0.15, "debris centre\n($x_{debris}, y_{debris}$)",
            fontsize=8, ha="left", va="bottom")
    # debris axes s, zeta and omega0
    ax.add_patch(FancyArrowPatch(centre_d, centre_d + 0.7 * nz.throat_distance * axis_d, arrowstyle="-|>",
                                 mutation_scale=12, color="k", lw=0.9))
    ax.text(*(centre_d + 0.35 * nz.throat_distance * axis_d + 0.2 * lat_d), "$s$", fontsize=10, ha="center",
            va="center")
    ax.add_patch(FancyArrowPatch(centre_d, centre_d + 1.0 * lat_d, arrowstyle="-|>", mutation_scale=12,
                                 color="k", lw=0.9))
    ax.text(*(centre_d + 1.12 * lat_d + [0.08, 0]), "$\\zeta$", fontsize=10, va="center")
    w0 = sc.debris.angular_velocity_deg_s
    rr = 1.1 * max(1.4 * nz.exit_radius, 1.0) + 0.25
    start, end = (-35, 35) if w0 >= 0 else (35, -35)
    p_start = centre_d + rr * _e(math.radians(start))
    p_end = centre_d + rr * _e(math.radians(end))
    ax.add_patch(FancyArrowPatch(p_start, p_end, connectionstyle=f"arc3,rad={0.3 if w0 >= 0 else -0.3}",
                                 arrowstyle="-|>", mutation_scale=14, color="tab:purple", lw=1.4))
    ax.text(rr + 0.2, 0.0, f"$\\omega_0$ = {w0:g} deg/s\n$\\theta_{{debris}}$: angle of $s$",
            color="tab:purple", fontsize=9, va="center")
    label_at = centre_d - 0.75 * max(2.0 * nz.exit_distance, 3.0) * axis_d + 0.65 * tank_r * lat_d
    ax.text(*label_at, f"debris (schematic)\nm$_2$ = {sc.debris.mass:g} kg\nJ$_2$ = {sc.debris.inertia:g} kg m$^2$",
            fontsize=8, ha="center", va="center", color=_DEBRIS)
    # y0 on the exit plane
    exit_c = nz.exit_distance * axis_d
    _dimension(ax, exit_c, tip, "$y_0$", offset=(0.25, 0), color="tab:green")
    # tug
    box = _place(_tug_box(sc), tug_c, theta_t)
    ax.add_patch(Polygon(box, closed=True, fc=_TUG, alpha=0.15, ec=_TUG, lw=1.5))
    ax.plot(*tug_c, "+", color=_TUG, ms=10)
    ref_len = 0.35 * l
    ax.plot(*np.array([tug_c, tug_c + [ref_len, 0]]).T, color="0.5", lw=0.7, ls="--")
    ax.plot(*np.array([tug_c - 1.0 * _e(theta_t), tug_c + (0.28 * l) * _e(theta_t)]).T, color=_TUG, lw=0.9,
            ls="-.")
    ax.text(*(tug_c + (0.29 * l) * _e(theta_t)), "tug axis", color=_TUG, fontsize=8, ha="left",
            va="center")
    _angle(ax, tug_c, 0, math.degrees(theta_t), 0.13 * l, "$\\theta_{tug}$", _TUG, text_radius=0.145 * l)
    ax.text(tug_c[0], tug_c[1] - 1.05 * _tug_box(sc)[0, 1] * -1 - 0.15,
            f"tug ($x_{{tug}}, y_{{tug}}$)\nm$_1$ = {sc.tug.mass:g} kg, J$_1$ = {sc.tug.inertia:g} kg m$^2$",
            color=_TUG, fontsize=8, ha="center", va="top")
    v_from = tug_c + np.array([-1.7 * max(0.5, 0.06 * l), 0.0])
    ax.add_patch(FancyArrowPatch(v_from - [1.6, 0], v_from, arrowstyle="-|>", mutation_scale=16,
                                 color="tab:green", lw=1.8))
    ax.text(*(v_from - [0.8, -0.12]), f"$V_0$ = {ini.speed:g} m/s", color="tab:green", fontsize=9,
            ha="center", va="bottom")
    if a > 0:
        _dimension(ax, tug_c, root, "$a$", offset=(0, -0.2))
    # probe
    ax.plot(*joints.T, color=_PROBE, lw=2.4, solid_capstyle="round", zorder=3)
    ax.plot(*joints[1:-1].T, "o", ms=4, mfc="white", mec=_PROBE, zorder=4)
    ax.plot(*joints[-1], "o", ms=5, color="k", zorder=4)
    ax.text(tip[0] - 0.15, tip[1] + 0.12, "tip", fontsize=8, ha="right", va="bottom")
    spring_size = 0.12
    for j in joints[1:-1]:
        _spring(ax, j, spring_size, "0.2")
    if n > 1:
        j = joints[max(1, n // 2 - 1)]
        ax.annotate(f"joint springs $c = EJ/h$\n({labels.bending_stiffness(sc)}, "
                    f"h = l/n = {h:.3g} m)", xy=j, xytext=(j[0] + 0.4, j[1] - 1.6), fontsize=8,
                    arrowprops=dict(arrowstyle="->", lw=0.7, color="0.3"), va="top")
    labelled = sorted({0, n - 1})
    for i in labelled:
        j = joints[i]
        r_arc = min(2.5, 0.3 * l) if i == 0 else min(0.75 * h, 1.2)
        ax.plot(*np.array([j, j + [1.2 * r_arc, 0]]).T, color="0.5", lw=0.6, ls="--")
        _angle(ax, j, 0, math.degrees(phi[i]), r_arc, f"$\\varphi_{{{i + 1}}}$", _PROBE,
               text_radius=(0.95 if i == 0 else 1.25) * r_arc, fontsize=11,
               at_deg=0.0 if i == 0 else None, va="top" if i == 0 else "center")
    mid = joints[n // 2] if n > 1 else (joints[0] + joints[1]) / 2
    ax.text(mid[0] - 0.3, mid[1] + 0.45, f"probe: l = {l:g} m, n = {n} rigid links, μ = {sc.probe.mass_per_length:g} kg/m",
            color=_PROBE, fontsize=9, ha="center", va="bottom")

    ax.set_aspect("equal")
    ax.autoscale_view()
    xs = np.concatenate([tank[:, 0], box[:, 0], [v_from[0] - 1.8, rr + 2.8]])
    ys = np.concatenate([tank[:, 1], box[:, 1], joints[:, 1]])
    xlim = (xs.min() - 0.3, xs.max() + 0.3)
    ylim = (min(ys.min(), -(tank_r + 0.8)) - 0.9, max(ys.max(), tank_r) + 0.7)
    ax.set_xlim(*xlim)
    ax.set_ylim(*ylim)
    fig.set_size_inches(14, 14 * (ylim[1] - ylim[0]) / (xlim[1] - xlim[0]) + 1.4)
    ax.set_xlabel("x [m] (line of approach)")
    ax.set_ylabel("y [m]")
    ax.set_title("The docking system and its coordinates: q = (x_tug, y_tug, θ_tug, φ_1..φ_n, x_debris, y_debris, "
                 f"θ_debris)\nl = {l:g} m, {labels.bending_stiffness(sc)}, y0 = {ini.offset:g} m, "
                 "lengths to scale; the angles θ_tug, φ_i are drawn exaggerated (the run starts straight)",
                 fontsize=10)
    ax.grid(alpha=0.15)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return Path(path)


# ---------------------------------------------------------------------------------------
# Snapshots of a docking run


def _draw_nozzle(ax, scenario: Scenario, tank: bool = True) -> None:
    upper, lower = nozzle_outline(scenario)
    ax.fill(np.r_[upper[:, 0], lower[::-1, 0]], np.r_[upper[:, 1], lower[::-1, 1]], color=_NOZZLE, alpha=0.07)
    for wall in (upper, lower):
        ax.plot(*wall.T, color=_NOZZLE, lw=2.2, solid_capstyle="round")
    nz = scenario.nozzle
    for dist, radius in ((nz.exit_distance, nz.exit_radius), (nz.throat_distance, nz.throat_radius)):
        ax.plot([dist, dist], [-1.3 * radius, 1.3 * radius], color=_NOZZLE, lw=0.7, ls=":")
    if tank:
        ax.plot(*_tank(scenario).T, color=_DEBRIS, lw=1.2)


def docking_snapshots(result, path: Path, count: int = 8) -> Path:
    """A docking run in the debris frame: the probe's shape at ``count`` instants with the
    nozzle's outline (top); the tip's path inside the cone with the contacts marked (bottom
    left); the tip's axial position and the contact force against time (bottom right).
    s points out of the nozzle: the tug is to the left, the throat to the right."""
    sc = result.scenario
    nz = sc.nozzle
    rows = _rows(result, count)
    shapes = debris_frame(result, rows, probe_points(result, rows))  # (k, n+1, 2)
    every = max(1, result.t.size // 4000)
    touching = result.contact_force.max(axis=1) > 0
    hit = np.flatnonzero(touching)
    starts = hit[np.concatenate(([True], np.diff(hit) > 1))] if hit.size else hit
    colours = plt.get_cmap("viridis")(np.linspace(0.0, 0.9, rows.size))
    tank = _tank(sc)

    fig = plt.figure(figsize=(12, 8.2))
    grid = fig.add_gridspec(2, 2, height_ratios=[1, 1.15], width_ratios=[1, 1.25])
    ax0 = fig.add_subplot(grid[0, :])
    _draw_nozzle(ax0, sc)
    for k, (row, shape) in enumerate(zip(rows, shapes)):
        ax0.plot(shape[:, 0], shape[:, 1], "-", color=colours[k], lw=1.6, label=f"t = {result.t[row]:.3f} s")
        ax0.plot(shape[1:-1, 0], shape[1:-1, 1], ".", color=colours[k], ms=3)
        ax0.plot(*shape[-1], "o", color=colours[k], ms=4)
    ax0.plot(result.tip[::every, 0], result.tip[::every, 1], color="k", lw=0.6, alpha=0.6, label="tip path")
    pts = np.concatenate([shapes.reshape(-1, 2), tank])
    ax0.set_xlim(pts[:, 0].max() + 0.5, pts[:, 0].min() - 0.3)
    ax0.set_ylim(pts[:, 1].min() - 0.4, pts[:, 1].max() + 0.4)
    ax0.set_aspect("equal", adjustable="box")
    ax0.set_xlabel("s: along the nozzle axis from the debris centre [m]")
    ax0.set_ylabel("ζ [m]")
    ax0.set_title(f"Probe shapes in the debris frame: l = {sc.probe.length:g} m, "
                  f"{labels.bending_stiffness(sc)}, n = {sc.probe.links}; {result.outcome} at "
                  f"t = {result.t[-1]:.3f} s (debris outline schematic)", fontsize=10)
    ax0.legend(fontsize=7, loc="center left", bbox_to_anchor=(1.0, 0.5))
    ax0.grid(alpha=0.2)

    ax1 = fig.add_subplot(grid[1, 0])
    _draw_nozzle(ax1, sc, tank=False)
    inside = result.tip[:, 0] <= nz.exit_distance + 0.05
    ax1.plot(result.tip[inside, 0][::every], result.tip[inside, 1][::every], color="k", lw=0.8, label="tip path")
    if starts.size:
        ax1.plot(result.tip[starts, 0], result.tip[starts, 1], "x", color=_NOZZLE, ms=6, mew=1.5,
                 label=f"contacts ({starts.size})")
    ax1.plot(*result.tip[0], "o", color="tab:green", ms=6, label=f"start (y0 = {sc.initial.offset:g} m)")
    ax1.plot(*result.tip[-1], "s", color="tab:blue", ms=6, label=f"end: {result.outcome}")
    ax1.text(nz.exit_distance, 1.32 * nz.exit_radius, " exit plane ($R_e$)", fontsize=8, ha="left", va="bottom",
             color=_NOZZLE)
    ax1.text(nz.throat_distance, -1.35 * nz.throat_radius, "throat ($R_t$)", fontsize=8, ha="center", va="top",
             color=_NOZZLE)
    centre, half = (nz.exit_distance + nz.throat_distance) / 2, (nz.exit_distance - nz.throat_distance) / 2
    half = max(half + 0.2, 0.7 * 1.5 * nz.exit_radius)
    ax1.set_xlim(centre + half, centre - half)
    ax1.set_ylim(-1.45 * nz.exit_radius, 1.55 * nz.exit_radius)
    ax1.set_aspect("equal", adjustable="box")
    ax1.set_xlabel("s [m]")
    ax1.set_ylabel("ζ [m]")
    ax1.set_title("The tip inside the cone", fontsize=10)
    ax1.legend(fontsize=7, loc="lower right")
    ax1.grid(alpha=0.2)

    ax2 = fig.add_subplot(grid[1, 1])
    ax2.plot(result.t[::every], result.tip[::every, 0], color="k", lw=1.0, label="tip s")
    for dist, name in ((nz.exit_distance, "exit plane"), (nz.throat_distance, "throat plane")):
        ax2.axhline(dist, color=_NOZZLE, lw=0.7, ls=":")
        ax2.text(0.45 * result.t[-1], dist, name, color=_NOZZLE, fontsize=8, ha="center",
                 va="top" if dist == nz.exit_distance else "bottom")
    ax2.set_xlabel("time [s]")
    ax2.set_ylabel("tip s [m]")
    ax2.grid(alpha=0.2)
    ax3 = ax2.twinx()
    force = result.contact_force.max(axis=1)
    if hit.size:  # the peaks of sub-millisecond contacts, whatever the decimation
        ax3.vlines(result.t[hit], 0, force[hit] / 1e3, color=_NOZZLE, lw=0.8)
    ax3.set_ylim(0, max(force.max() / 1e3 * 1.1, 1e-3))
    ax3.set_ylabel("contact force [kN]", color=_NOZZLE)
    ax2.set_title(f"Tip position and contact force: peak {force.max() / 1e3:.3g} kN, {starts.size} contacts",
                  fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return Path(path)


# ---------------------------------------------------------------------------------------
# Animation


def docking_animation(result, path: Path, frames: int = 120, fps: int = 15, dpi: int = 90) -> Path:
    """An animated GIF of a docking run in the inertial frame (tug, probe, tumbling debris
    with its nozzle), at most ``frames`` frames evenly spread over the run (Pillow, through
    matplotlib's PillowWriter)."""
    from matplotlib.animation import FuncAnimation, PillowWriter

    sc = result.scenario
    rows = _rows(result, frames)
    pts = probe_points(result, rows)
    q, ix = _q(result, rows)
    tug_c = q[:, [ix["x_tug"], ix["y_tug"]]]
    deb_c = q[:, [ix["x_debris"], ix["y_debris"]]]
    tug_box, tank = _tug_box(sc), _tank(sc)
    upper0, lower0 = nozzle_outline(sc)

    outlines = [pts.reshape(-1, 2)]
    for k in range(rows.size):
        outlines.append(_place(tug_box, tug_c[k], q[k, ix["theta_tug"]]))
        outlines.append(_place(tank, deb_c[k], q[k, ix["theta_debris"]]))
    span = np.concatenate(outlines)
    lo, hi = span.min(axis=0) - 0.4, span.max(axis=0) + 0.4
    width, height = hi - lo
    fig_w = 9.0
    fig, ax = plt.subplots(figsize=(fig_w, min(6.0, max(2.6, 0.92 * fig_w * height / width + 0.9))))
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_aspect("equal")
    ax.grid(alpha=0.2)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    tug_patch = Polygon(tug_box, closed=True, fc=_TUG, alpha=0.25, ec=_TUG, lw=1.2)
    tank_patch = Polygon(tank, closed=False, fill=False, ec=_DEBRIS, lw=1.2)
    ax.add_patch(tug_patch)
    ax.add_patch(tank_patch)
    (probe_line,) = ax.plot([], [], "-o", color=_PROBE, lw=2.0, ms=2.5)
    (wall_u,) = ax.plot([], [], color=_NOZZLE, lw=2.2)
    (wall_l,) = ax.plot([], [], color=_NOZZLE, lw=2.2)
    (trail,) = ax.plot([], [], color="k", lw=0.5, alpha=0.5)
    label = ax.text(0.01, 0.97, "", transform=ax.transAxes, va="top", fontsize=9)
    ax.set_title(f"Docking: l = {sc.probe.length:g} m, {labels.bending_stiffness(sc)}, "
                 f"n = {sc.probe.links}, ω0 = {sc.debris.angular_velocity_deg_s:g} deg/s; {result.outcome}",
                 fontsize=10)
    tips = pts[:, -1, :]
    # the largest contact force since the previous frame: contacts last less than a frame
    peak = np.maximum.reduceat(result.contact_force.max(axis=1), rows)
    peak = np.concatenate(([result.contact_force[0].max()], peak[:-1]))

    def draw(k):
        th_t = q[k, ix["theta_tug"]]
        th_d = q[k, ix["theta_debris"]]
        tug_patch.set_xy(_place(tug_box, tug_c[k], th_t))
        tank_patch.set_xy(_place(tank, deb_c[k], th_d))
        wall_u.set_data(*_place(upper0, deb_c[k], th_d).T)
        wall_l.set_data(*_place(lower0, deb_c[k], th_d).T)
        probe_line.set_data(pts[k, :, 0], pts[k, :, 1])
        trail.set_data(tips[: k + 1, 0], tips[: k + 1, 1])
        label.set_text(f"t = {result.t[rows[k]]:.3f} s" + (f"   contact: {peak[k] / 1e3:.3g} kN" if peak[k] > 0 else ""))
        return tug_patch, tank_patch, wall_u, wall_l, probe_line, trail, label

    anim = FuncAnimation(fig, draw, frames=rows.size, blit=False)
    anim.save(str(path), writer=PillowWriter(fps=fps), dpi=dpi)
    plt.close(fig)
    return Path(path)
