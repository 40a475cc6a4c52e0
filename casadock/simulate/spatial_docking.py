"""The docking stage in three dimensions (casadock.model.spatial): the same stage as the planar
one (casadock.simulate.docking: its flight, outcomes, contact log and options), with a tug and
a debris free in space, a probe that bends in two planes and twists, and the nozzle a cone of
revolution.

Start (docs/design.md, The spatial model): the debris centre at the origin, its axis along -x
turned about z by ``initial.debris_attitude_deg``, at rest in translation and turning in its
own frame at ``debris.spin_deg_s`` about its axis and at ``debris.angular_velocity_deg_s``
about (0, -sin psi, cos psi), psi = ``debris.tumble_axis_deg`` (the paper's transverse rate
about z for psi = 0; with a spin, a nutating tumble); the probe's tip on the exit plane at
(``initial.offset``, ``initial.offset_z``) from the nozzle's axis; the tug and the straight
probe along its axis R_z(``initial.tug_attitude_deg``) R_y(``initial.tug_pitch_deg``) e_x,
translating at (``initial.speed``, ``initial.lateral_speed``, 0). In the plane (``offset_z``,
the spin, psi and the pitch 0) that is the planar model's start, and the motion stays in the
plane.

The tug's angular acceleration is a vector: the summary gives the peak of its magnitude (the
planar model's figure in the plane), of its roll component about the probe's axis, and of the
root joint's twisting moment.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from typing import Callable

import numpy as np

from ..model import max_offset
from ..model.spatial import ALPHA, FORCE, GAP, GAP_RATE, ROOT, TIP, SpatialModel, spatial_model
from ..params import ParameterError, Scenario, validate
from .conservation import Conservation, spatial_conservation
from .docking import DockingSummary, Rows, check_finite, fly, summary_figures
from .functions import DockingFunctions, docking_functions
from .options import SimulationOptions
from .signals import low_pass_derivative

SPATIAL_ROWS = Rows(TIP.start, slice(TIP.start + 1, TIP.stop), GAP, GAP_RATE, FORCE)


def _yaw(angle: float) -> tuple[np.ndarray, np.ndarray]:
    """The rotation about z by ``angle`` [rad] and its quaternion (w, x, y, z)."""
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]), np.array([math.cos(angle / 2), 0, 0, math.sin(angle / 2)])


def _pitch(angle: float) -> tuple[np.ndarray, np.ndarray]:
    """The rotation about y by ``angle`` [rad] and its quaternion."""
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]]), np.array([math.cos(angle / 2), 0, math.sin(angle / 2), 0])


def _product(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The quaternion product a (x) b."""
    return np.r_[a[0] * b[0] - a[1:] @ b[1:], a[0] * b[1:] + b[0] * a[1:] + np.cross(a[1:], b[1:])]


def spatial_initial_state(model: SpatialModel, scenario: Scenario) -> np.ndarray:
    """x0 of the spatial docking (module docstring)."""
    ini, debris, L = scenario.initial, scenario.debris, model.layout
    R_d, q_d = _yaw(math.radians(ini.debris_attitude_deg))
    tip = R_d @ np.array([-scenario.nozzle.exit_distance, ini.offset, ini.offset_z])
    (R_yaw, q_yaw), (R_pitch, q_pitch) = _yaw(math.radians(ini.tug_attitude_deg)), _pitch(math.radians(ini.tug_pitch_deg))
    R_t = R_yaw @ R_pitch
    x = np.zeros(L.size)
    x[L.r_tug] = tip - (scenario.tug.probe_offset + scenario.probe.length) * R_t[:, 0]
    x[L.q_tug] = _product(q_yaw, q_pitch)
    x[L.q_debris] = q_d
    x[L.v_tug] = R_t.T @ np.array([ini.speed, ini.lateral_speed, 0.0])
    psi = math.radians(debris.tumble_axis_deg)
    x[L.omega_debris] = np.radians([debris.spin_deg_s, -debris.angular_velocity_deg_s * math.sin(psi),
                                    debris.angular_velocity_deg_s * math.cos(psi)])
    return x


def check_spatial_start(scenario: Scenario) -> Scenario:
    """``scenario``, or a ParameterError if its tip starts outside the nozzle (the radial offset
    sqrt(offset^2 + offset_z^2) at or beyond the exit's clearance) or it asks for what the spatial
    docking does not model (structural damping)."""
    ini = scenario.initial
    radial, clear = math.hypot(ini.offset, ini.offset_z), max_offset(scenario)
    if radial >= clear:
        raise ParameterError(
            f"initial.offset = {ini.offset:g} m and initial.offset_z = {ini.offset_z:g} m put the tip "
            f"{radial:g} m from the nozzle's axis, outside the nozzle at the start: sqrt(offset^2 + offset_z^2) "
            f"must be < {clear:g} m (nozzle.exit_radius less the tip's clearance)")
    if scenario.probe.damping_ratio:
        raise ParameterError(f"probe.damping_ratio = {scenario.probe.damping_ratio:g}: the spatial docking has no "
                             "structural damping (probe.joint_damping is its bending damper): leave it unset or 0")
    return scenario


