"""Time histories as files: one row per output point, every column's unit in its name
(``t_s``, ``x_tug_m``, ``phi_1_rad``, ``phi_1_dot_rad_s``, ``tug_angular_acceleration_deg_s2``).

Two formats (:data:`FORMATS`): ``csv``, a header line of the column names and the rows; ``npz``,
numpy's compressed archive with one array per column under the same names
(``numpy.load(path)["t_s"]``), every double in full, read without parsing text, and under half
the size (the long probe's docking: 16 MB against 36 MB).
"""

from __future__ import annotations

import numpy as np

from ..atomic import atomic_path
from ..simulate import DockingResult, RetractionResult

#: the history files' formats, and their file suffixes
FORMATS = ("csv", "npz")


def write_table(path, cols: list[str], data: np.ndarray, fmt: str = "csv") -> None:
    """``data`` (rows x columns) under ``cols`` into ``path`` in ``fmt`` (module docstring),
    atomically: Ctrl-C leaves the old file or none, never a truncated one."""
    if data.shape[1] != len(cols):
        raise ValueError(f"{len(cols)} column names for {data.shape[1]} columns")
    with atomic_path(path) as tmp:
        if fmt == "npz":
            with open(tmp, "wb") as fh:  # a file object: savez would append .npz to a name
                np.savez_compressed(fh, **{c: data[:, j] for j, c in enumerate(cols)})
        else:
            np.savetxt(tmp, data, delimiter=",", header=",".join(cols), comments="", fmt="%.10g")


def _coordinate_unit(name: str) -> str:
    """The unit tag of a planar coordinate: positions (x_..., y_...) in m, angles in rad."""
    return "m" if name.startswith(("x_", "y_")) else "rad"


def write_docking_history(result: DockingResult, path, stride: int = 1, fmt: str = "csv") -> None:
    """The time history: t, every coordinate and speed, the tug's angular acceleration (in
    rad/s^2, and in deg/s^2 as the text and the figures give it), contact forces, tip position
    in the debris frame, the probe's root bending moment. ``stride`` > 1 keeps every stride-th
    output point and every point in contact (where the sub-millisecond detail is), the first
    and the last: a tenth to a twentieth of the size for the same contacts."""
    units = [_coordinate_unit(c) for c in result.coordinates]
    cols = (["t_s"] + [f"{c}_{u}" for c, u in zip(result.coordinates, units)]
            + [f"{c}_dot_{u}_s" for c, u in zip(result.coordinates, units)]
            + ["tug_angular_acceleration_rad_s2", "tug_angular_acceleration_deg_s2", "normal_force_upper_N",
               "normal_force_lower_N", "tip_s_m", "tip_zeta_m", "root_bending_moment_N_m"])
    data = np.column_stack([result.t, result.x, result.tug_angular_acceleration,
                            np.degrees(result.tug_angular_acceleration), result.contact_force,
                            result.tip, result.root_bending_moment])
    if stride > 1:
        keep = (np.arange(len(result.t)) % stride == 0) | (result.contact_force.max(axis=1) > 0)
        keep[-1] = True
        data = data[keep]
    write_table(path, cols, data, fmt)


def write_spatial_docking_history(result, path, stride: int = 1, fmt: str = "csv") -> None:
    """CSV of a spatial docking (casadock.simulate.spatial_docking): t, the state
    (casadock.model.spatial.SpatialLayout's order, named), the tug's angular acceleration in its
    frame, the normal force, the tip (s, y, z) in the debris frame and the root joint's moments
    (twist, bend about y, bend about z); ``stride`` as :func:`write_docking_history`'s."""
    n = result.scenario.probe.links
    joints = [f"{name}_{i}" for i in range(1, n + 1) for name in ("twist", "bend_y", "bend_z")]
    positions = ([f"r_tug_{a}_m" for a in "xyz"] + [f"q_tug_{a}" for a in "wxyz"] + [f"{j}_rad" for j in joints]
                 + [f"r_debris_{a}_m" for a in "xyz"] + [f"q_debris_{a}" for a in "wxyz"])
    velocities = ([f"omega_tug_{a}_rad_s" for a in "xyz"] + [f"v_tug_{a}_m_s" for a in "xyz"]
                  + [f"{j}_rate_rad_s" for j in joints]
                  + [f"omega_debris_{a}_rad_s" for a in "xyz"] + [f"v_debris_{a}_m_s" for a in "xyz"])
    cols = (["t_s"] + positions + velocities + [f"tug_angular_acceleration_{a}_rad_s2" for a in "xyz"]
            + ["normal_force_N", "tip_s_m", "tip_y_m", "tip_z_m", "root_twist_moment_N_m",
               "root_bending_moment_y_N_m", "root_bending_moment_z_N_m"])
    data = np.column_stack([result.t, result.x, result.tug_angular_acceleration, result.contact_force,
                            result.tip, result.root_moment])
    if stride > 1:
        keep = (np.arange(len(result.t)) % stride == 0) | (result.contact_force > 0)
        keep[-1] = True
        data = data[keep]
    write_table(path, cols, data, fmt)


def write_retraction_history(result: RetractionResult, path, frequencies=None, fmt: str = "csv") -> None:
    """CSV of a retraction: t, l, l', l'', torque, E_vib, T + V, work, mid-probe transverse
    acceleration, actuator force, and (given ``frequencies_along``'s output) the first elastic
    frequencies of the frozen problem at the current length, interpolated."""
    cols = ["t_s", "length_m", "rate_m_s", "acceleration_m_s2", "torque_N_m", "vibration_energy_J", "energy_J",
            "work_J", "mid_acceleration_m_s2", "actuator_force_N"]
    data = [result.t, result.length, result.rate, result.acceleration, result.torque, result.vibration_energy,
            result.energy, result.work, result.mid_acceleration, result.actuator_force]
    if frequencies is not None:
        lengths, omegas = frequencies
        for k in range(omegas.shape[1]):
            cols.append(f"omega{k + 1}_rad_s")
            data.append(np.interp(result.length, lengths, omegas[:, k]))
    write_table(path, cols, np.column_stack(data), fmt)


def write_spatial_retraction_history(result, path, fmt: str = "csv") -> None:
    """CSV of a spatial retraction (casadock.simulate.spatial_retraction): t, l, l', l'', the
    tug's torque about its three axes, E_vib, T + V, work, mid-probe transverse acceleration
    and actuator force."""
    cols = ["t_s", "length_m", "rate_m_s", "acceleration_m_s2", "torque_x_N_m", "torque_y_N_m", "torque_z_N_m",
            "vibration_energy_J", "energy_J", "work_J", "mid_acceleration_m_s2", "actuator_force_N"]
    data = [result.t, result.length, result.rate, result.acceleration, *result.torque.T, result.vibration_energy,
            result.energy, result.work, result.mid_acceleration, result.actuator_force]
    write_table(path, cols, np.column_stack(data), fmt)


def write_family_history(result, path, fmt: str = "csv") -> None:
    """CSV of a spatial retraction's vibration energy by family at the control intervals' ends:
    t, E_vib of bending about y, bending about z (the planar model's plane) and torsion."""
    cols = ["t_s", "vibration_energy_bending_y_J", "vibration_energy_bending_z_J", "vibration_energy_torsion_J"]
    write_table(path, cols, np.column_stack([result.family_t, result.family_energy]), fmt)
