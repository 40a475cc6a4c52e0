"""Docking simulation: invariants through contact, outcomes, and the paper's headline result."""

from __future__ import annotations

import math

import numpy as np
import pytest

from casadock import presets
from casadock.simulate import SimulationOptions, initial_state, simulate_docking
from casadock.model import chain_model
from casadock.model.compiled import compiler
from casadock.params import ParameterError

# 0.3 s covers the approach and the first contacts with the nozzle wall (first at 0.13 s).
WINDOW = SimulationOptions(time_limit=0.3)


def _scenario(case="long", links=3, **values):
    return presets.case(case).with_values({"probe.links": links, **values})


@pytest.fixture(scope="module")
def lossy_run():
    """Contact damping and friction on: still internal forces, so momenta are conserved."""
    sc = _scenario(**{"contact.damping": 2e3, "contact.friction": 0.3, "probe.joint_damping": 5.0})
    return simulate_docking(sc, WINDOW)


@pytest.fixture(scope="module")
def lossless_run():
    return simulate_docking(_scenario(), WINDOW)


def test_window_contains_contacts(lossless_run, lossy_run):
    assert lossless_run.summary.contacts >= 1
    assert lossy_run.summary.contacts >= 1
    # The first contact's duration, against the contact force history on the output grid: the
    # summary's comes from the integrator (re-integrated to 1e-8 s), so the sampled one is
    # within an output step of it.
    r = lossless_run
    touching = np.flatnonzero(r.contact_force.max(axis=1) > 0)
    first = touching[0]
    end = first + np.flatnonzero(r.contact_force[first:].max(axis=1) <= 0)[0]
    assert r.summary.first_contact_duration_s == pytest.approx(r.t[end] - r.t[first],
                                                                  abs=1.01 * r.options.output_step)
    assert 1e-5 < r.summary.first_contact_duration_s < 5e-3


@pytest.mark.parametrize("run", ["lossless_run", "lossy_run"])
def test_momentum_and_angular_momentum_conserved_through_contact(run, request):
    s = request.getfixturevalue(run).summary
    assert s.momentum_drift_rel < 1e-9
    assert s.angular_momentum_drift_rel < 1e-9


def test_energy_conserved_without_damping(lossless_run):
    assert lossless_run.summary.energy_drift_rel < 1e-8
    # The check is not vacuous: contact energy was exchanged during the window.
    assert lossless_run.summary.peak_contact_force_N > 100


def test_energy_only_decreases_with_damping(lossy_run):
    e = lossy_run.energy
    assert e[-1] < e[0] * (1 - 1e-4)  # something was dissipated
    assert np.all(np.diff(e) <= 1e-9 * e[0])  # and energy never grew


def test_tug_angular_acceleration_is_the_root_moment_over_inertia(lossy_run):
    """With the probe root at the tug's centre (a = 0) the tug's own equation is
    J1 theta'' = moment of the root joint on the tug: an independent check of the
    accelerations the simulation reports (they come from M^-1 F of the whole system)."""
    r = lossy_run
    model = chain_model("docking", 3)
    p = model.parameter_vector(r.scenario)
    nq = model.nq
    moments = model["joint_moments"](r.x[:, :nq].T, r.x[:, nq:].T, p).full()
    expected = -moments[0] / r.scenario.tug.inertia  # the link feels -M_tug
    scale = np.abs(expected).max()
    assert scale > 0.1
    np.testing.assert_allclose(r.tug_angular_acceleration, expected, rtol=0, atol=1e-9 * scale)
    # so the reported root bending moment is J1 theta'' (the tug's own equation)
    np.testing.assert_allclose(r.root_bending_moment, -r.scenario.tug.inertia * r.tug_angular_acceleration,
                               rtol=0, atol=1e-9 * r.scenario.tug.inertia * scale)
    assert r.summary.peak_root_bending_moment_N_m == pytest.approx(np.abs(r.root_bending_moment).max())


