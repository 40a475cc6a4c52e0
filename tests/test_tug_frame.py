"""The spatial retraction in the tug's frame (casadock.model.tug_frame), the model of the spatial
OCP: its Newton-Euler residual against the spatial model's articulated-body ODE, its E_vib and
mid-probe acceleration against the spatial model's, and the slow part of a state."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from casadock.model.spatial_retraction import family_energies, spatial_slow_part
from casadock.model.tug_frame import EPS, tug_frame_model
from casadock.params import presets
from test_spatial_retraction import _random_state as _state  # noqa: E402  (tests/ is on sys.path)


def _scenario(links: int):
    sc = presets.paper_long()
    return dataclasses.replace(sc, probe=dataclasses.replace(sc.probe, links=links))


@pytest.mark.parametrize("links", [2, 4])
def test_newton_euler_residual_vanishes_on_the_articulated_body_motion(links):
    """The recursive Newton-Euler rows at the accelerations of the spatial model's ODE (the
    articulated-body algorithm, an independent recursion, with the tug's pose and a quaternion)
    vanish to round-off of the rows' scale, for any controls; at other accelerations they do
    not. The tug-frame model's own accelerations equal the ODE's, its E_vib and its actuator
    force the spatial model's, at any tug pose."""
    tf = tug_frame_model(links)
    sm = tf.spatial
    p = sm.parameter_vector(_scenario(links))
    rng = np.random.default_rng(links)
    L, nq = sm.layout, tf.nq
    for _ in range(3):
        x = _state(sm, rng)
        u = np.r_[0.05 * rng.standard_normal(), 30 * rng.standard_normal(3)]
        xdot = np.asarray(sm.ode(x, u, p)[0]).ravel()
        qdd = xdot[L.positions:L.rate + 1]  # the twist's rate, alpha'', l''
        xr = tf.reduced(x)[0]
        q, qd = xr[:nq], xr[nq:2 * nq]
        scale = np.abs(np.asarray(tf.mass_diagonal(xr, p)).ravel())
        res = np.asarray(tf.residual(q, qd, qdd, p, u[1:])).ravel()
        assert np.abs(res / scale).max() < 1e-10
        wrong = np.asarray(tf.residual(q, qd, qdd + 1e-3, p, u[1:])).ravel()
        assert np.abs(wrong / scale).max() > 1e-5
        qdd_tf, force = tf.accelerations(xr, u, p)
        np.testing.assert_allclose(np.asarray(qdd_tf).ravel(), qdd, rtol=1e-9, atol=1e-9)
        np.testing.assert_allclose(float(force), float(sm.outputs(x, u, p)[0]), rtol=1e-9)
        np.testing.assert_allclose(float(tf.vibration_energy(q, qd, p)), float(sm.vibration_energy(x, p)), rtol=1e-10)
        a_mid = float(np.asarray(sm.signals(x, u, p)).ravel()[0])
        smooth = float(tf.mid_acceleration(q, qd, qdd, p))
        assert abs(smooth - np.hypot(a_mid, EPS)) < 1e-9 * (1 + a_mid)
        np.testing.assert_allclose(tf.in_space(xr, x), x, atol=0)


def test_slow_part_keeps_the_resolved_modes_and_the_momenta():
    """The slow part of a state keeps its linear and angular momentum exactly; its family
    energies in the dropped modes vanish: applied twice it changes nothing, and a state made of
    the kept modes only is left as it is (to round-off)."""
    tf = tug_frame_model(4)
    sm = tf.spatial
    p = sm.parameter_vector(_scenario(4))
    rng = np.random.default_rng(7)
    x = _state(sm, rng)
    slow = spatial_slow_part(sm, p, x, 2)
    for a, b in zip(sm.momentum(x, p), sm.momentum(slow, p)):
        np.testing.assert_allclose(np.asarray(b).ravel(), np.asarray(a).ravel(), atol=1e-9)
    again = spatial_slow_part(sm, p, slow, 2)
    np.testing.assert_allclose(again, slow, atol=1e-9)
    assert np.all(family_energies(sm, p, slow[None])[0] < family_energies(sm, p, x[None])[0])


