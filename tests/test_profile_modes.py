"""The boundary problems of a probe of varying cross-section (casadock.analyse.profile_modes):
a uniform profile against the determinants of casadock.analyse.modes and .torsion, a linear
taper and a two-step profile against the finite-element models of tests/fem_beam.py
(Richardson-extrapolated, their own error shown below the tolerance), and the chain of rigid
links (casadock.model.links) converging to the continuum at its measured order."""

from __future__ import annotations

import json

import numpy as np
import pytest

from casadock.analyse import modes, profile_modes, torsion
from casadock.params import ParameterError, Scenario

import fem_beam  # noqa: E402  (tests/ is on sys.path under pytest's rootdir conftest)
from linear_chain import chain_bending, chain_torsion  # noqa: E402

#: the test profiles (examples/tapered.toml, examples/stepped.toml): stiff, heavy root
TAPER = {"distance_from_tip": [0.0, 10.0], "bending_stiffness": [950.0, 2850.0], "mass_per_length": [0.7, 1.3]}
STEPS = {"distance_from_tip": [0.0, 3.0, 3.0, 7.0, 7.0, 10.0],
         "bending_stiffness": [600.0, 600.0, 1500.0, 1500.0, 3000.0, 3000.0],
         "mass_per_length": [0.5, 0.5, 1.0, 1.0, 1.5, 1.5],
         "torsional_stiffness": [450.0, 450.0, 1100.0, 1100.0, 2300.0, 2300.0],
         "polar_inertia_per_length": [5e-5, 5e-5, 1.2e-4, 1.2e-4, 2.4e-4, 2.4e-4]}
OFFSETS = {"tug.probe_offset": 0.4}  # and the debris centre d = nozzle.throat_distance = 1 m beyond the tip


def _scenario(table=None, **values) -> Scenario:
    return Scenario().with_values({**({"probe.profile": table} if table else {}), **OFFSETS, **values})


def _stations_from_root(scenario: Scenario, length: float, names: tuple[str, str]):
    """xi stations [m] from the tug and the two properties there, both sides of every step,
    read from the profile's own station lists (not from the code under test)."""
    p = scenario.probe.profile
    s = np.array(p.distance_from_tip)
    values = [np.array(getattr(p, n)) for n in names]
    xi, out = [], [[], []]
    for k in range(len(s) - 1, -1, -1):  # from the root end
        if s[k] > length:
            continue
        if not xi and s[k] < length:  # the deployed root: interpolate inside the piece that holds it
            j = np.searchsorted(s, length) - 1
            f = (length - s[j]) / (s[j + 1] - s[j])
            xi.append(0.0)
            for o, v in zip(out, values):
                o.append(v[j] + (v[j + 1] - v[j]) * f)
        xi.append(length - s[k])
        for o, v in zip(out, values):
            o.append(v[k])
    return xi, out


@pytest.mark.parametrize("values, length", [({}, 10.0), ({}, 5.0), ({"tug.probe_offset": 0.0, "nozzle.throat_distance": 0.0}, 7.0),
                                            ({"probe.bending_stiffness": 30680.0, "tug.mass": 20.0, "tug.inertia": 5.0}, 5.0)])
def test_a_uniform_probe_is_the_determinant(values, length):
    """No profile, and a profile of constant values: today's determinant-based frequencies (six
    modes) to 1e-10; the same for torsion (four modes)."""
    sc = _scenario(**values)
    ref = modes.natural_frequencies(sc, length, 6)
    np.testing.assert_allclose(profile_modes.natural_frequencies(sc, length, 6), ref, rtol=1e-10)
    EJ, mu = sc.probe.bending_stiffness, sc.probe.mass_per_length
    flat = sc.with_values({"probe.profile": {"distance_from_tip": [0.0, 2.5, 12.0], "bending_stiffness": [EJ] * 3,
                                             "mass_per_length": [mu] * 3}})
    np.testing.assert_allclose(profile_modes.natural_frequencies(flat, length, 6), ref, rtol=1e-10)
    np.testing.assert_allclose(profile_modes.torsional_frequencies(flat, length, 4),
                               torsion.torsional_frequencies(sc, length, 4), rtol=1e-10)


@pytest.mark.parametrize("table", [TAPER, STEPS], ids=["taper", "two-step"])
@pytest.mark.parametrize("length", [10.0, pytest.param(8.0, marks=pytest.mark.slow)])
def test_profiles_match_a_finite_element_model(table, length):
    """The first four bending frequencies against the Hermite FEM with EJ, mu linear per
    element (40 and 80 elements, Richardson at order 4, the FEM's observed order) to 1e-6;
    the FEM's own remaining error (extrapolated minus its finer value) is below 1e-6 too."""
    sc = _scenario(table)
    got = profile_modes.natural_frequencies(sc, length, 4)
    xi, (EJ, mu) = _stations_from_root(sc, length, ("bending_stiffness", "mass_per_length"))
    kw = dict(stations=xi, EJ=EJ, mu=mu, m1=150.0, J1=100.0, m2=1500.0, J2=3000.0, a=0.4, d=1.0)
    coarse, fine = (fem_beam.profile_frequencies(**kw, elements=e) for e in (40, 80))
    ref = fem_beam.richardson(fine, coarse, 4)
    assert np.abs(fine / ref - 1).max() < 1e-6
    np.testing.assert_allclose(got, ref, rtol=1e-6)
    # and the profile matters: the uniform probe of the same mean EJ and mu is far off
    assert np.abs(profile_modes.natural_frequencies(_scenario(), length, 4) / got - 1).max() > 0.02