def test_integrators_agree():
    """Two different methods (explicit RK45 and CVODES Adams) give the same trajectory."""
    sc = _scenario(links=2)
    opts = dict(time_limit=0.2, reltol=1e-10, abstol=1e-10)
    a = simulate_docking(sc, SimulationOptions(integrator="erk", **opts))
    b = simulate_docking(sc, SimulationOptions(integrator="cvodes", **opts))
    assert a.summary.contacts >= 1
    assert a.x.shape == b.x.shape
    np.testing.assert_allclose(a.x, b.x, rtol=0, atol=1e-6)


def test_initial_state_matches_figure_6():
    sc = presets.paper_long()
    model = chain_model("docking", 10)
    x0 = initial_state(model, sc)
    p = model.parameter_vector(sc)
    nq = model.nq
    (s, zeta), _ = (v.full().ravel() for v in model["tip"](x0[:nq], x0[nq:], p))
    assert s == pytest.approx(sc.nozzle.exit_distance, abs=1e-12)  # tip on the exit plane
    assert abs(zeta) == pytest.approx(sc.initial.offset, abs=1e-12)
    gap = model["contact"](x0[:nq], x0[nq:], p)[0].full().ravel()
    assert gap.min() > 0  # inside the nozzle, clear of the wall


def test_timeout_outcome():
    r = simulate_docking(_scenario(), SimulationOptions(time_limit=0.05))
    assert r.outcome == "timeout" and not r.docked
    assert r.t[-1] == pytest.approx(0.05, abs=1e-9)


def test_exit_outcome_when_the_wall_throws_the_tip_back():
    """A slow approach into a fast-spinning nozzle: the wall swings into the tip and
    throws it back out through the exit plane."""
    sc = _scenario(**{"initial.speed": 0.05, "debris.angular_velocity_deg_s": 90.0})
    r = simulate_docking(sc, SimulationOptions(time_limit=3.0))
    assert r.outcome == "exited"
    assert r.tip[-1, 0] >= sc.nozzle.exit_distance - 1e-3
    assert r.summary.contacts >= 1


def test_docked_outcome_and_event_time():
    sc = _scenario(links=2)
    r = simulate_docking(sc, SimulationOptions(time_limit=2.0))
    assert r.docked
    # The last grid point is the first one past the throat plane; the event time is
    # interpolated between it and the point before.
    assert r.tip[-1, 0] < sc.nozzle.throat_distance <= r.tip[-2, 0]
    assert r.t[-2] <= r.summary.t_dock_s <= r.t[-1]


@pytest.mark.slow
def test_long_probe_loads_the_tug_several_times_less_than_the_short_one():
    """The paper's headline result (Fig. 7), at n = 10."""
    long_ = simulate_docking(presets.paper_long())
    short = simulate_docking(presets.paper_short())
    assert long_.docked and short.docked
    ratio = (short.summary.peak_tug_angular_acceleration_deg_s2
             / long_.summary.peak_tug_angular_acceleration_deg_s2)
    assert ratio > 4
    assert math.isfinite(ratio)


def test_default_steps_do_not_step_over_contacts():
    """The default step bound against one ten times finer (a tenth of the shortest contact,
    about 0.2 ms): the same contacts, the same trajectory."""
    sc = _scenario()
    default = simulate_docking(sc, WINDOW)
    fine = simulate_docking(sc, SimulationOptions(time_limit=WINDOW.time_limit, max_step=2e-5))
    assert default.summary.contacts == fine.summary.contacts >= 1
    np.testing.assert_allclose(default.x, fine.x, rtol=0, atol=1e-7)


