"""The spatial docking stage (casadock.simulate.spatial_docking): from a planar start it is the
planar docking, its first contact in three dimensions is the rigid kinematics', and it
conserves both momenta and energy through its contacts."""

from __future__ import annotations

import math

import numpy as np
import pytest

import casadock
from casadock.model.spatial import SpatialLayout
from casadock.params import ParameterError
from casadock.simulate import SimulationOptions, simulate_docking
from casadock.simulate.spatial_docking import check_spatial_start, simulate_spatial_docking

#: both models at a tolerance where their integration errors are far below the comparison's 1e-6
TIGHT = SimulationOptions(reltol=1e-12, abstol=1e-12)
COMPARED = ("t_first_contact_s", "t_dock_s", "peak_tug_angular_acceleration_deg_s2",
            "peak_tug_angular_acceleration_filtered_deg_s2", "peak_first_phase_filtered_deg_s2",
            "peak_contact_force_N", "peak_root_bending_moment_N_m")


def _agree(planar, spatial, keys=COMPARED, rel=1e-6):
    a, b = planar.summary.to_json(), spatial.summary.to_json()
    assert a["outcome"] == b["outcome"] and a["contacts"] == b["contacts"], (a, b)
    for k in keys:
        if a[k] is None:
            assert b[k] is None, k
        else:
            assert abs(b[k] / a[k] - 1) <= rel, (k, a[k], b[k])


def _stays_in_the_plane(result):
    L = SpatialLayout(result.scenario.probe.links)
    out_of_plane = np.r_[result.x[:, L.alpha.start:L.alpha.stop:3].ravel(),
                         result.x[:, L.alpha.start + 1:L.alpha.stop:3].ravel(), result.tip[:, 2],
                         result.x[:, L.r_tug.start + 2], result.x[:, L.r_debris.start + 2]]
    assert np.all(out_of_plane == 0.0)
    assert result.summary.peak_tug_roll_acceleration_deg_s2 == 0.0 and result.summary.peak_root_torsion_N_m == 0.0


@pytest.mark.slow
def test_from_a_planar_start_the_long_probe_docks_as_in_the_planar_model():
    """n = 10, the paper's long probe: the same contacts, docking time and peaks to 1e-6
    (measured 2e-9 .. 2e-8 at this tolerance; at the default 1e-10 the two integrations differ
    by 2e-5 on the late peaks, converging with the tolerance), and no motion out of the plane."""
    scenario = casadock.presets.paper_long()
    spatial = simulate_spatial_docking(scenario, TIGHT)
    _agree(simulate_docking(scenario, TIGHT), spatial)
    assert spatial.docked
    _stays_in_the_plane(spatial)


@pytest.mark.parametrize("links,horizon", [(4, 0.3), pytest.param(10, 0.2, marks=pytest.mark.slow)])
def test_from_a_planar_start_the_short_probe_bounces_as_in_the_planar_model(links, horizon):
    """The short stiff probe's sequence of bounces is chaotic (docs/docking.md): at n = 10 the
    planar model itself, at tolerances 1e-12 and 1e-13, has 36 and 33 contacts by t = 0.3 s and
    ends its docking with 68 and 65, peaks 10 % apart. Up to where the planar model agrees with
    itself (n = 4: 10 contacts by 0.3 s; n = 10: 16 by 0.2 s) both models agree to 1e-6
    (measured 1e-8 and better)."""
    scenario = casadock.presets.paper_short().with_values({"probe.links": links})
    options = SimulationOptions(reltol=1e-12, abstol=1e-12, time_limit=horizon)
    planar, spatial = simulate_docking(scenario, options), simulate_spatial_docking(scenario, options)
    assert planar.summary.contacts >= 10
    _agree(planar, spatial, ("t_first_contact_s", "peak_tug_angular_acceleration_deg_s2", "peak_contact_force_N",
                             "peak_root_bending_moment_N_m"))
    _stays_in_the_plane(spatial)


def _rotation(q):
    w, x, y, z = q / np.linalg.norm(q)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def _free_body(omega0, J, t_end, steps):
    """Quaternions of a torque-free body with principal inertias J from the identity at body
    rate omega0: classical RK4 of q' = q (x) (0, omega) / 2 and Euler's equations."""
    def rate(state):
        q, w = state[:4], state[4:]
        qd = 0.5 * np.array([-q[1:] @ w, *(q[0] * w + np.cross(q[1:], w))])
        return np.r_[qd, np.cross(J * w, w) / J]

    state, h = np.r_[1.0, 0.0, 0.0, 0.0, omega0], t_end / steps
    out = [state[:4]]
    for _ in range(steps):
        k1 = rate(state)
        k2 = rate(state + h / 2 * k1)
        k3 = rate(state + h / 2 * k2)
        k4 = rate(state + h * k3)
        state = state + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        out.append(state[:4])
    return np.array(out)


