"""Pictures of a spatial docking (casadock.simulate.spatial_docking): the scene in three
dimensions at the first contact and at the end (docked, or where the run stopped), and an
animation; and of a spatial retraction (casadock.simulate.spatial_retraction): its animation,
the debris welded to the probe's tip. The probe's points and the debris' attitude come from the model's own geometry
function, the cone from the scenario's nozzle: the picture is drawn from the same numbers the
simulation integrated."""

from __future__ import annotations

import math
import os
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from ..atomic import atomic_path  # noqa: E402
from ..model.spatial import spatial_model  # noqa: E402

#: the cone drawn with this many generatrices and rings
GENERATRICES, RINGS = 24, 6


def _geometry(result) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Per output point: the probe's points (N, 3, n + 1), the debris' rotation (N, 3, 3) and
    centre (N, 3), and the tip's inertial position (N, 3)."""
    model = spatial_model(result.scenario.probe.links)
    p = model.parameter_vector(result.scenario)
    N = len(result.t)
    probe, rotation = model.geometry.map(N)(result.x.T, p)
    probe = np.asarray(probe).reshape(3, N, -1).transpose(1, 0, 2)
    rotation = np.asarray(rotation).reshape(3, N, 3).transpose(1, 0, 2)
    centre = result.x[:, model.layout.r_debris]
    return probe, rotation, centre, probe[:, :, -1]


def _cone(scenario, rotation: np.ndarray, centre: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The nozzle's wall, inertial: its generatrices (GENERATRICES, 2, 3) and rings (RINGS, 65, 3)."""
    nz = scenario.nozzle
    s = np.linspace(nz.throat_distance, nz.exit_distance, RINGS)
    radius = nz.throat_radius + (s - nz.throat_distance) * (nz.exit_radius - nz.throat_radius) / (
        nz.exit_distance - nz.throat_distance)

    def world(sx, angle, r):
        local = np.stack([-sx, r * np.cos(angle), r * np.sin(angle)], axis=-1)  # nozzle at negative x
        return local @ rotation.T + centre

    angles = np.linspace(0.0, 2 * math.pi, GENERATRICES, endpoint=False)
    lines = np.stack([world(s[[0, -1]], a, radius[[0, -1]]) for a in angles])
    ring_angles = np.linspace(0.0, 2 * math.pi, 65)
    rings = np.stack([world(np.full(65, sk), ring_angles, rk) for sk, rk in zip(s, radius)])
    return lines, rings


def _draw(ax, scenario, k: int, probe, rotation, centre, tip, title: str) -> None:
    lines, rings = _cone(scenario, rotation[k], centre[k])
    for seg in lines:
        ax.plot(*seg.T, color="0.6", lw=0.6)
    for ring in rings:
        ax.plot(*ring.T, color="0.45", lw=0.8)
    ax.plot(*probe[k], "-o", color="tab:blue", ms=2.5, lw=1.6, label="probe")
    ax.plot(*probe[k][:, :1], "s", color="tab:green", ms=7, label="probe root (tug)")
    ax.plot(*tip[: k + 1].T, color="tab:red", lw=0.9, label="tip path")
    ax.plot(*centre[k][:, None], "x", color="k", ms=6, label="debris centre")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_zlabel("z [m]")
    ax.set_title(title, fontsize=9)


def _frame(ax, probe, centre, scenario, whole: bool = False) -> None:
    """Equal scales on the three axes, around the probe's tip half (or, ``whole``, all of it)
    and the nozzle."""
    shown = probe if whole else probe[:, :, probe.shape[2] // 2:]
    pts = np.concatenate([shown.transpose(0, 2, 1).reshape(-1, 3), centre])
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    mid, half = (lo + hi) / 2, max((hi - lo).max() / 2, scenario.nozzle.exit_distance)
    for setter, m in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), mid):
        setter(m - half, m + half)
    ax.set_box_aspect((1, 1, 1))


def spatial_scene(result, path: Path) -> Path:
    """PNG: the scene at the first contact (or the start, without one) and at the end."""
    probe, rotation, centre, tip = _geometry(result)
    first = result.summary.t_first_contact_s
    k_first = int(np.searchsorted(result.t, first)) if first is not None else 0
    k_last = len(result.t) - 1
    fig = plt.figure(figsize=(11, 5.2))
    ends = {"docked": "docked", "exited": "exited", "missed": "missed", "timeout": "time limit"}
    for i, (k, what) in enumerate(((k_first, "first contact" if first is not None else "start"),
                                   (k_last, ends[result.outcome])), start=1):
        ax = fig.add_subplot(1, 2, i, projection="3d")
        _draw(ax, result.scenario, k, probe, rotation, centre, tip, f"{what}, t = {result.t[k]:.4f} s")
        _frame(ax, probe, centre, result.scenario)
        if i == 1:
            ax.legend(loc="upper left", fontsize=7)
    sc = result.scenario
    fig.suptitle(f"spatial docking: {sc.probe.links} links, l = {sc.probe.length:g} m, offset "
                 f"({sc.initial.offset:g}, {sc.initial.offset_z:g}) m, debris spin {sc.debris.spin_deg_s:g} deg/s, "
                 f"tumble {sc.debris.angular_velocity_deg_s:g} deg/s", fontsize=10)
    fig.tight_layout()
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=110, format="png")
    plt.close(fig)
    return path


def spatial_animation(result, path: Path, frames: int = 120, fps: int = 15, dpi: int = 80) -> Path:
    """Animated GIF of the whole run, ``frames`` frames evenly in time (matplotlib's PillowWriter)."""
    return _animate(result.t, result.scenario, _geometry(result), path, frames, fps, dpi, whole=False)


def _retraction_geometry(result, scenario) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """:func:`_geometry`'s arrays for a spatial retraction, from its model's geometry function."""
    from ..model.spatial_retraction import scenario_model

    model = scenario_model(scenario)
    p = model.parameter_vector(scenario)
    N = len(result.t)
    probe, centre, rotation = model.geometry.map(N)(result.x.T, p)
    probe = np.asarray(probe).reshape(3, N, -1).transpose(1, 0, 2)
    rotation = np.asarray(rotation).reshape(3, N, 3).transpose(1, 0, 2)
    return probe, rotation, np.asarray(centre).T, probe[:, :, -1]


def retraction_animation(result, scenario, path: Path, frames: int = 120, fps: int = 15, dpi: int = 80) -> Path:
    """Animated GIF of a spatial retraction of ``scenario``: the probe reeled in, the debris'
    nozzle welded at its tip, the tip's path."""
    return _animate(result.t, scenario, _retraction_geometry(result, scenario), path, frames, fps, dpi, whole=True)


def _animate(t, scenario, geometry, path: Path, frames: int, fps: int, dpi: int, whole: bool) -> Path:
    from matplotlib.animation import FuncAnimation, PillowWriter

    probe, rotation, centre, tip = geometry
    rows = np.unique(np.linspace(0, len(t) - 1, frames).round().astype(int))
    fig = plt.figure(figsize=(6, 5.5))
    ax = fig.add_subplot(projection="3d")

    def draw(i):
        ax.cla()
        k = rows[i]
        _draw(ax, scenario, k, probe, rotation, centre, tip, f"t = {t[k]:.3f} s")
        _frame(ax, probe, centre, scenario, whole)

    anim = FuncAnimation(fig, draw, frames=rows.size, blit=False)
    tmp = path.with_name(f".{path.stem}.tmp.gif")  # Pillow reads the format off the name's ending
    try:
        anim.save(str(tmp), writer=PillowWriter(fps=fps), dpi=dpi)
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)
        plt.close(fig)
    return path