def test_default_steps_catch_a_grazing_contact_at_the_throat():
    """Monte Carlo sample 915 of seed 1 (long probe): the tip grazes the throat's lip. With
    unbounded steps erk jumped over the whole contact and the tip went 17 mm into the wall
    unopposed (the output grid then showed 1.4 MN); the default step bound feels the wall."""
    from casadock.params.uncertainty import Uncertainty, draw_samples, sample_scenario

    row = draw_samples(Uncertainty(), 916, 1)[915]
    sc = sample_scenario(presets.paper_long(), row)
    r = simulate_docking(sc)
    assert r.docked
    assert r.summary.peak_contact_force_N < 1e5
    assert abs(r.tip[-1, 1]) < sc.nozzle.throat_radius
    # Unbounded, the same run goes through the wall, and the classifier says so.
    unbounded = simulate_docking(sc, SimulationOptions(max_step=0.0))
    assert unbounded.outcome == "missed"


def test_initial_state_with_misalignments():
    """Attitudes and lateral speed move the start as documented: the tip still on the exit
    plane at the given offset, the probe straight along the tug axis, the whole tug and
    probe translating together."""
    sc = presets.paper_long().with_values({"initial.tug_attitude_deg": 7.0, "initial.debris_attitude_deg": -5.0,
                                           "initial.lateral_speed": 0.3, "initial.offset": -0.4})
    model = chain_model("docking", 10)
    x0 = initial_state(model, sc)
    p = model.parameter_vector(sc)
    nq = model.nq
    (s, zeta), _ = (v.full().ravel() for v in model["tip"](x0[:nq], x0[nq:], p))
    assert s == pytest.approx(sc.nozzle.exit_distance, abs=1e-12)
    assert abs(zeta) == pytest.approx(0.4, abs=1e-12)
    assert x0[model.index("theta_tug")] == pytest.approx(math.radians(7.0))
    assert x0[model.index("theta_debris")] == pytest.approx(math.pi - math.radians(5.0))
    phis = x0[[model.index(f"phi_{i}") for i in range(1, 11)]]
    np.testing.assert_allclose(phis, math.radians(7.0))
    mid_velocity = model["mid_point"](x0[:nq], x0[nq:], p)[1].full().ravel()
    np.testing.assert_allclose(mid_velocity, [2.0, 0.3], atol=1e-12)


@pytest.mark.skipif(compiler() is None, reason="no C compiler on this machine")
def test_compiled_model_gives_the_same_run():
    """The run's functions compiled whole to C (the integrator's stepping included) against the
    interpreted ones: CasADi's C does the same operations in the same order, so every state,
    output and contact is the same to the bit."""
    from casadock.simulate.functions import docking_functions
    sc = _scenario()
    opts = dict(time_limit=WINDOW.time_limit)
    interpreted = simulate_docking(sc, SimulationOptions(compiled=False, **opts))
    compiled = simulate_docking(sc, SimulationOptions(compiled=True, **opts))
    assert docking_functions(3, SimulationOptions(compiled=True, **opts)).compiled
    assert not docking_functions(3, SimulationOptions(compiled=False, **opts)).compiled
    assert interpreted.summary.contacts == compiled.summary.contacts >= 1
    np.testing.assert_array_equal(compiled.x, interpreted.x)
    np.testing.assert_array_equal(compiled.tug_angular_acceleration, interpreted.tug_angular_acceleration)
    np.testing.assert_array_equal(compiled.root_bending_moment, interpreted.root_bending_moment)
    np.testing.assert_array_equal(compiled.energy, interpreted.energy)
    assert compiled.contact_episodes == interpreted.contact_episodes


def test_without_diagnostics_only_the_drift_figures_go(lossless_run):
    """diagnostics=False (the Monte Carlo batch's) leaves out energy and momenta: their four
    summary fields are None, every other figure and the trajectory are those of the full run."""
    from dataclasses import replace
    off = simulate_docking(_scenario(), replace(WINDOW, diagnostics=False))
    gone = {"momentum_drift_rel", "angular_momentum_drift_rel", "energy_drift_rel", "dissipated_energy_J"}
    assert all(getattr(off.summary, k) is None for k in gone)
    assert all(getattr(lossless_run.summary, k) is not None for k in gone)
    kept = set(vars(off.summary)) - gone - {"wall_s"}
    assert {k: getattr(off.summary, k) for k in kept} == {k: getattr(lossless_run.summary, k) for k in kept}
    np.testing.assert_array_equal(off.x, lossless_run.x)
    assert off.energy.size == off.diagnostic_t.size == 0 and off.momentum.shape == (0, 3)
    assert off.contact_episodes == lossless_run.contact_episodes