@pytest.mark.slow
def test_the_spatial_ocp_from_a_planar_start_is_the_planar_ocp():
    """The rate + torque OCP on the tug-frame model (Newton-Euler rows, the tug's twist in its
    frame, three torque axes) from the planar first-mode start, against the planar OCP on the
    planar model (SymPy's Lagrangian, absolute angles, one torque axis), on the same grid: the
    same optimum. The two transcriptions differ only by the tug's velocity coordinates (its frame
    against the inertial: the midpoint rule is not invariant under that rotation), so the plans
    agree to 1e-4 and the predicted E_vib(T) to 1e-5; the torques out of the plane are zero."""
    from casadock.drive import Manoeuvre, constant_rate_profile
    from casadock.model import retraction_model, retraction_parameters
    from casadock.model.spatial_retraction import planar_state_in_space
    from casadock.ocp import ControlProblem, SolverOptions, optimise
    from casadock.simulate import simulate_retraction
    from casadock.simulate.spatial_retraction import simulate_spatial_retraction
    from casadock.studies.latched import initial_state
    from casadock.studies.spatial_retraction import _Run

    links = 2
    sc = _scenario(links)
    man = Manoeuvre(10.0, 9.0, 10.0, 20, ramp=2.0)
    problem, solver = ControlProblem(torque=True), SolverOptions(compiled=False)
    planar = retraction_model(links)
    pp = retraction_parameters(planar, sc)
    xp = initial_state(sc, planar, man, "mode", 5.0)
    tf = tug_frame_model(links)
    ps = tf.spatial.parameter_vector(sc)
    xs = planar_state_in_space(tf.spatial, planar, xp)
    base = constant_rate_profile(man)

    def spatial_run(profile, output):
        run = simulate_spatial_retraction(tf.spatial, ps, xs, profile.in_space(), fractions=output)
        return _Run(run.t, tf.reduced(run.x), run.mid_acceleration)

    a = optimise(planar, pp, xp, man, base, lambda profile, output: simulate_retraction(planar, pp, xp, profile,
                                                                                       fractions=output),
                 problem, solver)
    b = optimise(tf, ps, tf.reduced(xs)[0], man, base.in_space(), spatial_run, problem, solver)
    assert a.success and b.success
    assert abs(b.predicted_final_vibration_energy_J / a.predicted_final_vibration_energy_J - 1) < 1e-5
    assert a.predicted_final_vibration_energy_J < 0.5 * a.reference_final_vibration_energy_J  # it does damp
    assert np.abs(b.profile.jerk - a.profile.jerk).max() < 1e-4 * np.abs(a.profile.jerk).max()
    assert np.abs(b.profile.torque[:, 2] - a.profile.torque).max() < 1e-4 * np.abs(a.profile.torque).max()
    assert np.abs(b.profile.torque[:, :2]).max() < 1e-9


@pytest.mark.slow
def test_the_optimal_spatial_retraction_from_a_three_dimensional_start():
    """``retract_spatial(..., "optimal")`` with the torque, from the latched start of a tip
    offset out of the plane (n = 2, a short manoeuvre): IPOPT succeeds, the plan uses the torque
    about more than one axis within its bound, and the simulated E_vib(T) on the spatial model
    from the latched state itself is below the constant rate's."""
    from casadock.drive import Manoeuvre
    from casadock.ocp import ControlProblem, SolverOptions
    from casadock.studies.spatial_retraction import retract_spatial

    sc = _scenario(2).with_values({"initial.offset_z": 0.5})
    study = retract_spatial(sc, Manoeuvre(10.0, 9.0, 10.0, 20, ramp=2.0), "optimal",
                            problem=ControlProblem(torque=True), solver=SolverOptions(compiled=False))
    s = study.summary()
    assert study.solution.success, s.status
    torque = study.solution.profile.torque
    assert torque.shape == (20, 3) and np.abs(torque).max() <= 50 + 1e-9
    assert np.sum(np.abs(torque).max(axis=0) > 1e-3) >= 2
    assert s.final_vibration_energy_J < s.constant_rate_final_vibration_energy_J
    assert s.optimisation.ratio_to_constant_rate == pytest.approx(s.final_vibration_energy_J
                                                                   / s.constant_rate_final_vibration_energy_J)
    assert s.peak_torque_N_m == pytest.approx(np.abs(torque).max())
