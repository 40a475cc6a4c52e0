"""A probe of varying cross-section: the [probe.profile] vocabulary, its validation, and the
links it is cut into (casadock.model.links), against integrals computed here independently
(fine midpoint sums of the profile written out by hand)."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from casadock.cli import main
from casadock.model.links import link_properties
from casadock.params import ParameterError, Scenario, load_scenario
from casadock.params.tube import POISSON, SPECIFIC_STIFFNESS

TAPER = {"distance_from_tip": [0.0, 10.0], "bending_stiffness": [950.0, 2850.0], "mass_per_length": [0.7, 1.3]}
STEP = {"distance_from_tip": [0.0, 4.0, 4.0, 10.0], "bending_stiffness": [800.0, 800.0, 2500.0, 2500.0],
        "mass_per_length": [0.6, 0.6, 1.25, 1.25],
        "torsional_stiffness": [600.0, 600.0, 1900.0, 1900.0], "polar_inertia_per_length": [1e-4, 1e-4, 3e-4, 3e-4]}


def _profiled(table, **values) -> Scenario:
    return Scenario().with_values({"probe.profile": table, **values})


def _by_hand(table, key):
    """The property ``key`` of ``table`` at s [m] (np.interp: linear; right of a step, its root-side value)."""
    s, v = np.array(table["distance_from_tip"]), np.array(table[key])
    return lambda x: np.interp(x, s, v, right=v[-1]) if len(set(s)) == len(s) else np.where(
        x < s[1], np.interp(x, s[:2], v[:2]), np.interp(x, s[2:], v[2:]))


def _midpoints(lo, hi, count=200000, step=4.0):
    """Midpoints and their weights on [lo, hi], the cells split at STEP's step (a midpoint sum
    over a jump would be first order)."""
    cuts = [lo, *([step] if lo < step < hi else []), hi]
    s = [a + (np.arange(count) + 0.5) * (b - a) / count for a, b in zip(cuts, cuts[1:])]
    w = [np.full(count, (b - a) / count) for a, b in zip(cuts, cuts[1:])]
    return np.concatenate(s), np.concatenate(w)


def test_uniform_links_are_todays_chain():
    """No profile: mu h, h/2, mu h^3/12, EJ/h at every joint including the root, iota h, GJ/h
    (the tube's torsion where unset), exactly; a profile of the same constant values gives the
    same to rounding."""
    sc = Scenario()
    h = 7.0 / 5
    links = link_properties(sc, 7.0, 5)
    GJ, iota = 1900.0 / (1 + POISSON), 2 * 1900.0 / SPECIFIC_STIFFNESS
    expected = dict(mass=h, centre=h / 2, inertia=h**3 / 12, joint_stiffness=1900.0 / h, polar_inertia=iota * h,
                    torsional_stiffness=GJ / h)
    assert links.length == h
    for name, value in expected.items():
        assert np.array_equal(getattr(links, name), np.full(5, value)), name
    flat = _profiled({"distance_from_tip": [0.0, 3.0, 12.0], "bending_stiffness": [1900.0] * 3,
                      "mass_per_length": [1.0] * 3})
    same = link_properties(flat, 7.0, 5)
    for name, value in expected.items():
        np.testing.assert_allclose(getattr(same, name), value, rtol=1e-14, err_msg=name)


@pytest.mark.parametrize("table", [TAPER, STEP], ids=["taper", "step"])
def test_links_integrate_the_profile(table):
    """Each link's mass, centre, inertia and polar inertia, and each joint's series springs,
    against midpoint sums over the profile; links cover the deployed 7 m from the tip, index 0
    at the root."""
    sc = _profiled(table)
    l, n = 7.0, 3
    links = link_properties(sc, l, n)
    h = l / n
    mu = _by_hand(table, "mass_per_length")
    EJ = _by_hand(table, "bending_stiffness")
    for i in range(n):
        s, ds = _midpoints(l - (i + 1) * h, l - i * h)
        x = (l - i * h) - s
        m = (mu(s) * ds).sum()
        c = (mu(s) * x * ds).sum() / m
        assert math.isclose(links.mass[i], m, rel_tol=1e-9)
        assert math.isclose(links.centre[i], c, rel_tol=1e-9)
        assert math.isclose(links.inertia[i], (mu(s) * (x - c) ** 2 * ds).sum(), rel_tol=1e-8)
    for j in range(n):
        lo, hi = (l - h / 2, l) if j == 0 else (l - j * h - h / 2, l - j * h + h / 2)
        s, ds = _midpoints(lo, hi)
        assert math.isclose(links.joint_stiffness[j], (hi - lo) / h / (ds / EJ(s)).sum(), rel_tol=1e-9)
    if "torsional_stiffness" in table:
        GJ, iota = _by_hand(table, "torsional_stiffness"), _by_hand(table, "polar_inertia_per_length")
        s, ds = _midpoints(l - h, l)
        assert math.isclose(links.polar_inertia[0], (iota(s) * ds).sum(), rel_tol=1e-9)
        s, ds = _midpoints(l - 1.5 * h, l - 0.5 * h)
        assert math.isclose(links.torsional_stiffness[1], 1 / (ds / GJ(s)).sum(), rel_tol=1e-9)
    # the deployed part's mass, and its first moment about the root, are the profile's
    s, ds = _midpoints(0.0, l)
    assert math.isclose(links.mass.sum(), (mu(s) * ds).sum(), rel_tol=1e-9)
    root_moment = sum(links.mass[i] * (i * h + links.centre[i]) for i in range(n))
    assert math.isclose(root_moment, (mu(s) * (l - s) * ds).sum(), rel_tol=1e-9)


def test_unset_torsion_is_the_tube_rule_at_each_station():
    p = _profiled(TAPER).probe.profile
    assert p.torsional_stiffness == tuple(e / (1 + POISSON) for e in TAPER["bending_stiffness"])
    assert p.polar_inertia_per_length == tuple(2 * e / SPECIFIC_STIFFNESS for e in TAPER["bending_stiffness"])


def test_tube_form_is_the_exact_annulus(tmp_path):
    """D = 0.1 m, t = 0.01 m aluminium: A = pi (0.05^2 - 0.04^2), I = pi (0.05^4 - 0.04^4)/4."""
    f = tmp_path / "tube.toml"
    f.write_text("[probe.profile]\ndistance_from_tip = [0.0, 10.0]\nouter_diameter = [0.1, 0.1]\n"
                 "wall_thickness = [0.01, 0.01]\n[probe.material]\nyoungs_modulus = 7e10\n"
                 "shear_modulus = 2.6e10\ndensity = 2700.0\n")
    p = load_scenario(f).probe.profile
    area, second = math.pi * (0.05**2 - 0.04**2), math.pi * (0.05**4 - 0.04**4) / 4
    assert p.form == "tube" and p.source == str(f)
    for got, want in ((p.bending_stiffness[0], 7e10 * second), (p.mass_per_length[0], 2700 * area),
                      (p.torsional_stiffness[0], 2.6e10 * 2 * second), (p.polar_inertia_per_length[0], 2700 * 2 * second)):
        assert math.isclose(got, want, rel_tol=1e-14)


@pytest.mark.parametrize("table, fragment", [
    ({**TAPER, "distance_from_tip": [0.0, 10.0, 6.0], "bending_stiffness": [1.0] * 3, "mass_per_length": [1.0] * 3},
     "probe.profile.distance_from_tip must be sorted"),
    ({**TAPER, "bending_stiffness": [950.0, -1.0]}, "probe.profile.bending_stiffness[1] = -1 N m^2 is out of range: must be > 0"),
    ({**TAPER, "mass_per_length": [0.0, 1.0]}, "probe.profile.mass_per_length[0] = 0 kg/m is out of range: must be > 0"),
    ({**TAPER, "distance_from_tip": [0.0, 8.0]}, "probe.profile.distance_from_tip ends at 8 m: must reach the root, >= probe.length = 10 m"),
    ({**TAPER, "distance_from_tip": [1.0, 10.0]}, "probe.profile.distance_from_tip[0] = 1 m is out of range: must be 0 m"),
    ({**TAPER, "outer_diameter": [0.1, 0.1]}, "mixed forms"),
    ({**TAPER, "mass_per_length": [1.0]}, "probe.profile.mass_per_length has 1 values"),
    ({"distance_from_tip": [0.0, 10.0], "bending_stiffness": [1.0, 1.0]}, "probe.profile.mass_per_length [kg/m] is missing"),
    ({**TAPER, "stiffness": [1.0, 1.0]}, "unknown parameter 'probe.profile.stiffness'"),
])
def test_bad_profiles_are_one_line_errors(table, fragment):
    with pytest.raises(ParameterError, match=None) as err:
        _profiled(table)
    assert fragment in str(err.value) and "\n" not in str(err.value)


def test_a_uniform_property_beside_a_profile_is_an_error():
    with pytest.raises(ParameterError, match="probe.bending_stiffness and probe.profile"):
        _profiled(TAPER, **{"probe.bending_stiffness": 1000.0})
    with pytest.raises(ParameterError, match="probe.torsional_stiffness and probe.profile"):
        Scenario().with_values({"probe.torsional_stiffness": 1000.0}).with_values({"probe.profile": TAPER})
    with pytest.raises(ParameterError, match="probe.material is given without probe.profile"):
        Scenario().with_values({"probe.material": {"density": 1.0}})


def test_cli_shows_the_profile_and_refuses_bad_ones_with_exit_2(tmp_path, capsys):
    good = tmp_path / "stepped.toml"
    good.write_text("[probe.profile]\ndistance_from_tip = [0.0, 4.0, 4.0, 10.0]\n"
                    "bending_stiffness = [800.0, 800.0, 2500.0, 2500.0]\nmass_per_length = [0.6, 0.6, 1.25, 1.25]\n")
    assert main(["params", "--scenario", str(good)]) == 0
    out = capsys.readouterr().out
    assert f"source: {good}" in out and "bending_stiffness [N m^2]" in out and "distance_from_tip [m]" in out
    assert main(["params", "--scenario", str(good), "--json"]) == 0
    obj = json.loads(capsys.readouterr().out)
    assert obj["profile"]["distance_from_tip"] == [0.0, 4.0, 4.0, 10.0] and obj["profile"]["units"]["mass_per_length"] == "kg/m"
    assert main(["params", "--json"]) == 0
    assert "profile" not in json.loads(capsys.readouterr().out)  # the uniform probe's output as before
    bad = tmp_path / "bad.toml"
    bad.write_text("[probe.profile]\ndistance_from_tip = [0.0, 5.0, 4.0, 10.0]\n"
                   "bending_stiffness = [1.0, 1.0, 1.0, 1.0]\nmass_per_length = [1.0, 1.0, 1.0, 1.0]\n")
    assert main(["params", "--scenario", str(bad)]) == 2
    err = capsys.readouterr().err
    assert "probe.profile.distance_from_tip must be sorted" in err and err.count("\n") == 1