@pytest.mark.slow
def test_near_wall_screening_drops_no_contact(monkeypatch):
    """The cubic screening of intervals free at both ends (NEAR_MARGIN) skips only intervals
    without a contact: the episodes equal those found with every interval the reach test sends
    re-integrated, on Monte Carlo samples that have contacts only such intervals hold (the
    screening switched off entirely, -inf, loses them: the test is not vacuous)."""
    from casadock.model import max_offset
    from casadock.simulate import contact_log
    from casadock.params.uncertainty import Uncertainty, draw_samples, sample_scenario
    from casadock.studies.montecarlo import MC_OPTIONS

    sc = presets.case("long")
    rows = draw_samples(Uncertainty(), 40, 1)
    lost, default = 0, contact_log.NEAR_MARGIN
    for i in (20, 21, 22, 23, 37):
        assert abs(rows[i][0]) < max_offset(sc)
        episodes = {}
        for margin in (-np.inf, default, np.inf):
            monkeypatch.setattr(contact_log, "NEAR_MARGIN", margin)
            episodes[margin] = simulate_docking(sample_scenario(sc, rows[i]), MC_OPTIONS).contact_episodes
        assert episodes[default] == episodes[np.inf], i
        lost += episodes[-np.inf] != episodes[np.inf]
    assert lost >= 2


def test_without_a_compiler_the_docking_runs_interpreted(monkeypatch, lossless_run):
    """No C compiler: the default (compiled=None) quietly interprets; compiled=True warns and
    interprets; the run is the compiled one's to the bit either way."""
    from casadock.model import compiled as compiled_module
    from casadock.memo import Memo
    from casadock.simulate import functions
    monkeypatch.setattr(functions, "compiler", lambda: None)
    monkeypatch.setattr(compiled_module, "compiler", lambda: None)
    monkeypatch.setattr(functions, "_KEPT", Memo(32))  # none of the compiled sets already built
    assert not functions.docking_functions(3, WINDOW).compiled
    with pytest.warns(RuntimeWarning, match="no C compiler.*using the interpreted functions"):
        forced = functions.docking_functions(3, SimulationOptions(time_limit=WINDOW.time_limit, compiled=True))
    assert not forced.compiled and forced.chunk.class_name() != "External"
    run = simulate_docking(_scenario(), WINDOW)
    np.testing.assert_array_equal(run.x, lossless_run.x)
    assert run.contact_episodes == lossless_run.contact_episodes


def test_compiled_needs_erk():
    with pytest.raises(ParameterError, match="erk"):
        SimulationOptions(compiled=True, integrator="cvodes")


def test_decimated_history_keeps_every_contact_point(tmp_path):
    from casadock.report.histories import write_docking_history

    r = simulate_docking(_scenario(links=3), SimulationOptions(time_limit=0.6))
    write_docking_history(r, tmp_path / "full.csv")
    write_docking_history(r, tmp_path / "small.csv", stride=20)
    full = np.loadtxt(tmp_path / "full.csv", delimiter=",", skiprows=1)
    small = np.loadtxt(tmp_path / "small.csv", delimiter=",", skiprows=1)
    touching = full[full[:, -5:-3].max(axis=1) > 0]
    assert len(touching) > 0 and len(small) < len(full) / 5
    assert np.isin(touching[:, 0], small[:, 0]).all()  # every contact point is kept
    assert small[0, 0] == full[0, 0] and small[-1, 0] == full[-1, 0]