@dataclass(frozen=True)
class SpatialDockingSummary(DockingSummary):
    """The planar summary's figures (the tug's angular acceleration and the root's bending
    moment as magnitudes of their vectors; the drifts of all three components of both
    momenta), plus the model's name, the peak of the tug's roll acceleration about the probe's
    axis and of the root joint's twisting moment."""

    model: str = "spatial"
    peak_tug_roll_acceleration_deg_s2: float = 0.0
    peak_root_torsion_N_m: float = 0.0


@dataclass(frozen=True)
class SpatialDockingResult:
    """Time histories on the output grid and the summary of one spatial docking (SI; the
    summary in degrees where its field's name says so)."""

    scenario: Scenario
    options: SimulationOptions
    outcome: str
    t: np.ndarray  # (N,) s
    x: np.ndarray  # (N, nx) state, casadock.model.spatial.SpatialLayout
    tug_angular_acceleration: np.ndarray  # (N, 3) rad/s^2, the tug's frame
    tug_angular_acceleration_filtered: np.ndarray  # (N, 3) rad/s^2, low-pass at options.filter_hz
    contact_force: np.ndarray  # (N,) N, normal force at the cone's wall
    tip: np.ndarray  # (N, 3) m, (s, y, z) in the debris frame, s = -x
    root_moment: np.ndarray  # (N, 3) N m, the root joint on link 1: twist, bend about y, bend about z
    diagnostic_t: np.ndarray  # (K,) s
    energy: np.ndarray  # (K,) J
    momentum: np.ndarray  # (K, 6) linear [kg m/s], angular about the initial centre of mass [kg m^2/s]
    t_event: float
    wall_s: float
    summary: SpatialDockingSummary
    contact_episodes: tuple[tuple[float, float, float], ...] = ()

    @property
    def docked(self) -> bool:
        return self.outcome == "docked"


def simulate_spatial_docking(scenario: Scenario, options: SimulationOptions = SimulationOptions(),
                             progress: Callable[[float, float], None] | None = None) -> SpatialDockingResult:
    """Simulate the spatial docking of ``scenario`` with ``scenario.probe.links`` links;
    ``progress(t, time_limit)`` is called after each chunk."""
    check_spatial_start(validate(scenario))
    wall0 = time.perf_counter()
    links = scenario.probe.links
    model = spatial_model(links)
    functions = docking_functions(links, options, "spatial")
    p = model.parameter_vector(scenario)
    c = np.zeros(0)
    flight = fly(model, functions, spatial_initial_state(model, scenario), p, c, scenario, options, SPATIAL_ROWS,
                 progress)
    return _result(scenario, options, model, functions, p, flight, wall0)


def _result(scenario: Scenario, options: SimulationOptions, model: SpatialModel, functions: DockingFunctions, p,
            flight, wall0: float) -> SpatialDockingResult:
    t, X, Y, dt = flight.t, flight.X, flight.Y, flight.dt
    alpha, normal, tip, root = (np.ascontiguousarray(Y[:, k]) for k in (ALPHA, FORCE, TIP, ROOT))
    checked = (spatial_conservation(model, functions.conservation, p, t, X, normal) if options.diagnostics
               else Conservation.skipped(t, components=6))
    episodes = flight.log.episodes(t, X, normal)
    omega = X[:, model.layout.omega_tug]
    filtered = np.column_stack([low_pass_derivative(omega[:, k], dt, options.filter_hz) for k in range(3)])
    summary = summary_figures(scenario, options, flight, episodes, np.linalg.norm(alpha, axis=1),
                              np.linalg.norm(filtered, axis=1), np.linalg.norm(root[:, 1:], axis=1))
    summary = {**summary, **checked.drifts(), "wall_s": time.perf_counter() - wall0,
               "peak_tug_roll_acceleration_deg_s2": float(np.degrees(np.abs(alpha[:, 0]).max())),
               "peak_root_torsion_N_m": float(np.abs(root[:, 0]).max())}
    check_finite(summary, options, t)
    return SpatialDockingResult(scenario, options, flight.outcome, t, X, alpha, filtered, normal[:, 0], tip, root,
                                checked.t, checked.energy, checked.momentum, float(flight.t_event),
                                summary["wall_s"], SpatialDockingSummary(**summary), tuple(episodes))
