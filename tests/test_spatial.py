"""The spatial model (casadock.model.spatial): in the plane z = 0 it is the planar model, and in
three dimensions it conserves momentum, angular momentum and energy, through contact too; a
torque-free axisymmetric debris nutates as Euler's equations say."""

from __future__ import annotations

import math

import casadi as ca
import numpy as np
import pytest

import casadock
from casadock.model import chain_model
from casadock.model.chain import PROFILED
from casadock.model.spatial import TIP, spatial_model
from casadock.simulate.docking import initial_state
from spatial_linear import SPATIAL, linearised_frequencies, parameters

#: the spatial ODE's structural damping input: none
NO_DAMPING = np.zeros(0)


def _yaw(angle: float) -> list[float]:
    return [math.cos(angle / 2), 0.0, 0.0, math.sin(angle / 2)]


def _planar_to_spatial(layout, x: np.ndarray, nq: int, n: int) -> np.ndarray:
    """The planar docking state as a spatial one: absolute link angles become z-bends, the
    planar debris attitude theta (its axis out through the nozzle) the yaw theta - pi."""
    q, qd = x[:nq], x[nq:]
    xs = np.zeros(layout.size)
    xs[layout.r_tug] = [q[0], q[1], 0.0]
    xs[layout.q_tug] = _yaw(q[2])
    xs[layout.alpha.start + 2:layout.alpha.stop:3] = np.diff(np.r_[q[2], q[3:3 + n]])
    xs[layout.alpha_dot.start + 2:layout.alpha_dot.stop:3] = np.diff(np.r_[qd[2], qd[3:3 + n]])
    yaw = q[-1] - math.pi
    xs[layout.r_debris] = [q[-3], q[-2], 0.0]
    xs[layout.q_debris] = _yaw(yaw)
    for angle, w, v, (vx, vy, wz) in ((q[2], layout.omega_tug, layout.v_tug, qd[0:3]),
                                      (yaw, layout.omega_debris, layout.v_debris, qd[-3:])):
        c, s = math.cos(angle), math.sin(angle)
        xs[w] = [0.0, 0.0, wz]
        xs[v] = [c * vx + s * vy, -s * vx + c * vy, 0.0]
    return xs


def _planar_accelerations(layout, xs: np.ndarray, xdot: np.ndarray, n: int) -> np.ndarray:
    """(x'', y'' of the tug, phi_1..n'' absolute, x'', y'', theta'' of the debris) from a
    spatial state in the plane and its rate."""
    out = []
    for q, w, v in ((layout.q_tug, layout.omega_tug, layout.v_tug), (layout.q_debris, layout.omega_debris, layout.v_debris)):
        yaw = 2 * math.atan2(xs[q][3], xs[q][0])
        c, s = math.cos(yaw), math.sin(yaw)
        a = xdot[v] + np.cross(xs[w], xs[v])  # classical acceleration, body frame
        out.append(np.array([c * a[0] - s * a[1], s * a[0] + c * a[1]]))
    tug_rate = xdot[layout.omega_tug][2]
    phi = np.cumsum(np.r_[tug_rate, xdot[layout.alpha_dot][2::3]])
    return np.r_[out[0], phi, out[1], xdot[layout.omega_debris][2]]


def _in_contact(planar, x: np.ndarray, p: np.ndarray, side: int) -> np.ndarray:
    """``x`` with the debris moved so that the tip is 1 mm into the upper (side 1) or lower
    (side -1) wall at 2 m from the debris centre."""
    nq = planar.nq
    s, zeta = np.asarray(planar["tip"](x[:nq], x[nq:], p)[0]).ravel()
    theta = x[nq - 1]
    axis = np.array([math.cos(theta), math.sin(theta)])
    lateral = np.array([-axis[1], axis[0]])
    radius = float(planar["nozzle_wall"](2.0, p)[0])
    out = x.copy()
    out[nq - 3:nq - 1] -= (2.0 - s) * axis + (side * (radius + 1e-3) - zeta) * lateral
    return out