@pytest.mark.parametrize("table", [TAPER, STEPS], ids=["taper", "two-step"])
def test_profiled_torsion_matches_a_finite_element_model(table):
    """The first four torsional frequencies against linear shaft elements (200 and 400,
    Richardson at order 2) to 1e-6; for the taper the torsion is the tube rule's, station by
    station."""
    sc = _scenario(table)
    got = profile_modes.torsional_frequencies(sc, 9.0, 4)
    xi, (GJ, iota) = _stations_from_root(sc, 9.0, ("torsional_stiffness", "polar_inertia_per_length"))
    kw = dict(stations=xi, GJ=GJ, iota=iota, I1=60.0, I2=1000.0)
    coarse, fine = (fem_beam.torsion_frequencies(**kw, elements=e) for e in (200, 400))
    ref = fem_beam.richardson(fine, coarse, 2)
    assert np.abs(fine / ref - 1).max() < 1e-4  # linear elements: second order, 1e-5 off at 400
    np.testing.assert_allclose(got, ref, rtol=1e-6)


@pytest.mark.parametrize("table", [None, TAPER, STEPS], ids=["uniform", "taper", "two-step"])
def test_the_chain_converges_to_the_continuum_at_first_order(table):
    """The linearised chain of n = 10, 20, 40, 80 links (tests/linear_chain.py, from
    casadock.model.links) against the continuum, bending and torsion, first three modes: the
    largest error at least halves at each doubling of n and is below 2 % at 80; the first
    mode's, the largest, converges at first order (observed order between 40 and 80 links in
    (0.95, 1.1)) and a Richardson step of order 1 removes more than 90 % of it. (The root spring
    spans half a link: docs/design.md; some higher modes' first-order term nearly cancels, and
    they show a higher order there.)"""
    sc = _scenario(table)
    for chain, exact in ((chain_bending, profile_modes.natural_frequencies(sc, 10.0, 3)),
                         (chain_torsion, profile_modes.torsional_frequencies(sc, 10.0, 3))):
        values = np.array([chain(sc, 10.0, n)[:3] for n in (10, 20, 40, 80)])
        errors = values / exact - 1
        largest = np.abs(errors).max(axis=1)
        assert np.all(largest[:-1] / largest[1:] > 1.9) and largest[-1] < 0.02, (chain.__name__, errors)
        order = np.log2(abs(errors[-2, 0] / errors[-1, 0]))
        assert 0.95 < order < 1.1, (chain.__name__, order)
        richardson = 2 * values[-1, 0] - values[-2, 0]
        assert abs(richardson / exact[0] - 1) < 0.1 * abs(errors[-1, 0]), chain.__name__


def test_bad_input_is_a_parameter_error():
    sc = _scenario(TAPER)
    with pytest.raises(ParameterError, match="count"):
        profile_modes.natural_frequencies(sc, 10.0, 0)
    with pytest.raises(ParameterError, match="length = 12.0 m is out of range: must be > 0 and <= 10 m"):
        profile_modes.natural_frequencies(sc, 12.0, 3)


def test_cli_modes_takes_the_profile_and_refuses_what_it_cannot_do(capsys):
    """``casadock modes --scenario examples/tapered.toml``: the profiled continuum's frequencies
    (the same as the API's); a paper convention, --out, or a length beyond the profiled probe
    is a one-line error, exit 2."""
    from pathlib import Path

    from casadock.cli import main
    from casadock.params import load_scenario

    tapered = Path(__file__).resolve().parents[1] / "examples" / "tapered.toml"
    assert main(["modes", "--scenario", str(tapered), "--lengths", "6:10:4", "--count", "3", "--json",
                 "--model", "spatial"]) == 0
    obj = json.loads(capsys.readouterr().out)
    sc = modes.classic(load_scenario(tapered))
    assert obj["profile"] == str(tapered) and [r["length_m"] for r in obj["rows"]] == [6.0, 10.0]
    assert obj["rows"][1]["omega_rad_s"] == list(profile_modes.natural_frequencies(sc, 10.0, 3))
    assert obj["rows"][0]["torsion_omega_rad_s"] == list(profile_modes.torsional_frequencies(sc, 6.0, 3))
    for argv, word in ((["--convention", "paper"], "--convention"), (["--out", "somewhere"], "--out"),
                       (["--lengths", "5:11:1"], "--lengths")):
        assert main(["modes", "--scenario", str(tapered), *argv]) == 2
        err = capsys.readouterr().err
        assert word in err and err.count("\n") == 1


def test_the_frozen_retraction_problem_follows_the_profile():
    """frequencies_along (the frozen problem of the retraction study): the stowed part beyond l
    from the tip rides on the tug with the profile's mass, (L - l)(mu(l) + mu(L))/2 for the
    taper, and the frequencies are the profiled continuum's; the determinant refuses a profile
    rather than read the uniform probe's values."""
    from casadock.analyse import frequencies_along, frozen_scenario
    from casadock.model.links import stowed_mass

    sc = _scenario(TAPER)
    mu6 = 0.7 + 0.6 * 6.0 / 10.0
    assert abs(stowed_mass(sc, 6.0) - 4.0 * (mu6 + 1.3) / 2) < 1e-12
    assert frozen_scenario(sc, 6.0).tug.mass == 150.0 + stowed_mass(sc, 6.0)
    lengths, omegas = frequencies_along(sc, 6.0, 10.0, 2, 3)
    assert np.array_equal(omegas[0], profile_modes.natural_frequencies(frozen_scenario(sc, 6.0), 6.0, 2))
    with pytest.raises(ParameterError, match="probe.profile: this determinant is the uniform probe's"):
        modes.natural_frequencies(sc, 10.0, 2)