def _first_contact_by_kinematics(scenario) -> float:
    """Before the first contact the tip moves uniformly at V0 along +x and the debris turns
    torque-free: the first time its gap to the cone (R(s) - rho) cos(alpha) - r_tip turns
    negative between the throat and exit planes, on a 0.1 ms grid of RK4 steps with the gap
    interpolated linearly between (its error there, g'' h^2 / (8 g'), ~1e-10 s)."""
    nz, ini = scenario.nozzle, scenario.initial
    J = np.array([scenario.debris.axial_inertia, scenario.debris.inertia, scenario.debris.inertia])
    d = scenario.debris
    psi = math.radians(d.tumble_axis_deg)  # omega0 about (0, -sin psi, cos psi)
    omega0 = np.radians([d.spin_deg_s, -d.angular_velocity_deg_s * math.sin(psi), d.angular_velocity_deg_s * math.cos(psi)])
    t_end, steps = 0.5, 5000
    quats = _free_body(omega0, J, t_end, steps)
    t = np.linspace(0.0, t_end, steps + 1)
    tip0 = np.array([-nz.exit_distance, ini.offset, ini.offset_z])
    slope = (nz.exit_radius - nz.throat_radius) / (nz.exit_distance - nz.throat_distance)
    cos_a = 1 / math.sqrt(1 + slope**2)

    def gap(k):
        p = _rotation(quats[k]).T @ (tip0 + np.array([ini.speed * t[k], 0.0, 0.0]))
        s = -p[0]
        radius = nz.throat_radius + (s - nz.throat_distance) * slope
        inside = nz.throat_distance <= s <= nz.exit_distance
        return ((radius - math.hypot(p[1], p[2])) * cos_a - scenario.contact.tip_radius) if inside else 1.0

    k = next(k for k in range(1, steps + 1) if gap(k) < 0)
    g0, g1 = gap(k - 1), gap(k)
    return t[k - 1] + (t[k] - t[k - 1]) * g0 / (g0 - g1)


# the quick tier keeps the last, which moves every spatial start value at once
@pytest.mark.parametrize("values", [pytest.param({"initial.offset_z": 0.5}, marks=pytest.mark.slow),
                                    pytest.param({"debris.axial_inertia": 600.0, "debris.spin_deg_s": 20.0},
                                                 marks=pytest.mark.slow),
                                    pytest.param({"initial.offset": 0.3, "initial.offset_z": -0.6,
                                                  "debris.spin_deg_s": -15.0}, marks=pytest.mark.slow),
                                    {"debris.tumble_axis_deg": 60.0, "debris.spin_deg_s": 10.0,
                                     "initial.tug_pitch_deg": 5.0, "initial.offset_z": 0.2}],
                         ids=["offset_z", "nutating", "both", "tumble axis and pitch"])
def test_the_first_contact_in_three_dimensions_is_the_rigid_kinematics(values):
    scenario = casadock.presets.paper_long().with_values({"probe.links": 3, **values})
    result = simulate_spatial_docking(scenario, SimulationOptions(time_limit=0.8))
    assert result.summary.t_first_contact_s is not None
    assert abs(result.summary.t_first_contact_s - _first_contact_by_kinematics(scenario)) <= 1e-7


def test_a_docking_off_the_plane_conserves_momenta_and_energy_through_its_contacts():
    """Offset out of the plane and a nutating debris: the probe bends in both planes and
    twists; the three components of both momenta and the energy are conserved to the planar
    model's tolerances (tests/test_docking.py)."""
    scenario = casadock.presets.paper_long().with_values(
        {"probe.links": 3, "initial.offset_z": 0.5, "debris.axial_inertia": 600.0, "debris.spin_deg_s": 20.0})
    result = simulate_spatial_docking(scenario, SimulationOptions(time_limit=0.6))
    s = result.summary
    assert s.contacts >= 3
    assert s.peak_tug_roll_acceleration_deg_s2 > 0 and s.peak_root_torsion_N_m > 0
    assert s.momentum_drift_rel < 1e-10 and s.angular_momentum_drift_rel < 1e-10, s
    assert s.energy_drift_rel < 1e-7, s
    assert np.abs(result.tip[:, 2]).max() > 0.1  # the tip left the plane


def test_a_start_outside_the_nozzle_or_with_structural_damping_is_refused():
    base = casadock.presets.paper_long()
    with pytest.raises(ParameterError, match="offset_z"):
        check_spatial_start(base.with_values({"initial.offset": 0.9, "initial.offset_z": 0.9}))
    with pytest.raises(ParameterError, match="probe.damping_ratio"):
        check_spatial_start(base.with_values({"probe.damping_ratio": 0.01}))