@pytest.mark.parametrize("links", [3, 10])
def test_in_the_plane_the_spatial_accelerations_are_the_planar_ones(links):
    """At planar states, free and pressed on either wall with friction, every acceleration of
    the spatial model equals the planar model's, and none leaves the plane."""
    scenario = casadock.presets.paper_long().with_values({"probe.links": links, "contact.friction": 0.3})
    planar, spatial = chain_model("docking", links), spatial_model(links)
    p_planar = planar.parameter_vector(scenario)
    p_spatial = parameters(spatial, scenario)
    rng = np.random.default_rng(links)
    x0 = initial_state(planar, scenario)
    nq, layout = planar.nq, spatial.layout
    c = np.zeros(links * (links + 1) // 2)
    for side in (0, 1, -1):
        x = x0.copy()
        x[3:3 + links] += 0.02 * rng.standard_normal(links)
        x[nq:] += 0.2 * rng.standard_normal(nq)
        if side:
            x = _in_contact(planar, x, p_planar, side)
            assert np.asarray(planar["contact"](x[:nq], x[nq:], p_planar)[2]).max() > 1e4  # pressed
        expected = np.asarray(planar.accelerations(x, p_planar, c)).ravel()
        xs = _planar_to_spatial(layout, x, nq, links)
        xdot = np.asarray(spatial.ode(xs, p_spatial, NO_DAMPING)).ravel()
        got = _planar_accelerations(layout, xs, xdot, links)
        assert np.abs(got - expected).max() <= 1e-11 * np.abs(expected).max(), (side, got - expected)
        out_of_plane = np.r_[xdot[layout.alpha_dot][0::3], xdot[layout.alpha_dot][1::3],
                             xdot[layout.omega_tug][:2], xdot[layout.v_tug][2],
                             xdot[layout.omega_debris][:2], xdot[layout.v_debris][2]]
        assert np.all(out_of_plane == 0.0)


def test_in_the_plane_a_profiled_spatial_probe_is_the_profiled_planar_chain():
    """A tapered and stepped probe (the links all different): at planar states, free and pressed
    on a wall, the spatial model's accelerations (the articulated-body algorithm over its links'
    values) equal those of the planar chain with a profile (Lagrange's equations,
    derivation/profiled.py), both from the scenario's links (casadock.model.links)."""
    profile = {"distance_from_tip": [0.0, 4.0, 4.0, 10.0], "bending_stiffness": [700.0, 1200.0, 2500.0, 3000.0],
               "mass_per_length": [0.5, 0.7, 1.2, 1.4]}
    links = 3
    scenario = casadock.presets.paper_long().with_values({"probe.links": links, "contact.friction": 0.3,
                                                          "probe.joint_damping": 4.0, "probe.profile": profile})
    planar, spatial = chain_model(PROFILED, links), spatial_model(links)
    p_planar, p_spatial = planar.parameter_vector(scenario), spatial.parameter_vector(scenario)
    rng = np.random.default_rng(7)
    x0 = initial_state(planar, scenario)
    nq, layout = planar.nq, spatial.layout
    c = np.zeros(links * (links + 1) // 2)
    for side in (0, 1):
        x = x0.copy()
        x[3:3 + links] += 0.02 * rng.standard_normal(links)
        x[nq:] += 0.2 * rng.standard_normal(nq)
        if side:
            x = _in_contact(planar, x, p_planar, side)
        expected = np.asarray(planar.accelerations(x, p_planar, c)).ravel()
        xs = _planar_to_spatial(layout, x, nq, links)
        got = _planar_accelerations(layout, xs, np.asarray(spatial.ode(xs, p_spatial, NO_DAMPING)).ravel(), links)
        assert np.abs(got - expected).max() <= 1e-11 * np.abs(expected).max(), (side, got - expected)


def _integrate(model, x0, p, duration: float, steps: int, tol: float = 1e-11) -> np.ndarray:
    X, P = ca.SX.sym("x", model.layout.size), ca.SX.sym("p", len(p))
    grid = np.linspace(0.0, duration, steps + 1)
    F = ca.integrator("F", "cvodes", {"x": X, "p": P, "ode": model.ode(X, P, NO_DAMPING)}, 0.0, grid[1:],
                      {"reltol": tol, "abstol": tol, "max_num_steps": 200000})
    return np.hstack([np.asarray(x0)[:, None], np.asarray(F(x0=x0, p=p)["xf"])])


def _tumbling_state(model, rng) -> np.ndarray:
    """A tug and a bent, twisting probe moving in three dimensions, the debris tumbling far off."""
    L = model.layout
    x = np.zeros(L.size)
    q = rng.standard_normal(4)
    x[L.q_tug] = q / np.linalg.norm(q)
    x[L.alpha] = 0.05 * rng.standard_normal(3 * model.links)
    x[L.alpha_dot] = 0.5 * rng.standard_normal(3 * model.links)
    x[L.omega_tug], x[L.v_tug] = [0.1, -0.2, 0.3], [2.0, 0.1, -0.1]
    x[L.r_debris], x[L.q_debris] = [100.0, 50.0, -20.0], [1.0, 0.0, 0.0, 0.0]
    x[L.omega_debris], x[L.v_debris] = [0.35, 0.17, -0.05], [0.01, 0.0, 0.02]
    return x


def _invariants(model, X, p):
    momenta = [model.momentum(x, p) for x in X.T]
    linear = np.array([np.asarray(m[0]).ravel() for m in momenta])
    angular = np.array([np.asarray(m[1]).ravel() for m in momenta])
    energy = np.array([float(sum(model.energy(x, p))) for x in X.T])
    return linear, angular, energy


#: the free-flight tests switch the wall off: a far tumbling nozzle's slab between its exit and
#: throat planes sweeps through the probe, and the penalty law (as the planar one) only asks
#: that the tip be in that slab and beyond the cone
NO_WALL = {"contact.stiffness": 0.0}


def _drifts(model, X, p) -> tuple[float, float, float]:
    linear, angular, energy = _invariants(model, X, p)
    return (np.abs(linear - linear[0]).max() / np.linalg.norm(linear[0]),
            np.abs(angular - angular[0]).max() / np.linalg.norm(angular[0]),
            np.abs(energy - energy[0]).max() / energy[0])


@pytest.mark.slow
def test_free_motion_in_three_dimensions_conserves_momenta_and_energy():
    """The drifts are the integrator's: below 1e-9 at a tolerance of 1e-13, and they shrink
    with the tolerance (a model that did not conserve would keep its drift). The links' polar
    inertia is 100 times the tube's: the torsion's link modes then stay within reach of the
    integrator's step, and conservation does not depend on their frequency."""
    model = spatial_model(3)
    scenario = casadock.presets.paper_long().with_values({"probe.links": 3})
    p = parameters(model, scenario, **NO_WALL, **{"probe.polar_inertia_per_length": 1.5e-2})
    x0 = _tumbling_state(model, np.random.default_rng(7))
    coarse = _drifts(model, _integrate(model, x0, p, 0.2, 4, tol=1e-11), p)
    X = _integrate(model, x0, p, 0.2, 4, tol=1e-13)
    fine = _drifts(model, X, p)
    assert max(fine) <= 1e-9, fine
    assert all(f <= c / 10 for f, c in zip(fine, coarse)), (coarse, fine)
    assert np.abs(X[model.layout.alpha][0::3]).max() > 1e-3  # the probe did twist
    # the centre of mass moves uniformly, at the momentum over the mass
    mass, start = (np.asarray(v).ravel() for v in model.mass_properties(X[:, 0], p))
    end = np.asarray(model.mass_properties(X[:, -1], p)[1]).ravel()
    velocity = np.asarray(model.momentum(X[:, 0], p)[0]).ravel() / mass
    assert np.abs(end - start - 0.2 * velocity).max() <= 1e-9 * np.linalg.norm(0.2 * velocity)


def test_contact_off_the_plane_conserves_momenta_and_energy():
    """The tip pressed 1 mm into the wall at 45 deg between y and z, moving outwards: the wall
    throws it back; the contact force is internal and conservative (no damping, no friction)."""
    model = spatial_model(3)
    L = model.layout
    scenario = casadock.presets.paper_long().with_values({"probe.links": 3})
    p = parameters(model, scenario)
    x = _tumbling_state(model, np.random.default_rng(3))
    x[L.r_debris], x[L.omega_debris], x[L.v_debris] = 0.0, [0.05, 0.0, 0.17], 0.0
    # place the tug so that the tip sits 1 mm beyond the wall at s = 2 m, direction (0, 1, 1)/sqrt 2
    nz = scenario.nozzle
    R_wall = nz.throat_radius + (2.0 - nz.throat_distance) * (nz.exit_radius - nz.throat_radius) / (
        nz.exit_distance - nz.throat_distance)
    radial = np.array([0.0, 1.0, 1.0]) / math.sqrt(2)
    target = np.array([-2.0, 0.0, 0.0]) + (R_wall + 1e-3) * radial
    s_axial, y, z = np.asarray(model.outputs(x, p, NO_DAMPING)).ravel()[TIP]
    tip_now = np.array([-s_axial, y, z])
    x[L.r_tug] += target - tip_now
    assert float(model.contact(x, p)[2]) > 1e4  # pressed
    X = _integrate(model, x, p, 0.01, 20, tol=1e-13)
    normal = np.array([float(model.contact(xk, p)[2]) for xk in X.T])
    assert normal[-1] == 0.0  # thrown back off the wall
    assert max(_drifts(model, X, p)) <= 1e-9


def test_a_torque_free_axisymmetric_debris_nutates_at_the_body_frame_rate():
    """Euler's equations for an axisymmetric body: omega_x stays, and (omega_y, omega_z) turns
    in the body frame at lambda = (J_a - J_t)/J_t omega_x."""
    model = spatial_model(1)
    L = model.layout
    scenario = casadock.presets.paper_long().with_values({"probe.links": 1})
    p = parameters(model, scenario, **NO_WALL)
    x = _tumbling_state(model, np.random.default_rng(1))
    x[L.alpha], x[L.alpha_dot], x[L.omega_tug] = 0.0, 0.0, 0.0  # a quiet tug: large steps
    spin, transverse = 0.35, np.array([0.0, 0.17])
    x[L.omega_debris] = [spin, *transverse]
    duration, steps = 30.0, 60
    X = _integrate(model, x, p, duration, steps, tol=1e-12)
    J_a, J_t = SPATIAL["debris.axial_inertia"], scenario.debris.inertia
    rate = (J_a - J_t) / J_t * spin
    t = np.linspace(0.0, duration, steps + 1)
    expected = (transverse[0] + 1j * transverse[1]) * np.exp(1j * rate * t)
    w = X[L.omega_debris]
    assert np.abs(w[0] - spin).max() <= 1e-10
    assert np.abs(w[1] + 1j * w[2] - expected).max() <= 1e-9
    assert abs(rate * duration) > 2 * math.pi  # more than one turn of the nutation


def _spatial_bending(model, p, plane: str) -> np.ndarray:
    """Elastic frequencies of the spatial tug and probe (free tip) bending in the x-y plane
    (about z) or the x-z plane (about y), linearised at the straight state at rest."""
    L = model.layout
    bend, lateral, turn = {"xy": (2, 1, 2), "xz": (1, 2, 1)}[plane]
    rates = [L.v_tug.start + lateral, L.omega_tug.start + turn] + list(range(L.alpha_dot.start + bend, L.alpha_dot.stop, 3))
    return linearised_frequencies(model, p, rates, list(range(L.alpha.start + bend, L.alpha.stop, 3)), 2)


def _planar_bending(links: int, scenario) -> np.ndarray:
    planar = chain_model("docking", links)
    p = planar.parameter_vector(scenario)
    free = [planar.index("y_tug"), planar.index("theta_tug")] + [planar.index(f"phi_{i}") for i in range(1, links + 1)]
    M, K = planar.linearised(p, np.zeros(planar.nq), free)
    w2 = np.sort(np.linalg.eigvals(np.linalg.solve(M, K)).real)
    return np.sqrt(w2[2:])


@pytest.mark.parametrize("links", [3, 10])
def test_a_round_probe_bends_in_either_plane_at_the_planar_frequencies(links):
    scenario = casadock.presets.paper_long().with_values({"probe.links": links})
    model = spatial_model(links)
    p = parameters(model, scenario)
    planar = _planar_bending(links, scenario)
    for plane in ("xy", "xz"):
        assert np.allclose(_spatial_bending(model, p, plane), planar, rtol=1e-10, atol=0), plane
