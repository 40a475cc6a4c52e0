"""The probe's torsion: the continuum boundary problem (derivation/torsion.py, solved by
casadock.analyse.torsion) against its closed-form limits, and the spatial chain's torsional
frequencies converging to it."""

from __future__ import annotations

import math

import numpy as np
import pytest

import casadock
from casadock.analyse.torsion import torsion_roots, torsional_frequencies
from casadock.model.cache import spatial_module
from casadock.model.spatial import spatial_model
from spatial_linear import SPATIAL, linearised_frequencies, parameters

def _parameters(**values) -> np.ndarray:
    """The torsion module's parameter vector (the spatial model's generated part)."""
    return parameters(spatial_model(1), casadock.presets.paper_long(), **values)[:len(spatial_module().PARAMETERS)]


def _scale(p) -> float:
    names = spatial_model(1).parameter_names
    GJ, iota, l = (p[names.index(k)] for k in ("probe.torsional_stiffness", "probe.polar_inertia_per_length",
                                                "probe.length"))
    return math.sqrt(GJ / iota) / l


def _beta(p, key) -> float:
    names = spatial_model(1).parameter_names
    return p[names.index(key)] / (p[names.index("probe.polar_inertia_per_length")] * p[names.index("probe.length")])


def test_bare_shaft_is_free_free():
    p = _parameters(**{"tug.axial_inertia": 0.0, "debris.axial_inertia": 0.0})
    lam = torsion_roots(p, 5) / _scale(p)
    assert np.allclose(lam, np.pi * np.arange(1, 6), rtol=1e-13, atol=0)


def test_shaft_on_the_tug_alone_solves_tan_lambda_equals_minus_beta_lambda():
    """A shaft hanging off the tug with a free tip: beta1 lambda cos(lambda) + sin(lambda) = 0."""
    for inertia in (1e-3, 0.05, 60.0):
        p = _parameters(**{"tug.axial_inertia": inertia, "debris.axial_inertia": 0.0})
        lam = torsion_roots(p, 6) / _scale(p)
        b = _beta(p, "tug.axial_inertia")
        assert np.abs(b * lam * np.cos(lam) + np.sin(lam)).max() <= 1e-12 * max(1.0, b)
        # one root in each ((k - 1/2) pi, k pi): between the fixed-free and the free-free shaft
        k = np.arange(1, 7)
        assert np.all(((k - 0.5) * np.pi < lam) & (lam < k * np.pi))


def test_heavy_end_bodies_twist_against_each_other_on_the_shaft():
    """Both end bodies far heavier than the shaft: the first mode is the two inertias on the
    shaft's spring GJ/l, omega^2 = GJ/l (1/I1 + 1/I2), to O(1/beta); the next are the
    fixed-fixed shaft's, lambda = k pi."""
    p = _parameters()
    omega = torsion_roots(p, 4)
    names = spatial_model(1).parameter_names
    GJ, l = p[names.index("probe.torsional_stiffness")], p[names.index("probe.length")]
    I1, I2 = SPATIAL["tug.axial_inertia"], SPATIAL["debris.axial_inertia"]
    two_bodies = math.sqrt(GJ / l * (1 / I1 + 1 / I2))
    b = min(_beta(p, "tug.axial_inertia"), _beta(p, "debris.axial_inertia"))
    assert abs(omega[0] / two_bodies - 1) <= 1 / b
    assert np.allclose(omega[1:] / _scale(p), np.pi * np.arange(1, 4), rtol=2 / b)


def _chain_torsion(links: int, **values) -> np.ndarray:
    """The elastic torsional frequencies of the spatial chain (tug and probe, free tip)
    linearised at the straight state at rest: the tug's roll rate and the joints' twist rates,
    the twists' springs."""
    model = spatial_model(links)
    L = model.layout
    rates = [L.omega_tug.start] + list(range(L.alpha_dot.start, L.alpha_dot.stop, 3))
    p = parameters(model, casadock.presets.paper_long(), **values)
    return linearised_frequencies(model, p, rates, list(range(L.alpha.start, L.alpha.stop, 3)), 1)


@pytest.mark.slow
@pytest.mark.parametrize("tug_inertia", [0.05, 60.0])
def test_the_chain_converges_to_the_continuum_at_first_order(tug_inertia):
    """Errors of the first three torsional frequencies at n = 5, 10, 20, 40 links. First order,
    as the planar chain's bending (tests/test_modes.py): the root spring GJ/h spans the half
    link from the tug to link 1's centre, where the continuum's stiffness there is GJ/(h/2).
    Between n = 20 and 40 the first two modes' observed order lies in (0.9, 1.2), and a
    Richardson step of order 1 removes more than 90 % of their error."""
    values = {"tug.axial_inertia": tug_inertia, "debris.axial_inertia": 0.0}
    exact = torsion_roots(_parameters(**values), 3)
    chains = np.array([_chain_torsion(n, **values)[:3] for n in (5, 10, 20, 40)])
    errors = chains / exact - 1
    assert np.abs(errors[-1]).max() <= 0.02
    order = np.log2(np.abs(errors[-2, :2] / errors[-1, :2]))
    assert np.all((order > 0.9) & (order < 1.2)), order
    richardson = 2 * chains[-1, :2] - chains[-2, :2]
    assert np.all(np.abs(richardson / exact[:2] - 1) < 0.1 * np.abs(errors[-1, :2])), (richardson, exact)


def test_the_scenario_form_reads_the_tube_defaults_and_the_length():
    """torsional_frequencies(scenario, length, count): unset torsion is the thin-walled tube's,
    and the length is the one given, not the scenario's."""
    from casadock.params.tube import spatial_value

    scenario = casadock.presets.paper_long()
    values = {k: spatial_value(scenario, k) for k in SPATIAL}
    p = _parameters(**{**values, "probe.length": 7.0})
    assert np.array_equal(torsional_frequencies(scenario, 7.0, 3), torsion_roots(p, 3))
